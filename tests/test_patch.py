"""The report's patch-end criterion on the flat road, Eq. (16)."""

from __future__ import annotations

import math
from fractions import Fraction

import mpmath
import numpy as np
import pytest
import sympy as sp
from scipy import optimize

from tireshell.band.geometry import theta0_from_deflection
from tireshell.band.operator import BandOperator
from tireshell.common.errors import ParameterError
from tireshell.report.criterion import (
    K_MAX,
    flat_road_polynomial,
    interior_pressure,
    min_deflection,
    min_deflection_ratio,
    report_patch_end,
    report_patch_length,
    taylor_at_one,
)
from tireshell.report.quintic import solve_quintic

# --------------------------------------------------------------------------------------------
# Independent reference: Eq. (16) exactly as printed, solved by bisection in 40 digits
# --------------------------------------------------------------------------------------------


def _eq16_mp(theta: mpmath.mpf, c0: mpmath.mpf, K: mpmath.mpf) -> mpmath.mpf:
    """Right-hand side minus left-hand side of the printed Eq. (16).

    (cos theta0/cos theta) [1 + K + 2(1 + sin^2)/cos^2 + (5 + 18 sin^2 + sin^4)/cos^4] - (1 + K)
    """
    s2 = mpmath.sin(theta) ** 2
    c = mpmath.cos(theta)
    c2 = c * c
    bracket = 1 + K + 2 * (1 + s2) / c2 + (5 + 18 * s2 + s2 * s2) / (c2 * c2)
    return c0 / c * bracket - (1 + K)


def reference_half_angle(ratio: float, K: float, iterations: int = 72) -> float:
    """Root of the printed Eq. (16) in (0, theta0) for the exact binary values of H/a and K.

    Returns 0.0 where the residual does not change sign on [0, theta0] (no root).
    """
    with mpmath.workdps(40):
        r, k = mpmath.mpf(ratio), mpmath.mpf(K)
        c0 = 1 - r  # Eq. (14): cos(theta0) = 1 - H/a
        lo, hi = mpmath.mpf(0), mpmath.acos(c0)
        f_lo = _eq16_mp(lo, c0, k)
        if f_lo >= 0:  # RHS already >= LHS at the centre: no root inside
            return 0.0
        assert _eq16_mp(hi, c0, k) > 0
        for _ in range(iterations):
            mid = (lo + hi) / 2
            if _eq16_mp(mid, c0, k) < 0:
                lo = mid
            else:
                hi = mid
        return float((lo + hi) / 2)


def _threshold(K: float) -> float:
    """H/a at which the printed Eq. (16) holds at theta = 0: (1 - H/a)(1 + K + 2 + 5) = 1 + K."""
    return 7.0 / (K + 8.0)


def _reference_cases() -> list[tuple[float, float]]:
    cases: list[tuple[float, float]] = []
    Ks = [0.1, 0.5, 1.0, 3.0, 10.0, 50.0, 284.0, 336.0, 1.0e3, 1.0e4, 1.0e5, 1.0e6]
    for K in Ks:
        rmin = _threshold(K)
        cases.append((rmin + 1e-10, K))  # 1e-10 above the threshold
        cases.append((rmin * (1 + 1e-6), K))
        for r in np.linspace(rmin, 0.95, 9)[1:]:
            cases.append((float(r), K))
    rng = np.random.default_rng(1616)
    for _ in range(80):
        K = float(10 ** rng.uniform(-1, 6))
        r = float(rng.uniform(_threshold(K), 0.95))
        cases.append((r, K))
    return cases


REFERENCE_CASES = _reference_cases()


def _k_for_half_angle_mp(ratio: float, theta: float) -> mpmath.mpf:
    """K for which the printed Eq. (16) ends the patch at ``theta``: Eq. (16) is linear in K.

    (1 + K)(1 - c0/c) = (c0/c) B(theta)  =>  K = (c0/c) B / (1 - c0/c) - 1.
    """
    with mpmath.workdps(40):
        t, c0 = mpmath.mpf(theta), 1 - mpmath.mpf(ratio)
        ratio_c = c0 / mpmath.cos(t)
        s2, c2 = mpmath.sin(t) ** 2, mpmath.cos(t) ** 2
        bracket = 2 * (1 + s2) / c2 + (5 + 18 * s2 + s2 * s2) / c2**2
        return ratio_c * bracket / (1 - ratio_c) - 1


