"""``tireshell contact`` and ``tireshell load-deflection``: JSON against the Python API, units,
profile files, CSV round trips, one-line errors."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

from tireshell.band.operator import BandOperator
from tireshell.band.parameters import BandParameters
from tireshell.cli import main
from tireshell.cli.commands.load_deflection import REGIME_CODES
from tireshell.contact.loaddeflection import load_deflection
from tireshell.contact.solution import ContactSolverError
from tireshell.contact.solve import solve_contact
from tireshell.contact.surfaces import Cleat, Drum, FlatRoad
from tireshell.io.profiles import read_profile
from tireshell.io.tables import read_table
from tireshell.report.reference import INCH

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
    "point_load_parameter",
    "peak_pressure_parameter",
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


def series_G0(K: float, terms: int = 200_000) -> float:
    """The band's response to a unit line load under it, ``(1/2 pi) sum_n 1/Lhat(n)``."""
    m = np.arange(1, terms + 1, dtype=float)
    symbol = BandOperator(K).symbol
    return float((1.0 / symbol(0.0) + 2.0 * np.sum(1.0 / symbol(m))) / (2 * np.pi))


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
    sol = solve_contact(A, INCH, 336.0, FlatRoad())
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
    # in the patch the band follows the road, zeta = g = 1 - (1 - H/a) sec(theta), so the
    # pressure is L[g], largest at the centre; with g = H/a, d2g = -(1 - H/a) and
    # d4g = -5 (1 - H/a) at theta = 0, q(0) = (K + 8) H/a - 7 (zero at Eq. 16's threshold)
    assert out["peak_pressure_parameter"] == pytest.approx(344.0 * INCH / A - 7.0, rel=1e-9)
    assert out["point_load_parameter"] is None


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
    sol = solve_contact(A, INCH, 336.0, Drum(0.85))
    assert out["surface"] == {"type": "drum", "drum_radius_m": 0.85}
    assert out["regime"] == sol.regime == "point"
    assert out["half_angle_rad"] == 0.0
    assert out["edge_line_load_parameter"] is None
    assert out["load_parameter"] == pytest.approx(sol.load_parameter, rel=1e-12)
    assert len(out["line_loads"]) == 1
    # one line load P under the axle touches the drum at its top, where g(0) = H/a as on the
    # flat road: P G(0) = H/a, and no distributed pressure
    assert out["point_load_parameter"] == out["load_parameter"]
    assert out["point_load_parameter"] == pytest.approx(INCH / A / series_G0(336.0), rel=1e-9)
    assert out["peak_pressure_parameter"] == 0.0


def test_contact_flat_point_regime(capsys):
    # below Eq. (16)'s threshold 7a/(K+8) the exact contact is a point: F = (H/a)/G(0)
    point = ["--radius", "14.43in", "--deflection", "0.2in", "--K", "336"]
    out = run_json(capsys, "contact", *point)
    assert out["regime"] == "point" and out["edge_line_load_parameter"] is None
    expected = 0.2 * INCH / A / series_G0(336.0)
    assert out["point_load_parameter"] == pytest.approx(expected, rel=1e-9)
    assert out["load_parameter"] == pytest.approx(expected, rel=1e-9)
    assert out["patch_length_m"] == 0.0 and out["peak_pressure_parameter"] == 0.0
    # the report criterion gives the same point contact there (no patch, one line load)
    report = run_json(capsys, "contact", *point, "--method", "report")
    assert report["regime"] == "point" and len(report["line_loads"]) == 1
    assert report["point_load_parameter"] == pytest.approx(expected, rel=1e-9)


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
    sol = solve_contact(A, INCH, 336.0, Cleat(0.01, 0.04, -0.05, "round"), nodes=1024)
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
    sol = solve_contact(A, INCH, 336.0, FlatRoad(), method=method, nodes=2048)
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
    sol = solve_contact(A, INCH, 336.0, read_profile(path))
    assert out["surface"] == {"type": "profile", "profile": str(path), "profile_points": 81}
    assert out["solver"] == "discrete" and out["nodes"] == 4096
    assert out["load_parameter"] == pytest.approx(sol.load_parameter, rel=1e-12)
    # a level profile is the flat road: the discretised answer is close to the semi-analytic one
    flat = solve_contact(A, INCH, 336.0, FlatRoad())
    assert out["regime"] == "patch"
    assert out["load_parameter"] == pytest.approx(flat.load_parameter, rel=1e-3)
    assert out["edge_line_load_parameter"] == pytest.approx(flat.edge_line_load, rel=1e-2)


