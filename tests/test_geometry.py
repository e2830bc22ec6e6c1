"""Flat-road geometry, Eqs. (13)-(15) of the report."""

from __future__ import annotations

import itertools
import math

import mpmath
import numpy as np
import pytest
import sympy as sp

from tireshell.band.geometry import (
    SECANT_DERIVATIVES,
    check_theta,
    check_theta0,
    contact_shape,
    deflection_from_theta0,
    footprint_coordinate,
    geometric_length,
    shape_derivatives,
    theta0_from_deflection,
)
from tireshell.common.errors import ParameterError

_T, _T0 = sp.symbols("theta theta0", real=True)
_ZETA = 1 - sp.cos(_T0) / sp.cos(_T)  # Eq. (13)


def _sympy_derivatives() -> dict[int, object]:
    return {n: sp.lambdify((_T, _T0), sp.diff(_ZETA, _T, n), modules="mpmath") for n in range(5)}


SYMPY_DERIVATIVES = _sympy_derivatives()


def _sample_points(n: int = 300) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(13)
    theta0 = rng.uniform(0.0, 1.45, n)
    theta = rng.uniform(-1.45, 1.45, n)
    # include the patch centre, the patch end and a few exact points
    theta0 = np.concatenate([theta0, [0.0, 0.3, 0.3, 1.0, 1.2]])
    theta = np.concatenate([theta, [0.0, 0.0, 0.3, -1.0, 0.7]])
    return theta, theta0


# --------------------------------------------------------------------------------------------
# Eqs. (13), (15): derivatives against sympy
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("order", [0, 1, 2, 3, 4])
def test_contact_shape_against_sympy(order: int) -> None:
    theta, theta0 = _sample_points()
    got = np.asarray(contact_shape(theta0, theta, derivative=order))
    assert got.shape == theta.shape
    f = SYMPY_DERIVATIVES[order]
    with mpmath.workdps(40):
        ref = np.array(
            [float(f(mpmath.mpf(t), mpmath.mpf(t0))) for t, t0 in zip(theta, theta0, strict=True)]
        )
        scale = np.array([float(abs(f(mpmath.mpf(t), mpmath.mpf(0)))) for t in theta])
    if order == 0:
        # zeta itself has a cancellation at theta ~ +-theta0 that lives in the inputs: compare
        # against the size of its two terms
        np.testing.assert_allclose(got, ref, rtol=0, atol=4e-16 * (1 + scale).max())
    else:
        # the derivatives are all cos(theta0) times a function of theta: full relative accuracy
        np.testing.assert_allclose(got, ref, rtol=2e-14, atol=1e-300)


def test_eq15_as_printed_matches_sympy() -> None:
    """The printed Eq. (15) is the exact second and fourth derivative of Eq. (13)."""
    s, c = sp.sin(_T), sp.cos(_T)
    printed_2 = -sp.cos(_T0) / c**3 * (1 + s**2)
    printed_4 = -sp.cos(_T0) / c**5 * (5 + 18 * s**2 + s**4)
    assert sp.simplify(sp.diff(_ZETA, _T, 2) - printed_2) == 0
    assert sp.simplify(sp.diff(_ZETA, _T, 4) - printed_4) == 0


def test_contact_shape_exact_values() -> None:
    # zeta(0) = 1 - cos(theta0); at pi/3: cos = 1/2, zeta''''(0) = -5 cos(theta0)
    assert contact_shape(0.0, 0.0) == 0.0
    assert contact_shape(math.pi / 3, 0.0) == pytest.approx(0.5, rel=1e-15)
    assert contact_shape(math.pi / 3, 0.0, derivative=4) == pytest.approx(-2.5, rel=1e-15)
    assert contact_shape(math.pi / 3, 0.0, derivative=2) == pytest.approx(-0.5, rel=1e-15)
    # zeta vanishes at the edge of the geometric intersection
    for t0 in (1e-6, 0.1, 0.7, 1.4):
        assert contact_shape(t0, t0) == pytest.approx(0.0, abs=1e-16)
        assert contact_shape(t0, -t0) == pytest.approx(0.0, abs=1e-16)


