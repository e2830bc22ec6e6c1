"""Identification of the band (issue 9, point 4): parameters recovered from data made by the
solver with known values, at one and at several pressures, with and without scatter; the
frequencies' mass; what the data cannot identify; the band at a load."""

from __future__ import annotations

import numpy as np
import pytest

from tireshell.common.errors import ParameterError
from tireshell.contact.solve import solve_contact
from tireshell.dynamics.modes import natural_frequencies
from tireshell.fitting.identify import Measurements, band_at_load, fit_band

A, B = 0.35, 0.2
H = np.array([0.01, 0.015, 0.02, 0.03, 0.04])


def inflated_data(scale=300.0, k_ref=6.0e5, slope=1.0, pressures=(1.5e5, 2.0e5, 2.5e5)):
    """Footprints and loads of one band at several pressures: S = p a b/Lambda and
    K = k(p) a b/Lambda exactly (the hoop tension T = p b a)."""
    foot, load = [], []
    p_ref = float(np.mean(pressures))
    for p in pressures:
        K = (k_ref + slope * (p - p_ref)) * A * B / scale
        for h in H:
            s = solve_contact(A, h, K, S=p * A * B / scale)
            foot.append((h, s.patch_length, p))
            load.append((h, scale * s.load_parameter, p))
    return tuple(np.array(foot).T), tuple(np.array(load).T)


def test_one_band_at_several_pressures_is_recovered():
    foot, load = inflated_data()
    fit = fit_band(Measurements.of(A, width=B, footprints=foot, loads=load), "inflated")
    assert fit.values["load_scale"] == pytest.approx(300.0, rel=1e-7)
    assert fit.values["foundation_modulus"] == pytest.approx(6.0e5, rel=1e-7)
    assert fit.values["foundation_pressure_slope"] == pytest.approx(1.0, rel=1e-6)
    assert fit.warnings == ()
    # and the groups at another pressure follow exactly
    g = fit.groups(1.8e5)
    assert g.S == pytest.approx(1.8e5 * A * B / 300.0, rel=1e-7)


def test_the_report_model_cannot_follow_the_inflated_band():
    # without the tension the same data leave residuals far above the solver's rounding
    foot, load = inflated_data()
    fit = fit_band(Measurements.of(A, width=B, footprints=foot, loads=load), "report")
    assert fit.rms_residuals["loads"] > 1.0  # N, against ~1e-12 for the inflated model


def test_scatter_gives_standard_errors_that_cover_the_truth():
    foot, load = inflated_data()
    rng = np.random.default_rng(3)
    covered = 0
    seeds = 6
    for _ in range(seeds):
        noisy_load = (load[0], load[1] * (1 + rng.normal(0, 0.01, load[1].size)), load[2])
        fit = fit_band(
            Measurements.of(A, width=B, footprints=foot, loads=noisy_load),
            "inflated",
            scatter={"footprints": 1e-5},
        )
        e = fit.stderr["load_scale"]
        covered += abs(fit.values["load_scale"] - 300.0) < 3 * e
    assert covered >= seeds - 1  # 3 standard errors: 99.7 % each


def test_one_pressure_fits_the_groups():
    K, S, scale = 400.0, 30.0, 250.0
    sols = [solve_contact(A, h, K, S=S) for h in H]
    data = Measurements.of(
        A,
        footprints=(H, [s.patch_length for s in sols]),
        loads=(H, [scale * s.load_parameter for s in sols]),
    )
    fit = fit_band(data, "inflated")
    assert fit.values["K"] == pytest.approx(K, rel=1e-6)
    assert fit.values["S"] == pytest.approx(S, rel=1e-5)
    assert fit.values["load_scale"] == pytest.approx(scale, rel=1e-7)


def test_frequencies_give_the_mass_of_the_band():
    # omega_n^2 = Lambda lambda_n/(b m a^2): from a band of known rho h
    a, h, b, E, rho, k = 0.3, 0.01, 0.18, 2.0e8, 1100.0, 4.0e5
    K = 12 * k / E * (a / h) ** 3
    scale = b * E * h**3 / (12 * a * a)
    n = np.arange(0, 6)
    f = natural_frequencies(n, radius=a, thickness=h, modulus=E, density=rho, K=K)
    sols = [solve_contact(a, x, K) for x in H[:4]]
    data = Measurements.of(
        a, width=b, loads=(H[:4], [scale * s.load_parameter for s in sols]), frequencies=(n, f)
    )
    fit = fit_band(data, "report")
    assert fit.values["area_mass"] == pytest.approx(rho * h, rel=1e-6)
    assert fit.values["K"] == pytest.approx(K, rel=1e-6)