M_PER_IN = 0.0254  # exact, by definition of the inch
N_PER_LBF = 4.4482216152605  # exact: 0.45359237 kg x 9.80665 m/s^2


def text_rows(text: str) -> dict[str, list[str]]:
    """The ``label  value`` rows of a human summary, checking the one aligned value column."""
    rows: dict[str, list[str]] = {}
    starts = set()
    for line in text.splitlines()[1:]:
        match = re.fullmatch(r"  (\S(?:.*?\S)?) {2,}(\S.*)", line)
        if match:
            rows.setdefault(match[1], []).append(match[2])
            starts.add(match.start(2))
    assert len(starts) == 1, f"values not in one column:\n{text}"
    return rows


def number_pair(text: str, first: str, second: str) -> tuple[float, float]:
    """``1.2 first (3.4 second)`` -> (1.2, 3.4)."""
    main_part, _, paren = text.partition(" (")
    value, unit = main_part.split()
    other, other_unit = paren.rstrip(")").split()
    assert (unit, other_unit) == (first, second), text
    return float(value), float(other)


def test_contact_human_summary_shows_the_json_numbers_in_engineering_units(capsys):
    forces = ["--width", "15cm", "--thickness", "8mm", "--modulus", "2e8"]
    assert main(["contact", *BASE, *forces]) == 0
    rows = text_rows(capsys.readouterr().out)
    data = run_json(capsys, "contact", *BASE, *forces)
    # lengths: inches to 4 decimals and millimetres to 2, each the SI value converted
    for label, key in [
        ("radius", "radius_m"),
        ("deflection", "deflection_m"),
        ("patch length", "patch_length_m"),
        ("geometric chord", "geometric_length_m"),
    ]:
        (shown,) = rows[label]
        inches, mm = number_pair(shown, "in", "mm")
        assert inches == pytest.approx(data[key] / M_PER_IN, abs=5.1e-5)
        assert mm == pytest.approx(data[key] * 1000, abs=5.1e-3)
    assert number_pair(rows["radius"][0], "in", "mm")[0] == 14.43
    assert number_pair(rows["deflection"][0], "in", "mm") == (1.0, 25.4)
    # the chord is Fig. 3's 2 sqrt(H (2a - H)), not a copy of the JSON
    chord = 2 * np.sqrt(INCH * (2 * A - INCH))
    assert number_pair(rows["geometric chord"][0], "in", "mm")[1] == pytest.approx(
        chord * 1000, abs=5.1e-3
    )
    # forces in newtons and pounds-force; the load scale is b E h^3/(12 a^2)
    scale = 0.15 * 2e8 * 0.008**3 / (12 * A**2)
    for label, value in [
        ("load scale b E h^3/(12 a^2)", scale),
        ("load W", scale * data["load_parameter"]),
    ]:
        (shown,) = rows[label]
        newtons, lbf = number_pair(shown, "N", "lbf")
        assert newtons == pytest.approx(value, rel=1e-5)
        assert lbf == pytest.approx(value / N_PER_LBF, rel=1e-4)
    assert number_pair(rows["horizontal force"][0], "N", "lbf") == (0.0, 0.0)
    # dimensionless numbers and angles as in the JSON; a symmetric patch has two equal edges
    assert float(rows["load parameter F"][0]) == pytest.approx(data["load_parameter"], rel=1e-5)
    edge = data["edge_line_load_parameter"]
    assert float(rows["edge line load (each edge)"][0]) == pytest.approx(edge, rel=1e-5)
    assert float(rows["horizontal F (positive forward)"][0]) == 0.0
    (half_angle,) = rows["half-angle"]
    assert half_angle.endswith(" rad")
    assert float(half_angle[:-4]) == pytest.approx(data["half_angle_rad"], abs=5.1e-7)
    assert rows["regime"] == ["patch"]
    assert len(rows["line load"]) == 2
    for shown, load in zip(rows["line load"], data["line_loads"], strict=True):
        magnitude, _, where = shown.partition(" at theta = ")
        assert float(magnitude) == pytest.approx(edge, rel=1e-5)
        theta, _, x = where.partition(" rad, x = ")
        assert float(theta) == pytest.approx(load["theta_rad"], abs=5.1e-6)
        assert x.endswith(" mm") and float(x[:-3]) == pytest.approx(1000 * load["x_m"], abs=5.1e-3)
    # the zone in millimetres along the road and in radians, symmetric about the axle
    (zone,) = rows["contact zone"]
    numbers = [float(v) for v in re.findall(r"-?\d+\.\d+", zone)]
    (x0, x1), (t0, t1) = data["zones_road_m"][0], data["zones_rad"][0]
    np.testing.assert_allclose(numbers[:2], [1000 * x0, 1000 * x1], atol=5.1e-3)
    np.testing.assert_allclose(numbers[2:], [t0, t1], atol=5.1e-6)
    assert x0 == pytest.approx(-x1) and t0 == pytest.approx(-t1)
    (seconds,) = rows["solved in"]
    assert seconds.endswith(" ms") and float(seconds[:-3]) > 0.0
    assert "point load" not in rows  # a patch, not a point contact