# manufactured solutions: (H/a, patch-end angle as a fraction of theta0)
MANUFACTURED = [(0.01, 0.5), (1.0 / 14.0, 0.78), (0.12, 0.3), (0.3, 0.9), (0.6, 0.05), (0.9, 0.99)]


def test_reference_recovers_manufactured_patch_ends() -> None:
    """The bisection reference finds a chosen patch end, with K built from the printed Eq. (16)."""
    for ratio, fraction in MANUFACTURED:
        theta = fraction * math.acos(1 - ratio)
        K = float(_k_for_half_angle_mp(ratio, theta))
        assert K > 0
        assert reference_half_angle(ratio, K) == pytest.approx(theta, rel=1e-12)
    # no root below the threshold H/a = 7/(K + 8): 0.01 < 7/344
    assert reference_half_angle(0.01, 336.0) == 0.0


def test_report_patch_end_recovers_manufactured_patch_ends() -> None:
    ratios = np.array([c[0] for c in MANUFACTURED])
    thetas = np.array([f * math.acos(1 - r) for r, f in MANUFACTURED])
    Ks = np.array([float(_k_for_half_angle_mp(r, t)) for r, t in zip(ratios, thetas, strict=True)])
    end = report_patch_end(ratios, Ks)
    assert np.all(np.asarray(end.has_patch))
    np.testing.assert_allclose(np.asarray(end.half_angle), thetas, rtol=1e-12)


def test_report_patch_end_against_mpmath_eq16() -> None:
    r = np.array([c[0] for c in REFERENCE_CASES])
    K = np.array([c[1] for c in REFERENCE_CASES])
    end = report_patch_end(r, K)
    ref = np.array([reference_half_angle(ri, ki) for ri, ki in REFERENCE_CASES])
    assert np.all(np.asarray(end.has_patch))
    assert np.all(ref > 0)
    err = np.abs(np.asarray(end.half_angle) - ref)
    assert err.max() < 1e-12, (err.max(), REFERENCE_CASES[int(err.argmax())])
    # scalar path too
    for ri, ki, t in zip(r[:30], K[:30], ref[:30], strict=True):
        half = report_patch_end(float(ri), float(ki)).half_angle
        assert isinstance(half, float)
        assert abs(half - t) < 1e-12


def test_report_patch_end_relative_accuracy_near_threshold() -> None:
    """Just above the threshold the angle is tiny; it is still right to many digits."""
    for K in (1.0, 336.0, 1e4):
        for excess in (1e-12, 1e-10, 1e-8):
            r = _threshold(K) + excess
            half = report_patch_end(r, K).half_angle
            ref = reference_half_angle(r, K, iterations=120)
            assert half == pytest.approx(ref, rel=1e-9)


def test_patch_end_inside_geometric_intersection() -> None:
    r = np.array([c[0] for c in REFERENCE_CASES])
    K = np.array([c[1] for c in REFERENCE_CASES])
    end = report_patch_end(r, K)
    theta0 = np.arccos(1 - r)
    half = np.asarray(end.half_angle)
    assert np.all(half > 0)
    assert np.all(half < theta0)
    np.testing.assert_allclose(np.asarray(end.theta0), theta0, rtol=1e-12)


def test_patch_length_against_mpmath() -> None:
    a = 16.0  # a power of two, so that (ratio * a) / a == ratio exactly
    for ratio, K in REFERENCE_CASES[::7]:
        t = reference_half_angle(ratio, K)
        expected = 2 * a * (1 - ratio) * math.tan(t)  # road coordinate a cos(theta0) tan(theta)
        assert report_patch_length(a, ratio * a, K) == pytest.approx(expected, rel=1e-11)
        chord = 2 * math.sqrt(ratio * a * (2 * a - ratio * a))
        assert report_patch_length(a, ratio * a, K) < chord


