"""Obstacles and measured roads: cleats across the road and road profiles.

Their gap functions come from rays against polylines (:mod:`.rays`) or a circular arc, with
kinks and walls where the report's criterion, which needs four derivatives of ``g``, cannot be
evaluated (:meth:`Surface.pieces`).

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Section V ("surfaces other than
   the flat plane").
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from itertools import pairwise

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ...common.checks import as_float_array, check_scalar_positive, check_single
from ...common.errors import ParameterError
from .base import LENGTH_MAX, PiecewiseSurface, Surface
from .rays import ray_circle_distance, ray_polyline_hits
from .smooth import FlatRoad

__all__ = [
    "CLEAT_SHAPES",
    "Cleat",
    "Cleats",
    "Profile",
    "check_below_axle",
    "check_cleat_section",
    "segment_radius",
]

FloatArray = NDArray[np.float64]

#: The cross-sections of a :class:`Cleat`: vertical walls and a flat top, or a circular segment.
CLEAT_SHAPES = ("rect", "round")


def check_cleat_section(height: float, width: float, shape: str) -> tuple[float, float]:
    """A cleat's cross-section, checked: its height and width > 0 and a shape of
    :data:`CLEAT_SHAPES`.

    Parameters
    ----------
    height : float
        Height of the bar [m], > 0.
    width : float
        Width of the bar [m], > 0.
    shape : str
        ``"rect"`` or ``"round"``.

    Returns
    -------
    height, width : float
        The same as Python floats [m].

    Raises
    ------
    ParameterError
        Naming ``cleat_shape``, ``cleat_height`` or ``cleat_width``.

    Examples
    --------
    >>> check_cleat_section(0.01, 0.02, "round")
    (0.01, 0.02)
    """
    if not (isinstance(shape, str) and shape in CLEAT_SHAPES):
        raise ParameterError("cleat_shape", shape, " or ".join(map(repr, CLEAT_SHAPES)))
    return check_scalar_positive("cleat_height", height), check_scalar_positive(
        "cleat_width", width
    )


def check_below_axle(name: str, height: float, radius: float, deflection: float) -> None:
    """Refuse an obstacle ``height`` [m] above the level road that reaches the axle's height.

    Parameters
    ----------
    name : str
        Parameter name, used in the error message (``"cleat_height"``).
    height : float
        Height of the obstacle's top above the level road [m].
    radius : float
        Band radius ``a`` [m].
    deflection : float
        Deflection ``H`` against the level road [m]; the level road is ``a - H`` below the
        axle.

    Raises
    ------
    ParameterError
        If ``height >= a - H``.

    Examples
    --------
    >>> check_below_axle("cleat_height", 0.01, 0.3, 0.02)
    """
    if height >= radius - deflection:
        raise ParameterError(
            name, height, f"< radius - deflection = {radius - deflection:g} (below the axle)"
        )


def segment_radius(half_chord: float, sagitta: float) -> float:
    """Radius [m] of the circular arc over a chord of half-length ``half_chord`` rising
    ``sagitta`` [m] in its middle: ``(half_chord^2 + sagitta^2) / (2 sagitta)``.

    Parameters
    ----------
    half_chord : float
        Half the chord [m].
    sagitta : float
        Height of the arc above the chord's middle [m], > 0.

    Returns
    -------
    float
        Radius of the arc [m].

    Examples
    --------
    >>> segment_radius(1.0, 1.0)  # a half circle
    1.0
    """
    return (half_chord**2 + sagitta**2) / (2.0 * sagitta)


@dataclass(frozen=True)
class Cleat(PiecewiseSurface):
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
        height, width = check_cleat_section(self.height, self.width, self.shape)
        object.__setattr__(self, "height", height)
        object.__setattr__(self, "width", width)
        position = as_float_array("cleat_position", self.position)
        object.__setattr__(
            self, "position", check_single("cleat_position", self.position, position)
        )

    def validate(self, radius: float, deflection: float) -> None:
        """Raise :class:`ParameterError` when the cleat does not fit the tire.

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m].
        deflection : float
            Deflection ``H`` against the level road [m]; the level road is ``a - H`` below the
            axle.

        Raises
        ------
        ParameterError
            If the cleat reaches the axle height (``height >= a - H``), or reaches one radius
            from the axle or further along the road (``|position| + width/2 >= a``).
        """
        check_below_axle("cleat_height", self.height, radius, deflection)
        if abs(self.position) + 0.5 * self.width >= radius:
            raise ParameterError(
                "cleat_width",
                self.width,
                f"< 2 (radius - |position|) = {2 * (radius - abs(self.position)):g}"
                ": the band reaches no further than one radius from the axle",
            )

    def obstacle_end(self) -> float:
        """The cleat's far edge ahead: ``position + width/2``.

        Returns
        -------
        float
            [m].
        """
        return self.position + 0.5 * self.width

    def travelled(self, distance: float) -> Cleat:
        """The cleat after the tire has rolled ``distance`` forward: that much nearer.

        Parameters
        ----------
        distance : float
            Distance rolled [m].

        Returns
        -------
        Cleat
            The cleat at ``position - distance``.

        Examples
        --------
        >>> Cleat(0.01, 0.02, position=0.5).travelled(0.2).position
        0.3
        """
        return replace(self, position=self.position - distance)

    def elevation(self, x: ArrayLike) -> FloatArray:
        """Height of the cleat above the level road at road position ``x`` [m] (for plots).

        Parameters
        ----------
        x : array_like
            Position along the road from below the axle, positive forward [m].

        Returns
        -------
        ndarray
            Height above the level road [m], shaped like ``x``: ``height`` across the top of a
            rectangular cleat, the circular segment of a round one, 0 off the cleat.
        """
        u = as_float_array("x", x) - self.position
        half = 0.5 * self.width
        if self.shape == "rect":
            return np.where(np.abs(u) <= half, self.height, 0.0)
        rho = self._arc_radius
        inside = np.abs(u) <= half
        return np.where(inside, np.sqrt(np.maximum(rho**2 - u**2, 0.0)) - (rho - self.height), 0.0)

    def piece_hits(
        self, radius: float, deflection: float, theta: FloatArray
    ) -> list[tuple[FloatArray, ArrayLike]]:
        """The level road (piece 0) and the cleat (:meth:`pieces`) along each ray.

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m].
        deflection : float
            Deflection ``H`` against the level road [m]; the level road is ``a - H`` below the
            axle.
        theta : ndarray
            Ray angles from the downward vertical through the axle (the centre of the contact
            patch on the level road), positive forward [rad].

        Returns
        -------
        list of (ndarray, array_like)
            The distances from the axle to the road and to the cleat [m] (``inf`` where
            missed), each with its piece index.
        """
        road = FlatRoad().distance(radius, deflection, theta)
        return [(road, 0), self._bump(radius, deflection, theta)]

    def pieces(self, radius: float, deflection: float, theta: FloatArray) -> NDArray[np.intp]:
        """0 for the road, 1-3 for the walls and top of a rectangular cleat, 1 for a round one.

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m].
        deflection : float
            Deflection ``H`` against the level road [m]; the level road is ``a - H`` below the
            axle.
        theta : ndarray
            Ray angles from the downward vertical through the axle (the centre of the contact
            patch on the level road), positive forward [rad].

        Returns
        -------
        ndarray of int
            Piece index, shaped like ``theta``: 0 the road; for a rectangular cleat 1 its wall
            at ``position - width/2``, 2 its top, 3 its wall at ``position + width/2``; 1 a
            round cleat; -1 where the ray misses the surface.
        """
        return super().pieces(radius, deflection, theta)

    def _bump(
        self, radius: float, deflection: float, theta: FloatArray
    ) -> tuple[FloatArray, NDArray[np.intp]]:
        """Distance to the cleat alone along each ray, and its piece (1-3) hit."""
        base = -(radius - deflection)
        if self.shape == "rect":
            bump, segment = ray_polyline_hits(theta, *self._outline(base))
            return bump, segment + 1
        return self._arc_distance(theta, base), np.ones(np.shape(theta), dtype=np.intp)

    def _outline(self, base: float) -> tuple[FloatArray, FloatArray]:
        half = 0.5 * self.width
        px = self.position + np.array([-half, -half, half, half])
        py = base + np.array([0.0, self.height, self.height, 0.0])
        return px, py

    @property
    def _arc_radius(self) -> float:
        """Radius of the round cleat's arc through its chord ends and top [m]."""
        return segment_radius(0.5 * self.width, self.height)

    def _arc_distance(self, theta: FloatArray, base: float) -> FloatArray:
        rho = self._arc_radius
        top = base + self.height
        # |C|^2 - rho^2 with cy^2 - rho^2 = top^2 - 2 top rho: no cancellation for flat arcs
        power = self.position**2 + top**2 - 2.0 * top * rho
        s = ray_circle_distance(theta, self.position, top - rho, rho, power)
        with np.errstate(invalid="ignore"):
            return np.where(-s * np.cos(theta) >= base, s, np.inf)


