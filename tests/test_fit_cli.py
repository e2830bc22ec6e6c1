"""``tireshell fit``: data files read by their columns, the fit in SI, the band at the nominal
load, errors named."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tireshell.cli import main
from tireshell.contact.solve import solve_contact

A = 14.43 * 0.0254


def status(argv: list[str]) -> int:
    try:
        return main(argv)
    except SystemExit as exc:
        return int(exc.code or 0)


def run_json(capsys, *argv: str) -> dict:
    code = main(["fit", *argv, "--json"])
    out, err = capsys.readouterr()
    assert code == 0, err
    return json.loads(out)


def test_the_example_files_give_back_their_band(capsys):
    # examples/inflated_*.csv: the exact solution for K = 336, S = 40, 60 lbf, rounded
    out = run_json(
        capsys, "--radius", "14.43in", "--data", "examples/inflated_footprints.csv",
        "--data", "examples/inflated_loads.csv", "--model", "inflated",
    )  # fmt: skip
    assert out["K"] == pytest.approx(336.0, abs=3 * out["K_stderr"])
    assert out["S"] == pytest.approx(40.0, abs=3 * out["S_stderr"])
    assert out["load_scale"] == pytest.approx(60 * 4.4482216, rel=2e-3)
    for key in ("vertical_stiffness_N_m", "contact_length_at_nominal_load_m", "rms_residuals"):
        assert key in out
    # the band at the nominal load (the largest measured, at H = 2 in) against the solver
    sol = solve_contact(A, out["deflection_at_nominal_load_m"], out["K"], S=out["S"])
    assert out["contact_length_at_nominal_load_m"] == pytest.approx(sol.patch_length, rel=1e-9)
    assert out["deflection_at_nominal_load_m"] == pytest.approx(2 * 0.0254, rel=2e-3)


def test_several_pressures_in_one_file(tmp_path, capsys):
    # one band, Lambda = 300 N, k(p) = 6e5 + (p - 2e5) Pa, b = 0.2 m, S = p a b/Lambda
    a, b, scale = 0.35, 0.2, 300.0
    rows = ["deflection [mm],load [N],pressure [kPa]"]
    for p in (1.5e5, 2.0e5, 2.5e5):
        K, S = (6e5 + (p - 2e5)) * a * b / scale, p * a * b / scale
        for h in (0.01, 0.02, 0.03, 0.04):
            rows.append(
                f"{h * 1e3},{scale * solve_contact(a, h, K, S=S).load_parameter!r},{p / 1e3}"
            )
    path = tmp_path / "loads.csv"
    path.write_text("\n".join(rows) + "\n")
    out = run_json(
        capsys, "--radius", "0.35m", "--width", "0.2m", "--data", str(path), "--model", "inflated"
    )
    assert out["load_scale"] == pytest.approx(scale, rel=1e-6)
    assert out["foundation_modulus"] == pytest.approx(6e5, rel=1e-6)
    assert out["foundation_pressure_slope"] == pytest.approx(1.0, rel=1e-5)
    assert out["reference_pressure_Pa"] == pytest.approx(2e5)


def test_an_unknown_table_and_no_data_are_named(tmp_path, capsys):
    path = tmp_path / "x.csv"
    path.write_text("speed [m/s],force [N]\n1,2\n")
    assert status(["fit", "--radius", "0.3m", "--data", str(path)]) == 2
    err = capsys.readouterr().err
    assert "--data" in err and "patch_length" in err
    assert status(["fit", "--radius", "0.3m"]) == 2
    assert "--data" in capsys.readouterr().err


def test_text_output(capsys):
    code = main(["fit", "--radius", "14.43in", "--data", "examples/inflated_loads.csv",
                 "--data", "examples/inflated_footprints.csv"])  # fmt: skip
    out = capsys.readouterr().out
    assert code == 0 and "N/m" in out and "+-" in out
    assert np.isfinite(float(out.split("K ")[1].split()[0]))


def test_the_plot_is_written(tmp_path, capsys):
    plot = tmp_path / "fit.svg"
    out = run_json(
        capsys, "--radius", "14.43in", "--data", "examples/inflated_loads.csv", "--plot", str(plot)
    )
    assert plot.stat().st_size > 0 and out["plot"] == str(plot)
