"""Closed forms of the band operator from its characteristic roots.

For a constant-coefficient operator ``L = sum_k c_k d^k/dtheta^k`` with characteristic roots
``lambda_j`` (the zeros of ``P(lambda) = sum_k c_k lambda^k``):

* the periodic Green's function, ``L[G] = delta`` on the circle, by residues: for
  ``0 < theta < 2 pi``, ``G^(m)(theta) = -sum_j lambda_j^m exp(lambda_j theta) /
  (P'(lambda_j) (exp(2 pi lambda_j) - 1))``, each term written in the form that decays;
* for a symmetric operator (roots ``+-kappa``), the two real solutions of ``L = 0`` symmetric
  on a free arc, ``exp(-kappa x) + exp(-kappa (l - x))``, finite for any decay rate.

References
----------
.. [1] Stakgold, I., "Green's Functions and Boundary Value Problems", Wiley, 1979 (Green's
   functions of constant-coefficient operators by residues).
"""

from __future__ import annotations

from dataclasses import replace
from functools import cached_property
from typing import TYPE_CHECKING, Any, Self, cast

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..common.checks import as_float_array
from ..common.errors import ParameterError

__all__ = [
    "CONFLUENT",
    "ClosedForms",
    "confluent",
    "periodic_green_function",
    "symmetric_arc_basis",
]

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

#: Relative distance below which two characteristic roots count as one (confluent).
CONFLUENT = 1e-7


def confluent(roots: ComplexArray) -> bool:
    """Whether two of ``roots`` coincide to :data:`CONFLUENT` of the largest.

    Parameters
    ----------
    roots : ndarray
        Characteristic roots.

    Returns
    -------
    bool
        True for a double root (the residue formula then divides by zero).

    Examples
    --------
    >>> confluent(np.array([1j, -1j, 1j]))
    True
    """
    scale = float(np.max(np.abs(roots)))
    gaps = np.abs(roots[:, None] - roots[None, :]) + np.eye(roots.size) * scale
    return bool(np.min(gaps) <= CONFLUENT * scale)


def periodic_green_function(
    roots: ComplexArray, slope: ComplexArray, last: float, t: FloatArray, order: int
) -> FloatArray:
    """``G^(order)(t)`` by residues (see the module docstring), ``0 <= t < 2 pi``.

    Parameters
    ----------
    roots : ndarray
        The distinct characteristic roots ``lambda_j``.
    slope : ndarray
        ``P'(lambda_j)``.
    last : float
        The leading coefficient ``c_d`` (the jump of ``G^(d-1)`` at the load is ``1/c_d``).
    t : ndarray
        Angle from the load, reduced to ``[0, 2 pi)`` [rad].
    order : int
        Derivative order, below the operator's.

    Returns
    -------
    ndarray
        ``G^(order)(t)`` [-]; at ``t = 0`` the mean of the two sides for ``order = d - 1``.
    """
    total = np.zeros(t.shape, dtype=complex)
    for lam, dp in zip(roots, slope, strict=True):
        if lam.real > 0.0:
            wave = np.exp(-lam * (2.0 * np.pi - t)) / (1.0 - np.exp(-2.0 * np.pi * lam))
        else:
            wave = -np.exp(lam * t) / (1.0 - np.exp(2.0 * np.pi * lam))
        total -= lam**order * wave / dp
    out = total.real
    if order == roots.size - 1:  # the jump 1/c_d at the load: its mean there
        out = np.where(t == 0.0, out - 0.5 / last, out)
    return out


def symmetric_arc_basis(
    kappa: ComplexArray, x: FloatArray, span: FloatArray, order: int
) -> tuple[FloatArray, FloatArray]:
    """The two real solutions symmetric on a free arc ``0 <= x <= span`` (module docstring).

    Parameters
    ----------
    kappa : ndarray
        The two decay rates (``Re >= 0``), distinct; the complex one with ``Im <= 0`` first.
    x : ndarray
        Position along the arc [rad].
    span : ndarray
        Arc length [rad].
    order : int
        Derivative order in ``x``.

    Returns
    -------
    tuple of ndarray
        ``(f1^(order)(x), f2^(order)(x))``: ``(Re f, Im f)`` for complex conjugate rates, one
        real ``f`` each for real or imaginary ones.
    """

    def f(k: complex) -> Any:
        return (-k) ** order * np.exp(-k * x) + k**order * np.exp(-k * (span - x))

    if abs(kappa[0] - np.conj(kappa[1])) <= CONFLUENT * abs(kappa[0]) and kappa[0].imag:
        value = f(kappa[0])
        return value.real, value.imag
    # real rates give real functions; an imaginary rate i b gives 2 cos(b (x - l/2)) after
    # the unit-modulus factor exp(i b l/2)
    return tuple(np.real(f(k) * np.exp(1j * k.imag * 0.5 * span)) for k in kappa)  # type: ignore[return-value]