def test_brentq_on_interior_pressure_agrees() -> None:
    rng = np.random.default_rng(77)
    for _ in range(60):
        K = float(10 ** rng.uniform(-1, 6))
        r = float(rng.uniform(1.5 * _threshold(K), 0.95)) if _threshold(K) < 0.6 else 0.95
        theta0 = math.acos(1 - r)
        root = optimize.brentq(
            lambda t, t0=theta0, k=K: interior_pressure(t0, k, t), 0.0, theta0, xtol=1e-15
        )
        assert abs(report_patch_end(r, K).half_angle - root) < 1e-10


def test_interior_pressure_is_the_printed_eq16_residual() -> None:
    """Eq. (16) as printed is q = 0 rearranged: (1 + K) - q equals its left-hand side."""
    rng = np.random.default_rng(12)
    theta0 = rng.uniform(0, 1.3, 200)
    theta = rng.uniform(-1, 1, 200) * theta0
    K = 10 ** rng.uniform(-1, 6, 200)
    s, c, c0 = np.sin(theta), np.cos(theta), np.cos(theta0)
    q = np.asarray(interior_pressure(theta0, K, theta))
    printed = c0 / c * (1 + K + 2 * (1 + s**2) / c**2 + (5 + 18 * s**2 + s**4) / c**4)
    np.testing.assert_allclose((1 + K) - q, printed, rtol=1e-12)


@pytest.mark.parametrize("K", [0.5, 336.0, 1.0e5])
def test_interior_pressure_is_the_band_operator_on_the_sympy_shape(K: float) -> None:
    """q = L[zeta] with the shape (13) differentiated by sympy, L the library's BandOperator."""
    th, t0 = sp.symbols("theta theta0", real=True)
    zeta = 1 - sp.cos(t0) / sp.cos(th)  # Eq. (13)
    q_expr = BandOperator(K).act(zeta, lambda f: sp.diff(f, th, 2))
    q_sympy = sp.lambdify((t0, th), q_expr, "mpmath")
    rng = np.random.default_rng(int(K))
    theta0 = rng.uniform(0, 1.3, 40)
    theta = rng.uniform(-1, 1, 40) * theta0
    q = np.asarray(interior_pressure(theta0, K, theta))
    with mpmath.workdps(30):
        ref = np.array([float(q_sympy(a, b)) for a, b in zip(theta0, theta, strict=True)])
    # q is a difference of terms of size (1 + K): compare on that scale
    assert np.all(np.abs(q - ref) <= 1e-13 * (1 + K + np.abs(ref)))


# --------------------------------------------------------------------------------------------
# The criterion as a polynomial in s = sec(theta) (flat_road_polynomial, taylor_at_one),
# derived here by sympy from the printed Eq. (16)
# --------------------------------------------------------------------------------------------

_S, _V, _K = sp.symbols("s v K", positive=True)


def _printed_lhs_over_cos_theta0() -> sp.Expr:
    """LHS of the printed Eq. (16) over cos(theta0), in s = sec(theta) (sin^2 = 1 - 1/s^2).

    Eq. (16): (cos theta0/cos theta)[1 + K + 2(1 + sin^2)/cos^2 + (5 + 18 sin^2 + sin^4)/cos^4]
    = 1 + K, so that q = (1 + K) - cos(theta0) * (this) is the pressure whose zero it is.
    """
    sin2 = 1 - 1 / _S**2
    return sp.expand(_S * (1 + _K + 2 * (1 + sin2) * _S**2 + (5 + 18 * sin2 + sin2**2) * _S**4))


def _coefficients(expr: sp.Expr, x: sp.Symbol, K: float) -> list[float]:
    """Coefficients of a polynomial in x at a numeric K, lowest power first."""
    poly = sp.Poly(sp.expand(expr.subs(_K, sp.Rational(K))), x)
    return [float(c) for c in reversed(poly.all_coeffs())]


def _padded(values: list[object], size: int, shape: tuple[int, ...] = ()) -> np.ndarray:
    out = np.zeros((size, *shape))
    for i, v in enumerate(values):
        out[i] = np.broadcast_to(np.asarray(v, dtype=float), shape)
    return out


