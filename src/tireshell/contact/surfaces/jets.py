"""Taylor jets: exact derivatives of the closed-form surfaces.

A jet holds the Taylor coefficients ``c_k`` (``k = 0..n``) of a function at a point; arithmetic
on jets gives exact derivatives ``f^(k) = k! c_k``.  That is enough for the gap functions of the
flat road and the drum, whose derivatives the report's criterion and the semi-analytic contact
solution need to fourth order.

References
----------
.. [1] Griewank, A. and Walther, A., "Evaluating Derivatives", 2nd ed., SIAM, 2008, Ch. 13
   (Taylor arithmetic).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

__all__ = ["jet_cos_sin", "jet_div", "jet_mul", "jet_sqrt", "jet_to_derivatives"]

FloatArray = NDArray[np.float64]


def jet_mul(x: FloatArray, y: FloatArray) -> FloatArray:
    """Jet of the product ``x y`` (rows: Taylor coefficients).

    Parameters
    ----------
    x, y : ndarray
        Jets of the factors, broadcastable, each of shape ``(n + 1, ...)``: row ``k`` is the
        coefficient ``c_k``, the trailing axes the points.

    Returns
    -------
    ndarray
        Jet of ``x y`` to the same order (unit of ``x`` times unit of ``y``).

    Examples
    --------
    >>> jet_mul(np.array([1.0, 1.0]), np.array([1.0, 1.0]))  # (1 + t)^2 = 1 + 2t + ...
    array([1., 2.])
    """
    out = np.zeros(np.broadcast_shapes(x.shape, y.shape))
    for k in range(len(out)):
        out[k] = sum((x[j] * y[k - j] for j in range(k + 1)), np.zeros(out.shape[1:]))
    return out


def jet_sqrt(x: FloatArray) -> FloatArray:
    """Jet of ``sqrt(x)`` (``x[0] > 0``).

    Parameters
    ----------
    x : ndarray
        Jet of the argument, shape ``(n + 1, ...)``: row ``k`` is the coefficient ``c_k``, the
        trailing axes the points; ``x[0] > 0``.

    Returns
    -------
    ndarray
        Jet of ``sqrt(x)``, same shape (square root of the unit of ``x``).

    Examples
    --------
    >>> jet_sqrt(np.array([4.0, 4.0, 0.0]))  # sqrt(4 + 4t) = 2 + t - t^2/4 + ...
    array([ 2.  ,  1.  , -0.25])
    """
    y = np.zeros_like(x)
    y[0] = np.sqrt(x[0])
    for k in range(1, len(x)):
        y[k] = (x[k] - sum((y[j] * y[k - j] for j in range(1, k)), np.zeros(x.shape[1:]))) / (
            2.0 * y[0]
        )
    return y


def jet_div(x: FloatArray, y: FloatArray) -> FloatArray:
    """Jet of ``x / y`` (``y[0] != 0``).

    Parameters
    ----------
    x, y : ndarray
        Jets of the numerator and denominator, broadcastable, each of shape ``(n + 1, ...)``:
        row ``k`` is the coefficient ``c_k``, the trailing axes the points; ``y[0] != 0``.

    Returns
    -------
    ndarray
        Jet of ``x / y`` to the same order (unit of ``x`` over unit of ``y``).

    Examples
    --------
    >>> jet_div(np.array([1.0, 0.0, 0.0]), np.array([1.0, -1.0, 0.0]))  # 1/(1 - t)
    array([1., 1., 1.])
    """
    z = np.zeros(np.broadcast_shapes(x.shape, y.shape))
    for k in range(len(z)):
        z[k] = (x[k] - sum((z[j] * y[k - j] for j in range(k)), np.zeros(z.shape[1:]))) / y[0]
    return z


def jet_cos_sin(theta: FloatArray, order: int) -> tuple[FloatArray, FloatArray]:
    """Jets of ``cos`` and ``sin`` at ``theta`` up to ``order``.

    Parameters
    ----------
    theta : ndarray
        Angles at which to expand [rad], any shape.
    order : int
        Highest Taylor coefficient ``n``, >= 0.

    Returns
    -------
    cos_jet, sin_jet : ndarray
        Jets of ``cos`` and ``sin`` in powers of the angle increment [rad], each of shape
        ``(order + 1,) + theta.shape`` (row ``k``: ``c_k`` [rad^-k]).

    Examples
    --------
    >>> c, s = jet_cos_sin(np.array(0.0), 2)
    >>> c.tolist(), s.tolist()
    ([1.0, -0.0, -0.5], [0.0, 1.0, -0.0])
    """
    c, s = np.cos(theta), np.sin(theta)
    cycle_c = [c, -s, -c, s]
    cycle_s = [s, c, -s, -c]
    fact = [math.factorial(k) for k in range(order + 1)]
    jc = np.stack([cycle_c[k % 4] / fact[k] for k in range(order + 1)])
    js = np.stack([cycle_s[k % 4] / fact[k] for k in range(order + 1)])
    return jc, js


def jet_to_derivatives(jet: FloatArray) -> FloatArray:
    """Derivatives ``f^(k) = k! c_k`` from a jet.

    Parameters
    ----------
    jet : ndarray
        Taylor coefficients, shape ``(n + 1, ...)``: row ``k`` is the coefficient ``c_k``, the
        trailing axes the points.

    Returns
    -------
    ndarray
        Derivatives ``f^(k)``, same shape (row ``k``: unit of ``f`` per [rad]^k when the jet is
        in ``theta``).

    Examples
    --------
    >>> jet_to_derivatives(np.array([1.0, 1.0, 0.5]))  # exp at 0
    array([1., 1., 1.])
    """
    fact = np.array([math.factorial(k) for k in range(jet.shape[0])], dtype=float)
    return jet * fact.reshape((-1,) + (1,) * (jet.ndim - 1))
