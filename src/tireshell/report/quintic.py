"""Eq. (16) as a polynomial in ``s = sec(theta)``, and its solution.

The band operator is ``L = E(u)`` with ``u = -d^2/dtheta^2 - 1``
(:class:`~tireshell.band.operator.BandOperator`), and ``d^2/dtheta^2`` maps powers of
``s = sec(theta)`` to powers of ``s`` (``(s^n)'' = n (n + 1) s^(n+2) - n^2 s^n``), so on the
flat-road shape ``zeta = 1 - cos(theta0) sec(theta)`` (Eq. 13) the pressure of Eq. (12) is

    q = E(-1) - cos(theta0) M(s),        M(s) = E(u)[sec],

and Eq. (16), ``q = 0``, is a polynomial equation in ``s``: for Eq. (12) the quintic
``cos(theta0) (24 s^5 - 16 s^3 + K s) = 1 + K``.  In ``v = s - 1`` it reads
``Q(v) = (r M(1) - (M(1) - E(-1)))/(1 - r)`` with ``r = H/a`` and ``Q(v) = M(1 + v) - M(1)``,
all of whose coefficients are positive for Eq. (12): Newton's method from an upper bound
converges monotonically.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (12)-(16).
.. [2] Dekker, T. J., "A floating-point technique for extending the available precision",
   Numer. Math. 18 (1971) 224-242 (the error-free sums and products of the threshold test).
"""

from __future__ import annotations

from collections.abc import Iterable
from math import comb
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..band.operator import BandOperator
from ..common.errors import ParameterError

__all__ = ["flat_road_polynomial", "solve_quintic", "taylor_at_one", "threshold_excess"]

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

_SPLIT = 134217729.0  # 2**27 + 1, Dekker's splitting constant for double precision
_NEWTON_MAX_ITERATIONS = 100


def flat_road_polynomial(operator: BandOperator) -> tuple[Any, list[Any]]:
    """The pressure (12) on the flat-road shape as a polynomial in ``s = sec(theta)``.

    ``q = E(-1) - cos(theta0) M(s)``; returns ``E(-1)`` and the coefficients of ``M``, lowest
    power first, each a number or an array broadcasting like ``K`` (see the module docstring).

    Parameters
    ----------
    operator : BandOperator
        A symmetric band operator (``K`` may be an array).

    Returns
    -------
    (float or ndarray, list)
        ``E(-1)`` and the coefficients ``M_n``.

    Examples
    --------
    >>> constant, m = flat_road_polynomial(BandOperator(336.0))
    >>> float(constant), [float(c) for c in m]
    (337.0, [0.0, 336.0, 0.0, -16.0, 0.0, 24.0])
    """
    if not operator.is_symmetric:
        raise ParameterError("operator", "with odd derivatives", "symmetric on the flat road")
    powers = _u_powers_of_secant(len(operator.even))
    terms = [(e, powers[j]) for j, e in enumerate(operator.even) if np.any(np.asarray(e) != 0)]
    m = [_sum(e * float(p[n]) for e, p in terms if p[n]) for n in range(powers[0].size)]
    constant = _sum(e * (-1.0) ** j for j, e in enumerate(operator.even))
    return constant, m


def _sum(terms: Iterable[Any]) -> Any:
    """Sum of numbers and arrays; 0.0 when empty (keeps scalars scalar)."""
    total: Any = 0.0
    for t in terms:
        total = total + t  # type: ignore[operator]
    return total


def _u_powers_of_secant(count: int) -> list[FloatArray]:
    """``u^j[sec]`` for ``j < count``, as coefficient rows in powers of ``s = sec(theta)``."""
    length = 2 * count  # u raises the degree by two
    n = np.arange(length, dtype=float)

    def second(p: FloatArray) -> FloatArray:  # d^2/dtheta^2 of sum p_n s^n
        out = -(n**2) * p
        out[2:] += (n * (n + 1.0) * p)[:-2]
        return out

    first = np.zeros(length)
    first[1] = 1.0
    powers = [first]
    for _ in range(1, count):
        powers.append(-second(powers[-1]) - powers[-1])
    return powers


