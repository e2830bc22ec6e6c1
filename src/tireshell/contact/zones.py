"""Contact zones of a discretised solution: edges, edge line loads and distributed pressure.

A concentrated load of the continuous problem falls, on the grid, on the two nodes around it in
proportion to its position, so the split of the end nodes' excess force (over the distributed
pressure extrapolated from inside the zone) locates each zone edge to second order.  The excess
itself is only first-order accurate; the edge loads follow instead from the balance of the zone:
its nodal forces (resultant along and across the zone's mid-direction) equal the distributed
pressure, fitted on the interior nodes and integrated between the edges, plus the two edge
loads.  Both are then second-order accurate.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from .grid import wrapped
from .solution import LineLoad

__all__ = ["POINT_NODES", "zone"]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]

#: A zone of at most this many nodes is a point contact (one line load) at this resolution.
POINT_NODES = 5
_GAUSS = np.polynomial.legendre.leggauss(32)


def _unwrap(theta: FloatArray, run: IntArray) -> FloatArray:
    t = theta[run]
    return np.concatenate(([t[0]], t[0] + np.cumsum(np.mod(np.diff(t), 2.0 * np.pi))))


def zone(
    theta: FloatArray, force: FloatArray, run: IntArray, dtheta: float
) -> tuple[tuple[float, float], list[LineLoad], FloatArray, FloatArray]:
    """Zone ends, line loads and distributed pressure of one run of contact nodes.

    Parameters
    ----------
    theta : ndarray
        The grid [rad].
    force : ndarray
        Nodal forces (pressure times the spacing) [-].
    run : ndarray of int
        The nodes of the zone, in order (it may wrap round the grid).
    dtheta : float
        Grid spacing [rad].

    Returns
    -------
    zone : (float, float)
        Start and end angles [rad]; equal for a point contact.
    line_loads : list of LineLoad
        The two edge loads, or the single load of a point contact.
    pressure_theta, pressure : ndarray
        The distributed pressure ``q`` [-] at the zone's nodes (empty for a point contact).
    """
    t = _unwrap(theta, run)
    f = force[run]
    if run.size <= POINT_NODES:  # too few nodes to tell a distributed part: one line load
        centre = float(wrapped(np.sum(f * t) / np.sum(f)))
        return (centre, centre), [LineLoad(centre, float(f.sum()))], np.zeros(0), np.zeros(0)
    q = f / dtheta
    ends = []
    for side in (slice(0, 2), slice(-2, None)):
        idx = np.arange(run.size)[side]
        inner = np.array([2, 3]) if side.start == 0 else np.array([run.size - 3, run.size - 4])
        slope = (q[inner[1]] - q[inner[0]]) / (t[inner[1]] - t[inner[0]])
        smooth = q[inner[0]] + slope * (t[idx] - t[inner[0]])
        excess = f[idx] - smooth * dtheta
        magnitude = float(excess.sum())
        ends.append(float(np.sum(excess * t[idx]) / magnitude) if magnitude != 0 else t[idx][0])
    left, right = ends
    inner_t, inner_q = t[2:-2], q[2:-2]
    centre = float(np.mean(inner_t))
    coef = np.polyfit(inner_t - centre, inner_q, min(4, inner_t.size - 1))
    mid, half = 0.5 * (left + right), 0.5 * (right - left)
    x, w = _GAUSS
    xs = mid + half * x
    qs = np.polyval(coef, xs - centre)
    along = float(np.sum(f * np.cos(t - mid))) - half * float(np.sum(w * qs * np.cos(xs - mid)))
    across = float(np.sum(f * np.sin(t - mid))) - half * float(np.sum(w * qs * np.sin(xs - mid)))
    total = along / np.cos(half)
    difference = across / np.sin(half) if half > 0.0 else 0.0
    q[:2] = np.polyval(coef, t[:2] - centre)
    q[-2:] = np.polyval(coef, t[-2:] - centre)
    loads = [
        LineLoad(float(wrapped(left)), 0.5 * (total - difference)),
        LineLoad(float(wrapped(right)), 0.5 * (total + difference)),
    ]
    return (loads[0].theta, loads[1].theta), loads, wrapped(t), q
