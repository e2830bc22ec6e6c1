"""Joint calibration of K, the tension group S and the load scale (issue 8, point 1).

Checked against data manufactured by the solvers from known parameters: the semi-analytic
solution (recovered to rounding), the discretised one (an independent method: recovered to its
discretisation error, which shrinks with the grid), the band's own dimensions (the inflation
pressure given back), noise of known scatter (standard errors covering the truth at the normal
rates across seeds), and data that cannot identify S (refused or warned).
"""

from __future__ import annotations

import numpy as np
import pytest

from tireshell.band.groups import load_scale, tension_group
from tireshell.common.errors import ParameterError
from tireshell.contact.calibration import fit_K_exact
from tireshell.contact.solve import solve_contact
from tireshell.contact.surfaces import Cleat
from tireshell.contact.tension_fit import fit_K_and_tension

A = 0.35
H6 = np.linspace(0.02, 0.05, 6)


def _data(K, S, scale, h, **solver):
    sols = [solve_contact(A, float(x), K, S=S, **solver) for x in h]
    return (
        np.array([s.patch_length for s in sols]),
        scale * np.array([s.load_parameter for s in sols]),
    )


@pytest.mark.parametrize(
    ("K", "S", "scale"), [(400.0, 30.0, 250.0), (300.0, 0.0, 120.0), (300.0, 200.0, 80.0)]
)
def test_noise_free_data_are_fitted_back(K, S, scale):
    lengths, loads = _data(K, S, scale, H6)
    fit = fit_K_and_tension(A, H6, lengths, H6, loads)
    assert fit.K == pytest.approx(K, rel=1e-7)
    assert fit.S == pytest.approx(S, abs=1e-6 * (1.0 + S))
    assert fit.load_scale == pytest.approx(scale, rel=1e-7)
    assert fit.warning == "" and fit.n_footprints == fit.n_loads == 6


def test_data_of_the_discretised_solution_converge_to_the_parameters():
    # an independent method: the grid solution's error shrinks with the grid, so does the misfit
    misses = []
    for nodes in (4096, 16384):
        lengths, loads = _data(400.0, 30.0, 250.0, H6, method="discrete", nodes=nodes)
        fit = fit_K_and_tension(A, H6, lengths, H6, loads, patch_scatter=1e-4, load_scatter=0.1)
        misses.append(abs(fit.S - 30.0))
        assert fit.K == pytest.approx(400.0, rel=1e-3)
        assert fit.load_scale == pytest.approx(250.0, rel=1e-3)
    assert misses[1] < 0.5 * misses[0] and misses[0] < 0.05


def test_separate_deflections_and_the_inflation_pressure_given_back():
    # a band with dimensions: S and the load scale from a, h, E, b and p_i; the fit gives p_i
    a, h, e, b, p_i = A, 0.012, 2.0e8, 0.16, 2.0e5
    S = float(tension_group(a, h, e, p_i))
    scale = load_scale(a, b, thickness=h, modulus=e)
    hl, hw = np.array([0.02, 0.03, 0.04]), np.array([0.015, 0.025, 0.035, 0.045])
    lengths, _ = _data(500.0, S, scale, hl)
    _, loads = _data(500.0, S, scale, hw)
    fit = fit_K_and_tension(A, hl, lengths, hw, loads)
    assert fit.inflation_pressure(a, b) == pytest.approx(p_i, rel=1e-6)
    assert fit.modulus_thickness_cubed(a, b) == pytest.approx(e * h**3, rel=1e-6)


def test_with_S_fixed_at_the_joint_value_the_K_fit_agrees():
    # the joint optimum is stationary in K at its own S: the one-parameter fit finds it again
    # when the footprints are all the data (loads exact, so they do not pull on K)
    lengths, loads = _data(400.0, 30.0, 250.0, H6)
    rng = np.random.default_rng(7)
    noisy = lengths + 1e-4 * rng.standard_normal(6)
    fit = fit_K_and_tension(A, H6, noisy, H6, loads, load_scatter=1e-9)
    alone = fit_K_exact(A, H6, noisy, S=fit.S)
    assert alone.K == pytest.approx(fit.K, rel=1e-3)


