"""The MF 6.x vertical force against deflection, its tangent stiffness and its inverse.

MF-Tyre/MF-Swift 6.1 and 6.2 (Pacejka 2012, Eq. (A3.3)), for a straight-running tire at zero
camber::

    Fz = (1 + q_V2 |Omega| R0 / V0 - (q_Fcx Fx / Fz0)^2 - (q_Fcy Fy / Fz0)^2)
         * (q_Fz1 rho / R0 + q_Fz2 (rho / R0)^2) * (1 + p_Fz1 dp_i) * Fz0,

with ``dp_i = (p_i - p_i0) / p_i0``.  A property file gives ``VERTICAL_STIFFNESS`` ``Cz`` and
``Q_FZ2`` but rarely ``Q_FZ1``; MF defines ``Q_FZ1`` so that ``Cz`` is the tangent stiffness at
the nominal load ``FNOMIN`` (at the nominal pressure, standing): with ``x = rho / R0`` and
``Fz = Fz0 (q1 x + q2 x^2)``, the load ``Fz0`` is reached at ``q1 x + q2 x^2 = 1``, where
``dFz/drho = (Fz0 / R0)(q1 + 2 q2 x) = (Fz0 / R0) sqrt(q1^2 + 4 q2)``; so
``q1 = sqrt((Cz R0 / Fz0)^2 - 4 q2)`` (:func:`q_fz1_from_stiffness`).  MF 5.x and PAC2002 files
have no ``Q_FZ2``: their vertical spring is linear (``q2 = 0``, ``q1 = Cz R0 / Fz0``).

References
----------
.. [1] H. B. Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., Butterworth-Heinemann, 2012,
   Sec. 9.4 and App. 3, Eq. (A3.3).
.. [2] M. Furlan Tassara, mfeval 4.0 (MATLAB), ``Solver.calculateFz62`` and
   ``calculateRhoRl61``: ``Q_FZ1 = sqrt((Cz0 R0 / Fz0)^2 - 4 Q_FZ2)``.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..common.checks import (
    as_float_array,
    check_nonnegative,
    check_scalar_positive,
    scalar_or_array,
)
from ..common.errors import ParameterError

__all__ = [
    "correction_factor",
    "deflection_at_load",
    "q_fz1_from_stiffness",
    "tangent_stiffness",
    "vertical_force",
]


def q_fz1_from_stiffness(
    vertical_stiffness: float, unloaded_radius: float, nominal_load: float, q_fz2: float = 0.0
) -> float:
    """``Q_FZ1`` that makes ``VERTICAL_STIFFNESS`` the tangent stiffness at ``FNOMIN`` [-].

    Parameters
    ----------
    vertical_stiffness : float
        ``VERTICAL_STIFFNESS`` Cz, the tangent stiffness at the nominal load [N/m].
    unloaded_radius : float
        ``UNLOADED_RADIUS`` R0 [m].
    nominal_load : float
        ``FNOMIN`` Fz0 [N].
    q_fz2 : float
        ``Q_FZ2``, the quadratic term [-].

    Returns
    -------
    float
        ``sqrt((Cz R0 / Fz0)^2 - 4 Q_FZ2)`` [-] (module docstring; Pacejka 2012, Eq. (A3.3)).

    Raises
    ------
    ParameterError
        If a dimension is not positive, or ``Q_FZ2`` exceeds ``(Cz R0 / Fz0)^2 / 4`` (no real
        ``Q_FZ1`` gives that tangent stiffness).

    Examples
    --------
    >>> q_fz1_from_stiffness(200_000.0, 0.3, 4000.0)  # linear spring: Cz R0 / Fz0
    15.0
    >>> round(q_fz1_from_stiffness(200_000.0, 0.3, 4000.0, q_fz2=25.0), 6)
    11.18034
    """
    cz = check_scalar_positive("VERTICAL_STIFFNESS", vertical_stiffness)
    r0 = check_scalar_positive("UNLOADED_RADIUS", unloaded_radius)
    fz0 = check_scalar_positive("FNOMIN", nominal_load)
    q2 = float(as_float_array("Q_FZ2", q_fz2))
    square = (cz * r0 / fz0) ** 2
    if 4.0 * q2 > square:
        raise ParameterError("Q_FZ2", q2, f"<= (Cz R0 / Fz0)^2 / 4 = {square / 4.0:.6g}")
    return float(np.sqrt(square - 4.0 * q2))


def correction_factor(
    *,
    pressure: float | None = None,
    nominal_pressure: float | None = None,
    pfz1: float = 0.0,
    spin: float = 0.0,
    reference_speed: float | None = None,
    unloaded_radius: float = 1.0,
    q_v2: float = 0.0,
    fx: float = 0.0,
    fy: float = 0.0,
    q_fcx: float = 0.0,
    q_fcy: float = 0.0,
    nominal_load: float = 1.0,
) -> float:
    """The factor of speed, in-plane forces and pressure on the MF vertical force [-].

    Parameters
    ----------
    pressure, nominal_pressure : float, optional
        Inflation pressure p_i and ``NOMPRES`` p_i0 [Pa]; both or neither (then ``dp_i = 0``).
    pfz1 : float
        ``PFZ1``, the pressure effect on the vertical stiffness [-].
    spin : float
        Wheel spin Omega [rad/s].
    reference_speed : float, optional
        ``LONGVL`` V0 [m/s]; needed when ``spin`` and ``q_v2`` are not zero.
    unloaded_radius : float
        ``UNLOADED_RADIUS`` R0 [m] (used with the spin).
    q_v2 : float
        ``Q_V2``, the stiffness increase with speed [-].
    fx, fy : float
        Longitudinal and lateral force [N].
    q_fcx, q_fcy : float
        ``Q_FCX``, ``Q_FCY``, their influence on the vertical stiffness [-].
    nominal_load : float
        ``FNOMIN`` Fz0 [N] (used with the forces).

    Returns
    -------
    float
        ``(1 + q_V2 |Omega| R0/V0 - (q_Fcx Fx/Fz0)^2 - (q_Fcy Fy/Fz0)^2)(1 + p_Fz1 dp_i)`` [-]
        (Pacejka 2012, Eq. (A3.3)).

    Raises
    ------
    ParameterError
        If only one of the pressures is given, a pressure is not positive, the speed term
        lacks ``reference_speed``, or the factor is not positive.

    Examples
    --------
    >>> correction_factor()
    1.0
    >>> round(correction_factor(pressure=2.2e5, nominal_pressure=2.0e5, pfz1=0.8), 6)
    1.08
    """
    dpi = _pressure_increment(pressure, nominal_pressure)
    speed = 0.0
    if q_v2 != 0.0 and spin != 0.0:
        if reference_speed is None:
            raise ParameterError("LONGVL", None, "given when Q_V2 and the spin are not zero")
        speed = (
            q_v2 * abs(spin) * unloaded_radius / check_scalar_positive("LONGVL", reference_speed)
        )
    forces = (q_fcx * fx / nominal_load) ** 2 + (q_fcy * fy / nominal_load) ** 2
    factor = (1.0 + speed - forces) * (1.0 + pfz1 * dpi)
    if not factor > 0.0:
        raise ParameterError(
            "MF vertical correction factor", factor, "> 0 (check PFZ1, Q_FCX, Q_FCY)"
        )
    return float(factor)


def _pressure_increment(pressure: float | None, nominal_pressure: float | None) -> float:
    if pressure is None and nominal_pressure is None:
        return 0.0
    if pressure is None or nominal_pressure is None:
        raise ParameterError("pressure", pressure, "given together with NOMPRES (or neither)")
    p = check_scalar_positive("pressure", pressure)
    p0 = check_scalar_positive("NOMPRES", nominal_pressure)
    return (p - p0) / p0


def vertical_force(
    deflection: ArrayLike,
    *,
    unloaded_radius: float,
    nominal_load: float,
    vertical_stiffness: float,
    q_fz2: float = 0.0,
    q_fz1: float | None = None,
    factor: float = 1.0,
) -> Any:
    """The MF 6.x vertical force at a deflection rho [N] (Pacejka 2012, Eq. (A3.3)).

    Parameters
    ----------
    deflection : array_like
        Vertical deflection rho >= 0 [m].
    unloaded_radius : float
        ``UNLOADED_RADIUS`` R0 [m].
    nominal_load : float
        ``FNOMIN`` Fz0 [N].
    vertical_stiffness : float
        ``VERTICAL_STIFFNESS`` Cz [N/m] (gives ``Q_FZ1`` when ``q_fz1`` is None).
    q_fz2 : float
        ``Q_FZ2`` [-].
    q_fz1 : float, optional
        ``Q_FZ1`` [-], when the file gives it.
    factor : float
        The :func:`correction_factor` (speed, forces, pressure) [-].

    Returns
    -------
    float or ndarray
        ``factor (q_Fz1 rho/R0 + q_Fz2 (rho/R0)^2) Fz0`` [N], the shape of ``deflection``.

    Raises
    ------
    ParameterError
        If a deflection is negative or an input is out of range (:func:`q_fz1_from_stiffness`).

    Examples
    --------
    >>> vertical_force(0.02, unloaded_radius=0.3, nominal_load=4000.0, vertical_stiffness=2e5)
    4000.0
    """
    rho = check_nonnegative("deflection", deflection)
    q1, r0, fz0 = _q1(unloaded_radius, nominal_load, vertical_stiffness, q_fz2, q_fz1)
    x = rho / r0
    return scalar_or_array(factor * (q1 * x + q_fz2 * x**2) * fz0)


def tangent_stiffness(
    deflection: ArrayLike,
    *,
    unloaded_radius: float,
    nominal_load: float,
    vertical_stiffness: float,
    q_fz2: float = 0.0,
    q_fz1: float | None = None,
    factor: float = 1.0,
) -> Any:
    """``dFz/drho`` of :func:`vertical_force` at a deflection [N/m].

    Parameters
    ----------
    deflection : array_like
        Vertical deflection rho >= 0 [m].
    unloaded_radius, nominal_load, vertical_stiffness, q_fz2, q_fz1, factor
        As for :func:`vertical_force` ([m], [N], [N/m], [-], [-], [-]).

    Returns
    -------
    float or ndarray
        ``factor (Fz0 / R0)(q_Fz1 + 2 q_Fz2 rho / R0)`` [N/m].

    Raises
    ------
    ParameterError
        As :func:`vertical_force`.

    Examples
    --------
    >>> tangent_stiffness(0.01, unloaded_radius=0.3, nominal_load=4000.0, vertical_stiffness=2e5)
    200000.0
    """
    rho = check_nonnegative("deflection", deflection)
    q1, r0, fz0 = _q1(unloaded_radius, nominal_load, vertical_stiffness, q_fz2, q_fz1)
    return scalar_or_array(factor * fz0 / r0 * (q1 + 2.0 * q_fz2 * rho / r0))


def deflection_at_load(
    load: ArrayLike,
    *,
    unloaded_radius: float,
    nominal_load: float,
    vertical_stiffness: float,
    q_fz2: float = 0.0,
    q_fz1: float | None = None,
    factor: float = 1.0,
) -> Any:
    """The deflection at which :func:`vertical_force` equals ``load`` [m]: its inverse.

    The root of ``q2 x^2 + q1 x - f = 0`` with ``f = Fz / (factor Fz0)``, written
    ``x = 2 f / (q1 + sqrt(q1^2 + 4 q2 f))`` so that it holds for ``q2 = 0`` and does not cancel.

    Parameters
    ----------
    load : array_like
        Vertical force Fz >= 0 [N].
    unloaded_radius, nominal_load, vertical_stiffness, q_fz2, q_fz1, factor
        As for :func:`vertical_force` ([m], [N], [N/m], [-], [-], [-]).

    Returns
    -------
    float or ndarray
        Deflection rho [m], the shape of ``load``.

    Raises
    ------
    ParameterError
        If a load is negative, or beyond the largest load of the curve (``Q_FZ2 < 0``).

    Examples
    --------
    >>> deflection_at_load(4000.0, unloaded_radius=0.3, nominal_load=4000.0,
    ...                    vertical_stiffness=2e5)
    0.02
    """
    fz = check_nonnegative("load", load)
    q1, r0, fz0 = _q1(unloaded_radius, nominal_load, vertical_stiffness, q_fz2, q_fz1)
    f = fz / (factor * fz0)
    disc = q1**2 + 4.0 * q_fz2 * f
    if np.any(disc < 0):
        peak = -(q1**2) / (4.0 * q_fz2) * factor * fz0
        raise ParameterError(
            "load", float(np.max(fz)), f"<= {peak:.6g} N, the peak of the MF curve"
        )
    return scalar_or_array(r0 * 2.0 * f / (q1 + np.sqrt(disc)))


def _q1(
    unloaded_radius: float,
    nominal_load: float,
    vertical_stiffness: float,
    q_fz2: float,
    q_fz1: float | None,
) -> tuple[float, float, float]:
    """``Q_FZ1`` (given or from the stiffness), R0 and Fz0, checked."""
    r0 = check_scalar_positive("UNLOADED_RADIUS", unloaded_radius)
    fz0 = check_scalar_positive("FNOMIN", nominal_load)
    if q_fz1 is not None and q_fz1 != 0.0:  # a file's 0 means "not given", as in mfeval
        return check_scalar_positive("Q_FZ1", q_fz1), r0, fz0
    return q_fz1_from_stiffness(vertical_stiffness, r0, fz0, q_fz2), r0, fz0
