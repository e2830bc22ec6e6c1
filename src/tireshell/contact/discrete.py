"""Discretised solution of the contact problem (12) for any surface: ``method="discrete"``.

The ring is sampled on ``N`` equal intervals and the band operator replaced by its difference
form; the contact conditions are then a linear complementarity problem
(:mod:`tireshell.contact.lcp`).  A coarse-to-fine sequence of grids gives each level a starting
contact set within a node or two of its answer, so that the whole solve costs ``O(N)``.  The
zones, edge line loads and distributed pressure are read off the nodal forces
(:mod:`tireshell.contact.zones`); through a tread layer (``c > 0``) the pressure is bounded,
without line loads.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eq. (12).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from .complementarity import LcpResult, pressure_noise
from .grid import grid, runs, wrapped
from .lcp import solve_lcp
from .limits import nodes_for
from .problem import ContactProblem
from .solution import ContactSolution, ContactSolverError, LineLoad, resultants
from .zones import bounded_zone, zone

__all__ = ["solve_discrete", "solve_nested"]

FloatArray = NDArray[np.float64]

#: Gap, relative to the largest gap, within which a node counts as touching for the zones.
ZONE_GAP_TOLERANCE = 1e-12
#: Largest rms difference of the distributed pressure from that on half as many nodes,
#: relative to its peak, that is accepted.
PRESSURE_AGREEMENT = 0.01
_SAMPLED = 12  # nodes a zone needs for its pressure to be compared
#: Grids of at most this many nodes are not checked against the coarser one.
CHECKED_FROM = 4096


def solve_nested(
    problem: ContactProblem, nodes: int, progress: Callable[[float], None] | None = None
) -> tuple[LcpResult, FloatArray]:
    """Solve on ``nodes`` points from coarse to fine (:func:`tireshell.contact.lcp.solve_lcp`).

    Parameters
    ----------
    problem : ContactProblem
        The problem.
    nodes : int
        Grid size, ``m 2^k`` with ``k >= 1`` and ``m <= 128``.
    progress : callable, optional
        Called with the fraction of the work done after each grid of the cascade.

    Returns
    -------
    result : LcpResult
        The solution; ``iterations`` counts the steps over all grids.
    g : ndarray
        The gap function on the grid.
    """
    g = problem.gap(grid(nodes))
    return solve_lcp(g, problem.operator, progress=progress, tread=problem.tread_compliance), g


def solve_discrete(
    problem: ContactProblem, nodes: int, progress: Callable[[float], None] | None = None
) -> ContactSolution:
    """Discretised solution on ``nodes`` points (any surface).

    Parameters
    ----------
    problem : ContactProblem
        The problem.
    nodes : int
        Grid size (checked by :func:`tireshell.contact.grid.check_nodes`).
    progress : callable, optional
        Called with the fraction of the work done after each grid of the cascade.

    Returns
    -------
    ContactSolution
        With ``method="discrete"``; pressures negative by less than their rounding
        (``pressure_noise``) are set to zero.

    Raises
    ------
    ContactSolverError
        If the contact set does not settle, or the distributed pressure is decided by rounding.
    """
    result, g = solve_nested(problem, nodes, progress)
    theta = grid(nodes)
    tread = problem.tread_compliance
    found = _zones(result, g, theta, tread)
    zones, line_loads, q_theta, q_vals = found
    noise = pressure_noise(g, problem.operator, tread=tread) / (2.0 * np.pi / nodes)
    agreement = 0.0
    # through a tread layer the pressure is also (g - zeta)/c, whose rounding grows like 1/c
    # rather than N^4 (pressure_noise): there is no rounding for the coarser grid to expose
    if result.coarser is not None and nodes > CHECKED_FROM and tread == 0.0:
        agreement = _check_against_coarser(result, g, found, problem.K, tread)
    finite = np.isfinite(result.gap)
    return ContactSolution.build(
        problem,
        "discrete",
        theta=theta,
        # against the band at rest: the load's deflection plus the centrifugal growth
        zeta=result.deflection + problem.operator.centrifugal_growth(),
        zones=zones,
        line_loads=line_loads,
        pressure_theta=np.concatenate(q_theta) if q_theta else np.zeros(0),
        pressure=_rounded_to_zero(q_vals, noise),
        loads=resultants(theta, result.force),
        nodes=nodes,
        diagnostics={
            "iterations": float(result.iterations),
            "min_gap": float(np.min(result.gap[finite])) if finite.any() else 0.0,
            "pressure_noise": noise,
            "pressure_difference_to_coarser": agreement,
        },
    )


def _rounded_to_zero(q_vals: list[FloatArray], noise: float) -> FloatArray:
    """The zones' pressures in one array, those negative by less than the rounding set to 0."""
    if not q_vals:
        return np.zeros(0)
    q = np.concatenate(q_vals)
    return np.where((q < 0.0) & (q >= -_NOISE_LEVELS * noise), 0.0, q)


