"""Rigid surfaces the band can touch, described by one gap function.

The base class and its helpers are in :mod:`.base`, the flat road and the drum in
:mod:`.smooth`, cleats and measured profiles in :mod:`.obstacles`, the step in :mod:`.step` and
the drum with a cleat in :mod:`.drum_cleat`.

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
* :class:`Cleats`: several such bars across a flat road (a row for transient cleat tests).
* :class:`Step`: the road steps up or down by a height, at a vertical wall or along a ramp.
* :class:`DrumCleat`: a test drum with a bar across its surface, which the turning drum brings
  under the tire.
* :class:`Profile`: a measured road profile (elevation against ``x``), linear between points.

The surfaces fixed to the road move back under the axle as the tire rolls forward, the drum's
cleat turns toward it (:meth:`Surface.travelled`).

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (12)-(14) and Section V
   ("the tire running on a large test wheel", "surfaces other than the flat plane").
"""

from .base import Surface, check_setting, surface_point
from .drum_cleat import DrumCleat
from .obstacles import Cleat, Cleats, Profile
from .smooth import Drum, FlatRoad, check_surface
from .step import Step

__all__ = [
    "Cleat",
    "Cleats",
    "Drum",
    "DrumCleat",
    "FlatRoad",
    "Profile",
    "Step",
    "Surface",
    "check_setting",
    "check_surface",
    "surface_point",
]
