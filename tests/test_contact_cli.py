"""``tireshell contact`` and ``tireshell load-deflection``: JSON against the Python API, units,
profile files, CSV round trips, one-line errors."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from tireshell import BandParameters
from tireshell.cli import REGIME_CODES, main
from tireshell.contact import ContactSolverError, solve_contact
from tireshell.loaddeflection import load_deflection
from tireshell.reference import INCH
from tireshell.surfaces import Cleat, Drum, FlatRoad, Profile
from tireshell.tables import read_table

A = 14.43 * INCH
BASE = ["--radius", "14.43in", "--deflection", "1in", "--K", "336"]
CONTACT_KEYS = {
    "regime",
    "zones_rad",
    "zones_road_m",
    "half_angle_rad",
    "patch_length_m",
    "load_parameter",
    "horizontal_load_parameter",
    "edge_line_load_parameter",
    "line_loads",
    "load_N",
    "horizontal_load_N",
    "nodes",
    "solve_seconds",
    "method",
    "K",
    "radius_m",
    "deflection_m",
}


def status(argv: list[str]) -> int:
    """Exit status of ``main`` (argparse exits through SystemExit, commands return it)."""
    try:
        return main(argv)
    except SystemExit as exc:
        return int(exc.code or 0)


def run_json(capsys: pytest.CaptureFixture[str], *argv: str) -> dict:
    code = main([*argv, "--json"])
    out, err = capsys.readouterr()
    assert code == 0, err
    return json.loads(out)


def write_profile(path: Path, x_mm, elevation_mm) -> Path:
    rows = "".join(f"{float(x)!r},{float(e)!r}\n" for x, e in zip(x_mm, elevation_mm, strict=True))
    path.write_text("x [mm],elevation [mm]\n" + rows)
    return path


# ----------------------------------------------------------------------------- contact


def test_contact_json_matches_api(capsys):
    out = run_json(capsys, "contact", *BASE)
    assert CONTACT_KEYS <= set(out)
    sol = solve_contact(FlatRoad(), A, INCH, 336.0)
    assert out["method"] == "exact" and out["solver"] == "semi-analytic"
    assert out["radius_m"] == pytest.approx(A, rel=1e-15)
    assert out["deflection_m"] == pytest.approx(INCH, rel=1e-15)
    assert out["K"] == 336.0
    assert out["regime"] == sol.regime == "patch"
    assert out["load_parameter"] == pytest.approx(sol.load_parameter, rel=1e-12)
    assert out["horizontal_load_parameter"] == sol.horizontal_load_parameter
    assert out["half_angle_rad"] == pytest.approx(sol.half_angle, rel=1e-12)
    assert out["patch_length_m"] == pytest.approx(sol.patch_length, rel=1e-12)
    assert out["edge_line_load_parameter"] == pytest.approx(sol.edge_line_load, rel=1e-12)
    np.testing.assert_allclose(out["zones_rad"], sol.zones, rtol=1e-12)
    np.testing.assert_allclose(out["zones_road_m"], sol.zones_road, rtol=1e-12)
    assert [p["theta_rad"] for p in out["line_loads"]] == pytest.approx(
        [p.theta for p in sol.line_loads], rel=1e-12
    )
    assert [p["magnitude"] for p in out["line_loads"]] == pytest.approx(
        [p.magnitude for p in sol.line_loads], rel=1e-12
    )
    assert out["nodes"] == 0
    assert 0.0 < out["solve_seconds"] < 5.0
    assert out["load_N"] is None and out["horizontal_load_N"] is None
    # the geometric chord 2 sqrt(H (2a - H)) of Fig. 3
    assert out["geometric_length_m"] == pytest.approx(2 * np.sqrt(INCH * (2 * A - INCH)), rel=1e-12)


def test_contact_forces_from_band_dimensions(capsys):
    out = run_json(
        capsys,
        "contact",
        *BASE,
        "--width",
        "150mm",
        "--thickness",
        "8mm",
        "--modulus",
        "200MPa",
    )
    scale = 0.15 * 200e6 * 0.008**3 / (12 * A**2)
    assert scale == pytest.approx(
        BandParameters.from_K(336.0, radius=A, width=0.15, thickness=0.008, modulus=2e8).load_scale
    )
    assert out["load_scale_N"] == pytest.approx(scale, rel=1e-12)
    assert out["load_N"] == pytest.approx(out["load_parameter"] * scale, rel=1e-12)
    assert out["horizontal_load_N"] == 0.0


def test_contact_units_are_equivalent(capsys):
    mm = run_json(
        capsys, "contact", "--radius", "366.522mm", "--deflection", "25.4mm", "--K", "336"
    )
    si = run_json(capsys, "contact", "--radius", "0.366522", "--deflection", "0.0254", "--K", "336")
    inch = run_json(capsys, "contact", *BASE)
    for key in ("load_parameter", "patch_length_m", "half_angle_rad", "edge_line_load_parameter"):
        assert mm[key] == pytest.approx(si[key], rel=1e-12)
        assert inch[key] == pytest.approx(si[key], rel=1e-12)
    forces = ["--width", "15cm", "--thickness", "8mm", "--modulus", "2e8"]
    w_si = run_json(capsys, "contact", *BASE, *forces)["load_N"]
    forces_us = ["--width", f"{0.15 / INCH}in", "--thickness", "0.8cm", "--modulus", "200MPa"]
    assert run_json(capsys, "contact", *BASE, *forces_us)["load_N"] == pytest.approx(
        w_si, rel=1e-12
    )


def test_contact_drum_point_regime(capsys):
    out = run_json(capsys, "contact", *BASE, "--drum-radius", "850mm")  # surface inferred
    sol = solve_contact(Drum(0.85), A, INCH, 336.0)
    assert out["surface"] == {"type": "drum", "drum_radius_m": 0.85}
    assert out["regime"] == sol.regime == "point"
    assert out["half_angle_rad"] == 0.0
    assert out["edge_line_load_parameter"] is None
    assert out["load_parameter"] == pytest.approx(sol.load_parameter, rel=1e-12)
    assert len(out["line_loads"]) == 1


def test_contact_cleat_multiple_zones_and_negative_position(capsys):
    out = run_json(
        capsys,
        "contact",
        *BASE,
        "--surface",
        "cleat",
        "--cleat-height",
        "10mm",
        "--cleat-width",
        "40mm",
        "--cleat-position",
        "-50mm",
        "--cleat-shape",
        "round",
        "--nodes",
        "1024",
    )
    sol = solve_contact(Cleat(0.01, 0.04, -0.05, "round"), A, INCH, 336.0, nodes=1024)
    assert out["solver"] == "discrete" and out["nodes"] == 1024
    assert out["regime"] == sol.regime == "multiple"
    assert out["half_angle_rad"] is None and out["edge_line_load_parameter"] is None
    assert out["load_parameter"] == pytest.approx(sol.load_parameter, rel=1e-12)
    assert out["horizontal_load_parameter"] == pytest.approx(
        sol.horizontal_load_parameter, rel=1e-12
    )
    assert out["horizontal_load_parameter"] > 0  # a cleat behind the axle pushes it forward
    assert len(out["zones_rad"]) == len(out["line_loads"]) == 2
    assert out["surface"]["cleat_position_m"] == pytest.approx(-0.05)


@pytest.mark.parametrize("method", ["report", "discrete"])
def test_contact_other_methods(capsys, method):
    out = run_json(capsys, "contact", *BASE, "--method", method, "--nodes", "2048")
    sol = solve_contact(FlatRoad(), A, INCH, 336.0, method=method, nodes=2048)
    assert out["method"] == method and out["nodes"] == 2048
    assert out["load_parameter"] == pytest.approx(sol.load_parameter, rel=1e-12)
    assert out["half_angle_rad"] == pytest.approx(sol.half_angle, rel=1e-12)
    if method == "report":
        assert out["line_loads"] == [] and out["edge_line_load_parameter"] is None
        # Eq. (16) at the calibration point: an 8 in patch
        assert out["patch_length_m"] == pytest.approx(8 * INCH, rel=2e-4)
    else:
        assert out["edge_line_load_parameter"] == pytest.approx(sol.edge_line_load, rel=1e-12)


def test_contact_profile_csv(capsys, tmp_path):
    x = np.linspace(-400.0, 400.0, 81)
    path = write_profile(tmp_path / "road.csv", x, np.zeros_like(x))
    out = run_json(capsys, "contact", *BASE, "--profile", str(path))
    sol = solve_contact(Profile.from_csv(path), A, INCH, 336.0)
    assert out["surface"] == {"type": "profile", "profile": str(path), "profile_points": 81}
    assert out["solver"] == "discrete" and out["nodes"] == 4096
    assert out["load_parameter"] == pytest.approx(sol.load_parameter, rel=1e-12)
    # a level profile is the flat road: the discretised answer is close to the semi-analytic one
    flat = solve_contact(FlatRoad(), A, INCH, 336.0)
    assert out["regime"] == "patch"
    assert out["load_parameter"] == pytest.approx(flat.load_parameter, rel=1e-3)
    assert out["edge_line_load_parameter"] == pytest.approx(flat.edge_line_load, rel=1e-2)


def test_contact_human_summary(capsys):
    code = main(["contact", *BASE, "--width", "15cm", "--thickness", "8mm", "--modulus", "2e8"])
    out = capsys.readouterr().out
    assert code == 0
    assert "patch" in out and "mm" in out and " in" in out and "N" in out
    assert "25.40 mm (1.0000 in)" in out
    assert "edge line load" in out and "load parameter F" in out


def test_contact_no_contact(capsys):
    out = run_json(capsys, "contact", "--radius", "14in", "--deflection", "0", "--K", "336")
    assert out["regime"] == "none" and out["zones_rad"] == [] and out["load_parameter"] == 0.0


BAD_PROFILES = {
    "decreasing": ("x [mm],elevation [mm]\n-500,0\n0,1\n-10,0\n500,0\n", "profile x"),
    "nan": ("x [mm],elevation [mm]\n-500,0\n0,nan\n500,0\n", "elevation"),
    "short": ("x [mm],elevation [mm]\n-50,0\n0,1\n50,0\n", "profile x range"),
    "no unit": ("x,elevation\n-500,0\n500,0\n", "column 'x'"),
}


@pytest.mark.parametrize(
    ("extra", "name"),
    [
        (["--surface", "drum", "--drum-radius", "0"], "--drum-radius"),
        (["--drum-radius", "-1m"], "--drum-radius"),
        (["--surface", "drum"], "--drum-radius"),
        (["--surface", "cleat", "--cleat-width", "2cm"], "--cleat-height"),
        (["--cleat-height", "1cm"], "--cleat-width"),
        (["--cleat-height", "1cm", "--cleat-width", "800mm"], "--cleat-width"),
        (["--cleat-height", "1cm", "--cleat-width", "5cm", "--cleat-position", "0.35m"], "width"),
        (["--cleat-height", "40cm", "--cleat-width", "1cm"], "--cleat-height"),
        (["--surface", "flat", "--drum-radius", "1m"], "--drum-radius"),
        (["--drum-radius", "1m", "--cleat-height", "1cm"], "--cleat-height"),
        (["--surface", "profile"], "--profile"),
        (["--profile", "no-such-file.csv"], "--profile"),
        (["--width", "15cm"], "--thickness"),
        (["--width", "15cm", "--thickness", "8mm"], "--modulus"),
        (["--width", "1m", "--thickness", "1m", "--modulus", "1GPa"], "--thickness"),
        (
            [
                "--surface",
                "cleat",
                "--cleat-height",
                "1cm",
                "--cleat-width",
                "2cm",
                "--nodes",
                "63",
            ],
            "--nodes",
        ),
        (["--plot", "figure.jpg"], "--plot"),
        (["--plot", "no/such/folder/figure.png"], "--plot"),
        (["--method", "magic"], "--method"),
        (["--drum-radius", "1psi"], "--drum-radius"),
    ],
)
def test_contact_bad_input_one_line(capsys, extra, name):
    assert status(["contact", *BASE, *extra]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1, err
    assert name in err
    assert "Traceback" not in err


@pytest.mark.parametrize("case", sorted(BAD_PROFILES))
def test_contact_bad_profile_one_line(capsys, tmp_path, case):
    content, name = BAD_PROFILES[case]
    path = tmp_path / "bad.csv"
    path.write_text(content)
    assert status(["contact", *BASE, "--profile", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1, err
    assert name in err and "--profile" in err and "bad.csv" in err


def test_contact_deflection_beyond_radius(capsys):
    assert status(["contact", "--radius", "14in", "--deflection", "15in", "--K", "336"]) == 2
    assert "--deflection" in capsys.readouterr().err


def test_solver_failure_exits_1(capsys, monkeypatch, tmp_path):
    import tireshell.contact
    import tireshell.loaddeflection

    def fail(*args, **kwargs):
        raise ContactSolverError("active-set iteration did not settle\nin 100 steps")

    monkeypatch.setattr(tireshell.contact, "solve_contact", fail)
    monkeypatch.setattr(tireshell.loaddeflection, "solve_contact", fail)
    assert status(["contact", *BASE]) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "did not settle in 100 steps" in err
    assert (
        status(
            [
                "load-deflection",
                *BASE[:2],
                *BASE[4:],
                "--max-deflection",
                "1in",
                "--out",
                str(tmp_path / "x.csv"),
            ]
        )
        == 1
    )
    assert "did not settle" in capsys.readouterr().err


# ----------------------------------------------------------------------------- load-deflection

LD = ["load-deflection", "--radius", "14.43in", "--K", "336"]


def test_load_deflection_csv_round_trip(capsys, tmp_path):
    out_csv = tmp_path / "curve.csv"
    out = run_json(capsys, *LD, "--max-deflection", "2in", "--points", "9", "--out", str(out_csv))
    h = np.linspace(0.0, 2 * INCH, 9)
    curve = load_deflection(h, A, 336.0)
    cols = read_table(
        out_csv,
        {
            "deflection": "length",
            "load_parameter": "dimensionless",
            "patch_length": "length",
            "geometric_length": "length",
            "regime_code": "dimensionless",
        },
    )
    np.testing.assert_allclose(cols["deflection"], h, rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(cols["load_parameter"], curve.load_parameter, rtol=1e-9)
    np.testing.assert_allclose(cols["patch_length"], curve.patch_length, rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(
        cols["geometric_length"], 2 * np.sqrt(h * (2 * A - h)), rtol=1e-9, atol=1e-15
    )
    assert cols["regime_code"].tolist() == [REGIME_CODES[r] for r in curve.regime]
    assert out_csv.read_text().splitlines()[0].startswith("deflection [mm],load_parameter [-]")
    assert "stiffness_parameter [1/m]" in out_csv.read_text().splitlines()[0]
    assert out["points"] == 9 and out["out"] == str(out_csv)
    assert out["regime"] == curve.regime and out["regime"][0] == "none"
    assert out["load_parameter"] == pytest.approx(curve.load_parameter.tolist(), rel=1e-12)
    assert out["load_N"] is None


def test_load_deflection_forces_and_list(capsys, tmp_path):
    out_csv = tmp_path / "curve.csv"
    dims = ["--width", "150mm", "--thickness", "8mm", "--modulus", "200MPa"]
    out = run_json(
        capsys, *LD, "--deflections", "5mm,10mm", "0.75in,1in", *dims, "--out", str(out_csv)
    )
    h = np.array([0.005, 0.01, 0.75 * INCH, INCH])
    scale = 0.15 * 2e8 * 0.008**3 / (12 * A**2)
    curve = load_deflection(h, A, 336.0)
    cols = read_table(out_csv, {"deflection": "length", "load": "force", "stiffness": "stiffness"})
    np.testing.assert_allclose(cols["deflection"], h, rtol=1e-9)
    np.testing.assert_allclose(cols["load"], curve.load(scale), rtol=1e-9)
    np.testing.assert_allclose(cols["stiffness"], curve.stiffness(scale), rtol=1e-9)
    assert out["load_N"] == pytest.approx(curve.load(scale).tolist(), rel=1e-12)
    assert out["load_scale_N"] == pytest.approx(scale, rel=1e-12)


def test_load_deflection_surface_and_method(capsys, tmp_path):
    out_csv = tmp_path / "drum.csv"
    out = run_json(
        capsys,
        *LD,
        "--deflections",
        "10mm,20mm,30mm",
        "--drum-radius",
        "0.85m",
        "--method",
        "discrete",
        "--nodes",
        "1024",
        "--out",
        str(out_csv),
    )
    curve = load_deflection([0.01, 0.02, 0.03], A, 336.0, Drum(0.85), "discrete", 1024)
    assert out["surface"]["type"] == "drum" and out["method"] == "discrete"
    assert out["load_parameter"] == pytest.approx(curve.load_parameter.tolist(), rel=1e-12)


def test_load_deflection_single_point_has_no_stiffness(capsys, tmp_path):
    out = run_json(capsys, *LD, "--deflections", "1in", "--out", str(tmp_path / "one.csv"))
    assert out["stiffness_parameter_per_m"] == [None]  # valid JSON, not NaN


def test_load_deflection_human_summary(capsys, tmp_path):
    code = main(
        [*LD, "--max-deflection", "2in", "--points", "30", "--out", str(tmp_path / "c.csv")]
    )
    out = capsys.readouterr().out
    assert code == 0
    assert "more rows in the file" in out and "wrote" in out and "point" in out


@pytest.mark.parametrize(
    ("extra", "name"),
    [
        (["--deflections", "10mm,5mm"], "--deflections"),
        (["--deflections", "10mm,15in"], "--deflections"),
        (["--deflections", "10mm", "--points", "3"], "--points"),
        (["--max-deflection", "1in", "--points", "1"], "--points"),
        (["--max-deflection", "0"], "--max-deflection"),
        (["--deflections", "10psi"], "--deflections"),
        (["--max-deflection", "1in", "--surface", "drum"], "--drum-radius"),
        (
            ["--max-deflection", "1in", "--cleat-width", "1m", "--cleat-height", "1cm"],
            "--cleat-width",
        ),
        (["--max-deflection", "1in", "--patch-plot", "p.gif"], "--patch-plot"),
        ([], "--max-deflection"),
    ],
)
def test_load_deflection_bad_input(capsys, tmp_path, extra, name):
    assert status([*LD, *extra, "--out", str(tmp_path / "c.csv")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1, err
    assert name in err and "Traceback" not in err
    assert not (tmp_path / "c.csv").exists()


def test_load_deflection_out_must_be_csv(capsys, tmp_path):
    assert status([*LD, "--max-deflection", "1in", "--out", str(tmp_path / "c.txt")]) == 2
    assert "--out" in capsys.readouterr().err


def test_load_from_foundation_modulus_matches_band(capsys: pytest.CaptureFixture[str]) -> None:
    # Eq. (17): E h^3 = 12 k a^3 / K, so --foundation-modulus gives the same force
    import json as _json

    from tireshell.cli import main as _main

    a, K, e, h = 0.3665, 336.0, 2.0e8, 0.008
    k = K * e * h**3 / (12 * a**3)
    common = [
        "contact",
        "--radius",
        str(a),
        "--deflection",
        "0.0254",
        "--K",
        str(K),
        "--width",
        "0.15",
        "--json",
    ]
    assert _main([*common, "--thickness", str(h), "--modulus", str(e)]) == 0
    by_band = _json.loads(capsys.readouterr().out)
    assert _main([*common, "--foundation-modulus", str(k)]) == 0
    by_foundation = _json.loads(capsys.readouterr().out)
    assert by_foundation["load_N"] == pytest.approx(by_band["load_N"], rel=1e-12)
    assert by_band["load_N"] == pytest.approx(
        0.15 * e * h**3 / (12 * a**2) * by_band["load_parameter"], rel=1e-12
    )


def test_calibrate_exact_and_load_scale(capsys: pytest.CaptureFixture[str], tmp_path) -> None:
    import json as _json

    from tireshell.cli import main as _main
    from tireshell.loaddeflection import exact_patch_length, load_deflection

    a, K = 0.3665, 800.0
    h = np.array([0.015, 0.02, 0.025, 0.03, 0.035])
    lengths = [exact_patch_length(x, a, K) for x in h]
    footprints = tmp_path / "fp.csv"
    footprints.write_text(
        "deflection [m],patch_length [m]\n"
        + "".join(f"{x:.17g},{y:.17g}\n" for x, y in zip(h, lengths, strict=True))
    )
    assert (
        _main(
            [
                "calibrate",
                "--radius",
                str(a),
                "--data",
                str(footprints),
                "--method",
                "exact",
                "--json",
            ]
        )
        == 0
    )
    assert _json.loads(capsys.readouterr().out)["K"] == pytest.approx(K, rel=1e-6)
    assert (
        _main(
            [
                "calibrate",
                "--radius",
                str(a),
                "--deflection",
                str(h[2]),
                "--patch-length",
                str(lengths[2]),
                "--method",
                "exact",
                "--json",
            ]
        )
        == 0
    )
    assert _json.loads(capsys.readouterr().out)["K"] == pytest.approx(K, rel=1e-6)

    scale = 120.0  # [N]
    loads = scale * load_deflection(h, a, K).load_parameter / 4.4482216152605  # lbf
    curve = tmp_path / "loads.csv"
    curve.write_text(
        "deflection [mm],load [lbf]\n"
        + "".join(f"{1e3 * x:.17g},{w:.17g}\n" for x, w in zip(h, loads, strict=True))
    )
    assert (
        _main(
            [
                "calibrate-load",
                "--radius",
                str(a),
                "--data",
                str(curve),
                "--K",
                str(K),
                "--width",
                "0.15",
                "--json",
            ]
        )
        == 0
    )
    out = _json.loads(capsys.readouterr().out)
    assert out["load_scale_N"] == pytest.approx(scale, rel=1e-9)
    assert out["E_h3_Nm"] == pytest.approx(12 * a**2 * scale / 0.15, rel=1e-9)
    assert _main(["calibrate-load", "--radius", str(a), "--data", str(curve), "--json"]) == 0
    free = _json.loads(capsys.readouterr().out)
    assert free["K"] == pytest.approx(K, rel=1e-4)
    assert free["load_scale_N"] == pytest.approx(scale, rel=1e-4)

    bad = tmp_path / "bad.csv"
    bad.write_text("deflection [mm],force [lbf]\n1,2\n2,4\n")
    assert _main(["calibrate-load", "--radius", str(a), "--data", str(bad)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "bad.csv" in err
