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

from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = ["CONFLUENT", "confluent", "periodic_green_function", "symmetric_arc_basis"]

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