@pytest.mark.parametrize("K", [0.0, 0.5, 1.0, 336.0, 284.0, 1.0e6, 2.0**40])
def test_flat_road_polynomial_is_the_printed_eq16(K: float) -> None:
    lhs = _printed_lhs_over_cos_theta0()
    expected = _coefficients(lhs, _S, K)
    assert lhs.is_polynomial(_S)  # the printed Eq. (16) is a polynomial equation in sec
    constant, m = flat_road_polynomial(BandOperator(K))
    assert float(constant) == 1.0 + K  # the right-hand side of Eq. (16)
    size = max(len(m), len(expected))
    np.testing.assert_array_equal(_padded(m, size), _padded(expected, size))


def test_flat_road_polynomial_broadcasts_over_K() -> None:
    Ks = np.array([0.5, 7.0, 336.0, 1e5])
    constant, m = flat_road_polynomial(BandOperator(Ks))
    lhs = _printed_lhs_over_cos_theta0()
    expected = [_coefficients(lhs, _S, float(k)) for k in Ks]
    size = max(len(m), *(len(e) for e in expected))
    got = _padded(m, size, Ks.shape)
    for j in range(Ks.size):
        np.testing.assert_array_equal(got[:, j], _padded(expected[j], size))
    np.testing.assert_array_equal(np.asarray(constant), 1.0 + Ks)


def test_flat_road_polynomial_evaluates_to_the_interior_pressure() -> None:
    """The polynomial and the jet route (interior_pressure) give the same q on the shape."""
    rng = np.random.default_rng(16)
    theta0 = rng.uniform(0, 1.3, 300)
    theta = rng.uniform(-1, 1, 300) * theta0
    for K in (0.5, 336.0, 1e6):
        constant, m = flat_road_polynomial(BandOperator(K))
        sec = 1 / np.cos(theta)
        q = float(constant) - np.cos(theta0) * sum(float(c) * sec**n for n, c in enumerate(m))
        ref = np.asarray(interior_pressure(theta0, K, theta))
        assert np.all(np.abs(q - ref) <= 1e-12 * (1 + K + np.abs(ref)))


def test_flat_road_polynomial_needs_a_symmetric_operator() -> None:
    class Convective(BandOperator):  # a first-derivative term: not symmetric
        @property
        def odd(self) -> tuple[float, ...]:
            return (1.0,)

    with pytest.raises(ParameterError) as info:
        flat_road_polynomial(Convective(336.0))
    assert info.value.name == "operator"


@pytest.mark.parametrize("K", [0.0, 0.5, 336.0, 1.0e6])
def test_taylor_at_one_of_the_printed_eq16(K: float) -> None:
    """M(1 + v) from sympy's expansion of the printed Eq. (16); all v-coefficients positive."""
    lhs = _printed_lhs_over_cos_theta0()
    expected = _coefficients(lhs.subs(_S, 1 + _V), _V, K)
    _, m = flat_road_polynomial(BandOperator(K))
    got = taylor_at_one(m)
    size = max(len(got), len(expected))
    np.testing.assert_array_equal(_padded(got, size), _padded(expected, size))
    # Q(v) = M(1 + v) - M(1) increasing and convex on v >= 0 (unique patch end): the
    # coefficients of v^1..v^5 are positive
    assert all(float(c) > 0 for c in got[1:6])
    assert all(float(c) == 0 for c in got[6:])


def test_threshold_from_the_printed_eq16_at_the_centre() -> None:
    """At theta = 0 (s = 1) Eq. (16) gives cos(theta0) = (1 + K)/M(1): H_min/a = 1 - that."""
    c0 = sp.Symbol("c0", positive=True)
    (c0_min,) = sp.solve(sp.Eq(c0 * _printed_lhs_over_cos_theta0().subs(_S, 1), 1 + _K), c0)
    threshold = sp.simplify(1 - c0_min)
    assert sp.simplify(threshold - 7 / (_K + 8)) == 0
    for K in (0.1, 6.0, 336.0, 1e6, K_MAX):
        expected = float(threshold.subs(_K, sp.Float(K, 30)))
        assert min_deflection_ratio(K) == pytest.approx(expected, rel=2e-16)


