"""Lemke's complementary pivoting for a dense linear complementarity problem.

Find ``z`` with ``w = M z + q >= 0``, ``z >= 0`` and ``z . w = 0``.  For a symmetric positive
definite ``M`` (the band at rest) this is a convex QP and NNLS solves it
(:func:`~tireshell.contact.complementarity.nnls_forces`); the compliance of the rolling band is
positive definite but not symmetric (its symbol has the odd part of the damping), and there
Lemke's method is the classical finite algorithm: for a P-matrix (every principal minor
positive, which a positive definite ``M`` is) it ends at the unique solution [1]_.

The scheme of [1]_, with the covering vector ``e = 1``: start from ``w = q + e z0`` with the
artificial ``z0`` just large enough, then pivot complementarily, each entering variable the
complement of the one that left, until ``z0`` leaves the basis.  Ties of the ratio test (a
symmetric problem has them at every step) are broken lexicographically, which excludes
cycling [2]_.  Each pivot costs ``O(n^2)`` on the dense tableau, the method ``O(n^2)`` per
contact node found: it is the general-purpose, dense solver of the problem, used on the small
candidate sets of :mod:`tireshell.contact.lcp` and as the reference the benchmarks measure
the ``O(N)`` solver against.

References
----------
.. [1] Lemke, C. E., "Bimatrix equilibrium points and mathematical programming",
   Management Science 11 (1965) 681-689.
.. [2] Cottle, R. W., Pang, J.-S. and Stone, R. E., "The Linear Complementarity Problem",
   Academic Press, 1992, Sections 4.4 (Lemke's method) and 4.9 (lexicographic degeneracy
   resolution).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from .solution import ContactSolverError

__all__ = ["lemke"]

FloatArray = NDArray[np.float64]

#: Relative size below which a pivot column entry counts as zero.
PIVOT_TOLERANCE = 1e-12


def lemke(matrix: FloatArray, q: FloatArray, max_pivots: int | None = None) -> FloatArray:
    """Solve ``w = M z + q >= 0, z >= 0, z . w = 0`` by Lemke's method.

    Parameters
    ----------
    matrix : ndarray
        ``M``, square ``n x n`` (a P-matrix for the method to be sure to end) [-].
    q : ndarray
        ``q``, length ``n`` [-].
    max_pivots : int, optional
        Pivot limit; default ``50 n + 50``.

    Returns
    -------
    ndarray
        ``z`` [-], non-negative.

    Raises
    ------
    ContactSolverError
        On a secondary ray (``M`` is not a P-matrix) or past ``max_pivots``.

    Examples
    --------
    A symmetric positive definite problem whose answer has one component loaded:

    >>> z = lemke(np.array([[2.0, 1.0], [1.0, 2.0]]), np.array([-1.0, 1.0]))
    >>> z.tolist()
    [0.5, 0.0]
    """
    m = np.asarray(matrix, dtype=float)
    rhs = np.asarray(q, dtype=float)
    n = rhs.size
    if np.all(rhs >= 0.0):
        return np.zeros(n)
    # tableau [w | z | z0 | q] for  w - M z - e z0 = q;  the w columns hold the basis inverse
    tableau = np.hstack([np.eye(n), -m, -np.ones((n, 1)), rhs[:, None]])
    basis = np.arange(n)  # basic variable of each row: 0..n-1 w, n..2n-1 z, 2n z0
    artificial = 2 * n
    limit = 50 * n + 50 if max_pivots is None else max_pivots
    row = _lexmin_rows(tableau, np.flatnonzero(rhs <= rhs.min()), -np.ones(n), n)
    entering = artificial
    for _ in range(limit):
        leaving = int(basis[row])
        _pivot(tableau, row, entering)
        basis[row] = entering
        if leaving == artificial:
            return _solution(tableau, basis, n)
        entering = leaving + n if leaving < n else leaving - n  # the complement
        row = _ratio_row(tableau, entering, n)
    raise ContactSolverError(f"Lemke's method did not end in {limit} pivots on {n} nodes")


def _pivot(tableau: FloatArray, row: int, column: int) -> None:
    """Gauss-Jordan step making ``column`` the unit vector of ``row``."""
    tableau[row] /= tableau[row, column]
    factors = tableau[:, column].copy()
    factors[row] = 0.0
    tableau -= np.outer(factors, tableau[row])


def _ratio_row(tableau: FloatArray, column: int, n: int) -> int:
    """The leaving row of the ratio test for ``column``, ties broken lexicographically."""
    entries = tableau[:, column]
    scale = float(np.max(np.abs(entries))) if entries.size else 0.0
    positive = np.flatnonzero(entries > PIVOT_TOLERANCE * max(scale, 1.0))
    if positive.size == 0:
        raise ContactSolverError(
            "Lemke's method ended on a secondary ray: the matrix is not a P-matrix"
        )
    ratios = tableau[positive, -1] / entries[positive]
    best = ratios.min()
    tied = positive[ratios <= best + 1e-13 * max(abs(best), 1.0)]
    return _lexmin_rows(tableau, tied, entries, n)


def _lexmin_rows(tableau: FloatArray, rows: NDArray[np.intp], entries: FloatArray, n: int) -> int:
    """Of tied ``rows``, the one whose basis-inverse row over ``entries`` is lexicographically
    least (the rows of ``B^-1`` are independent, so exactly one remains)."""
    candidates = np.asarray(rows)
    for j in range(n):
        if candidates.size == 1:
            break
        values = tableau[candidates, j] / entries[candidates]
        candidates = candidates[values <= values.min() + 1e-13 * max(abs(values.min()), 1.0)]
    return int(candidates[0])


def _solution(tableau: FloatArray, basis: NDArray[np.intp], n: int) -> FloatArray:
    """``z`` read off the final basis."""
    z = np.zeros(n)
    in_z = (basis >= n) & (basis < 2 * n)
    z[basis[in_z] - n] = tableau[in_z, -1]
    return np.maximum(z, 0.0)
