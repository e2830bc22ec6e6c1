"""Calibration of K = kbar/alpha^2 from footprints (Section V of the report)."""

from __future__ import annotations

import math
import warnings

import mpmath
import numpy as np
import pytest

from tireshell import reference
from tireshell._validation import ParameterError
from tireshell.calibration import (
    calibrate_K,
    fit_K,
    footprint_length_parameter,
    radius_for_K,
)
from tireshell.patch import K_MAX, report_patch_end, report_patch_length

INCH = 0.0254


# --------------------------------------------------------------------------------------------
# Independent reference: Eq. (16) as printed, solved for K (it is linear in K) in 40 digits
# --------------------------------------------------------------------------------------------


def _bracket_mp(theta: mpmath.mpf) -> mpmath.mpf:
    """2(1 + sin^2)/cos^2 + (5 + 18 sin^2 + sin^4)/cos^4 of Eq. (16)."""
    s2, c2 = mpmath.sin(theta) ** 2, mpmath.cos(theta) ** 2
    return 2 * (1 + s2) / c2 + (5 + 18 * s2 + s2 * s2) / c2**2


def k_from_pair(deflection: float, length: float, radius: float) -> float:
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
            K = calibrate_K(h, L, a)
        except ParameterError:
            assert k_from_pair(h, L, a) <= 0  # only when no positive K reproduces the pair
            continue
        assert K == pytest.approx(k_from_pair(h, L, a), rel=1e-10)


def test_calibrate_K_round_trip() -> None:
    a = 0.35
    for K in np.geomspace(0.2, 1e6, 25):
        rmin = 7 / (K + 8)
        ratios = np.linspace(rmin, 0.9, 12)[1:] if rmin < 0.9 else np.array([0.92, 0.95])
        h = ratios * a
        L = np.asarray(report_patch_length(h, a, K))
        np.testing.assert_allclose(np.asarray(calibrate_K(h, L, a)), K, rtol=1e-9)
    # and the other way: length -> K -> length
    h = np.linspace(0.01, 0.2, 30)
    chord = 2 * np.sqrt(h * (2 * a - h))
    for fraction in (0.3, 0.6, 0.9, 0.99):
        L = fraction * chord
        K = np.asarray(calibrate_K(h, L, a))
        ok = K > 0
        np.testing.assert_allclose(np.asarray(report_patch_length(h, a, K)), L, rtol=1e-11)
        assert ok.all()


def test_calibrate_K_zero_length_is_the_threshold() -> None:
    # L = 0: K such that H/a = 7/(K + 8) exactly
    for r in (0.01, 0.1, 0.5):
        assert calibrate_K(r * 2.0, 0.0, 2.0) == pytest.approx(7 / r - 8, rel=1e-13)


def test_report_value_with_radius_14_in() -> None:
    # the docstring's 348.6 for a = 14.0 in, checked against the printed Eq. (16)
    assert calibrate_K(1.0, 8.0, 14.0) == pytest.approx(k_from_pair(1.0, 8.0, 14.0), rel=1e-12)
    assert round(calibrate_K(1.0, 8.0, 14.0), 1) == 348.6


@pytest.mark.parametrize("fraction", [1.0, 1.0001, 2.0])
def test_patch_not_shorter_than_chord_raises(fraction: float) -> None:
    a, h = 14.0, 1.0
    chord = 2 * math.sqrt(h * (2 * a - h))
    with pytest.raises(ParameterError, match="patch_length") as info:
        calibrate_K(h, fraction * chord, a)
    assert info.value.name == "patch_length"


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: calibrate_K(0.0, 1.0, 14.0), "deflection"),
        (lambda: calibrate_K(-1.0, 1.0, 14.0), "deflection"),
        (lambda: calibrate_K(14.0, 1.0, 14.0), "deflection"),
        (lambda: calibrate_K(1.0, -1.0, 14.0), "patch_length"),
        (lambda: calibrate_K(1.0, math.nan, 14.0), "patch_length"),
        (lambda: calibrate_K(1.0, 8.0, 0.0), "radius"),
        (lambda: calibrate_K(13.0, 0.1, 14.0), "patch_length"),  # H/a > 7/8: K would be < 0
        (lambda: calibrate_K(np.array([1.0, 2.0]), np.array([8.0, 20.0]), 14.0), "patch_length"),
    ],
)
def test_calibrate_K_invalid(call, name: str) -> None:
    with pytest.raises(ParameterError) as info:
        call()
    # array inputs name the element too: "patch_length (element 1)"
    assert info.value.name.split(" (element")[0] == name


def test_calibrate_K_too_long_element_of_array_raises_parameter_error() -> None:
    with pytest.raises(ParameterError, match="patch_length"):
        calibrate_K(1.0, np.array([8.0, 20.0]), 14.0)


def test_calibrate_K_negative_K_error_reports_offending_value() -> None:
    with pytest.raises(ParameterError) as info:
        calibrate_K(np.array([1.0, 13.0]), np.array([8.0, 0.1]), 14.0)
    assert info.value.value == 0.1