def test_taylor_at_one_against_sympy_for_general_polynomials() -> None:
    rng = np.random.default_rng(4)
    for degree in range(8):
        ints = [int(c) for c in rng.integers(-50, 50, degree + 1)]
        expected = sp.Poly(sum(c * (1 + _V) ** n for n, c in enumerate(ints)), _V)
        want = [float(c) for c in reversed(expected.all_coeffs())]
        got = [float(c) for c in taylor_at_one([float(c) for c in ints])]
        size = max(len(got), len(want))
        np.testing.assert_array_equal(_padded(got, size), _padded(want, size))
    # array-valued coefficients (one polynomial per element), mixed with scalars
    m = [np.array([1.0, -2.0]), 3.0, 0.0, np.array([0.5, 4.0])]
    got = _padded(taylor_at_one(m), 4, (2,))
    for j in range(2):
        ints = [float(np.broadcast_to(c, (2,))[j]) for c in m]
        poly = sp.Poly(sum(sp.nsimplify(c) * (1 + _V) ** n for n, c in enumerate(ints)), _V)
        want = [float(c) for c in reversed(poly.all_coeffs())]
        np.testing.assert_array_equal(got[:, j], _padded(want, 4))


# --------------------------------------------------------------------------------------------
# Threshold H/a = 7/(K + 8)
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("K", [0.1, 1.0, 6.0, 100.0, 336.0, 1.0e4, 1.0e6])
def test_centre_pressure_vanishes_at_threshold(K: float) -> None:
    rmin = _threshold(K)
    q0 = interior_pressure(math.acos(1 - rmin), K, 0.0)
    assert abs(q0) < 1e-13 * (K + 8)
    # the printed Eq. (16) at theta = 0: q(0) = (1 + K) - cos(theta0)(1 + K + 2 + 5)
    for factor in (1 - 1e-6, 1 + 1e-6):
        r = rmin * factor
        t0 = float(theta0_from_deflection(1.0, r))
        assert interior_pressure(t0, K, 0.0) == pytest.approx((1 + K) * r - 7 * (1 - r), rel=1e-6)
    below = interior_pressure(math.acos(1 - rmin * (1 - 1e-6)), K, 0.0)
    above = interior_pressure(math.acos(1 - rmin * (1 + 1e-6)), K, 0.0)
    assert below < 0 < above


@pytest.mark.parametrize("K", [0.1, 2.0, 336.0, 1.0e6])
def test_no_patch_below_threshold(K: float) -> None:
    rmin = _threshold(K)
    r = np.concatenate([[0.0], rmin * np.array([1e-9, 0.1, 0.5, 0.9, 1 - 1e-9])])
    end = report_patch_end(r, K)
    assert not np.any(np.asarray(end.has_patch))
    assert np.all(np.asarray(end.half_angle) == 0.0)
    # the whole band shape (13) needs a negative (outward) pressure there: no contact force
    theta0 = np.arccos(1 - r[-1])
    theta = np.linspace(-theta0, theta0, 101)
    assert np.all(np.asarray(interior_pressure(theta0, K, theta)) < 0)
    assert np.all(np.asarray(report_patch_length(3.0, r * 3.0, K)) == 0.0)


@pytest.mark.parametrize("K", [6.0, 20.0, 48.0, 104.0, 216.0, 440.0, 888.0])
def test_at_exact_threshold_no_patch(K: float) -> None:
    """K + 8 = 7 * 2^n makes 7/(K + 8) exactly representable: exactly at the threshold."""
    rmin = _threshold(K)
    assert Fraction(rmin) * (Fraction(K) + 8) == 7  # exactly the threshold
    end = report_patch_end(rmin, K)
    assert end.has_patch is False or end.has_patch == np.False_
    assert end.half_angle == 0.0
    nxt = float(np.nextafter(rmin, 1.0))
    assert bool(report_patch_end(nxt, K).has_patch)
    assert report_patch_end(nxt, K).half_angle > 0.0
    assert report_patch_end(float(np.nextafter(rmin, 0.0)), K).half_angle == 0.0


