"""Flat-road geometry of the band: Eqs. (13)-(15) of the report.

Angles ``theta`` are measured from the centre of the contact patch.  A band that conforms to the
road inside the patch has the dimensionless radial deflection ``zeta = 1 - cos(theta0)/cos(theta)``
(Eq. 13), where ``theta0`` is the half-angle of the geometric intersection of the undeformed
circle with the road, ``H = a (1 - cos theta0)`` (Eq. 14).

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Section IV, Eqs. (13)-(15).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._validation import (
    ParameterError,
    check_deflection,
    check_positive,
    check_range,
    scalar_or_array,
)

FloatArray = NDArray[np.float64]

HALF_PI = 0.5 * np.pi


def theta0_from_deflection(deflection: ArrayLike, radius: ArrayLike) -> float | FloatArray:
    """Half-angle of the geometric intersection, from ``H = a (1 - cos theta0)``, Eq. (14) [rad].

    Computed as ``2 asin(sqrt(H / 2a))``, which keeps full relative accuracy at small ``H``.

    Parameters
    ----------
    deflection : array_like
        Tire deflection ``H`` [m], ``0 <= H < a``.
    radius : array_like
        Band radius ``a`` [m].

    Examples
    --------
    >>> round(theta0_from_deflection(1.0, 14.0), 12)
    0.380251206693
    """
    a = check_positive("radius", radius)
    h = check_deflection("deflection", deflection, a)
    return scalar_or_array(2.0 * np.arcsin(np.sqrt(h / (2.0 * a))))


def deflection_from_theta0(theta0: ArrayLike, radius: ArrayLike) -> float | FloatArray:
    """Tire deflection ``H = a (1 - cos theta0) = 2 a sin^2(theta0/2)``, Eq. (14) [m].

    Examples
    --------
    >>> round(deflection_from_theta0(0.380251206693, 14.0), 9)
    1.0
    """
    a = check_positive("radius", radius)
    t0 = check_range("theta0", theta0, 0.0, HALF_PI, high_open=True)
    return scalar_or_array(2.0 * a * np.sin(0.5 * t0) ** 2)


def _check_theta(theta: ArrayLike) -> FloatArray:
    return check_range("theta", theta, -HALF_PI, HALF_PI, low_open=True, high_open=True)


def _check_theta0(theta0: ArrayLike) -> FloatArray:
    return check_range("theta0", theta0, 0.0, HALF_PI, high_open=True)


def contact_shape(theta: ArrayLike, theta0: ArrayLike, derivative: int = 0) -> float | FloatArray:
    """Flat-road band deflection ``zeta(theta)`` of Eq. (13) or its derivative, Eq. (15) [-].

    ``zeta = 1 - cos(theta0) sec(theta)``.  With ``s = sin(theta)``, ``c = cos(theta)``:

    * ``zeta'   = -cos(theta0) s / c^2``
    * ``zeta''  = -cos(theta0) (1 + s^2) / c^3``                     (Eq. 15)
    * ``zeta''' = -cos(theta0) s (5 + s^2) / c^4``
    * ``zeta''''= -cos(theta0) (5 + 18 s^2 + s^4) / c^5``             (Eq. 15)

    Parameters
    ----------
    theta : array_like
        Angle from the patch centre [rad], ``|theta| < pi/2``.
    theta0 : array_like
        Geometric half-angle [rad], ``0 <= theta0 < pi/2``.
    derivative : int
        Order of the derivative with respect to ``theta``, 0 to 4.

    Examples
    --------
    >>> contact_shape(0.0, 0.0)
    0.0
    >>> contact_shape(0.0, np.pi / 3, derivative=4)
    -2.5000000000000004
    """
    t = _check_theta(theta)
    t0 = _check_theta0(theta0)
    if derivative not in range(5):
        raise ParameterError("derivative", derivative, "an integer from 0 to 4")
    ratio = 2.0 * np.sin(0.5 * t0) ** 2  # 1 - cos(theta0) = H/a
    return scalar_or_array(shape_derivatives(t, ratio, derivative)[derivative])


def shape_derivatives(
    theta: FloatArray, deflection_ratio: float | FloatArray, order: int
) -> FloatArray:
    """``zeta`` of Eq. (13) and its derivatives up to ``order`` (<= 4), without checks.

    Rows ``k = 0..order`` of the result; ``deflection_ratio = H/a = 1 - cos(theta0)``.
    """
    t = np.asarray(theta, dtype=float)
    r = np.asarray(deflection_ratio, dtype=float)
    s, c = np.sin(t), np.cos(t)
    s2 = s * s
    sec = 1.0 / c
    numerators = (None, s, 1.0 + s2, s * (5.0 + s2), 5.0 + 18.0 * s2 + s2 * s2)
    out = np.empty((order + 1, *np.broadcast_shapes(t.shape, r.shape)))
    # 1 - c0/c = ((1 - c0) - (1 - c)) / c, with 1 - cos x = 2 sin^2(x/2): no cancellation
    out[0] = (r - 2.0 * np.sin(0.5 * t) ** 2) * sec
    for k in range(1, order + 1):
        out[k] = -(1.0 - r) * numerators[k] * sec ** (k + 1)  # type: ignore[operator]
    return out


def footprint_coordinate(
    theta: ArrayLike, theta0: ArrayLike, radius: ArrayLike
) -> float | FloatArray:
    """Road coordinate of the band point at angle ``theta``: ``x = a cos(theta0) tan(theta)`` [m].

    Measured on the road plane from the patch centre (directly below the axle).

    Examples
    --------
    >>> round(footprint_coordinate(np.pi / 4, 0.0, 2.0), 12)
    2.0
    """
    t = _check_theta(theta)
    t0 = _check_theta0(theta0)
    a = check_positive("radius", radius)
    return scalar_or_array(a * np.cos(t0) * np.tan(t))


def geometric_length(deflection: ArrayLike, radius: ArrayLike) -> float | FloatArray:
    """Length of the chord cut by the road on the undeformed circle, ``2 a sin(theta0)`` [m].

    Equals ``2 sqrt(H (2a - H))``.

    Examples
    --------
    >>> geometric_length(1.0, 14.0)
    10.392304845413264
    """
    a = check_positive("radius", radius)
    h = check_deflection("deflection", deflection, a)
    return scalar_or_array(2.0 * np.sqrt(h * (2.0 * a - h)))
