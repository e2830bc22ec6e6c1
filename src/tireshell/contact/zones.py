"""Contact zones of a discretised solution: edges, edge line loads and distributed pressure.

A concentrated load of the continuous problem falls, on the grid, on the two nodes around it in
proportion to its position, so the split of the end nodes' excess force (over the distributed
pressure extrapolated from inside the zone) locates each zone edge to second order.  The excess
itself is only first-order accurate; the edge loads follow instead from the balance of the zone:
its nodal forces (resultant along and across the zone's mid-direction) equal the distributed
pressure, fitted on the interior nodes and integrated between the edges, plus the two edge
loads.  Both are then second-order accurate.

Where an edge load is below the resolution of the grid (a patch whose pressure falls to zero at
its edge, next to a line contact less than a node away, as on the flat road at large deflection
for a soft foundation), the split of the end nodes' forces can come out slightly negative: the
edge then lies between the two end nodes (at the end node without an excess), a pressure the fit
extrapolates below zero is zero, and an edge load negative within the distributed force near
that edge and the misfit of the pressure fit is zero; one negative beyond that is refused
(:class:`ContactSolverError`).

Through a tread layer (``c > 0``) the pressure is bounded and vanishes at the zone edges: there
are no line loads, and :func:`bounded_zone` reads the pressure off the nodes as it is (the end
nodes' finite pressures are not taken for line loads), each edge where the pressure, linear in
the distance to it, reaches zero beyond the end node.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from .grid import wrapped
from .solution import ContactSolverError, LineLoad

__all__ = ["POINT_NODES", "bounded_zone", "zone"]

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
        Nodal forces (pressure times the spacing) [-], non-negative.
    run : ndarray of int
        The nodes of the zone, in order (it may wrap round the grid).
    dtheta : float
        Grid spacing [rad].

    Returns
    -------
    zone : (float, float)
        Start and end angles [rad]; equal for a point contact.
    line_loads : list of LineLoad
        The two edge loads, or the single load of a point contact; non-negative.
    pressure_theta, pressure : ndarray
        The distributed pressure ``q`` [-] at the zone's nodes (empty for a point contact),
        non-negative.

    Raises
    ------
    ContactSolverError
        If an edge load comes out negative beyond the resolution of its split from the
        distributed pressure (see :func:`_edge_load`): the nodal forces are not those of a
        zone with edge loads and a smooth pressure.
    """
    t = _unwrap(theta, run)
    f = force[run]
    if run.size <= POINT_NODES:  # too few nodes to tell a distributed part: one line load
        centre = float(wrapped(np.sum(f * t) / np.sum(f)))
        return (centre, centre), [LineLoad(centre, float(f.sum()))], np.zeros(0), np.zeros(0)
    q = f / dtheta
    left, right = _edge(t, f, q, dtheta, 0), _edge(t, f, q, dtheta, -1)
    inner_t, inner_q = t[2:-2], q[2:-2]
    centre = float(np.mean(inner_t))
    coef = np.polyfit(inner_t - centre, inner_q, min(4, inner_t.size - 1))
    mid, half = 0.5 * (left + right), 0.5 * (right - left)
    x, w = _GAUSS
    xs = mid + half * x
    qs = np.maximum(np.polyval(coef, xs - centre), 0.0)
    along = float(np.sum(f * np.cos(t - mid))) - half * float(np.sum(w * qs * np.cos(xs - mid)))
    across = float(np.sum(f * np.sin(t - mid))) - half * float(np.sum(w * qs * np.sin(xs - mid)))
    total = along / np.cos(half)
    difference = across / np.sin(half) if half > 0.0 else 0.0
    fit_error = dtheta * float(np.sum(np.abs(np.polyval(coef, inner_t - centre) - inner_q)))
    nodal = q.copy()
    # the end nodes carry the edge loads: their pressure is the fit, continued smoothly (an
    # end node may lie just outside the edge), and zero where it falls below zero (the fit
    # extrapolates there from the interior, whose nodal pressures are non-negative)
    for ends in (slice(0, 2), slice(-2, None)):
        q[ends] = np.maximum(np.polyval(coef, t[ends] - centre), 0.0)
    near = (np.r_[q[:2], nodal[2:4]], np.r_[q[-2:], nodal[-4:-2]])  # four nodes at each end
    magnitudes = [
        _edge_load(0.5 * (total - difference), dtheta * float(np.sum(near[0])) + fit_error),
        _edge_load(0.5 * (total + difference), dtheta * float(np.sum(near[1])) + fit_error),
    ]
    loads = [
        LineLoad(float(wrapped(left)), magnitudes[0]),
        LineLoad(float(wrapped(right)), magnitudes[1]),
    ]
    return (loads[0].theta, loads[1].theta), loads, wrapped(t), q


