"""The inflated band in the static solvers (issue 8, point 1): contact with the tension group S.

``zeta'''' + (2 - S) zeta'' + (1 - S + K) zeta = q`` with ``S = 12 p_i a^3/(E h^3)``.  Checked
against things that can fail: the semi-analytic solution against the discretised one, the
point-contact load against the Green's function summed mode by mode, the limit ``S -> 0``
against the report's band, the operator applied spectrally to the band against the Fourier
coefficients of the pressure found, and the contact conditions.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from tireshell.cli import main
from tireshell.common.errors import ParameterError
from tireshell.contact.calibration import exact_patch_length, fit_K_exact, fit_load_scale
from tireshell.contact.limits import layer_K
from tireshell.contact.loaddeflection import load_deflection
from tireshell.contact.solve import solve_contact
from tireshell.contact.surfaces import Drum
from tireshell.report.calibration import calibrate_K, fit_K
from tireshell.report.criterion import (
    interior_pressure,
    min_deflection_ratio,
    report_patch_end,
    report_patch_length,
)

A, H, K = 0.3665, 0.0254, 336.0


def mode_sum_green_at_zero(K, S, modes=200_000):
    """``G(0) = (1/2 pi) sum_n 1/((n^2-1)^2 + S (n^2-1) + K)`` over all integers ``n``."""
    n = np.arange(1, modes, dtype=float)
    u = n * n - 1.0
    return (1.0 / (1.0 - S + K) + 2.0 * np.sum(1.0 / (u * u + S * u + K))) / (2.0 * np.pi)


@pytest.mark.parametrize("S", [-2.0, 20.0, 100.0])
@pytest.mark.parametrize("surface", [None, Drum(1.0)], ids=["flat", "drum"])
def test_semianalytic_and_discrete_agree_with_tension(S, surface):
    exact = solve_contact(A, H, K, surface, S=S)
    disc = solve_contact(A, H, K, surface, S=S, method="discrete", nodes=8192)
    assert exact.method == "exact"
    assert exact.regime == disc.regime
    assert disc.load_parameter == pytest.approx(exact.load_parameter, rel=2e-5)
    assert disc.half_angle == pytest.approx(exact.half_angle, abs=2 * 2 * np.pi / 8192)


@pytest.mark.parametrize("S", [0.0, 30.0, -10.0])
def test_point_load_is_gap_over_mode_sum_green(S):
    h = 0.002  # below the patch threshold: a single line load at theta = 0
    sol = solve_contact(A, h, K, S=S)
    assert sol.regime == "point"
    assert sol.load_parameter == pytest.approx((h / A) / mode_sum_green_at_zero(K, S), rel=1e-9)


@pytest.mark.parametrize("method", ["exact", "discrete", "report"])
def test_zero_tension_is_the_report_band(method):
    today = solve_contact(A, H, K, method=method)
    for S in (1e-9, -1e-9):
        near = solve_contact(A, H, K, method=method, S=S)
        assert near.load_parameter == pytest.approx(today.load_parameter, rel=1e-6)
        assert near.half_angle == pytest.approx(today.half_angle, rel=1e-5, abs=1e-9)


def test_tension_stiffens_the_band():
    """Hoop tension resists the flattening (every mode n >= 2 stiffer): at a fixed deflection
    the load grows with S and the patch shortens; an external pressure (S < 0) softens."""
    s_values = [-5.0, 0.0, 10.0, 50.0]
    sols = [solve_contact(A, H, K, S=S) for S in s_values]
    loads = [s.load_parameter for s in sols]
    assert np.all(np.diff(loads) > 0.0)
    patch = [s.half_angle for s in sols if s.regime == "patch"]
    assert np.all(np.diff(patch) < 0.0)
    # the same sign as the point-contact stiffness 1/G(0) from the mode sum
    stiffness = [1.0 / mode_sum_green_at_zero(K, S) for S in s_values]
    assert np.all(np.diff(stiffness) > 0.0)


def _fourier_of_pressure(sol, modes):
    """``q_hat(n) = (1/2 pi) int q cos(n theta)``, line loads included (q is symmetric)."""
    t, q = sol.pressure_theta, sol.pressure
    out = np.zeros(modes.size)
    if t.size > 1:
        out += np.trapezoid(q[None, :] * np.cos(modes[:, None] * t[None, :]), t, axis=1)
    for p in sol.line_loads:
        out += p.magnitude * np.cos(modes * p.theta)
    return out / (2.0 * np.pi)


@pytest.mark.parametrize("S", [-3.0, 25.0])
@pytest.mark.parametrize("surface", [None, Drum(1.0)], ids=["flat", "drum"])
def test_contact_with_tension_satisfies_the_conditions(S, surface):
    """The operator applied spectrally to ``zeta`` is the pressure found (mode by mode), which
    is compressive, and the band never enters the surface."""
    sol = solve_contact(A, H, K, surface, S=S)
    theta, zeta = sol.theta, sol.zeta
    gap = sol.problem.gap(theta)
    assert np.all(zeta >= np.where(np.isfinite(gap), gap, -np.inf) - 1e-12)
    assert np.min(sol.pressure, initial=0.0) >= 0.0
    assert all(p.magnitude >= 0.0 for p in sol.line_loads)
    # zeta samples start at -pi: shift the phase to theta = 0
    modes = np.arange(0, 40, dtype=float)
    coefficients = np.fft.rfft(zeta)[: modes.size] / zeta.size
    zeta_hat = (coefficients * np.exp(-1j * modes * theta[0])).real
    applied = sol.problem.operator.symbol(modes) * zeta_hat
    expected = _fourier_of_pressure(sol, modes)
    np.testing.assert_allclose(applied, expected, atol=1e-5 * np.max(np.abs(expected)))
    # away from the contact the band is free: zeta > g
    off = (np.abs(theta) > 1.5 * max(sol.half_angle, 0.01)) & np.isfinite(gap)
    assert np.all(zeta[off] > gap[off])


def test_load_deflection_with_tension():
    h = [0.005, 0.01, 0.02]
    curve = load_deflection(A, h, K, S=15.0)
    each = [solve_contact(A, x, K, S=15.0).load_parameter for x in h]
    np.testing.assert_allclose(curve.load_parameter, each, rtol=1e-12)
    assert curve.to_dict()["tension_group_S"] == 15.0
    assert np.all(curve.load_parameter > load_deflection(A, h, K).load_parameter)


def test_buckled_band_is_refused():
    # a soft foundation (K = 1): Levy's n = 2 buckles first, at S = -(9 + K)/3
    with pytest.raises(ParameterError, match=r"S = -3\.33"):
        solve_contact(A, H, 1.0, S=-10.0 / 3.0)
    solve_contact(A, H, 1.0, S=-10.0 / 3.0 + 0.05, method="discrete")  # short of it: solved
    # a stiff one (K = 336) buckles in n = 4 (u = 15) at S = -(225 + K)/15 = -37.4, long
    # before Levy's n = 2 (S = -115)
    with pytest.raises(ParameterError, match="S"):
        solve_contact(A, H, K, S=-(225.0 + K) / 15.0)
    assert solve_contact(A, H, K, S=-37.0).load_parameter > 0.0
    # tension past 1 + K leaves the breathing mode n = 0 without stiffness
    with pytest.raises(ParameterError, match="S"):
        load_deflection(A, [0.01], K, S=1.0 + K)
    with pytest.raises(ParameterError, match="S"):
        load_deflection(A, [0.01], K, S=float("nan"))


def test_json_names_the_tension_group():
    assert solve_contact(A, H, K, S=7.0).to_dict()["tension_group_S"] == 7.0
    assert solve_contact(A, H, K).to_dict()["tension_group_S"] == 0.0


# ---------------------------------------------------------------- the report criterion, Eq. (16)


def brute_force_patch_end(ratio, K, S, points=400_001):
    """First zero of ``q = L[zeta]`` on the shape (13), scanned on a fine grid of ``theta``
    (the whole intersection ``theta0`` when ``q`` stays positive on it)."""
    theta0 = np.arccos(1.0 - ratio)
    t = np.linspace(0.0, theta0, points)
    zeta = 1.0 - (1.0 - ratio) / np.cos(t)
    sec = 1.0 / np.cos(t)
    # d^2/dtheta^2 sec = sec (2 sec^2 - 1), d^4 sec = sec (24 sec^4 - 20 sec^2 + 1)
    d2 = -(1.0 - ratio) * sec * (2.0 * sec**2 - 1.0)
    d4 = -(1.0 - ratio) * sec * (24.0 * sec**4 - 20.0 * sec**2 + 1.0)
    q = d4 + (2.0 - S) * d2 + (1.0 - S + K) * zeta
    down = np.flatnonzero(q <= 0.0)
    return (t[down[0]] if down.size else theta0), q, t


@pytest.mark.parametrize(
    ("ratio", "K", "S"),
    [
        (0.07, 336.0, 0.0),
        (0.07, 336.0, 20.0),
        (0.05, 336.0, -30.0),
        (0.15, 336.0, -30.0),
        (0.02, 50.0, 10.0),
        (0.3, 336.0, 31.0),
        (0.01, 336.0, 20.0),
        (0.1, 5.0, 3.0),
    ],
)
def test_report_patch_end_with_tension_is_the_first_zero(ratio, K, S):
    end = report_patch_end(ratio, K, S)
    brute, q, t = brute_force_patch_end(ratio, K, S)
    step = t[1] - t[0]
    assert end.half_angle == pytest.approx(brute, abs=step)
    assert bool(end.has_patch) == (q[0] > 0.0)
    # the pressure of the solution is the holding pressure of the shape (13) on the patch
    np.testing.assert_allclose(
        interior_pressure(end.theta0, K, t[::50000], S), q[::50000], rtol=1e-9, atol=1e-9
    )
    inside = t < 0.9 * end.half_angle
    np.testing.assert_allclose(
        end.pressure(t[inside][::1000]), q[inside][::1000], rtol=1e-7, atol=1e-9 * np.max(q)
    )


def test_report_threshold_with_tension():
    """``H_min/a = (7 - S)/(8 + K - 2 S)``: a patch just above, none just below; none needed
    for ``S >= 7``."""
    for K, S in [(336.0, 0.0), (336.0, 5.0), (336.0, -20.0), (20.0, 2.0)]:
        h_min = min_deflection_ratio(K, S)
        assert h_min == pytest.approx((7.0 - S) / (8.0 + K - 2.0 * S), rel=1e-14)
        assert report_patch_end(h_min * (1 + 1e-9), K, S).has_patch
        assert not report_patch_end(h_min * (1 - 1e-9), K, S).has_patch
    assert min_deflection_ratio(336.0, 10.0) == 0.0
    assert report_patch_end(1e-6, 336.0, 10.0).has_patch


def test_report_criterion_refuses_a_tension_without_unique_root():
    with pytest.raises(ParameterError, match=r"S = 32(\.0)? .*min\(32, 12 \+ K/6\) = 32"):
        report_patch_end(0.05, 336.0, 32.0)
    with pytest.raises(ParameterError, match=r"min\(32, 12 \+ K/6\) = 20"):
        report_patch_end(0.05, 48.0, 20.0)
    with pytest.raises(ParameterError, match="S"):  # and a buckled band first of all
        report_patch_end(0.05, 336.0, -40.0)


@pytest.mark.parametrize("S", [-20.0, 20.0, 45.0])
def test_contact_report_method_with_tension(S):
    """On the flat road the contact's report method is Eq. (16): by the quintic while its root
    is unique, by the first zero of ``L[g]`` beyond (S = 45 > 32)."""
    ratio = H / A
    sol = solve_contact(A, H, K, method="report", S=S)
    brute, _, t = brute_force_patch_end(ratio, K, S)
    assert sol.half_angle == pytest.approx(brute, abs=2 * (t[1] - t[0]))
    if S < 32.0:
        assert sol.half_angle == pytest.approx(report_patch_end(ratio, K, S).half_angle, rel=1e-12)


# ---------------------------------------------------------------- calibration with S given


@pytest.mark.parametrize("S", [5.0, -20.0])
def test_fit_K_recovers_K_with_the_tension_given(S):
    h = np.array([0.05, 0.07, 0.09])
    lengths = report_patch_length(0.35, h, 300.0, S)
    assert calibrate_K(0.35, h, lengths, S) == pytest.approx(300.0, rel=1e-10)
    fit = fit_K(0.35, h, lengths, S=S)
    assert fit.K == pytest.approx(300.0, rel=1e-8)
    assert fit.to_dict()["tension_group_S"] == S
    # ignoring the tension misreads the same footprints
    assert abs(fit_K(0.35, h, lengths).K - 300.0) > 1.0


def test_fit_K_exact_and_load_scale_with_the_tension_given():
    S = 12.0
    h = np.array([0.02, 0.03, 0.04])
    lengths = [exact_patch_length(0.35, x, 400.0, None, S) for x in h]
    fit = fit_K_exact(0.35, h, lengths, S=S)
    assert fit.K == pytest.approx(400.0, rel=1e-6)
    assert fit.to_dict()["tension_group_S"] == S
    loads = 250.0 * load_deflection(0.35, h, 400.0, S=S).load_parameter
    given = fit_load_scale(0.35, h, loads, K=400.0, S=S)
    assert given.load_scale == pytest.approx(250.0, rel=1e-9)
    both = fit_load_scale(
        0.35,
        np.array([0.01, 0.02, 0.03, 0.04]),
        250.0 * load_deflection(0.35, [0.01, 0.02, 0.03, 0.04], 400.0, S=S).load_parameter,
        S=S,
    )
    assert both.K == pytest.approx(400.0, rel=1e-4)
    assert both.load_scale == pytest.approx(250.0, rel=1e-5)
    assert both.to_dict()["tension_group_S"] == S


def test_calibration_refuses_a_buckling_or_nonfinite_tension():
    h = np.array([0.05, 0.07])
    lengths = report_patch_length(0.35, h, 300.0)
    with pytest.raises(ParameterError, match="S"):
        fit_K(0.35, h, lengths, S=float("nan"))
    with pytest.raises(ParameterError, match="S"):
        fit_K_exact(0.35, h, lengths, S=float("inf"))
    with pytest.raises(ParameterError, match="S"):
        calibrate_K(0.35, h, lengths, S=40.0)  # no K leaves Eq. (16) a unique root


# ---------------------------------------------------------------- the command line

CLI_BASE = ["--radius", "0.3665", "--deflection", "0.0254", "--K", "336"]


def _status(argv):
    try:
        return main(argv)
    except SystemExit as exc:
        return int(exc.code or 0)


def _json(capsys, *argv):
    code = main([*argv, "--json"])
    out, err = capsys.readouterr()
    assert code == 0, err
    return json.loads(out)


def test_cli_contact_with_a_tension_group(capsys):
    out = _json(capsys, "contact", *CLI_BASE, "--tension-group", "20")
    assert out["tension_group_S"] == 20.0
    assert out["load_parameter"] == pytest.approx(
        solve_contact(A, H, K, S=20.0).load_parameter, rel=1e-12
    )
    assert _json(capsys, "contact", *CLI_BASE)["tension_group_S"] == 0.0


def test_cli_pressure_gives_the_tension_group(capsys):
    """S = 12 p_i a^3/(E h^3), with the units the options take."""
    p_i, h, E = 200e3, 5e-3, 10e9
    out = _json(
        capsys,
        "contact",
        *CLI_BASE,
        "--pressure",
        "200kPa",
        "--thickness",
        "5mm",
        "--modulus",
        "10GPa",
    )
    S = 12.0 * p_i * 0.3665**3 / (E * h**3)
    assert out["tension_group_S"] == pytest.approx(S, rel=1e-12)
    assert out["load_parameter"] == pytest.approx(
        solve_contact(A, H, K, S=S).load_parameter, rel=1e-12
    )
    # with --width the forces come too, from the same E h^3
    out = _json(
        capsys,
        "contact",
        *CLI_BASE,
        "--pressure",
        "200kPa",
        "--thickness",
        "5mm",
        "--modulus",
        "10GPa",
        "--width",
        "0.15",
    )
    assert out["load_N"] == pytest.approx(
        0.15 * E * h**3 / (12 * 0.3665**2) * out["load_parameter"], rel=1e-12
    )


@pytest.mark.parametrize(
    ("extra", "named"),
    [
        (["--tension-group", "-40"], "--tension-group"),  # n = 4 buckles at S = -37.4
        (["--tension-group", "337"], "--tension-group"),  # no breathing stiffness
        (["--pressure", "200kPa", "--thickness", "2mm", "--modulus", "1GPa"], "--pressure"),
        (["--pressure", "200kPa"], "--thickness"),
        (["--pressure", "200kPa", "--thickness", "5mm"], "--modulus"),
        (["--pressure", "-1kPa", "--thickness", "5mm", "--modulus", "1GPa"], "--pressure"),
        (
            [
                "--pressure",
                "1kPa",
                "--tension-group",
                "2",
                "--thickness",
                "5mm",
                "--modulus",
                "1GPa",
            ],
            "--pressure",
        ),
        (["--tension-group", "40", "--method", "report"], None),  # the jet scan: answered
    ],
)
def test_cli_inflation_errors_name_the_option(capsys, extra, named):
    code = _status(["contact", *CLI_BASE, *extra])
    err = capsys.readouterr().err
    if named is None:
        assert code == 0, err
        return
    assert code == 2
    assert err.count("\n") == 1 and "Traceback" not in err
    assert f"error: {named} = " in err


def test_cli_load_deflection_and_calibrate_with_tension(capsys, tmp_path):
    out = _json(
        capsys,
        "load-deflection",
        "--radius",
        "0.3665",
        "--K",
        "336",
        "--deflections",
        "0.01",
        "0.02",
        "--tension-group",
        "15",
        "--out",
        str(tmp_path / "c.csv"),
    )
    assert out["tension_group_S"] == 15.0
    np.testing.assert_allclose(
        out["load_parameter"], load_deflection(A, [0.01, 0.02], K, S=15.0).load_parameter
    )
    assert (
        _status(
            [
                "load-deflection",
                "--radius",
                "0.3665",
                "--K",
                "336",
                "--deflections",
                "0.01",
                "0.02",
                "--tension-group",
                "15",
                "--out",
                str(tmp_path / "d.csv"),
                "--patch-plot",
                str(tmp_path / "p.png"),
            ]
        )
        == 2
    )
    assert "--patch-plot" in capsys.readouterr().err
    length = float(report_patch_length(0.35, 0.05, 300.0, 5.0))
    cal = _json(
        capsys,
        "calibrate",
        "--radius",
        "0.35",
        "--deflection",
        "0.05",
        "--patch-length",
        repr(length),
        "--tension-group",
        "5",
    )
    assert cal["K"] == pytest.approx(300.0, rel=1e-9) and cal["tension_group_S"] == 5.0
    assert (
        _status(
            [
                "calibrate",
                "--radius",
                "0.35",
                "--deflection",
                "0.05",
                "--patch-length",
                repr(length),
                "--tension-group",
                "40",
            ]
        )
        == 2
    )
    assert "error: --tension-group = 40" in capsys.readouterr().err
    data = tmp_path / "data.csv"
    h = np.array([0.05, 0.07, 0.09])
    lengths = report_patch_length(0.35, h, 300.0, 5.0)
    rows = "".join(f"{float(x)!r},{float(y)!r}\n" for x, y in zip(h, lengths, strict=True))
    data.write_text("deflection [m],patch_length [m]\n" + rows)
    fit = _json(
        capsys, "calibrate", "--radius", "0.35", "--data", str(data), "--tension-group", "5"
    )
    assert fit["K"] == pytest.approx(300.0, rel=1e-8) and fit["tension_group_S"] == 5.0


@pytest.mark.parametrize(("K", "S"), [(336.0, 100.0), (336.0, 20.0), (336.0, -37.0), (1e4, 9e3)])
def test_boundary_layer_of_the_inflated_band(K, S):
    """The grid check counts the fastest free decay: the largest root of
    ``r^4 + (2 - S) r^2 + (1 - S + K)`` (``exp(r theta)`` in the free band), to the fourth."""
    roots = np.roots([1.0, 0.0, 2.0 - S, 0.0, 1.0 - S + K])
    assert layer_K(K, S) == pytest.approx(max(K, float(np.max(np.abs(roots))) ** 4), rel=1e-9)


def test_coarse_grid_refused_for_a_thin_tension_layer():
    solve_contact(A, H, K, method="discrete", nodes=256)  # enough for K = 336 alone
    with pytest.raises(ParameterError, match=r"nodes = 256 .*S = 100"):
        solve_contact(A, H, K, method="discrete", nodes=256, S=100.0)


def test_a_double_characteristic_root_falls_back_to_the_grid():
    # at S = 2 sqrt(K) the free-arc solutions coincide: the closed form steps aside, and the
    # discretised answer continues that of the neighbouring closed forms
    from tireshell.contact.solve import solve_contact

    at = solve_contact(0.3665, 0.0254, 400.0, S=40.0)
    near = solve_contact(0.3665, 0.0254, 400.0, S=39.9999)
    assert at.method == "discrete" and "double characteristic root" in at.note
    assert near.method == "exact"
    assert at.load_parameter == pytest.approx(near.load_parameter, rel=1e-4)
