"""Discretised solution of the contact problem (12) for any surface.

The ring is sampled on ``N`` equal intervals ``h = 2 pi/N``; ``L`` is replaced by second-order
central differences, whose circulant matrix is diagonal in Fourier modes
(:func:`tireshell.ring.fd_symbol`), so the compliance ``zeta = C f`` under nodal forces ``f``
(pressure times ``h``) costs one FFT pair.  The contact conditions form the linear complementarity
problem

    w = C f - g >= 0,   f >= 0,   f . w = 0,

(equivalently the convex QP ``min 1/2 f'Cf - g'f, f >= 0``), solved by block principal
pivoting (Judice and Pires), a safeguarded form of the primal-dual active-set method: the
forces on the contact set solve ``C_AA f_A = g_A``, nodes with negative force leave it and
penetrated nodes join it, until nothing changes.  A coarse-to-fine sequence of
grids gives each level a starting set within a node of its answer.  A concentrated load falls
on the two nodes around it, in proportion to its position, which locates each zone edge to
second order; the edge loads then follow from the balance of the zone (its nodal forces against
the distributed pressure fitted on the interior nodes and integrated between the edges), also to
about second order.

References
----------
.. [1] Hintermüller, M., Ito, K. and Kunisch, K., SIAM J. Optim. 13 (2003) 865-888.
"""

from __future__ import annotations

import itertools

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import LinAlgError, cho_factor, cho_solve

from .contact import (
    ContactSolution,
    ContactSolverError,
    LineLoad,
    apply_compliance,
    classify,
    grid,
    loads,
    road_zones,
    runs,
)
from .ring import fd_symbol
from .surfaces import Surface

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]

COARSEST = 256
MAX_ITERATIONS = 100
#: Penetration tolerated, relative to the largest gap (the FFT rounds at about 1e-16).
GAP_TOLERANCE = 1e-14
#: Gap, relative to the largest gap, within which a node counts as touching for the zones.
ZONE_GAP_TOLERANCE = 1e-12
#: A zone of at most this many nodes is a point contact (one line load) at this resolution.
POINT_NODES = 5


def compliance_column(nodes: int, K: float) -> FloatArray:
    """First column of the circulant compliance matrix ``C`` (deflection per nodal force)."""
    unit = np.zeros(nodes)
    unit[0] = 1.0
    return apply_compliance(unit, fd_symbol(nodes, K))


def solve_lcp(
    g: FloatArray, K: float, active: IntArray | None = None
) -> tuple[FloatArray, FloatArray, int]:
    """Nodal forces ``f`` and gaps ``w`` of the complementarity problem, by active sets.

    Block principal pivoting (Judice and Pires): the infeasible nodes change side together,
    those with a negative force first (they leave; the penetrated ones enter at the next step),
    while the number of infeasible nodes keeps falling; after ``3`` steps without progress a
    single node changes side (Murty's rule), which terminates for any positive definite ``C``.

    Parameters
    ----------
    g : ndarray
        Gap function at the nodes (``-inf`` where the surface is out of reach).
    K : float
        Foundation ratio.
    active : ndarray of int, optional
        Starting contact set (default: the nodes where the undeformed band penetrates).

    Returns
    -------
    force, gap, iterations
    """
    nodes = g.size
    symbol = fd_symbol(nodes, K)
    column = compliance_column(nodes, K)
    reach = float(np.max(g))
    if reach <= 0.0:
        return np.zeros(nodes), np.where(np.isfinite(g), -g, np.inf), 0
    finite = np.isfinite(g)
    in_set = np.zeros(nodes, dtype=bool)
    in_set[g > 0.0 if active is None else active] = True
    best, chances = nodes + 1, _BLOCK_CHANCES
    for iteration in range(1, MAX_ITERATIONS + 1):
        force = _forces_on(np.flatnonzero(in_set), g, column)
        w = apply_compliance(force, symbol) - g
        tol_f = 1e-12 * max(float(np.max(np.abs(force))), 1e-300)
        leave = in_set & (force < -tol_f)
        enter = ~in_set & finite & (w < -GAP_TOLERANCE * reach)
        wrong = leave | enter
        count = int(np.count_nonzero(wrong))
        if count == 0:
            return force, w, iteration
        if count < best:
            best, chances = count, _BLOCK_CHANCES
        elif chances > 0:
            chances -= 1
        else:
            in_set[np.flatnonzero(wrong)[-1]] ^= True
            continue
        # drop the nodes pulling on the band first: a negative force drags the band into the
        # surface elsewhere, and letting those nodes in at the same step overshoots
        if leave.any():
            in_set &= ~leave
        else:
            in_set |= enter
    raise ContactSolverError(f"active-set iteration did not settle in {MAX_ITERATIONS} steps")