class ClosedForms:
    """The closed forms of a band operator, mixed into
    :class:`~tireshell.band.operator.BandOperator` (which supplies the members declared below).

    Examples
    --------
    >>> from tireshell.band.operator import BandOperator
    >>> kappa = BandOperator(336.0).characteristic_roots()
    >>> bool(np.allclose(kappa**4 + 2 * kappa**2 + 337.0, 0.0))
    True
    """

    if TYPE_CHECKING:  # supplied by BandOperator
        K: Any

        @property
        def even(self) -> tuple[Any, ...]: ...

        @property
        def is_symmetric(self) -> bool: ...

        @property
        def derivative_coefficients(self) -> tuple[Any, ...]: ...

        @property
        def order(self) -> int: ...

        def scalar(self) -> Self: ...

    def characteristic_roots(self) -> ComplexArray:
        """Roots ``lambda`` of ``sum_k c_k lambda^k = 0``: ``L[exp(lambda theta)] = 0``.

        For a symmetric operator they come as ``+-kappa`` for each root ``u_r`` of ``E``, with
        ``kappa^2 = -(1 + u_r)``; for Eq. (12) ``kappa^2 = -1 -+ i sqrt(K)``.

        Returns
        -------
        ndarray
            The ``order`` complex roots [-].
        """
        op = self.scalar()
        if op.is_symmetric:
            kappa = op._rates
            return np.concatenate([kappa, -kappa])
        coefficients = np.array(op.derivative_coefficients, dtype=float)
        return np.roots(coefficients[::-1]).astype(complex)

    @cached_property
    def _rates(self) -> ComplexArray:
        """The decay rates: one root ``kappa`` (``Re >= 0``) of each ``+-`` pair, the one with
        ``Im <= 0`` first; computed once (from the roots of ``E``)."""
        u = np.roots(np.array(self.even, dtype=float)[::-1]).astype(complex)
        kappa = np.sqrt(-(1.0 + u))
        return kappa[np.argsort(kappa.imag, kind="stable")]

    @cached_property
    def _arc_rates(self) -> ComplexArray:
        """The decay rates, checked distinct (the free-arc solutions need two)."""
        kappa = self._rates
        if confluent(np.concatenate([kappa, -kappa])):
            # a double root (the free ring, K = 0): the two functions would coincide
            raise ParameterError("K", self.K, "> 0 for two distinct solutions on a free arc")
        return kappa

    def arc_basis(
        self, x: ArrayLike, length: ArrayLike, order: int = 0
    ) -> tuple[FloatArray, FloatArray]:
        """Two real solutions of ``L = 0`` symmetric on a free arc, or their derivatives.

        The arc runs over ``0 <= x <= length``; with ``kappa`` the decay rates,
        ``f = exp(-kappa x) + exp(-kappa (length - x))`` is symmetric about ``length/2`` and
        stays finite for any ``K`` (each term decays away from its own end).  For complex
        conjugate rates the basis is ``(Re f, Im f)``; for real or imaginary ones one real ``f``
        each.  Only for symmetric operators.

        Parameters
        ----------
        x : array_like
            Position along the arc [rad].
        length : array_like
            Arc length [rad], broadcasting with ``x``.
        order : int
            Derivative order in ``x``.

        Returns
        -------
        tuple of ndarray
            ``(f1^(order)(x), f2^(order)(x))``.
        """
        op = self.scalar()
        if not op.is_symmetric:
            raise ParameterError("operator", "with odd derivatives", "symmetric for arc_basis")
        xs = np.asarray(x, dtype=float)
        span = np.asarray(length, dtype=float)
        kappa = op._arc_rates

        return symmetric_arc_basis(kappa, xs, span, order)

    def green_function(self, theta: ArrayLike, order: int = 0) -> FloatArray:
        """Band deflection under a unit line load at ``theta = 0``, or a derivative.

        ``G`` solves ``L[G] = delta(theta)`` on the circle: ``G = (1/2 pi) sum_n
        exp(i n theta)/Lhat(n)``, evaluated in closed form by residues [1]: for
        ``0 < theta < 2 pi``

            G^(m)(theta) = -sum_j lambda_j^m exp(lambda_j theta) / (P'(lambda_j)
            (exp(2 pi lambda_j) - 1)),

        over the characteristic roots ``lambda_j`` of ``P(lambda) = sum_k c_k lambda^k``, each
        term written in the form that decays.  At the load ``(theta = 0 mod 2 pi)`` the
        third derivative jumps by ``1/c_4``; the mean of its two sides is returned there.

        Parameters
        ----------
        theta : array_like
            Angle from the load [rad]; any real value (periodic).
        order : int
            Derivative order 0-3.

        Returns
        -------
        ndarray
            ``G^(order)(theta)``, deflection ``zeta`` per unit dimensionless line load [-].

        Examples
        --------
        >>> from tireshell.band.operator import BandOperator
        >>> m = np.arange(1, 20001)
        >>> series = (1 / 337 + 2 * np.sum(1 / ((m * m - 1.0) ** 2 + 336))) / (2 * np.pi)
        >>> bool(np.isclose(BandOperator(336.0).green_function(0.0), series, rtol=1e-12))
        True
        """
        op = self.scalar()
        if not isinstance(order, int | np.integer) or not 0 <= order < op.order:
            raise ParameterError("order", order, f"an integer from 0 to {op.order - 1}")
        if op.K <= 0.0:
            raise ParameterError("K", op.K, "> 0 (the free ring, K = 0, moves rigidly)")
        t = np.mod(as_float_array("theta", theta), 2.0 * np.pi)
        residues = op._residues
        if residues is None:
            # a double root (e.g. a tension group S = 2 sqrt(K)): the mean of two neighbouring
            # operators is within the square of the perturbation
            above, below = (replace(cast(Any, op), K=op.K * f) for f in (1.0 + 1e-6, 1.0 - 1e-6))
            return 0.5 * (above.green_function(t, order) + below.green_function(t, order))
        roots, slope = residues
        return periodic_green_function(roots, slope, op.derivative_coefficients[-1], t, order)

    @cached_property
    def _residues(self) -> tuple[ComplexArray, ComplexArray] | None:
        """The characteristic roots and ``P'`` there; None when two roots coincide."""
        roots = self.characteristic_roots()
        if confluent(roots):
            return None
        slope = sum(
            k * c * roots ** (k - 1) for k, c in enumerate(self.derivative_coefficients) if k
        )
        return roots, np.asarray(slope, dtype=complex)
