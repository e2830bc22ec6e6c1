"""Rigid surfaces and their gap functions ``g = 1 - s(theta)/a`` (Eqs. 13-15 and Section V).

References are independent of :mod:`tireshell.contact.surfaces`: Eq. (13) as printed, the drum
crossing found by root-finding along the ray, sympy derivatives of the closed forms (and of a
composite function for the Taylor arithmetic of :mod:`tireshell.contact.surfaces.jets`),
brute-force ray marching (a point-in-solid test stepped along each ray, then bisection) for the
cleats and measured profiles, and every ray against every segment for
:mod:`tireshell.contact.surfaces.rays`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from scipy.optimize import brentq

from tireshell.common.errors import ParameterError
from tireshell.contact.surfaces import Cleat, Drum, FlatRoad, Profile, surface_point
from tireshell.contact.surfaces.jets import (
    jet_cos_sin,
    jet_div,
    jet_mul,
    jet_sqrt,
    jet_to_derivatives,
)
from tireshell.contact.surfaces.rays import ray_polyline_distance
from tireshell.io.profiles import read_profile

A, H = 0.35, 0.03


# --------------------------------------------------------------------------------------------
# Independent references
# --------------------------------------------------------------------------------------------


def eq13(a: float, h: float, theta: np.ndarray) -> np.ndarray:
    """Eq. (13) with Eq. (14): ``1 - cos(theta0)/cos(theta)``, ``cos(theta0) = 1 - H/a``."""
    theta0 = math.acos(1.0 - h / a)
    return 1.0 - math.cos(theta0) / np.cos(theta)


def drum_gap_brentq(a: float, h: float, R: float, theta: float) -> float:
    """Nearest crossing of the ray ``s (sin t, -cos t)`` with the drum circle, by brentq."""
    centre = np.array([0.0, -(a - h + R)])
    d = -centre[1]
    direction = np.array([math.sin(theta), -math.cos(theta)])

    def f(s: float) -> float:
        p = s * direction - centre
        return float(p @ p - R * R)

    closest = d * math.cos(theta)  # foot of the perpendicular from the centre to the ray
    if math.cos(theta) <= 0.0 or f(closest) > 0.0:
        return -math.inf
    s = brentq(f, 0.0, closest, xtol=1e-15, rtol=1e-15)
    return 1.0 - s / a


def march(
    inside: Callable[[np.ndarray, np.ndarray], np.ndarray],
    theta: np.ndarray,
    s_lo: float,
    s_hi: np.ndarray,
    steps: int = 4000,
) -> np.ndarray:
    """First ``s`` along each ray where ``inside(x, y)`` holds, by marching then bisection.

    ``s_lo`` must lie before any surface, ``s_hi`` inside the solid (the level road).
    """
    dx, dy = np.sin(theta)[:, None], -np.cos(theta)[:, None]
    frac = np.linspace(0.0, 1.0, steps + 1)[None, :]
    s = s_lo + (s_hi[:, None] - s_lo) * frac
    hit = inside(s * dx, s * dy)
    assert not hit[:, 0].any() and hit[:, -1].all()
    first = np.argmax(hit, axis=1)
    rows = np.arange(theta.size)
    lo, hi = s[rows, first - 1], s[rows, first]
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        now = inside(mid * dx[:, 0], mid * dy[:, 0])
        hi = np.where(now, mid, hi)
        lo = np.where(now, lo, mid)
    return 0.5 * (lo + hi)


def marched_gap(
    elevation: Callable[[np.ndarray], np.ndarray], top: float, a: float, h: float, theta: np.ndarray
) -> np.ndarray:
    """Gap by ray marching for a solid ``y <= -(a - h) + elevation(x)`` (elevation >= 0)."""
    base = -(a - h)

    def inside(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        return y <= base + elevation(x)

    s_lo = (a - h - top) * (1.0 - 1e-9)
    s_hi = (a - h) / np.cos(theta) * (1.0 + 1e-9)
    return 1.0 - march(inside, theta, s_lo, s_hi) / a


def rect_elevation(height: float, width: float, position: float) -> Callable:
    def f(x: np.ndarray) -> np.ndarray:
        return np.where(np.abs(x - position) <= 0.5 * width, height, 0.0)

    return f


def round_elevation(height: float, width: float, position: float) -> Callable:
    """Circular segment of chord ``width`` and height ``height``: radius from the sagitta."""
    half = 0.5 * width
    rho = (half * half + height * height) / (2.0 * height)

    def f(x: np.ndarray) -> np.ndarray:
        u = x - position
        top = np.sqrt(np.maximum(rho * rho - u * u, 0.0)) - (rho - height)
        return np.where(np.abs(u) <= half, np.maximum(top, 0.0), 0.0)

    return f


# --------------------------------------------------------------------------------------------
# Flat road
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("h", [0.0, 0.001, 0.03, 0.2])
def test_flat_road_gap_is_eq13(h: float) -> None:
    theta = np.linspace(-1.5, 1.5, 301)
    np.testing.assert_allclose(FlatRoad().gap(A, h, theta), eq13(A, h, theta), rtol=0, atol=1e-14)
    assert FlatRoad().intersection_half_angle(A, h) == pytest.approx(
        math.acos(1.0 - h / A), rel=1e-12, abs=1e-15
    )


def test_flat_road_misses_beyond_horizontal_and_distance() -> None:
    g = FlatRoad().gap(A, H, np.array([1.6, -2.0, np.pi]))
    assert np.all(np.isneginf(g))
    theta = np.linspace(-1.2, 1.2, 25)
    np.testing.assert_allclose(FlatRoad().distance(A, H, theta), (A - H) / np.cos(theta))
    x, y = surface_point(FlatRoad(), A, H, theta)
    np.testing.assert_allclose(x, (A - H) * np.tan(theta), atol=1e-15)
    np.testing.assert_allclose(y, 0.0, atol=1e-15)


def test_flat_road_small_deflection_without_cancellation() -> None:
    # g(0) = H/a exactly, even for H/a = 1e-12 where 1 - cos(theta0) would cancel
    h = 1e-12 * A
    assert float(FlatRoad().gap(A, h, 0.0)) == pytest.approx(1e-12, rel=1e-12)


def _sympy_derivatives(expr: sp.Expr, t: sp.Symbol, order: int) -> list[Callable]:
    return [sp.lambdify(t, sp.diff(expr, t, k), "numpy") for k in range(order + 1)]


@pytest.mark.parametrize("h", [0.001, 0.03, 0.1])
def test_flat_road_jet_matches_sympy(h: float) -> None:
    t = sp.Symbol("t")
    c0 = sp.Float(1.0 - h / A, 30)
    fns = _sympy_derivatives(1 - c0 / sp.cos(t), t, 4)
    theta = np.linspace(-1.0, 1.0, 21)
    jet = FlatRoad().jet(A, h, theta, 4)
    assert jet.shape == (5, theta.size)
    for k in range(5):
        np.testing.assert_allclose(jet[k], fns[k](theta), rtol=1e-12, atol=1e-14)
    # the jet's value is the gap
    np.testing.assert_allclose(jet[0], FlatRoad().gap(A, h, theta), rtol=0, atol=1e-15)


def test_flat_road_jet_order_limit() -> None:
    with pytest.raises(ParameterError) as info:
        FlatRoad().jet(A, H, np.zeros(3), 5)
    assert info.value.name == "order"


def test_flat_road_jet_matches_finite_differences_of_gap() -> None:
    theta = np.linspace(-0.8, 0.8, 17)
    step = 1e-4
    jet = FlatRoad().jet(A, H, theta, 4)
    for k in range(4):
        plus = FlatRoad().jet(A, H, theta + step, 4)[k]
        minus = FlatRoad().jet(A, H, theta - step, 4)[k]
        np.testing.assert_allclose((plus - minus) / (2 * step), jet[k + 1], rtol=1e-6, atol=1e-8)


# --------------------------------------------------------------------------------------------
# Drum
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("R", [0.2, 0.8, 3.0])
def test_drum_gap_matches_root_along_ray(R: float) -> None:
    drum = Drum(R)
    theta = np.concatenate([np.linspace(-1.2, 1.2, 49), [0.0, 1.5, -1.5, 2.5]])
    g = drum.gap(A, H, theta)
    reference = np.array([drum_gap_brentq(A, H, R, float(t)) for t in theta])
    hit = np.isfinite(reference)
    assert np.array_equal(np.isfinite(g), hit)
    np.testing.assert_allclose(g[hit], reference[hit], rtol=0, atol=1e-13)
    assert hit.sum() > 10  # the comparison is not vacuous
    # the drum top lies where the level road would be: g(0) = H/a
    assert float(drum.gap(A, H, 0.0)) == pytest.approx(H / A, rel=1e-12)


@pytest.mark.parametrize("R", [0.2, 0.8, 3.0])
def test_drum_intersection_half_angle_is_zero_of_gap(R: float) -> None:
    drum = Drum(R)
    beta = drum.intersection_half_angle(A, H)
    assert float(drum.gap(A, H, beta)) == pytest.approx(0.0, abs=1e-13)
    # inside the undeformed circle penetrates, outside it does not
    assert float(drum.gap(A, H, 0.99 * beta)) > 0.0
    assert float(drum.gap(A, H, 1.01 * beta)) < 0.0
    # a drum intersects less than the level road
    assert beta < FlatRoad().intersection_half_angle(A, H)


@pytest.mark.parametrize("R", [0.3, 1.0, 5.0])
def test_drum_jet_matches_sympy(R: float) -> None:
    t = sp.Symbol("t")
    d = sp.Float(A - H + R, 30)
    s = d * sp.cos(t) - sp.sqrt(sp.Float(R, 30) ** 2 - (d * sp.sin(t)) ** 2)
    fns = _sympy_derivatives(1 - s / sp.Float(A, 30), t, 6)
    beta = Drum(R).intersection_half_angle(A, H)
    theta = np.linspace(-1.2 * beta, 1.2 * beta, 15)
    jet = Drum(R).jet(A, H, theta, 6)
    assert jet.shape == (7, theta.size)
    for k in range(7):
        ref = fns[k](theta)
        np.testing.assert_allclose(jet[k], ref, rtol=1e-10, atol=1e-11 * np.max(np.abs(ref)))
    np.testing.assert_allclose(jet[0], Drum(R).gap(A, H, theta), rtol=0, atol=1e-14)


def test_drum_jet_matches_finite_differences_of_gap() -> None:
    drum = Drum(0.8)
    theta = np.linspace(-0.15, 0.15, 13)
    step = 1e-5
    jet = drum.jet(A, H, theta, 1)
    fd = (drum.gap(A, H, theta + step) - drum.gap(A, H, theta - step)) / (2 * step)
    np.testing.assert_allclose(fd, jet[1], rtol=1e-7, atol=1e-10)


def test_large_drum_tends_to_flat_road() -> None:
    theta = np.linspace(-0.3, 0.3, 31)
    flat = FlatRoad().gap(A, H, theta)
    errors = [np.max(np.abs(Drum(R).gap(A, H, theta) - flat)) for R in (10.0, 100.0, 1000.0)]
    # the drum falls away from the road by about x^2/(2 R): error ~ 1/R
    assert errors[0] / errors[1] == pytest.approx(10.0, rel=0.05)
    assert errors[1] / errors[2] == pytest.approx(10.0, rel=0.05)
    assert errors[2] < 2e-5  # x^2/(2 R a) at x = 0.1 m, R = 1000 m
    # every derivative of the gap converges to the road's like 1/R, too
    jet_flat = FlatRoad().jet(A, H, theta, 4)
    far = [np.max(np.abs(Drum(R).jet(A, H, theta, 4) - jet_flat), axis=1) for R in (1e3, 1e5)]
    np.testing.assert_allclose(far[0] / far[1], 100.0, rtol=0.01)


@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), float("inf")])
def test_drum_radius_must_be_positive(bad: float) -> None:
    with pytest.raises(ParameterError, match="drum_radius") as info:
        Drum(bad)
    assert info.value.name == "drum_radius"


# --------------------------------------------------------------------------------------------
# Cleats and profiles against brute-force ray marching
# --------------------------------------------------------------------------------------------

CLEATS = [
    Cleat(height=0.01, width=0.02, position=0.0),
    Cleat(height=0.01, width=0.02, position=0.06),
    Cleat(height=0.004, width=0.1, position=-0.03),
    Cleat(height=0.01, width=0.04, position=0.05, shape="round"),
    Cleat(height=0.003, width=0.12, position=0.0, shape="round"),
]


@pytest.mark.parametrize("cleat", CLEATS, ids=repr)
def test_cleat_gap_matches_ray_marching(cleat: Cleat) -> None:
    theta = np.linspace(-0.5, 0.5, 173)
    make = rect_elevation if cleat.shape == "rect" else round_elevation
    elevation = make(cleat.height, cleat.width, cleat.position)
    reference = marched_gap(elevation, cleat.height, A, H, theta)
    np.testing.assert_allclose(cleat.gap(A, H, theta), reference, rtol=0, atol=1e-11)
    np.testing.assert_allclose(
        cleat.elevation(theta * 0.1 + cleat.position),
        elevation(theta * 0.1 + cleat.position),
        atol=1e-15,
    )
    # some rays do hit the cleat (the test is not only about the road)
    assert np.any(reference > FlatRoad().gap(A, H, theta) + 1e-6)


def test_cleat_on_axis_values() -> None:
    cleat = Cleat(height=0.01, width=0.02)
    assert float(cleat.gap(A, H, 0.0)) == pytest.approx((H + 0.01) / A, rel=1e-12)
    # beyond the cleat the gap is the road's
    far = np.array([0.3, -0.3])
    np.testing.assert_allclose(cleat.gap(A, H, far), FlatRoad().gap(A, H, far), rtol=1e-14)
    x, y = surface_point(cleat, A, H, np.array([0.0, 0.3]))
    np.testing.assert_allclose(y, [0.01, 0.0], atol=1e-14)
    assert x[0] == pytest.approx(0.0, abs=1e-15)


def test_cleat_rejects_bad_parameters() -> None:
    cases: list[tuple[dict, str]] = [
        (dict(height=0.0, width=0.02), "cleat_height"),
        (dict(height=-0.01, width=0.02), "cleat_height"),
        (dict(height=0.01, width=0.0), "cleat_width"),
        (dict(height=0.01, width=0.02, position=float("nan")), "cleat_position"),
        (dict(height=0.01, width=0.02, shape="triangle"), "cleat_shape"),
    ]
    for kwargs, name in cases:
        with pytest.raises(ParameterError) as info:
            Cleat(**kwargs)
        assert info.value.name == name


@pytest.mark.parametrize(
    "cleat",
    [
        Cleat(height=0.01, width=0.71),  # wider than the circle reaches (2a = 0.7)
        Cleat(height=0.01, width=0.2, position=0.26),  # reaches past x = a
        Cleat(height=0.01, width=0.2, position=-0.26),
    ],
    ids=repr,
)
def test_cleat_beyond_the_reach_of_the_band(cleat: Cleat) -> None:
    with pytest.raises(ParameterError, match="cleat_width") as info:
        cleat.gap(A, H, 0.0)
    assert info.value.name == "cleat_width"


def test_cleat_above_the_axle_is_rejected() -> None:
    with pytest.raises(ParameterError) as info:
        Cleat(height=A - H, width=0.02).gap(A, H, 0.0)
    assert info.value.name == "cleat_height"


def test_cleat_has_no_jet() -> None:
    with pytest.raises(ParameterError) as info:
        Cleat(height=0.01, width=0.02).jet(A, H, np.zeros(2), 2)
    assert info.value.name == "surface"


def test_profile_of_flat_road_equals_flat_road() -> None:
    x = np.linspace(-0.4, 0.4, 81)
    profile = Profile(x, np.zeros_like(x))
    theta = np.linspace(-0.8, 0.8, 161)
    np.testing.assert_allclose(
        profile.gap(A, H, theta), FlatRoad().gap(A, H, theta), rtol=0, atol=1e-14
    )
    assert not profile.symmetric_smooth


def test_profile_gap_matches_ray_marching() -> None:
    x = np.linspace(-0.4, 0.4, 401)
    elevation = 0.004 * (1.0 + np.sin(37.0 * x)) * np.exp(-(((x - 0.03) / 0.1) ** 2))
    profile = Profile(x, elevation)
    theta = np.linspace(-0.6, 0.6, 151)

    def interp(u: np.ndarray) -> np.ndarray:
        return np.interp(u, x, elevation)

    reference = marched_gap(interp, float(elevation.max()), A, H, theta)
    np.testing.assert_allclose(profile.gap(A, H, theta), reference, rtol=0, atol=1e-11)
    np.testing.assert_allclose(profile.elevation(x[::7]), elevation[::7])


def test_profile_sampling_a_round_cleat_approaches_the_cleat() -> None:
    cleat = Cleat(height=0.01, width=0.04, position=0.02, shape="round")
    x = np.linspace(-0.4, 0.4, 16001)
    profile = Profile(x, cleat.elevation(x))
    theta = np.linspace(-0.4, 0.4, 81)
    np.testing.assert_allclose(profile.gap(A, H, theta), cleat.gap(A, H, theta), atol=2e-6)


def test_read_profile_reads_millimetres(tmp_path: Path) -> None:
    path = tmp_path / "road.csv"
    xs = np.linspace(-400.0, 400.0, 9)
    lines = ["x [mm],elevation [mm]"] + [f"{v:g},{0.5 * (v > 0):g}" for v in xs]
    path.write_text("\n".join(lines) + "\n")
    profile = read_profile(path)
    np.testing.assert_allclose(profile.x, xs / 1000.0)
    np.testing.assert_allclose(profile.elevation_m, 0.0005 * (xs > 0))
    assert "9 points" in repr(profile)


def test_read_profile_needs_units(tmp_path: Path) -> None:
    path = tmp_path / "road.csv"
    path.write_text("x,elevation\n-1,0\n1,0\n")
    with pytest.raises(ParameterError, match="unit"):
        read_profile(path)


@pytest.mark.parametrize(
    ("x", "elevation", "name", "where"),
    [
        ([-0.5, 0.0, 0.0, 0.5], [0.0] * 4, "profile x", "point 3"),
        ([-0.5, 0.1, 0.0, 0.5], [0.0] * 4, "profile x", "point 3"),
        ([-0.5, float("nan"), 0.5], [0.0] * 3, "profile x", "element 1"),
        ([-0.5, 0.0, 0.5], [0.0, float("nan"), 0.0], "profile elevation", "element 1"),
        ([-0.5, 0.5], [0.0, 0.0, 0.0], "profile", ""),
        ([0.0], [0.0], "profile", ""),
    ],
)
def test_profile_rejects_bad_data(
    x: list[float], elevation: list[float], name: str, where: str
) -> None:
    with pytest.raises(ParameterError) as info:
        Profile(x, elevation)
    # the bare parameter name, the position within it apart; the message shows both
    assert info.value.name == name
    assert info.value.where == where
    label = f"{name} ({where})" if where else name
    assert str(info.value).startswith(f"{label} = ")


@pytest.mark.parametrize("span", [(-0.1, 0.5), (-0.5, 0.1), (-0.12, 0.12)])
def test_profile_must_cover_the_contact_region(span: tuple[float, float]) -> None:
    profile = Profile(list(span), [0.0, 0.0])
    with pytest.raises(ParameterError) as info:
        profile.gap(A, H, 0.0)
    assert info.value.name == "profile x range"


def test_profile_above_the_axle_is_rejected() -> None:
    with pytest.raises(ParameterError) as info:
        Profile([-0.5, 0.5], [0.4, 0.4]).gap(A, H, 0.0)
    assert info.value.name == "profile elevation"


@pytest.mark.parametrize(
    ("radius", "deflection", "name"),
    [(0.0, 0.0, "radius"), (-1.0, 0.0, "radius"), (A, -0.01, "deflection"), (A, A, "deflection")],
)
def test_gap_checks_the_setting(radius: float, deflection: float, name: str) -> None:
    with pytest.raises(ParameterError) as info:
        FlatRoad().gap(radius, deflection, 0.0)
    assert info.value.name == name


def test_flat_round_cleat_keeps_its_digits() -> None:
    # a very low rounded cleat is a parabola of height c: g - g_flat = c (1 - (2u/w)^2) / a
    # along the ray (u the road position from the cleat centre, to first order)
    a, h, width = 0.3665, 0.0254, 0.02
    theta = np.array([0.0, 0.01, 0.02])
    for height in (1e-10, 1e-6):
        cleat = Cleat(height, width, 0.0, "round")
        rise = (cleat.gap(a, h, theta) - FlatRoad().gap(a, h, theta)) * a / height
        u = (a - h) * np.tan(theta)
        np.testing.assert_allclose(rise, 1.0 - (2.0 * u / width) ** 2, rtol=1e-4, atol=1e-4)


# --------------------------------------------------------------------------------------------
# The building blocks: Taylor jets and rays against polylines
# --------------------------------------------------------------------------------------------


def test_jet_arithmetic_matches_sympy_derivatives() -> None:
    # f = sqrt(2 + sin t) / (3 + t cos t): every jet operation once, against sympy
    order = 6
    t = sp.Symbol("t")
    fns = _sympy_derivatives(sp.sqrt(2 + sp.sin(t)) / (3 + t * sp.cos(t)), t, order)
    theta = np.linspace(-1.0, 1.2, 9)
    jc, js = jet_cos_sin(theta, order)
    identity = np.zeros((order + 1, theta.size))
    identity[0], identity[1] = theta, 1.0
    numerator = js.copy()
    numerator[0] += 2.0
    denominator = jet_mul(identity, jc)
    denominator[0] += 3.0
    derivatives = jet_to_derivatives(jet_div(jet_sqrt(numerator), denominator))
    assert derivatives.shape == (order + 1, theta.size)
    for k in range(order + 1):
        ref = fns[k](theta)
        np.testing.assert_allclose(
            derivatives[k], ref, rtol=1e-12, atol=1e-13 * np.max(np.abs(ref))
        )


def _nearest_crossings(theta: np.ndarray, px: np.ndarray, py: np.ndarray):
    """Every ray against every segment by a 2x2 solve: nearest distance and its segment."""
    best = np.full(theta.size, np.inf)
    which = np.full(theta.size, -1)
    for i, t in enumerate(theta):
        d = np.array([math.sin(t), -math.cos(t)])
        for j in range(px.size - 1):
            p1 = np.array([px[j], py[j]])
            e = np.array([px[j + 1], py[j + 1]]) - p1
            m = np.column_stack([d, -e])
            if abs(np.linalg.det(m)) < 1e-300:
                continue
            s, u = np.linalg.solve(m, p1)
            if s > 0.0 and -1e-12 <= u <= 1.0 + 1e-12 and s < best[i]:
                best[i], which[i] = s, j
    return best, which


def test_rays_against_a_zigzag_polyline_match_brute_force() -> None:
    # a polyline with overhangs seen from the axle, so several segments cross some rays
    px = np.array([-0.4, -0.2, -0.25, 0.0, 0.1, 0.05, 0.3, 0.45])
    py = -np.array([0.3, 0.28, 0.2, 0.31, 0.22, 0.3, 0.26, 0.33])
    # rays off the vertices (at a vertex two segments tie and either index is right)
    theta = np.linspace(-1.2, 1.2, 241) + 1e-3
    vertices = np.arctan2(px, -py)
    assert np.min(np.abs(theta[:, None] - vertices[None, :])) > 1e-4
    best, which = _nearest_crossings(theta, px, py)
    assert np.isfinite(best).sum() > 100 and np.isinf(best).any()
    np.testing.assert_allclose(ray_polyline_distance(theta, px, py), best, rtol=1e-13)
    index = ray_polyline_distance(theta, px, py, segments=True)
    np.testing.assert_array_equal(index, which)