def taylor_at_one(m: list[Any]) -> list[Any]:
    """Coefficients of ``M(1 + v)`` in ``v`` from those of ``M(s)`` (lowest first).

    Parameters
    ----------
    m : list
        Coefficients of a polynomial in ``s``, numbers or arrays.

    Returns
    -------
    list
        Coefficients of the same polynomial in ``v = s - 1``.

    Examples
    --------
    >>> [float(c) for c in taylor_at_one([0.0, 336.0, 0.0, -16.0, 0.0, 24.0])]
    [344.0, 408.0, 192.0, 224.0, 120.0, 24.0]
    """
    degree = len(m)
    nonzero = [i for i in range(degree) if np.any(np.asarray(m[i]) != 0)]
    return [_sum(comb(i, j) * m[i] for i in nonzero if i >= j) for j in range(degree)]


def _two_sum(a: FloatArray, b: FloatArray) -> tuple[FloatArray, FloatArray]:
    s = a + b
    bb = s - a
    return s, (a - (s - bb)) + (b - bb)


def _two_product(a: FloatArray, b: FloatArray) -> tuple[FloatArray, FloatArray]:
    p = a * b
    ca, cb = _SPLIT * a, _SPLIT * b
    ah, bh = ca - (ca - a), cb - (cb - b)
    al, bl = a - ah, b - bh
    return p, ((ah * bh - p) + ah * bl + al * bh) + al * bl


def threshold_excess(r: FloatArray, op: BandOperator) -> FloatArray:
    """``r M(1) - (M(1) - E(-1))`` (``(8 + K) r - 7`` for Eq. 12), its sign exact.

    ``M`` and ``E(-1)`` are linear in the coefficients ``e_j`` of ``E``; each ``e_j`` adds
    ``e_j (r A_j - B_j)`` with ``A_j = u^j[sec](1)`` and ``B_j = A_j - (-1)^j`` (small
    integers; ``B_0 = 0``).  Summed in floating point first; where the terms cancel by more
    than half (towards the threshold, where the sign and the relative accuracy of the sum
    matter) the products and sums are formed error-free.

    Parameters
    ----------
    r : ndarray
        Deflection ratios ``H/a`` [-].
    op : BandOperator
        The band operator (``K`` broadcasting with ``r``).

    Returns
    -------
    ndarray
        The excess [-]; Eq. (16) has a root exactly where it is positive.

    Examples
    --------
    Exactly at the threshold ``7/(K + 8)`` (representable for ``K + 8 = 56``):

    >>> float(threshold_excess(np.array(0.125), BandOperator(48.0)))
    0.0
    """
    powers = _u_powers_of_secant(len(op.even))
    terms = [
        (np.asarray(e, dtype=float), float(powers[j].sum()), float(powers[j].sum()) - (-1.0) ** j)
        for j, e in enumerate(op.even)
        if not (np.ndim(e) == 0 and e == 0.0)
    ]
    total: FloatArray = np.asarray(sum(e * (a * r - b) for e, a, b in terms), dtype=float)
    size = sum(np.abs(e) * (np.abs(a) * r + np.abs(b)) for e, a, b in terms)
    near = np.abs(total) <= 0.5 * size
    if np.any(near):
        total = np.array(np.broadcast_to(total, r.shape))
        total[near] = _exact_excess(r[near], [(_at(e, near), a, b) for e, a, b in terms])
    return total


def _at(e: FloatArray, where: BoolArray) -> FloatArray:
    return e if e.ndim == 0 else np.broadcast_to(e, where.shape)[where]


def _exact_excess(r: FloatArray, terms: list[tuple[FloatArray, float, float]]) -> FloatArray:
    """``sum_j e_j (r A_j - B_j)`` with error-free products and sums (Dekker)."""
    total, error = np.zeros_like(r), np.zeros_like(r)
    for e, a, b in terms:
        p, dp = _two_product(np.broadcast_to(e * a, r.shape), r)
        total, ds = _two_sum(total, p)
        error += dp + ds
        if b:
            total, ds = _two_sum(total, np.broadcast_to(-e * b, r.shape))
            error += ds
    return total + error


