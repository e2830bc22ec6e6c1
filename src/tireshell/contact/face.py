"""Solves on a face of the contact problem: the band with a given contact set, in ``O(N)``.

With the contact set ``A`` known, the band lies on the surface there (``zeta_A = g_A``) and is
free elsewhere (``(L_h zeta)_I = 0``), a linear problem.  Its matrix, the difference form of the
band operator (:class:`~tireshell.band.operator.BandOperator`), is periodic and banded, but
written directly (weights of size ``1/h^4``) it rounds like ``N^4 eps``: on fine grids the
rounded weights misrepresent the low modes.  It is solved instead as the equivalent system of
second-order equations for the moments ``m_0 = zeta``, ``m_(j+1) = u_h m_j`` (``u_h`` the
discrete ``-d^2/dtheta^2 - 1``), which rounds like ``N^2 eps``: a banded LU in ``O(N)``, with the
coupling across the cut of the circle (if any) removed by the Sherman-Morrison-Woodbury formula.

With a tread layer of compliance ``c > 0`` (:class:`~tireshell.contact.problem.ContactProblem`)
the contact nodes are no longer on the surface: there ``zeta + c q = g``, so ``m_0`` is unknown
at every node and the contact nodes' pressure equation reads ``m_0 + c (L_h m) = g`` instead of
``m_0 = g``; in the compliance form the compliance of the contact nodes gains the layer's,
``C + (c/h) I`` (a force ``f = h q`` compresses the layer by ``c f/h``).

References
----------
.. [1] Golub, G. H. and Van Loan, C. F., "Matrix Computations", 4th ed., Johns Hopkins, 2013,
   Sections 4.3 (banded LU) and 2.1.4 (Sherman-Morrison-Woodbury).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import LinAlgError, cho_factor, cho_solve, get_lapack_funcs

from ..band.operator import BandOperator, periodic_convolve
from .grid import runs
from .solution import ContactSolverError

__all__ = [
    "DENSE_FACE",
    "band_on_contact_set",
    "candidate_compliance",
    "compliance_block",
    "compliance_column",
    "with_tread",
]

#: Contact sets of at most this many nodes are solved densely in the compliance form (faster
#: there; the banded system of moments, accurate on any grid, takes the larger ones).
DENSE_FACE = 64

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]
BoolArray = NDArray[np.bool_]


def band_on_contact_set(
    active: BoolArray, g: FloatArray, operator: BandOperator, *, tread: float = 0.0
) -> tuple[FloatArray, FloatArray]:
    """The band with ``zeta + c q = g`` on the contact set and ``q = 0`` elsewhere, in ``O(N)``.

    A contact set of at most :data:`DENSE_FACE` nodes is solved densely in the compliance form
    (faster there).  Otherwise ``L_h = E(u_h) + O(u_h) D_h`` is solved as the second-order
    system of the moments ``m_0 = zeta``, ``m_(j+1) = u_h m_j`` (``j < d``, ``d`` the degree of
    ``E``):

        u_h m_j - m_(j+1) = 0,     sum_j e_j m_j + e_d u_h m_(d-1) + sum_j o_j D_h m_j = q,

    an exact rewrite of the same difference operator whose condition number grows like ``N^2``
    instead of ``N^4``, so that the pressures, second differences of the moments, keep their
    digits on fine grids.  Unknowns and equations are taken node by node round the circle from
    a cut inside the longest contact run, which makes the system banded (but for a coupling
    across the cut when no run has two nodes).

    Parameters
    ----------
    active : ndarray of bool
        The contact set (at least one node).
    g : ndarray
        Gap function at the nodes (finite on the contact set).
    operator : BandOperator
        The band operator (``E`` of degree ``d >= 1``, ``O`` of degree below ``d``).
    tread : float, optional
        Tread compliance group ``c >= 0`` [-] (the module docstring); default 0, the band on
        the surface (``zeta = g``) on the contact set.

    Returns
    -------
    zeta, q : ndarray
        The band and the pressure ``q = L_h zeta`` at every node (zero up to rounding off the
        contact set).
    """
    count = int(np.count_nonzero(active))
    if count <= DENSE_FACE and operator.is_symmetric:
        return _dense_face(active, g, operator, tread)
    face = _Face(active, g, operator, tread=tread)
    x = face.system.solve()[:, 0]
    return face.moments_and_pressure(x)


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


def compliance_block(column: FloatArray, nodes_at: IntArray) -> FloatArray:
    """The block ``C[i, j]``, ``i, j`` in ``nodes_at``, of the circulant compliance.

    Parameters
    ----------
    column : ndarray
        Its first column, :func:`compliance_column` [-].
    nodes_at : ndarray of int
        Node indices.

    Returns
    -------
    ndarray
        The symmetric block, ``column[(i - j) mod N]`` [-].

    Examples
    --------
    >>> block = compliance_block(compliance_column(64, BandOperator(336.0)), np.array([0, 63]))
    >>> bool(block[0, 1] == block[1, 0] and block[0, 0] == block[1, 1])
    True
    """
    return column[np.subtract.outer(nodes_at, nodes_at) % column.size]


def _dense_face(
    active: BoolArray, g: FloatArray, operator: BandOperator, tread: float = 0.0
) -> tuple[FloatArray, FloatArray]:
    """A small contact set in the compliance form: ``(C_AA + (c/h) I) f_A = g_A`` (Cholesky),
    ``zeta = C f``.

    Its condition number grows like the fourth power of the contact nodes, so it is used only
    for a few of them (:data:`DENSE_FACE`), where it is the faster and still accurate to about
    1e-8.
    """
    nodes = g.size
    h = 2.0 * np.pi / nodes
    idx = np.flatnonzero(active)
    force = np.zeros(nodes)
    block = compliance_block(compliance_column(nodes, operator), idx)
    try:
        factor = cho_factor(with_tread(block, tread, h))
    except LinAlgError as exc:  # rounding made the small block indefinite
        raise ContactSolverError(f"the dense face on {idx.size} nodes failed: {exc}") from exc
    force[idx] = cho_solve(factor, g[idx])
    q = force / h
    zeta = operator.fd_solve(q)
    # on the surface, less the layer's compression, by definition (the solve matches it)
    zeta[idx] = g[idx] - tread * q[idx]
    return zeta, q


def with_tread(compliance: FloatArray, tread: float, spacing: float) -> FloatArray:
    """A compliance block of contact nodes with the tread layer's added, ``C + (c/h) I``.

    A nodal force ``f`` is the pressure ``q = f/h`` on the node, which compresses the layer by
    ``c q``: the layer adds ``c/h`` to each node's own compliance.

    Parameters
    ----------
    compliance : ndarray
        Square block ``C`` [-] (deflection per nodal force) of the band alone.
    tread : float
        Tread compliance group ``c >= 0`` [-].
    spacing : float
        Grid step ``h`` [rad].

    Returns
    -------
    ndarray
        ``C + (c/h) I`` (``compliance`` itself when ``c = 0``).

    Examples
    --------
    >>> with_tread(np.zeros((2, 2)), 0.5, 0.25).tolist()
    [[2.0, 0.0], [0.0, 2.0]]
    """
    if tread == 0.0:
        return compliance
    return compliance + (tread / spacing) * np.eye(compliance.shape[0])


def candidate_compliance(
    active: BoolArray,
    g: FloatArray,
    operator: BandOperator,
    candidates: IntArray,
    *,
    tread: float = 0.0,
) -> tuple[FloatArray, FloatArray]:
    """The band at free ``candidates`` with the contact set held, and their compliance.

    Parameters
    ----------
    active : ndarray of bool
        Nodes held on the surface (at least one), through the tread layer if ``tread > 0``.
    g : ndarray
        Gap function at the nodes.
    operator : BandOperator
        The band operator.
    candidates : ndarray of int
        Free nodes.
    tread : float, optional
        Tread compliance group ``c >= 0`` [-]; default 0.

    Returns
    -------
    zeta, compliance : ndarray
        ``zeta`` at the candidates with no load on them, and ``C[i, j]``, the deflection at
        candidate ``i`` under a unit force (pressure ``1/h``) at candidate ``j`` with the held
        nodes held (the band's alone: the candidates' own layer is :func:`with_tread`'s).
    """
    face = _Face(active, g, operator, loads=candidates.size, tread=tread)
    h = 2.0 * np.pi / g.size
    face.system.rhs[face.equation[candidates, face.d - 1], 1 + np.arange(candidates.size)] = 1.0 / h
    x = face.system.solve()
    rows = face.pos[candidates, 0]
    return x[rows, 0], x[rows, 1:]


class _Face:
    """The system of moments for one contact set (see :func:`band_on_contact_set`)."""

    def __init__(
        self,
        active: BoolArray,
        g: FloatArray,
        operator: BandOperator,
        loads: int = 0,
        tread: float = 0.0,
    ) -> None:
        nodes = g.size
        h = 2.0 * np.pi / nodes
        e = [float(c) for c in operator.even]
        o = [float(c) for c in operator.odd]
        d = len(e) - 1
        if d < 1 or len(o) > d:
            raise ContactSolverError("the contact solver needs deg E >= 1 and deg O < deg E")
        u, dh = BandOperator.difference_kernels(h)
        # cut the circle between two contact nodes where there are two: with m_0 known on
        # both sides no unknown couples across the cut (for d = 2), and the system is banded
        longest = max(runs(active), key=len)
        order = (np.arange(nodes) + int(longest[longest.size // 2])) % nodes
        # m_0 = g is known on the contact set of the bare band; through a tread layer it is not
        known = active[order] & (tread == 0.0)
        count = d - known.astype(np.intp)
        first = np.concatenate(([0], np.cumsum(count)[:-1]))
        pos = np.full((nodes, d), -1, dtype=np.intp)  # unknown index of m_j at each node
        equation = np.full((nodes, d), -1, dtype=np.intp)  # row of R_0..R_(d-2), then F
        for j in range(d):
            present = ~(known & (j == 0))
            pos[order[present], j] = (first + j - known)[present]
            if j < d - 1:
                equation[order, j] = first + j
        equation[order[~known], d - 1] = first[~known] + d - 1
        system = _System(int(count.sum()), 2 * d - 1, 1 + loads)

        def add(rows: IntArray, at: IntArray, moment: int, weight: float) -> None:
            at = at % nodes
            cols = pos[at, moment]
            given = cols < 0  # m_0 = g on the contact set: to the right-hand side
            system.rhs[rows[given], 0] -= weight * g[at[given]]
            system.add(rows[~given], cols[~given], weight)

        def pressure(at: IntArray, scale: float) -> None:
            """``scale (L_h m)`` into the F rows of the nodes ``at``."""
            row = equation[at, d - 1]
            for j in range(d - 1):
                add(row, at, j, scale * e[j])
            for offset, weight in zip((-1, 0, 1), u, strict=True):
                add(
                    row,
                    at + offset,
                    d - 1,
                    scale * (e[d] * weight + (e[d - 1] if offset == 0 else 0.0)),
                )
            for j, coefficient in enumerate(o):
                for offset, weight in zip((-1, 0, 1), dh, strict=True):
                    if weight:
                        add(row, at + offset, j, scale * coefficient * weight)

        every = np.arange(nodes)
        for j in range(d - 1):  # R_j: u_h m_j - m_(j+1) = 0 at every node
            for offset, weight in zip((-1, 0, 1), u, strict=True):
                add(equation[:, j], every + offset, j, weight)
            add(equation[:, j], every, j + 1, -1.0)
        pressure(np.flatnonzero(~active), 1.0)  # F: the pressure vanishes off the contact set
        if tread > 0.0:  # F on the contact set: m_0 + c (L_h m) = g
            touching = np.flatnonzero(active)
            pressure(touching, tread)
            add(equation[touching, d - 1], touching, 0, 1.0)
            system.rhs[equation[touching, d - 1], 0] += g[touching]
        self.system, self.pos, self.equation, self.d = system, pos, equation, d
        self._active, self._g, self._e, self._o, self._u, self._dh = active, g, e, o, u, dh
        self._tread = tread

    def moments_and_pressure(self, x: FloatArray) -> tuple[FloatArray, FloatArray]:
        """``zeta`` and ``q = L_h zeta`` at every node from the solution ``x``."""
        d, e, o = self.d, self._e, self._o
        m = np.zeros((d, self._g.size))
        for j in range(d):
            present = self.pos[:, j] >= 0
            m[j, present] = x[self.pos[present, j]]
        if self._tread == 0.0:
            m[0, self._active] = self._g[self._active]
        q = sum(e[j] * m[j] for j in range(d)) + e[d] * periodic_convolve(m[d - 1], self._u)
        for j, coefficient in enumerate(o):
            q = q + coefficient * periodic_convolve(m[j], self._dh)
        return m[0], q


class _System:
    """A sparse system that is banded but for a few entries, solved in ``O(n)``.

    Entries within ``bandwidth`` of the diagonal go to a banded LU (LAPACK ``gbsv``); the rest
    (the coupling across the cut of a periodic chain) are a low-rank term removed by the
    Sherman-Morrison-Woodbury formula.
    """

    def __init__(self, size: int, bandwidth: int, columns: int) -> None:
        self.bandwidth = bandwidth
        self.band = np.zeros((2 * bandwidth + 1, size))
        self.rhs = np.zeros((size, columns))
        self.outside: list[tuple[IntArray, IntArray, FloatArray]] = []

    def add(self, rows: IntArray, cols: IntArray, weight: float) -> None:
        """Add ``weight`` at the entries ``(rows, cols)`` (distinct pairs)."""
        inside = np.abs(rows - cols) <= self.bandwidth
        self.band[self.bandwidth + rows[inside] - cols[inside], cols[inside]] += weight
        if not inside.all():
            out = ~inside
            self.outside.append((rows[out], cols[out], np.full(int(out.sum()), weight)))

    def solve(self) -> FloatArray:
        """The solution, one column per right-hand side."""
        if not self.outside:
            return self._banded(self.rhs)
        rows, cols, values = (np.concatenate(part) for part in zip(*self.outside, strict=True))
        # A = B + P Q' with P[:, t] = v_t e_(r_t), Q[:, t] = e_(c_t)
        p = np.zeros((self.rhs.shape[0], rows.size))
        p[rows, np.arange(rows.size)] = values
        k = self.rhs.shape[1]
        solved = self._banded(np.column_stack([self.rhs, p]))
        y, z = solved[:, :k], solved[:, k:]
        return y - z @ np.linalg.solve(np.eye(rows.size) + z[cols], y[cols])

    def _banded(self, rhs: FloatArray) -> FloatArray:
        """LU with partial pivoting of the band (LAPACK gbtrf), then the solves (gbtrs)."""
        bw = self.bandwidth
        lu = np.zeros((3 * bw + 1, self.band.shape[1]), order="F")
        lu[bw:] = self.band  # gbtrf's layout: bw more rows above for the fill of pivoting
        gbtrf, gbtrs = get_lapack_funcs(("gbtrf", "gbtrs"), (lu,))
        factors, pivots, info = gbtrf(lu, bw, bw, overwrite_ab=True)
        if info != 0:
            raise ContactSolverError(f"the band on its contact set is singular (gbtrf {info})")
        x, info = gbtrs(factors, bw, bw, np.asfortranarray(rhs), pivots, overwrite_b=True)
        return np.asarray(x)
