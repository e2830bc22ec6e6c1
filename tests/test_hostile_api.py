"""Hostile arguments to the public Python API end in a clear ParameterError, or a right answer.

The cases the API fuzz (``tests/test_fuzz.py``) found: mismatched shapes, results that overflow
or underflow, arrays and lists where a single number belongs, a derivative order that is not an
integer, a surface that is not one.  Each error must name the parameter; where the fix changed
how a number is computed, the result is compared with the plain formula (ordinary inputs) or
with the exact value (extreme inputs the plain formula gets wrong).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tireshell import (
    BandParameters,
    Cleat,
    Drum,
    FlatRoad,
    ParameterError,
    Profile,
    alpha_squared,
    contact_shape,
    deflection_from_theta0,
    exact_patch_length,
    fit_load_scale,
    footprint_coordinate,
    foundation_ratio,
    geometric_length,
    kbar,
    load_scale,
    pbar,
    theta0_from_deflection,
    time_scale,
)
from tireshell.band.groups import product_of_powers
from tireshell.contact.surfaces import check_setting, check_surface

A, B, H, E, KF, RHO = 0.3665, 0.15, 0.008, 2e8, 2e5, 1100.0  # the report's tire [SI]


def _raises(call, name: str, *words: str) -> ParameterError:
    with pytest.raises(ParameterError) as info:
        call()
    assert info.value.name == name, str(info.value)
    for word in words:
        assert word in str(info.value), str(info.value)
    return info.value


# ------------------------------------------------------------------ shapes that do not broadcast

TWO, THREE = np.full(2, 1.0), np.full(3, 1.0)


@pytest.mark.parametrize(
    ("call", "name", "other"),
    [
        (lambda: alpha_squared(A * TWO, H * THREE), "thickness", "radius"),
        (lambda: kbar(A * TWO, H * THREE, E, KF), "thickness", "radius"),
        (lambda: kbar(A, H, E * TWO, KF * THREE), "foundation_modulus", "modulus"),
        (lambda: pbar(A * TWO, H, E, 1e5 * THREE), "pressure", "radius"),
        (lambda: foundation_ratio(A * TWO, H * THREE, E, KF), "thickness", "radius"),
        (lambda: time_scale(A * TWO, E * THREE, RHO), "modulus", "radius"),
        (lambda: theta0_from_deflection(A * TWO, 0.02 * THREE), "deflection", "radius"),
        (lambda: deflection_from_theta0(A * TWO, 0.3 * THREE), "theta0", "radius"),
        (lambda: geometric_length(A * TWO, 0.02 * THREE), "deflection", "radius"),
        (lambda: footprint_coordinate(A * TWO, 0.3 * THREE, 0.1), "theta0", "radius"),
        (lambda: footprint_coordinate(A, 0.3 * TWO, 0.1 * THREE), "theta", "theta0"),
        (lambda: contact_shape(0.3 * TWO, 0.1 * THREE), "theta", "theta0"),
        (lambda: alpha_squared(np.ones((2, 2)), []), "thickness", "radius"),
    ],
)
def test_mismatched_shapes_name_both_parameters_and_shapes(call, name, other):
    error = _raises(call, name, "shape (", other)
    assert "broadcasts" in error.valid


def test_shapes_that_broadcast_still_broadcast():
    got = kbar(A * np.ones((2, 1)), H * np.ones(3), E, KF)
    assert np.shape(got) == (2, 3)
    assert np.allclose(got, KF * A / (E * H), rtol=1e-15)


# ------------------------------------------------- overflow and underflow of the groups' products


@pytest.mark.parametrize(
    ("call", "names"),
    [
        (lambda: foundation_ratio(A, 1e-110, E, KF), "radius, thickness, modulus"),
        (lambda: time_scale(1e300, E, 1e300), "radius, modulus, density"),
        (lambda: pbar(1e300, 1e-300, 1.0, 1e10), "radius, thickness, modulus, pressure"),
        (lambda: kbar(1e300, 1e-10, 1e-300, 1e10), "radius, thickness, modulus"),
        (lambda: load_scale(1e-10, 1e300, thickness=1e-11, modulus=1e300), "radius, width"),
        (lambda: load_scale(1e-300, 1e300, foundation_modulus=1e300, K=1e-300), "radius, width"),
    ],
)
def test_a_product_that_overflows_is_refused_naming_its_inputs(call, names):
    with pytest.raises(ParameterError) as info:
        call()
    assert info.value.name.startswith(names)
    assert "overflows" in str(info.value)


def test_a_product_that_underflows_is_refused_not_returned_as_zero():
    with pytest.raises(ParameterError, match="underflows"):
        kbar(1e-300, 1e-301, 1e300, 1e-300)  # kbar = 1e-298: positive, below the smallest float
    with pytest.raises(ParameterError, match="underflows"):
        alpha_squared(1.0, 1e-200)  # 1e-400 / 12


def test_a_pbar_of_zero_pressure_is_zero_not_an_underflow():
    assert pbar(A, H, E, 0.0) == 0.0
    assert pbar(A, H, E, -1.65e5) == pytest.approx(-1.65e5 * A / (E * H), rel=1e-15)


def test_extreme_factors_whose_product_is_a_float_give_it():
    # k a/(E h) with k a and E h both overflowing: the plain formula returns inf/inf = NaN
    assert kbar(1e300, 300.0, 1e300, 1e300) == pytest.approx(1e300 / 300.0, rel=1e-15)
    # a sqrt(rho/E) with a^2 rho = 1e410 beyond the float range
    assert time_scale(1e200, 1.0, 1e10) == pytest.approx(1e205, rel=1e-15)
    # K = 12 (k/E)(a/h)^3 with (a/h)^3 = 1e330 beyond the float range
    assert foundation_ratio(1.0, 1e-110, 1.0, 1e-100) == pytest.approx(12e230, rel=1e-14)
    assert float(product_of_powers("x y^2", 1.0, x=(1e300, 1), y=(1e-200, 2))) == pytest.approx(
        1e-100, rel=1e-15
    )


def test_the_products_equal_the_plain_formulas_on_ordinary_inputs():
    rng = np.random.default_rng(7)
    n = 2000
    a, h = rng.uniform(0.2, 0.6, n), rng.uniform(0.002, 0.03, n)
    e, k = 10 ** rng.uniform(6, 10, n), 10 ** rng.uniform(4, 7, n)
    p, rho = rng.uniform(-1e6, 1e6, n), rng.uniform(500.0, 3000.0, n)
    pairs = [
        (alpha_squared(a, h), h**2 / (12.0 * a**2)),
        (kbar(a, h, e, k), k * a / (e * h)),
        (pbar(a, h, e, p), p * a / (e * h)),
        (foundation_ratio(a, h, e, k), 12.0 * (k / e) * (a / h) ** 3),
        (time_scale(a, e, rho), a * np.sqrt(rho / e)),
    ]
    for got, plain in pairs:
        np.testing.assert_allclose(got, plain, rtol=1e-14, atol=0)
    assert load_scale(A, B, thickness=H, modulus=E) == pytest.approx(
        B * E * H**3 / (12 * A**2), rel=1e-14
    )
    assert load_scale(A, B, foundation_modulus=KF, K=336.0) == pytest.approx(
        B * KF * A / 336.0, rel=1e-14
    )
    band = BandParameters.from_K(336.0, radius=A, thickness=H, modulus=E, density=RHO, damping=50.0)
    assert band.implied_foundation_modulus == pytest.approx(336.0 * E * H**3 / (12 * A**3), 1e-14)
    assert band.damping_parameter == pytest.approx(50.0 / (H * math.sqrt(E * RHO)), rel=1e-14)


# ------------------------------------------------------------------------------------ geometry


def test_geometry_without_intermediate_overflow():
    # 2a overflows in the plain H/(2a); theta0 = 2 asin(sqrt(1/4)) = pi/3
    assert theta0_from_deflection(1.5e308, 0.75e308) == pytest.approx(math.pi / 3, rel=1e-15)
    # 2 sqrt(H (2a - H)) with 2a beyond the float range but a small H
    assert geometric_length(1.5e308, 1e-300) == pytest.approx(2 * math.sqrt(3e8), rel=1e-15)
    assert deflection_from_theta0(1.5e308, 1.5) == pytest.approx(1.5e308 * (1 - math.cos(1.5)))


def test_geometry_on_ordinary_inputs_equals_the_plain_formulas():
    a = np.linspace(0.2, 0.6, 7)
    h = 0.3 * a * np.linspace(0.0, 1.0, 7)
    np.testing.assert_allclose(
        theta0_from_deflection(a, h), np.arccos(1 - h / a), rtol=1e-12, atol=1e-15
    )
    np.testing.assert_allclose(geometric_length(a, h), 2 * np.sqrt(h * (2 * a - h)), rtol=1e-14)


@pytest.mark.parametrize(
    ("call", "names"),
    [
        (lambda: geometric_length(1.7e308, 1.6e308), "radius, deflection"),
        (lambda: footprint_coordinate(1e306, 0.0, 1.57), "radius, theta0, theta"),
    ],
)
def test_a_geometric_result_beyond_the_float_range_is_refused(call, names):
    _raises(call, names, "overflows")


@pytest.mark.parametrize("derivative", [0.0, 1.5, -1, 5, True, None, "1", np.array([]), [1]])
def test_contact_shape_derivative_is_an_integer_from_0_to_4(derivative):
    _raises(lambda: contact_shape(0.3, 0.1, derivative), "derivative", "an integer from 0 to 4")


def test_contact_shape_takes_numpy_integers():
    assert contact_shape(0.3, 0.1, np.int64(2)) == contact_shape(0.3, 0.1, 2)


# ------------------------------------------------------------------------- the band parameters

GOOD = dict(radius=A, width=B, thickness=H, modulus=E, foundation_modulus=KF, density=RHO)


@pytest.mark.parametrize("name", [*GOOD, "damping"])
@pytest.mark.parametrize("bad", [[], [1.0], np.array([1.0, 2.0]), np.ones((2, 2))])
def test_band_parameters_fields_are_single_numbers(name, bad):
    _raises(lambda: BandParameters(**{**GOOD, name: bad}), name, "a single number")


def test_band_parameters_from_K_refuse_an_array_K():
    _raises(lambda: BandParameters.from_K([336.0]), "K", "a single number")


def test_band_parameters_whose_K_overflows_are_refused_at_construction():
    with pytest.raises(ParameterError, match="overflows"):
        BandParameters(**{**GOOD, "thickness": 1e-110})


@pytest.mark.parametrize("name", ["radius", "width"])
def test_load_scale_takes_single_numbers(name):
    args = {"radius": A, "width": B, name: []}
    _raises(lambda: load_scale(**args, thickness=H, modulus=E), name, "a single number")


# --------------------------------------------------------------------------------- calibration


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"deflection": []}, "deflection"),
        ({"deflection": [0.02, 0.03]}, "deflection"),
        ({"K": []}, "K"),
        ({"K": [336.0, 400.0]}, "K"),
        ({"surface": "abc"}, "surface"),
        ({"surface": float("nan")}, "surface"),
    ],
)
def test_exact_patch_length_refuses_arrays_and_non_surfaces(kwargs, name):
    args = {"radius": A, "deflection": 0.0254, "K": 336.0, **kwargs}
    _raises(lambda: exact_patch_length(**args), name)


H4 = [0.019, 0.0254, 0.032, 0.038]
W4 = [2400.0, 3300.0, 4300.0, 5300.0]


@pytest.mark.parametrize("surface", [float("nan"), "abc", np.array([]), 1.0])
def test_fit_load_scale_refuses_a_surface_that_is_not_one(surface):
    _raises(lambda: fit_load_scale(A, H4, W4, K=336.0, surface=surface), "surface", "a Surface")


@pytest.mark.parametrize("K", [np.array([]), [336.0], np.array([336.0, 400.0])])
def test_fit_load_scale_refuses_an_array_K(K):
    _raises(lambda: fit_load_scale(A, H4, W4, K=K), "K", "a single number")


# ------------------------------------------------------------------------------------ surfaces


def test_check_surface():
    assert isinstance(check_surface(None), FlatRoad)
    drum = Drum(1.0)
    assert check_surface(drum) is drum
    _raises(lambda: check_surface("flat"), "surface", "a Surface")
    _raises(lambda: check_surface(np.array([]), "road"), "road")


@pytest.mark.parametrize("deflection", [[], [0.01, 0.02], np.zeros((1, 1))])
def test_check_setting_refuses_an_array_deflection(deflection):
    _raises(lambda: check_setting(A, deflection), "deflection", "a single number")


HOSTILE = [None, float("nan"), float("inf"), -1.0, [], np.array([1.0, 2.0]), "abc"]


@pytest.mark.parametrize("shape", [np.array([]), np.array(["a", "b"]), None, 1, "", "square"])
def test_cleat_shape_is_one_of_the_choices(shape):
    _raises(lambda: Cleat(0.005, 0.15, shape=shape), "cleat_shape", "'rect' or 'round'")


@pytest.mark.parametrize("field", ["height", "width", "position"])
@pytest.mark.parametrize("bad", HOSTILE)
def test_cleat_numbers_are_single_finite_numbers(field, bad):
    if field == "position" and isinstance(bad, float) and bad == -1.0:
        return  # a cleat behind the axle
    args = {"height": 0.005, "width": 0.15, "position": 0.0, field: bad}
    _raises(lambda: Cleat(**args), f"cleat_{field}")


def test_cleat_stores_python_floats():
    cleat = Cleat(np.float64(0.005), [0.15][0], np.array(0.01))
    assert all(type(v) is float for v in (cleat.height, cleat.width, cleat.position))


@pytest.mark.parametrize("bad", [*HOSTILE, 1e13, 1e300])
def test_drum_radius_is_a_single_positive_number_up_to_the_limit(bad):
    _raises(lambda: Drum(bad), "drum_radius")


def test_the_largest_drum_is_the_flat_road():
    theta = np.linspace(-0.3, 0.3, 7)
    np.testing.assert_allclose(
        Drum(1e12).gap(A, 0.02, theta), FlatRoad().gap(A, 0.02, theta), rtol=0, atol=1e-12
    )


@pytest.mark.parametrize(
    ("x", "elevation", "name"),
    [
        ([-1e308, 1e308], [0.0, 0.0], "profile x"),
        ([-1.0, 1.0], [-1e300, -1e300], "profile elevation"),
        (None, [0.0, 0.0], "profile x"),
        ([-1.0, 1.0], "abc", "profile elevation"),
        ([-1.0, 1.0], [0.0, float("nan")], "profile elevation"),
    ],
)
def test_profile_points_are_finite_and_within_the_length_limit(x, elevation, name):
    _raises(lambda: Profile(x, elevation), name)


def test_profile_far_point_is_numbered_from_1():
    error = _raises(lambda: Profile([-1.0, 0.0, 2e12], [0.0, 0.0, 0.0]), "profile x")
    assert error.where == "point 3"


def test_a_profile_deep_below_the_band_fits_it():
    Profile([-1.0, 1.0], [-1e12, -1e12]).validate(A, 0.02)  # no contact, no error