def test_standard_errors_cover_the_truth_at_the_normal_rates():
    # known scatter: the errors of the linearised fit are normal; 1 and 2 standard errors
    # cover 68 % and 95 %.  20 seeds x 3 parameters; binomial bounds at 3 sigma or more
    K, S, scale = 400.0, 30.0, 250.0
    lengths, loads = _data(K, S, scale, H6)
    sl, sw = 1e-3, 0.01 * float(np.mean(loads))
    z = []
    for seed in range(20):
        rng = np.random.default_rng(seed)
        fit = fit_K_and_tension(
            A,
            H6,
            lengths + sl * rng.standard_normal(6),
            H6,
            loads + sw * rng.standard_normal(6),
            patch_scatter=sl,
            load_scatter=sw,
        )
        z.append(
            [
                (fit.K - K) / fit.K_stderr,
                (fit.S - S) / fit.S_stderr,
                (fit.load_scale - scale) / fit.load_scale_stderr,
            ]
        )
    z = np.abs(np.array(z))
    assert 0.50 <= np.mean(z < 1.0) <= 0.86
    assert np.mean(z < 2.0) >= 0.85
    assert np.all(np.mean(z < 2.0, axis=0) >= 0.75)


def test_estimated_scatter_gives_standard_errors_of_the_right_size():
    # scatter estimated from the residuals: z has about unit spread (more with few points)
    K, S, scale = 400.0, 30.0, 250.0
    h = np.linspace(0.02, 0.05, 8)
    lengths, loads = _data(K, S, scale, h)
    z, spread = [], []
    for seed in range(6):
        rng = np.random.default_rng(100 + seed)
        fit = fit_K_and_tension(
            A,
            h,
            lengths + 1e-3 * rng.standard_normal(8),
            h,
            loads * (1 + 0.01 * rng.standard_normal(8)),
        )
        z.append((fit.S - S) / fit.S_stderr)
        spread.append(fit.rms_patch_residual)
    assert 0.2 < float(np.sqrt(np.mean(np.square(z)))) < 2.0
    assert 0.5e-3 < float(np.mean(spread)) < 1.5e-3


def test_a_single_deflection_is_refused():
    lengths, loads = _data(400.0, 30.0, 250.0, [0.03])
    h = np.full(3, 0.03)
    with pytest.raises(ParameterError, match="single deflection"):
        fit_K_and_tension(A, h, np.full(3, lengths[0]), h, np.full(3, loads[0]))


def test_a_narrow_range_of_noisy_deflections_warns_that_S_is_not_identified():
    h = np.linspace(0.03, 0.034, 4)
    lengths, loads = _data(400.0, 0.0, 250.0, h)
    rng = np.random.default_rng(1)
    fit = fit_K_and_tension(
        A,
        h,
        lengths + 2e-3 * rng.standard_normal(4),
        h,
        loads * (1 + 0.02 * rng.standard_normal(4)),
    )
    assert "not identified" in fit.warning
    assert fit.S_stderr > max(abs(fit.S), np.sqrt(fit.K))
    payload = fit.to_dict()
    assert payload["tension_group_identified"] is False and payload["warning"] == fit.warning


@pytest.mark.parametrize(
    ("args", "kwargs", "name"),
    [
        ((H6[:2], [0.01, 0.02], H6[:2], [1.0, 2.0]), {}, "deflections"),  # 4 pairs in all
        ((H6, np.zeros(6), H6, np.arange(1.0, 7.0)), {}, "patch_lengths"),  # point contacts
        ((H6, np.ones(5), H6, np.arange(1.0, 7.0)), {}, "patch_lengths"),  # shapes
        ((H6, np.ones(6) * 0.05, H6, np.arange(6.0, 0.0, -1.0)), {}, "loads"),  # falling
        (
            (H6, np.ones(6) * 0.05, H6, np.arange(1.0, 7.0)),
            {"surface": Cleat(height=0.01, width=0.02)},
            "surface",
        ),
        ((H6, np.ones(6) * 0.05, H6, np.arange(1.0, 7.0)), {"load_scatter": -1.0}, "load_scatter"),
    ],
)
def test_bad_input_is_refused_naming_the_parameter(args, kwargs, name):
    with pytest.raises(ParameterError) as info:
        fit_K_and_tension(A, *args, **kwargs)
    assert info.value.name == name


