"""Many contact problems with one operator: the steps of a time integration.

A time step of :mod:`tireshell.dynamics.transient` is the LCP of Eq. (12) for one operator,
the same at every step, against a gap that moves a little from step to step:

    w = C f + (c/h) f - g >= 0,   f >= 0,   f . w = 0,

with ``C`` the circulant compliance (deflection per nodal force) and ``c`` the tread layer's
compliance group.  The step operator holds the inertia, ``mu m_f`` with ``m_f ~ 4/dt^2``, which
makes ``C`` short-ranged and well conditioned (its condition number on the contact nodes is
about ``(2/h)^4/(mu m_f)`` instead of ``(2/h)^4/K``), so the compliance form is accurate on
any grid the step operator resolves.

:class:`SteppingLcp` keeps what does not change: the compliance symbol (applied by FFT, any
real symbol with a positive definite symmetric part, not only a band operator's), and the LU
factors of the block ``C_BB + (c/h) I`` of one base contact set ``B``; the sets near it are
solved from those factors by bordering.  Each solve is block principal pivoting (Judice and
Pires), one bordered dense solve and one FFT pair over the whole grid per pivoting step:

* it starts from the previous step's set less the nodes the free band clears;
* nodes pulling on the band leave together;
* penetrated nodes enter: all of them where the tread layer is more compliant than the band
  under one node (the contact is then local, as on a Winkler foundation); otherwise the
  deepest of each run of them, since the bare band bends, and a run of penetrated nodes is
  often held by a few of its nodes (its ends, for the stiff step operator).

A set that does not settle in :data:`PIVOT_STEPS`, or comes back (pivoting can cycle), is
solved exactly on the penetrated nodes by Lemke's method when they are few
(:data:`LEMKE_MAX`), else by the general solver (:func:`~tireshell.contact.lcp.solve_lcp`).

References
----------
.. [1] Judice, J. J. and Pires, F. M., "A block principal pivoting algorithm for large-scale
   strictly monotone linear complementarity problems", Comput. Oper. Res. 21 (1994) 587-596.
.. [2] Golub, G. H. and Van Loan, C. F., "Matrix Computations", 4th ed., Johns Hopkins, 2013,
   Section 4.8 (circulant systems by FFT), 3.2 (LU).
.. [3] Lemke, C. E., "Bimatrix equilibrium points and mathematical programming",
   Management Science 11 (1965) 681-689.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import LinAlgError, lu_factor, lu_solve

from ..band.operator import BandOperator
from .complementarity import GAP_TOLERANCE
from .grid import runs
from .lcp import solve_lcp
from .lemke import lemke
from .solution import ContactSolverError

__all__ = ["LEMKE_MAX", "MODIFIED_MAX", "PIVOT_STEPS", "StepContact", "SteppingLcp"]

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]
IntArray = NDArray[np.intp]

#: Pivoting steps before a step's contact is solved on its candidates.
PIVOT_STEPS = 16
#: Most penetrated nodes whose LCP is solved densely (Lemke) when pivoting does not settle;
#: beyond, the general solver if there is a band operator (a Lemke pivot costs O(n^2): 0.3 ms
#: for 50 nodes, 50 ms for 300).
LEMKE_MAX = 160
#: Nodes a contact set may differ from the factorised base set before it is refactorised.
MODIFIED_MAX = 48
#: Relative rounding allowed in the forces of a dense solve (the condition number of the
#: blocks stays below about 1e8 on the grids the step operator resolves).
_FORCE_ROUNDING = 1e-8


class StepContact(NamedTuple):
    """One step's contact."""

    force: FloatArray
    """Nodal forces ``f`` [-], non-negative."""
    force_hat: ComplexArray
    """Their ``rfft``."""
    deflection: FloatArray
    """``C f``, the band's deflection by the forces [-]."""
    pivots: int
    """Dense solves taken (0: the general solver)."""


