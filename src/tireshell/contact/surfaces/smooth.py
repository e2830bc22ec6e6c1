"""The smooth symmetric surfaces: the level road (Eq. 13) and a test drum.

Both have closed-form gap functions, whose derivatives (Taylor jets) the report's criterion and
the semi-analytic contact solution need.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (13)-(15) and Section V
   ("the tire running on a large test wheel").
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ...band.geometry import shape_derivatives
from ...common.checks import as_float_array, check_scalar_positive
from ...common.errors import ParameterError
from .base import LENGTH_MAX, LENGTH_MIN, Surface
from .jets import jet_cos_sin, jet_div, jet_mul, jet_sqrt, jet_to_derivatives

__all__ = ["Drum", "FlatRoad", "check_surface"]

FloatArray = NDArray[np.float64]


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

    def travelled(self, distance: float) -> Surface:
        """The level road looks the same after any distance: itself.

        Parameters
        ----------
        distance : float
            Distance rolled [m].

        Returns
        -------
        Surface
            This surface.
        """
        return self

    def intersection_half_angle(self, radius: float, deflection: float) -> float:
        """``theta0`` of Eq. (14).

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m].
        deflection : float
            Deflection ``H`` against the level road [m]; the level road is ``a - H`` below the
            axle.

        Returns
        -------
        float
            Half-angle ``theta0`` of the geometric patch, ``cos(theta0) = 1 - H/a`` [rad].
        """
        return 2.0 * math.asin(math.sqrt(deflection / (2.0 * radius)))

    def gap_values(self, radius: float, deflection: float, theta: FloatArray) -> FloatArray:
        # ((1 - c0) - (1 - cos)) / cos with 1 - cos = 2 sin^2(theta/2): no cancellation
        c = np.cos(theta)
        with np.errstate(divide="ignore", invalid="ignore"):
            g = (deflection / radius - 2.0 * np.sin(0.5 * theta) ** 2) / c
        return np.where(c > 0.0, g, -np.inf)

    def distance(self, radius: float, deflection: float, theta: FloatArray) -> FloatArray:
        c = np.cos(theta)
        return np.where(c > 0.0, (radius - deflection) / np.where(c > 0, c, 1.0), np.inf)

    def jet(self, radius: float, deflection: float, theta: FloatArray, order: int) -> FloatArray:
        """``g`` of Eq. (13) and its ``theta``-derivatives up to ``order`` (<= 4), Eq. (15).

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m].
        deflection : float
            Deflection ``H`` against the level road [m]; the level road is ``a - H`` below the
            axle.
        theta : ndarray
            Ray angles from the downward vertical through the axle (the centre of the contact
            patch), positive forward [rad], ``|theta| < pi/2``.
        order : int
            Highest derivative, 0 to 4.

        Returns
        -------
        ndarray
            Shape ``(order + 1,) + theta.shape``; row ``k`` is ``g^(k)(theta)`` [rad^-k]
            (row 0: ``g`` [-]).

        Raises
        ------
        ParameterError
            If ``order > 4``.
        """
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
        radius = check_scalar_positive("drum_radius", self.radius)
        if not LENGTH_MIN <= radius <= LENGTH_MAX:
            raise ParameterError(
                "drum_radius",
                radius,
                f"in [{LENGTH_MIN:g}, {LENGTH_MAX:g}] m (use the flat road beyond)",
            )
        object.__setattr__(self, "radius", radius)

    def travelled(self, distance: float) -> Surface:
        """The drum turns under the fixed axle: itself.

        Parameters
        ----------
        distance : float
            Distance rolled [m].

        Returns
        -------
        Surface
            This surface.
        """
        return self

    def elevation(self, x: ArrayLike) -> FloatArray:
        """Height of the drum surface relative to its top, ``sqrt(R^2 - x^2) - R`` [m].

        The top of the drum is on the level road, so this is also the height above it.

        Parameters
        ----------
        x : array_like
            Position along the road from below the axle (above the drum centre), positive
            forward [m].

        Returns
        -------
        ndarray
            Height of the drum surface relative to its top [m], ``<= 0``, shaped like ``x``;
            ``-inf`` where ``|x| > R``.
        """
        u = as_float_array("x", x)
        return np.where(
            np.abs(u) <= self.radius,
            np.sqrt(np.maximum(self.radius**2 - u**2, 0.0)) - self.radius,
            -np.inf,
        )

    def intersection_half_angle(self, radius: float, deflection: float) -> float:
        """Angle at the axle of the triangle axle - drum centre - circle crossing.

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m].
        deflection : float
            Deflection ``H`` against the level road [m]; the level road is ``a - H`` below the
            axle.

        Returns
        -------
        float
            Angle from the downward vertical at which the undeformed circle of radius ``a``
            crosses the drum [rad]; 0 when ``H = 0``.
        """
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
        """``g`` and its ``theta``-derivatives up to ``order``, by Taylor arithmetic.

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m].
        deflection : float
            Deflection ``H`` against the level road [m]; the level road is ``a - H`` below the
            axle.
        theta : ndarray
            Ray angles from the downward vertical through the axle (the centre of the contact
            patch), positive forward [rad], on rays that meet the drum.
        order : int
            Highest derivative, >= 0.

        Returns
        -------
        ndarray
            Shape ``(order + 1,) + theta.shape``; row ``k`` is ``g^(k)(theta)`` [rad^-k]
            (row 0: ``g`` [-]).
        """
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


def check_surface(surface: object, name: str = "surface") -> Surface:
    """The surface under the tire, checked: ``None`` means the level road.

    Parameters
    ----------
    surface : Surface or None
        The surface, or None for :class:`FlatRoad`.
    name : str, optional
        Parameter name, used in the error message.

    Returns
    -------
    Surface
        ``surface`` itself, or a new ``FlatRoad()`` for None.

    Raises
    ------
    ParameterError
        If ``surface`` is neither None nor a :class:`Surface`.

    Examples
    --------
    >>> check_surface(None)
    FlatRoad()
    """
    if surface is None:
        return FlatRoad()
    if not isinstance(surface, Surface):
        raise ParameterError(
            name, surface, "a Surface (FlatRoad, Drum, Cleat, Profile, ...) or None"
        )
    return surface