def solve_quintic(rhs: FloatArray, q: list[Any]) -> FloatArray:
    """Positive root of ``Q(v) = sum_j q[j] v^j = rhs`` (``q[0] = 0``, all ``q[j] > 0``).

    Each ``q[j]`` is a number or an array aligned with ``rhs``.  Newton's method on a convex
    increasing function, started right of its root (each term ``q[j] v^j`` alone reaching
    ``rhs`` bounds the root from above; the least bound is taken), decreases monotonically
    onto it; the whole array is stepped in place until the largest relative step is a few
    ulps.

    Parameters
    ----------
    rhs : ndarray
        Right-hand sides, positive [-].
    q : list
        Coefficients ``q[1..d]`` of ``Q`` (``q[0]`` unused), each positive.

    Returns
    -------
    ndarray
        The roots ``v = sec(theta) - 1`` [-].

    Examples
    --------
    >>> round(float(solve_quintic(np.array([3.0]), [0.0, 1.0, 1.0])[0]), 12)  # v + v^2 = 3
    1.302775637732
    """
    rhs = np.asarray(rhs, dtype=float)
    _check_positive_coefficients(rhs, q)
    if rhs.size == 0:
        return np.zeros(rhs.shape)
    degree = len(q) - 1
    with np.errstate(all="ignore"):  # a root beyond the float range shows as inf, checked
        v = _newton(rhs, q, degree)
    if not np.all(np.isfinite(v)):  # Q overflowed near the root
        i = int(np.flatnonzero(~np.isfinite(v.ravel()))[0])
        raise ParameterError("rhs", float(rhs.ravel()[i]), "small enough that Q is finite")
    return v


def _newton(rhs: FloatArray, q: list[Any], degree: int) -> FloatArray:
    """Newton's method for :func:`solve_quintic`, from the least upper bound of the root."""
    top = q[degree]
    # each term alone reaching rhs bounds the root from above: start at the least such bound,
    # formed in logarithms, where every term of Q is at most rhs (so Q and Q' stay finite)
    log_rhs = np.log(rhs)
    v = np.exp(np.min([(log_rhs - np.log(q[j])) / j for j in range(1, degree + 1)], axis=0))
    value, slope = np.empty_like(v), np.empty_like(v)
    tolerance = 4.0 * np.finfo(float).eps
    for _ in range(_NEWTON_MAX_ITERATIONS):
        np.multiply(top, v, out=value)  # type: ignore[call-overload]
        slope[...] = degree * top  # type: ignore[operator]
        for j in range(degree - 1, 0, -1):
            value += q[j]  # type: ignore[misc]
            value *= v
            slope *= v
            slope += j * q[j]  # type: ignore[operator]
        value -= rhs
        value /= slope  # the Newton step, >= 0 up to rounding
        v -= value
        np.divide(value, v, out=value, where=v > 0.0)  # relative step (0 where v underflows)
        if not np.max(np.where(np.isfinite(v), value, 0.0), initial=0.0) > tolerance:
            return v
    raise RuntimeError("Eq. (16) Newton iteration did not converge; please report this input")


def _check_positive_coefficients(rhs: FloatArray, q: list[Any]) -> None:
    """The start and the monotone descent need ``rhs > 0`` and every ``q[j] > 0``."""
    if len(q) < 2:
        raise ParameterError("q", q, "coefficients q[0..d] with degree d >= 1")
    for name, value in [("rhs", rhs)] + [(f"q[{j}]", c) for j, c in enumerate(q) if j]:
        try:
            value = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            raise ParameterError(name, value, "a number or an array of numbers") from None
        if value.size and not _fits(value.shape, rhs.shape):
            raise ParameterError(
                name, f"shape {value.shape}", f"a number or rhs's shape {rhs.shape}"
            )
        if rhs.size == 0:
            continue
        if not (np.min(value) > 0.0 and np.max(value) < np.inf):  # a NaN fails both
            values = np.ravel(value)
            shown = float(values[np.flatnonzero(~((values > 0.0) & (values < np.inf)))[0]])
            raise ParameterError(name, shown, "finite and > 0")


def _fits(shape: tuple[int, ...], target: tuple[int, ...]) -> bool:
    """Whether an array of ``shape`` broadcasts to ``target`` without enlarging it."""
    try:
        return np.broadcast_shapes(shape, target) == target
    except ValueError:
        return False
