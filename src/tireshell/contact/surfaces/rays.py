"""Rays from the axle against polylines: the geometry of cleats and measured profiles."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

__all__ = ["ray_polyline_distance", "ray_polyline_hits"]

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
