"""Calibration of K = kbar/alpha^2 from footprints (Section V of the report)."""

from __future__ import annotations

import functools
import math
import warnings

import mpmath
import numpy as np
import pytest
from scipy import optimize

from tireshell.common.errors import ParameterError
from tireshell.report import reference
from tireshell.report.calibration import (
    calibrate_K,
    fit_K,
    footprint_length_parameter,
    radius_for_K,
)
from tireshell.report.criterion import K_MAX, report_patch_end, report_patch_length

INCH = 0.0254


# --------------------------------------------------------------------------------------------
# Independent reference: Eq. (16) as printed, solved for K (it is linear in K) in 40 digits
# --------------------------------------------------------------------------------------------


def _bracket_mp(theta: mpmath.mpf) -> mpmath.mpf:
    """2(1 + sin^2)/cos^2 + (5 + 18 sin^2 + sin^4)/cos^4 of Eq. (16)."""
    s2, c2 = mpmath.sin(theta) ** 2, mpmath.cos(theta) ** 2
    return 2 * (1 + s2) / c2 + (5 + 18 * s2 + s2 * s2) / c2**2


def k_from_pair(radius: float, deflection: float, length: float) -> float:
    """K making Eq. (16) end the patch at road coordinate L/2 (x = a cos(theta0) tan(theta)).

    (1 + K) = (c0/c)(1 + K + B)  =>  K = (c0/c) B / (1 - c0/c) - 1.
    """
    with mpmath.workdps(40):
        h, L, a = (mpmath.mpf(x) for x in (deflection, length, radius))
        c0 = 1 - h / a
        theta = mpmath.atan(L / (2 * a * c0))
        ratio = c0 / mpmath.cos(theta)
        return float(ratio * _bracket_mp(theta) / (1 - ratio) - 1)


def half_angle_mp(ratio: float, K: float) -> float:
    """Root of the printed Eq. (16) in (0, theta0), by bisection in 40 digits."""
    with mpmath.workdps(40):
        r, k = mpmath.mpf(ratio), mpmath.mpf(K)
        c0 = 1 - r
        lo, hi = mpmath.mpf(0), mpmath.acos(c0)
        for _ in range(70):
            mid = (lo + hi) / 2
            if c0 / mpmath.cos(mid) * (1 + k + _bracket_mp(mid)) < 1 + k:
                lo = mid
            else:
                hi = mid
        return float((lo + hi) / 2)


# --------------------------------------------------------------------------------------------
# calibrate_K
# --------------------------------------------------------------------------------------------


def test_calibrate_K_against_printed_eq16() -> None:
    rng = np.random.default_rng(5)
    a = 14.0
    for _ in range(200):
        h = float(rng.uniform(0.01, 0.9)) * a
        chord = 2 * math.sqrt(h * (2 * a - h))
        L = float(rng.uniform(0.05, 0.99)) * chord
        try:
            K = calibrate_K(a, h, L)
        except ParameterError:
            assert k_from_pair(a, h, L) <= 0  # only when no positive K reproduces the pair
            continue
        assert K == pytest.approx(k_from_pair(a, h, L), rel=1e-10)


def test_calibrate_K_round_trip() -> None:
    a = 0.35
    for K in np.geomspace(0.2, 1e6, 25):
        rmin = 7 / (K + 8)
        ratios = np.linspace(rmin, 0.9, 12)[1:] if rmin < 0.9 else np.array([0.92, 0.95])
        h = ratios * a
        L = np.asarray(report_patch_length(a, h, K))
        np.testing.assert_allclose(np.asarray(calibrate_K(a, h, L)), K, rtol=1e-9)
    # and the other way: length -> K -> length
    h = np.linspace(0.01, 0.2, 30)
    chord = 2 * np.sqrt(h * (2 * a - h))
    for fraction in (0.3, 0.6, 0.9, 0.99):
        L = fraction * chord
        K = np.asarray(calibrate_K(a, h, L))
        ok = K > 0
        np.testing.assert_allclose(np.asarray(report_patch_length(a, h, K)), L, rtol=1e-11)
        assert ok.all()


def test_calibrate_K_zero_length_is_the_threshold() -> None:
    # L = 0: K such that H/a = 7/(K + 8) exactly
    for r in (0.01, 0.1, 0.5):
        assert calibrate_K(2.0, r * 2.0, 0.0) == pytest.approx(7 / r - 8, rel=1e-13)


