"""Where the undeformed band would cut into a surface: the geometric intersection (Fig. 3).

The report compares measured patches with "the geometric intersection of the undeformed tire and
a plane"; on other surfaces the same idea is the set of rays along which the undeformed circle
lies inside the surface (``g > 0``).

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Fig. 3 and Eq. (14).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

from .surfaces import Surface, check_setting, surface_point

__all__ = ["intersection_half_angle", "intersection_length"]


def intersection_half_angle(surface: Surface, radius: float, deflection: float) -> float:
    """Half-angle where the undeformed circle leaves a symmetric surface (``g = 0``).

    Parameters
    ----------
    surface : Surface
        A surface symmetric about ``theta = 0``.
    radius : float
        Band radius ``a`` [m].
    deflection : float
        Deflection ``H`` [m].

    Returns
    -------
    float
        The half-angle [rad]; ``theta0`` of Eq. (14) on the flat road.

    Examples
    --------
    >>> from tireshell.contact.surfaces import Drum
    >>> bool(np.isclose(intersection_half_angle(Drum(1e9), 0.35, 0.02), np.arccos(0.33 / 0.35)))
    True
    """
    a, h = check_setting(radius, deflection)
    known = surface.intersection_half_angle(a, h)
    if known is not None:
        return known

    def g(t: float) -> float:
        return _scalar_gap(surface, a, h, t)

    hi = 0.5 * np.pi * (1.0 - 1e-12)
    while g(hi) > 0.0:  # pragma: no cover - only for surfaces wrapping half the tire
        hi = 0.5 * (hi + np.pi)
    return float(brentq(g, 0.0, hi, xtol=1e-15)) if g(0.0) > 0.0 else 0.0


def intersection_length(surface: Surface, radius: float, deflection: float) -> float:
    """Road length inside the undeformed circle: the geometric intersection (Fig. 3).

    On the flat road the chord ``2 sqrt(H (2a - H))``; on other surfaces the total length, along
    the road, of the parts where the undeformed band would penetrate (``g > 0``).

    Parameters
    ----------
    surface : Surface
        The surface.
    radius : float
        Band radius ``a`` [m].
    deflection : float
        Deflection ``H`` [m].

    Returns
    -------
    float
        The length [m].

    Examples
    --------
    >>> from tireshell.contact.surfaces import FlatRoad
    >>> a, h = 0.35, 0.02
    >>> bool(np.isclose(intersection_length(FlatRoad(), a, h), 2 * np.sqrt(h * (2 * a - h))))
    True
    """
    a, h = check_setting(radius, deflection)
    surface.validate(a, h)
    if surface.symmetric_smooth:
        beta = intersection_half_angle(surface, a, h)
        x, _ = surface_point(surface, a, h, np.array([-beta, beta]))
        return float(x[1] - x[0])

    def gap(t: float) -> float:
        return _scalar_gap(surface, a, h, t)

    theta = np.linspace(-0.5 * np.pi, 0.5 * np.pi, 4097)[1:-1]
    inside = surface.gap_values(a, h, theta) > 0.0
    edges = np.flatnonzero(np.diff(inside.astype(np.int8)))
    # alternately entering and leaving (the ends of the scan close a run still open there)
    crossings = [float(brentq(gap, theta[i], theta[i + 1], xtol=1e-13)) for i in edges]
    if inside[0]:
        crossings.insert(0, float(theta[0]))
    if inside[-1]:
        crossings.append(float(theta[-1]))
    if not crossings:
        return 0.0
    x, _ = surface_point(surface, a, h, np.array(crossings))
    return float(np.sum(x[1::2] - x[0::2]))


def _scalar_gap(surface: Surface, a: float, h: float, t: float) -> float:
    """``g`` at one angle for the root finders, ``-1`` where the ray misses the surface."""
    value = float(surface.gap_values(a, h, np.array(t)))
    return value if math.isfinite(value) else -1.0
