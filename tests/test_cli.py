"""The command line: JSON keys and values, units at the boundary, one-line errors."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from tireshell import calibrate_K, report_patch_end
from tireshell.cli import main
from tireshell.report.reference import INCH, PSI


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, dict, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    payload = json.loads(out) if "--json" in argv and code == 0 else {}
    return code, payload, err


def test_patch_json_keys_and_values(capsys):
    code, out, _ = run(
        capsys, "patch", "--radius", "14.43in", "--deflection", "1in", "--K", "336", "--json"
    )
    assert code == 0
    for key in (
        "theta0_rad",
        "half_angle_rad",
        "patch_length_m",
        "geometric_length_m",
        "has_patch",
        "min_deflection_m",
    ):
        assert key in out
    a = 14.43 * INCH
    end = report_patch_end(INCH / a, 336.0)
    assert out["half_angle_rad"] == pytest.approx(end.half_angle, rel=1e-14)
    assert out["patch_length_m"] == pytest.approx(8.0 * INCH, rel=2e-4)
    assert out["min_deflection_m"] == pytest.approx(7 * a / 344, rel=1e-14)
    assert out["has_patch"] is True


def test_units_are_equivalent(capsys):
    _, inch, _ = run(
        capsys, "patch", "--radius", "14.43in", "--deflection", "25.4mm", "--K", "336", "--json"
    )
    _, si, _ = run(
        capsys,
        "patch",
        "--radius",
        str(14.43 * INCH),
        "--deflection",
        "0.0254",
        "--K",
        "336",
        "--json",
    )
    assert inch["patch_length_m"] == pytest.approx(si["patch_length_m"], rel=1e-12)


def test_patch_below_threshold_reports_no_patch(capsys):
    code, out, _ = run(
        capsys, "patch", "--radius", "14in", "--deflection", "0.2in", "--K", "336", "--json"
    )
    assert code == 0
    assert out["has_patch"] is False
    assert out["patch_length_m"] == 0.0
    assert out["min_deflection_m"] > 0.2 * INCH


def test_calibrate_single_and_data(capsys, tmp_path):
    code, out, _ = run(
        capsys,
        "calibrate",
        "--radius",
        "14in",
        "--deflection",
        "1in",
        "--patch-length",
        "8in",
        "--json",
    )
    assert code == 0
    assert out["K"] == pytest.approx(calibrate_K(14 * INCH, INCH, 8 * INCH), rel=1e-12)
    data = tmp_path / "fp.csv"
    data.write_text("deflection [in],patch_length [in]\n0.75,6.5\n1.0,8.0\n1.25,9.2\n1.5,10.3\n")
    code, out, _ = run(capsys, "calibrate", "--radius", "14.43in", "--data", str(data), "--json")
    assert code == 0
    assert 300 < out["K"] < 380
    assert 0 < out["K_stderr"] < 20


def test_stress_json(capsys):
    # the report's worked example, parameter 1 <=> cos^2(theta0) = 2/3
    a = 10.0
    h_defl = a * (1 - np.sqrt(2 / 3))
    code, out, _ = run(
        capsys,
        "stress",
        "--radius",
        "10in",
        "--thickness",
        f"{np.sqrt(0.1)}in",
        "--modulus",
        "1e5psi",
        "--deflection",
        f"{h_defl}in",
        "--pressure",
        "100psi",
        "--json",
    )
    assert code == 0
    assert out["critical_pressure_parameter"] == pytest.approx(1.0, rel=1e-12)
    assert out["critical_pressure_Pa"] == pytest.approx(100 * PSI, rel=1e-12)
    assert out["tension_margin_Pa"] == pytest.approx(0.0, abs=1e-6 * 100 * PSI * a / 0.3)


@pytest.mark.parametrize(
    ("argv", "name"),
    [
        (["patch", "--radius", "14in", "--deflection", "-1in", "--K", "336"], "--deflection"),
        (["patch", "--radius", "14in", "--deflection", "15in", "--K", "336"], "--deflection"),
        (["patch", "--radius", "14foo", "--deflection", "1in", "--K", "336"], "--radius"),
        (["patch", "--radius", "14psi", "--deflection", "1in", "--K", "336"], "--radius"),
        (["patch", "--radius", "14in", "--deflection", "1in", "--K", "-3"], "--K"),
        (["patch", "--radius", "0", "--deflection", "1in", "--K", "336"], "--radius"),
        (
            ["calibrate", "--radius", "14in", "--deflection", "1in", "--patch-length", "12in"],
            "--patch-length",
        ),
        (
            [
                "stress",
                "--radius",
                "10in",
                "--thickness",
                "11in",
                "--modulus",
                "1e5psi",
                "--deflection",
                "1in",
            ],
            "--thickness",
        ),
        (
            [
                "stress",
                "--radius",
                "10in",
                "--thickness",
                "1in",
                "--modulus",
                "1e5psi",
                "--deflection",
                "1in",
                "--pressure",
                "-1psi",
            ],
            "--pressure",
        ),
    ],
)
def test_bad_input_one_line(capsys, argv, name):
    assert exit_code(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert name in err  # the option, not the library parameter
    assert "Traceback" not in err


def exit_code(argv: list[str]) -> int:
    """Status of ``main``: argparse exits through SystemExit, the commands return it."""
    try:
        return main(argv)
    except SystemExit as exc:
        return int(exc.code or 0)


@pytest.mark.parametrize(
    "content",
    [
        "deflection,patch_length\n1,8\n2,12\n",  # no units
        "deflection [in],patch_length [in]\n1,8\n2,abc\n",  # non-numeric
        "deflection [in],patch_length [in]\n1,8\n2\n",  # ragged
        "deflection [in],patch [in]\n1,8\n2,12\n",  # wrong column
        "deflection [psi],patch_length [in]\n1,8\n2,12\n",  # wrong kind of unit
        "deflection [in],patch_length [in]\n",  # no data
    ],
)
def test_malformed_csv(capsys, tmp_path, content):
    data = tmp_path / "bad.csv"
    data.write_text(content)
    code = main(["calibrate", "--radius", "14in", "--data", str(data)])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert len(err.splitlines()) == 1
    assert "bad.csv" in err


def test_console_script_runs_as_module():
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "tireshell.cli",
            "patch",
            "--radius",
            "14in",
            "--deflection",
            "1in",
            "--K",
            "336",
            "--json",
        ],
        capture_output=True,
        text=True,
        check=True,
    )
    assert json.loads(proc.stdout)["has_patch"] is True


def test_reproduce_prints_report_and_writes_figures(capsys, tmp_path):
    pytest.importorskip("matplotlib")
    code = main(["reproduce", "--out", str(tmp_path / "figs")])
    out = capsys.readouterr().out
    assert code == 0
    assert "K = 336" in out and "14.430" in out and "100 psi" in out and "10 psi" in out
    written = sorted(p.name for p in (tmp_path / "figs").iterdir())
    assert len([n for n in written if n.endswith(".png")]) == 3
    assert len([n for n in written if n.endswith(".svg")]) == 3


def test_reproduce_json_exact_contact_rows(capsys, tmp_path):
    pytest.importorskip("matplotlib")
    code, out, _ = run(capsys, "reproduce", "--out", str(tmp_path / "figs"), "--json")
    assert code == 0
    table = out["exact_contact"]
    a, K = table["radius_m"], table["K"]
    assert K == 336.0 and a == pytest.approx(out["automotive_calibration"]["radius_for_report_K_m"])
    threshold = 7.0 * a / (K + 8.0)  # Eq. (16) has no root below H = 7a/(K+8)
    rows = table["rows"]
    point = [r for r in rows if r["regime"] == "point"]
    patch = [r for r in rows if r["regime"] == "patch"]
    assert point and patch and len(point) + len(patch) == len(rows)
    for r in point:
        # one line load carries the whole load; no edges
        assert r["point_load_parameter"] == pytest.approx(r["exact_load_parameter"], rel=1e-12)
        assert r["edge_line_load_parameter"] is None and r["exact_patch_length_m"] == 0.0
        # F = (H/a)/G(0) is linear in H in the point regime
        ratio = r["exact_load_parameter"] / r["deflection_m"]
        assert ratio == pytest.approx(point[0]["exact_load_parameter"] / point[0]["deflection_m"])
        if r["deflection_m"] < threshold:
            # below the threshold the report criterion gives the same point contact
            assert r["report_patch_length_m"] == 0.0
            assert r["report_load_parameter"] == pytest.approx(r["exact_load_parameter"])
    for r in patch:
        assert r["point_load_parameter"] is None
        assert 0.0 < r["edge_line_load_parameter"] < 0.5 * r["exact_load_parameter"]
        assert 0.0 < r["exact_patch_length_m"] < r["report_patch_length_m"]


def _without_matplotlib(monkeypatch: pytest.MonkeyPatch) -> None:
    """Make every import of matplotlib fail (the modules plots.base.require_matplotlib loads)."""
    for name in ("matplotlib", "matplotlib.backends.backend_agg", "matplotlib.figure"):
        monkeypatch.setitem(sys.modules, name, None)


def test_figures_without_matplotlib_says_so(capsys, tmp_path, monkeypatch):
    _without_matplotlib(monkeypatch)
    out = tmp_path / "figs"
    code = main(["figures", "--out", str(out)])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert len(err.splitlines()) == 1
    assert err.startswith("tireshell figures: error: ") and "matplotlib" in err
    assert "Traceback" not in err
    assert not out.exists()


def test_reproduce_without_matplotlib_skips_figures(capsys, tmp_path, monkeypatch):
    _without_matplotlib(monkeypatch)
    out = tmp_path / "figs"
    code = main(["reproduce", "--out", str(out)])
    text = capsys.readouterr().out
    assert code == 0
    assert "figures skipped: matplotlib is not installed" in text
    assert not out.exists()


def test_json_with_si_numbers_does_not_load_pint():
    # the text titles format lengths (pint); --json with bare SI numbers never builds them
    code = """
        import sys
        from tireshell.cli import main
        for argv in (
            ["patch", "--radius", "0.3665", "--deflection", "0.0254", "--K", "336"],
            ["stress", "--radius", "0.254", "--thickness", "0.008", "--modulus", "7e8",
             "--deflection", "0.0254"],
            ["calibrate", "--radius", "0.3665", "--deflection", "0.0254",
             "--patch-length", "0.2"],
        ):
            assert main([*argv, "--json"]) == 0
        assert "pint" not in sys.modules, "pint loaded for --json"
        main(["patch", "--radius", "0.3665", "--deflection", "0.0254", "--K", "336"])
        assert "pint" in sys.modules
        """
    subprocess.run([sys.executable, "-c", textwrap.dedent(code)], check=True, capture_output=True)
