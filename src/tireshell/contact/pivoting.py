"""Block principal pivoting on the contact set, one ``O(N)`` face solve a step.

References
----------
.. [1] Judice, J. J. and Pires, F. M., "A block principal pivoting algorithm for large-scale
   strictly monotone linear complementarity problems", Comput. Oper. Res. 21 (1994) 587-596.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..band.operator import BandOperator
from .complementarity import LcpResult, check_contact_set, empty_result, first_touch, result_of
from .solution import ContactSolverError

__all__ = ["UnsettledError", "pivot"]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]
BoolArray = NDArray[np.bool_]


class UnsettledError(ContactSolverError):
    """Pivoting did not settle; carries its best contact set and the nodes wrong there."""

    def __init__(self, message: str, contact: BoolArray, wrong: BoolArray) -> None:
        super().__init__(message)
        self.contact = contact
        self.wrong = wrong


def pivot(
    g: FloatArray, operator: BandOperator, start: BoolArray, steps: int, *, tread: float = 0.0
) -> LcpResult:
    """Block principal pivoting from the contact set ``start``.

    The infeasible nodes change side together, those with a negative force first (they leave;
    the penetrated ones enter at the next step).  Only a few steps are taken from a good start
    (the coarser grid's answer); a start that does not settle in them is handed on, with the
    contact set that had the fewest wrong nodes, to the windowed solve
    (:mod:`tireshell.contact.window`), so no anti-cycling rule is needed here.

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
    tread : float, optional
        Tread compliance group ``c >= 0`` [-] (:mod:`tireshell.contact.complementarity`);
        default 0.

    Returns
    -------
    LcpResult

    Raises
    ------
    UnsettledError
        If the contact set does not settle in ``steps`` solves (a ContactSolverError that
        carries the best contact set and the nodes wrong there).
    """
    empty = empty_result(g)
    if empty is not None:
        return empty
    finite = np.isfinite(g)
    in_set = start & finite
    best = g.size + 1
    best_set, best_wrong = in_set.copy(), np.zeros_like(in_set)
    for iteration in range(1, steps + 1):
        if not in_set.any():
            in_set = first_touch(g)  # an empty set: start from the first touch
        check = check_contact_set(g, operator, in_set, tread=tread)
        wrong = check.leave | check.enter
        count = int(np.count_nonzero(wrong))
        if count == 0:
            return result_of(check, iteration)
        if count < best:
            best, best_set, best_wrong = count, in_set.copy(), wrong
        # drop the nodes pulling on the band first: a negative force drags the band into the
        # surface elsewhere, and letting those nodes in at the same step overshoots
        if check.leave.any():
            in_set &= ~check.leave
        else:
            in_set |= check.enter
    raise UnsettledError(
        f"active-set iteration did not settle in {steps} steps", best_set, best_wrong
    )