def test_contact_human_summary_point_contact(capsys):
    # below the Eq. (16) threshold 7a/(K+8) = 0.294 in: one line load, no edge loads, no forces
    argv = ["contact", "--radius", "14.43in", "--deflection", "0.2in", "--K", "336"]
    assert main(argv) == 0
    rows = text_rows(capsys.readouterr().out)
    data = run_json(capsys, *argv)
    assert rows["regime"] == ["point"] and data["regime"] == "point"
    assert float(rows["point load"][0]) == pytest.approx(data["load_parameter"], rel=1e-5)
    assert number_pair(rows["patch length"][0], "in", "mm") == (0.0, 0.0)
    assert len(rows["line load"]) == 1
    for absent in ("edge line load (each edge)", "load W", "horizontal force"):
        assert absent not in rows


def test_contact_no_contact(capsys):
    out = run_json(capsys, "contact", "--radius", "14in", "--deflection", "0", "--K", "336")
    assert out["regime"] == "none" and out["zones_rad"] == [] and out["load_parameter"] == 0.0
    assert out["point_load_parameter"] is None and out["edge_line_load_parameter"] is None


@pytest.mark.parametrize("given", [["--thickness", "8mm"], ["--modulus", "2e8"]])
def test_contact_foundation_modulus_not_with_band_dimensions(capsys, given):
    # --foundation-modulus replaces --thickness/--modulus: the error names both options
    argv = ["contact", *BASE, "--width", "15cm", "--foundation-modulus", "1e5", *given]
    assert status(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1, err
    assert "--foundation-modulus" in err and given[0] in err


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


def test_solver_failure_exits_2_naming_the_options_to_change(capsys, monkeypatch, tmp_path):
    import tireshell.contact.solve

    def fail(*args, **kwargs):
        raise ContactSolverError("active-set iteration did not settle\nin 100 steps")

    # both solvers fail (the semi-analytic one falls back to the discretised one)
    monkeypatch.setattr(tireshell.contact.solve, "solve_semianalytic", fail)
    monkeypatch.setattr(tireshell.contact.solve, "solve_discrete", fail)
    assert status(["contact", *BASE]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "did not settle in 100 steps" in err
    assert "--nodes" in err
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
        == 2
    )
    assert "did not settle" in capsys.readouterr().err


def test_patch_plot_solver_failure_writes_nothing(capsys, monkeypatch, tmp_path):
    pytest.importorskip("matplotlib")
    import tireshell.contact.solve

    def fail(*args, **kwargs):
        raise ContactSolverError("active-set iteration did not settle\nin 100 steps")

    # the report curve solves; the exact one the patch plot needs fails
    monkeypatch.setattr(tireshell.contact.solve, "solve_semianalytic", fail)
    monkeypatch.setattr(tireshell.contact.solve, "solve_discrete", fail)
    out_csv, plot = tmp_path / "x.csv", tmp_path / "p.svg"
    argv = [*LD, "--method", "report", "--max-deflection", "1in", "--points", "5"]
    assert status([*argv, "--out", str(out_csv), "--patch-plot", str(plot)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "did not settle in 100 steps" in err
    # a command that fails writes none of its outputs, nor a temporary file
    assert sorted(tmp_path.iterdir()) == []


# ----------------------------------------------------------------------------- load-deflection

LD = ["load-deflection", "--radius", "14.43in", "--K", "336"]


def test_load_deflection_csv_round_trip(capsys, tmp_path):
    out_csv = tmp_path / "curve.csv"
    out = run_json(capsys, *LD, "--max-deflection", "2in", "--points", "9", "--out", str(out_csv))
    h = np.linspace(0.0, 2 * INCH, 9)
    curve = load_deflection(A, h, 336.0)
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
    curve = load_deflection(A, h, 336.0)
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
    curve = load_deflection(A, [0.01, 0.02, 0.03], 336.0, Drum(0.85), method="discrete", nodes=1024)
    assert out["surface"]["type"] == "drum" and out["method"] == "discrete"
    assert out["load_parameter"] == pytest.approx(curve.load_parameter.tolist(), rel=1e-12)


def test_load_deflection_single_point_has_no_stiffness(capsys, tmp_path):
    out = run_json(capsys, *LD, "--deflections", "1in", "--out", str(tmp_path / "one.csv"))
    assert out["stiffness_parameter_per_m"] == [None]  # valid JSON, not NaN


def table_rows(lines: list[str]) -> list[tuple[str, ...]]:
    """The rows ``H  load  patch  regime`` of the load-deflection summary."""
    row = re.compile(r"\s*(\S+)\s+(\S+)\s+(\S+)\s+(none|point|patch|multiple)")
    return [m.groups() for m in map(row.fullmatch, lines) if m]


def test_load_deflection_human_summary_shows_the_file_rows(capsys, tmp_path):
    out_csv = tmp_path / "c.csv"
    code = main([*LD, "--max-deflection", "2in", "--points", "30", "--out", str(out_csv)])
    lines = capsys.readouterr().out.splitlines()
    assert code == 0
    cols = read_table(
        out_csv,
        {
            "deflection": "length",
            "load_parameter": "dimensionless",
            "patch_length": "length",
            "regime_code": "dimensionless",
        },
    )
    # the title and the range in inches and millimetres, as the SI values converted
    radius = lines[0].split("radius ", 1)[1]
    assert number_pair(radius, "in", "mm") == (14.43, pytest.approx(A * 1000, abs=5.1e-3))
    span = lines[1].strip()
    assert span.startswith("30 deflections from ")
    low, high = span.removeprefix("30 deflections from ").split(" to ")
    assert number_pair(low, "in", "mm") == (0.0, 0.0)
    assert number_pair(high, "in", "mm") == (2.0, pytest.approx(50.8, abs=1e-9))
    # the rows shown are rows of the file, first and last included, 11 of 30
    table = table_rows(lines)
    assert len(table) == 11
    names = {code: name for name, code in REGIME_CODES.items()}
    h_mm = cols["deflection"] * 1000
    for h, f, patch, regime in table:
        (i,) = np.flatnonzero(np.abs(h_mm - float(h)) < 5.1e-4)
        assert float(f) == pytest.approx(cols["load_parameter"][i], rel=1e-5, abs=1e-12)
        assert float(patch) == pytest.approx(cols["patch_length"][i] * 1000, abs=5.1e-4)
        assert regime == names[int(cols["regime_code"][i])]
    assert float(table[0][0]) == 0.0 and float(table[-1][0]) == pytest.approx(50.8)
    assert {"none", "point", "patch"} <= {row[3] for row in table}
    assert f"  ({30 - 11} more rows in the file)" in lines
    assert lines[-1] == f"  wrote {out_csv}"


def test_load_deflection_human_summary_in_newtons(capsys, tmp_path):
    out_csv = tmp_path / "c.csv"
    dims = ["--width", "150mm", "--thickness", "8mm", "--modulus", "200MPa"]
    argv = [*LD, "--deflections", "5mm,10mm,1in", *dims, "--out", str(out_csv)]
    assert main(argv) == 0
    text = capsys.readouterr().out
    assert "load [N]" in text
    scale = 0.15 * 2e8 * 0.008**3 / (12 * A**2)
    curve = load_deflection(A, [0.005, 0.01, INCH], 336.0)
    table = table_rows(text.splitlines())
    np.testing.assert_allclose([float(r[0]) for r in table], [5.0, 10.0, 25.4], atol=5.1e-4)
    np.testing.assert_allclose(
        [float(r[1]) for r in table], scale * curve.load_parameter, rtol=1e-5
    )
    assert [r[3] for r in table] == curve.regime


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
    from tireshell.contact.calibration import exact_patch_length

    a, K = 0.3665, 800.0
    h = np.array([0.015, 0.02, 0.025, 0.03, 0.035])
    lengths = [exact_patch_length(a, x, K) for x in h]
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
    loads = scale * load_deflection(a, h, K).load_parameter / 4.4482216152605  # lbf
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