@dataclass(frozen=True)
class Cleats(PiecewiseSurface):
    """Several cleats across a flat road (a row of bars for a transient test), in road order.

    The cleats may differ in height, width and shape; they must not overlap (they may touch).
    The surface is the road between them and each cleat as a :class:`Cleat`: along each ray
    the nearest of them.  Unlike a single cleat, a cleat of the row may lie beyond the band's
    reach (``|x| >= a``): it comes into reach, or has passed, as the tire rolls
    (:meth:`travelled`).

    Parameters
    ----------
    cleats : sequence of Cleat
        The cleats, at least one, in any order (kept sorted by position).

    Examples
    --------
    >>> row = Cleats.across([0.0, 0.5], height=0.01, width=0.02)
    >>> [c.position for c in row.cleats]
    [0.0, 0.5]
    >>> float(row.gap(0.3, 0.0, 0.0)[()]) == float(Cleat(0.01, 0.02).gap(0.3, 0.0, 0.0)[()])
    True
    """

    cleats: tuple[Cleat, ...]

    def __post_init__(self) -> None:
        try:
            given = tuple(self.cleats)
        except TypeError:
            given = ()
        if not given or not all(isinstance(c, Cleat) for c in given):
            raise ParameterError("cleats", self.cleats, "a sequence of one or more Cleat")
        order = sorted(range(len(given)), key=lambda i: given[i].position)
        for before, after in pairwise(order):
            left, right = given[before], given[after]
            reach = left.position + 0.5 * (left.width + right.width)
            if right.position < reach:
                raise ParameterError(
                    "cleat_positions",
                    right.position,
                    f">= {reach:g}: cleats that do not overlap (the cleat at {left.position:g} "
                    f"reaches {left.position + 0.5 * left.width:g})",
                    where=f"element {after}",
                )
        object.__setattr__(self, "cleats", tuple(given[i] for i in order))

    @classmethod
    def across(
        cls, positions: ArrayLike, height: float, width: float, shape: str = "rect"
    ) -> Cleats:
        """Equal cleats at ``positions`` ahead of the axle.

        Parameters
        ----------
        positions : array_like
            Horizontal distances of the cleats' centres ahead of the axle [m], one or more.
        height : float
            Height of each cleat [m], > 0.
        width : float
            Width of each cleat [m], > 0.
        shape : str, optional
            ``"rect"`` (default) or ``"round"``, as :class:`Cleat`.

        Returns
        -------
        Cleats
            The row of cleats.

        Raises
        ------
        ParameterError
            If ``positions`` is not a list of finite numbers (``cleat_positions``), the cleats
            overlap, or the cross-section is bad (:class:`Cleat`).

        Examples
        --------
        >>> len(Cleats.across([0.2, 0.4, 0.6], 0.01, 0.02).cleats)
        3
        """
        xs = as_float_array("cleat_positions", positions)
        if xs.ndim != 1 or xs.size == 0:
            raise ParameterError("cleat_positions", positions, "a list of one or more positions")
        return cls(tuple(Cleat(height, width, float(x), shape) for x in xs))

    def validate(self, radius: float, deflection: float) -> None:
        """Raise :class:`ParameterError` when a cleat reaches the axle's height.

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m].
        deflection : float
            Deflection ``H`` against the level road [m]; the level road is ``a - H`` below the
            axle.

        Raises
        ------
        ParameterError
            If a cleat is as high as the axle (``height >= a - H``, ``cleat_height``).
        """
        for cleat in self.cleats:
            check_below_axle("cleat_height", cleat.height, radius, deflection)

    def obstacle_end(self) -> float:
        """The far edge of the last cleat.

        Returns
        -------
        float
            [m].
        """
        return max(float(c.obstacle_end()) for c in self.cleats)

    def travelled(self, distance: float) -> Cleats:
        """The row after the tire has rolled ``distance`` forward: every cleat that much nearer.

        Parameters
        ----------
        distance : float
            Distance rolled [m].

        Returns
        -------
        Cleats
            The cleats at ``position - distance``.

        Examples
        --------
        >>> [c.position for c in Cleats.across([0.5, 1.0], 0.01, 0.02).travelled(0.5).cleats]
        [0.0, 0.5]
        """
        return Cleats(tuple(c.travelled(distance) for c in self.cleats))

    def elevation(self, x: ArrayLike) -> FloatArray:
        """Height of the cleats above the level road at road position ``x`` [m] (for plots).

        Parameters
        ----------
        x : array_like
            Position along the road from below the axle, positive forward [m].

        Returns
        -------
        ndarray
            Height above the level road [m], shaped like ``x``: that of the cleat there
            (:meth:`Cleat.elevation`), 0 between them.
        """
        return np.max([c.elevation(x) for c in self.cleats], axis=0)

    def piece_hits(
        self, radius: float, deflection: float, theta: FloatArray
    ) -> list[tuple[FloatArray, ArrayLike]]:
        """The level road (piece 0) and each cleat (:meth:`pieces`) along each ray.

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m].
        deflection : float
            Deflection ``H`` against the level road [m]; the level road is ``a - H`` below the
            axle.
        theta : ndarray
            Ray angles from the downward vertical through the axle (the centre of the contact
            patch on the level road), positive forward [rad].

        Returns
        -------
        list of (ndarray, array_like)
            The distances from the axle to the road and to each cleat [m] (``inf`` where
            missed), each with its piece index.
        """
        road = FlatRoad().distance(radius, deflection, theta)
        hits: list[tuple[FloatArray, ArrayLike]] = [(road, 0)]
        for k, cleat in enumerate(self.cleats):
            bump, part = cleat._bump(radius, deflection, theta)
            hits.append((bump, part + 3 * k))
        return hits

    def pieces(self, radius: float, deflection: float, theta: FloatArray) -> NDArray[np.intp]:
        """0 for the road, ``3 k + 1`` to ``3 k + 3`` for the pieces of cleat ``k``.

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m].
        deflection : float
            Deflection ``H`` against the level road [m]; the level road is ``a - H`` below the
            axle.
        theta : ndarray
            Ray angles from the downward vertical through the axle (the centre of the contact
            patch on the level road), positive forward [rad].

        Returns
        -------
        ndarray of int
            Piece index, shaped like ``theta``: 0 the road; ``3 k + p`` piece ``p`` of cleat
            ``k`` (counted from 0 in road order; ``p`` as :meth:`Cleat.pieces`); -1 where the
            ray misses the surface.
        """
        return super().pieces(radius, deflection, theta)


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
        for name, values in (("profile x", xs), ("profile elevation", es)):
            far = np.flatnonzero(np.abs(values) > LENGTH_MAX)
            if far.size:
                valid = f"in [-{LENGTH_MAX:g}, {LENGTH_MAX:g}] m"
                raise ParameterError(name, float(values[far[0]]), valid, f"point {far[0] + 1}")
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
        """Raise :class:`ParameterError` when the profile does not fit the tire.

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m].
        deflection : float
            Deflection ``H`` against the level road [m]; the level road is ``a - H`` below the
            axle.

        Raises
        ------
        ParameterError
            If the highest point reaches the axle height (``>= a - H``), or the profile does
            not cover the region where the band can touch: ``|x|`` up to 1.1 times the
            half-chord of the undeformed circle at the highest point, at most ``a``.
        """
        top = float(self.elevation_m.max())
        if top >= radius - deflection:
            raise ParameterError(
                "profile elevation", top, f"< radius - deflection = {radius - deflection:g}"
            )
        # the undeformed circle dips below the highest point for |x| < sqrt(a^2 - depth^2); the
        # band bulges a little beyond, hence the 10 % margin
        depth = radius - deflection - top
        need = min(1.1 * math.sqrt(max((radius - depth) * (radius + depth), 0.0)), radius)
        if self.x[0] > -need or self.x[-1] < need:
            raise ParameterError(
                "profile x range",
                f"[{self.x[0]:g}, {self.x[-1]:g}]",
                f"covering the contact region [-{need:g}, {need:g}]",
            )

    def travelled(self, distance: float) -> Surface:
        """The profile after the tire has rolled ``distance`` forward: shifted back.

        Parameters
        ----------
        distance : float
            Distance rolled [m].

        Returns
        -------
        Surface
            The profile with ``x - distance``.
        """
        return Profile(self.x - distance, self.elevation_m)

    def elevation(self, x: ArrayLike) -> FloatArray:
        """Height of the profile above the level road at road position ``x`` [m] (for plots).

        Parameters
        ----------
        x : array_like
            Position along the road from below the axle, positive forward [m].

        Returns
        -------
        ndarray
            Height above the level road [m], shaped like ``x``: linear between the points,
            the end values beyond them.
        """
        return np.interp(as_float_array("x", x), self.x, self.elevation_m)

    def distance(self, radius: float, deflection: float, theta: FloatArray) -> FloatArray:
        base = -(radius - deflection)
        return ray_polyline_hits(theta, self.x, base + self.elevation_m)[0]

    def pieces(self, radius: float, deflection: float, theta: FloatArray) -> NDArray[np.intp]:
        """Index of the straight stretch of the profile each ray meets.

        Consecutive collinear segments form one stretch; every real kink starts a new one.

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m].
        deflection : float
            Deflection ``H`` against the level road [m]; the level road is ``a - H`` below the
            axle.
        theta : ndarray
            Ray angles from the downward vertical through the axle (the centre of the contact
            patch on the level road), positive forward [rad].

        Returns
        -------
        ndarray of int
            Stretch index, counted from 0 at the first point of the profile, shaped like
            ``theta``; -1 where the ray misses the profile.
        """
        base = -(radius - deflection)
        _, segment = ray_polyline_hits(theta, self.x, base + self.elevation_m)
        slope = np.diff(self.elevation_m) / np.diff(self.x)
        kink = np.abs(np.diff(slope)) > 1e-12 * (1.0 + np.abs(slope[1:]))
        stretch = np.concatenate(([0], np.cumsum(kink)))
        return np.where(segment >= 0, stretch[np.maximum(segment, 0)], -1).astype(np.intp)