def test_contact_shape_parity() -> None:
    theta, theta0 = _sample_points()
    for order in range(5):
        plus = np.asarray(contact_shape(theta0, theta, order))
        minus = np.asarray(contact_shape(theta0, -theta, order))
        np.testing.assert_array_equal(minus, (-1) ** order * plus)


# --------------------------------------------------------------------------------------------
# Eq. (15): against central finite differences, with the expected second-order convergence
# --------------------------------------------------------------------------------------------

# second-order central stencils for the n-th derivative: offsets (in steps) and weights
STENCILS = {
    1: ((-1, 1), (-0.5, 0.5)),
    2: ((-1, 0, 1), (1.0, -2.0, 1.0)),
    3: ((-2, -1, 1, 2), (-0.5, 1.0, -1.0, 0.5)),
    4: ((-2, -1, 0, 1, 2), (1.0, -4.0, 6.0, -4.0, 1.0)),
}


def _central_difference(f, x: float, step: float, order: int) -> float:
    offsets, weights = STENCILS[order]
    return sum(w * f(x + o * step) for o, w in zip(offsets, weights, strict=True)) / step**order


@pytest.mark.parametrize("order", [1, 2, 3, 4])
@pytest.mark.parametrize(("theta", "theta0"), [(0.3, 0.5), (0.7, 0.5), (-1.0, 0.2), (0.45, 1.1)])
def test_contact_shape_against_finite_differences(order: int, theta: float, theta0: float) -> None:
    exact = float(contact_shape(theta0, theta, order))
    zeta = lambda t: float(contact_shape(theta0, t))  # noqa: E731
    steps = (0.02, 0.01, 0.005)
    errors = [abs(_central_difference(zeta, theta, h, order) - exact) for h in steps]
    assert errors[-1] < 2e-3 * max(1.0, abs(exact))
    # second-order stencils: the error drops by ~4 when the step halves
    for coarse, fine in itertools.pairwise(errors):
        assert 3.6 < coarse / fine < 4.4


@pytest.mark.parametrize("order", [1, 2, 3, 4])
def test_each_derivative_is_the_difference_quotient_of_the_previous(order: int) -> None:
    """Derivative n from a central difference of the code's derivative n - 1 (h^2 convergence)."""
    theta0 = 0.6
    for theta in (-0.9, 0.25, 0.55, 1.2):
        exact = float(contact_shape(theta0, theta, order))
        lower = lambda t: float(contact_shape(theta0, t, order - 1))  # noqa: E731
        errors = [abs(_central_difference(lower, theta, h, 1) - exact) for h in (4e-3, 2e-3)]
        assert errors[1] < 1e-3 * max(1.0, abs(exact))
        assert 3.8 < errors[0] / errors[1] < 4.2


# --------------------------------------------------------------------------------------------
# Small-deflection accuracy of Eq. (13)
# --------------------------------------------------------------------------------------------


def test_contact_shape_small_deflection_relative_accuracy() -> None:
    theta0 = 1e-8
    theta = np.linspace(-0.9, 0.9, 37) * theta0
    got = np.asarray(contact_shape(theta0, theta))
    with mpmath.workdps(50):
        ref = np.array(
            [float(1 - mpmath.cos(mpmath.mpf(theta0)) / mpmath.cos(mpmath.mpf(t))) for t in theta]
        )
    # zeta ~ (theta0^2 - theta^2)/2 ~ 1e-17: the naive formula would give 0 or noise
    assert np.all(ref > 0)
    np.testing.assert_allclose(got, ref, rtol=1e-13, atol=0)
    # and the leading-order small-angle form
    np.testing.assert_allclose(got, 0.5 * (theta0**2 - theta**2), rtol=1e-15)


