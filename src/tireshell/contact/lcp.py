"""The discretised contact problem as a linear complementarity problem, and its solution.

On ``N`` equal intervals ``h = 2 pi/N`` the band operator becomes its difference form ``L_h``.
With ``g`` the gap at the nodes the contact conditions are

    zeta >= g,   q = L_h zeta >= 0,   q (zeta - g) = 0,

or, with the nodal forces ``f = h q`` and the compliance ``C = L_h^{-1}/h`` (applied by FFT),
the LCP ``w = C f - g >= 0``, ``f >= 0``, ``f . w = 0``: the convex QP
``min 1/2 f'Cf - g'f, f >= 0``.

:func:`solve_lcp` halves the grid down to :data:`COARSEST` nodes or fewer (each coarser grid
holds every second node of the finer), solves the coarsest densely by NNLS and each finer one
from the contact nodes of the coarser, which puts every start within a node or two of its
answer.  A level is finished by block principal pivoting (Judice and Pires; each step one
``O(N)`` solve on a face, :mod:`tireshell.contact.face`), which from such a start settles in one
or two steps.  Where a start sits badly (a point contact moving across a node, a patch edge
next to another contact), pivoting can wander; after a few steps the level is solved instead
in a window: the nodes within a few of every zone end are the candidates, the rest of each
zone is held on the surface, the candidates' compliance with those nodes held is computed by
``O(N)`` solves (one per candidate, one factorisation), and the small LCP on the candidates is
solved exactly by NNLS; the window grows where the result violates a contact condition.

Through a tread layer of compliance ``c`` every level solves the LCP with ``zeta + c q`` in
place of ``zeta`` (:mod:`tireshell.contact.complementarity`).

The problem, its solution record and the dense NNLS solution are in
:mod:`tireshell.contact.complementarity`, the pivoting in :mod:`tireshell.contact.pivoting`, the
window solve in :mod:`tireshell.contact.window`.

References
----------
.. [1] Judice, J. J. and Pires, F. M., "A block principal pivoting algorithm for large-scale
   strictly monotone linear complementarity problems", Comput. Oper. Res. 21 (1994) 587-596.
.. [2] Lawson, C. L. and Hanson, R. J., "Solving Least Squares Problems", SIAM, 1995 (NNLS).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from ..band.operator import BandOperator
from .complementarity import LcpResult, solve_lcp_nnls
from .grid import COARSEST, runs
from .pivoting import UnsettledError, pivot
from .solution import ContactSolverError
from .window import solve_window

__all__ = ["PIVOT_STEPS", "solve_lcp"]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]
BoolArray = NDArray[np.bool_]

#: Pivoting steps a level gets before it is solved in a window.
PIVOT_STEPS = 3


def solve_lcp(
    g: FloatArray,
    operator: BandOperator,
    active: IntArray | None = None,
    *,
    progress: Callable[[float], None] | None = None,
    tread: float = 0.0,
) -> LcpResult:
    """Nodal forces ``f`` and gaps ``w = zeta - g`` of the LCP, in ``O(N)``.

    Coarse to fine (see the module docstring); with a starting set ``active`` the grid itself
    is finished from there instead, and coarse to fine if that does not settle.

    Parameters
    ----------
    g : ndarray
        Gap function at the nodes (``-inf`` where the surface is out of reach).
    operator : BandOperator
        The band operator (symmetric).
    active : ndarray of int, optional
        Starting contact set.
    progress : callable, optional
        Called after each grid of the cascade with the fraction of the work done (the nodes
        of the grids solved so far over those of all grids).
    tread : float, optional
        Tread compliance group ``c >= 0`` [-]; default 0, the bare band.

    Returns
    -------
    LcpResult

    Raises
    ------
    ContactSolverError
        If no contact set satisfies the contact conditions to the rounding of the grid.

    Examples
    --------
    >>> from tireshell.contact.grid import grid
    >>> from tireshell.contact.surfaces import FlatRoad
    >>> g = FlatRoad().gap_values(0.35, 0.025, grid(4096))
    >>> result = solve_lcp(g, BandOperator(336.0))
    >>> bool(result.force.min() >= 0.0 and result.gap[np.isfinite(g)].min() >= 0.0)
    True
    """
    if active is not None:
        start = np.zeros(g.size, dtype=bool)
        start[active] = True
        try:
            return _finish(g, operator, start, tread)
        except ContactSolverError:
            pass  # a start too far from the answer: from coarse to fine instead
    levels = [g.size]
    while levels[-1] % 2 == 0 and levels[-1] // 2 >= COARSEST:
        levels.append(levels[-1] // 2)
    result = solve_lcp_nnls(g[:: g.size // levels[-1]], operator, tread=tread)
    total = result.iterations
    work, done = float(sum(levels)), float(levels[-1])
    if progress is not None:
        progress(done / work)
    for coarse, fine in itertools.pairwise(levels[::-1]):
        # the contact set of the coarser solution: loaded nodes and nodes at zero gap (a force
        # that rounds to zero must not open a hole in the start)
        touching = (result.force > 0.0) | (result.gap == 0.0)
        previous = result._replace(coarser=None)
        result = _finish(g[:: g.size // fine], operator, _refine(touching, fine // coarse), tread)
        result = result._replace(coarser=previous)
        total += result.iterations
        done += fine
        if progress is not None:
            progress(done / work)
    return result._replace(iterations=total)


def _finish(g: FloatArray, operator: BandOperator, start: BoolArray, tread: float) -> LcpResult:
    """A few pivoting steps from ``start``, then the window solve round the nodes still wrong."""
    try:
        return pivot(g, operator, start, PIVOT_STEPS, tread=tread)
    except UnsettledError as exc:
        try:
            result = solve_window(g, operator, exc.contact, exc.wrong, tread=tread)
        except ContactSolverError:  # the focused window did not settle: every zone end
            result = solve_window(g, operator, start, tread=tread)
        return result._replace(iterations=result.iterations + PIVOT_STEPS)


def _refine(active: BoolArray, ratio: int) -> BoolArray:
    """Fine nodes spanning each run of coarse contact nodes (the fine grid contains the coarse)."""
    fine = np.zeros(active.size * ratio, dtype=bool)
    for run in runs(active):
        span = np.arange(run[0] * ratio, run[0] * ratio + (run.size - 1) * ratio + 1)
        fine[np.mod(span, fine.size)] = True
    return fine
