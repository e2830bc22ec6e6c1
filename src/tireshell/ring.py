"""Closed forms of the static ring operator of Eq. (12).

``L[zeta] = zeta'''' + 2 zeta'' + (1 + K) zeta`` has the characteristic roots
``lambda = +-(p +- i r)`` with ``p^2 = (sqrt(1 + K) - 1)/2`` and ``r^2 = (sqrt(1 + K) + 1)/2``,
so the unloaded band between two points is a combination of ``exp(-+p x) cos(r x)`` and
``exp(-+p x) sin(r x)``.  Written as decaying waves from both ends of a free arc, the forms stay
finite for any ``K``.  On the whole circle the operator is diagonal in Fourier modes:
``L[cos(m theta)] = ((m^2 - 1)^2 + K) cos(m theta)``.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eq. (12).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .patch import check_K

FloatArray = NDArray[np.float64]


def decay_rate(K: float) -> complex:
    """``kappa = p - i r``: ``exp(-kappa x) = exp(-p x)(cos r x + i sin r x)`` solves ``L = 0``.

    Examples
    --------
    >>> k = decay_rate(3.0)
    >>> round(k.real ** 2, 12), round(k.imag ** 2, 12)
    (0.5, 1.5)
    """
    root = np.sqrt(1.0 + K)
    return complex(np.sqrt(0.5 * (root - 1.0)), -np.sqrt(0.5 * (root + 1.0)))


def free_arc_basis(
    x: ArrayLike, length: ArrayLike, K: float, order: int
) -> tuple[FloatArray, FloatArray]:
    """``order``-th derivatives of the two solutions of ``L = 0`` symmetric on a free arc.

    The arc runs over ``0 <= x <= length``; both functions are symmetric about ``x = length/2``:
    ``f = Re/Im[exp(-kappa x) + exp(-kappa (length - x))]``.

    Returns
    -------
    tuple of ndarray
        ``(f1^(order)(x), f2^(order)(x))``.
    """
    k = decay_rate(K)
    xs = np.asarray(x, dtype=float)
    value = (-k) ** order * np.exp(-k * xs) + k**order * np.exp(-k * (np.asarray(length) - xs))
    return value.real, value.imag


def green_function(theta: ArrayLike, K: float, order: int = 0) -> FloatArray:
    """Band deflection under a unit line load at ``theta = 0`` (Eq. 12), or a derivative.

    ``G`` solves ``L[G] = delta(theta)`` on the circle: ``G = (1/2 pi) sum_m e^{i m theta} /
    ((m^2 - 1)^2 + K)``, evaluated here in closed form.

    Parameters
    ----------
    theta : array_like
        Angle from the load [rad]; any real value (periodic).
    K : float
        Foundation ratio (Eq. 17) [-].
    order : int
        Derivative order 0-3 (the third jumps by 1 across the load).

    Examples
    --------
    >>> m = np.arange(1, 20001)
    >>> series = (1 / 337 + 2 * np.sum(1 / ((m * m - 1.0) ** 2 + 336))) / (2 * np.pi)
    >>> bool(np.isclose(green_function(0.0, 336.0), series, rtol=1e-12))
    True
    """
    k = float(check_K(K))
    t = np.mod(np.asarray(theta, dtype=float), 2.0 * np.pi)
    length = 2.0 * np.pi
    # symmetric about pi with zeta'(0+) = 0 and zeta'''(0+) = 1/2
    m = np.array([free_arc_basis(0.0, length, k, 1), free_arc_basis(0.0, length, k, 3)])
    c = np.linalg.solve(m, [0.0, 0.5])
    f1, f2 = free_arc_basis(t, length, k, order)
    out = c[0] * f1 + c[1] * f2
    if order % 2 == 1:  # odd derivatives change sign across theta = 0 (mod 2 pi)
        out = np.where(t == 0.0, 0.0, out)
    return out


def fd_symbol(nodes: int, K: float) -> FloatArray:
    """Eigenvalues of the second-order finite-difference form of ``L`` on ``nodes`` points.

    ``(sigma_m - 1)^2 + K`` with ``sigma_m = (4/h^2) sin^2(m h/2)``, for the ``rfft`` modes
    ``m = 0..nodes/2``; they tend to ``(m^2 - 1)^2 + K`` as ``h -> 0``.
    """
    h = 2.0 * np.pi / nodes
    m = np.fft.rfftfreq(nodes, d=1.0 / nodes)
    sigma = (4.0 / h**2) * np.sin(0.5 * m * h) ** 2
    return (sigma - 1.0) ** 2 + K
