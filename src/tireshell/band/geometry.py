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

from ..common.checks import (
    broadcast_checked,
    check_deflection,
    check_positive,
    check_range,
    check_representable,
    scalar_or_array,
)
from ..common.errors import ParameterError

__all__ = [
    "SECANT_DERIVATIVES",
    "check_theta",
    "check_theta0",
    "contact_shape",
    "deflection_from_theta0",
    "footprint_coordinate",
    "geometric_length",
    "shape_derivatives",
    "theta0_from_deflection",
]

FloatArray = NDArray[np.float64]

HALF_PI = 0.5 * np.pi

#: Even derivatives of ``sec(theta)`` as polynomials in ``s = sec(theta)``, lowest power first:
#: ``sec^(2) = 2 s^3 - s`` and ``sec^(4) = 24 s^5 - 20 s^3 + s``.  With
#: ``zeta = 1 - cos(theta0) sec(theta)`` (Eq. 13) they are Eq. (15) written in ``s``, the form in
#: which Eq. (16) becomes a quintic.  A reference table, used only by the tests: the criterion
#: (:mod:`tireshell.report.quintic`) derives the powers of ``sec`` from the band operator itself.
SECANT_DERIVATIVES: dict[int, tuple[float, ...]] = {
    0: (0.0, 1.0),
    2: (0.0, -1.0, 0.0, 2.0),
    4: (0.0, 1.0, 0.0, -20.0, 0.0, 24.0),
}


def theta0_from_deflection(radius: ArrayLike, deflection: ArrayLike) -> float | FloatArray:
    """Half-angle of the geometric intersection, from ``H = a (1 - cos theta0)``, Eq. (14).

    Computed as ``2 asin(sqrt(H / 2a))``, which keeps full relative accuracy at small ``H``
    (with the square roots taken apart, so that neither ``2a`` overflows nor ``H/a``
    underflows).

    Parameters
    ----------
    radius : array_like
        Band radius ``a`` [m].
    deflection : array_like
        Tire deflection ``H`` [m], ``0 <= H < a``.

    Returns
    -------
    float or ndarray
        ``theta0`` [rad].

    Examples
    --------
    >>> round(theta0_from_deflection(0.3556, 0.0254), 12)
    0.380251206693
    """
    a = check_positive("radius", radius)
    h = check_deflection("deflection", deflection, a)
    return scalar_or_array(2.0 * np.arcsin(np.sqrt(h) / (np.sqrt(2.0) * np.sqrt(a))))


def deflection_from_theta0(radius: ArrayLike, theta0: ArrayLike) -> float | FloatArray:
    """Tire deflection ``H = a (1 - cos theta0) = 2 a sin^2(theta0/2)``, Eq. (14).

    Parameters
    ----------
    radius : array_like
        Band radius ``a`` [m].
    theta0 : array_like
        Half-angle of the geometric intersection [rad], ``0 <= theta0 < pi/2``.

    Returns
    -------
    float or ndarray
        ``H`` [m].

    Examples
    --------
    >>> round(deflection_from_theta0(0.3556, 0.380251206693), 12)
    0.0254
    """
    a, t0 = broadcast_checked(radius=check_positive("radius", radius), theta0=check_theta0(theta0))
    return scalar_or_array(a * (2.0 * np.sin(0.5 * t0) ** 2))  # H < a: no overflow


def check_theta(theta: ArrayLike) -> FloatArray:
    """``theta`` [rad] as a float array, checked to lie on the road side, ``|theta| < pi/2``.

    Parameters
    ----------
    theta : array_like
        Angle from the patch centre [rad].

    Returns
    -------
    ndarray
        ``theta`` as a float array [rad].

    Raises
    ------
    ParameterError
        If ``theta`` is not finite or ``|theta| >= pi/2``.
    """
    return check_range("theta", theta, -HALF_PI, HALF_PI, low_open=True, high_open=True)


def check_theta0(theta0: ArrayLike) -> FloatArray:
    """``theta0`` [rad] as a float array, checked: ``0 <= theta0 < pi/2``.

    Parameters
    ----------
    theta0 : array_like
        Geometric half-angle [rad].

    Returns
    -------
    ndarray
        ``theta0`` as a float array [rad].

    Raises
    ------
    ParameterError
        If ``theta0`` is not finite or outside ``[0, pi/2)``.
    """
    return check_range("theta0", theta0, 0.0, HALF_PI, high_open=True)


