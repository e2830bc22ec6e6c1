"""Running-band stresses and the critical inflation pressure, Eqs. (18)-(25).

The band carries the uniform inflation stress ``sigma_1 = p_i a/h`` (Eq. 18) and, in the patch,
the bending stress of the flattened shape (13).  The outer-fibre bending stress
``sigma_2 = E h/(2a) (zeta + zeta'')`` (Eq. 21) is negative (compressive) in the patch; the band
stays in tension where ``sigma_1 + sigma_2 >= 0``.  On the shape (13),
``zeta + zeta'' = 1 - 2 cos(theta0)/cos^3(theta)`` and the pressure that just keeps tension is

    p_i a^2 / (E h^2) = (2 cos(theta0)/cos^3(theta) - 1) / 2        (Eq. 24),

largest at the patch end ``theta = theta0`` of the geometric intersection (Eq. 25).

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Section VI, Eqs. (18)-(25).
.. [2] Flügge, W., "Stresses in Shells", Springer, 1960.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..band.geometry import check_theta, check_theta0, shape_derivatives
from ..common.checks import (
    broadcast_checked,
    check_nonnegative,
    check_positive,
    check_range,
    scalar_or_array,
)
from ..common.errors import ParameterError

__all__ = [
    "bending_moment",
    "critical_pressure",
    "critical_pressure_parameter",
    "deflection_ratio_for_parameter",
    "inflation_stress",
    "max_critical_pressure_parameter",
    "outer_fibre_bending_stress",
    "tension_margin",
]

FloatArray = NDArray[np.float64]


def _check_in_patch(theta: FloatArray, theta0: FloatArray) -> None:
    outside = np.abs(theta) > theta0 * (1.0 + 1e-12)
    if np.any(outside):
        t = float(np.broadcast_to(theta, outside.shape)[outside].ravel()[0])
        t0 = float(np.broadcast_to(theta0, outside.shape)[outside].ravel()[0])
        raise ParameterError("theta", t, f"within the contact region |theta| <= theta0 = {t0:g}")


def _finite(result: FloatArray, what: str, **inputs: FloatArray) -> float | FloatArray:
    """``result``, or an error naming the input of the most extreme magnitude (the likeliest
    cause) when the result over- or underflows to a non-finite number."""
    if np.all(np.isfinite(result)):
        return scalar_or_array(result)
    i = int(np.flatnonzero(~np.isfinite(np.ravel(result)))[0])
    at = {k: float(np.broadcast_to(v, np.shape(result)).ravel()[i]) for k, v in inputs.items()}
    culprit = max(at, key=lambda k: abs(np.log10(abs(at[k]))) if at[k] else 0.0)
    others = ", ".join(f"{k} = {v:g}" for k, v in at.items() if k != culprit)
    raise ParameterError(
        culprit, at[culprit], f"a magnitude for which {what} is a finite number (with {others})"
    )


def _curvature(theta0: ArrayLike, theta: ArrayLike) -> FloatArray:
    """``zeta + zeta''`` on the shape (13) inside the patch, Eq. (19)."""
    t, t0 = broadcast_checked(theta=check_theta(theta), theta0=check_theta0(theta0))
    _check_in_patch(t, t0)
    jet = shape_derivatives(2.0 * np.sin(0.5 * t0) ** 2, t, 2)  # 1 - cos(theta0) = H/a
    return np.asarray(jet[0] + jet[2], dtype=float)


def inflation_stress(
    radius: ArrayLike, thickness: ArrayLike, pressure: ArrayLike
) -> float | FloatArray:
    """Circumferential membrane stress of inflation, ``sigma_1 = p_i a/h``, Eq. (18).

    Parameters
    ----------
    radius : array_like
        Band radius ``a`` [m].
    thickness : array_like
        Band thickness ``h`` [m].
    pressure : array_like
        Inflation pressure ``p_i`` (gauge) [Pa], ``>= 0``.

    Returns
    -------
    float or ndarray
        ``sigma_1`` [Pa].

    Examples
    --------
    >>> inflation_stress(10.0, 0.1, 100.0)
    10000.0
    """
    a, h, p = broadcast_checked(
        radius=check_positive("radius", radius),
        thickness=check_positive("thickness", thickness),
        pressure=check_nonnegative("pressure", pressure),
    )
    with np.errstate(all="ignore"):
        sigma = p * (a / h)
    return _finite(sigma, "the inflation stress", radius=a, thickness=h, pressure=p)


def bending_moment(
    radius: ArrayLike, thickness: ArrayLike, modulus: ArrayLike, theta0: ArrayLike, theta: ArrayLike
) -> float | FloatArray:
    """Bending moment per unit width in the patch, ``M = E h^3/(12 a) (zeta + zeta'')``, Eq. (19).

    Evaluated on the flat-road shape (13).

    Parameters
    ----------
    radius : array_like
        Band radius ``a`` [m].
    thickness : array_like
        Band thickness ``h`` [m].
    modulus : array_like
        Young's modulus ``E`` [Pa].
    theta0 : array_like
        Geometric half-angle (Eq. 14) [rad].
    theta : array_like
        Angle from the patch centre [rad], ``|theta| <= theta0``.

    Returns
    -------
    float or ndarray
        ``M`` [N m/m].

    Examples
    --------
    At the patch centre of a slightly loaded band, ``zeta + zeta'' -> -1``:

    >>> round(bending_moment(1.0, 1.0, 12.0, 0.0, 0.0), 12)
    -1.0
    """
    a, h, e, curvature = broadcast_checked(
        radius=check_positive("radius", radius),
        thickness=check_positive("thickness", thickness),
        modulus=check_positive("modulus", modulus),
        theta=_curvature(theta0, theta),
    )
    with np.errstate(all="ignore"):
        m = e * h * (h / a) * (h / 12.0) * curvature
    return _finite(m, "the bending moment", radius=a, thickness=h, modulus=e)


def outer_fibre_bending_stress(
    radius: ArrayLike, thickness: ArrayLike, modulus: ArrayLike, theta0: ArrayLike, theta: ArrayLike
) -> float | FloatArray:
    """Outer-fibre bending stress in the patch, Eqs. (20)-(22).

    ``sigma_2 = 6 M/h^2 = E h/(2a) (zeta + zeta'')`` (Eq. 21) on the shape (13) (Eq. 22);
    negative values are compressive.

    Parameters
    ----------
    radius, thickness, modulus, theta0, theta
        As in :func:`bending_moment`.

    Returns
    -------
    float or ndarray
        ``sigma_2`` [Pa].

    Examples
    --------
    >>> round(outer_fibre_bending_stress(10.0, 0.1, 1e5, 0.0, 0.0), 9)
    -500.0
    """
    a, h, e, curvature = broadcast_checked(
        radius=check_positive("radius", radius),
        thickness=check_positive("thickness", thickness),
        modulus=check_positive("modulus", modulus),
        theta=_curvature(theta0, theta),
    )
    with np.errstate(all="ignore"):
        sigma = 0.5 * e * (h / a) * curvature  # Eq. (21): 6 M/h^2 without forming h^3/h^2
    return _finite(sigma, "the bending stress", radius=a, thickness=h, modulus=e)


def critical_pressure_parameter(theta0: ArrayLike, theta: ArrayLike) -> float | FloatArray:
    """Pressure parameter ``p_i a^2/(E h^2)`` that just keeps tension at ``theta``, Eq. (24).

    ``(2 cos(theta0)/cos^3(theta) - 1)/2`` for ``|theta| <= theta0``.

    Parameters
    ----------
    theta0 : array_like
        Geometric half-angle (Eq. 14) [rad].
    theta : array_like
        Angle from the patch centre [rad], ``|theta| <= theta0``.

    Returns
    -------
    float or ndarray
        ``p_i a^2/(E h^2)`` [-].

    Examples
    --------
    >>> critical_pressure_parameter(0.0, 0.0)
    0.5
    """
    t, t0 = check_theta(theta), check_theta0(theta0)
    t, t0 = broadcast_checked(theta=t, theta0=t0)
    _check_in_patch(t, t0)
    return scalar_or_array(0.5 * (2.0 * np.cos(t0) / np.cos(t) ** 3 - 1.0))


def max_critical_pressure_parameter(theta0: ArrayLike) -> float | FloatArray:
    """Largest pressure parameter over the patch, at ``theta = theta0``, Eq. (25).

    ``(2/cos^2(theta0) - 1)/2``; it lies between 0.5 and 1.2 for ``H/a`` up to about 0.233.

    Parameters
    ----------
    theta0 : array_like
        Geometric half-angle (Eq. 14) [rad].

    Returns
    -------
    float or ndarray
        ``p_i a^2/(E h^2)`` [-].

    Examples
    --------
    >>> round(max_critical_pressure_parameter(np.arccos(np.sqrt(2.0 / 3.4))), 12)
    1.2
    """
    t0 = check_theta0(theta0)
    return scalar_or_array(0.5 * (2.0 / np.cos(t0) ** 2 - 1.0))


def deflection_ratio_for_parameter(parameter: ArrayLike) -> float | FloatArray:
    """``H/a`` at which Eq. (25) reaches a given pressure parameter (>= 0.5).

    Inverts ``(2/cos^2(theta0) - 1)/2 = P``: ``cos(theta0) = sqrt(2/(2P + 1))``.

    Parameters
    ----------
    parameter : array_like
        Critical pressure parameter ``P = p_i a^2/(E h^2)`` [-], ``>= 0.5``.

    Returns
    -------
    float or ndarray
        ``H/a`` [-].

    Examples
    --------
    >>> round(deflection_ratio_for_parameter(1.2), 4)
    0.233
    """
    p = check_range("critical_pressure_parameter", parameter, 0.5, np.inf, high_open=True)
    return scalar_or_array(1.0 - np.sqrt(1.0 / (p + 0.5)))  # 2/(2P + 1), without overflow


def critical_pressure(
    radius: ArrayLike, thickness: ArrayLike, modulus: ArrayLike, theta0: ArrayLike
) -> float | FloatArray:
    """Least inflation pressure that keeps the whole band in tension, from Eq. (25).

    ``p_i = E h^2/a^2 * (2/cos^2(theta0) - 1)/2``.

    Parameters
    ----------
    radius : array_like
        Band radius ``a`` [m].
    thickness : array_like
        Band thickness ``h`` [m].
    modulus : array_like
        Young's modulus ``E`` [Pa].
    theta0 : array_like
        Geometric half-angle (Eq. 14) [rad].

    Returns
    -------
    float or ndarray
        ``p_i`` [Pa].

    Examples
    --------
    The report's example: parameter 1 needs ``cos^2(theta0) = 2/3``; with ``a = 10``,
    ``h^2 = 0.1``, ``E = 1e5`` (in, in^2, psi) the pressure is 100 psi:

    >>> round(critical_pressure(10.0, np.sqrt(0.1), 1e5, np.arccos(np.sqrt(2 / 3))), 9)
    100.0
    """
    a, h, e, parameter = broadcast_checked(
        radius=check_positive("radius", radius),
        thickness=check_positive("thickness", thickness),
        modulus=check_positive("modulus", modulus),
        theta0=max_critical_pressure_parameter(theta0),
    )
    with np.errstate(all="ignore"):
        p = e * (h / a) ** 2 * parameter
    return _finite(p, "the critical pressure", radius=a, thickness=h, modulus=e)


def tension_margin(
    radius: ArrayLike,
    thickness: ArrayLike,
    modulus: ArrayLike,
    pressure: ArrayLike,
    theta0: ArrayLike,
) -> float | FloatArray:
    """Inflation stress plus the most compressive bending stress, Eq. (23) left side.

    ``p_i a/h + E h/(2a) (1 - 2/cos^2(theta0))``; the band is everywhere in tension when it is
    positive, and it vanishes at :func:`critical_pressure`.

    Parameters
    ----------
    radius, thickness, modulus : array_like
        Band radius ``a`` [m], thickness ``h`` [m], Young's modulus ``E`` [Pa].
    pressure : array_like
        Inflation pressure ``p_i`` [Pa].
    theta0 : array_like
        Geometric half-angle (Eq. 14) [rad].

    Returns
    -------
    float or ndarray
        ``sigma_1 + sigma_2`` at the patch end [Pa].

    Examples
    --------
    >>> t0 = np.arccos(np.sqrt(2 / 3))
    >>> abs(round(tension_margin(10.0, np.sqrt(0.1), 1e5, 100.0, t0), 9))
    0.0
    """
    t0 = check_theta0(theta0)
    sigma_1 = np.asarray(inflation_stress(radius, thickness, pressure))
    sigma_2 = np.asarray(outer_fibre_bending_stress(radius, thickness, modulus, t0, t0))
    s1, s2 = broadcast_checked(pressure=sigma_1, modulus=sigma_2)
    with np.errstate(all="ignore"):
        margin = s1 + s2
    return _finite(margin, "the tension margin", inflation_stress=s1, bending_stress=s2)
