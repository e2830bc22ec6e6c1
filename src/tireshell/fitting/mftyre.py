"""MF-Tyre/MF-Swift parameters of a band: what a structural model can give a vehicle model.

From the band (its groups and load scale, Eq. 12; its dimensions for the modes) this module
computes the parameters that the Magic Formula shares with a structural model
(:mod:`tireshell.mf` evaluates them):

* ``[VERTICAL]``: ``FNOMIN`` (given), ``VERTICAL_STIFFNESS`` the band's tangent stiffness
  ``dW/dH`` at ``FNOMIN`` (as MF defines it), and ``Q_FZ2`` fitted by least squares to the band's
  load curve from no load to 1.5 ``FNOMIN`` with ``Q_FZ1`` implied by the stiffness
  (:func:`tireshell.mf.vertical.q_fz1_from_stiffness`); ``PFZ1`` from the stiffnesses at
  several pressures, ``Cz(p) = Cz0 (1 + PFZ1 (p - p0)/p0)``, by least squares.
* ``[CONTACT_PATCH]``: ``Q_RA1``, ``Q_RA2`` fitted by linear least squares to the band's patch
  half-length ``L/2 = R0 (Q_RA2 xi + Q_RA1 sqrt(xi))``, ``xi = Fz/(Cz R0)``, over the same
  load range (MF 6.x, :func:`tireshell.mf.patch.half_length`).
* ``[STRUCTURAL]``: ``BELT_MASS = 2 pi a b rho h``, ``BELT_IYY = BELT_MASS a^2``, and the
  rigid-ring frequencies with the rim fixed: ``FREQ_LONG`` the translation of the ring on its
  foundation (the inextensible band's ``n = 1``, ``Omega_1^2 = alpha^2 (K + K_t)/2``) and
  ``FREQ_WINDUP`` its rotation (``n = 0``, ``Omega_0^2 = alpha^2 K_t``) from
  :func:`tireshell.dynamics.modes.natural_frequencies`.

References
----------
.. [1] H. B. Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., Butterworth-Heinemann, 2012,
   Sec. 9.4 (the rigid ring), App. 3 (the MF 6.1 vertical force and contact patch).
.. [2] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (12), (17).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from numpy.typing import NDArray
from scipy import optimize

from ..common.checks import check_scalar_positive
from ..common.errors import ParameterError
from ..contact.solve import solve_contact
from ..dynamics.modes import natural_frequencies
from ..mf.vertical import q_fz1_from_stiffness, vertical_force

__all__ = [
    "LOAD_RANGE",
    "NOMINAL_RANGE",
    "StaticBand",
    "contact_patch_parameters",
    "pressure_parameter",
    "structural_parameters",
    "vertical_parameters",
]

FloatArray = NDArray[np.float64]

#: The loads over which the MF curves are fitted, in units of ``FNOMIN``.
LOAD_RANGE = (0.05, 1.5)
#: The loads about the nominal one, for a band fitted to the file's nominal behaviour.
NOMINAL_RANGE = (0.9, 1.1)
_SAMPLES = 24


@dataclass(frozen=True)
class StaticBand:
    """The static band: radius and groups, the load scale.

    Attributes
    ----------
    radius : float
        Band radius ``a`` [m].
    K, S, tread_compliance : float
        Foundation ratio, tension group, tread compliance [-].
    load_scale : float
        ``b E h^3/(12 a^2)`` [N].
    """

    radius: float
    K: float
    S: float = 0.0
    tread_compliance: float = 0.0
    load_scale: float = 1.0

    def load(self, deflection: float) -> float:
        """The load [N] at a deflection [m].

        Parameters
        ----------
        deflection : float
            ``H`` [m].

        Returns
        -------
        float
            ``W`` [N].
        """
        return self.load_scale * self._solve(deflection)[0]

    def patch_length(self, deflection: float) -> float:
        """The patch length [m] at a deflection [m].

        Parameters
        ----------
        deflection : float
            ``H`` [m].

        Returns
        -------
        float
            ``L`` [m].
        """
        return self._solve(deflection)[1]

    def deflection(self, load: float) -> float:
        """The deflection [m] at a load [N] (``load`` within what ``H <= a/2`` carries).

        Parameters
        ----------
        load : float
            ``W`` [N], ``> 0``.

        Returns
        -------
        float
            ``H`` [m].

        Raises
        ------
        ParameterError
            If the load is beyond ``H = a/2``.
        """
        w = check_scalar_positive("load", load)
        top = 0.5 * self.radius
        if self.load(top) < w:
            raise ParameterError("load", w, f"<= {self.load(top):.6g} N (the load at H = a/2)")
        return float(optimize.brentq(lambda h: self.load(h) - w, 1e-9 * top, top, xtol=1e-13))

    def stiffness(self, load: float) -> float:
        """The tangent stiffness ``dW/dH`` [N/m] at a load [N] (central difference).

        Parameters
        ----------
        load : float
            ``W`` [N].

        Returns
        -------
        float
            ``dW/dH`` [N/m].
        """
        return self.slope(self.deflection(load))

    def slope(self, deflection: float) -> float:
        """The tangent stiffness ``dW/dH`` [N/m] at a deflection [m] (central difference).

        Parameters
        ----------
        deflection : float
            ``H`` [m], ``> 0``.

        Returns
        -------
        float
            ``dW/dH`` [N/m].
        """
        dh = 1e-4 * deflection
        return (self.load(deflection + dh) - self.load(deflection - dh)) / (2.0 * dh)

    def _solve(self, h: float) -> tuple[float, float]:
        return _contact(self.radius, float(h), self.K, self.S, self.tread_compliance)


@lru_cache(maxsize=4096)
def _contact(radius: float, h: float, K: float, S: float, c: float) -> tuple[float, float]:
    """Load parameter and patch length of the contact, kept: a fit asks for the same band at
    the same deflection again (the deflection under a load, then its patch length)."""
    sol = solve_contact(radius, h, K, S=S, tread_compliance=c)
    return float(sol.load_parameter), float(sol.patch_length)


def _curve(band: StaticBand, nominal_load: float) -> tuple[FloatArray, FloatArray]:
    """Deflections and loads of the band over :data:`LOAD_RANGE` times ``FNOMIN``."""
    lo, hi = (band.deflection(f * nominal_load) for f in LOAD_RANGE)
    h = np.linspace(lo, hi, _SAMPLES)
    return h, np.array([band.load(float(x)) for x in h])


def vertical_parameters(
    band: StaticBand, nominal_load: float, unloaded_radius: float
) -> dict[str, float]:
    """``FNOMIN``, ``VERTICAL_STIFFNESS`` and ``Q_FZ2`` of the band's vertical curve.

    Parameters
    ----------
    band : StaticBand
        The band.
    nominal_load : float
        ``FNOMIN`` [N].
    unloaded_radius : float
        ``UNLOADED_RADIUS`` R0 [m] of the MF model.

    Returns
    -------
    dict
        ``FNOMIN`` [N], ``VERTICAL_STIFFNESS`` [N/m], ``Q_FZ2`` [-], ``Q_FZ1`` [-] (implied)
        and ``rms_error`` [N] of the MF curve against the band's.
    """
    fz0 = check_scalar_positive("nominal_load", nominal_load)
    r0 = check_scalar_positive("unloaded_radius", unloaded_radius)
    cz = band.stiffness(fz0)
    h, w = _curve(band, fz0)
    limit = 0.25 * (cz * r0 / fz0) ** 2  # Q_FZ1 real: 4 Q_FZ2 <= (Cz R0/Fz0)^2

    def misfit(q2: float) -> float:
        model = vertical_force(
            h, unloaded_radius=r0, nominal_load=fz0, vertical_stiffness=cz, q_fz2=q2
        )
        return float(np.sum((np.asarray(model) - w) ** 2))

    best = optimize.minimize_scalar(misfit, bounds=(-limit, limit * (1 - 1e-9)), method="bounded")
    q2 = float(best.x)
    return {
        "FNOMIN": fz0,
        "VERTICAL_STIFFNESS": cz,
        "Q_FZ2": q2,
        "Q_FZ1": q_fz1_from_stiffness(cz, r0, fz0, q2),
        "rms_error": float(np.sqrt(misfit(q2) / h.size)),
    }


def contact_patch_parameters(
    band: StaticBand, nominal_load: float, unloaded_radius: float, vertical_stiffness: float
) -> dict[str, float]:
    """``Q_RA1``, ``Q_RA2`` fitted to the band's patch half-length over the load range,
    through its value at ``FNOMIN`` exactly.

    Parameters
    ----------
    band : StaticBand
        The band.
    nominal_load : float
        ``FNOMIN`` [N].
    unloaded_radius : float
        R0 [m].
    vertical_stiffness : float
        Cz [N/m] (of :func:`vertical_parameters`).

    Returns
    -------
    dict
        ``Q_RA1``, ``Q_RA2`` [-] and ``rms_error`` [m] of the half-length.
    """
    h, w = _curve(band, nominal_load)
    half = 0.5 * np.array([band.patch_length(float(x)) for x in h])
    r0 = unloaded_radius
    xi = w / (vertical_stiffness * r0)
    # through the band's own half-length at FNOMIN exactly (what a vehicle model reads first):
    # Q_RA2 = (a0/R0 - Q_RA1 sqrt(xi0))/xi0, and Q_RA1 by least squares over the range
    xi0 = nominal_load / (vertical_stiffness * r0)
    a0 = 0.5 * band.patch_length(band.deflection(nominal_load))
    base = r0 * xi * (a0 / r0) / xi0
    slope = r0 * (np.sqrt(xi) - xi * np.sqrt(xi0) / xi0)
    q1 = float(np.dot(slope, half - base) / np.dot(slope, slope))
    q2 = (a0 / r0 - q1 * np.sqrt(xi0)) / xi0
    model = r0 * (q1 * np.sqrt(xi) + q2 * xi)
    error = float(np.sqrt(np.mean((model - half) ** 2)))
    return {"Q_RA1": q1, "Q_RA2": float(q2), "rms_error": error}


def pressure_parameter(
    pressures: FloatArray, stiffnesses: FloatArray, nominal_pressure: float
) -> float:
    """``PFZ1`` from tangent stiffnesses at several pressures (least squares through ``p0``).

    ``Cz(p)/Cz(p0) - 1 = PFZ1 (p - p0)/p0`` with ``Cz(p0)`` interpolated linearly.

    Parameters
    ----------
    pressures : ndarray
        Inflation pressures [Pa] (two or more).
    stiffnesses : ndarray
        The band's tangent stiffness at ``FNOMIN`` at each [N/m].
    nominal_pressure : float
        ``NOMPRES`` p0 [Pa].

    Returns
    -------
    float
        ``PFZ1`` [-].

    Examples
    --------
    >>> pressure_parameter(np.array([2e5, 3e5]), np.array([2e5, 2.6e5]), 2e5)
    0.6
    """
    p = np.asarray(pressures, dtype=float)
    c = np.asarray(stiffnesses, dtype=float)
    if p.size < 2:
        raise ParameterError("pressures", p.size, ">= 2 for PFZ1")
    slope, intercept = np.polyfit(p, c, 1)
    c0 = slope * nominal_pressure + intercept
    return float(round(slope * nominal_pressure / c0, 12))


def structural_parameters(
    *,
    radius: float,
    width: float,
    thickness: float,
    modulus: float,
    density: float,
    K: float,
    S: float = 0.0,
    tangential_modulus: float = 0.0,
) -> dict[str, float]:
    """``BELT_MASS``, ``BELT_IYY``, ``FREQ_LONG`` and ``FREQ_WINDUP`` of the band.

    Parameters
    ----------
    radius, width, thickness : float
        ``a``, ``b``, ``h`` [m].
    modulus : float
        ``E`` [Pa].
    density : float
        ``rho`` [kg/m^3].
    K, S : float
        Foundation ratio and tension group [-].
    tangential_modulus : float
        ``k_t`` [Pa]; 0 gives no wind-up stiffness (``FREQ_WINDUP`` 0).

    Returns
    -------
    dict
        ``BELT_MASS`` [kg], ``BELT_IYY`` [kg m^2], ``FREQ_LONG`` and ``FREQ_WINDUP`` [Hz].

    Examples
    --------
    >>> s = structural_parameters(radius=0.3, width=0.2, thickness=0.01, modulus=2e8,
    ...                           density=1000.0, K=300.0)
    >>> round(s["BELT_MASS"], 4)
    3.7699
    """
    mass = 2.0 * np.pi * radius * width * thickness * density
    f = natural_frequencies(
        np.array([0, 1]), radius=radius, thickness=thickness, modulus=modulus, density=density,
        K=K, pressure=0.0, tangential_modulus=tangential_modulus, model="inextensible",
    )  # fmt: skip
    del S  # the rigid-ring modes n = 0, 1 do not feel the tension: S (n^2 - 1) n^2 vanishes
    return {
        "BELT_MASS": float(mass),
        "BELT_IYY": float(mass * radius**2),
        "FREQ_LONG": float(f[1]),
        "FREQ_WINDUP": float(f[0]),
    }
