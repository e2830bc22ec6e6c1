"""Band parameters and the report's dimensionless groups (Section III, Eqs. 11 and 17)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tireshell._validation import ParameterError
from tireshell.parameters import (
    BandParameters,
    alpha_squared,
    foundation_ratio,
    kbar,
    pbar,
    time_scale,
)

RNG_SEED = 20240517


def _random_bands(n: int = 500) -> tuple[np.ndarray, ...]:
    rng = np.random.default_rng(RNG_SEED)
    a = 10 ** rng.uniform(-2, 1, n)  # radius [m]
    h = a * 10 ** rng.uniform(-4, -0.1, n)  # thickness, h < a
    e = 10 ** rng.uniform(5, 11, n)  # Young's modulus [Pa]
    k = 10 ** rng.uniform(2, 8, n)  # foundation modulus [Pa]
    return a, h, e, k


# --------------------------------------------------------------------------------------------
# Eq. (17)
# --------------------------------------------------------------------------------------------


def test_eq17_equals_kbar_over_alpha_squared() -> None:
    """K = 12 (k/E)(a/h)^3 (Eq. 17) is kbar/alpha^2 with kbar of Eq. (11), alpha^2 of Sec. III."""
    a, h, e, k = _random_bands()
    K = np.asarray(foundation_ratio(k, e, a, h))
    ratio = np.asarray(kbar(k, a, e, h)) / np.asarray(alpha_squared(a, h))
    np.testing.assert_allclose(K, ratio, rtol=1e-13, atol=0)
    # and the printed right-hand side of Eq. (17), evaluated element by element in Python floats
    by_hand = [12.0 * (ki / ei) * (ai / hi) ** 3 for ai, hi, ei, ki in zip(a, h, e, k, strict=True)]
    np.testing.assert_allclose(K, by_hand, rtol=1e-13, atol=0)


def test_separate_groups_by_hand() -> None:
    # alpha^2 = h^2/(12 a^2), kbar = k a/(E h), pbar = p a/(E h)
    assert alpha_squared(2.0, 0.3) == pytest.approx(0.09 / 48.0, rel=1e-15)
    assert kbar(3.0e5, 0.4, 2.0e9, 0.02) == pytest.approx(3.0e5 * 0.4 / (2.0e9 * 0.02), rel=1e-15)
    assert pbar(-1.5e5, 0.4, 2.0e9, 0.02) == pytest.approx(-1.5e5 * 0.4 / 4.0e7, rel=1e-15)
    # 12 * 1e-3 * 35^3 = 514.5
    assert foundation_ratio(1.0e5, 1.0e8, 0.35, 0.01) == pytest.approx(514.5, rel=1e-14)


def test_eq17_scaling_laws() -> None:
    """K is linear in k/E and cubic in a/h: doubling a multiplies K by 8, doubling h divides it."""
    base = foundation_ratio(2.0e5, 3.0e8, 0.3, 0.012)
    assert foundation_ratio(4.0e5, 3.0e8, 0.3, 0.012) == pytest.approx(2 * base, rel=1e-14)
    assert foundation_ratio(2.0e5, 6.0e8, 0.3, 0.012) == pytest.approx(base / 2, rel=1e-14)
    assert foundation_ratio(2.0e5, 3.0e8, 0.6, 0.012) == pytest.approx(8 * base, rel=1e-14)
    assert foundation_ratio(2.0e5, 3.0e8, 0.3, 0.024) == pytest.approx(base / 8, rel=1e-14)
    # dimensionless: the same in inches/psi as in metres/pascals
    inch, psi = 0.0254, 6894.757293168361
    si = foundation_ratio(50 * psi, 1e4 * psi, 14 * inch, 0.5 * inch)
    imperial = foundation_ratio(50.0, 1e4, 14.0, 0.5)
    assert si == pytest.approx(imperial, rel=1e-13)


def test_broadcasting() -> None:
    a = np.array([[0.3], [0.4]])
    h = np.array([0.01, 0.02, 0.03])
    assert np.shape(foundation_ratio(1e5, 1e8, a, h)) == (2, 3)
    assert np.shape(alpha_squared(a, h)) == (2, 3)
    assert isinstance(foundation_ratio(1e5, 1e8, 0.3, 0.01), float)


def test_band_parameters_properties() -> None:
    a, h, e, k, b, rho = 0.35, 0.012, 2.0e8, 1.3e5, 0.2, 1100.0
    band = BandParameters(
        radius=a, width=b, thickness=h, modulus=e, foundation_modulus=k, density=rho
    )
    assert band.K == pytest.approx(12 * (k / e) * (a / h) ** 3, rel=1e-14)
    assert band.alpha_squared == pytest.approx(h**2 / (12 * a**2), rel=1e-14)
    assert band.kbar == pytest.approx(k * a / (e * h), rel=1e-14)
    assert band.kbar / band.alpha_squared == pytest.approx(band.K, rel=1e-13)
    assert band.implied_foundation_modulus == k
    assert band.pbar(2.0e4) == pytest.approx(2.0e4 * a / (e * h), rel=1e-14)


# --------------------------------------------------------------------------------------------
# Time scale, tau = (t/a) sqrt(E/rho)
# --------------------------------------------------------------------------------------------


def test_time_scale_inverts_dimensionless_time() -> None:
    a, e, rho = 0.35, 1.0e8, 1000.0
    t_per_tau = time_scale(a, e, rho)
    # tau = t/a sqrt(E/rho): one unit of tau is t_per_tau seconds
    assert (t_per_tau / a) * math.sqrt(e / rho) == pytest.approx(1.0, rel=1e-15)
    assert t_per_tau == pytest.approx(0.35 * math.sqrt(1e-5), rel=1e-15)
    # a / (wave speed sqrt(E/rho)): the time a bar wave takes to cross one radius
    assert t_per_tau == pytest.approx(a / math.sqrt(e / rho), rel=1e-15)
    band = BandParameters(radius=a, thickness=0.01, modulus=e, foundation_modulus=1e5, density=rho)
    assert band.time_scale == pytest.approx(t_per_tau, rel=1e-15)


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
    # c dzeta/dt * a/(E h), with dt = T dtau, T = a sqrt(rho/E)
    t_scale = a * math.sqrt(rho / e)
    assert band.damping_parameter == pytest.approx(c * a / (e * h) / t_scale, rel=1e-14)
    # integral of pbar/alpha^2 dtheta times load_scale = integral of p b a dtheta (a force)
    p = 1.0e4
    q = (p * a / (e * h)) / (h**2 / (12 * a**2))
    assert q * band.load_scale == pytest.approx(p * b * a, rel=1e-14)


# --------------------------------------------------------------------------------------------
# from_K
# --------------------------------------------------------------------------------------------


def test_from_K_alone() -> None:
    band = BandParameters.from_K(336)
    assert band.K == 336.0
    assert isinstance(band.K, float)
    with pytest.raises(ParameterError, match="radius") as info:
        _ = band.alpha_squared
    assert info.value.name == "radius"


def test_from_K_with_dimensions_round_trip() -> None:
    a, h, e, K = 0.36, 0.011, 3.0e8, 284.0
    band = BandParameters.from_K(K, radius=a, thickness=h, modulus=e)
    assert band.K == K
    assert band.alpha_squared == pytest.approx(h**2 / (12 * a**2), rel=1e-14)
    assert band.kbar == pytest.approx(K * h**2 / (12 * a**2), rel=1e-14)
    k = band.implied_foundation_modulus
    # Eq. (17) solved for k by hand, and fed back into a dimensional band
    assert k == pytest.approx(K * e * h**3 / (12 * a**3), rel=1e-14)
    again = BandParameters(radius=a, thickness=h, modulus=e, foundation_modulus=k)
    assert again.K == pytest.approx(K, rel=1e-13)
    assert again.kbar == pytest.approx(band.kbar, rel=1e-13)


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

FUNCTIONS = {
    "alpha_squared": (alpha_squared, ("radius", "thickness")),
    "kbar": (kbar, ("foundation_modulus", "radius", "modulus", "thickness")),
    "pbar": (pbar, ("pressure", "radius", "modulus", "thickness")),
    "foundation_ratio": (
        foundation_ratio,
        ("foundation_modulus", "modulus", "radius", "thickness"),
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
    assert info.value.name.startswith(param)
    assert param in str(info.value)


@pytest.mark.parametrize("fname", ["alpha_squared", "foundation_ratio"])
def test_invalid_array_element_named(fname: str) -> None:
    func, params = FUNCTIONS[fname]
    arrays = {"thickness": np.array([0.02, 0.01, 0.03]), "radius": np.array([0.3, 0.4, -0.3])}
    args = [arrays.get(p, GOOD[p]) for p in params]
    with pytest.raises(ParameterError, match=r"radius \(element 2\)") as info:
        func(*args)
    assert info.value.value == -0.3


@pytest.mark.parametrize("h_over_a", [1.0, 1.5, 100.0])
def test_thickness_not_less_than_radius(h_over_a: float) -> None:
    a = 0.35
    for call in (
        lambda: alpha_squared(a, h_over_a * a),
        lambda: foundation_ratio(1e5, 1e8, a, h_over_a * a),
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
    with pytest.raises(ParameterError, match="radius"):
        alpha_squared("big", 0.01)  # type: ignore[arg-type]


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
    with pytest.raises(ParameterError, match="damping"):
        BandParameters.from_K(300.0, damping=bad)


def test_missing_dimension_for_property_is_named() -> None:
    band = BandParameters.from_K(300.0, radius=0.3, thickness=0.01)
    with pytest.raises(ParameterError, match="modulus"):
        _ = band.implied_foundation_modulus
    with pytest.raises(ParameterError, match="density"):
        BandParameters.from_K(300.0, radius=0.3, modulus=1e8).time_scale  # noqa: B018
    with pytest.raises(ParameterError, match="width"):
        BandParameters.from_K(300.0, radius=0.3, thickness=0.01, modulus=1e8).load_scale  # noqa: B018