def test_report_value_with_radius_14_in() -> None:
    # the docstring's 348.6 for a = 14.0 in is the printed Eq. (16) solved for K
    expected = k_from_pair(14.0, 1.0, 8.0)
    assert round(expected, 1) == 348.6
    assert calibrate_K(14.0, 1.0, 8.0) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("fraction", [1.0, 1.0001, 2.0])
def test_patch_not_shorter_than_chord_raises(fraction: float) -> None:
    a, h = 14.0, 1.0
    chord = 2 * math.sqrt(h * (2 * a - h))
    with pytest.raises(ParameterError, match="patch_length") as info:
        calibrate_K(a, h, fraction * chord)
    assert info.value.name == "patch_length"


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: calibrate_K(14.0, 0.0, 1.0), "deflection"),
        (lambda: calibrate_K(14.0, -1.0, 1.0), "deflection"),
        (lambda: calibrate_K(14.0, 14.0, 1.0), "deflection"),
        (lambda: calibrate_K(14.0, 1.0, -1.0), "patch_length"),
        (lambda: calibrate_K(14.0, 1.0, math.nan), "patch_length"),
        (lambda: calibrate_K(0.0, 1.0, 8.0), "radius"),
        (lambda: calibrate_K(14.0, 13.0, 0.1), "patch_length"),  # H/a > 7/8: K would be < 0
        (lambda: calibrate_K(14.0, np.array([1.0, 2.0]), np.array([8.0, 20.0])), "patch_length"),
    ],
)
def test_calibrate_K_invalid(call, name: str) -> None:
    with pytest.raises(ParameterError) as info:
        call()
    assert info.value.name == name


def test_calibrate_K_array_error_names_the_element() -> None:
    with pytest.raises(ParameterError) as info:
        calibrate_K(14.0, np.array([1.0, 2.0]), np.array([8.0, 20.0]))  # 20 > chord 14.4
    assert (info.value.name, info.value.where, info.value.value) == (
        "patch_length",
        "element 1",
        20.0,
    )
    assert "patch_length (element 1)" in str(info.value)


def test_calibrate_K_too_long_element_of_array_raises_parameter_error() -> None:
    with pytest.raises(ParameterError, match="patch_length"):
        calibrate_K(14.0, 1.0, np.array([8.0, 20.0]))


def test_calibrate_K_negative_K_error_reports_offending_value() -> None:
    with pytest.raises(ParameterError) as info:
        calibrate_K(14.0, np.array([1.0, 13.0]), np.array([8.0, 0.1]))
    assert info.value.value == 0.1


@pytest.mark.parametrize("shortfall", ["one ulp", "1e-12"])
def test_calibrate_K_just_below_chord_is_valid_or_raises(shortfall: str) -> None:
    chord = 2 * math.sqrt(27.0)
    L = float(np.nextafter(chord, 0.0)) if shortfall == "one ulp" else chord * (1 - 1e-12)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            K = calibrate_K(14.0, 1.0, L)
        except ParameterError:
            return
    assert math.isfinite(K)
    assert K <= K_MAX
    assert report_patch_length(14.0, 1.0, K) == pytest.approx(L, rel=1e-9)


# --------------------------------------------------------------------------------------------
# The report's 8:00-14 tire: K = 336 from (1.0 in, 8.0 in)
# --------------------------------------------------------------------------------------------


# Independent solutions in the radius, from the printed-Eq. (16) reference k_from_pair: for the
# (1.0 in, 8.0 in) pair K(a) falls from +inf at the radius whose chord equals the patch,
# a = (L^2/4 + H^2)/(2H) = 8.5 in, to a minimum, then rises again (like 7a/H).
PAIR_IN = (1.0, 8.0)
A_CHORD_IN = (PAIR_IN[1] ** 2 / 4 + PAIR_IN[0] ** 2) / (2 * PAIR_IN[0])


def _k_of_radius_in(a: float) -> float:
    return k_from_pair(a, *PAIR_IN)


@functools.cache
def _least_K_in() -> tuple[float, float]:
    """(radius, K) at the minimum of the reference K over the radius, by scipy's bounded search."""
    found = optimize.minimize_scalar(
        lambda log_a: _k_of_radius_in(math.exp(log_a)),
        bounds=(math.log(A_CHORD_IN * (1 + 1e-6)), math.log(1e4 * A_CHORD_IN)),
        method="bounded",
        options={"xatol": 1e-12},
    )
    return math.exp(found.x), float(found.fun)