def test_has_patch_is_the_exact_sign_of_the_threshold_excess() -> None:
    """Within a few ulps of the threshold, has_patch is the exact rational sign of (8+K) r - 7."""
    rng = np.random.default_rng(8)
    Ks = np.concatenate([rng.uniform(0.1, 1e3, 300), 10 ** rng.uniform(-3, 12, 300)])
    for K in Ks:
        rmin = _threshold(float(K))
        rs = [rmin]
        for direction in (0.0, 1.0):
            r = rmin
            for _ in range(3):
                r = float(np.nextafter(r, direction))
                rs.append(r)
        rs = [r for r in rs if r < 1.0]
        end = report_patch_end(np.array(rs), K)
        expected = [(Fraction(float(K)) + 8) * Fraction(r) > 7 for r in rs]
        assert list(np.asarray(end.has_patch)) == expected
        half = np.asarray(end.half_angle)
        assert np.all((half > 0) == np.array(expected))


def test_min_deflection() -> None:
    assert min_deflection_ratio(336.0) == pytest.approx(7 / 344, rel=1e-15)
    assert min_deflection(0.35, 336.0) == pytest.approx(0.35 * 7 / 344, rel=1e-15)
    assert report_patch_end(0.1, 336.0).min_deflection_ratio == pytest.approx(7 / 344)
    np.testing.assert_allclose(
        np.asarray(min_deflection_ratio(np.array([1.0, 6.0]))), [7 / 9, 0.5], rtol=1e-15
    )


# --------------------------------------------------------------------------------------------
# Robustness, broadcasting, shape of q
# --------------------------------------------------------------------------------------------


def test_no_nan_for_random_valid_inputs() -> None:
    rng = np.random.default_rng(100_000)
    n = 100_000
    r = rng.random(n)  # [0, 1)
    r[:10] = [0.0, 1e-300, 1e-16, 0.5, 0.9, 0.99, 0.999999, 1 - 2**-52, 0.2, 0.3]
    K = 10 ** rng.uniform(-4, 12, n)
    K[:10] = [K_MAX, 1e-300, 1e-12, K_MAX, 1e-3, 1.0, 1e12, 0.5, 336.0, 284.0]
    end = report_patch_end(r, K)
    half = np.asarray(end.half_angle)
    theta0 = np.asarray(end.theta0)
    for value in (half, theta0, end.deflection_ratio, end.K):
        assert np.all(np.isfinite(value))
    assert np.all(half >= 0)
    assert np.all(half <= theta0)
    has = np.asarray(end.has_patch)
    np.testing.assert_array_equal(has, half > 0)
    np.testing.assert_array_equal(has, (K + 8) * r - 7 > 0)  # no ties at random points
    length = np.asarray(end.patch_length(1.0))
    assert np.all(np.isfinite(length))
    assert np.all(length <= np.asarray(end.geometric_length(1.0)))


def test_broadcasting_against_the_reference() -> None:
    """A (3, 1) ratio against four K: every element is the printed Eq. (16) root for its pair."""
    r = np.linspace(0.05, 0.5, 3)[:, None]
    K = np.array([10.0, 100.0, 336.0, 1e4])
    end = report_patch_end(r, K)
    expected = np.array([[reference_half_angle(float(x), float(k)) for k in K] for x in r[:, 0]])
    assert np.shape(end.half_angle) == expected.shape == (3, 4)
    np.testing.assert_allclose(np.asarray(end.half_angle), expected, rtol=1e-12)
    np.testing.assert_array_equal(np.asarray(end.has_patch), expected > 0)
    np.testing.assert_allclose(np.asarray(end.theta0), np.arccos(1 - r) + 0 * K, rtol=1e-14)
    # lengths: the road coordinate a cos(theta0) tan(theta) of the reference end, each element
    a = 0.3
    length = 2 * a * (1 - r) * np.tan(expected)
    np.testing.assert_allclose(np.asarray(report_patch_length(a, r * a, K)), length, rtol=1e-11)
    radii = np.array([0.3, 0.4, 0.5, 0.6])
    np.testing.assert_allclose(
        np.asarray(end.patch_length(radii)), 2 * radii * (1 - r) * np.tan(expected), rtol=1e-11
    )
    # interior pressure broadcasts theta (5, 1, 1) x theta0 (2,) x K (2, 1) like NumPy: each
    # element is the printed Eq. (16) residual (1 + K) - LHS at its own (theta, theta0, K)
    theta = np.linspace(-0.1, 0.1, 5)[:, None, None]
    theta0 = np.array([0.1, 0.2])
    Kq = np.array([[1.0], [2.0]])
    q = np.asarray(interior_pressure(theta0, Kq, theta))
    s2, c = np.sin(theta) ** 2, np.cos(theta)
    printed = np.cos(theta0) / c * (1 + Kq + 2 * (1 + s2) / c**2 + (5 + 18 * s2 + s2**2) / c**4)
    assert q.shape == (5, 2, 2)
    np.testing.assert_allclose(q, (1 + Kq) - printed, rtol=1e-12, atol=1e-12)
    # the scalar path returns Python floats equal to the array path
    scalar = report_patch_end(float(r[1, 0]), 336.0)
    assert isinstance(scalar.half_angle, float)
    assert isinstance(scalar.theta0, float)
    assert scalar.half_angle == np.asarray(end.half_angle)[1, 2]