def test_what_the_data_cannot_identify_is_said():
    # loads in the point-contact regime only: F = (H/a)/G(0) is linear in H, which fixes
    # Lambda/G(0) and not K and Lambda apart
    small = np.array([0.001, 0.002, 0.003, 0.004])
    sols = [solve_contact(A, h, 5000.0) for h in small]
    data = Measurements.of(A, loads=(small, [300.0 * s.load_parameter for s in sols]))
    fit = fit_band(data, "report")
    assert any("K is not identified" in w for w in fit.warnings)
    assert any("load_scale is not identified" in w for w in fit.warnings)
    assert not np.isfinite(fit.stderr["K"])
    assert fit.to_dict()["K_stderr"] is None  # JSON: null


def test_the_band_at_a_load():
    K, scale = 336.0, 300.0
    fit = fit_band(
        Measurements.of(A, loads=(H, [scale * solve_contact(A, h, K).load_parameter for h in H])),
        "report",
        scatter={"loads": 1.0},
    )
    at = band_at_load(fit, 3000.0)
    sol = solve_contact(A, at["deflection_m"], K)
    assert scale * sol.load_parameter == pytest.approx(3000.0, rel=1e-6)
    # the tangent stiffness against a finite difference of two independent solves
    dh = 1e-3 * at["deflection_m"]
    up = solve_contact(A, at["deflection_m"] + dh, K).load_parameter
    down = solve_contact(A, at["deflection_m"] - dh, K).load_parameter
    assert at["vertical_stiffness_N_m"] == pytest.approx(scale * (up - down) / (2 * dh), rel=1e-4)
    assert at["contact_length_m"] == pytest.approx(sol.patch_length, rel=1e-9)


def test_bad_data_are_named():
    with pytest.raises(ParameterError, match="footprints"):
        Measurements.of(A, footprints=([0.01, 0.5], [0.1, 0.2]))
    with pytest.raises(ParameterError, match="width"):
        foot, load = inflated_data()
        fit_band(Measurements.of(A, footprints=foot, loads=load), "inflated")
    with pytest.raises(ParameterError, match="model"):
        fit_band(Measurements.of(A, loads=(H, H * 1e5)), "nonsense")


def _by_load(K: float, S: float, scale: float, loads):
    """Patch lengths and tangent stiffnesses of the band at loads, from independent solves:
    the deflection by bisection on the solver's load, the slope by a central difference."""
    lengths, slopes = [], []
    for w in loads:
        lo, hi = 1e-6, 0.5 * A
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            if scale * solve_contact(A, mid, K, S=S).load_parameter < w:
                lo = mid
            else:
                hi = mid
        h = 0.5 * (lo + hi)
        dh = 1e-4 * h
        up = solve_contact(A, h + dh, K, S=S).load_parameter
        down = solve_contact(A, h - dh, K, S=S).load_parameter
        slopes.append(scale * (up - down) / (2 * dh))
        lengths.append(solve_contact(A, h, K, S=S).patch_length)
    return np.array(lengths), np.array(slopes)


def test_footprints_and_stiffnesses_by_load_give_back_the_band():
    # what a property file gives at FNOMIN: lengths and dW/dH at loads, not the deflection
    K, S, scale = 3000.0, 40.0, 300.0
    loads = np.array([12e3, 15e3, 18e3, 21e3, 24e3])
    lengths, slopes = _by_load(K, S, scale, loads)
    data = Measurements.of(A, footprints_by_load=(loads, lengths), stiffnesses=(loads, slopes))
    fit = fit_band(data, "inflated")
    assert fit.values["K"] == pytest.approx(K, rel=1e-3)
    assert fit.values["S"] == pytest.approx(S, rel=1e-2)
    assert fit.values["load_scale"] == pytest.approx(scale, rel=1e-3)
    assert not fit.warnings
    at = band_at_load(fit, 18e3)
    assert at["vertical_stiffness_N_m"] == pytest.approx(slopes[2], rel=1e-3)
    assert at["contact_length_m"] == pytest.approx(lengths[2], rel=1e-3)


def test_a_load_of_zero_is_named():
    with pytest.raises(ParameterError, match="stiffnesses"):
        Measurements.of(A, stiffnesses=([0.0, 1e3], [1e5, 1e5]))
    with pytest.raises(ParameterError, match="footprints_by_load"):
        Measurements.of(A, footprints_by_load=([-1.0], [0.1]))