def _reference_radii_in(K: float) -> tuple[float, float]:
    """Both radii [in] at which the reference gives K: on the falling and the rising branch."""
    a_least, _ = _least_K_in()

    def f(a: float) -> float:
        return _k_of_radius_in(a) - K

    small = optimize.brentq(f, A_CHORD_IN * (1 + 1e-12), a_least, xtol=1e-14, rtol=1e-15)
    large = optimize.brentq(f, a_least, 1e6 * A_CHORD_IN, xtol=1e-14, rtol=1e-15)
    return small, large


def test_psi_is_the_pound_force_per_square_inch() -> None:
    # international pound 0.45359237 kg, standard gravity 9.80665 m/s^2, inch 0.0254 m
    assert reference.PSI == pytest.approx(0.45359237 * 9.80665 / 0.0254**2, rel=1e-15)
    assert reference.INCH * 12 * 3 == pytest.approx(0.9144, rel=1e-15)  # the international yard


def test_stress_example_pressures_are_one_critical_pressure_parameter() -> None:
    """Section VI: p_i a^2/(E h^2) = 1 with a = 10 in, E = 1e5 psi gives p_i = E h^2/a^2."""
    a, E = reference.STRESS_EXAMPLE_RADIUS_IN, reference.STRESS_EXAMPLE_MODULUS_PSI
    for h2, p in zip(
        reference.STRESS_EXAMPLE_H2_IN2, reference.STRESS_EXAMPLE_PRESSURE_PSI, strict=True
    ):
        assert p * a**2 / (E * h2) == pytest.approx(reference.STRESS_EXAMPLE_PARAMETER, rel=1e-15)


def test_report_K_336_reproduced_with_auto_radius() -> None:
    a = reference.auto_radius()
    K = calibrate_K(a, reference.AUTO_DEFLECTION, reference.AUTO_PATCH_LENGTH)
    assert K == pytest.approx(reference.AUTO_K, rel=1e-10)
    assert k_from_pair(a, 1.0 * INCH, 8.0 * INCH) == pytest.approx(336.0, rel=1e-10)
    # forward: with K = 336 this radius gives an 8.0 in patch at 1.0 in deflection
    L = report_patch_length(a, reference.AUTO_DEFLECTION, reference.AUTO_K)
    assert L == pytest.approx(8.0 * INCH, rel=1e-10)
    L_mp = 2 * a * (1 - INCH / a) * math.tan(half_angle_mp(INCH / a, 336.0))
    assert L_mp == pytest.approx(8.0 * INCH, rel=1e-10)


def test_auto_radius_is_the_independent_root_and_near_the_published_diameter() -> None:
    a_ref, _ = _reference_radii_in(336.0)
    assert reference.auto_radius() / INCH == pytest.approx(a_ref, rel=1e-12)
    assert round(a_ref, 2) == 14.43  # the value quoted in the docstrings and the README
    diameter = 2 * a_ref
    low, high = (x / INCH for x in reference.AUTO_DIAMETER_RANGE)
    assert low < high
    # 2a = 28.86 in: just above the published overall diameter range of an 8.00-14 tire,
    # by about 0.16 in (0.6 %)
    assert diameter > high
    assert diameter - high < 0.2
    assert (diameter - high) / high < 0.01


def test_radius_for_K_is_unit_free() -> None:
    a_in = radius_for_K(1.0, 336.0, 8.0)
    assert a_in * INCH == pytest.approx(reference.auto_radius(), rel=1e-12)
    assert calibrate_K(a_in, 1.0, 8.0) == pytest.approx(336.0, rel=1e-10)
    # and in millimetres
    a_mm = radius_for_K(25.4, 336.0, 203.2)
    assert a_mm / 25.4 == pytest.approx(a_in, rel=1e-12)


def test_K_decreasing_in_radius_over_the_tire_range() -> None:
    """For the (1.0 in, 8.0 in) pair K falls with the radius assumed, over all tire radii."""
    a_least, _ = _least_K_in()
    assert 20.0 < a_least  # every tire radius (8.5-20 in) lies on the falling branch
    radii = np.linspace(A_CHORD_IN * 1.001, 20.0, 300)
    K = np.asarray(calibrate_K(radii, 1.0, 8.0))
    assert np.all(np.diff(K) < 0)
    ref = [_k_of_radius_in(a) for a in radii[::30]]
    np.testing.assert_allclose(K[::30], ref, rtol=1e-10)