def test_interior_pressure_symmetric_in_theta() -> None:
    rng = np.random.default_rng(3)
    theta0 = rng.uniform(0, 1.4, 1000)
    theta = rng.uniform(-1, 1, 1000) * 1.05 * theta0
    K = 10 ** rng.uniform(-1, 6, 1000)
    np.testing.assert_array_equal(
        np.asarray(interior_pressure(theta0, K, theta)),
        np.asarray(interior_pressure(theta0, K, -theta)),
    )


@pytest.mark.parametrize("K", [0.1, 10.0, 336.0, 1e6])
@pytest.mark.parametrize("fraction", [0.01, 0.5, 1.0])
def test_interior_pressure_negative_at_theta0_and_decreasing(K: float, fraction: float) -> None:
    rmin = _threshold(K)
    r = min(0.95, rmin + fraction * (0.95 - rmin))
    theta0 = math.acos(1 - r)
    # at theta = theta0 the printed Eq. (16) has cos(theta0)/cos(theta) = 1, so that
    # q = (1 + K) - LHS = -B(theta0), B = 2(1+s^2)/c^2 + (5+18s^2+s^4)/c^4 > 0, for every K
    q_end = interior_pressure(theta0, K, theta0)
    assert q_end < 0
    s2 = math.sin(theta0) ** 2
    c = math.cos(theta0)
    assert q_end == pytest.approx(-(5 + 18 * s2 + s2**2) / c**4 - 2 * (1 + s2) / c**2, rel=1e-9)
    theta = np.linspace(0, theta0, 400)[1:]
    q = np.asarray(interior_pressure(theta0, K, theta))
    assert np.all(np.diff(q) < 0)
    assert interior_pressure(theta0, K, 0.0) > q[0]
    # the single sign change is at the patch end
    half = report_patch_end(r, K).half_angle
    assert np.all(q[theta < half * (1 - 1e-9)] > 0)
    assert np.all(q[theta > half * (1 + 1e-9)] < 0)


def test_rigid_foundation_limit() -> None:
    """K -> infinity: the patch end tends to the geometric intersection theta0, like 1/K."""
    for r in (0.01, 1.0 / 14.0, 0.3, 0.9):
        theta0 = math.acos(1 - r)
        Ks = np.array([1e4, 1e6, 1e8, 1e10, 1e12])
        gaps = theta0 - np.asarray(report_patch_end(r, Ks).half_angle)
        assert np.all(gaps > 0)
        assert np.all(np.diff(gaps) < 0)
        assert gaps[-1] < 1e-7
        # linearising the printed Eq. (16) about theta0 (where cos(theta0)/cos(theta) = 1):
        # (1 + K) tan(theta0) (theta0 - theta) ~ B(theta0), B = 2(1+s^2)/c^2 + (5+18s^2+s^4)/c^4
        s2, c2 = math.sin(theta0) ** 2, math.cos(theta0) ** 2
        bracket = 2 * (1 + s2) / c2 + (5 + 18 * s2 + s2 * s2) / c2**2
        assert Ks[-1] * gaps[-1] == pytest.approx(bracket / math.tan(theta0), rel=1e-5)