@pytest.mark.parametrize("shortfall", ["one ulp", "1e-12"])
def test_calibrate_K_just_below_chord_is_valid_or_raises(shortfall: str) -> None:
    chord = 2 * math.sqrt(27.0)
    L = float(np.nextafter(chord, 0.0)) if shortfall == "one ulp" else chord * (1 - 1e-12)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            K = calibrate_K(1.0, L, 14.0)
        except ParameterError:
            return
    assert math.isfinite(K)
    assert K <= K_MAX
    assert report_patch_length(1.0, 14.0, K) == pytest.approx(L, rel=1e-9)


# --------------------------------------------------------------------------------------------
# The report's 8:00-14 tire: K = 336 from (1.0 in, 8.0 in)
# --------------------------------------------------------------------------------------------


def test_reference_data_are_the_reports() -> None:
    assert reference.AUTO_DEFLECTION == pytest.approx(1.0 * INCH, rel=1e-15)
    assert reference.AUTO_PATCH_LENGTH == pytest.approx(8.0 * INCH, rel=1e-15)
    assert reference.AUTO_K == 336.0
    assert reference.AIRCRAFT_K == 284.0
    assert reference.AIRCRAFT_DEFLECTION_PARAMETER == 0.06
    assert reference.INCH == INCH


def test_report_K_336_reproduced_with_auto_radius() -> None:
    a = reference.auto_radius()
    K = calibrate_K(reference.AUTO_DEFLECTION, reference.AUTO_PATCH_LENGTH, a)
    assert K == pytest.approx(336.0, rel=1e-10)
    assert k_from_pair(1.0 * INCH, 8.0 * INCH, a) == pytest.approx(336.0, rel=1e-10)
    # forward: with K = 336 this radius gives an 8.0 in patch at 1.0 in deflection
    L = report_patch_length(reference.AUTO_DEFLECTION, a, 336.0)
    assert L == pytest.approx(8.0 * INCH, rel=1e-10)
    L_mp = 2 * a * (1 - INCH / a) * math.tan(half_angle_mp(INCH / a, 336.0))
    assert L_mp == pytest.approx(8.0 * INCH, rel=1e-10)


def test_auto_radius_value_and_published_diameter() -> None:
    a_in = reference.auto_radius() / INCH
    assert a_in == pytest.approx(14.43, abs=0.005)
    diameter = 2 * a_in
    low, high = (x / INCH for x in reference.AUTO_DIAMETER_RANGE)
    assert (low, high) == pytest.approx((27.6, 28.7))
    # 2a = 28.86 in: just above the published overall diameter range of an 8.00-14 tire,
    # by about 0.16 in (0.6 %)
    assert diameter > high
    assert diameter - high < 0.2
    assert (diameter - high) / high < 0.01


def test_radius_for_K_is_unit_free() -> None:
    a_in = radius_for_K(336.0, 1.0, 8.0)
    assert a_in * INCH == pytest.approx(reference.auto_radius(), rel=1e-12)
    assert calibrate_K(1.0, 8.0, a_in) == pytest.approx(336.0, rel=1e-10)


def test_K_decreasing_in_radius_over_the_tire_range() -> None:
    """For the (1.0 in, 8.0 in) pair K falls with the radius assumed, over all tire radii."""
    a_min = (8.0**2 / 4 + 1.0) / 2.0  # chord = patch: a = 8.5 in
    radii = np.linspace(a_min * 1.001, 20.0, 300)
    K = np.asarray(calibrate_K(1.0, 8.0, radii))
    assert np.all(np.diff(K) < 0)
    ref = [k_from_pair(1.0, 8.0, a) for a in radii[::30]]
    np.testing.assert_allclose(K[::30], ref, rtol=1e-10)


def test_K_is_not_monotone_in_radius_for_large_radii() -> None:
    """Past a ~ 21 in the 8 in patch is a small part of the chord: K rises again like 7a/H."""
    radii = np.array([16.0, 21.0, 26.0, 40.0, 1000.0])
    K = np.asarray(calibrate_K(1.0, 8.0, radii))
    ref = np.array([k_from_pair(1.0, 8.0, a) for a in radii])
    np.testing.assert_allclose(K, ref, rtol=1e-10)
    assert K[1] < K[0] and K[1] < K[2] < K[3] < K[4]
    assert K[-1] == pytest.approx(7 * 1000.0 - 8, rel=0.01)
    # so K = 336 is reached a second time, at a ~ 35.7 in (not the physical root)
    assert calibrate_K(1.0, 8.0, 35.7) == pytest.approx(336.0, rel=1e-3)


def test_radius_for_K_reachable_target() -> None:
    assert calibrate_K(1.0, 8.0, 17.57) == pytest.approx(290.0, rel=1e-3)
    a = radius_for_K(290.0, 1.0, 8.0)
    assert calibrate_K(1.0, 8.0, a) == pytest.approx(290.0, rel=1e-10)


def test_radius_for_K_unreachable_raises() -> None:
    with pytest.raises(ParameterError, match="K"):
        radius_for_K(100.0, 1.0, 8.0)  # below the minimum K (~280) over all radii


