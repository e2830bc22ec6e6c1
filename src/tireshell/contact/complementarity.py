"""The discrete contact problem as a linear complementarity problem: its solution record, the
check of a contact set, and the dense solution by NNLS.

On ``N`` equal intervals ``h = 2 pi/N`` the band operator becomes its difference form ``L_h``.
With ``g`` the gap at the nodes the contact conditions are

    zeta >= g,   q = L_h zeta >= 0,   q (zeta - g) = 0,

or, with the nodal forces ``f = h q`` and the compliance ``C = L_h^{-1}/h`` (applied by FFT),
the LCP ``w = C f - g >= 0``, ``f >= 0``, ``f . w = 0``: the convex QP
``min 1/2 f'Cf - g'f, f >= 0``.

With a tread layer of compliance ``c`` (:class:`~tireshell.contact.problem.ContactProblem`)
the conditions are ``zeta + c q >= g``, ``q >= 0``, ``q (zeta + c q - g) = 0``: the LCP with
the compliance ``C + (c/h) I`` (:func:`~tireshell.contact.face.with_tread`).

The forces carry the rounding of the gap amplified by the difference form, about
``eps sum|w_j| h max(g)`` a node inside a zone (``eps`` the machine precision, ``w_j`` the
stencil): a node whose force is negative by less than that stays in contact, and
:func:`pressure_noise` reports that level.

References
----------
.. [1] Lawson, C. L. and Hanson, R. J., "Solving Least Squares Problems", SIAM, 1995 (NNLS).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import LinAlgError, cholesky, solve_triangular
from scipy.optimize import nnls

from ..band.operator import BandOperator
from .face import band_on_contact_set, compliance_block, compliance_column, with_tread
from .lemke import lemke
from .solution import ContactSolverError

__all__ = [
    "GAP_TOLERANCE",
    "Check",
    "LcpResult",
    "check_contact_set",
    "dense_forces",
    "empty_result",
    "first_touch",
    "nnls_forces",
    "pressure_noise",
    "result_of",
    "solve_lcp_nnls",
]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]
BoolArray = NDArray[np.bool_]

#: Penetration tolerated, relative to the largest gap (the solves round at about 1e-16).
GAP_TOLERANCE = 1e-13
#: Multiple of the rounding estimate below which a negative force counts as zero.
_NOISE_FACTOR = 2.0


class LcpResult(NamedTuple):
    """Solution of the discrete LCP at every node."""

    force: FloatArray
    """Nodal forces ``f = h q`` [-], non-negative."""
    gap: FloatArray
    """``w = zeta + c q - g`` [-]: 0 in contact, ``inf`` where the surface is out of reach."""
    deflection: FloatArray
    """The band ``zeta`` [-]."""
    iterations: int
    """Solves on a face over all grids (NNLS: candidate sets tried)."""
    coarser: LcpResult | None = None
    """The solution on the grid of half as many nodes it started from (coarse to fine)."""


def pressure_noise(g: FloatArray, operator: BandOperator, *, tread: float = 0.0) -> float:
    """Rounding of a nodal force inside a zone: ``eps min(sum|w_j|, 1/c) h max(g)`` [-].

    The gap is known to the machine precision; the difference form amplifies that rounding by
    the sum of its weights (about ``16/h^4``).  Through a tread layer of compliance ``c`` the
    pressure is also ``(g - zeta)/c``, which amplifies it by ``1/c`` only.

    Parameters
    ----------
    g : ndarray
        Gap function at the nodes.
    operator : BandOperator
        The band operator.
    tread : float, optional
        Tread compliance group ``c >= 0`` [-]; default 0.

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
    gain = float(np.sum(np.abs(operator.stencil(h))))
    if tread > 0.0:
        gain = min(gain, 1.0 / tread)
    return float(np.finfo(float).eps * gain * h * reach)


class Check(NamedTuple):
    """The band on a contact set and the nodes that violate a contact condition there."""

    force: FloatArray
    zeta: FloatArray
    gap: FloatArray
    leave: BoolArray
    enter: BoolArray


def check_contact_set(
    g: FloatArray, operator: BandOperator, in_set: BoolArray, *, tread: float = 0.0
) -> Check:
    """Solve on the face ``in_set`` and flag negative forces and penetrations.

    Parameters
    ----------
    g : ndarray
        Gap function at the nodes [-].
    operator : BandOperator
        The band operator.
    in_set : ndarray of bool
        The contact set (at least one node).
    tread : float, optional
        Tread compliance group ``c >= 0`` [-]; default 0.

    Returns
    -------
    Check
        The forces, band and gaps on that set, with the nodes that should leave (force
        negative beyond its rounding) and enter (penetrating beyond :data:`GAP_TOLERANCE`,
        or through a tread layer beyond the rounding of ``zeta + c q - g`` on the set).
    """
    nodes = g.size
    h = 2.0 * np.pi / nodes
    finite = np.isfinite(g)
    zeta, q = band_on_contact_set(in_set, g, operator, tread=tread)
    force = np.where(in_set, h * q, 0.0)
    w = np.where(finite, zeta - g, np.inf)  # off the contact set, where q = 0
    # the rounding of the forces: the residual off the contact set, and that of the gap data
    residual = h * float(np.max(np.abs(q[~in_set]), initial=0.0))
    noise = _NOISE_FACTOR * max(residual, pressure_noise(g, operator, tread=tread))
    tol_f = max(1e-12 * float(np.max(np.abs(force))), noise)
    leave = in_set & (force < -tol_f)
    tol_w = GAP_TOLERANCE * float(np.max(g))
    if tread > 0.0:  # zeta is then solved for on the contact set too, to its residual there
        off = zeta[in_set] + tread * q[in_set] - g[in_set]
        tol_w = max(tol_w, _NOISE_FACTOR * float(np.max(np.abs(off))))
    enter = ~in_set & finite & (w < -tol_w)
    return Check(force, zeta, np.where(in_set, 0.0, w), leave, enter)


