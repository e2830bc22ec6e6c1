"""The MF-Swift rigid ring: belt stiffness and damping from the structural frequencies.

MF-Swift models the belt as a rigid ring on springs to the rim.  ``FREQ_LONG`` is the undamped
frequency of the belt's fore-aft (and vertical) translation with the rim held fixed, so the
translational belt stiffness is ``c_bx = m_b (2 pi f_long)^2`` with ``m_b = BELT_MASS``;
``FREQ_WINDUP`` is that of the belt's rotation about the wheel axis, so the rotational stiffness
is ``c_bgamma = I_by (2 pi f_windup)^2`` with ``I_by = BELT_IYY``; likewise ``FREQ_LAT`` with
``BELT_MASS`` and ``FREQ_YAW`` with ``BELT_IXX``.  The ``DAMP_*`` values are damping ratios
zeta, so the viscous damping is ``2 zeta sqrt(c m) = 2 zeta m omega``.

References
----------
.. [1] H. B. Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., Butterworth-Heinemann, 2012,
   Ch. 9 (the rigid ring model), Sec. 9.3.
.. [2] I. J. M. Besselink, A. J. C. Schmeitz, H. B. Pacejka, "An improved Magic Formula/Swift
   tyre model that can handle inflation pressure changes", *Vehicle System Dynamics* 48
   (sup1), 2010, pp. 337-352 (the ``[STRUCTURAL]`` parameters).
"""

from __future__ import annotations

import math

from ..common.checks import check_nonnegative, check_scalar_positive

__all__ = ["ring_damping", "ring_frequency", "ring_stiffness"]


def ring_stiffness(frequency: float, inertia: float) -> float:
    """The belt-to-rim stiffness that gives the undamped ``frequency``: ``inertia (2 pi f)^2``.

    Parameters
    ----------
    frequency : float
        The mode's undamped frequency, ``FREQ_LONG`` or ``FREQ_WINDUP`` [Hz].
    inertia : float
        ``BELT_MASS`` [kg] for a translation, ``BELT_IYY`` [kg m^2] for the wind-up.

    Returns
    -------
    float
        Stiffness [N/m] for a translation, [N m/rad] for a rotation.

    Raises
    ------
    ParameterError
        If a value is not positive.

    Examples
    --------
    >>> round(ring_stiffness(80.0, 7.0))  # MF 6.1 example: FREQ_LONG, BELT_MASS
    1768633
    """
    f = check_scalar_positive("frequency", frequency)
    m = check_scalar_positive("inertia", inertia)
    return m * (2.0 * math.pi * f) ** 2


def ring_frequency(stiffness: float, inertia: float) -> float:
    """The undamped frequency ``sqrt(c / m) / (2 pi)`` of the belt on its spring [Hz].

    Parameters
    ----------
    stiffness : float
        Belt-to-rim stiffness [N/m] or [N m/rad].
    inertia : float
        Belt mass [kg] or moment of inertia [kg m^2].

    Returns
    -------
    float
        Frequency [Hz]; the inverse of :func:`ring_stiffness`.

    Raises
    ------
    ParameterError
        If a value is not positive.

    Examples
    --------
    >>> round(ring_frequency(ring_stiffness(70.0, 0.6), 0.6), 12)
    70.0
    """
    c = check_scalar_positive("stiffness", stiffness)
    m = check_scalar_positive("inertia", inertia)
    return math.sqrt(c / m) / (2.0 * math.pi)


def ring_damping(ratio: float, frequency: float, inertia: float) -> float:
    """The viscous damping of a ``DAMP_*`` damping ratio: ``2 zeta m (2 pi f)``.

    Parameters
    ----------
    ratio : float
        Damping ratio zeta >= 0, ``DAMP_LONG`` or ``DAMP_WINDUP`` [-].
    frequency : float
        The mode's undamped frequency [Hz].
    inertia : float
        Belt mass [kg] or moment of inertia [kg m^2].

    Returns
    -------
    float
        Damping [N s/m] for a translation, [N m s/rad] for a rotation.

    Raises
    ------
    ParameterError
        If the ratio is negative or another value not positive.

    Examples
    --------
    >>> round(ring_damping(0.04, 80.0, 7.0), 4)
    281.4867
    """
    zeta = float(check_nonnegative("damping ratio", ratio))
    f = check_scalar_positive("frequency", frequency)
    m = check_scalar_positive("inertia", inertia)
    return 2.0 * zeta * m * 2.0 * math.pi * f
