"""Rays from the axle against polylines and circles: the geometry of obstacles and profiles.

A surface made of several pieces (a road and a cleat, the levels of a step) meets a ray first
where the nearest of its pieces does (:func:`nearest_hits`).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["nearest_hits", "ray_circle_distance", "ray_polyline_distance", "ray_polyline_hits"]

FloatArray = NDArray[np.float64]


def ray_polyline_distance(
    theta: FloatArray, px: FloatArray, py: FloatArray, segments: bool = False
) -> FloatArray:
    """Nearest distance along rays ``(sin t, -cos t)`` to a polyline below the axle.

    ``inf`` where a ray misses.  With ``segments``, the index of the segment hit instead (-1 if
    none), as floats; :func:`ray_polyline_hits` gives both at once.

    Parameters
    ----------
    theta : ndarray
        Ray angles from the downward vertical [rad], forward positive.
    px, py : ndarray
        Polyline vertices in the axle frame [m] (``x`` forward, ``y`` up).
    segments : bool
        Return the segment index instead of the distance.

    Returns
    -------
    ndarray
        Distance from the axle [m] (or segment index), shaped like ``theta``.

    Examples
    --------
    >>> float(ray_polyline_distance(np.array(0.0), np.array([-1.0, 1.0]), np.array([-2.0, -2.0])))
    2.0
    """
    distance, segment = ray_polyline_hits(theta, px, py)
    return segment.astype(float) if segments else distance


def ray_polyline_hits(
    theta: FloatArray, px: FloatArray, py: FloatArray
) -> tuple[FloatArray, NDArray[np.intp]]:
    """Nearest distance along rays ``(sin t, -cos t)`` to a polyline, and the segment hit.

    Each segment is intersected only with the rays inside the angle it subtends at the axle
    (found by a sorted search), so the cost grows with rays plus segments, not their product.

    Parameters
    ----------
    theta : ndarray
        Ray angles from the downward vertical [rad], forward positive.
    px, py : ndarray
        Polyline vertices in the axle frame [m] (``x`` forward, ``y`` up).

    Returns
    -------
    distance : ndarray
        Distance from the axle [m], shaped like ``theta``; ``inf`` where a ray misses.
    segment : ndarray of int
        Index of the nearest segment hit, -1 where a ray misses.

    Examples
    --------
    >>> px, py = np.array([-1.0, 1.0]), np.array([-2.0, -2.0])
    >>> d, i = ray_polyline_hits(np.array([0.0, 3.0]), px, py)
    >>> d.tolist(), i.tolist()
    ([2.0, inf], [0, -1])
    """
    t = np.asarray(theta, dtype=float)
    flat = np.mod(t.ravel() + np.pi, 2.0 * np.pi) - np.pi
    order = np.argsort(flat)
    sorted_t = flat[order]
    phi = np.arctan2(px, -py)  # angle of each vertex from the downward vertical
    lo = np.searchsorted(sorted_t, np.minimum(phi[:-1], phi[1:]), side="left")
    hi = np.searchsorted(sorted_t, np.maximum(phi[:-1], phi[1:]), side="right")
    counts = hi - lo
    segment = np.repeat(np.arange(px.size - 1), counts)
    starts = np.repeat(lo - np.concatenate(([0], np.cumsum(counts)[:-1])), counts)
    ray = order[np.arange(segment.size) + starts]
    dx, dy = np.sin(flat[ray]), -np.cos(flat[ray])
    x1, y1 = px[segment], py[segment]
    ex, ey = px[segment + 1] - x1, py[segment + 1] - y1
    # s d = P1 + u E  =>  [d, -E] [s, u]^T = P1
    det = ex * dy - ey * dx
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (ex * y1 - ey * x1) / det
        u = (dx * y1 - dy * x1) / det
    tol = 1e-12
    ok = (det != 0.0) & (u >= -tol) & (u <= 1.0 + tol) & (s > 0.0)
    out = np.full(flat.size, np.inf)
    np.minimum.at(out, ray[ok], s[ok])
    hit = np.full(flat.size, -1, dtype=np.intp)
    nearest = ok & (s == out[ray])
    hit[ray[nearest]] = segment[nearest]
    return out.reshape(t.shape), hit.reshape(t.shape)


def ray_circle_distance(
    theta: FloatArray, cx: float, cy: float, rho: float, power: float
) -> FloatArray:
    """Nearest distance along rays ``(sin t, -cos t)`` to a circle the axle lies outside of.

    The circle has its centre at ``(cx, cy)`` in the axle frame and radius ``rho``; the caller
    also gives ``power = cx^2 + cy^2 - rho^2`` (> 0, the axle outside), in a form that keeps its
    digits (for a flat arc ``rho`` is large and the difference small).

    Parameters
    ----------
    theta : ndarray
        Ray angles from the downward vertical [rad], forward positive.
    cx, cy : float
        Centre of the circle in the axle frame [m] (``x`` forward, ``y`` up).
    rho : float
        Radius of the circle [m].
    power : float
        Power of the axle with respect to the circle, ``|C|^2 - rho^2`` [m^2], > 0.

    Returns
    -------
    ndarray
        Distance from the axle to the nearer crossing [m], shaped like ``theta``; ``inf``
        where a ray misses the circle or meets it only behind the axle.

    Examples
    --------
    >>> float(ray_circle_distance(np.array(0.0), 0.0, -3.0, 1.0, 3.0**2 - 1.0**2))
    2.0
    """
    dx, dy = np.sin(theta), -np.cos(theta)
    b = dx * cx + dy * cy  # the foot of the perpendicular from the centre along the ray
    # rho^2 less the centre's squared distance from the ray: no cancellation of |C|^2 and b^2
    disc = rho**2 - (dx * cy - dy * cx) ** 2
    root = np.sqrt(np.where(disc >= 0.0, disc, 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        s = power / (b + root)  # the near root b - sqrt(disc), in a form that keeps its digits
    return np.where((disc >= 0.0) & (s > 0.0), s, np.inf)


def nearest_hits(
    hits: Sequence[tuple[ArrayLike, ArrayLike]],
) -> tuple[FloatArray, NDArray[np.intp]]:
    """The nearest of several pieces of a surface along each ray, and the piece it is.

    Parameters
    ----------
    hits : sequence of (array_like, array_like)
        For each piece (or group of pieces) the distance along each ray [m] (``inf`` where
        the ray misses it) and its piece index (an int, or an int array like the distances);
        all broadcast to one shape.  On a tie the earlier entry wins.

    Returns
    -------
    distance : ndarray
        The least distance along each ray [m]; ``inf`` where every piece is missed.
    piece : ndarray of int
        The piece index of that nearest hit, -1 where every piece is missed.

    Examples
    --------
    >>> d, i = nearest_hits([(np.array([2.0, 3.0, np.inf]), 0), (np.array([2.0, 1.0, np.inf]), 5)])
    >>> d.tolist(), i.tolist()
    ([2.0, 1.0, inf], [0, 5, -1])
    """
    distances = np.broadcast_arrays(*(np.asarray(d, dtype=float) for d, _ in hits))
    stacked = np.stack(distances)
    labels = np.stack(
        [np.broadcast_to(np.asarray(p, dtype=np.intp), stacked.shape[1:]) for _, p in hits]
    )
    which = np.argmin(stacked, axis=0)[None]
    nearest = np.take_along_axis(stacked, which, axis=0)[0]
    piece = np.take_along_axis(labels, which, axis=0)[0]
    return nearest, np.where(np.isfinite(nearest), piece, -1).astype(np.intp)
