"""Discretised solution of the contact problem (12) for any surface: ``method="discrete"``.

The ring is sampled on ``N`` equal intervals and the band operator replaced by its difference
form; the contact conditions are then a linear complementarity problem
(:mod:`tireshell.contact.lcp`).  A coarse-to-fine sequence of grids gives each level a starting
contact set within a node or two of its answer, so that the whole solve costs ``O(N)``.  The
zones, edge line loads and distributed pressure are read off the nodal forces
(:mod:`tireshell.contact.zones`).

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eq. (12).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from .grid import grid, runs
from .lcp import LcpResult, pressure_noise, solve_lcp
from .solution import ContactProblem, ContactSolution, ContactSolverError, resultants
from .zones import zone

__all__ = ["solve_discrete", "solve_nested"]

FloatArray = NDArray[np.float64]

#: Gap, relative to the largest gap, within which a node counts as touching for the zones.
ZONE_GAP_TOLERANCE = 1e-12
#: Largest rounding of the pressure, relative to the distributed pressure, that is accepted.
NOISE_LIMIT = 0.5


def solve_nested(problem: ContactProblem, nodes: int) -> tuple[LcpResult, FloatArray]:
    """Solve on ``nodes`` points from coarse to fine (:func:`tireshell.contact.lcp.solve_lcp`).

    Parameters
    ----------
    problem : ContactProblem
        The problem.
    nodes : int
        Grid size, ``m 2^k`` with ``m <= 256``.

    Returns
    -------
    result : LcpResult
        The solution; ``iterations`` counts the steps over all grids.
    g : ndarray
        The gap function on the grid.
    """
    g = problem.gap(grid(nodes))
    return solve_lcp(g, problem.operator), g


def solve_discrete(problem: ContactProblem, nodes: int) -> ContactSolution:
    """Discretised solution on ``nodes`` points (any surface).

    Parameters
    ----------
    problem : ContactProblem
        The problem.
    nodes : int
        Grid size (checked by :func:`tireshell.contact.grid.check_nodes`).

    Returns
    -------
    ContactSolution
        With ``method="discrete"``.
    """
    result, g = solve_nested(problem, nodes)
    force, w = result.force, result.gap
    theta = grid(nodes)
    dtheta = 2.0 * np.pi / nodes
    zones, line_loads, q_theta, q_vals = [], [], [], []
    # a zone is where the band touches the surface: loaded nodes, and nodes at zero gap whose
    # force rounded to zero (the contact set of the stiffness solve has a gap of exactly zero)
    reach = float(np.max(g))
    touching = ((force > 0.0) | (np.abs(w) <= ZONE_GAP_TOLERANCE * reach)) & (reach > 0.0)
    for run in runs(touching):
        span, loads, pt, pv = zone(theta, force, run, dtheta)
        zones.append(span)
        line_loads.extend(loads)
        q_theta.append(pt)
        q_vals.append(pv)
    finite = np.isfinite(w)
    noise = pressure_noise(g, problem.operator) / dtheta
    peak = max((float(np.max(v)) for v in q_vals if v.size), default=0.0)
    if peak > 0.0 and noise > NOISE_LIMIT * peak:
        # inside a zone the pressure is the fourth difference of the gap: its rounding, which
        # grows like N^4, would decide the contact set rather than the physics
        safe = nodes * (NOISE_LIMIT * peak / noise) ** 0.25
        coarser = max(n for n in (2**k for k in range(6, 17)) if n <= max(safe, 64))
        raise ContactSolverError(
            f"on {nodes} nodes the rounding of the gap (about {noise:.3g} in the pressure) "
            f"exceeds {NOISE_LIMIT:g} of the distributed pressure ({peak:.3g}): "
            f"use {coarser} nodes or fewer"
        )
    return ContactSolution.build(
        problem,
        "discrete",
        theta=theta,
        zeta=result.deflection,
        zones=zones,
        line_loads=line_loads,
        pressure_theta=np.concatenate(q_theta) if q_theta else np.zeros(0),
        pressure=np.concatenate(q_vals) if q_vals else np.zeros(0),
        loads=resultants(theta, force),
        nodes=nodes,
        diagnostics={
            "iterations": float(result.iterations),
            "min_gap": float(np.min(w[finite])) if finite.any() else 0.0,
            "pressure_noise": noise,
        },
    )
