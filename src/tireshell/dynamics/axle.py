"""The axle of a transient run: held, moved in time, or carried by a quarter car.

A free axle is the unsprung mass ``m_u`` of a quarter car: a sprung mass ``m_s`` above it on
the suspension spring ``k_s`` and damper ``c_s``, both under gravity ``g``.  With ``y_u`` and
``y_s`` their heights (up, from the start) and ``F_z`` the tire's vertical force on the axle
(up),

    m_s y_s'' = -m_s g + P + k_s (y_u - y_s) + c_s (y_u' - y_s'),
    m_u y_u'' = -m_u g - P - k_s (y_u - y_s) - c_s (y_u' - y_s') + F_z,

with the spring's preload ``P = m_s g``, so that the sprung mass starts at rest.  The axle
starts at rest too when ``(m_s + m_u) g`` is the tire's load at the start; otherwise it is
released (a drop test).  The deflection of the tire against the level road is
``H(t) = H_0 - y_u(t)``.

The axle is integrated with the band's generalised-alpha scheme
(:class:`~tireshell.dynamics.transient.Scheme`): the same ``alpha_m``, ``alpha_f``, ``beta``,
``gamma``, so that the coupled step keeps the scheme's order and stability.

References
----------
.. [1] Gillespie, T. D., *Fundamentals of Vehicle Dynamics*, SAE, 1992, Ch. 5 (the quarter
   car model).
.. [2] Chung, J. and Hulbert, G. M., "A time integration algorithm for structural dynamics
   with improved numerical dissipation: the generalized-alpha method", J. Appl. Mech. 60
   (1993) 371-375.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..common.checks import check_nonnegative, check_scalar_positive

__all__ = ["GRAVITY", "AxleState", "QuarterCar"]

FloatArray = NDArray[np.float64]

#: Standard gravity [m/s^2] (ISO 80000-3).
GRAVITY = 9.80665


@dataclass(frozen=True)
class AxleState:
    """Heights, velocities and accelerations of ``(unsprung, sprung)`` [m, m/s, m/s^2]."""

    y: FloatArray
    v: FloatArray
    a: FloatArray


@dataclass(frozen=True)
class QuarterCar:
    """A quarter car on the tire (module docstring).

    Attributes
    ----------
    sprung_mass : float
        ``m_s`` [kg], ``>= 0`` (0: the wheel alone).
    unsprung_mass : float
        ``m_u`` [kg], ``> 0``: the axle, wheel and the parts of the tire off the band.
    suspension_stiffness : float
        ``k_s`` [N/m], ``>= 0``.
    suspension_damping : float
        ``c_s`` [N s/m], ``>= 0``.

    Examples
    --------
    >>> car = QuarterCar(sprung_mass=400.0, unsprung_mass=40.0, suspension_stiffness=2.5e4,
    ...                  suspension_damping=1.5e3)
    >>> round(car.weight, 1)  # [N]
    4314.9
    """

    sprung_mass: float
    unsprung_mass: float
    suspension_stiffness: float = 0.0
    suspension_damping: float = 0.0

    def __post_init__(self) -> None:
        check_nonnegative("sprung_mass", self.sprung_mass)
        check_scalar_positive("unsprung_mass", self.unsprung_mass)
        check_nonnegative("suspension_stiffness", self.suspension_stiffness)
        check_nonnegative("suspension_damping", self.suspension_damping)

    @property
    def weight(self) -> float:
        """``(m_s + m_u) g`` [N]: the load the tire carries at rest."""
        return (self.sprung_mass + self.unsprung_mass) * GRAVITY

    def matrices(self) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Mass, damping and stiffness of ``(y_u, y_s)``.

        Returns
        -------
        M, C, K : ndarray
            2 x 2 [kg, N s/m, N/m]; the sprung row is ``[0, 1, 0]`` times 1 kg when
            ``m_s = 0`` (a massless sprung point on no spring stays put).
        """
        ms = self.sprung_mass if self.sprung_mass > 0.0 else 1.0
        k, c = self.suspension_stiffness, self.suspension_damping
        mass = np.diag([self.unsprung_mass, ms])
        damping = np.array([[c, -c], [-c, c]])
        stiffness = np.array([[k, -k], [-k, k]])
        if self.sprung_mass == 0.0:  # the sprung point held: no mass, no force on it
            damping[1] = stiffness[1] = 0.0
        return mass, damping, stiffness

    def start(self, tire_force: float) -> AxleState:
        """The state at ``t = 0``: at rest, the axle accelerated by any imbalance.

        Parameters
        ----------
        tire_force : float
            ``F_z`` at the start [N].

        Returns
        -------
        AxleState
        """
        a_u = (tire_force - self.weight) / self.unsprung_mass
        return AxleState(np.zeros(2), np.zeros(2), np.array([a_u, 0.0]))

    def load(self, tire_force: float) -> FloatArray:
        """The forces on ``(y_u, y_s)`` besides the suspension's elastic and damping forces.

        Parameters
        ----------
        tire_force : float
            ``F_z`` [N].

        Returns
        -------
        ndarray
            ``[F_z - m_u g - P, 0]`` [N] (the sprung mass's weight and preload cancel).
        """
        preload = self.sprung_mass * GRAVITY
        return np.array([tire_force - self.unsprung_mass * GRAVITY - preload, 0.0])
