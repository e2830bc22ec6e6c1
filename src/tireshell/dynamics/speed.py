"""The standing-wave (critical) speed of the rolling band.

In the road frame the band moves through the contact at the speed ``V = w a``:
``d/dt -> d/dt - w d/dtheta``.  A steady (road-fixed) deformation ``exp(i n theta)`` is free,
a standing wave, when the real part of the steady symbol vanishes; the damping only adds an
imaginary part (``- i cbar wbar n/alpha^2``) and does not move the speed.  With
``wbar = V sqrt(rho/E) = w`` in the report's time, and ``lambda_n = Omega_n^2/alpha^2`` the
modal stiffness of :func:`tireshell.dynamics.modes.modal_stiffness`:

``report``
    Eq. (9) with its centrifugal term ``rho h a w^2 (1 - zeta) a/(E h)``: the steady symbol is
    ``(n^2-1)^2 + S (n^2-1) + K - (wbar^2/alpha^2)(1 + n^2)`` (issue 8, point 4), so
    ``wbar_n^2 = alpha^2 P_n/(1 + n^2)``.  ``n = 0`` (``1 + K - S`` against the centrifugal
    load) is the uniform divergence of the band, of infinite wavelength.
``inextensible``
    The convected inertia of radial and tangential motion (mass ``(n^2+1)/n^2`` per radial
    amplitude), no centrifugal term (the spinning ring, with Coriolis forces and centrifugal
    tension, is another model): a standing wave of order ``n >= 1`` when the phase speed of
    the mode equals ``V``, ``wbar_n^2 = Omega_n^2/n^2 = alpha^2 (n^2 P_n + K_t)/(n^2 (n^2+1))``.

The critical speed is ``V = sqrt(E/rho) min_n wbar_n``.  Both ``wbar_n^2/alpha^2`` grow at least
as ``n^2 - 3 - |S|`` for ``n >= 2`` (``(n^2-1)^2/(n^2+1) >= n^2 - 3``), so the scan over ``n``
stops once that bound exceeds the best value found: the minimum is exact, and exists for every
band (``V = 0`` for a band without foundation, whose rigid translation is free).

In the large-radius limit (``n/a -> beta``) both tend to the beam on an elastic foundation
under a moving load, ``V^2 = min_beta (E I beta^2 + T + k_l/beta^2)/m
= (T + 2 sqrt(k_l E I))/m`` per unit length of the band: ``m = rho b h``,
``E I = E b h^3/12``, ``T = p_i b a`` and ``k_l = k b/a`` (the foundation pressure ``k zeta``
with ``zeta = w/a``).

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eq. (9).
.. [2] Fryba, L., "Vibration of Solids and Structures under Moving Loads", Noordhoff, 1972,
       Ch. 2 (the critical speed of a beam on an elastic foundation).
.. [3] Soedel, W., "Vibrations of Shells and Plates", 3rd ed., 2004 (ring modes).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..band.operator import BandOperator
from ..common.checks import check_positive, check_range
from .modes import band_groups, check_model, modal_stiffness

__all__ = [
    "GROUP_MAX",
    "TENSION_MAX",
    "StandingWave",
    "check_groups",
    "critical_speed",
    "critical_speed_parameter",
]

FloatArray = NDArray[np.float64]

#: Orders scanned per step (times the number of parameter sets, at most 2^22 values at once).
_BLOCK = 1 << 22
#: Orders of the first block; each next block doubles, up to :data:`_BLOCK`.
_FIRST_BLOCK = 64


class StandingWave(NamedTuple):
    """The lowest standing wave: speed, order and wavelength (arrays over parameter sets).

    Parameters
    ----------
    speed : ndarray
        Critical speed ``V`` [m/s].
    order : ndarray
        Its order ``n`` [-].
    wavelength : ndarray
        ``2 pi a/n`` [m], ``inf`` for ``n = 0``.
    """

    speed: FloatArray
    order: FloatArray
    wavelength: FloatArray


def _wave_parameter(
    n: FloatArray, K: FloatArray, S: FloatArray, K_t: FloatArray, model: str
) -> FloatArray:
    """``wbar_n^2/alpha^2`` for the orders ``n`` (last axis) of each parameter set."""
    lam = modal_stiffness(n, K, S, K_t, model=model)
    if model == "report":
        return lam / (1.0 + n**2)
    with np.errstate(divide="ignore"):
        return np.where(n == 0.0, np.inf, lam / np.maximum(n, 1.0) ** 2)


#: Largest ``K`` and ``K_t`` of a band whose standing wave is sought: the wave's order grows
#: like ``K^(1/4)``, 10^4 here (the large-radius limit of the beam on a foundation needs large K).
GROUP_MAX = 1e16
#: Largest ``|S|``: the orders to scan grow like ``sqrt(2 |S| + 2 sqrt(K))``, 1.4e6 here.
TENSION_MAX = 1e12


def check_groups(K: ArrayLike, S: ArrayLike, K_t: ArrayLike) -> tuple[FloatArray, ...]:
    """``K``, ``S`` and ``K_t`` as float arrays, checked finite, ``0 <= K, K_t <=``
    :data:`GROUP_MAX` and ``|S| <=`` :data:`TENSION_MAX`.

    Parameters
    ----------
    K, S, K_t : array_like
        Foundation ratio, tension group and tangential foundation ratio [-].

    Returns
    -------
    tuple of ndarray
        ``K``, ``S``, ``K_t`` [-].

    Raises
    ------
    ParameterError
        Naming the group out of range.

    Examples
    --------
    >>> [float(x) for x in check_groups(336.0, 12.0, 0.0)]
    [336.0, 12.0, 0.0]
    """
    return (
        check_range("K", K, 0.0, GROUP_MAX),
        check_range("S", S, -TENSION_MAX, TENSION_MAX),
        check_range("K_t", K_t, 0.0, GROUP_MAX),
    )


def critical_speed_parameter(
    K: ArrayLike, S: ArrayLike = 0.0, K_t: ArrayLike = 0.0, *, model: str = "report"
) -> tuple[FloatArray, FloatArray]:
    """``min_n wbar_n^2/alpha^2`` and its order ``n``, for each parameter set.

    Parameters
    ----------
    K : array_like
        Foundation ratio (Eq. 17) [-].
    S : array_like, optional
        Tension group [-].
    K_t : array_like, optional
        Tangential foundation ratio [-] (``inextensible`` only).
    model : {"report", "inextensible"}
        The model.

    Returns
    -------
    value : ndarray
        ``wbar^2/alpha^2`` at the critical speed [-].
    order : ndarray
        The order ``n`` of the standing wave [-].

    Examples
    --------
    For ``K = 336``, ``S = 0`` (report): ``min ((n^2-1)^2 + 336)/(n^2+1)`` is at ``n = 4``:

    >>> value, order = critical_speed_parameter(336.0)
    >>> round(float(value), 6), int(order)
    (33.0, 4)
    """
    k, s, kt = check_groups(K, S, K_t)
    BandOperator(k, s)  # checks S and the shapes once
    k, s, kt = np.broadcast_arrays(k, s, kt)
    best = np.full(k.shape, np.inf)
    order = np.zeros(k.shape)
    largest = max(1, _BLOCK // max(k.size, 1))
    block = min(_FIRST_BLOCK, largest)
    start = 0
    # the blocks double: a band whose wave is of low order (most) is done after a few dozen
    # orders; the first strict minimum is kept, so the blocks do not change the answer
    while np.any(start**2 - 3.0 - np.abs(s) <= best) or start < 2:
        n = np.arange(start, start + block, dtype=float)
        values = _wave_parameter(n, k[..., None], s[..., None], kt[..., None], check_model(model))
        i = np.argmin(values, axis=-1)
        low = np.take_along_axis(values, i[..., None], axis=-1)[..., 0]
        better = low < best
        best = np.where(better, low, best)
        order = np.where(better, n[i], order)
        start += block
        block = min(2 * block, largest)
    return best, order


def critical_speed(
    *,
    radius: ArrayLike,
    thickness: ArrayLike,
    modulus: ArrayLike,
    density: ArrayLike,
    foundation_modulus: ArrayLike | None = None,
    K: ArrayLike | None = None,
    pressure: ArrayLike = 0.0,
    tangential_modulus: ArrayLike = 0.0,
    model: str = "report",
) -> StandingWave:
    """The standing-wave speed of the band, its order and wavelength.

    Parameters
    ----------
    radius, thickness : array_like
        Band radius ``a`` and thickness ``h`` [m].
    modulus : array_like
        Young's modulus ``E`` [Pa].
    density : array_like
        Band density ``rho`` [kg/m^3], ``> 0``.
    foundation_modulus : array_like, optional
        Radial foundation modulus ``k`` [Pa]; or give ``K``.
    K : array_like, optional
        Foundation ratio (Eq. 17) [-].
    pressure : array_like, optional
        Inflation pressure ``p_i`` [Pa] (tension group ``S``).
    tangential_modulus : array_like, optional
        Tangential foundation modulus ``k_t`` [Pa] (``inextensible`` only).
    model : {"report", "inextensible"}
        The model.

    Returns
    -------
    StandingWave
        ``speed`` [m/s], ``order`` [-], ``wavelength`` [m].

    Examples
    --------
    >>> wave = critical_speed(radius=0.3, thickness=0.01, modulus=1e8, density=1000.0,
    ...                       foundation_modulus=3e5)
    >>> int(wave.order), round(float(wave.speed), 2)
    (6, 23.45)
    """
    a2, k, s, kt = band_groups(
        radius, thickness, modulus, foundation_modulus, K, pressure, tangential_modulus
    )
    value, order = critical_speed_parameter(k, s, kt, model=model)
    sound = np.sqrt(check_positive("modulus", modulus) / check_positive("density", density))
    speed = sound * np.sqrt(a2 * value)
    with np.errstate(divide="ignore"):
        wavelength = np.where(order == 0, np.inf, 2.0 * np.pi * np.asarray(radius) / order)
    return StandingWave(speed, order, wavelength)