class SteppingLcp:
    """The LCP ``w = C f + (c/h) f - g`` for one compliance and many gaps (module docstring).

    Parameters
    ----------
    compliance_symbol : ndarray
        ``rfft`` multiplier of ``C`` per nodal force (``1/(h L_hat)``), length ``N/2 + 1``.
    nodes : int
        Grid size ``N``.
    tread : float, optional
        Tread compliance group ``c >= 0`` [-].
    operator : BandOperator, optional
        The operator whose compliance it is, for the fallback to the general solver.

    Examples
    --------
    >>> from tireshell.contact.grid import grid
    >>> from tireshell.contact.surfaces import FlatRoad
    >>> op = BandOperator(336.0 + 1e6)
    >>> lcp = SteppingLcp.of_operator(op, 1024)
    >>> g = FlatRoad().gap_values(0.35, 0.025, grid(1024))
    >>> step = lcp.solve(g)
    >>> reference = solve_lcp(g, op)
    >>> bool(np.allclose(step.force, reference.force, atol=1e-9 * reference.force.max()))
    True
    """

    def __init__(
        self,
        compliance_symbol: ComplexArray,
        nodes: int,
        *,
        tread: float = 0.0,
        operator: BandOperator | None = None,
    ) -> None:
        self.nodes = int(nodes)
        self.h = 2.0 * np.pi / self.nodes
        self.symbol = np.asarray(compliance_symbol, dtype=complex)
        self.tread = float(tread)
        self.operator = operator
        self.column = np.fft.irfft(self.symbol, n=self.nodes)  # C[:, 0]: C f for f = e_0
        # C[i, j] = C[:, 0][(i - j) mod N] holds for the circulant of a real symbol
        self._base: IntArray = np.zeros(0, dtype=np.intp)
        self._based = False  # no base set yet
        self._base_mask = np.zeros(self.nodes, dtype=bool)
        self._lu: tuple[FloatArray, IntArray] | None = None
        self._columns: dict[int, FloatArray] = {}
        # a tread layer more compliant than the band under a node makes the contact local
        # (as on a Winkler foundation): the penetrated nodes are then the contact set, nearly
        self._local = self.tread / self.h > float(self.column[0])
        self.general_solves = 0
        self.candidate_solves = 0
        self.factorisations = 0

    @classmethod
    def of_operator(cls, operator: BandOperator, nodes: int, *, tread: float = 0.0) -> SteppingLcp:
        """The stepping LCP of a band operator's difference form on ``nodes`` points.

        Parameters
        ----------
        operator : BandOperator
            The step operator.
        nodes : int
            Grid size.
        tread : float, optional
            Tread compliance group [-].

        Returns
        -------
        SteppingLcp
        """
        h = 2.0 * np.pi / nodes
        symbol = np.reciprocal(h * np.asarray(operator.fd_symbol(nodes), dtype=np.complex128))
        return cls(symbol, nodes, tread=tread, operator=operator)

    def deflection_of(self, force: FloatArray) -> tuple[ComplexArray, FloatArray]:
        """``rfft(f)`` and ``C f``.

        Parameters
        ----------
        force : ndarray
            Nodal forces [-].

        Returns
        -------
        force_hat, deflection : ndarray
        """
        force_hat = np.fft.rfft(force)
        return force_hat, np.fft.irfft(force_hat * self.symbol, n=self.nodes)

    def solve(self, g: FloatArray, start: IntArray | None = None) -> StepContact:
        """The step's forces from the contact set ``start`` (default: where ``g > 0``).

        Parameters
        ----------
        g : ndarray
            The gap less the band's free motion at the nodes [-] (``-inf`` out of reach).
        start : ndarray of int, optional
            The previous step's contact nodes.

        Returns
        -------
        StepContact

        Raises
        ------
        ContactSolverError
            If the set does not settle and there is no band operator to fall back on, or
            the general solver fails too.
        """
        finite = np.isfinite(g)
        reach = max(float(np.max(g[finite], initial=0.0)), 0.0)  # the gaps that can close
        in_set = np.zeros(self.nodes, dtype=bool)
        if start is not None:
            in_set[start] = True
        # a node the free band clears starts free; with no start, the penetrated ones
        in_set = (in_set if start is not None else True) & finite & (g > 0.0)
        base_gap: FloatArray | None = None
        seen: set[bytes] = set()
        for pivots in range(1, PIVOT_STEPS + 1):
            key = np.packbits(in_set).tobytes()
            if key in seen:
                break  # block pivoting cycles: the candidates' LCP is solved exactly instead
            seen.add(key)
            if not self._based or np.count_nonzero(in_set != self._base_mask) > MODIFIED_MAX:
                self._rebase(in_set)
                base_gap = None
            if base_gap is None:
                base_gap = self._base_solve(g[self._base])
            check = self._check(self._forces(in_set, g, base_gap), in_set, g, finite, reach)
            leave, enter = check[3], check[4]
            if not (leave.any() or enter.any()):
                return StepContact(check[0], check[1], check[2], pivots)
            if leave.any():  # as in pivoting: the pulling nodes leave first
                in_set &= ~leave
            elif self._local:  # each node on its own layer: the penetrated ones carry load
                in_set |= enter
            else:  # of each run of penetrated nodes the deepest: bending spreads its force
                for run in runs(enter):
                    in_set[run[np.argmin(check[5][run])]] = True
        return self._candidates(g, start, finite, reach)

    def _check(
        self, force: FloatArray, in_set: NDArray[np.bool_], g: FloatArray,
        finite: NDArray[np.bool_], reach: float,
    ) -> tuple[FloatArray, ComplexArray, FloatArray, NDArray[np.bool_], NDArray[np.bool_],
               FloatArray]:  # fmt: skip
        """The forces clipped at zero, their transform and deflection, the nodes that pull
        (to leave), the nodes penetrated (to enter) and the gaps ``w``."""
        tol_f = _FORCE_ROUNDING * float(np.max(np.abs(force), initial=0.0))
        leave = in_set & (force < -tol_f)
        force = np.maximum(force, 0.0)
        force_hat, deflection = self.deflection_of(force)
        w = deflection + (self.tread / self.h) * force - g
        tol_w = GAP_TOLERANCE * reach + 8.0 * np.finfo(float).eps * float(
            np.max(np.abs(deflection), initial=0.0)
        )
        enter = ~in_set & finite & (w < -tol_w)
        return force, force_hat, deflection, leave, enter, w

    def _candidates(
        self, g: FloatArray, start: IntArray | None, finite: NDArray[np.bool_], reach: float
    ) -> StepContact:
        """The LCP on the penetrated nodes solved exactly (Lemke), grown where the answer
        penetrates elsewhere; the general solver when they are too many and the compliance is
        a band operator's (else Lemke on them all, slow but exact)."""
        candidates = finite & (g > 0.0)
        for _ in range(3):
            at = np.flatnonzero(candidates)
            if at.size > LEMKE_MAX and self.operator is not None:
                break  # the general solver is faster there
            force = np.zeros(self.nodes)
            if at.size:
                force[at] = lemke(self._block(at, at), -g[at])
            check = self._check(force, candidates, g, finite, reach)
            if not check[4].any():
                self.candidate_solves += 1
                return StepContact(check[0], check[1], check[2], 0)
            candidates |= check[4]
        return self._general(g, start)

    # The dense solves on a contact set A are made from one factorised base set B: with
    # R = B - A (held at zero force, their gap free) and I = A - B,
    #     f_B = y0 - X f_I + Y m,  y0 = C_BB^-1 g_B,  X = C_BB^-1 C_BI,  Y = C_BB^-1 E_R,
    # and the small system  E_R' f_B = 0,  C_IB f_B + C_II f_I = g_I  for f_I and the gaps m
    # of R (Golub and Van Loan, Sec. 3.1 bordering).  The columns of X and Y are kept until
    # the base changes, which it does when A has moved more than MODIFIED_MAX nodes from it.

    def _rebase(self, in_set: NDArray[np.bool_]) -> None:
        self._base = np.flatnonzero(in_set)
        self._based = True
        self._base_mask = in_set.copy()
        self._columns = {}
        self._lu = None
        if self._base.size:
            block = self._block(self._base, self._base)
            try:
                self._lu = lu_factor(block, check_finite=False)
            except (LinAlgError, ValueError) as exc:  # pragma: no cover - positive definite
                raise ContactSolverError(
                    f"the dense step on {self._base.size} nodes failed: {exc}"
                ) from exc
        self.factorisations += 1

    def _block(self, rows: IntArray, cols: IntArray) -> FloatArray:
        block = self.column[np.subtract.outer(rows, cols) % self.nodes]
        if self.tread:
            block = block + (self.tread / self.h) * (rows[:, None] == cols[None, :])
        return block

    def _base_solve(self, rhs: FloatArray) -> FloatArray:
        if self._lu is None:
            return np.zeros((0, *rhs.shape[1:]))
        return np.asarray(lu_solve(self._lu, rhs, check_finite=False), dtype=float)

    def _base_columns(self, nodes_at: IntArray) -> FloatArray:
        """``C_BB^-1 C_Bj`` for nodes ``j`` off the base, ``C_BB^-1 e_j`` for nodes on it."""
        missing = [j for j in nodes_at.tolist() if j not in self._columns]
        if missing and self._base.size:
            at = np.array(missing, dtype=np.intp)
            rhs = self._block(self._base, at)
            on_base = self._base_mask[at]
            rhs[:, on_base] = self._base[:, None] == at[None, on_base]
            solved = self._base_solve(rhs)
            for k, j in enumerate(missing):
                self._columns[j] = solved[:, k]
        if not (self._base.size and nodes_at.size):
            return np.zeros((self._base.size, nodes_at.size))
        return np.column_stack([self._columns[j] for j in nodes_at.tolist()])

    def _forces(self, in_set: NDArray[np.bool_], g: FloatArray, base_gap: FloatArray) -> FloatArray:
        base = self._base
        removed = np.flatnonzero(self._base_mask & ~in_set)
        added = np.flatnonzero(in_set & ~self._base_mask)
        force = np.zeros(self.nodes)
        if removed.size == 0 and added.size == 0:
            force[base] = base_gap
            return force
        X = self._base_columns(added)
        Y = self._base_columns(removed)
        at_removed = np.searchsorted(base, removed)
        C_IB = self._block(added, base)
        top = np.hstack([-X[at_removed], Y[at_removed]])
        bottom = np.hstack([self._block(added, added) - C_IB @ X, C_IB @ Y])
        rhs = np.concatenate([-base_gap[at_removed], g[added] - C_IB @ base_gap])
        try:
            solution = np.linalg.solve(np.vstack([top, bottom]), rhs)
        except np.linalg.LinAlgError as exc:  # pragma: no cover - positive definite blocks
            raise ContactSolverError(f"the bordered step solve failed: {exc}") from exc
        f_added, gaps = solution[: added.size], solution[added.size :]
        f_base = base_gap - X @ f_added + Y @ gaps
        force[base] = f_base
        force[removed] = 0.0
        force[added] = f_added
        return force

    def _general(self, g: FloatArray, start: IntArray | None) -> StepContact:
        if self.operator is None:
            raise ContactSolverError(
                f"a step's contact set did not settle in {PIVOT_STEPS} pivoting steps"
            )
        self.general_solves += 1
        result = solve_lcp(g, self.operator, start, tread=self.tread)
        force_hat, deflection = self.deflection_of(result.force)
        return StepContact(result.force, force_hat, deflection, 0)