_BLOCK_CHANCES = 3


def _forces_on(active: IntArray, g: FloatArray, column: FloatArray) -> FloatArray:
    nodes = g.size
    force = np.zeros(nodes)
    if active.size == 0:
        return force
    block = column[(active[:, None] - active[None, :]) % nodes]
    try:
        force[active] = cho_solve(cho_factor(block), g[active])
    except LinAlgError as exc:  # pragma: no cover - C is positive definite
        raise ContactSolverError("compliance block is not positive definite") from exc
    return force


def solve_lcp_nnls(g: FloatArray, K: float) -> tuple[FloatArray, FloatArray, int]:
    """The same problem by Lawson and Hanson's NNLS on the candidate nodes (robust, dense).

    With ``C_cc = R'R`` (Cholesky), ``min 1/2 f'Cf - g'f, f >= 0`` is the non-negative least
    squares problem ``min |R f - R^{-T} g|``.  Candidates are the nodes where the undeformed band
    comes within ``max(g)`` of the surface; the set grows if the answer penetrates elsewhere.
    """
    from scipy.linalg import cholesky, solve_triangular
    from scipy.optimize import nnls

    nodes = g.size
    symbol = fd_symbol(nodes, K)
    column = compliance_column(nodes, K)
    reach = float(np.max(g))
    finite = np.isfinite(g)
    if reach <= 0.0:
        return np.zeros(nodes), np.where(finite, -g, np.inf), 0
    candidates = np.flatnonzero(finite & (g > -reach))
    for attempt in range(1, 6):
        r = cholesky(column[(candidates[:, None] - candidates[None, :]) % nodes])
        rhs = solve_triangular(r, g[candidates], trans="T")
        forces, _ = nnls(r, rhs, maxiter=50 * candidates.size)
        force = np.zeros(nodes)
        force[candidates] = forces
        w = apply_compliance(force, symbol) - g
        outside = finite & (w < -GAP_TOLERANCE * reach)
        outside[candidates] = False
        if not outside.any():
            return force, w, attempt
        candidates = np.union1d(candidates, np.flatnonzero(outside))
    raise ContactSolverError("NNLS candidate set did not settle")  # pragma: no cover


def _refine(active: NDArray[np.bool_], ratio: int) -> IntArray:
    """Fine nodes spanning each run of coarse contact nodes (the fine grid contains the coarse)."""
    spans = [
        np.arange(run[0] * ratio, run[0] * ratio + (run.size - 1) * ratio + 1)
        for run in runs(active)
    ]
    return np.mod(np.concatenate(spans), active.size * ratio) if spans else np.zeros(0, np.intp)