def _edge(t: FloatArray, f: FloatArray, q: FloatArray, dtheta: float, end: int) -> float:
    """Edge of a zone at its first (``end = 0``) or last (``end = -1``) node.

    The line load falls on the two end nodes in proportion to its position; their excess force
    over the distributed pressure, extrapolated linearly from the next two nodes, locates it.
    The edge lies between the two end nodes (a load beyond them would load the node beyond);
    without an excess (a line load below the resolution of the grid) it is the end node.
    """
    n = t.size
    idx, inner = np.array([0, 1]), np.array([2, 3])
    if end != 0:
        idx, inner = n - 1 - idx, n - 1 - inner
    slope = (q[inner[1]] - q[inner[0]]) / (t[inner[1]] - t[inner[0]])
    smooth = q[inner[0]] + slope * (t[idx] - t[inner[0]])
    excess = f[idx] - smooth * dtheta
    magnitude = float(excess.sum())
    if magnitude <= 0.0:
        return float(t[idx[0]])
    located = float(np.sum(excess * t[idx]) / magnitude)
    return float(np.clip(located, min(t[idx]), max(t[idx])))


def _edge_load(load: float, resolution: float) -> float:
    """An edge load from the balance of its zone, a negative within its resolution set to 0.

    The balance splits the end nodes' forces between the edge load and the distributed
    pressure integrated from the edge; its error is at most the ``resolution``: the distributed
    force on the four nodes at that end (the edge is located to within a node) and the misfit
    of the pressure fit on the interior.  A load negative by more than that is not an error of
    the split.
    """
    if load >= 0.0:
        return float(load)
    if -load > resolution:
        raise ContactSolverError(
            f"an edge load of the discrete solution comes out at {load:.3g}, beyond the "
            f"resolution of the grid ({resolution:.3g}): its nodal forces are not those of a "
            "zone with edge loads and a smooth pressure"
        )
    return 0.0


def bounded_zone(
    theta: FloatArray, force: FloatArray, run: IntArray, dtheta: float
) -> tuple[tuple[float, float], FloatArray, FloatArray]:
    """Zone ends and pressure of one run of contact nodes under a bounded pressure.

    Through a tread layer the pressure is continuous and zero at each edge, where the gap
    ``zeta + c q - g`` changes sign with a nonzero slope: the pressure falls linearly to it.
    Each edge is where the line through the end node's and its neighbour's pressures reaches
    zero, within the interval beyond the end node (second-order accurate); where that line
    does not fall outwards (a zone of one node, a pressure rising to its end) the edge is put
    half an interval beyond the end node.

    Parameters
    ----------
    theta : ndarray
        The grid [rad].
    force : ndarray
        Nodal forces (pressure times the spacing) [-], non-negative.
    run : ndarray of int
        The nodes of the zone, in order (it may wrap round the grid).
    dtheta : float
        Grid spacing [rad].

    Returns
    -------
    zone : (float, float)
        Start and end angles [rad], each in ``(-pi, pi]``.
    pressure_theta, pressure : ndarray
        The pressure ``q`` [-] at the zone's nodes, non-negative.

    Examples
    --------
    A pressure falling linearly to zero half an interval beyond each end node:

    >>> t = np.arange(-3, 4) * 0.1
    >>> (start, end), _, q = bounded_zone(t, 0.1 * (0.35 - np.abs(t)), np.arange(7), 0.1)
    >>> round(start, 12), round(end, 12)
    (-0.35, 0.35)
    """
    t = _unwrap(theta, run)
    q = force[run] / dtheta
    ends = []
    for end, inner, outward in ((0, 1, -1.0), (-1, -2, 1.0)):
        fall = q[inner] - q[end] if run.size > 1 else 0.0
        step = 0.5 if fall <= 0.0 else min(float(q[end] / fall), 1.0)
        ends.append(float(t[end]) + outward * step * dtheta)
    return (float(wrapped(ends[0])), float(wrapped(ends[1]))), wrapped(t), q
