"""``tireshell fit``: data files read by their columns, the fit in SI, the band at the nominal
load, errors named."""

from __future__ import annotations

import json

import numpy as np
import pytest
from scipy.optimize import brentq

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


def test_a_nominal_fit_reproduces_the_file_at_fnomin(capsys):
    # issue 9: VERTICAL_STIFFNESS and the MF contact length at FNOMIN within 2 %; the file's
    # numbers from `tireshell tir` (checked against hand computations in test_tir.py)
    assert main(["tir", "mf61", "--json"]) == 0
    derived = json.loads(capsys.readouterr().out)["derived"]
    out = run_json(capsys, "--tir", "mf61", "--range", "nominal")
    assert out["nominal_load_N"] == derived["nominal_load_N"]
    assert out["vertical_stiffness_N_m"] == pytest.approx(
        derived["vertical_stiffness_N_m"], rel=0.02
    )
    assert out["contact_length_at_nominal_load_m"] == pytest.approx(
        derived["contact_length_at_nominal_load_m"], rel=0.02
    )
    # the price: the band's curve stiffens (W ~ H^n, n > 1.10 of the MF curve at FNOMIN), so
    # with the same tangent its deflection there, n W/Cz, is larger than the file's
    assert out["deflection_at_nominal_load_m"] > 1.1 * derived["deflection_at_nominal_load_m"]
    assert set(out["rms_residuals"]) == {"stiffnesses", "footprints_by_load", "frequencies"}


def test_footprints_and_stiffnesses_by_load_from_csv(tmp_path, capsys):
    # a band K = 336, Lambda = 300 N: its patch lengths and dW/dH at four loads
    K, scale = 336.0, 300.0
    feet, stiff = ["load [lbf],patch_length [in]"], ["load [N],stiffness [kN/m]"]
    for w in (4000.0, 5000.0, 6000.0, 7000.0):
        h = brentq(lambda x, w=w: scale * solve_contact(A, x, K).load_parameter - w, 1e-4, 0.5 * A)
        dh = 1e-4 * h
        slope = (
            scale
            * (
                solve_contact(A, h + dh, K).load_parameter
                - solve_contact(A, h - dh, K).load_parameter
            )
            / (2 * dh)
        )
        feet.append(f"{w / 4.4482216152605!r},{solve_contact(A, h, K).patch_length / 0.0254!r}")
        stiff.append(f"{w!r},{slope / 1e3!r}")
    (tmp_path / "feet.csv").write_text("\n".join(feet) + "\n")
    (tmp_path / "stiff.csv").write_text("\n".join(stiff) + "\n")
    out = run_json(
        capsys, "--radius", "14.43in", "--data", str(tmp_path / "feet.csv"),
        "--data", str(tmp_path / "stiff.csv"),
    )  # fmt: skip
    assert out["K"] == pytest.approx(K, rel=1e-4)
    assert out["load_scale"] == pytest.approx(scale, rel=1e-4)
    assert out["nominal_load_N"] == pytest.approx(7000.0)  # the largest load given
