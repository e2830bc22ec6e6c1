"""Running-band stresses and the critical inflation pressure, Eqs. (18)-(25).

The references are independent of the package's formulas: the free body of half the ring for
the inflation stress (18), the curvature change ``zeta + zeta''`` of the road shape (13) by sympy
for the bending stress (19)-(22), the stress sum (23) for the critical pressure (24), its
maximum over the patch found numerically for (25), a root finder for the critical pressure, and
the report's worked example of Section VI.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from scipy import integrate, optimize

from tireshell.band.geometry import theta0_from_deflection
from tireshell.common.errors import ParameterError
from tireshell.report import reference
from tireshell.report.stresses import (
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
    """Eq. (18) as printed (checked against the free body below)."""
    return p * a / h


def _half_ring_stress(p: float, a: float, h: float) -> float:
    """Hoop stress from the free body of half the ring under the pressure ``p``.

    Per unit width the pressure on ``0 < theta < pi`` has the resultant ``int p a sin(theta)``
    across the cut, carried by the two cut sections, ``2 sigma h``.
    """
    resultant, _ = integrate.quad(lambda t: p * a * math.sin(t), 0.0, math.pi, epsrel=1e-13)
    return resultant / (2.0 * h)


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


@pytest.mark.parametrize(
    ("p", "a", "h"), [(100.0, 10.0, 0.1), (2.4e5, 0.35, 0.01), (0.0, 1.0, 0.1)]
)
def test_inflation_stress_is_the_half_ring_balance(p: float, a: float, h: float) -> None:
    """Eq. (18) from the free body of half the ring, and Eq. (18) as printed."""
    assert inflation_stress(a, h, p) == pytest.approx(_half_ring_stress(p, a, h), rel=1e-12)
    assert inflation_stress(a, h, p) == pytest.approx(_sigma_1(p, a, h), rel=1e-15)


def test_inflation_stress_is_the_same_in_any_units() -> None:
    """A stress: in psi from inches and psi, in Pa from metres and pascals."""
    a, h, p = 0.35, 0.01, 2.4e5
    inch, psi = reference.INCH, reference.PSI
    si = inflation_stress(a, h, p)
    assert inflation_stress(a / inch, h / inch, p / psi) * psi == pytest.approx(si, rel=1e-13)
    # vectorised over the pressure
    pressures = np.array([0.0, 1e5, p])
    expected = [_half_ring_stress(q, a, h) for q in pressures]
    np.testing.assert_allclose(inflation_stress(a, h, pressures), expected, rtol=1e-12)


@pytest.mark.parametrize("theta0", [0.0, 0.05, 0.4, 1.0, 1.3])
def test_bending_stress_eqs19_to_22(theta0: float) -> None:
    a, e, h = 0.35, 2.0e8, 0.012
    theta = np.linspace(-theta0, theta0, 41)
    expected = _sigma_2(theta, theta0, a, e, h)
    np.testing.assert_allclose(np.asarray(_eq22(theta, theta0, a, e, h)), expected, rtol=1e-12)
    got = np.asarray(outer_fibre_bending_stress(a, h, e, theta0, theta))
    np.testing.assert_allclose(got, expected, rtol=1e-12)
    moment = np.asarray(bending_moment(a, h, e, theta0, theta))
    np.testing.assert_allclose(moment, e * h**3 / (12 * a) * _CURVATURE(theta, theta0), rtol=1e-12)
    # Eq. (20): sigma_2max h^2 / 6 = M
    np.testing.assert_allclose(got * h**2 / 6, moment, rtol=1e-13)
    # flattening is compressive at the outer fibre wherever 2 cos(theta0) > cos^3(theta)
    np.testing.assert_array_equal(got < 0, 2 * np.cos(theta0) > np.cos(theta) ** 3)


def test_bending_at_patch_centre_of_unloaded_band() -> None:
    # zeta + zeta'' -> -1 at theta = theta0 = 0: sigma_2 = -E h/(2a), the curvature 1/a removed
    assert outer_fibre_bending_stress(10.0, 0.1, 1e5, 0.0, 0.0) == pytest.approx(-500.0)
    assert bending_moment(1.0, 1.0, 12.0, 0.0, 0.0) == pytest.approx(-1.0)


# --------------------------------------------------------------------------------------------
# Eq. (24) composed from Eqs. (18), (21)-(23); Eq. (25) as its maximum
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("theta0", [1e-4, 0.1, 0.38, 0.8, 1.3])
def test_eq24_makes_the_stress_sum_vanish(theta0: float) -> None:
    a, e, h = 0.36, 3.0e8, 0.01
    theta = np.linspace(-theta0, theta0, 201)
    parameter = np.asarray(critical_pressure_parameter(theta0, theta))
    p = parameter * e * h**2 / a**2
    total = _sigma_1(p, a, h) + _sigma_2(theta, theta0, a, e, h)  # Eq. (23)
    scale = e * h / (2 * a) * np.abs(_CURVATURE(theta, theta0))
    assert np.all(np.abs(total) < 1e-12 * scale)
    # with the package's own stress functions too (where the pressure is not negative: for
    # theta0 > pi/3 the band centre bends in tension and Eq. (24) is negative there)
    ok = p >= 0
    total_pkg = np.asarray(inflation_stress(a, h, p[ok])) + np.asarray(
        outer_fibre_bending_stress(a, h, e, theta0, theta[ok])
    )
    assert np.all(np.abs(total_pkg) < 1e-12 * scale[ok])
    # a little more pressure keeps tension, a little less does not
    dp = 1e-3 * e * h**2 / a**2
    assert np.all(_sigma_1(p + dp, a, h) + _sigma_2(theta, theta0, a, e, h) > 0)
    assert np.all(_sigma_1(p - dp, a, h) + _sigma_2(theta, theta0, a, e, h) < 0)


@pytest.mark.parametrize("theta0", [0.0, 1e-3, 0.2, 0.5, 0.9, 1.4])
def test_eq25_is_the_maximum_of_eq24(theta0: float) -> None:
    theta = np.linspace(-theta0, theta0, 20001)
    values = np.asarray(critical_pressure_parameter(theta0, theta))
    peak = values.max()
    assert max_critical_pressure_parameter(theta0) == pytest.approx(peak, rel=1e-14)
    # the maximum is at the ends of the geometric intersection, +-theta0
    assert np.abs(theta[values.argmax()]) == pytest.approx(theta0, abs=1e-15)
    # and it is the maximum of the stress balance itself: the pressure parameter that makes
    # sigma_1 + sigma_2 vanish at the most compressed point, from the sympy curvature
    worst = -_CURVATURE(theta, theta0).min()
    assert max_critical_pressure_parameter(theta0) == pytest.approx(worst / 2, rel=1e-12)


def test_critical_pressure_parameter_range() -> None:
    """'between 0.5 and 1.2 for most values of deflection': exactly for 0 <= H/a <= 0.2330..."""
    # 1.2 = (2/cos^2 - 1)/2  =>  cos^2(theta0) = 2/3.4,  H/a = 1 - sqrt(2/3.4)
    r_star = 1 - math.sqrt(2 / 3.4)
    assert r_star == pytest.approx(0.23303, abs=1e-5)
    assert deflection_ratio_for_parameter(1.2) == pytest.approx(r_star, rel=1e-14)
    t_star = float(theta0_from_deflection(1.0, r_star))
    assert max_critical_pressure_parameter(t_star) == pytest.approx(1.2, rel=1e-13)
    ratios = np.linspace(0, r_star, 500)
    theta0 = np.asarray(theta0_from_deflection(1.0, ratios))
    values = np.asarray(max_critical_pressure_parameter(theta0))
    assert values[0] == 0.5
    assert np.all(np.diff(values) > 0)
    assert np.all((values >= 0.5) & (values <= 1.2 * (1 + 1e-14)))
    beyond = np.asarray(theta0_from_deflection(1.0, np.array([r_star * 1.001, 0.3, 0.5])))
    assert np.all(np.asarray(max_critical_pressure_parameter(beyond)) > 1.2)


def test_deflection_ratio_for_parameter_inverts_eq25() -> None:
    P = np.concatenate([[0.5, 0.6, 1.0, 1.2], np.geomspace(0.5, 1e4, 200)])
    r = np.asarray(deflection_ratio_for_parameter(P))
    np.testing.assert_allclose(
        np.asarray(max_critical_pressure_parameter(np.asarray(theta0_from_deflection(1.0, r)))),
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
    """The report: parameter 1 with a = 10 in, E = 1e5 psi needs 100 psi for h^2 = 0.1 in^2 and
    10 psi for h^2 = 0.01 in^2."""
    a, e = 10.0, 1.0e5
    h = math.sqrt(h2)
    theta0 = math.acos(math.sqrt(2 / 3))  # where Eq. (25) equals 1
    assert max_critical_pressure_parameter(theta0) == pytest.approx(1.0, rel=1e-14)
    assert critical_pressure(a, h, e, theta0) == pytest.approx(pressure, rel=1e-13)
    assert tension_margin(a, h, e, pressure, theta0) == pytest.approx(0.0, abs=1e-9 * pressure)


def test_reference_stress_example_through_the_package_in_si() -> None:
    """The worked data of :mod:`tireshell.report.reference`, run through Eqs. (14) and (25) in SI.

    The deflection at which Eq. (25) reaches the example's parameter, its theta0 and the
    critical pressure of each thickness, with the inch and psi of the reference module checked
    against pint; the tension margin changes sign there.
    """
    from tireshell.io.units import to_si

    inch, psi = reference.INCH, reference.PSI
    assert inch == pytest.approx(to_si("1in", "length", "x"), rel=1e-15)
    assert psi == pytest.approx(to_si("1psi", "pressure", "x"), rel=1e-12)
    a = reference.STRESS_EXAMPLE_RADIUS_IN * inch
    e = reference.STRESS_EXAMPLE_MODULUS_PSI * psi
    ratio = deflection_ratio_for_parameter(reference.STRESS_EXAMPLE_PARAMETER)
    theta0 = theta0_from_deflection(a, ratio * a)
    for h2, p_psi in zip(
        reference.STRESS_EXAMPLE_H2_IN2, reference.STRESS_EXAMPLE_PRESSURE_PSI, strict=True
    ):
        h = math.sqrt(h2) * inch
        p = p_psi * psi
        assert critical_pressure(a, h, e, theta0) == pytest.approx(p, rel=1e-12)
        assert tension_margin(a, h, e, 1.001 * p, theta0) > 0
        assert tension_margin(a, h, e, 0.999 * p, theta0) < 0


# --------------------------------------------------------------------------------------------
# Tension margin, Eq. (23)
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("theta0", [0.0, 0.1, 0.4, 1.0])
def test_tension_margin_sign(theta0: float) -> None:
    a, e, h = 0.35, 2.0e8, 0.01
    theta = np.linspace(-theta0, theta0, 2001)

    def worst_stress(p: float) -> float:
        # sigma_1 + the most compressive sigma_2 in the contact region (sympy curvature)
        return _sigma_1(p, a, h) + _sigma_2(theta, theta0, a, e, h).min()

    p_crit = critical_pressure(a, h, e, theta0)
    # the critical pressure is the root of the stress balance, found independently
    root = optimize.brentq(worst_stress, 0.0, 10 * e * h**2 / a**2, xtol=1e-12, rtol=1e-14)
    assert p_crit == pytest.approx(root, rel=1e-10)
    sigma_scale = e * h / (2 * a)
    assert (
        abs(tension_margin(a, h, e, p_crit, theta0)) < 1e-12 * sigma_scale / math.cos(theta0) ** 2
    )
    assert tension_margin(a, h, e, 1.01 * p_crit, theta0) > 0
    assert tension_margin(a, h, e, 0.99 * p_crit, theta0) < 0
    assert tension_margin(a, h, e, 0.0, theta0) < 0
    # equals sigma_1 + the most compressive sigma_2 in the contact region
    p = 1.3 * p_crit
    assert tension_margin(a, h, e, p, theta0) == pytest.approx(worst_stress(p), rel=1e-12)


# --------------------------------------------------------------------------------------------
# Domain
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("theta", [0.2001, -0.3, 0.21, 1.0])
def test_theta_outside_patch_raises(theta: float) -> None:
    theta0 = 0.2
    for call in (
        lambda: critical_pressure_parameter(theta0, theta),
        lambda: outer_fibre_bending_stress(0.35, 0.01, 1e8, theta0, theta),
        lambda: bending_moment(0.35, 0.01, 1e8, theta0, theta),
        lambda: critical_pressure_parameter(theta0, np.array([0.0, 0.1, theta])),
    ):
        with pytest.raises(ParameterError, match="theta") as info:
            call()
        assert info.value.name == "theta"


def test_theta_at_patch_edge_accepted() -> None:
    theta0 = 0.2
    assert critical_pressure_parameter(theta0, theta0) == pytest.approx(
        max_critical_pressure_parameter(theta0), rel=1e-15
    )
    assert critical_pressure_parameter(theta0, -theta0) == pytest.approx(
        max_critical_pressure_parameter(theta0), rel=1e-15
    )


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: critical_pressure_parameter(-0.1, 0.0), "theta0"),
        (lambda: critical_pressure_parameter(math.pi / 2, 0.0), "theta0"),
        (lambda: critical_pressure_parameter(0.1, math.nan), "theta"),
        (lambda: max_critical_pressure_parameter(math.nan), "theta0"),
        (lambda: deflection_ratio_for_parameter(0.4), "critical_pressure_parameter"),
        (lambda: deflection_ratio_for_parameter(math.inf), "critical_pressure_parameter"),
        (lambda: inflation_stress(10.0, 0.1, -1.0), "pressure"),
        (lambda: inflation_stress(0.0, 0.1, 1.0), "radius"),
        (lambda: inflation_stress(10.0, math.nan, 1.0), "thickness"),
        (lambda: critical_pressure(10.0, 0.3, -1e5, 0.1), "modulus"),
        (lambda: tension_margin(10.0, 0.3, 1e5, -5.0, 0.1), "pressure"),
        (lambda: outer_fibre_bending_stress(10.0, 0.0, 1e5, 0.1, 0.0), "thickness"),
        (lambda: bending_moment(10.0, 0.1, 1e5, 0.1, 2.0), "theta"),
    ],
)
def test_invalid_inputs(call, name: str) -> None:
    with pytest.raises(ParameterError) as info:
        call()
    assert info.value.name == name
    assert name in str(info.value)