def contact_shape(theta0: ArrayLike, theta: ArrayLike, derivative: int = 0) -> float | FloatArray:
    """Flat-road band deflection ``zeta(theta)`` of Eq. (13) or its derivative, Eq. (15) [-].

    ``zeta = 1 - cos(theta0) sec(theta)``.  With ``s = sin(theta)``, ``c = cos(theta)``:

    * ``zeta'   = -cos(theta0) s / c^2``
    * ``zeta''  = -cos(theta0) (1 + s^2) / c^3``                     (Eq. 15)
    * ``zeta''' = -cos(theta0) s (5 + s^2) / c^4``
    * ``zeta''''= -cos(theta0) (5 + 18 s^2 + s^4) / c^5``             (Eq. 15)

    Parameters
    ----------
    theta0 : array_like
        Geometric half-angle [rad], ``0 <= theta0 < pi/2``.
    theta : array_like
        Angle from the patch centre [rad], ``|theta| < pi/2``.
    derivative : int
        Order of the derivative with respect to ``theta``, an integer from 0 to 4.

    Returns
    -------
    float or ndarray
        ``zeta`` or its derivative [-], shaped like ``theta0`` and ``theta`` broadcast.

    Raises
    ------
    ParameterError
        If an angle is out of range, the shapes of ``theta0`` and ``theta`` do not broadcast, or
        ``derivative`` is not an integer from 0 to 4.

    Examples
    --------
    >>> contact_shape(0.0, 0.0)
    0.0
    >>> contact_shape(np.pi / 3, 0.0, derivative=4)
    -2.5000000000000004
    """
    integer = isinstance(derivative, int | np.integer) and not isinstance(derivative, bool)
    if not (integer and 0 <= derivative <= 4):
        raise ParameterError("derivative", derivative, "an integer from 0 to 4")
    t0, t = broadcast_checked(theta0=check_theta0(theta0), theta=check_theta(theta))
    derivative = int(derivative)
    ratio = 2.0 * np.sin(0.5 * t0) ** 2  # 1 - cos(theta0) = H/a
    return scalar_or_array(shape_derivatives(ratio, t, derivative)[derivative])


def shape_derivatives(
    deflection_ratio: float | FloatArray, theta: FloatArray, order: int
) -> FloatArray:
    """``zeta`` of Eq. (13) and its derivatives up to ``order`` (<= 4), without checks.

    For solvers that have checked their inputs.

    Parameters
    ----------
    deflection_ratio : float or ndarray
        ``H/a = 1 - cos(theta0)`` [-].
    theta : ndarray
        Angles [rad], ``|theta| < pi/2``.
    order : int
        Highest derivative, 0 to 4.

    Returns
    -------
    ndarray
        Rows ``k = 0..order``: ``zeta^(k)(theta)`` [-].

    Examples
    --------
    >>> shape_derivatives(0.1, np.array([0.0]), 2)[:, 0] + 0.0  # zeta, zeta', zeta'' at the centre
    array([ 0.1,  0. , -0.9])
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
    radius: ArrayLike, theta0: ArrayLike, theta: ArrayLike
) -> float | FloatArray:
    """Road coordinate of the band point at angle ``theta``: ``x = a cos(theta0) tan(theta)``.

    Measured on the road plane from the patch centre (directly below the axle), forward
    positive.

    Parameters
    ----------
    radius : array_like
        Band radius ``a`` [m].
    theta0 : array_like
        Geometric half-angle [rad] (Eq. 14).
    theta : array_like
        Angle of the band point from the patch centre [rad], ``|theta| < pi/2``.

    Returns
    -------
    float or ndarray
        ``x`` [m].

    Examples
    --------
    >>> round(footprint_coordinate(2.0, 0.0, np.pi / 4), 12)
    2.0
    """
    a, t0, t = broadcast_checked(
        radius=check_positive("radius", radius),
        theta0=check_theta0(theta0),
        theta=check_theta(theta),
    )
    with np.errstate(over="ignore"):  # refused just below
        x = a * np.cos(t0) * np.tan(t)
    inputs = {"radius": a, "theta0": t0, "theta": t}
    return scalar_or_array(check_representable("x = a cos(theta0) tan(theta)", x, inputs))


def geometric_length(radius: ArrayLike, deflection: ArrayLike) -> float | FloatArray:
    """Length of the chord cut by the road on the undeformed circle, ``2 a sin(theta0)``.

    Equals ``2 sqrt(H (2a - H))`` (Fig. 3 of the report, "geometric intersection").

    Parameters
    ----------
    radius : array_like
        Band radius ``a`` [m].
    deflection : array_like
        Tire deflection ``H`` [m], ``0 <= H < a``.

    Returns
    -------
    float or ndarray
        Chord length [m].

    Examples
    --------
    >>> round(geometric_length(14.0, 1.0), 12)
    10.392304845413
    """
    a = check_positive("radius", radius)
    h = check_deflection("deflection", deflection, a)
    a, h = broadcast_checked(radius=a, deflection=h)
    with np.errstate(over="ignore"):  # only where the result itself does, refused just below
        length = 2.0 * np.sqrt(2.0 * h) * np.sqrt(a - 0.5 * h)
    inputs = {"radius": a, "deflection": h}
    return scalar_or_array(check_representable("2 sqrt(H (2a - H))", length, inputs))