def test_shape_derivatives_against_sympy() -> None:
    """The unchecked jet of Eq. (13) in the deflection ratio ``H/a = 1 - cos(theta0)``."""
    rng = np.random.default_rng(17)
    ratio = np.concatenate([rng.uniform(0.0, 0.8, 200), [0.0, 1e-12, 1e-6, 0.5]])
    theta = np.concatenate([rng.uniform(-1.45, 1.45, 200), [0.0, 1e-6, 1e-3, 1.0]])
    got = shape_derivatives(ratio, theta, 4)
    assert got.shape == (5, ratio.size)
    with mpmath.workdps(40):
        for k in range(5):
            f = SYMPY_DERIVATIVES[k]
            ref = np.array(
                [
                    float(f(mpmath.mpf(t), mpmath.acos(1 - mpmath.mpf(r))))
                    for t, r in zip(theta, ratio, strict=True)
                ]
            )
            if k == 0:
                # (H/a - 2 sin^2(theta/2))/cos(theta): accurate to the size of its two terms
                size = (ratio + 2 * np.sin(theta / 2) ** 2) / np.cos(theta)
                assert np.all(np.abs(got[0] - ref) <= 1e-15 * size)
            else:
                np.testing.assert_allclose(got[k], ref, rtol=2e-14, atol=1e-300)
    # the lower rows do not depend on how many are asked for
    np.testing.assert_array_equal(shape_derivatives(ratio, theta, 2), got[:3])


def test_secant_derivatives_are_polynomials_in_sec() -> None:
    """``SECANT_DERIVATIVES[k]`` (powers of ``s = sec(theta)``) is ``d^k sec/dtheta^k``."""
    sec = 1 / sp.cos(_T)
    for k, coefficients in SECANT_DERIVATIVES.items():
        polynomial = sum(c * sec**j for j, c in enumerate(coefficients))
        assert sp.simplify(sp.diff(sec, _T, k) - polynomial) == 0, k


# --------------------------------------------------------------------------------------------
# Eq. (14): theta0 <-> H
# --------------------------------------------------------------------------------------------


def test_theta0_from_deflection_matches_eq14() -> None:
    rng = np.random.default_rng(14)
    a = 10 ** rng.uniform(-1, 1, 200)
    ratio = np.concatenate([rng.uniform(0, 0.999, 191), 10.0 ** -np.arange(2, 20, 2)])
    h = ratio * a
    theta0 = np.asarray(theta0_from_deflection(a, h))
    with mpmath.workdps(40):
        ref = np.array(
            [
                float(mpmath.acos(1 - mpmath.mpf(hi) / mpmath.mpf(ai)))
                for hi, ai in zip(h, a, strict=True)
            ]
        )
    np.testing.assert_allclose(theta0, ref, rtol=2e-15, atol=0)


def test_theta0_deflection_round_trip() -> None:
    rng = np.random.default_rng(15)
    a = 0.35
    h = np.concatenate([rng.uniform(0, 0.99 * a, 500), [0.0, 1e-20, 1e-12, 0.5 * a]])
    back = np.asarray(deflection_from_theta0(a, theta0_from_deflection(a, h)))
    np.testing.assert_allclose(back, h, rtol=1e-14, atol=0)
    theta0 = rng.uniform(0, 1.5, 500)
    again = np.asarray(theta0_from_deflection(a, deflection_from_theta0(a, theta0)))
    np.testing.assert_allclose(again, theta0, rtol=1e-14, atol=0)
    # H = a (1 - cos theta0) directly, in 40 digits
    with mpmath.workdps(40):
        ref = [float(a * (1 - mpmath.cos(mpmath.mpf(t)))) for t in theta0]
    np.testing.assert_allclose(np.asarray(deflection_from_theta0(a, theta0)), ref, rtol=1e-14)
    assert deflection_from_theta0(2.0, math.pi / 3) == pytest.approx(1.0, rel=1e-15)
    assert theta0_from_deflection(2.0, 1.0) == pytest.approx(math.pi / 3, rel=1e-15)


# --------------------------------------------------------------------------------------------
# Footprint coordinate and the geometric chord
# --------------------------------------------------------------------------------------------


