"""A step in the road: the level changes by a height at a wall or along a straight ramp.

The road is the level road behind the step and the level ``height`` higher beyond it, joined
by a vertical wall or a ramp; along each ray the nearest of the three pieces (:mod:`.rays`).

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Section V ("surfaces other than
   the flat plane").
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ...common.checks import as_float_array, check_range, check_single
from .base import LENGTH_MAX, PiecewiseSurface
from .obstacles import check_below_axle
from .rays import ray_polyline_hits
from .smooth import FlatRoad

__all__ = ["Step"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Step(PiecewiseSurface):
    """The road steps up (``height > 0``) or down (``height < 0``) by ``height`` [m].

    Behind the step the road is the level road, ``a - H`` below the axle (so ``H`` is the
    deflection against it); beyond, the road is ``height`` higher.  ``position`` is the
    horizontal distance of the step ahead of the axle [m]; ``ramp`` the horizontal length of a
    straight ramp centred there [m], 0 for a vertical wall.

    Examples
    --------
    >>> step = Step(height=0.01, position=0.0)
    >>> round(float(step.gap(0.3, 0.02, 0.1)[()]), 12)  # ahead: the level 10 mm higher
    0.09548117344
    >>> round(float(Step(0.01, position=0.5).gap(0.3, 0.02, 0.0)[()]) * 0.3, 12)  # H below
    0.02
    """

    height: float
    position: float = 0.0
    ramp: float = 0.0

    def __post_init__(self) -> None:
        for name, value in (("step_height", self.height), ("step_position", self.position)):
            checked = check_range(name, value, -LENGTH_MAX, LENGTH_MAX)
            object.__setattr__(self, name.removeprefix("step_"), check_single(name, value, checked))
        ramp = check_range("step_ramp", self.ramp, 0.0, LENGTH_MAX)
        object.__setattr__(self, "ramp", check_single("step_ramp", self.ramp, ramp))

    def validate(self, radius: float, deflection: float) -> None:
        """Raise :class:`ParameterError` when the step does not fit the tire.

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
            If a step up reaches the axle's height (``height >= a - H``): rolling on, the
            axle would run into the wall.
        """
        check_below_axle("step_height", self.height, radius, deflection)

    def obstacle_end(self) -> float:
        """The step's far end ahead: ``position + ramp/2``.

        Returns
        -------
        float
            [m].
        """
        return self.position + 0.5 * self.ramp

    def travelled(self, distance: float) -> Step:
        """The step after the tire has rolled ``distance`` forward: that much nearer.

        Parameters
        ----------
        distance : float
            Distance rolled [m].

        Returns
        -------
        Step
            The step at ``position - distance``.

        Examples
        --------
        >>> Step(0.01, position=0.5).travelled(0.2).position
        0.3
        """
        return replace(self, position=self.position - distance)

    def elevation(self, x: ArrayLike) -> FloatArray:
        """Height of the road above the level road at road position ``x`` [m] (for plots).

        Parameters
        ----------
        x : array_like
            Position along the road from below the axle, positive forward [m].

        Returns
        -------
        ndarray
            Height above the level road [m], shaped like ``x``: 0 behind the step, ``height``
            beyond it (from ``position`` on for a wall), linear along a ramp.
        """
        u = as_float_array("x", x) - self.position
        if self.ramp == 0.0:
            return np.where(u >= 0.0, self.height, 0.0)
        return self.height * np.clip(u / self.ramp + 0.5, 0.0, 1.0)

    def piece_hits(
        self, radius: float, deflection: float, theta: FloatArray
    ) -> list[tuple[FloatArray, ArrayLike]]:
        """The road behind (piece 0), the wall or ramp (1) and the road beyond (2).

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
            The distances from the axle to each piece [m] (``inf`` where missed), each with
            its piece index: 0 the level road behind the step, 1 the wall or ramp, 2 the
            road ``height`` higher beyond it (the same as :meth:`pieces`).
        """
        start, end = self.position - 0.5 * self.ramp, self.position + 0.5 * self.ramp
        base = -(radius - deflection)
        wall, _ = ray_polyline_hits(
            theta, np.array([start, end]), base + np.array([0.0, self.height])
        )
        behind = FlatRoad().distance(radius, deflection, theta)
        beyond = FlatRoad().distance(radius, deflection + self.height, theta)
        with np.errstate(invalid="ignore"):  # inf * 0 where a ray misses a level
            behind = np.where(behind * np.sin(theta) <= start, behind, np.inf)
            beyond = np.where(beyond * np.sin(theta) >= end, beyond, np.inf)
        return [(behind, 0), (wall, 1), (beyond, 2)]

    def pieces(self, radius: float, deflection: float, theta: FloatArray) -> NDArray[np.intp]:
        """0 for the road behind the step, 1 for its wall or ramp, 2 for the road beyond.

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
            Piece index, shaped like ``theta``: 0 the level road behind the step, 1 the wall
            or ramp, 2 the road beyond; -1 where the ray misses the surface.
        """
        return super().pieces(radius, deflection, theta)
