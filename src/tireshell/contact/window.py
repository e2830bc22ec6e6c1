"""The LCP solved exactly on a window of candidate nodes round the zone ends.

Where pivoting from a start would wander (a point contact moving across a node, a patch edge
next to another contact), the level is solved in a window: the nodes within a few of the zone
ends (or of the nodes known to be wrong) are the candidates, the rest of each zone is held on
the surface, the candidates' compliance with those nodes held is computed by ``O(N)`` solves
(one per candidate, one factorisation), and the small LCP on the candidates is solved exactly by
NNLS; the window grows where the result violates a contact condition.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..band.operator import BandOperator
from .complementarity import (
    LcpResult,
    check_contact_set,
    dense_forces,
    empty_result,
    first_touch,
    result_of,
)
from .face import candidate_compliance, compliance_block, compliance_column, with_tread
from .grid import runs
from .solution import ContactSolverError

__all__ = ["MAX_WINDOW", "WINDOW_MARGIN", "WINDOW_ROUNDS", "solve_window"]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]
BoolArray = NDArray[np.bool_]

#: Nodes on each side of a zone end that are candidates of a window solve.
WINDOW_MARGIN = 3
#: Rounds of window growth before the solver gives up.
WINDOW_ROUNDS = 8
#: Largest window (candidates) solved densely.
MAX_WINDOW = 2048


def _near(mask: BoolArray, margin: int) -> BoolArray:
    """Nodes within ``margin`` of a flagged node (periodic)."""
    out = mask.copy()
    for k in range(1, margin + 1):
        out |= np.roll(mask, k) | np.roll(mask, -k)
    return out


def solve_window(
    g: FloatArray,
    operator: BandOperator,
    start: BoolArray,
    focus: BoolArray | None = None,
    *,
    tread: float = 0.0,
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
        The band operator (its candidates' compliance is symmetric when it is).
    start : ndarray of bool
        An approximate contact set.
    focus : ndarray of bool, optional
        Nodes where ``start`` is known to be wrong.
    tread : float, optional
        Tread compliance group ``c >= 0`` [-] (:mod:`tireshell.contact.complementarity`);
        default 0.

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
    empty = empty_result(g)
    if empty is not None:
        return empty
    nodes = g.size
    finite = np.isfinite(g)
    contact = start & finite
    if not contact.any():
        contact = first_touch(g)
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
        loaded = _window_forces(g, operator, held, candidates, tread)
        contact = held.copy()
        contact[candidates[loaded > 0.0]] = True
        if not contact.any():  # nothing loaded in the window: the first touch
            contact = first_touch(g)
        check = check_contact_set(g, operator, contact, tread=tread)
        if not (check.leave.any() or check.enter.any()):
            return result_of(check, round_)
        contact = (contact & ~check.leave) | check.enter
        window |= _near(check.leave | check.enter, WINDOW_MARGIN) & finite
    raise ContactSolverError(
        f"the window solve did not settle in {WINDOW_ROUNDS} rounds of at most {MAX_WINDOW} "
        "candidates (a start far from the answer, or a grid too fine for the rounding of the gap)"
    )


def _window_forces(
    g: FloatArray, operator: BandOperator, held: BoolArray, candidates: IntArray, tread: float
) -> FloatArray:
    """Forces on the candidates solving the small LCP with ``held`` on the surface."""
    nodes = g.size
    if held.any():
        free_band, compliance = candidate_compliance(held, g, operator, candidates, tread=tread)
    else:
        column = compliance_column(nodes, operator)
        free_band = np.zeros(candidates.size)
        compliance = compliance_block(column, candidates)
    if operator.is_symmetric:  # symmetric but for rounding: make it exactly so for NNLS
        compliance = 0.5 * (compliance + compliance.T)
    compliance = with_tread(compliance, tread, 2.0 * np.pi / nodes)
    return dense_forces(compliance, g[candidates] - free_band, operator.is_symmetric)