def test_K_rises_again_for_large_radii() -> None:
    """Past the minimum the 8 in patch is a small part of the chord: K rises again like 7a/H.

    Linearising the printed Eq. (16) in the small patch angle (sec - 1 = v ~ L^2/(8 a^2 c0^2))
    gives K = (7 - 8r + 72 c0 v)/(r - c0 v) with r = H/a, so that
    K - (7a/H - 8) -> 7 L^2/(8 H^2) = 56, with a remainder of order H/a.
    """
    a_least, _ = _least_K_in()
    radii = np.array([0.75 * a_least, a_least, 1.25 * a_least, 2 * a_least, 1e3, 1e4, 1e5])
    K = np.asarray(calibrate_K(radii, 1.0, 8.0))
    ref = np.array([_k_of_radius_in(a) for a in radii])
    np.testing.assert_allclose(K, ref, rtol=1e-10)
    assert K[1] < K[0] and K[1] < K[2] < K[3] < K[4] < K[5] < K[6]
    remainder = K[4:] - (7 * radii[4:] - 8) - 7 * 8.0**2 / 8
    assert np.all(remainder > 0)
    # of order H/a: a tenfold radius divides it by ten (within 5 %)
    np.testing.assert_allclose(remainder[1:] / remainder[:-1], 0.1, rtol=0.05)


def test_radius_for_K_against_the_independent_roots() -> None:
    """radius_for_K is the root on the falling branch, the smaller of the two."""
    _, k_least = _least_K_in()
    for K in (1.001 * k_least, 290.0, 336.0, 400.0, 1.0e3, 1.0e4):
        small, large = _reference_radii_in(K)
        assert small < large
        a = radius_for_K(1.0, K, 8.0)
        assert a == pytest.approx(small, rel=1e-10)
        assert calibrate_K(a, 1.0, 8.0) == pytest.approx(K, rel=1e-10)
        # the other root is a genuine solution too, not the one returned
        assert calibrate_K(large, 1.0, 8.0) == pytest.approx(K, rel=1e-9)


def test_radius_for_K_unreachable_raises() -> None:
    """Below the least K over all radii (about 280 at a = 21.1 in) no radius reproduces it."""
    _, k_least = _least_K_in()
    for K in (100.0, k_least * (1 - 1e-6)):
        with pytest.raises(ParameterError, match="K") as info:
            radius_for_K(1.0, K, 8.0)
        assert info.value.name == "K"


# --------------------------------------------------------------------------------------------
# fit_K
# --------------------------------------------------------------------------------------------

A_FIT = 0.35
H_FIT = np.linspace(0.012, 0.04, 15)


def test_fit_K_noiseless_exact() -> None:
    for K in (3.0, 84.0, 300.0, 2.0e4):
        rmin = 7 / (K + 8)
        h = np.linspace(rmin + 0.02 * (0.9 - rmin), min(0.9, 5 * rmin), 9) * A_FIT
        L = np.asarray(report_patch_length(A_FIT, h, K))
        fit = fit_K(A_FIT, h, L)
        assert fit.K == pytest.approx(K, rel=1e-10)
        assert fit.n_points == h.size
        assert fit.rms_residual < 1e-12 * L.max()
        assert fit.K_stderr < 1e-8 * K


def test_fit_K_noisy_within_three_standard_errors() -> None:
    rng = np.random.default_rng(2024)
    K_true, sigma = 300.0, 2e-3
    L = np.asarray(report_patch_length(A_FIT, H_FIT, K_true))
    for _ in range(5):
        noisy = L + rng.normal(0, sigma, L.size)
        fit = fit_K(A_FIT, H_FIT, noisy)
        assert abs(fit.K - K_true) < 3 * fit.K_stderr
        assert fit.rms_residual == pytest.approx(sigma, rel=0.5)
        # least squares: no nearby K does better
        for dK in (-0.01, 0.01):
            worse = np.asarray(report_patch_length(A_FIT, H_FIT, fit.K * (1 + dK))) - noisy
            best = np.asarray(report_patch_length(A_FIT, H_FIT, fit.K)) - noisy
            assert np.sum(worse**2) > np.sum(best**2)


def test_fit_K_stderr_is_the_linearised_standard_error() -> None:
    """sqrt(s^2 / sum (dL/dK)^2) with dL/dK by a central difference of report_patch_length."""
    rng = np.random.default_rng(99)
    L = np.asarray(report_patch_length(A_FIT, H_FIT, 300.0)) + rng.normal(0, 2e-3, H_FIT.size)
    fit = fit_K(A_FIT, H_FIT, L)
    dK = 1e-4 * fit.K
    slope = (
        np.asarray(report_patch_length(A_FIT, H_FIT, fit.K + dK))
        - np.asarray(report_patch_length(A_FIT, H_FIT, fit.K - dK))
    ) / (2 * dK)
    res = np.asarray(report_patch_length(A_FIT, H_FIT, fit.K)) - L
    s2 = np.sum(res**2) / (H_FIT.size - 1)
    assert fit.K_stderr == pytest.approx(math.sqrt(s2 / np.sum(slope**2)), rel=1e-6)
    assert fit.rms_residual == pytest.approx(math.sqrt(np.mean(res**2)), rel=1e-9)


