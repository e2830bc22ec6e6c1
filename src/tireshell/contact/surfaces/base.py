"""The surface under the tire: one gap function for every kind of surface.

A band point at angle ``theta`` (from the downward vertical through the axle, positive forward)
moves along its ray; the surface crosses that ray at distance ``s(theta)`` from the axle.  The band
cannot pass through it, so ``zeta >= g(theta) = 1 - s(theta)/a``.  ``g = -inf`` where the ray
misses the surface.  Geometry is in the axle frame: ``x`` forward along the road, ``y`` up, axle at
the origin; the level road lies at ``y = -(a - H)``, so ``H`` is always the deflection against the
level road.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (12)-(14).
"""

from __future__ import annotations

from abc import ABC, abstractmethod

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ...common.checks import as_float_array, check_deflection, check_scalar_positive, check_single
from ...common.errors import ParameterError
from .rays import nearest_hits

__all__ = [
    "LENGTH_MAX",
    "LENGTH_MIN",
    "PiecewiseSurface",
    "Surface",
    "check_setting",
    "surface_point",
]

FloatArray = NDArray[np.float64]

#: Largest length [m] describing a surface (a drum radius, a profile coordinate).  Beyond it a
#: drum's gap differs from the flat road's by about ``x^2/(2 R a)``, below 1e-12 for any band of
#: radius up to a metre or so (use :class:`~tireshell.contact.surfaces.FlatRoad`); the closed
#: forms and the ray-segment intersections multiply lengths, which overflow beyond about 1e154 m.
LENGTH_MAX = 1.0e12
#: Least radius [m] of the band and of a drum: a micron.  Smaller is no tire or drum, and the
#: geometry (axis of a plot, the drum's angular size ``R/d``) loses its digits.
LENGTH_MIN = 1.0e-6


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
        If ``radius`` is not a single number in ``[LENGTH_MIN, LENGTH_MAX]`` or
        ``deflection`` is out of range.
    """
    a = check_scalar_positive("radius", radius)
    if not LENGTH_MIN <= a <= LENGTH_MAX:
        raise ParameterError("radius", a, f"in [{LENGTH_MIN:g}, {LENGTH_MAX:g}] m")
    h = check_deflection("deflection", deflection, a)
    return a, check_single("deflection", deflection, h, f"a single number in [0, {a:g})")


class Surface(ABC):
    """A rigid surface under the tire: the gap function ``g(theta) = 1 - s(theta)/a``."""

    #: True for surfaces symmetric about ``theta = 0`` with smooth ``g`` (semi-analytic solver).
    symmetric_smooth: bool = False

    @abstractmethod
    def distance(self, radius: float, deflection: float, theta: FloatArray) -> FloatArray:
        """Distance ``s`` [m] from the axle to the surface along each ray; ``inf`` if missed.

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
        ndarray
            Distance ``s`` from the axle to the nearest point of the surface along each ray
            [m], shaped like ``theta``; ``inf`` where the ray misses the surface.
        """

    def gap(self, radius: float, deflection: float, theta: ArrayLike) -> FloatArray:
        """Gap function ``g = 1 - s/a`` [-]; ``-inf`` where the ray misses the surface.

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m], > 0.
        deflection : float
            Deflection ``H`` against the level road [m], ``0 <= H < a``.
        theta : array_like
            Ray angles from the downward vertical through the axle (the centre of the contact
            patch on the level road), positive forward [rad].

        Returns
        -------
        ndarray
            ``g(theta) = 1 - s(theta)/a`` [-], shaped like ``theta``: the least ``zeta = w/a``
            the band can have there (positive inward); ``-inf`` where the ray misses.

        Raises
        ------
        ParameterError
            If ``radius`` or ``deflection`` is out of range, or the surface does not fit the
            tire (:meth:`validate`).

        Examples
        --------
        >>> from tireshell.contact.surfaces import FlatRoad
        >>> float(FlatRoad().gap(0.35, 0.02, 0.0) * 0.35)
        0.02
        """
        a, h = check_setting(radius, deflection)
        self.validate(a, h)
        return self.gap_values(a, h, as_float_array("theta", theta))

    def gap_values(self, radius: float, deflection: float, theta: FloatArray) -> FloatArray:
        """:meth:`gap` without the checks (solvers call it on validated input).

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m], checked (:func:`check_setting`).
        deflection : float
            Deflection ``H`` against the level road [m], checked, ``0 <= H < a``.
        theta : ndarray
            Ray angles from the downward vertical through the axle (the centre of the contact
            patch on the level road), positive forward [rad].

        Returns
        -------
        ndarray
            ``g(theta) = 1 - s(theta)/a`` [-], shaped like ``theta``; ``-inf`` where the ray
            misses the surface.
        """
        return 1.0 - self.distance(radius, deflection, theta) / radius

    def intersection_half_angle(self, radius: float, deflection: float) -> float | None:
        """Half-angle where the undeformed circle leaves a symmetric surface, if known [rad].

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m].
        deflection : float
            Deflection ``H`` against the level road [m]; the level road is ``a - H`` below the
            axle.

        Returns
        -------
        float or None
            Angle from the downward vertical at which the undeformed circle of radius ``a``
            crosses the surface [rad]; None when the surface does not define it (the base
            class, hence every surface that does not override this).
        """
        return None

    def pieces(self, radius: float, deflection: float, theta: FloatArray) -> NDArray[np.intp]:
        """Index of the smooth piece of the surface each ray meets (-1 where it misses).

        ``g`` is smooth along rays that meet the same piece; the report's criterion, which
        needs four derivatives of ``g``, is evaluated only there.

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
            Piece index, shaped like ``theta``, -1 where the ray misses; the base class, for a
            surface of one smooth piece, gives 0 wherever the ray meets it.
        """
        hit = np.isfinite(self.distance(radius, deflection, theta))
        return np.where(hit, 0, -1)

    def obstacle_end(self) -> float | None:
        """How far ahead along the road its obstacle ends, at ``t = 0`` [m]; None if none.

        A transient run has passed the obstacle once it has rolled this far: the part of the
        run the spectrum of the free response is taken from.  The base class (a level road,
        a drum, a measured profile) has none.

        Returns
        -------
        float or None
            The far edge's distance ahead [m], or None.
        """
        return None

    def travelled(self, distance: float) -> Surface:
        """The surface seen from the axle after the tire has rolled ``distance`` forward.

        A surface fixed to the road moves back under the axle; one that turns under it (a
        drum) or looks the same everywhere (a level road) does not change.  The base class has
        no motion defined.

        Parameters
        ----------
        distance : float
            Distance rolled [m].

        Returns
        -------
        Surface
            The surface in the axle frame after that distance.

        Raises
        ------
        ParameterError
            For a surface whose motion is not defined.
        """
        raise ParameterError(
            "surface", type(self).__name__, "a surface that moves with the road or a drum"
        )

    def validate(self, radius: float, deflection: float) -> None:  # noqa: B027 (optional hook)
        """Raise :class:`ParameterError` when the surface does not fit the tire.

        The base class accepts every setting; a surface with limits (obstacle height, profile
        extent) overrides it.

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
            If the surface does not fit a band of this radius at this deflection.
        """

    def elevation(self, x: ArrayLike) -> FloatArray:
        """Surface height above the level road at road position ``x`` [m] (for plots).

        Parameters
        ----------
        x : array_like
            Position along the road from below the axle, positive forward [m].

        Returns
        -------
        ndarray
            Height of the surface above the level road [m], shaped like ``x``; the base class
            gives 0 (the level road itself).
        """
        return np.zeros_like(as_float_array("x", x))

    def jet(self, radius: float, deflection: float, theta: FloatArray, order: int) -> FloatArray:
        """``g`` and its ``theta``-derivatives up to ``order``, shape ``(order + 1, *theta)``.

        Only for :attr:`symmetric_smooth` surfaces.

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
        order : int
            Highest derivative, >= 0.

        Returns
        -------
        ndarray
            Shape ``(order + 1,) + theta.shape``; row ``k`` is ``g^(k)(theta)`` [rad^-k]
            (row 0: ``g`` [-]).

        Raises
        ------
        ParameterError
            In the base class, always: only the flat road and the drum, which override this,
            have closed-form derivatives.
        """
        raise ParameterError("surface", type(self).__name__, "a flat road or a drum for this")


class PiecewiseSurface(Surface):
    """A surface of several smooth pieces (a road and its obstacles): the nearest along a ray.

    A subclass gives the distance along the rays to each of its pieces (:meth:`piece_hits`);
    :meth:`distance` is the nearest of them and :meth:`pieces` the index of that piece.
    """

    @abstractmethod
    def piece_hits(
        self, radius: float, deflection: float, theta: FloatArray
    ) -> list[tuple[FloatArray, ArrayLike]]:
        """Distance along each ray to each piece of the surface, with the piece's index.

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
            For each piece, or group of pieces, the distance from the axle along each ray [m]
            (``inf`` where the ray misses it) and its piece index (an int, or an int array
            shaped like ``theta``); on a tie the earlier entry is the piece hit.
        """

    def distance(self, radius: float, deflection: float, theta: FloatArray) -> FloatArray:
        return nearest_hits(self.piece_hits(radius, deflection, theta))[0]

    def pieces(self, radius: float, deflection: float, theta: FloatArray) -> NDArray[np.intp]:
        return nearest_hits(self.piece_hits(radius, deflection, theta))[1]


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
