"""Polynomials in an operator, evaluated by Horner's rule, and the stencils they make.

The band operator is a polynomial ``E(u) + O(u) D`` in ``u = -d^2/dtheta^2 - 1``
(:mod:`tireshell.band.operator`); these helpers evaluate such polynomials on numbers, on
operators given as callables, on coefficient lists and on centred difference kernels, so that
every form of the operator comes from the same coefficients.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "add",
    "centred_sum",
    "horner",
    "horner_apply",
    "kernel_polynomial",
    "mul",
    "periodic_convolve",
    "polynomial_in",
]

FloatArray = NDArray[np.float64]
Coefficient = Any  # a float, or an array of them for vectorised scalar kernels


def periodic_convolve(values: FloatArray, kernel: FloatArray) -> FloatArray:
    """``sum_j kernel[j] values[i + j - q]`` on a periodic last axis (a centred kernel).

    Parameters
    ----------
    values : ndarray
        Samples on a uniform periodic grid (last axis), any unit.
    kernel : ndarray
        Weights for the offsets ``-q..q``, ``q = (kernel.size - 1) // 2`` (odd length), e.g. a
        finite-difference stencil (unit of the result per unit of ``values``).

    Returns
    -------
    ndarray
        The periodic convolution, same shape as ``values`` (unit of ``values`` times that of
        ``kernel``).

    Examples
    --------
    >>> periodic_convolve(np.array([1.0, 2.0, 3.0, 4.0]), np.array([0.0, 0.0, 1.0]))
    array([2., 3., 4., 1.])
    """
    reach = (kernel.size - 1) // 2
    out = np.zeros_like(values)
    for j, weight in enumerate(kernel):
        if weight:
            out = out + weight * np.roll(values, reach - j, axis=-1)
    return out


def horner(coefficients: Sequence[Coefficient], x: Any) -> Any:
    """``sum_j c_j x^j`` by Horner's rule.

    Parameters
    ----------
    coefficients : sequence
        ``c_j``, lowest power first (numbers or arrays).
    x : float or ndarray
        The argument.

    Returns
    -------
    float or ndarray
        The value.

    Examples
    --------
    >>> horner([1.0, 0.0, 1.0], 3.0)  # 1 + x^2
    10.0
    """
    out: Any = np.zeros_like(np.asarray(x, dtype=float)) if not coefficients else 0.0
    for c in reversed(coefficients):
        out = out * x + c
    return out


def horner_apply(u: Callable[[Any], Any], coefficients: Sequence[Coefficient], v: Any) -> Any:
    """``P(u)[v] = sum_j c_j u^j[v]`` for an operator ``u`` (a callable), by Horner's rule.

    Parameters
    ----------
    u : callable
        The operator, in the representation of ``v``.
    coefficients : sequence
        ``c_j``, lowest power first.
    v : object
        What ``u`` acts on (anything that adds and scales).

    Returns
    -------
    object
        ``P(u)[v]``.

    Examples
    --------
    >>> horner_apply(lambda x: 2.0 * x, [1.0, 0.0, 1.0], 1.0)  # (1 + u^2)[1] with u = 2
    5.0
    """
    out: Any = 0.0 * v
    for c in reversed(coefficients):
        out = u(out) + c * v
    return out


def add(p: Sequence[Coefficient], q: Sequence[Coefficient]) -> list[Coefficient]:
    """Sum of two polynomials (coefficient lists, lowest power first).

    Parameters
    ----------
    p, q : sequence
        The coefficients.

    Returns
    -------
    list
        The coefficients of ``p + q``.

    Examples
    --------
    >>> add([1.0], [0.0, 2.0])
    [1.0, 2.0]
    """
    n = max(len(p), len(q))
    return [(p[i] if i < len(p) else 0.0) + (q[i] if i < len(q) else 0.0) for i in range(n)]


def mul(p: Sequence[Coefficient], q: Sequence[Coefficient]) -> list[Coefficient]:
    """Product of two polynomials (coefficient lists, lowest power first).

    Parameters
    ----------
    p, q : sequence
        The coefficients.

    Returns
    -------
    list
        The coefficients of ``p q``.

    Examples
    --------
    >>> mul([1.0, 1.0], [1.0, 1.0])
    [1.0, 2.0, 1.0]
    """
    out: list[Coefficient] = [0.0] * (len(p) + len(q) - 1)
    for i, a in enumerate(p):
        for j, b in enumerate(q):
            out[i + j] = out[i + j] + a * b
    return out


def polynomial_in(
    u: Sequence[float], coefficients: Sequence[Coefficient], start: Sequence[float]
) -> list[Coefficient]:
    """``sum_j coefficients[j] u^j start`` as a polynomial in ``D`` (lists, lowest first).

    Parameters
    ----------
    u : sequence of float
        ``u`` as a polynomial in ``D`` (``-1 - D^2`` is ``(-1, 0, -1)``).
    coefficients : sequence
        The coefficients of the polynomial in ``u``.
    start : sequence of float
        The factor applied first (``(1,)``, or ``(0, 1)`` for ``D``).

    Returns
    -------
    list
        Coefficients in powers of ``D``.

    Examples
    --------
    >>> polynomial_in((-1.0, 0.0, -1.0), (3.0, 0.0, 1.0), (1.0,))  # 3 + (1 + D^2)^2
    [4.0, 0.0, 2.0, 0.0, 1.0]
    """
    total: list[Coefficient] = [0.0]
    power: list[Coefficient] = list(start)
    for c in coefficients:
        total = add(total, [c * p for p in power])
        power = mul(power, u)
    return total


def centred_sum(a: FloatArray, b: FloatArray) -> FloatArray:
    """Sum of two centred kernels of odd lengths.

    Parameters
    ----------
    a, b : ndarray
        Weights of the offsets ``-q..q`` (each its own ``q``).

    Returns
    -------
    ndarray
        The sum, centred, of the longer length.

    Examples
    --------
    >>> centred_sum(np.array([1.0, 1.0, 1.0]), np.array([5.0]))
    array([1., 6., 1.])
    """
    if a.size < b.size:
        a, b = b, a
    pad = (a.size - b.size) // 2
    return a + np.pad(b, pad)


def kernel_polynomial(
    u: FloatArray, coefficients: Sequence[Coefficient], start: FloatArray
) -> FloatArray:
    """Stencil of ``sum_j coefficients[j] u^j start`` (centred kernels, by convolution).

    Parameters
    ----------
    u : ndarray
        The kernel of ``u``.
    coefficients : sequence
        The coefficients of the polynomial in ``u``.
    start : ndarray
        The kernel applied first.

    Returns
    -------
    ndarray
        The centred stencil.

    Examples
    --------
    >>> kernel_polynomial(np.array([1.0, -2.0, 1.0]), [0.0, 0.0, 1.0], np.array([1.0]))
    array([ 1., -4.,  6., -4.,  1.])
    """
    total = np.zeros(1)
    power = start
    for c in coefficients:
        total = centred_sum(total, float(c) * power)
        power = np.convolve(power, u)
    return total
