"""The unilateral contact problem of a band with a rigid surface, as every solver receives it.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eq. (12).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..band.operator import BandOperator
from .limits import check_tread_compliance
from .surfaces import Surface, surface_point

__all__ = ["ContactProblem"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class ContactProblem:
    """The unilateral contact problem (12) of a band with a surface.

    Attributes
    ----------
    surface : Surface
        The rigid surface.
    radius : float
        Band radius ``a`` [m].
    deflection : float
        Deflection ``H`` against the level road [m].
    operator : BandOperator
        The band operator (Eq. 12 for the foundation ratio ``K``).
    tread_compliance : float
        Tread compliance group ``c = E h^3/(12 a^4 k_tr)`` [-] of a Winkler tread layer
        between band and surface (:func:`~tireshell.band.groups.tread_compliance`), in
        ``[0, MAX_TREAD_COMPLIANCE]`` (:mod:`tireshell.contact.limits`); the contact conditions
        are then ``zeta + c q >= g``, ``q >= 0``, ``q (zeta + c q - g) = 0``.  Default 0, the
        report's bare band.
    """

    surface: Surface
    radius: float
    deflection: float
    operator: BandOperator
    tread_compliance: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "tread_compliance", check_tread_compliance(self.tread_compliance))

    @property
    def K(self) -> float:
        """Foundation ratio ``K`` (Eq. 17) [-]."""
        return float(self.operator.K)

    @property
    def S(self) -> float:
        """Tension group ``T a^2/(E I)`` of the inflated band [-] (0 in the report)."""
        return float(self.operator.S)

    def gap(self, theta: FloatArray) -> FloatArray:
        """Gap function ``g(theta)`` of the surface [-] (``-inf`` where it is out of reach).

        Parameters
        ----------
        theta : ndarray
            Ray angles from the downward vertical through the axle (the centre of the contact
            patch on the level road), positive forward [rad].

        Returns
        -------
        ndarray
            ``g = 1 - s/a`` [-], shaped like ``theta``: the least ``zeta = w/a`` the band can
            have there (:meth:`Surface.gap_values`, without checks), less the uniform
            centrifugal growth of a rolling band
            (:meth:`~tireshell.band.operator.BandOperator.centrifugal_growth`), which the
            contact pressure need not close.
        """
        gap = self.surface.gap_values(self.radius, self.deflection, theta)
        growth = self.operator.centrifugal_growth()
        return gap - growth if growth else gap

    def road_position(self, theta: FloatArray) -> FloatArray:
        """Road position ``x`` [m] where the rays at ``theta`` meet the surface.

        Parameters
        ----------
        theta : ndarray
            Ray angles from the downward vertical through the axle (the centre of the contact
            patch on the level road), positive forward [rad].

        Returns
        -------
        ndarray
            Position along the road from below the axle, positive forward [m], shaped like
            ``theta``; not finite where a ray misses the surface.
        """
        return surface_point(self.surface, self.radius, self.deflection, theta)[0]
