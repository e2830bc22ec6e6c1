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

The forces carry the rounding of the gap amplified by the difference form, about
``eps sum|w_j| h max(g)`` a node inside a zone (``eps`` the machine precision, ``w_j`` the
stencil): a node whose force is negative by less than that stays in contact, and
:func:`pressure_noise` reports that level.

References
----------
.. [1] Judice, J. J. and Pires, F. M., "A block principal pivoting algorithm for large-scale
   strictly monotone linear complementarity problems", Comput. Oper. Res. 21 (1994) 587-596.
.. [2] Lawson, C. L. and Hanson, R. J., "Solving Least Squares Problems", SIAM, 1995 (NNLS).
"""

from __future__ import annotations

import itertools
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import cholesky, solve_triangular
from scipy.optimize import nnls

from ..band.operator import BandOperator
from .face import band_on_contact_set, candidate_compliance
from .grid import runs
from .solution import ContactSolverError

__all__ = [
    "COARSEST",
    "GAP_TOLERANCE",
    "LcpResult",
    "UnsettledError",
    "compliance_column",
    "pivot",
    "pressure_noise",
    "solve_lcp",
    "solve_lcp_nnls",
    "solve_window",
]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]
BoolArray = NDArray[np.bool_]

#: Coarsest grid of the coarse-to-fine solution (solved densely by NNLS).
COARSEST = 256
#: Penetration tolerated, relative to the largest gap (the solves round at about 1e-16).
GAP_TOLERANCE = 1e-13
#: Pivoting steps a level gets before it is solved in a window.
PIVOT_STEPS = 3
#: Nodes on each side of a zone end that are candidates of a window solve.
WINDOW_MARGIN = 3
#: Rounds of window growth before the solver gives up.
WINDOW_ROUNDS = 8
#: Largest window (candidates) solved densely.
MAX_WINDOW = 2048
#: Multiple of the rounding estimate below which a negative force counts as zero.
_NOISE_FACTOR = 8.0
_BLOCK_CHANCES = 3


class LcpResult(NamedTuple):
    """Solution of the discrete LCP at every node."""

    force: FloatArray
    """Nodal forces ``f = h q`` [-], non-negative."""
    gap: FloatArray
    """``w = zeta - g`` [-]: 0 in contact, ``inf`` where the surface is out of reach."""
    deflection: FloatArray
    """The band ``zeta`` [-]."""
    iterations: int
    """Solves on a face over all grids (NNLS: candidate sets tried)."""


def compliance_column(nodes: int, operator: BandOperator) -> FloatArray:
    """First column of the circulant compliance ``C = L_h^{-1}/h`` (deflection per force).

    Parameters
    ----------
    nodes : int
        Grid size ``N``.
    operator : BandOperator
        The band operator.

    Returns
    -------
    ndarray
        ``C[:, 0]`` [-].

    Examples
    --------
    >>> column = compliance_column(64, BandOperator(336.0))
    >>> bool(column[0] == column.max())
    True
    """
    unit = np.zeros(nodes)
    unit[0] = nodes / (2.0 * np.pi)  # a unit force is a pressure 1/h on one node
    return operator.fd_solve(unit)


def pressure_noise(g: FloatArray, operator: BandOperator) -> float:
    """Rounding of a nodal force inside a zone: ``eps sum|w_j| h max(g)`` [-].

    The gap is known to the machine precision; the difference form amplifies that rounding by
    the sum of its weights (about ``16/h^4``).

    Parameters
    ----------
    g : ndarray
        Gap function at the nodes.
    operator : BandOperator
        The band operator.

    Returns
    -------
    float
        The rounding of a nodal force [-].

    Examples
    --------
    >>> noise = pressure_noise(np.full(4096, 0.07), BandOperator(336.0))
    >>> 1e-8 < noise < 1e-6
    True
    """
    h = 2.0 * np.pi / g.size
    reach = max(float(np.max(g)), 0.0)  # the gaps of the nodes that can be in contact
    return float(np.finfo(float).eps * np.sum(np.abs(operator.stencil(h))) * h * reach)


def solve_lcp(g: FloatArray, operator: BandOperator, active: IntArray | None = None) -> LcpResult:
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
            return _finish(g, operator, start)
        except ContactSolverError:
            pass  # a start too far from the answer: from coarse to fine instead
    levels = [g.size]
    while levels[-1] % 2 == 0 and levels[-1] // 2 >= COARSEST:
        levels.append(levels[-1] // 2)
    result = solve_lcp_nnls(g[:: g.size // levels[-1]], operator)
    total = result.iterations
    for coarse, fine in itertools.pairwise(levels[::-1]):
        # the contact set of the coarser solution: loaded nodes and nodes at zero gap (a force
        # that rounds to zero must not open a hole in the start)
        touching = (result.force > 0.0) | (result.gap == 0.0)
        result = _finish(g[:: g.size // fine], operator, _refine(touching, fine // coarse))
        total += result.iterations
    return result._replace(iterations=total)


class UnsettledError(ContactSolverError):
    """Pivoting did not settle; carries its best contact set and the nodes wrong there."""

    def __init__(self, message: str, contact: BoolArray, wrong: BoolArray) -> None:
        super().__init__(message)
        self.contact = contact
        self.wrong = wrong


def _finish(g: FloatArray, operator: BandOperator, start: BoolArray) -> LcpResult:
    """A few pivoting steps from ``start``, then the window solve round the nodes still wrong."""
    try:
        return pivot(g, operator, start, PIVOT_STEPS)
    except UnsettledError as exc:
        try:
            result = solve_window(g, operator, exc.contact, exc.wrong)
        except ContactSolverError:  # the focused window did not settle: every zone end
            result = solve_window(g, operator, start)
        return result._replace(iterations=result.iterations + PIVOT_STEPS)


def _refine(active: BoolArray, ratio: int) -> BoolArray:
    """Fine nodes spanning each run of coarse contact nodes (the fine grid contains the coarse)."""
    fine = np.zeros(active.size * ratio, dtype=bool)
    for run in runs(active):
        span = np.arange(run[0] * ratio, run[0] * ratio + (run.size - 1) * ratio + 1)
        fine[np.mod(span, fine.size)] = True
    return fine


class _Check(NamedTuple):
    """The band on a contact set and the nodes that violate a contact condition there."""

    force: FloatArray
    zeta: FloatArray
    gap: FloatArray
    leave: BoolArray
    enter: BoolArray


def _check(g: FloatArray, operator: BandOperator, in_set: BoolArray) -> _Check:
    """Solve on the face ``in_set`` and flag negative forces and penetrations."""
    nodes = g.size
    h = 2.0 * np.pi / nodes
    finite = np.isfinite(g)
    zeta, q = band_on_contact_set(in_set, g, operator)
    force = np.where(in_set, h * q, 0.0)
    w = np.where(finite, zeta - g, np.inf)
    # the rounding of the forces: the residual off the contact set, and that of the gap data
    residual = h * float(np.max(np.abs(q[~in_set]), initial=0.0))
    noise = _NOISE_FACTOR * max(residual, pressure_noise(g, operator))
    tol_f = max(1e-12 * float(np.max(np.abs(force))), noise)
    leave = in_set & (force < -tol_f)
    enter = ~in_set & finite & (w < -GAP_TOLERANCE * float(np.max(g)))
    return _Check(force, zeta, np.where(in_set, 0.0, w), leave, enter)


def _result(check: _Check, iterations: int) -> LcpResult:
    return LcpResult(np.maximum(check.force, 0.0), check.gap, check.zeta, iterations)


def _empty(g: FloatArray) -> LcpResult | None:
    """The solution when the band cannot reach the surface (``max g <= 0``), else None."""
    if float(np.max(g)) > 0.0:
        return None
    nodes = g.size
    return LcpResult(np.zeros(nodes), np.where(np.isfinite(g), -g, np.inf), np.zeros(nodes), 0)


def pivot(g: FloatArray, operator: BandOperator, start: BoolArray, steps: int) -> LcpResult:
    """Block principal pivoting from the contact set ``start``.

    The infeasible nodes change side together, those with a negative force first (they leave;
    the penetrated ones enter at the next step), while their number keeps falling; after three
    steps without progress one node changes side (Murty's rule).

    Parameters
    ----------
    g : ndarray
        Gap function at the nodes.
    operator : BandOperator
        The band operator.
    start : ndarray of bool
        Starting contact set.
    steps : int
        Face solves allowed.

    Returns
    -------
    LcpResult

    Raises
    ------
    UnsettledError
        If the contact set does not settle in ``steps`` solves (a ContactSolverError that
        carries the best contact set and the nodes wrong there).
    """
    empty = _empty(g)
    if empty is not None:
        return empty
    finite = np.isfinite(g)
    in_set = start & finite
    best, chances = g.size + 1, _BLOCK_CHANCES
    best_set, best_wrong = in_set.copy(), np.zeros_like(in_set)
    for iteration in range(1, steps + 1):
        if not in_set.any():
            in_set = finite & (g >= np.max(g))  # an empty set: start from the first touch
        check = _check(g, operator, in_set)
        wrong = check.leave | check.enter
        count = int(np.count_nonzero(wrong))
        if count == 0:
            return _result(check, iteration)
        if count < best:
            best, chances = count, _BLOCK_CHANCES
            best_set, best_wrong = in_set.copy(), wrong
        elif chances > 0:
            chances -= 1
        else:
            in_set[np.flatnonzero(wrong)[-1]] ^= True
            continue
        # drop the nodes pulling on the band first: a negative force drags the band into the
        # surface elsewhere, and letting those nodes in at the same step overshoots
        if check.leave.any():
            in_set &= ~check.leave
        else:
            in_set |= check.enter
    raise UnsettledError(
        f"active-set iteration did not settle in {steps} steps", best_set, best_wrong
    )


def _near(mask: BoolArray, margin: int) -> BoolArray:
    """Nodes within ``margin`` of a flagged node (periodic)."""
    out = mask.copy()
    for k in range(1, margin + 1):
        out |= np.roll(mask, k) | np.roll(mask, -k)
    return out


def solve_window(
    g: FloatArray, operator: BandOperator, start: BoolArray, focus: BoolArray | None = None
) -> LcpResult:
    """The LCP solved exactly on a window of candidates round the zone ends of ``start``.

    See the module docstring.  Each round costs one factorisation and one ``O(N)`` solve per
    candidate.  With ``focus``, the window starts round those nodes only (the rest of
    ``start`` is taken as it is) and grows where the result violates a contact condition.

    Parameters
    ----------
    g : ndarray
        Gap function at the nodes.
    operator : BandOperator
        The band operator (symmetric: the candidates' compliance is then symmetric).
    start : ndarray of bool
        An approximate contact set.
    focus : ndarray of bool, optional
        Nodes where ``start`` is known to be wrong.

    Returns
    -------
    LcpResult
        ``iterations`` counts the rounds.

    Raises
    ------
    ContactSolverError
        If the window outgrows :data:`MAX_WINDOW` or does not settle in
        :data:`WINDOW_ROUNDS` rounds.
    """
    empty = _empty(g)
    if empty is not None:
        return empty
    nodes = g.size
    h = 2.0 * np.pi / nodes
    finite = np.isfinite(g)
    contact = start & finite
    if not contact.any():
        contact = finite & (g >= np.max(g))
    if focus is None:
        focus = np.zeros(nodes, dtype=bool)
        for run in runs(contact):
            focus[run[0]] = focus[run[-1]] = True
    window = _near(focus, WINDOW_MARGIN) & finite
    for round_ in range(1, WINDOW_ROUNDS + 1):
        candidates = np.flatnonzero(window)
        if candidates.size > MAX_WINDOW:
            break
        held = contact & ~window
        loaded = _window_forces(g, operator, held, candidates, h)
        contact = held.copy()
        contact[candidates[loaded > 0.0]] = True
        if not contact.any():  # nothing loaded in the window: the first touch
            contact = finite & (g >= np.max(g))
        check = _check(g, operator, contact)
        if not (check.leave.any() or check.enter.any()):
            return _result(check, round_)
        contact = (contact & ~check.leave) | check.enter
        window |= _near(check.leave | check.enter, WINDOW_MARGIN) & finite
    raise ContactSolverError(
        f"the window solve did not settle in {WINDOW_ROUNDS} rounds of at most {MAX_WINDOW} "
        "candidates (a start far from the answer, or a grid too fine for the rounding of the gap)"
    )


def _window_forces(
    g: FloatArray, operator: BandOperator, held: BoolArray, candidates: IntArray, h: float
) -> FloatArray:
    """Forces on the candidates solving the small LCP with ``held`` on the surface."""
    nodes = g.size
    if held.any():
        free_band, compliance = candidate_compliance(held, g, operator, candidates)
    else:
        column = compliance_column(nodes, operator)
        free_band = np.zeros(candidates.size)
        compliance = column[(candidates[:, None] - candidates[None, :]) % nodes]
    compliance = 0.5 * (compliance + compliance.T)
    return _nnls_forces(compliance, g[candidates] - free_band)


def _nnls_forces(compliance: FloatArray, gap: FloatArray) -> FloatArray:
    """``argmin 1/2 f'Cf - gap'f, f >= 0`` as NNLS after a Cholesky transform."""
    r = cholesky(compliance)
    rhs = solve_triangular(r, gap, trans="T")
    forces, _ = nnls(r, rhs, maxiter=50 * gap.size)
    return forces


def solve_lcp_nnls(g: FloatArray, operator: BandOperator) -> LcpResult:
    """The same problem by Lawson and Hanson's NNLS on the candidate nodes (robust, dense).

    With ``C_cc = R'R`` (Cholesky), ``min 1/2 f'Cf - g'f, f >= 0`` is the non-negative least
    squares problem ``min |R f - R^{-T} g|``.  Candidates are the nodes where the undeformed band
    comes within ``max(g)`` of the surface; the set grows if the answer penetrates elsewhere.

    Parameters
    ----------
    g : ndarray
        Gap function at the nodes.
    operator : BandOperator
        The band operator (symmetric).

    Returns
    -------
    LcpResult
        ``iterations`` counts the candidate sets tried.
    """
    empty = _empty(g)
    if empty is not None:
        return empty
    nodes = g.size
    h = 2.0 * np.pi / nodes
    column = compliance_column(nodes, operator)
    reach = float(np.max(g))
    finite = np.isfinite(g)
    candidates = np.flatnonzero(finite & (g > -reach))
    for attempt in range(1, 6):
        force = np.zeros(nodes)
        force[candidates] = _nnls_forces(
            column[(candidates[:, None] - candidates[None, :]) % nodes], g[candidates]
        )
        zeta = operator.fd_solve(force / h)
        w = zeta - g
        outside = finite & (w < -GAP_TOLERANCE * reach)
        outside[candidates] = False
        if not outside.any():
            return LcpResult(force, np.where(finite, w, np.inf), zeta, attempt)
        candidates = np.union1d(candidates, np.flatnonzero(outside))
    raise ContactSolverError("NNLS candidate set did not settle")  # pragma: no cover
