"""The generalised-alpha time integration scheme (Chung and Hulbert), its parameters.

For ``M a + C v + K y = F`` the scheme satisfies the equation at intermediate times,

    M a_(n+1-alpha_m) + C v_(n+1-alpha_f) + K y_(n+1-alpha_f) = F_(n+1-alpha_f),

``x_(n+1-alpha) = (1 - alpha) x_(n+1) + alpha x_n``, with Newmark's updates
``y_+ = y + dt v + dt^2 ((1/2 - beta) a + beta a_+)``, ``v_+ = v + dt ((1 - gamma) a + gamma a_+)``.
One spectral radius ``rho_inf`` at infinite ``omega dt`` fixes the four parameters; the
scheme is second order and A-stable for any ``rho_inf`` in ``[0, 1]``.

References
----------
.. [1] Chung, J. and Hulbert, G. M., "A time integration algorithm for structural dynamics
   with improved numerical dissipation: the generalized-alpha method", J. Appl. Mech. 60
   (1993) 371-375.
.. [2] Newmark, N. M., "A method of computation for structural dynamics", J. Eng. Mech. Div.
   ASCE 85 (1959) 67-94.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..common.errors import ParameterError

__all__ = ["Scheme"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Scheme:
    """Generalised-alpha parameters (Chung and Hulbert) of a spectral radius ``rho_inf``.

    ``rho_inf = 1`` is the average-acceleration (trapezoidal) rule: no numerical damping,
    the energy identity of the module docstring exact.  Below 1 the modes beyond the step
    (``omega dt >> 1``) are damped towards ``rho_inf`` per step, which keeps the nodes that
    strike the surface from ringing; the scheme stays second order and A-stable.

    Attributes
    ----------
    rho_inf : float
        Spectral radius at infinite ``omega dt``, in ``[0, 1]``.
    """

    rho_inf: float = 0.8

    def __post_init__(self) -> None:
        r = float(self.rho_inf)
        if not 0.0 <= r <= 1.0:
            raise ParameterError("rho_inf", self.rho_inf, "in [0, 1]")

    @property
    def alpha_m(self) -> float:
        return (2.0 * self.rho_inf - 1.0) / (self.rho_inf + 1.0)

    @property
    def alpha_f(self) -> float:
        return self.rho_inf / (self.rho_inf + 1.0)

    @property
    def gamma(self) -> float:
        return 0.5 - self.alpha_m + self.alpha_f

    @property
    def beta(self) -> float:
        return 0.25 * (1.0 - self.alpha_m + self.alpha_f) ** 2

    def mass_factor(self, dt: float) -> float:
        """``(1 - alpha_m)/((1 - alpha_f) beta dt^2)``: ``4/dt^2`` for the trapezoidal rule.

        Parameters
        ----------
        dt : float
            Time step [s].

        Returns
        -------
        float
            The factor of ``mu`` in the step operator [1/s^2].
        """
        return (1.0 - self.alpha_m) / ((1.0 - self.alpha_f) * self.beta * dt**2)

    def velocity_factor(self, dt: float) -> float:
        """``gamma/(beta dt)``: ``2/dt`` for the trapezoidal rule.

        Parameters
        ----------
        dt : float
            Time step [s].

        Returns
        -------
        float
            The factor of the damping and gyroscopic terms in the step operator [1/s].
        """
        return self.gamma / (self.beta * dt)

    def step(
        self,
        matrices: tuple[FloatArray, FloatArray, FloatArray],
        y: FloatArray,
        v: FloatArray,
        a: FloatArray,
        force: FloatArray,
        force_next: FloatArray,
        dt: float,
    ) -> tuple[FloatArray, FloatArray, FloatArray]:
        """One step of ``M a + C v + K y = F`` (module docstring).

        Parameters
        ----------
        matrices : tuple of ndarray
            ``M``, ``C``, ``K``.
        y, v, a : ndarray
            The state at ``t``.
        force, force_next : ndarray
            ``F`` at ``t`` and ``t + dt``.
        dt : float
            Time step [s].

        Returns
        -------
        y, v, a : ndarray
            The state at ``t + dt``.

        Examples
        --------
        >>> m, c, k = (np.eye(1), np.zeros((1, 1)), np.eye(1))
        >>> y, v, a = np.ones(1), np.zeros(1), -np.ones(1)
        >>> y1, v1, a1 = Scheme(1.0).step((m, c, k), y, v, a, np.zeros(1), np.zeros(1), 0.1)
        >>> round(float(y1[0]), 6)  # trapezoidal: (1 - dt^2/4)/(1 + dt^2/4)
        0.995012
        """
        M, C, K = matrices
        am, af, b, g = self.alpha_m, self.alpha_f, self.beta, self.gamma
        # y_+ and v_+ as known parts plus multiples of a_+
        y_known = y + dt * v + dt**2 * (0.5 - b) * a
        v_known = v + dt * (1.0 - g) * a
        lhs = (1.0 - am) * M + (1.0 - af) * (g * dt * C + b * dt**2 * K)
        rhs = (
            (1.0 - af) * force_next
            + af * force
            - am * M @ a
            - C @ ((1.0 - af) * v_known + af * v)
            - K @ ((1.0 - af) * y_known + af * y)
        )
        a_next = np.asarray(np.linalg.solve(lhs, rhs), dtype=float)
        y_next = np.asarray(y_known + b * dt**2 * a_next, dtype=float)
        return y_next, np.asarray(v_known + g * dt * a_next, dtype=float), a_next