def test_to_dict_keys_and_correlation():
    lengths, loads = _data(400.0, 30.0, 250.0, H6)
    rng = np.random.default_rng(3)
    fit = fit_K_and_tension(A, H6, lengths + 1e-3 * rng.standard_normal(6), H6, loads)
    out = fit.to_dict()
    for key in (
        "K",
        "K_stderr",
        "tension_group_S",
        "tension_group_S_stderr",
        "load_scale_N",
        "correlation_K_S",
        "rms_patch_residual_m",
        "rms_residual_N",
    ):
        assert np.isfinite(out[key])
    c = fit.correlation
    assert np.allclose(c, c.T) and np.allclose(np.diag(c), 1.0)
    assert np.all(np.linalg.eigvalsh(c) > 0.0) and out["correlation_K_S"] == c[0, 1]


# ---------------------------------------------------------------- tireshell calibrate


def _write(path, header, x, y):
    rows = zip(x, y, strict=True)
    path.write_text(header + "\n" + "".join(f"{float(a)!r},{float(b)!r}\n" for a, b in rows))
    return str(path)


def test_cli_fits_the_tension_group_as_the_library_does(capsys, tmp_path):
    import json

    from tireshell.cli import main

    lengths, loads = _data(400.0, 30.0, 250.0, H6)
    rng = np.random.default_rng(5)
    lengths = lengths + 1e-3 * rng.standard_normal(6)
    loads = loads * (1 + 0.01 * rng.standard_normal(6))
    lbf = 4.4482216152605
    fp = _write(tmp_path / "fp.csv", "deflection [mm],patch_length [m]", 1e3 * H6, lengths)
    ld = _write(tmp_path / "ld.csv", "deflection [m],load [lbf]", H6, loads / lbf)
    argv = ["calibrate", "--radius", "0.35", "--data", fp, "--loads", ld, "--fit-tension-group"]
    assert main([*argv, "--width", "0.16", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    fit = fit_K_and_tension(A, H6, lengths, H6, loads)
    for key in ("K", "K_stderr", "tension_group_S", "tension_group_S_stderr", "load_scale_N"):
        assert out[key] == pytest.approx(fit.to_dict()[key], rel=1e-6)
    assert out["correlation_K_S"] == pytest.approx(fit.correlation[0, 1], rel=1e-6)
    assert out["inflation_pressure_Pa"] == pytest.approx(
        fit.S * fit.load_scale / (A * 0.16), rel=1e-6
    )
    assert out["method"] == "exact" and out["warning"] is None
    # the existing behaviour is unchanged: without the flag, K alone with S = 0
    assert main(["calibrate", "--radius", "0.35", "--data", fp, "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["method"] == "report"


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--method", "report"], "--method"),
        (["--tension-group", "3"], "--tension-group"),
        (["--load-scatter", "-2lbf"], "--load-scatter"),
    ],
)
def test_cli_refuses_what_the_joint_fit_cannot_take(capsys, tmp_path, extra, message):
    from tireshell.cli import main

    lengths, loads = _data(400.0, 30.0, 250.0, H6)
    fp = _write(tmp_path / "fp.csv", "deflection [m],patch_length [m]", H6, lengths)
    ld = _write(tmp_path / "ld.csv", "deflection [m],load [N]", H6, loads)
    argv = ["calibrate", "--radius", "0.35", "--data", fp, "--loads", ld, "--fit-tension-group"]
    assert main([*argv, *extra]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.split(": error: ")[1].startswith(message)


def test_cli_names_the_file_and_line_of_a_bad_load_and_the_lone_loads_option(capsys, tmp_path):
    from tireshell.cli import main

    lengths, loads = _data(400.0, 30.0, 250.0, H6)
    loads[3] = 0.5 * loads[2]  # falls as the deflection grows: no band explains it
    fp = _write(tmp_path / "fp.csv", "deflection [m],patch_length [m]", H6, lengths)
    ld = _write(tmp_path / "ld.csv", "deflection [m],load [N]", H6, loads)
    argv = ["calibrate", "--radius", "0.35", "--data", fp, "--loads", ld]
    assert main([*argv, "--fit-tension-group"]) == 2
    err = capsys.readouterr().err
    assert "ld.csv" in err and "line 5" in err and "column 'load'" in err
    assert main(argv) == 2  # --loads without the flag
    assert "--fit-tension-group" in capsys.readouterr().err