def result_of(check: Check, iterations: int) -> LcpResult:
    """The solution record of a contact set that satisfies the conditions.

    Parameters
    ----------
    check : Check
        The settled contact set.
    iterations : int
        Solves spent.

    Returns
    -------
    LcpResult
        With the forces clipped at zero (negative by less than their rounding).
    """
    return LcpResult(np.maximum(check.force, 0.0), check.gap, check.zeta, iterations)


def empty_result(g: FloatArray) -> LcpResult | None:
    """The solution when the band cannot reach the surface (``max g <= 0``), else None.

    Parameters
    ----------
    g : ndarray
        Gap function at the nodes [-].

    Returns
    -------
    LcpResult or None
        No forces and the band undeformed, or None when some node can touch.
    """
    if float(np.max(g)) > 0.0:
        return None
    nodes = g.size
    return LcpResult(np.zeros(nodes), np.where(np.isfinite(g), -g, np.inf), np.zeros(nodes), 0)


def first_touch(g: FloatArray) -> BoolArray:
    """The nodes where the undeformed band first reaches the surface (the largest gap).

    The start of a contact set that came out empty: a face solve needs one node held.

    Parameters
    ----------
    g : ndarray
        Gap function at the nodes [-].

    Returns
    -------
    ndarray of bool
        True at the finite nodes where ``g`` is largest.

    Examples
    --------
    >>> first_touch(np.array([0.1, 0.3, -np.inf, 0.3])).tolist()
    [False, True, False, True]
    """
    return np.isfinite(g) & (g >= np.max(g))


def nnls_forces(compliance: FloatArray, gap: FloatArray) -> FloatArray:
    """``argmin 1/2 f'Cf - gap'f, f >= 0`` as NNLS after a Cholesky transform.

    Parameters
    ----------
    compliance : ndarray
        Symmetric positive definite compliance ``C`` of the candidates [-].
    gap : ndarray
        Their gaps [-].

    Returns
    -------
    ndarray
        The non-negative forces [-].
    """
    try:
        r = cholesky(compliance)
        rhs = solve_triangular(r, gap, trans="T")
        forces, _ = nnls(r, rhs, maxiter=50 * gap.size)
    except (LinAlgError, RuntimeError) as exc:  # not positive definite, or NNLS out of steps
        raise ContactSolverError(
            f"the dense solve on {gap.size} candidate nodes failed ({exc}): the compliance "
            "block is too badly conditioned on this grid; try a coarser one"
        ) from exc
    return forces


def dense_forces(compliance: FloatArray, gap: FloatArray, symmetric: bool) -> FloatArray:
    """The forces of the dense LCP ``w = C f - gap >= 0, f >= 0, f . w = 0``.

    NNLS (:func:`nnls_forces`) for the symmetric compliance of the band at rest; Lemke's
    method (:func:`~tireshell.contact.lemke.lemke`) for the positive definite, non-symmetric
    compliance of the damped rolling band.

    Parameters
    ----------
    compliance : ndarray
        ``C`` of the candidates [-].
    gap : ndarray
        Their gaps [-].
    symmetric : bool
        Whether ``C`` is symmetric (the operator has no odd terms).

    Returns
    -------
    ndarray
        The non-negative forces [-].

    Examples
    --------
    >>> c = np.array([[2.0, 1.0], [0.0, 2.0]])
    >>> dense_forces(c, np.array([1.0, -1.0]), symmetric=False).tolist()
    [0.5, 0.0]
    """
    if symmetric:
        return nnls_forces(compliance, gap)
    return lemke(compliance, -gap)


def solve_lcp_nnls(g: FloatArray, operator: BandOperator, *, tread: float = 0.0) -> LcpResult:
    """The same problem solved densely on the candidate nodes: NNLS, or Lemke when rolling.

    With ``C_cc = R'R`` (Cholesky), ``min 1/2 f'Cf - g'f, f >= 0`` is the non-negative least
    squares problem ``min |R f - R^{-T} g|``.  Candidates are the nodes where the undeformed band
    comes within ``max(g)`` of the surface; the set grows if the answer penetrates elsewhere.

    Parameters
    ----------
    g : ndarray
        Gap function at the nodes.
    operator : BandOperator
        The band operator (symmetric for NNLS; :func:`dense_forces`).
    tread : float, optional
        Tread compliance group ``c >= 0`` [-]; default 0.

    Returns
    -------
    LcpResult
        ``iterations`` counts the candidate sets tried.
    """
    empty = empty_result(g)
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
        block = with_tread(compliance_block(column, candidates), tread, h)
        force[candidates] = dense_forces(block, g[candidates], operator.is_symmetric)
        zeta = operator.fd_solve(force / h)
        w = zeta + tread * force / h - g
        outside = finite & (w < -GAP_TOLERANCE * reach)
        outside[candidates] = False
        if not outside.any():
            return LcpResult(force, np.where(finite, w, np.inf), zeta, attempt)
        candidates = np.union1d(candidates, np.flatnonzero(outside))
    raise ContactSolverError("NNLS candidate set did not settle")  # pragma: no cover
