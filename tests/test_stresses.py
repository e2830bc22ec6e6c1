"""Running-band stresses and the critical inflation pressure, Eqs. (18)-(25)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from tireshell._validation import ParameterError
from tireshell.geometry import theta0_from_deflection
from tireshell.stresses import (
    bending_moment,
    critical_pressure,
    critical_pressure_parameter,
    deflection_ratio_for_parameter,
    inflation_stress,
    max_critical_pressure_parameter,
    outer_fibre_bending_stress,
    tension_margin,
)

# zeta + zeta'' on the road shape (13), by sympy (independent of the package's Eq. 15)
_T, _T0 = sp.symbols("theta theta0", real=True)
_ZETA = 1 - sp.cos(_T0) / sp.cos(_T)
_CURVATURE = sp.lambdify((_T, _T0), _ZETA + sp.diff(_ZETA, _T, 2), modules="numpy")


def _sigma_1(p: float, a: float, h: float) -> float:
    return p * a / h  # Eq. (18)


def _sigma_2(theta, theta0, a: float, e: float, h: float):
    """Eq. (21) from Eqs. (19)-(20): M = E h^3/(12 a)(zeta + zeta''), sigma = 6 M/h^2."""
    moment = e * h**3 / (12 * a) * _CURVATURE(theta, theta0)
    return 6 * moment / h**2


def _eq22(theta, theta0, a: float, e: float, h: float):
    """Eq. (22) as printed."""
    r = np.cos(theta0) / np.cos(theta)
    return e * h / (2 * a) * (1 - r - r * (1 + np.sin(theta) ** 2) / np.cos(theta) ** 2)


# --------------------------------------------------------------------------------------------
# Eqs. (18)-(22)
# --------------------------------------------------------------------------------------------


def test_inflation_stress_eq18() -> None:
    assert inflation_stress(100.0, 10.0, 0.1) == pytest.approx(1.0e4, rel=1e-15)
    p = np.array([0.0, 1e5, 2.4e5])
    np.testing.assert_allclose(np.asarray(inflation_stress(p, 0.35, 0.01)), p * 35.0, rtol=1e-15)


@pytest.mark.parametrize("theta0", [0.0, 0.05, 0.4, 1.0, 1.3])
def test_bending_stress_eqs19_to_22(theta0: float) -> None:
    a, e, h = 0.35, 2.0e8, 0.012
    theta = np.linspace(-theta0, theta0, 41)
    expected = _sigma_2(theta, theta0, a, e, h)
    np.testing.assert_allclose(np.asarray(_eq22(theta, theta0, a, e, h)), expected, rtol=1e-12)
    got = np.asarray(outer_fibre_bending_stress(theta, theta0, a, e, h))
    np.testing.assert_allclose(got, expected, rtol=1e-12)
    moment = np.asarray(bending_moment(theta, theta0, a, e, h))
    np.testing.assert_allclose(moment, e * h**3 / (12 * a) * _CURVATURE(theta, theta0), rtol=1e-12)
    # Eq. (20): sigma_2max h^2 / 6 = M
    np.testing.assert_allclose(got * h**2 / 6, moment, rtol=1e-13)
    # flattening is compressive at the outer fibre wherever 2 cos(theta0) > cos^3(theta)
    np.testing.assert_array_equal(got < 0, 2 * np.cos(theta0) > np.cos(theta) ** 3)


def test_bending_at_patch_centre_of_unloaded_band() -> None:
    # zeta + zeta'' -> -1 at theta = theta0 = 0: sigma_2 = -E h/(2a), the curvature 1/a removed
    assert outer_fibre_bending_stress(0.0, 0.0, 10.0, 1e5, 0.1) == pytest.approx(-500.0)
    assert bending_moment(0.0, 0.0, 1.0, 12.0, 1.0) == pytest.approx(-1.0)


# --------------------------------------------------------------------------------------------
# Eq. (24) composed from Eqs. (18), (21)-(23); Eq. (25) as its maximum
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("theta0", [1e-4, 0.1, 0.38, 0.8, 1.3])
def test_eq24_makes_the_stress_sum_vanish(theta0: float) -> None:
    a, e, h = 0.36, 3.0e8, 0.01
    theta = np.linspace(-theta0, theta0, 201)
    parameter = np.asarray(critical_pressure_parameter(theta, theta0))
    # the printed closed form of Eq. (24)
    np.testing.assert_allclose(
        parameter, 0.5 * (2 * np.cos(theta0) / np.cos(theta) ** 3 - 1), rtol=1e-13
    )
    p = parameter * e * h**2 / a**2
    total = _sigma_1(p, a, h) + _sigma_2(theta, theta0, a, e, h)  # Eq. (23)
    scale = e * h / (2 * a) * np.abs(_CURVATURE(theta, theta0))
    assert np.all(np.abs(total) < 1e-12 * scale)
    # with the package's own stress functions too (where the pressure is not negative: for
    # theta0 > pi/3 the band centre bends in tension and Eq. (24) is negative there)
    ok = p >= 0
    total_pkg = np.asarray(inflation_stress(p[ok], a, h)) + np.asarray(
        outer_fibre_bending_stress(theta[ok], theta0, a, e, h)
    )
    assert np.all(np.abs(total_pkg) < 1e-12 * scale[ok])
    # a little more pressure keeps tension, a little less does not
    dp = 1e-3 * e * h**2 / a**2
    assert np.all(_sigma_1(p + dp, a, h) + _sigma_2(theta, theta0, a, e, h) > 0)
    assert np.all(_sigma_1(p - dp, a, h) + _sigma_2(theta, theta0, a, e, h) < 0)


@pytest.mark.parametrize("theta0", [0.0, 1e-3, 0.2, 0.5, 0.9, 1.4])
def test_eq25_is_the_maximum_of_eq24(theta0: float) -> None:
    theta = np.linspace(-theta0, theta0, 20001)
    values = np.asarray(critical_pressure_parameter(theta, theta0))
    peak = values.max()
    assert max_critical_pressure_parameter(theta0) == pytest.approx(peak, rel=1e-14)
    # the maximum is at the ends of the geometric intersection, +-theta0
    assert np.abs(theta[values.argmax()]) == pytest.approx(theta0, abs=1e-15)
    # and by hand, Eq. (25)
    assert max_critical_pressure_parameter(theta0) == pytest.approx(
        0.5 * (2 / math.cos(theta0) ** 2 - 1), rel=1e-14
    )
    # the minimum is at the patch centre
    assert values.min() == pytest.approx(0.5 * (2 * math.cos(theta0) - 1), rel=1e-12)


def test_critical_pressure_parameter_range() -> None:
    """'between 0.5 and 1.2 for most values of deflection': exactly for 0 <= H/a <= 0.2330..."""
    # 1.2 = (2/cos^2 - 1)/2  =>  cos^2(theta0) = 2/3.4,  H/a = 1 - sqrt(2/3.4)
    r_star = 1 - math.sqrt(2 / 3.4)
    assert r_star == pytest.approx(0.23303, abs=1e-5)
    assert deflection_ratio_for_parameter(1.2) == pytest.approx(r_star, rel=1e-14)
    t_star = float(theta0_from_deflection(r_star, 1.0))
    assert max_critical_pressure_parameter(t_star) == pytest.approx(1.2, rel=1e-13)
    ratios = np.linspace(0, r_star, 500)
    theta0 = np.asarray(theta0_from_deflection(ratios, 1.0))
    values = np.asarray(max_critical_pressure_parameter(theta0))
    assert values[0] == 0.5
    assert np.all(np.diff(values) > 0)
    assert np.all((values >= 0.5) & (values <= 1.2 * (1 + 1e-14)))
    beyond = np.asarray(theta0_from_deflection(np.array([r_star * 1.001, 0.3, 0.5]), 1.0))
    assert np.all(np.asarray(max_critical_pressure_parameter(beyond)) > 1.2)


def test_deflection_ratio_for_parameter_inverts_eq25() -> None:
    P = np.concatenate([[0.5, 0.6, 1.0, 1.2], np.geomspace(0.5, 1e4, 200)])
    r = np.asarray(deflection_ratio_for_parameter(P))
    theta0 = np.arccos(1 - r)
    np.testing.assert_allclose(0.5 * (2 / np.cos(theta0) ** 2 - 1), P, rtol=1e-10)
    np.testing.assert_allclose(
        np.asarray(max_critical_pressure_parameter(np.asarray(theta0_from_deflection(r, 1.0)))),
        P,
        rtol=1e-10,
    )
    assert deflection_ratio_for_parameter(0.5) == 0.0
    # parameter 1: cos^2(theta0) = 2/3
    assert deflection_ratio_for_parameter(1.0) == pytest.approx(1 - math.sqrt(2 / 3), rel=1e-14)


# --------------------------------------------------------------------------------------------
# Worked example of Section VI: parameter 1, a = 10, E = 1e5 (in, psi)
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize(("h2", "pressure"), [(0.1, 100.0), (0.01, 10.0)])
def test_report_worked_example(h2: float, pressure: float) -> None:
    a, e = 10.0, 1.0e5
    h = math.sqrt(h2)
    # p_i a^2/(E h^2) = 1  =>  p_i = E h^2/a^2
    assert e * h2 / a**2 == pytest.approx(pressure, rel=1e-14)
    theta0 = math.acos(math.sqrt(2 / 3))  # where Eq. (25) equals 1
    assert max_critical_pressure_parameter(theta0) == pytest.approx(1.0, rel=1e-14)
    assert critical_pressure(theta0, a, e, h) == pytest.approx(pressure, rel=1e-13)
    assert tension_margin(pressure, theta0, a, e, h) == pytest.approx(0.0, abs=1e-9 * pressure)


def test_reference_stress_example_constants() -> None:
    from tireshell import reference

    a, e = reference.STRESS_EXAMPLE_RADIUS_IN, reference.STRESS_EXAMPLE_MODULUS_PSI
    for h2, p in zip(
        reference.STRESS_EXAMPLE_H2_IN2, reference.STRESS_EXAMPLE_PRESSURE_PSI, strict=True
    ):
        assert reference.STRESS_EXAMPLE_PARAMETER * e * h2 / a**2 == pytest.approx(p)
    assert reference.STRESS_EXAMPLE_H2_IN2 == (0.1, 0.01)
    assert reference.STRESS_EXAMPLE_PRESSURE_PSI == (100.0, 10.0)


# --------------------------------------------------------------------------------------------
# Tension margin, Eq. (23)
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("theta0", [0.0, 0.1, 0.4, 1.0])
def test_tension_margin_sign(theta0: float) -> None:
    a, e, h = 0.35, 2.0e8, 0.01
    p_crit = critical_pressure(theta0, a, e, h)
    by_hand = e * h**2 / a**2 * 0.5 * (2 / math.cos(theta0) ** 2 - 1)
    assert p_crit == pytest.approx(by_hand, rel=1e-13)
    sigma_scale = e * h / (2 * a)
    assert (
        abs(tension_margin(p_crit, theta0, a, e, h)) < 1e-12 * sigma_scale / math.cos(theta0) ** 2
    )
    assert tension_margin(1.01 * p_crit, theta0, a, e, h) > 0
    assert tension_margin(0.99 * p_crit, theta0, a, e, h) < 0
    assert tension_margin(0.0, theta0, a, e, h) < 0
    # equals sigma_1 + the most compressive sigma_2 in the contact region
    theta = np.linspace(-theta0, theta0, 2001)
    p = 1.3 * p_crit
    worst = _sigma_1(p, a, h) + _sigma_2(theta, theta0, a, e, h).min()
    assert tension_margin(p, theta0, a, e, h) == pytest.approx(worst, rel=1e-12)


# --------------------------------------------------------------------------------------------
# Domain
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("theta", [0.2001, -0.3, 0.21, 1.0])
def test_theta_outside_patch_raises(theta: float) -> None:
    theta0 = 0.2
    for call in (
        lambda: critical_pressure_parameter(theta, theta0),
        lambda: outer_fibre_bending_stress(theta, theta0, 0.35, 1e8, 0.01),
        lambda: bending_moment(theta, theta0, 0.35, 1e8, 0.01),
        lambda: critical_pressure_parameter(np.array([0.0, 0.1, theta]), theta0),
    ):
        with pytest.raises(ParameterError, match="theta") as info:
            call()
        assert info.value.name == "theta"


def test_theta_at_patch_edge_accepted() -> None:
    theta0 = 0.2
    assert critical_pressure_parameter(theta0, theta0) == pytest.approx(
        max_critical_pressure_parameter(theta0), rel=1e-15
    )
    assert critical_pressure_parameter(-theta0, theta0) == pytest.approx(
        max_critical_pressure_parameter(theta0), rel=1e-15
    )


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: critical_pressure_parameter(0.0, -0.1), "theta0"),
        (lambda: critical_pressure_parameter(0.0, math.pi / 2), "theta0"),
        (lambda: critical_pressure_parameter(math.nan, 0.1), "theta"),
        (lambda: max_critical_pressure_parameter(math.nan), "theta0"),
        (lambda: deflection_ratio_for_parameter(0.4), "critical_pressure_parameter"),
        (lambda: deflection_ratio_for_parameter(math.inf), "critical_pressure_parameter"),
        (lambda: inflation_stress(-1.0, 10.0, 0.1), "pressure"),
        (lambda: inflation_stress(1.0, 0.0, 0.1), "radius"),
        (lambda: inflation_stress(1.0, 10.0, math.nan), "thickness"),
        (lambda: critical_pressure(0.1, 10.0, -1e5, 0.3), "modulus"),
        (lambda: tension_margin(-5.0, 0.1, 10.0, 1e5, 0.3), "pressure"),
        (lambda: outer_fibre_bending_stress(0.0, 0.1, 10.0, 1e5, 0.0), "thickness"),
    ],
)
def test_invalid_inputs(call, name: str) -> None:
    with pytest.raises(ParameterError) as info:
        call()
    assert info.value.name == name
    assert name in str(info.value)