def solve_nested(
    surface: Surface, a: float, h: float, K: float, nodes: int
) -> tuple[FloatArray, FloatArray, FloatArray, int]:
    """Solve on ``nodes`` points, starting each grid from the next coarser one.

    The coarsest grid (256 nodes at most, as :func:`tireshell.contact.solve_contact` admits
    only sizes ``m 2^k`` with ``m <= 256``) is solved by NNLS; each finer grid (twice as many
    nodes, containing the coarser ones) starts from the coarse contact nodes and is finished by
    block pivoting, with NNLS as the fallback should pivoting not settle.
    """
    levels = [nodes]
    while levels[-1] // 2 >= COARSEST and levels[-1] % 2 == 0:
        levels.append(levels[-1] // 2)
    levels.reverse()
    g = surface._gap(grid(levels[0]), a, h)
    force, w, total = solve_lcp_nnls(g, K)
    for coarse, fine in itertools.pairwise(levels):
        g = surface._gap(grid(fine), a, h)
        start = _refine(force > 0.0, fine // coarse)
        try:
            force, w, iterations = solve_lcp(g, K, start)
        except ContactSolverError:
            force, w, iterations = solve_lcp_nnls(g, K)
        total += iterations
    return force, w, g, total


def solve_discrete(surface: Surface, a: float, h: float, K: float, nodes: int) -> ContactSolution:
    """Discretised solution on ``nodes`` points (any surface)."""
    force, w, _, iterations = solve_nested(surface, a, h, K, nodes)
    theta = grid(nodes)
    dtheta = 2.0 * np.pi / nodes
    zeta = apply_compliance(force, fd_symbol(nodes, K))
    zones, flags, line_loads, q_theta, q_vals = [], [], [], [], []
    # a zone is where the band touches: loaded nodes, and nodes between them at zero gap whose
    # force rounding left at zero (on fine grids the compliance block is badly conditioned)
    g = surface._gap(theta, a, h)
    reach = float(np.max(g)) if np.isfinite(g).any() else 0.0
    touching = (force > 0.0) | (np.isfinite(w) & (np.abs(w) <= ZONE_GAP_TOLERANCE * reach))
    for run in runs(touching & (reach > 0.0)):
        zone, is_point, zone_loads, pt, pv = _zone(theta, force, run, dtheta)
        zones.append(zone)
        flags.append(is_point)
        line_loads.extend(zone_loads)
        q_theta.append(pt)
        q_vals.append(pv)
    fv, fh = loads(theta, force)
    order = sorted(range(len(zones)), key=lambda i: zones[i][0])
    zones = [zones[i] for i in order]
    flags = [flags[i] for i in order]
    return ContactSolution(
        method="discrete",
        regime=classify(zones, flags),
        zones=zones,
        zones_road=road_zones(surface, zones, a, h),
        line_loads=sorted(line_loads, key=lambda p: p.theta),
        pressure_theta=np.concatenate(q_theta) if q_theta else np.zeros(0),
        pressure=np.concatenate(q_vals) if q_vals else np.zeros(0),
        theta=theta,
        zeta=zeta,
        load_parameter=fv,
        horizontal_load_parameter=fh,
        radius=a,
        deflection=h,
        K=K,
        nodes=nodes,
        diagnostics={"iterations": float(iterations), "min_gap": float(np.min(w[np.isfinite(w)]))},
    )


def _unwrap(theta: FloatArray, run: IntArray) -> FloatArray:
    t = theta[run]
    return np.concatenate(([t[0]], t[0] + np.cumsum(np.mod(np.diff(t), 2.0 * np.pi))))


def _zone(
    theta: FloatArray, force: FloatArray, run: IntArray, dtheta: float
) -> tuple[tuple[float, float], bool, list[LineLoad], FloatArray, FloatArray]:
    """Zone ends, line loads and distributed pressure of one run of loaded nodes."""
    t = _unwrap(theta, run)
    f = force[run]
    if run.size <= POINT_NODES:  # too few nodes to tell a distributed part: one line load
        centre = float(np.angle(np.exp(1j * np.sum(f * t) / np.sum(f))))
        return (centre, centre), True, [LineLoad(centre, float(f.sum()))], np.zeros(0), np.zeros(0)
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
    # The edge positions from the split of the end nodes' excess force are second-order
    # accurate, the excess itself only first-order.  The loads follow instead from the balance
    # of the zone: its nodal forces (resultant along and across the zone's mid-direction)
    # equal the distributed pressure, fitted on the interior nodes and integrated between the
    # edges, plus the two edge loads.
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
        LineLoad(float(np.angle(np.exp(1j * left))), 0.5 * (total - difference)),
        LineLoad(float(np.angle(np.exp(1j * right))), 0.5 * (total + difference)),
    ]
    return (loads[0].theta, loads[1].theta), False, loads, np.angle(np.exp(1j * t)), q


_GAUSS = np.polynomial.legendre.leggauss(32)
