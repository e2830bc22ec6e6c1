"""Band parameters and the report's dimensionless groups (Section III, Eqs. 11 and 17).

The groups are checked by what they mean, not by their formulas: ``alpha^2`` is the squared
slenderness of the band (radius of gyration of its section over its radius, the second moment
integrated numerically), ``pbar`` the hoop strain that the pressure causes (the free body of half
the ring), ``kbar`` the foundation pressure in the units of ``pbar``, ``K = kbar/alpha^2``
(Eq. 17); all are the same in any consistent units.  The time scale is checked against the
breathing vibration of the free ring (Eq. 6), the damping parameter and the load scale by the
chain rule and the force on the band.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate

from tireshell.band.equations import BandFields, linear_shell
from tireshell.band.parameters import (
    BandParameters,
    alpha_squared,
    foundation_ratio,
    kbar,
    load_scale,
    pbar,
    time_scale,
)
from tireshell.common.checks import check_deflection, reject_first
from tireshell.common.errors import ParameterError

RNG_SEED = 20240517
INCH = 0.0254  # [m], exact
PSI = 4.4482216152605 / INCH**2  # lbf/in^2 [Pa], from the exact pound-force


def _random_bands(n: int = 500) -> tuple[np.ndarray, ...]:
    rng = np.random.default_rng(RNG_SEED)
    a = 10 ** rng.uniform(-2, 1, n)  # radius [m]
    h = a * 10 ** rng.uniform(-4, -0.1, n)  # thickness, h < a
    e = 10 ** rng.uniform(5, 11, n)  # Young's modulus [Pa]
    k = 10 ** rng.uniform(2, 8, n)  # foundation modulus [Pa]
    return a, h, e, k


def _slenderness_squared(a: float, h: float, b: float = 0.2) -> float:
    """``(r_g/a)^2`` with ``r_g^2 = I/A`` of a ``b x h`` section, ``I`` by quadrature."""
    second_moment, _ = integrate.quad(lambda y: b * y**2, -h / 2, h / 2, epsabs=0, epsrel=1e-13)
    return second_moment / (b * h) / a**2


def _hoop_strain(a: float, h: float, e: float, p: float) -> float:
    """Hoop strain of a ring under a uniform pressure, from the free body of half the ring.

    The pressure on the half ring ``0 < theta < pi`` has the resultant ``int p a sin(theta)``
    (per unit width) across the cut, carried by the two cut sections: ``2 N = 2 sigma h``.
    """
    resultant, _ = integrate.quad(lambda t: p * a * math.sin(t), 0.0, math.pi, epsrel=1e-13)
    return resultant / (2.0 * h) / e


# --------------------------------------------------------------------------------------------
# Eqs. (11) and (17): what the groups mean
# --------------------------------------------------------------------------------------------


def test_eq17_equals_kbar_over_alpha_squared() -> None:
    """K of Eq. (17) is kbar of Eq. (11) over alpha^2 of Section III."""
    a, h, e, k = _random_bands()
    K = np.asarray(foundation_ratio(a, h, e, k))
    ratio = np.asarray(kbar(a, h, e, k)) / np.asarray(alpha_squared(a, h))
    np.testing.assert_allclose(K, ratio, rtol=1e-13, atol=0)


@pytest.mark.parametrize(("a", "h"), [(0.35, 0.01), (2.0, 0.3), (14.0, 0.5), (0.01, 1e-6)])
def test_alpha_squared_is_the_squared_slenderness(a: float, h: float) -> None:
    assert alpha_squared(a, h) == pytest.approx(_slenderness_squared(a, h), rel=1e-12)


@pytest.mark.parametrize("p", [1.0e5, 2.4e5, 3.0])
def test_pbar_is_the_hoop_strain_of_the_pressure(p: float) -> None:
    a, h, e = 0.4, 0.02, 2.0e9
    strain = _hoop_strain(a, h, e, p)
    assert pbar(a, h, e, p) == pytest.approx(strain, rel=1e-12)
    # either sign: an outward pressure gives the opposite strain
    assert pbar(a, h, e, -p) == pytest.approx(-strain, rel=1e-12)
    assert pbar(a, h, e, 0.0) == 0.0


def test_kbar_is_the_foundation_pressure_in_units_of_pbar() -> None:
    """In Eq. (9) the foundation term ``kbar zeta`` is the pressure ``k zeta`` as a ``pbar``."""
    a, h, e, k = _random_bands(50)
    zeta = np.linspace(-0.05, 0.05, 50)
    np.testing.assert_allclose(
        np.asarray(kbar(a, h, e, k)) * zeta, pbar(a, h, e, k * zeta), rtol=1e-14, atol=0
    )


def test_groups_are_the_same_in_any_units() -> None:
    """Lengths in inches and pressures in psi give the same dimensionless groups as SI."""
    a, h, e, k, p = 0.3665, 0.0081, 2.1e8, 4.4e4, 1.65e5
    si = (
        alpha_squared(a, h),
        kbar(a, h, e, k),
        pbar(a, h, e, p),
        foundation_ratio(a, h, e, k),
    )
    a_in, h_in, e_psi, k_psi, p_psi = a / INCH, h / INCH, e / PSI, k / PSI, p / PSI
    imperial = (
        alpha_squared(a_in, h_in),
        kbar(a_in, h_in, e_psi, k_psi),
        pbar(a_in, h_in, e_psi, p_psi),
        foundation_ratio(a_in, h_in, e_psi, k_psi),
    )
    np.testing.assert_allclose(imperial, si, rtol=1e-13)


def test_eq17_scaling_laws() -> None:
    """K is linear in k/E and cubic in a/h: doubling a multiplies K by 8, doubling h divides it."""
    base = foundation_ratio(0.3, 0.012, 3.0e8, 2.0e5)
    assert foundation_ratio(0.3, 0.012, 3.0e8, 4.0e5) == pytest.approx(2 * base, rel=1e-14)
    assert foundation_ratio(0.3, 0.012, 6.0e8, 2.0e5) == pytest.approx(base / 2, rel=1e-14)
    assert foundation_ratio(0.6, 0.012, 3.0e8, 2.0e5) == pytest.approx(8 * base, rel=1e-14)
    assert foundation_ratio(0.3, 0.024, 3.0e8, 2.0e5) == pytest.approx(base / 8, rel=1e-14)


def test_broadcasting_matches_element_by_element() -> None:
    a = np.array([[0.3], [0.4]])
    h = np.array([0.01, 0.02, 0.03])
    grid_k = np.asarray(foundation_ratio(a, h, 1e8, 1e5))
    grid_alpha = np.asarray(alpha_squared(a, h))
    assert grid_k.shape == grid_alpha.shape == (2, 3)
    for i, j in np.ndindex(2, 3):
        scalar_k = foundation_ratio(float(a[i, 0]), float(h[j]), 1e8, 1e5)
        assert grid_k[i, j] == pytest.approx(scalar_k, rel=1e-15)
        assert grid_alpha[i, j] == pytest.approx(
            alpha_squared(float(a[i, 0]), float(h[j])), rel=1e-15
        )
    # a scalar in, a Python float out
    assert isinstance(foundation_ratio(0.3, 0.01, 1e8, 1e5), float)


def test_band_parameters_are_the_groups_of_its_fields() -> None:
    """Every property of a dimensional band, by the meanings above, and the same in inches."""
    a, h, e, k, b, rho = 0.35, 0.012, 2.0e8, 1.3e5, 0.2, 1100.0
    band = BandParameters(
        radius=a, width=b, thickness=h, modulus=e, foundation_modulus=k, density=rho
    )
    assert band.alpha_squared == pytest.approx(_slenderness_squared(a, h), rel=1e-12)
    assert band.pbar(2.0e4) == pytest.approx(_hoop_strain(a, h, e, 2.0e4), rel=1e-12)
    assert band.kbar * 0.03 == pytest.approx(band.pbar(k * 0.03), rel=1e-14)
    assert band.K == pytest.approx(band.kbar / band.alpha_squared, rel=1e-13)
    assert band.implied_foundation_modulus == k
    assert band.operator.K == band.K
    # the same band in inches, psi and lbf s^2/in^4
    imperial = BandParameters(
        radius=a / INCH,
        width=b / INCH,
        thickness=h / INCH,
        modulus=e / PSI,
        foundation_modulus=k / PSI,
        density=rho * INCH**2 / PSI,
    )
    for name in ("K", "alpha_squared", "kbar", "time_scale"):
        assert getattr(imperial, name) == pytest.approx(getattr(band, name), rel=1e-13), name
    assert imperial.pbar(2.0e4 / PSI) == pytest.approx(band.pbar(2.0e4), rel=1e-13)


# --------------------------------------------------------------------------------------------
# Time scale, tau = (t/a) sqrt(E/rho)
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize(("a", "e", "rho"), [(0.35, 1.0e8, 1000.0), (0.3, 2.0e11, 7800.0)])
def test_time_scale_is_set_by_the_breathing_vibration(a: float, e: float, rho: float) -> None:
    """The free ring breathes at ``omega = sqrt(E/rho)/a`` (Love, *Treatise*, Sec. 294).

    In ``tau = t/T``, ``zeta_tautau = T^2 zeta_tt = -(T omega)^2 zeta``; with the time scale
    ``T`` the membrane terms of Eq. (6a) balance the inertia exactly, leaving the (thin-ring)
    bending term ``alpha^2 zeta``.
    """
    h = 0.01
    omega = math.sqrt(e / rho) / a
    zeta = np.full(32, 1e-3)
    T = time_scale(a, e, rho)
    alpha2 = alpha_squared(a, h)
    fields = BandFields.from_samples(zeta, 0.0 * zeta)
    r_a, _ = linear_shell(fields, alpha2, zeta_tt=-((T * omega) ** 2) * zeta)
    # the rest is (1 - (T omega)^2) zeta: zero to rounding
    np.testing.assert_allclose(r_a - alpha2 * zeta, 0.0, rtol=0, atol=1e-14 * zeta.max())
    band = BandParameters(radius=a, thickness=h, modulus=e, foundation_modulus=1e5, density=rho)
    assert band.time_scale == pytest.approx(T, rel=1e-15)
    # seconds in any units: a in inches, E in psi, rho in lbf s^2/in^4
    assert time_scale(a / INCH, e / PSI, rho * INCH**2 / PSI) == pytest.approx(T, rel=1e-13)


def test_time_scale_scaling() -> None:
    base = time_scale(0.3, 2e8, 900.0)
    assert time_scale(0.6, 2e8, 900.0) == pytest.approx(2 * base, rel=1e-14)
    assert time_scale(0.3, 8e8, 900.0) == pytest.approx(base / 2, rel=1e-14)
    assert time_scale(0.3, 2e8, 3600.0) == pytest.approx(2 * base, rel=1e-14)


def test_damping_parameter_and_load_scale() -> None:
    """Coefficient of d zeta/d tau in Eq. (9) divided by E h/a, and the force per unit load."""
    a, h, e, rho, c, b = 0.3, 0.01, 2.0e8, 1200.0, 50.0, 0.2
    band = BandParameters(
        radius=a, width=b, thickness=h, modulus=e, foundation_modulus=1e5, density=rho, damping=c
    )
    # c dzeta/dt as a pbar, with dt = T dtau: (c/T) dzeta/dtau a/(E h)
    assert band.damping_parameter * 0.7 == pytest.approx(
        band.pbar(c * 0.7 / band.time_scale), rel=1e-14
    )
    # integral of pbar/alpha^2 dtheta times load_scale = integral of p b a dtheta (a force)
    p = 1.0e4
    q = band.pbar(p) / band.alpha_squared
    assert q * band.load_scale == pytest.approx(p * b * a, rel=1e-14)
    # by Eq. (17) the load scale follows from the foundation modulus and K as well
    by_foundation = load_scale(a, b, foundation_modulus=1e5, K=band.K)
    assert by_foundation == pytest.approx(band.load_scale, rel=1e-13)
    from_K = BandParameters.from_K(band.K, radius=a, width=b)
    with pytest.raises(ParameterError):
        _ = from_K.load_scale  # neither thickness and modulus nor the foundation modulus


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"thickness": 0.01, "modulus": 1e8, "foundation_modulus": 1e5}, "foundation_modulus"),
        ({"thickness": 0.01}, "modulus"),
        ({"modulus": 1e8}, "thickness"),
        ({"foundation_modulus": 1e5}, "K"),
        ({}, "thickness"),
        ({"thickness": 0.01, "modulus": -1e8}, "modulus"),
        ({"foundation_modulus": 1e5, "K": 0.0}, "K"),
    ],
)
def test_load_scale_names_the_missing_or_bad_parameter(kwargs: dict, name: str) -> None:
    with pytest.raises(ParameterError) as info:
        load_scale(0.3, 0.2, **kwargs)
    assert info.value.name == name


def test_load_scale_needs_the_width() -> None:
    with pytest.raises(ParameterError) as info:
        load_scale(0.3, None, thickness=0.01, modulus=1e8)
    assert info.value.name == "width"


# --------------------------------------------------------------------------------------------
# from_K
# --------------------------------------------------------------------------------------------


def test_from_K_alone() -> None:
    band = BandParameters.from_K(336)
    assert band.K == 336.0
    assert isinstance(band.K, float)
    assert band.operator.K == 336.0
    with pytest.raises(ParameterError, match="radius") as info:
        _ = band.alpha_squared
    assert info.value.name == "radius"


def test_from_K_with_dimensions_round_trip() -> None:
    """The foundation modulus implied by K, fed back into a dimensional band, gives K again."""
    a, h, e, K = 0.36, 0.011, 3.0e8, 284.0
    band = BandParameters.from_K(K, radius=a, thickness=h, modulus=e)
    assert band.K == K
    assert band.alpha_squared == pytest.approx(_slenderness_squared(a, h), rel=1e-12)
    again = BandParameters(
        radius=a, thickness=h, modulus=e, foundation_modulus=band.implied_foundation_modulus
    )
    assert again.K == pytest.approx(K, rel=1e-13)
    assert again.kbar == pytest.approx(band.kbar, rel=1e-13)
    assert again.alpha_squared == band.alpha_squared


@pytest.mark.parametrize("bad", [0.0, -3.0, math.nan, math.inf, -math.inf])
def test_from_K_invalid(bad: float) -> None:
    with pytest.raises(ParameterError, match="K") as info:
        BandParameters.from_K(bad)
    assert info.value.name == "K"


def test_from_K_and_foundation_modulus_conflict() -> None:
    with pytest.raises(ParameterError, match="K") as info:
        BandParameters.from_K(300.0, radius=0.3, thickness=0.01, modulus=1e8, foundation_modulus=1)
    assert info.value.name == "K"


# --------------------------------------------------------------------------------------------
# Invalid inputs
# --------------------------------------------------------------------------------------------

GOOD = {
    "foundation_modulus": 1.0e5,
    "modulus": 1.0e8,
    "radius": 0.35,
    "thickness": 0.01,
    "density": 1000.0,
    "pressure": 1.0e5,
}

# the parameters of each function, in its argument order
FUNCTIONS = {
    "alpha_squared": (alpha_squared, ("radius", "thickness")),
    "kbar": (kbar, ("radius", "thickness", "modulus", "foundation_modulus")),
    "pbar": (pbar, ("radius", "thickness", "modulus", "pressure")),
    "foundation_ratio": (
        foundation_ratio,
        ("radius", "thickness", "modulus", "foundation_modulus"),
    ),
    "time_scale": (time_scale, ("radius", "modulus", "density")),
}

CASES = [
    (fname, param, bad)
    for fname, (_, params) in FUNCTIONS.items()
    for param in params
    for bad in (0.0, -1.0, math.nan, math.inf, -math.inf)
    if not (param == "pressure" and bad in (0.0, -1.0))  # pressure may have either sign
]


@pytest.mark.parametrize(("fname", "param", "bad"), CASES)
def test_invalid_scalar_inputs_name_the_parameter(fname: str, param: str, bad: float) -> None:
    func, params = FUNCTIONS[fname]
    args = [bad if p == param else GOOD[p] for p in params]
    with pytest.raises(ParameterError) as info:
        func(*args)
    assert info.value.name == param
    assert info.value.where == ""
    assert param in str(info.value)


@pytest.mark.parametrize("fname", ["alpha_squared", "foundation_ratio"])
def test_invalid_array_element_named(fname: str) -> None:
    func, params = FUNCTIONS[fname]
    arrays = {"thickness": np.array([0.02, 0.01, 0.03]), "radius": np.array([0.3, 0.4, -0.3])}
    args = [arrays.get(p, GOOD[p]) for p in params]
    with pytest.raises(ParameterError, match=r"radius \(element 2\)") as info:
        func(*args)
    assert info.value.name == "radius"
    assert info.value.where == "element 2"
    assert info.value.value == -0.3


@pytest.mark.parametrize("h_over_a", [1.0, 1.5, 100.0])
def test_thickness_not_less_than_radius(h_over_a: float) -> None:
    a = 0.35
    for call in (
        lambda: alpha_squared(a, h_over_a * a),
        lambda: foundation_ratio(a, h_over_a * a, 1e8, 1e5),
        lambda: kbar(a, h_over_a * a, 1e8, 1e5),
        lambda: pbar(a, h_over_a * a, 1e8, 1e5),
        lambda: BandParameters(
            radius=a, thickness=h_over_a * a, modulus=1e8, foundation_modulus=1e5
        ),
        lambda: BandParameters.from_K(300.0, radius=a, thickness=h_over_a * a),
        lambda: alpha_squared(np.array([a, a]), np.array([0.01, h_over_a * a])),
    ):
        with pytest.raises(ParameterError, match="thickness") as info:
            call()
        assert info.value.name == "thickness"


def test_non_numeric_input() -> None:
    with pytest.raises(ParameterError, match="radius") as info:
        alpha_squared("big", 0.01)  # type: ignore[arg-type]
    assert info.value.name == "radius"


@pytest.mark.parametrize(
    ("missing", "kwargs"),
    [
        ("foundation_modulus", {"radius": 0.3, "thickness": 0.01, "modulus": 1e8}),
        ("modulus", {"radius": 0.3, "thickness": 0.01, "foundation_modulus": 1e5}),
        ("thickness", {"radius": 0.3, "modulus": 1e8, "foundation_modulus": 1e5}),
        ("radius", {"thickness": 0.01, "modulus": 1e8, "foundation_modulus": 1e5}),
        ("radius", {}),
    ],
)
def test_incomplete_band_parameters(missing: str, kwargs: dict[str, float]) -> None:
    with pytest.raises(ParameterError) as info:
        BandParameters(**kwargs)
    assert info.value.name == missing
    assert missing in str(info.value)


@pytest.mark.parametrize(
    "name", ["radius", "width", "thickness", "modulus", "foundation_modulus", "density"]
)
@pytest.mark.parametrize("bad", [0.0, -2.0, math.nan, math.inf])
def test_band_parameters_invalid_field(name: str, bad: float) -> None:
    kwargs = {
        "radius": 0.35,
        "width": 0.2,
        "thickness": 0.01,
        "modulus": 1e8,
        "foundation_modulus": 1e5,
        "density": 1000.0,
    }
    kwargs[name] = bad
    with pytest.raises(ParameterError) as info:
        BandParameters(**kwargs)
    assert info.value.name == name
    assert name in str(info.value)


@pytest.mark.parametrize("bad", [-1.0, math.nan, math.inf])
def test_band_parameters_invalid_damping(bad: float) -> None:
    with pytest.raises(ParameterError, match="damping") as info:
        BandParameters.from_K(300.0, damping=bad)
    assert info.value.name == "damping"


def test_missing_dimension_for_property_is_named() -> None:
    band = BandParameters.from_K(300.0, radius=0.3, thickness=0.01)
    with pytest.raises(ParameterError, match="modulus") as info:
        _ = band.implied_foundation_modulus
    assert info.value.name == "modulus"
    with pytest.raises(ParameterError, match="density") as info:
        BandParameters.from_K(300.0, radius=0.3, modulus=1e8).time_scale  # noqa: B018
    assert info.value.name == "density"
    with pytest.raises(ParameterError, match="width") as info:
        BandParameters.from_K(300.0, radius=0.3, thickness=0.01, modulus=1e8).load_scale  # noqa: B018
    assert info.value.name == "width"


def test_reject_first_names_the_first_bad_element() -> None:
    """The shared check: first bad element (flat index), its value, a per-element message."""
    arr = np.array([[1.0, -2.0], [-3.0, 4.0]])
    with pytest.raises(ParameterError) as info:
        reject_first("x", arr, arr < 0, lambda i: f"> bound[{i}]")
    assert str(info.value) == "x (element 1) = -2.0 is invalid: must be > bound[1]"
    with pytest.raises(ParameterError) as info:
        reject_first("x", np.array(-1.0), np.array(True), "> 0")
    assert str(info.value) == "x = -1.0 is invalid: must be > 0"
    reject_first("x", arr, arr > 10.0, lambda i: pytest.fail("called without a bad element"))
    # the per-element bound of check_deflection
    with pytest.raises(ParameterError) as info:
        check_deflection("deflection", [[0.1], [0.5]], [0.6, 0.4])
    assert str(info.value) == (
        "deflection (element 3) = 0.5 is invalid: must be in [0, radius) = [0, 0.4)"
    )