# --------------------------------------------------------------------------------------------
# fit_K
# --------------------------------------------------------------------------------------------

A_FIT = 0.35
H_FIT = np.linspace(0.012, 0.04, 15)


def test_fit_K_noiseless_exact() -> None:
    for K in (3.0, 84.0, 300.0, 2.0e4):
        rmin = 7 / (K + 8)
        h = np.linspace(rmin + 0.02 * (0.9 - rmin), min(0.9, 5 * rmin), 9) * A_FIT
        L = np.asarray(report_patch_length(h, A_FIT, K))
        fit = fit_K(h, L, A_FIT)
        assert fit.K == pytest.approx(K, rel=1e-10)
        assert fit.n_points == h.size
        assert fit.rms_residual < 1e-12 * L.max()
        assert fit.K_stderr < 1e-8 * K


def test_fit_K_noisy_within_three_standard_errors() -> None:
    rng = np.random.default_rng(2024)
    K_true, sigma = 300.0, 2e-3
    L = np.asarray(report_patch_length(H_FIT, A_FIT, K_true))
    for _ in range(5):
        noisy = L + rng.normal(0, sigma, L.size)
        fit = fit_K(H_FIT, noisy, A_FIT)
        assert abs(fit.K - K_true) < 3 * fit.K_stderr
        assert fit.rms_residual == pytest.approx(sigma, rel=0.5)
        # least squares: no nearby K does better
        for dK in (-0.01, 0.01):
            worse = np.asarray(report_patch_length(H_FIT, A_FIT, fit.K * (1 + dK))) - noisy
            best = np.asarray(report_patch_length(H_FIT, A_FIT, fit.K)) - noisy
            assert np.sum(worse**2) > np.sum(best**2)


def test_fit_K_stderr_is_the_linearised_standard_error() -> None:
    """sqrt(s^2 / sum (dL/dK)^2) with dL/dK by a central difference of report_patch_length."""
    rng = np.random.default_rng(99)
    L = np.asarray(report_patch_length(H_FIT, A_FIT, 300.0)) + rng.normal(0, 2e-3, H_FIT.size)
    fit = fit_K(H_FIT, L, A_FIT)
    dK = 1e-4 * fit.K
    slope = (
        np.asarray(report_patch_length(H_FIT, A_FIT, fit.K + dK))
        - np.asarray(report_patch_length(H_FIT, A_FIT, fit.K - dK))
    ) / (2 * dK)
    res = np.asarray(report_patch_length(H_FIT, A_FIT, fit.K)) - L
    s2 = np.sum(res**2) / (H_FIT.size - 1)
    assert fit.K_stderr == pytest.approx(math.sqrt(s2 / np.sum(slope**2)), rel=1e-6)
    assert fit.rms_residual == pytest.approx(math.sqrt(np.mean(res**2)), rel=1e-9)


def test_fit_K_stderr_agrees_with_monte_carlo() -> None:
    rng = np.random.default_rng(31415)
    K_true, sigma, n = 300.0, 2e-3, 200
    L = np.asarray(report_patch_length(H_FIT, A_FIT, K_true))
    fits = [fit_K(H_FIT, L + rng.normal(0, sigma, L.size), A_FIT) for _ in range(n)]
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
        fit_K(h, L, A_FIT)
    assert info.value.name.split(" ")[0] == name


def test_fit_K_bad_radius() -> None:
    with pytest.raises(ParameterError, match="radius"):
        fit_K([0.02, 0.03], [0.1, 0.12], 0.0)


# --------------------------------------------------------------------------------------------
# Aircraft tire: Smiley and Horne's axes, K = 284 at H = 0.06 D
# --------------------------------------------------------------------------------------------


def test_aircraft_footprint_length_parameter_by_hand() -> None:
    value = footprint_length_parameter(0.06, 284.0)
    # H/D = 0.06 -> H/a = 0.12, cos(theta0) = 0.88; L/D = 2 a cos(theta0) tan(theta_e) / (2 a)
    end = report_patch_end(0.12, 284.0)
    assert value == pytest.approx(0.88 * math.tan(end.half_angle), rel=1e-14)
    assert value == pytest.approx(0.88 * math.tan(half_angle_mp(0.12, 284.0)), rel=1e-12)
    assert round(value, 4) == 0.3709
    # shorter than the geometric chord over the diameter, sin(theta0) = sqrt(1 - 0.88^2)
    assert value < math.sqrt(1 - 0.88**2)


def test_footprint_length_parameter_is_dimensionless() -> None:
    d = np.array([0.01, 0.03, 0.06, 0.1, 0.2])
    for a in (0.3, 14.0):
        L = np.asarray(report_patch_length(2 * d * a, a, 284.0))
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
    fit = fit_K(h, lengths, a)
    assert fit.K > 7 * a / h.max() - 8
    cost = np.sum((np.asarray(report_patch_length(h, a, fit.K)) - lengths) ** 2)
    for k in fit.K * np.array([0.9, 0.97, 1.03, 1.1]):
        assert cost <= np.sum((np.asarray(report_patch_length(h, a, k)) - lengths) ** 2) + 1e-15
