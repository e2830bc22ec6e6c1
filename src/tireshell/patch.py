"""The report's patch-end criterion on the flat road, Eq. (16).

Inside the patch the band is held on the road shape (13).  The pressure needed to hold it there
follows from Eq. (12):

    q(theta) = pbar/alpha^2 = zeta'''' + 2 zeta'' + (1 + K) zeta,

and the report puts the patch end where ``q`` vanishes (Eq. 16).  With ``s = sec(theta)`` the
derivatives (15) are polynomials in ``s`` (``sec'' = 2 s^3 - s``,
``sec'''' = 24 s^5 - 20 s^3 + s``), so that Eq. (16) is the quintic

    cos(theta0) (24 s^5 - 16 s^3 + K s) = 1 + K.

Writing ``s = 1 + v`` and ``r = H/a = 1 - cos(theta0)`` gives

    Q(v) = (72 + K) v + 192 v^2 + 224 v^3 + 120 v^4 + 24 v^5 = ((8 + K) r - 7) / (1 - r),

whose coefficients are all positive: ``Q`` is increasing and convex on ``v >= 0``, so the root is
unique, exists exactly when ``(8 + K) r > 7``, and Newton's method started from an upper bound
converges monotonically.  The threshold deflection below which Eq. (16) has no root is therefore

    H_min / a = 7 / (K + 8):

below it ``q`` is negative everywhere on the shape (13) (even at the centre), the criterion
predicts no patch, and the band touches the road at one point.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Section IV, Eqs. (12)-(16).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._validation import (
    ParameterError,
    check_deflection,
    check_positive,
    check_range,
    scalar_or_array,
)
from .geometry import contact_shape

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

#: Largest K accepted (a bound on the input range, well past any tire: measured K are in the
#: hundreds); beyond it the band is in the rigid-foundation limit for all practical purposes.
K_MAX = 1.0e12

_SPLIT = 134217729.0  # 2**27 + 1, Dekker's splitting constant for double precision
_NEWTON_MAX_ITERATIONS = 100


def check_K(K: ArrayLike) -> FloatArray:
    """Validate the foundation ratio ``K`` (Eq. 17): finite, ``0 < K <= 1e12``."""
    k = check_positive("K", K)
    return check_range("K", k, 0.0, K_MAX, low_open=True)


def check_deflection_ratio(ratio: ArrayLike) -> FloatArray:
    """Validate the deflection ratio ``H/a``: ``0 <= H/a < 1``."""
    return check_range("deflection_ratio", ratio, 0.0, 1.0, high_open=True)


def interior_pressure(theta: ArrayLike, theta0: ArrayLike, K: ArrayLike) -> float | FloatArray:
    """Pressure holding the band flat, ``q = pbar/alpha^2``: Eq. (12) with (13) and (15).

    ``q = zeta'''' + 2 zeta'' + (1 + K) zeta`` evaluated on the road shape (13); positive
    inward.  Its zero in ``theta`` is the report's patch end, Eq. (16).

    Parameters
    ----------
    theta : array_like
        Angle from the patch centre [rad], ``|theta| < pi/2``.
    theta0 : array_like
        Geometric half-angle [rad] (Eq. 14).
    K : array_like
        Foundation ratio ``kbar/alpha^2`` (Eq. 17) [-].

    Examples
    --------
    At the patch centre ``q = (1 + K)(1 - cos theta0) - 7 cos theta0``:

    >>> t0 = 0.4
    >>> bool(np.isclose(interior_pressure(0.0, t0, 336.0), 337 * (1 - np.cos(t0)) - 7 * np.cos(t0)))
    True
    """
    k = check_K(K)
    zeta = contact_shape(theta, theta0)
    return scalar_or_array(
        contact_shape(theta, theta0, 4)
        + 2.0 * np.asarray(contact_shape(theta, theta0, 2))
        + (1.0 + k) * zeta
    )


def min_deflection_ratio(K: ArrayLike) -> float | FloatArray:
    """Deflection ratio below which Eq. (16) has no root: ``H_min/a = 7/(K + 8)`` [-].

    At ``H = H_min`` the pressure (12) needed at the patch centre is zero; below it the
    pressure is negative everywhere on the shape (13).

    Examples
    --------
    >>> min_deflection_ratio(336.0)
    0.020348837209302327
    """
    k = check_K(K)
    return scalar_or_array(7.0 / (k + 8.0))


def min_deflection(radius: ArrayLike, K: ArrayLike) -> float | FloatArray:
    """Threshold deflection ``H_min = 7 a/(K + 8)`` [m] below which Eq. (16) has no root.

    Examples
    --------
    >>> round(min_deflection(0.35, 336.0), 6)
    0.007122
    """
    a = check_positive("radius", radius)
    return scalar_or_array(a * np.asarray(min_deflection_ratio(K)))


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


def _excess_over_threshold(r: FloatArray, k: FloatArray) -> FloatArray:
    """``(8 + K) r - 7`` summed without cancellation (error-free transformations)."""
    p, e = _two_product(k, r)
    s1, e1 = _two_sum(8.0 * r, np.full_like(r, -7.0))
    s2, e2 = _two_sum(s1, p)
    return s2 + (e1 + e2 + e)


def _q_poly(v: FloatArray, k: FloatArray) -> tuple[FloatArray, FloatArray]:
    """``Q(v)`` and ``Q'(v)`` by Horner's rule."""
    q = v * ((72.0 + k) + v * (192.0 + v * (224.0 + v * (120.0 + 24.0 * v))))
    dq = (72.0 + k) + v * (384.0 + v * (672.0 + v * (480.0 + 120.0 * v)))
    return q, dq


def _solve_v(rhs: FloatArray, k: FloatArray) -> FloatArray:
    """Positive root of ``Q(v) = rhs`` for ``rhs > 0`` by monotone Newton iteration."""
    # Each term of Q is positive, so both bounds lie right of the root; Newton on a convex
    # increasing function started right of its root decreases monotonically onto it.
    v = np.minimum(rhs / (72.0 + k), np.power(rhs / 24.0, 0.2))
    active = np.ones(v.shape, dtype=bool)
    for _ in range(_NEWTON_MAX_ITERATIONS):
        q, dq = _q_poly(v[active], k[active])
        step = (q - rhs[active]) / dq
        v_new = v[active] - step
        done = ~(step > 4.0 * np.finfo(float).eps * v_new)
        v[active] = v_new
        idx = np.flatnonzero(active)
        active[idx[done]] = False
        if not active.any():
            return v
    raise RuntimeError("Eq. (16) Newton iteration did not converge; please report this input")


@dataclass(frozen=True)
class PatchEnd:
    """Solution of the report's patch-end criterion, Eq. (16).

    Attributes
    ----------
    deflection_ratio : float or ndarray
        ``H/a`` [-].
    K : float or ndarray
        Foundation ratio (Eq. 17) [-].
    theta0 : float or ndarray
        Geometric half-angle (Eq. 14) [rad].
    half_angle : float or ndarray
        Angle of the patch end from the patch centre [rad]; 0 where ``has_patch`` is False.
    has_patch : bool or ndarray
        Whether Eq. (16) has a root, i.e. ``H/a > 7/(K + 8)``.
    """

    deflection_ratio: float | FloatArray
    K: float | FloatArray
    theta0: float | FloatArray
    half_angle: float | FloatArray
    has_patch: bool | BoolArray

    @property
    def min_deflection_ratio(self) -> float | FloatArray:
        """Threshold ``H_min/a = 7/(K + 8)`` below which there is no root [-]."""
        return min_deflection_ratio(self.K)

    def patch_length(self, radius: ArrayLike) -> float | FloatArray:
        """Patch length on the road, ``2 a cos(theta0) tan(half_angle)`` [m]."""
        a = check_positive("radius", radius)
        c0 = 1.0 - np.asarray(self.deflection_ratio)
        return scalar_or_array(2.0 * a * c0 * np.tan(np.asarray(self.half_angle)))

    def geometric_length(self, radius: ArrayLike) -> float | FloatArray:
        """Chord of the undeformed circle, ``2 a sin(theta0)`` [m]."""
        a = check_positive("radius", radius)
        return scalar_or_array(2.0 * a * np.sin(np.asarray(self.theta0)))


def report_patch_end(deflection_ratio: ArrayLike, K: ArrayLike) -> PatchEnd:
    """Patch end on the flat road by the report's criterion, Eq. (16), vectorised.

    Solves ``q(theta) = 0`` (Eq. 16) for ``theta`` in ``(0, theta0)`` as the quintic in
    ``sec(theta)`` described in the module docstring; the result is accurate to about 1e-15 rad
    (absolute) for every valid input.

    Parameters
    ----------
    deflection_ratio : array_like
        ``H/a`` [-], ``0 <= H/a < 1``.
    K : array_like
        Foundation ratio ``kbar/alpha^2`` (Eq. 17) [-], broadcast against ``deflection_ratio``.

    Returns
    -------
    PatchEnd
        ``half_angle`` is 0 and ``has_patch`` False where ``H/a <= 7/(K + 8)``.

    Examples
    --------
    >>> end = report_patch_end(1.0 / 14.0, 336.0)
    >>> bool(end.has_patch), round(end.half_angle, 10)
    (True, 0.2956641974)
    >>> report_patch_end(0.01, 336.0).has_patch
    False
    """
    r0 = check_deflection_ratio(deflection_ratio)
    k0 = check_K(K)
    r, k = (np.array(x, dtype=float) for x in np.broadcast_arrays(r0, k0))
    excess = _excess_over_threshold(r, k)
    has_patch = excess > 0.0
    v = np.zeros(r.shape)
    if np.any(has_patch):
        rhs = excess[has_patch] / (1.0 - r[has_patch])
        v[has_patch] = _solve_v(rhs, k[has_patch])
    # sec(theta) = 1 + v  =>  sin^2(theta/2) = v / (2 (1 + v)), well conditioned at small theta
    half_angle = 2.0 * np.arcsin(np.sqrt(v / (2.0 * (1.0 + v))))
    theta0 = 2.0 * np.arcsin(np.sqrt(r / 2.0))
    return PatchEnd(
        deflection_ratio=scalar_or_array(r),
        K=scalar_or_array(k),
        theta0=scalar_or_array(theta0),
        half_angle=scalar_or_array(half_angle),
        has_patch=bool(has_patch) if has_patch.ndim == 0 else has_patch,
    )


def report_patch_length(
    deflection: ArrayLike, radius: ArrayLike, K: ArrayLike
) -> float | FloatArray:
    """Patch length on the flat road by Eq. (16), ``2 a cos(theta0) tan(theta_end)`` [m].

    Zero where the deflection is below the threshold ``7 a/(K + 8)`` (no root).

    Parameters
    ----------
    deflection : array_like
        Tire deflection ``H`` [m], ``0 <= H < a``.
    radius : array_like
        Band radius ``a`` [m].
    K : array_like
        Foundation ratio (Eq. 17) [-].

    Examples
    --------
    >>> round(report_patch_length(1.0, 14.0, 336.0), 6)
    7.919389
    """
    a = check_positive("radius", radius)
    h = check_deflection("deflection", deflection, a)
    return report_patch_end(h / a, K).patch_length(a)


__all__ = [
    "K_MAX",
    "ParameterError",
    "PatchEnd",
    "check_K",
    "check_deflection_ratio",
    "interior_pressure",
    "min_deflection",
    "min_deflection_ratio",
    "report_patch_end",
    "report_patch_length",
]