def test_fit_K_stderr_agrees_with_monte_carlo() -> None:
    rng = np.random.default_rng(31415)
    K_true, sigma, n = 300.0, 2e-3, 200
    L = np.asarray(report_patch_length(A_FIT, H_FIT, K_true))
    fits = [fit_K(A_FIT, H_FIT, L + rng.normal(0, sigma, L.size)) for _ in range(n)]
    Ks = np.array([f.K for f in fits])
    stderr = np.array([f.K_stderr for f in fits])
    assert abs(Ks.mean() - K_true) < 4 * Ks.std(ddof=1) / math.sqrt(n)
    assert np.mean(stderr) == pytest.approx(Ks.std(ddof=1), rel=0.3)


@pytest.mark.parametrize(
    ("h", "L", "name"),
    [
        ([0.02], [0.1], "deflections"),
        (0.02, 0.1, "deflections"),
        ([], [], "deflections"),
        ([0.02, 0.03], [0.1], "patch_lengths"),
        ([0.02, 0.03], [0.1, -0.2], "patch_lengths"),
        ([0.02, 0.4], [0.1, 0.2], "deflections"),
        ([[0.02, 0.03]], [[0.1, 0.12]], "patch_lengths"),
    ],
)
def test_fit_K_invalid(h, L, name: str) -> None:
    with pytest.raises(ParameterError) as info:
        fit_K(A_FIT, h, L)
    assert info.value.name == name


def test_fit_K_bad_radius() -> None:
    with pytest.raises(ParameterError, match="radius"):
        fit_K(0.0, [0.02, 0.03], [0.1, 0.12])


# --------------------------------------------------------------------------------------------
# Aircraft tire: Smiley and Horne's axes, K = 284 at H = 0.06 D
# --------------------------------------------------------------------------------------------


def test_aircraft_footprint_length_parameter_by_hand() -> None:
    value = footprint_length_parameter(0.06, 284.0)
    # H/D = 0.06 -> H/a = 0.12, cos(theta0) = 0.88; L/D = 2 a cos(theta0) tan(theta_e) / (2 a)
    expected = 0.88 * math.tan(half_angle_mp(0.12, 284.0))
    assert value == pytest.approx(expected, rel=1e-12)
    assert round(expected, 4) == 0.3709  # the docstring's value
    end = report_patch_end(0.12, 284.0)
    assert value == pytest.approx(0.88 * math.tan(end.half_angle), rel=1e-14)
    # shorter than the geometric chord over the diameter, sin(theta0) = sqrt(1 - 0.88^2)
    assert value < math.sqrt(1 - 0.88**2)


def test_footprint_length_parameter_is_dimensionless() -> None:
    d = np.array([0.01, 0.03, 0.06, 0.1, 0.2])
    for a in (0.3, 14.0):
        L = np.asarray(report_patch_length(a, 2 * d * a, 284.0))
        np.testing.assert_allclose(
            np.asarray(footprint_length_parameter(d, 284.0)), L / (2 * a), rtol=1e-12
        )


@pytest.mark.parametrize("bad", [-0.01, 0.5, 0.7, math.nan])
def test_footprint_length_parameter_invalid(bad: float) -> None:
    with pytest.raises(ParameterError, match="deflection"):
        footprint_length_parameter(bad, 284.0)
    with pytest.raises(ParameterError, match="K"):
        footprint_length_parameter(0.06, -1.0)


def test_fit_K_data_near_the_threshold() -> None:
    # small deflections: below K = 7a/H_max - 8 neither pair has a patch; the fit must not stop
    # in that flat region (it used to, blaming the data)
    a = 14.43
    h = np.array([0.1, 0.2])
    lengths = np.array([0.5, 1.0])
    fit = fit_K(a, h, lengths)
    assert fit.K > 7 * a / h.max() - 8
    cost = np.sum((np.asarray(report_patch_length(a, h, fit.K)) - lengths) ** 2)
    for k in fit.K * np.array([0.9, 0.97, 1.03, 1.1]):
        assert cost <= np.sum((np.asarray(report_patch_length(a, h, k)) - lengths) ** 2) + 1e-15