#: Rounding levels (:func:`pressure_noise` per spacing) of a pressure read as zero.
_NOISE_LEVELS = 4.0

_Zones = tuple[list[tuple[float, float]], list[LineLoad], list[FloatArray], list[FloatArray]]


def _zones(result: LcpResult, g: FloatArray, theta: FloatArray, tread: float) -> _Zones:
    """Zones, line loads and distributed pressure read off the nodal forces (through a tread
    layer, ``tread > 0``, a bounded pressure without line loads)."""
    force, w = result.force, result.gap
    dtheta = 2.0 * np.pi / theta.size
    zones, line_loads, q_theta, q_vals = [], [], [], []
    # a zone is where the band touches the surface: loaded nodes, and nodes at zero gap whose
    # force rounded to zero (the contact set of the stiffness solve has a gap of exactly zero)
    reach = float(np.max(g))
    touching = ((force > 0.0) | (np.abs(w) <= ZONE_GAP_TOLERANCE * reach)) & (reach > 0.0)
    for run in runs(touching):
        if tread > 0.0:
            span, pt, pv = bounded_zone(theta, force, run, dtheta)
            loads: list[LineLoad] = []
        else:
            span, loads, pt, pv = zone(theta, force, run, dtheta)
        zones.append(span)
        line_loads.extend(loads)
        q_theta.append(pt)
        q_vals.append(pv)
    return zones, line_loads, q_theta, q_vals


def _check_against_coarser(
    result: LcpResult, g: FloatArray, fine: _Zones, K: float, tread: float
) -> float:
    """Refuse a fine solution whose distributed pressure the rounding of the gap decides.

    Inside a zone the pressure is the fourth difference of the gap, whose rounding grows like
    ``N^4``.  The pressure on half as many nodes (16 times less rounding) is the reference: on
    each zone of both grids, the rms difference may not exceed :data:`PRESSURE_AGREEMENT` of
    the reference's peak (on grids this fine the discretisation error between the two is far
    smaller).  Returns that relative difference (0 without distributed pressure).
    """
    coarse = result.coarser
    assert coarse is not None
    nodes = g.size
    reference = _zones(coarse, g[:: nodes // coarse.force.size], grid(coarse.force.size), tread)
    peak = max((float(np.max(v)) for v in reference[3] if v.size), default=0.0)
    if peak <= 0.0:  # point contacts only: nothing distributed to compare
        return 0.0
    difference = 0.0
    for theta, q in zip(fine[2], fine[3], strict=True):
        for ref_theta, ref_q in zip(reference[2], reference[3], strict=True):
            difference = max(difference, _rms_difference(theta, q, ref_theta, ref_q) / peak)
    if difference > PRESSURE_AGREEMENT:
        safe = coarse.force.size
        while safe > CHECKED_FROM and difference * (safe / nodes) ** 4 > 0.5 * PRESSURE_AGREEMENT:
            safe //= 2
        advice = f"use {safe} nodes or fewer"
        if safe < nodes_for(K):  # and a coarser grid misses the boundary layer of K
            advice = f"no grid serves K = {K:g} here (a coarser one misses its boundary layer)"
        raise ContactSolverError(
            f"on {nodes} nodes the distributed pressure differs from that on "
            f"{coarse.force.size} nodes by {difference:.1e} of its peak (rms): the rounding of "
            f"the gap, amplified by the fourth difference, decides it; {advice}"
        )
    return difference


def _rms_difference(
    theta: FloatArray, q: FloatArray, ref_theta: FloatArray, ref_q: FloatArray
) -> float:
    """Rms of ``q`` against ``ref_q`` interpolated, where the two zones overlap (0 if not)."""
    if theta.size < _SAMPLED or ref_theta.size < _SAMPLED:
        return 0.0
    centre = float(np.angle(np.mean(np.exp(1j * theta))))
    t = wrapped(theta - centre)
    rt = wrapped(ref_theta - centre)
    order = np.argsort(rt)
    rt, rq = rt[order], ref_q[order]
    inside = (t > rt[3]) & (t < rt[-4])  # clear of the edges, where the line loads sit
    if np.count_nonzero(inside) < _SAMPLED // 2:
        return 0.0
    return float(np.sqrt(np.mean((q[inside] - np.interp(t[inside], rt, rq)) ** 2)))
