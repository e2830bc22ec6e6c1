"""Rigid surfaces the band can touch, described by one gap function.

A band point at angle ``theta`` (from the downward vertical through the axle, positive forward)
moves along its ray; the surface crosses that ray at distance ``s(theta)`` from the axle.  The band
cannot pass through it, so ``zeta >= g(theta) = 1 - s(theta)/a``.  ``g = -inf`` where the ray
misses the surface.  Geometry is in the axle frame: ``x`` forward along the road, ``y`` up, axle at
the origin; the level road lies at ``y = -(a - H)``, so ``H`` is always the deflection against the
level road.

Surfaces:

* :class:`FlatRoad`: ``g = 1 - cos(theta0)/cos(theta)`` (Eq. 13 of the report).
* :class:`Drum`: a convex test wheel of radius ``R_d`` under the tire.
* :class:`Cleat`: a rectangular or rounded bar across a flat road.
* :class:`Profile`: a measured road profile (elevation against ``x``), linear between points.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (12)-(14) and Section V
   ("the tire running on a large test wheel", "surfaces other than the flat plane").
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..band.geometry import shape_derivatives
from ..common.checks import (
    as_float_array,
    check_deflection,
    check_positive,
    check_scalar_positive,
)
from ..common.errors import ParameterError
from .jets import jet_cos_sin, jet_div, jet_mul, jet_sqrt, jet_to_derivatives
from .rays import ray_polyline_distance

__all__ = [
    "Cleat",
    "Drum",
    "FlatRoad",
    "Profile",
    "Surface",
    "check_setting",
    "surface_point",
]

FloatArray = NDArray[np.float64]


def check_setting(radius: float, deflection: float) -> tuple[float, float]:
    """Scalar band radius and deflection, checked (``0 <= H < a``).

    Parameters
    ----------
    radius : float
        Band radius ``a`` [m], > 0.
    deflection : float
        Tire deflection ``H`` [m], ``0 <= H < a``.

    Returns
    -------
    radius, deflection : float
        The same as Python floats [m].

    Raises
    ------
    ParameterError
        If ``radius`` is not a single positive number or ``deflection`` is out of range.
    """
    a = float(check_scalar_positive("radius", radius))
    return a, float(check_deflection("deflection", deflection, a))


class Surface(ABC):
    """A rigid surface under the tire: the gap function ``g(theta) = 1 - s(theta)/a``."""

    #: True for surfaces symmetric about ``theta = 0`` with smooth ``g`` (semi-analytic solver).
    symmetric_smooth: bool = False

    @abstractmethod
    def distance(self, radius: float, deflection: float, theta: FloatArray) -> FloatArray:
        """Distance ``s`` [m] from the axle to the surface along each ray; ``inf`` if missed."""

    def gap(self, radius: float, deflection: float, theta: ArrayLike) -> FloatArray:
        """Gap function ``g = 1 - s/a`` [-]; ``-inf`` where the ray misses the surface.

        Examples
        --------
        >>> float(FlatRoad().gap(0.35, 0.02, 0.0) * 0.35)
        0.02
        """
        a, h = check_setting(radius, deflection)
        self.validate(a, h)
        return self.gap_values(a, h, as_float_array("theta", theta))

    def gap_values(self, radius: float, deflection: float, theta: FloatArray) -> FloatArray:
        """:meth:`gap` without the checks (solvers call it on validated input)."""
        return 1.0 - self.distance(radius, deflection, theta) / radius

    def intersection_half_angle(self, radius: float, deflection: float) -> float | None:
        """Half-angle where the undeformed circle leaves a symmetric surface, if known [rad]."""
        return None

    def pieces(self, radius: float, deflection: float, theta: FloatArray) -> NDArray[np.intp]:
        """Index of the smooth piece of the surface each ray meets (-1 where it misses).

        ``g`` is smooth along rays that meet the same piece; the report's criterion, which
        needs four derivatives of ``g``, is evaluated only there.
        """
        hit = np.isfinite(self.distance(radius, deflection, theta))
        return np.where(hit, 0, -1)

    def validate(self, radius: float, deflection: float) -> None:  # noqa: B027 (optional hook)
        """Raise :class:`ParameterError` when the surface does not fit the tire."""

    def elevation(self, x: ArrayLike) -> FloatArray:
        """Surface height above the level road at road position ``x`` [m] (for plots)."""
        return np.zeros_like(as_float_array("x", x))

    def jet(self, radius: float, deflection: float, theta: FloatArray, order: int) -> FloatArray:
        """``g`` and its ``theta``-derivatives up to ``order``, shape ``(order + 1, *theta)``.

        Only for :attr:`symmetric_smooth` surfaces.
        """
        raise ParameterError("surface", type(self).__name__, "a flat road or a drum for this")


# ----------------------------------------------------------------------------- surfaces


@dataclass(frozen=True)
class FlatRoad(Surface):
    """The level road: ``g = 1 - cos(theta0)/cos(theta)``, Eq. (13), for ``|theta| < pi/2``.

    Examples
    --------
    >>> g = FlatRoad().gap(1.0, 0.1, [0.0, 0.1, 2.0])
    >>> [round(float(v), 6) for v in g[:2]], bool(np.isneginf(g[2]))
    ([0.1, 0.095481], True)
    """

    symmetric_smooth = True

    def intersection_half_angle(self, radius: float, deflection: float) -> float:
        """``theta0`` of Eq. (14)."""
        return 2.0 * math.asin(math.sqrt(deflection / (2.0 * radius)))

    def gap_values(self, radius: float, deflection: float, theta: FloatArray) -> FloatArray:
        # ((1 - c0) - (1 - cos)) / cos with 1 - cos = 2 sin^2(theta/2): no cancellation
        c = np.cos(theta)
        with np.errstate(divide="ignore", invalid="ignore"):
            g = (deflection / radius - 2.0 * np.sin(0.5 * theta) ** 2) / c
        return np.where(c > 0.0, g, -np.inf)

    def distance(self, radius: float, deflection: float, theta: FloatArray) -> FloatArray:
        c = np.cos(theta)
        with np.errstate(divide="ignore"):
            return np.where(c > 0.0, (radius - deflection) / np.where(c > 0, c, 1.0), np.inf)

    def jet(self, radius: float, deflection: float, theta: FloatArray, order: int) -> FloatArray:
        # the closed forms of Eqs. (13) and (15)
        if order > 4:
            raise ParameterError("order", order, "<= 4 for the flat road")
        return shape_derivatives(deflection / radius, theta, order)


@dataclass(frozen=True)
class Drum(Surface):
    """A convex test wheel (drum) of radius ``radius`` [m] centred below the axle.

    The tire's deflection ``H`` is measured as against a level road: the drum's top is at
    ``a - H`` below the axle, its centre at ``a - H + R_d``.

    Examples
    --------
    >>> round(float(Drum(1.0).gap(0.3, 0.01, 0.0)[()]), 12)
    0.033333333333
    """

    radius: float
    symmetric_smooth = True

    def __post_init__(self) -> None:
        check_positive("drum_radius", self.radius)

    def elevation(self, x: ArrayLike) -> FloatArray:
        """Height of the drum surface relative to its top, ``sqrt(R^2 - x^2) - R`` [m]."""
        u = as_float_array("x", x)
        return np.where(
            np.abs(u) <= self.radius,
            np.sqrt(np.maximum(self.radius**2 - u**2, 0.0)) - self.radius,
            -np.inf,
        )

    def intersection_half_angle(self, radius: float, deflection: float) -> float:
        """Angle at the axle of the triangle axle - drum centre - circle crossing."""
        d = radius - deflection + self.radius
        # law of cosines with d^2 - R_d^2 = (a - H)(d + R_d): no cancellation for huge drums
        cosine = (radius**2 + (radius - deflection) * (d + self.radius)) / (2.0 * radius * d)
        return math.acos(min(1.0, cosine))

    def distance(self, radius: float, deflection: float, theta: FloatArray) -> FloatArray:
        d = radius - deflection + self.radius  # axle to drum centre
        disc = self.radius**2 - (d * np.sin(theta)) ** 2
        hit = (disc >= 0.0) & (np.cos(theta) > 0.0)
        # nearest root of s^2 - 2 s d cos + d^2 - R_d^2 = 0, in the form that keeps its digits
        # when d ~ R_d: s = (d^2 - R_d^2) / (d cos + sqrt(disc))
        root = np.sqrt(np.where(hit, disc, 0.0))
        with np.errstate(divide="ignore", invalid="ignore"):
            s = (radius - deflection) * (d + self.radius) / (d * np.cos(theta) + root)
        return np.where(hit, s, np.inf)

    def jet(self, radius: float, deflection: float, theta: FloatArray, order: int) -> FloatArray:
        d = radius - deflection + self.radius
        jc, js = jet_cos_sin(np.asarray(theta, dtype=float), order)
        inner = -jet_mul(d * js, d * js)
        inner[0] += self.radius**2
        numerator = np.zeros_like(jc)
        numerator[0] = (radius - deflection) * (d + self.radius)
        s = jet_div(numerator, d * jc + jet_sqrt(inner))
        jet = -s / radius
        jet[0] += 1.0
        return jet_to_derivatives(jet)


@dataclass(frozen=True)
class Cleat(Surface):
    """A bar of height ``height`` and width ``width`` across a flat road [m].

    ``position`` is the horizontal distance of its centre ahead of the axle [m].  ``shape``
    ``"rect"`` has vertical walls and a flat top; ``"round"`` is a circular segment of that chord
    and height.

    Examples
    --------
    >>> cleat = Cleat(height=0.01, width=0.02, position=0.0)
    >>> round(float(cleat.gap(0.3, 0.0, 0.0)[()]), 12)
    0.033333333333
    """

    height: float
    width: float
    position: float = 0.0
    shape: str = "rect"

    def __post_init__(self) -> None:
        check_positive("cleat_height", self.height)
        check_positive("cleat_width", self.width)
        as_float_array("cleat_position", self.position)
        if self.shape not in ("rect", "round"):
            raise ParameterError("cleat_shape", self.shape, "'rect' or 'round'")

    def validate(self, radius: float, deflection: float) -> None:
        if self.height >= radius - deflection:
            raise ParameterError(
                "cleat_height",
                self.height,
                f"< radius - deflection = {radius - deflection:g} (below the axle)",
            )
        if abs(self.position) + 0.5 * self.width >= radius:
            raise ParameterError(
                "cleat_width",
                self.width,
                f"< 2 (radius - |position|) = {2 * (radius - abs(self.position)):g}"
                ": the band reaches no further than one radius from the axle",
            )

    def elevation(self, x: ArrayLike) -> FloatArray:
        u = as_float_array("x", x) - self.position
        half = 0.5 * self.width
        if self.shape == "rect":
            return np.where(np.abs(u) <= half, self.height, 0.0)
        rho = (half**2 + self.height**2) / (2.0 * self.height)
        inside = np.abs(u) <= half
        return np.where(inside, np.sqrt(np.maximum(rho**2 - u**2, 0.0)) - (rho - self.height), 0.0)

    def distance(self, radius: float, deflection: float, theta: FloatArray) -> FloatArray:
        road = FlatRoad().distance(radius, deflection, theta)
        base = -(radius - deflection)
        if self.shape == "rect":
            bump = ray_polyline_distance(theta, *self._outline(base))
        else:
            bump = self._arc_distance(theta, base)
        return np.minimum(road, bump)

    def pieces(self, radius: float, deflection: float, theta: FloatArray) -> NDArray[np.intp]:
        """0 for the road, 1-3 for the walls and top of a rectangular cleat, 1 for a round one."""
        road = FlatRoad().distance(radius, deflection, theta)
        base = -(radius - deflection)
        if self.shape == "rect":
            px, py = self._outline(base)
            bump = ray_polyline_distance(theta, px, py)
            part = ray_polyline_distance(theta, px, py, segments=True).astype(np.intp) + 1
        else:
            bump = self._arc_distance(theta, base)
            part = np.ones(np.shape(theta), dtype=np.intp)
        return np.where(bump < road, part, np.where(np.isfinite(road), 0, -1))

    def _outline(self, base: float) -> tuple[FloatArray, FloatArray]:
        half = 0.5 * self.width
        px = self.position + np.array([-half, -half, half, half])
        py = base + np.array([0.0, self.height, self.height, 0.0])
        return px, py

    def _arc_distance(self, theta: FloatArray, base: float) -> FloatArray:
        half = 0.5 * self.width
        rho = (half**2 + self.height**2) / (2.0 * self.height)
        top = base + self.height
        cx, cy = self.position, top - rho
        dx, dy = np.sin(theta), -np.cos(theta)
        b = dx * cx + dy * cy
        # |C|^2 - rho^2 with cy^2 - rho^2 = top^2 - 2 top rho: no cancellation for flat arcs
        c = cx**2 + top**2 - 2.0 * top * rho
        disc = b**2 - c
        root = np.sqrt(np.where(disc >= 0.0, disc, 0.0))
        with np.errstate(divide="ignore", invalid="ignore"):
            s = c / (b + root)  # the near root b - sqrt(disc), in a form that keeps its digits
        y = s * dy
        hit = (disc >= 0.0) & (s > 0.0) & (y >= base)
        return np.where(hit, s, np.inf)


class Profile(Surface):
    """A measured road profile: ``elevation`` [m] above the level road at positions ``x`` [m].

    ``x`` is measured along the road from below the axle and must increase strictly (errors
    number the points from 1, the first data row of a CSV being point 1); the profile
    is linear between points and must cover the region where the band can touch.

    Examples
    --------
    >>> p = Profile([-0.5, 0.5], [0.0, 0.0])
    >>> bool(np.isclose(p.gap(0.3, 0.01, 0.0)[()], FlatRoad().gap(0.3, 0.01, 0.0)[()]))
    True
    """

    def __init__(self, x: ArrayLike, elevation: ArrayLike) -> None:
        xs = as_float_array("profile x", x)
        es = as_float_array("profile elevation", elevation)
        if xs.ndim != 1 or xs.shape != es.shape or xs.size < 2:
            raise ParameterError(
                "profile",
                f"{xs.size} x and {es.size} elevation values",
                "two 1-D arrays of the same length, at least 2 points",
            )
        bad = np.flatnonzero(np.diff(xs) <= 0.0)
        if bad.size:
            raise ParameterError(
                "profile x",
                float(xs[bad[0] + 1]),
                f"> the previous x = {xs[bad[0]]:g} (strictly increasing)",
                where=f"point {int(bad[0]) + 2}",
            )
        self.x = xs
        self.elevation_m = es

    def __repr__(self) -> str:
        return f"Profile({self.x.size} points, x in [{self.x[0]:g}, {self.x[-1]:g}] m)"

    def validate(self, radius: float, deflection: float) -> None:
        top = float(self.elevation_m.max())
        if top >= radius - deflection:
            raise ParameterError(
                "profile elevation", top, f"< radius - deflection = {radius - deflection:g}"
            )
        # the undeformed circle dips below the highest point for |x| < sqrt(a^2 - depth^2); the
        # band bulges a little beyond, hence the 10 % margin
        depth = radius - deflection - top
        need = min(1.1 * math.sqrt(max(radius**2 - depth**2, 0.0)), radius)
        if self.x[0] > -need or self.x[-1] < need:
            raise ParameterError(
                "profile x range",
                f"[{self.x[0]:g}, {self.x[-1]:g}]",
                f"covering the contact region [-{need:g}, {need:g}]",
            )

    def elevation(self, x: ArrayLike) -> FloatArray:
        return np.interp(as_float_array("x", x), self.x, self.elevation_m)

    def distance(self, radius: float, deflection: float, theta: FloatArray) -> FloatArray:
        base = -(radius - deflection)
        return ray_polyline_distance(theta, self.x, base + self.elevation_m)

    def pieces(self, radius: float, deflection: float, theta: FloatArray) -> NDArray[np.intp]:
        """Index of the straight stretch of the profile each ray meets.

        Consecutive collinear segments form one stretch; every real kink starts a new one.
        """
        base = -(radius - deflection)
        segment = ray_polyline_distance(theta, self.x, base + self.elevation_m, segments=True)
        slope = np.diff(self.elevation_m) / np.diff(self.x)
        kink = np.abs(np.diff(slope)) > 1e-12 * (1.0 + np.abs(slope[1:]))
        stretch = np.concatenate(([0], np.cumsum(kink)))
        index = np.maximum(segment, 0).astype(np.intp)
        return np.where(segment >= 0, stretch[index], -1).astype(np.intp)


def surface_point(
    surface: Surface, radius: float, deflection: float, theta: ArrayLike
) -> tuple[FloatArray, FloatArray]:
    """Road position ``x`` [m] and height above the level road [m] where each ray meets it.

    Parameters
    ----------
    surface : Surface
        The surface under the tire.
    radius : float
        Band radius ``a`` [m] (not checked).
    deflection : float
        Tire deflection ``H`` [m] (not checked); the level road is ``a - H`` below the axle.
    theta : array_like
        Angles of the rays from the downward vertical, positive forward [rad].

    Returns
    -------
    x : ndarray
        Position along the road from below the axle, positive forward [m].
    height : ndarray
        Height of the surface above the level road [m]; not finite where a ray misses it.
    """
    t = as_float_array("theta", theta)
    s = surface.distance(radius, deflection, t)
    return s * np.sin(t), -s * np.cos(t) + (radius - deflection)