def test_footprint_coordinate_lies_on_the_road_under_the_band() -> None:
    """The band point at theta, at radius a (1 - zeta) (Eqs. 1-2, 13), is on the road."""
    a = 0.37
    rng = np.random.default_rng(16)
    theta0 = rng.uniform(0, 1.3, 300)
    theta = rng.uniform(-1, 1, 300) * theta0
    x = np.asarray(footprint_coordinate(a, theta0, theta))
    r = a * (1 - np.asarray(contact_shape(theta0, theta)))
    np.testing.assert_allclose(x, r * np.sin(theta), rtol=1e-13, atol=1e-16)
    # every such point is at the road's distance a cos(theta0) below the axle
    np.testing.assert_allclose(r * np.cos(theta), a * np.cos(theta0), rtol=1e-13)
    # at the edge of the intersection it is half the chord
    np.testing.assert_allclose(
        np.asarray(footprint_coordinate(a, theta0, theta0)), a * np.sin(theta0), rtol=1e-14
    )


@pytest.mark.parametrize("a", [0.35, 14.0, 1.0])
def test_geometric_length(a: float) -> None:
    ratio = np.array([0.0, 1e-14, 1e-6, 0.01, 1.0 / 14.0, 0.3, 0.9, 0.999])
    h = ratio * a
    length = np.asarray(geometric_length(a, h))
    theta0 = np.arccos(1 - ratio)
    np.testing.assert_allclose(length[2:], 2 * a * np.sin(theta0[2:]), rtol=1e-9)
    with mpmath.workdps(40):
        ref = [
            float(2 * mpmath.sqrt(mpmath.mpf(hi) * (2 * mpmath.mpf(a) - mpmath.mpf(hi))))
            for hi in h
        ]
    np.testing.assert_allclose(length, ref, rtol=1e-15, atol=0)
    # 2 a sin(theta0) with theta0 of Eq. (14) as computed by the package
    np.testing.assert_allclose(
        length, 2 * a * np.sin(np.asarray(theta0_from_deflection(a, h))), rtol=1e-14
    )
    assert geometric_length(14.0, 1.0) == pytest.approx(2 * math.sqrt(27.0), rel=1e-15)


# --------------------------------------------------------------------------------------------
# Invalid inputs
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("call", "name", "where"),
    [
        (lambda: contact_shape(0.1, math.pi / 2), "theta", ""),
        (lambda: contact_shape(0.1, -2.0), "theta", ""),
        (lambda: contact_shape(0.1, math.nan), "theta", ""),
        (lambda: contact_shape(0.1, np.array([0.0, 0.2, 1.6])), "theta", "element 2"),
        (lambda: contact_shape(-0.1, 0.0), "theta0", ""),
        (lambda: contact_shape(math.pi / 2, 0.0), "theta0", ""),
        (lambda: contact_shape(0.1, 0.0, derivative=5), "derivative", ""),
        (lambda: contact_shape(0.1, 0.0, derivative=-1), "derivative", ""),
        (lambda: theta0_from_deflection(1.0, 1.0), "deflection", ""),
        (lambda: theta0_from_deflection(1.0, -0.1), "deflection", ""),
        (lambda: theta0_from_deflection(0.0, 0.1), "radius", ""),
        (lambda: theta0_from_deflection(1.0, np.array([0.1, 2.0])), "deflection", "element 1"),
        (lambda: deflection_from_theta0(1.0, 2.0), "theta0", ""),
        (lambda: deflection_from_theta0(-1.0, 0.2), "radius", ""),
        (lambda: footprint_coordinate(math.inf, 0.2, 0.1), "radius", ""),
        (lambda: geometric_length(2.0, 3.0), "deflection", ""),
        (lambda: geometric_length(2.0, math.nan), "deflection", ""),
        (lambda: check_theta(np.array([0.0, -math.pi / 2])), "theta", "element 1"),
        (lambda: check_theta0(-1e-3), "theta0", ""),
    ],
)
def test_invalid_inputs(call, name: str, where: str) -> None:
    with pytest.raises(ParameterError) as info:
        call()
    assert info.value.name == name
    assert info.value.where == where
    assert name in str(info.value)