def test_patch_grows_with_deflection_and_K() -> None:
    r = np.linspace(0.03, 0.9, 200)
    half = np.asarray(report_patch_end(r, 336.0).half_angle)
    assert np.all(np.diff(half) > 0)
    K = np.geomspace(0.1, 1e9, 200)
    half_k = np.asarray(report_patch_end(0.9, K).half_angle)
    assert np.all(np.diff(half_k) > 0)


# --------------------------------------------------------------------------------------------
# Invalid inputs
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: report_patch_end(0.1, 0.0), "K"),
        (lambda: report_patch_end(0.1, -5.0), "K"),
        (lambda: report_patch_end(0.1, math.nan), "K"),
        (lambda: report_patch_end(0.1, math.inf), "K"),
        (lambda: report_patch_end(0.1, 2 * K_MAX), "K"),
        (lambda: report_patch_end(0.1, np.array([1.0, 336.0, -1.0])), "K"),
        (lambda: report_patch_end(1.0, 336.0), "deflection_ratio"),
        (lambda: report_patch_end(1.5, 336.0), "deflection_ratio"),
        (lambda: report_patch_end(-0.01, 336.0), "deflection_ratio"),
        (lambda: report_patch_end(math.nan, 336.0), "deflection_ratio"),
        (lambda: report_patch_end(np.array([0.1, 1.0]), 336.0), "deflection_ratio"),
        (lambda: interior_pressure(0.2, 0.0, 0.1), "K"),
        (lambda: interior_pressure(0.2, math.nan, 0.1), "K"),
        (lambda: interior_pressure(0.2, 336.0, 2.0), "theta"),
        (lambda: interior_pressure(-0.2, 336.0, 0.1), "theta0"),
        (lambda: min_deflection_ratio(-1.0), "K"),
        (lambda: report_patch_length(0.35, 0.4, 336.0), "deflection"),
        (lambda: report_patch_length(0.35, -0.1, 336.0), "deflection"),
        (lambda: report_patch_length(0.0, 0.01, 336.0), "radius"),
        (lambda: report_patch_length(0.35, 0.01, math.nan), "K"),
    ],
)
def test_invalid_inputs(call, name: str) -> None:
    with pytest.raises(ParameterError) as info:
        call()
    assert info.value.name == name
    assert name in str(info.value)


def test_invalid_array_element_is_located() -> None:
    with pytest.raises(ParameterError) as info:
        report_patch_end(0.1, np.array([1.0, 336.0, -1.0]))
    assert (info.value.name, info.value.where, info.value.value) == ("K", "element 2", -1.0)
    assert "K (element 2)" in str(info.value)
    with pytest.raises(ParameterError) as info:
        report_patch_end(np.array([0.1, 1.0]), 336.0)
    assert (info.value.name, info.value.where) == ("deflection_ratio", "element 1")


@pytest.mark.parametrize(
    ("coefficients", "named"),
    [
        ([0.0, 1.0, -1.0], r"q\[2\]"),
        ([0.0, 0.0, 1.0], r"q\[1\]"),
        ([0.0, 1.0, math.nan], r"q\[2\]"),
    ],
)
def test_quintic_solver_refuses_coefficients_its_descent_needs_positive(
    coefficients: list[float], named: str
) -> None:
    # Newton from the right is monotone only for a convex increasing Q (every q[j] > 0)
    with pytest.raises(ParameterError, match=named):
        solve_quintic(np.array([3.0]), coefficients)


def test_quintic_solver_root_against_numpy_roots() -> None:
    # v + 2 v^2 + 0.5 v^5 = 7: the one positive real root of the polynomial, found independently
    q = [0.0, 1.0, 2.0, 0.0001, 0.0001, 0.5]
    roots = np.roots([0.5, 0.0001, 0.0001, 2.0, 1.0, -7.0])
    positive = roots[(abs(roots.imag) < 1e-12) & (roots.real > 0)].real
    assert solve_quintic(np.array([7.0]), q)[0] == pytest.approx(float(positive[0]), rel=1e-14)
