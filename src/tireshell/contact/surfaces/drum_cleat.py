"""A test drum with a cleat across its surface: the drum turns the cleat under the tire.

The drum is that of :class:`~tireshell.contact.surfaces.Drum` (radius ``R``, its top ``a - H``
below the axle, its centre ``d = a - H + R`` below it); the cleat is a bar fixed across its
surface, with radial walls and a top concentric with the drum, or a circular segment.  Along each
ray the nearest of the drum circle and the cleat's pieces (:mod:`.rays`).

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Section V ("the tire running on
   a large test wheel", "surfaces other than the flat plane").
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ...common.checks import as_float_array, check_single
from ...common.errors import ParameterError
from .base import PiecewiseSurface
from .obstacles import check_below_axle, check_cleat_section, segment_radius
from .rays import ray_circle_distance, ray_polyline_hits
from .smooth import Drum

__all__ = ["DrumCleat"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class DrumCleat(PiecewiseSurface):
    """A drum of radius ``drum_radius`` [m] with a cleat ``height`` by ``width`` [m] on it.

    The drum lies under the axle as a :class:`~tireshell.contact.surfaces.Drum` does: its top
    ``a - H`` below the axle (``H`` the deflection against the level road there), its centre
    ``a - H + R`` below.  ``angle`` [rad] is that of the cleat's centre on the drum, measured
    at the drum's centre from its top, positive ahead: the cleat sits ``R angle`` along the
    drum's surface ahead of its top, and the turning drum brings it toward the tire
    (:meth:`travelled`).  ``width`` is the arc length the cleat covers on the drum, less than
    half its circumference.  ``shape`` ``"rect"`` has radial walls and a top at ``R + height``
    from the drum's centre; ``"round"`` is the circular segment from the drum's surface at the
    ends of that arc to ``height`` above it in the middle.

    Examples
    --------
    >>> on_top = DrumCleat(drum_radius=1.0, height=0.01, width=0.02, angle=0.0)
    >>> round(float(on_top.gap(0.3, 0.02, 0.0)[()]) * 0.3, 12)  # H + height under the axle
    0.03
    >>> far = DrumCleat(1.0, 0.01, 0.02, angle=1.0)
    >>> float(far.gap(0.3, 0.02, 0.0)[()]) == float(Drum(1.0).gap(0.3, 0.02, 0.0)[()])
    True
    """

    drum_radius: float
    height: float
    width: float
    angle: float = 0.0
    shape: str = "rect"

    def __post_init__(self) -> None:
        radius = Drum(self.drum_radius).radius
        height, width = check_cleat_section(self.height, self.width, self.shape)
        if not width < math.pi * radius:
            raise ParameterError(
                "cleat_width",
                width,
                f"< pi drum_radius = {math.pi * radius:g} (less than half the drum's "
                "circumference)",
            )
        angle = as_float_array("cleat_angle", self.angle)
        object.__setattr__(self, "drum_radius", radius)
        object.__setattr__(self, "height", height)
        object.__setattr__(self, "width", width)
        object.__setattr__(self, "angle", check_single("cleat_angle", self.angle, angle))

    @property
    def drum(self) -> Drum:
        """The drum without its cleat."""
        return Drum(self.drum_radius)

    def validate(self, radius: float, deflection: float) -> None:
        """Raise :class:`ParameterError` when the cleat reaches the axle's height.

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
            If the cleat, passing over the drum's top, would reach the axle
            (``height >= a - H``).
        """
        check_below_axle("cleat_height", self.height, radius, deflection)

    def obstacle_end(self) -> float:
        """The cleat's far edge ahead along the drum's surface: ``R_d angle + width/2``.

        Returns
        -------
        float
            [m].
        """
        return self.drum_radius * self.angle + 0.5 * self.width

    def travelled(self, distance: float) -> DrumCleat:
        """The drum after the tire has rolled ``distance`` on it: turned by ``distance / R``.

        The drum's surface moves under the fixed axle at the road speed, so the cleat comes
        toward the tire, passes under it and comes round again every ``2 pi R``.

        Parameters
        ----------
        distance : float
            Distance rolled [m].

        Returns
        -------
        DrumCleat
            The drum with its cleat at ``angle - distance / drum_radius``.

        Examples
        --------
        >>> DrumCleat(2.0, 0.01, 0.02, angle=0.5).travelled(0.4).angle
        0.3
        """
        return replace(self, angle=self.angle - distance / self.drum_radius)

    def piece_hits(
        self, radius: float, deflection: float, theta: FloatArray
    ) -> list[tuple[FloatArray, ArrayLike]]:
        """The drum (piece 0) and the cleat's pieces (:meth:`pieces`) along each ray.

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m].
        deflection : float
            Deflection ``H`` against the level road [m]; the drum's top is ``a - H`` below
            the axle.
        theta : ndarray
            Ray angles from the downward vertical through the axle, positive forward [rad].

        Returns
        -------
        list of (ndarray, array_like)
            The distances from the axle to the drum and to each piece of the cleat [m]
            (``inf`` where missed), each with its piece index.
        """
        drum = self.drum.distance(radius, deflection, theta)
        if self.shape == "round":
            return [(drum, 0), (self._arc_distance(radius, deflection, theta), 1)]
        half = 0.5 * self.width / self.drum_radius
        top = self.drum_radius + self.height
        d = radius - deflection + self.drum_radius  # axle to drum centre
        # the circle of the top, concentric with the drum: |D|^2 - top^2 = (d - top)(d + top)
        lid = ray_circle_distance(
            theta, 0.0, -d, top, (radius - deflection - self.height) * (d + top)
        )
        with np.errstate(invalid="ignore"):  # inf * 0 where a ray misses
            seen = np.arctan2(lid * np.sin(theta), d - lid * np.cos(theta))
        off = np.mod(seen - self.angle + np.pi, 2.0 * np.pi) - np.pi
        lid = np.where(np.abs(off) <= half, lid, np.inf)
        walls = [
            ray_polyline_hits(theta, *self._wall(radius, deflection, self.angle + side * half))[0]
            for side in (-1.0, 1.0)
        ]
        return [(drum, 0), (walls[0], 1), (lid, 2), (walls[1], 3)]

    def pieces(self, radius: float, deflection: float, theta: FloatArray) -> NDArray[np.intp]:
        """0 for the drum, 1-3 for the walls and top of a rectangular cleat, 1 for a round one.

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m].
        deflection : float
            Deflection ``H`` against the level road [m]; the drum's top is ``a - H`` below
            the axle.
        theta : ndarray
            Ray angles from the downward vertical through the axle, positive forward [rad].

        Returns
        -------
        ndarray of int
            Piece index, shaped like ``theta``: 0 the drum; for a rectangular cleat 1 its wall
            at ``angle - width/(2 R)``, 2 its top, 3 its wall at ``angle + width/(2 R)``; 1 a
            round cleat; -1 where the ray misses the surface.
        """
        return super().pieces(radius, deflection, theta)

    def _wall(self, radius: float, deflection: float, at: float) -> tuple[FloatArray, FloatArray]:
        """A radial wall at drum angle ``at``: from the drum's surface to the cleat's top."""
        r = np.array([self.drum_radius, self.drum_radius + self.height])
        # -d + r cos(at) without the cancellation of d and r on a large drum
        y = -(radius - deflection) + (r - self.drum_radius) - 2.0 * r * math.sin(0.5 * at) ** 2
        return r * math.sin(at), y

    def _arc_distance(self, radius: float, deflection: float, theta: FloatArray) -> FloatArray:
        """Distance to the round cleat's circle: through the drum's surface at the ends of
        the arc ``width`` and ``height`` above it in the middle."""
        R, c = self.drum_radius, self.height
        half = 0.5 * self.width / R
        top = R + c
        rho = segment_radius(R * math.sin(half), c + 2.0 * R * math.sin(0.5 * half) ** 2)
        d = radius - deflection + R
        lift = c - rho  # the circle's centre above the drum's surface, along the cleat's radius
        k = R + lift  # and from the drum's centre
        cx = k * math.sin(self.angle)
        cy = -(radius - deflection) + lift - 2.0 * k * math.sin(0.5 * self.angle) ** 2
        # |C|^2 - rho^2 = (d - top)^2 + 4 d top s + 2 rho (d - top - 2 d s), s = sin^2(angle/2),
        # with d - top = a - H - height > 0: no cancellation for flat arcs (rho large)
        clear = radius - deflection - c
        s = math.sin(0.5 * self.angle) ** 2
        power = clear**2 + 4.0 * d * top * s + 2.0 * rho * (clear - 2.0 * d * s)
        return ray_circle_distance(theta, cx, cy, rho, power)
