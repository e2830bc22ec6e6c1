"""The spinning inextensible band: forward and backward waves, Bryan's factor, standing waves.

The band spins at ``w`` (``sigma = wbar/alpha`` with ``wbar = w a sqrt(rho/E) = V sqrt(rho/E)``).
In the ring frame the velocity of a point displaced by ``(w, v)`` is
``(w_t - w v, v_t + w (a + w))``; the kinetic energy keeps the Coriolis (gyroscopic) term
``2 w (w v_t - v w_t)`` and the centrifugal softening ``w^2 (w^2 + v^2)``.  A fraction ``phi``
(0..1) of the centrifugal force is carried by the band as hoop tension ``phi rho h a^2 w^2``
(the rest by the foundation); with inextensibility to second order that tension stiffens the
mode by ``phi sigma^2 (n^2-1)^2/n^2`` per radial amplitude.  For the wave
``zeta = W cos(n theta - Lambda tau)``, ``psi = (W/n) sin(...)`` (Eq. 7a) the averaged
Lagrangian gives, in units of ``alpha``,

    (n^2+1) Lambda^2 + 4 n sigma Lambda + (n^2+1) sigma^2 - (n^2 P_n + K_t)
        - phi sigma^2 (n^2-1)^2 = 0,
    Lambda = (-2 n sigma +- R)/(n^2+1),
    R^2 = (n^2+1)(n^2 P_n + K_t) + sigma^2 (n^2-1)^2 (phi (n^2+1) - 1),

the forward and backward waves of the ring frame, split by ``4 n sigma/(n^2+1)``; a pattern
precesses in the ring frame at ``2 sigma/(n^2+1)`` against the spin (Bryan's factor: at
``sigma (n^2-1)/(n^2+1)`` in the road frame).  Into the road frame each shifts by ``+- n sigma``:

    forward = (R - 2 n sigma)/(n^2+1) + n sigma,  backward = (R + 2 n sigma)/(n^2+1) - n sigma.

The backward wave stands still in the road frame when ``n^2 P_n + K_t = (1 - phi) sigma^2
(n^2-1)^2``: a standing-wave speed exists for every ``phi < 1`` (for ``n >= 2``; the rigid
translation ``n = 1`` is unaffected by the spin in the road frame) and for none at ``phi = 1``,
where the centrifugal tension stiffens each mode exactly as fast as the convection softens it.
``R^2 < 0`` (possible for ``phi < 1/(n^2+1)``) is a divergence in the ring frame, refused.

References
----------
.. [1] Bryan, G. H., "On the beats in the vibrations of a revolving cylinder or bell",
       Proc. Cambridge Phil. Soc. 7 (1890), 101-111.
.. [2] Huang, S. C. and Soedel, W., "Effects of Coriolis acceleration on the free and forced
       in-plane vibrations of rotating rings on elastic foundation", J. Sound Vib. 115 (1987),
       253-274.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..band.groups import time_scale
from ..common.checks import check_nonnegative, check_range, reject_first
from .modes import band_groups, check_orders, modal_stiffness
from .speed import StandingWave, check_groups

__all__ = ["rotating_critical_parameter", "rotating_frequencies", "rotating_waves"]

FloatArray = NDArray[np.float64]


def _check_fraction(fraction: ArrayLike) -> FloatArray:
    return check_range("fraction", fraction, 0.0, 1.0)


def rotating_waves(
    n: ArrayLike,
    K: ArrayLike,
    S: ArrayLike = 0.0,
    K_t: ArrayLike = 0.0,
    *,
    spin: ArrayLike,
    fraction: ArrayLike = 1.0,
) -> tuple[FloatArray, FloatArray]:
    """Road-frame frequencies of the forward and backward waves of order ``n``, in ``alpha``.

    Parameters
    ----------
    n : array_like
        Mode orders [-].
    K, S, K_t : array_like
        Foundation ratio, tension group and tangential foundation ratio [-].
    spin : array_like
        ``sigma = wbar/alpha`` [-], ``>= 0``.
    fraction : array_like, optional
        Share ``phi`` of the centrifugal force carried as hoop tension, ``0..1``.

    Returns
    -------
    forward, backward : ndarray
        ``Lambda/alpha`` in the road frame [-] (times ``alpha/(2 pi a sqrt(rho/E))`` in Hz);
        ``backward`` is negative above the standing-wave speed of that order.

    Examples
    --------
    At rest both are the inextensible frequency, ``sqrt(n^2 (n^2-1)^2/(n^2+1))`` when free:

    >>> f, b = rotating_waves(2, 0.0, spin=0.0)
    >>> round(float(f), 6), round(float(b), 6)
    (2.683282, 2.683282)
    """
    m = check_orders(n)
    sigma = check_nonnegative("spin", spin)
    phi = _check_fraction(fraction)
    stiff = (m**2 + 1.0) * modal_stiffness(m, K, S, K_t, model="inextensible")  # n^2 P_n + K_t
    r2 = (m**2 + 1.0) * stiff + sigma**2 * (m**2 - 1.0) ** 2 * (phi * (m**2 + 1.0) - 1.0)
    reject_first(
        "spin",
        np.broadcast_to(sigma, r2.shape).astype(float),
        r2 < 0.0,
        "below the speed at which a mode diverges in the ring frame (R^2 < 0)",
    )
    r = np.sqrt(r2)
    shift = 2.0 * m * sigma / (m**2 + 1.0)
    return r / (m**2 + 1.0) - shift + m * sigma, r / (m**2 + 1.0) + shift - m * sigma


def rotating_critical_parameter(
    K: ArrayLike, S: ArrayLike = 0.0, K_t: ArrayLike = 0.0, *, fraction: ArrayLike = 1.0,
    max_order: int = 10_000,
) -> tuple[FloatArray, FloatArray]:  # fmt: skip
    """Lowest ``sigma^2 = wbar^2/alpha^2`` of a standing wave and its order; ``inf`` if none.

    ``sigma_n^2 = (n^2 P_n + K_t)/((1 - phi)(n^2-1)^2)`` for ``n >= 2``, minimised over
    ``n = 2..max_order`` (it grows as ``n^2`` for large ``n``).

    Parameters
    ----------
    K, S, K_t : array_like
        Foundation ratio, tension group and tangential foundation ratio [-].
    fraction : array_like, optional
        Share ``phi`` of the centrifugal force carried as hoop tension, ``0..1``.
    max_order : int, optional
        Highest order scanned.

    Returns
    -------
    value : ndarray
        ``sigma^2`` [-]; ``inf`` where there is no standing wave (``phi = 1``).
    order : ndarray
        Its order ``n`` [-] (0 where there is none).

    Examples
    --------
    >>> v, n = rotating_critical_parameter(336.0, fraction=0.0)
    >>> int(n), round(float(v), 4)
    (5, 39.5833)
    >>> rotating_critical_parameter(336.0, fraction=1.0)[0].tolist()
    inf
    """
    phi = _check_fraction(fraction)
    k, s, kt = check_groups(K, S, K_t)  # the wave's order, about K^(1/4), is within max_order
    n = np.arange(2, max_order + 1, dtype=float)
    k, s, kt, phi = (np.asarray(x, dtype=float)[..., None] for x in (k, s, kt, phi))
    stiff = (n**2 + 1.0) * modal_stiffness(n, k, s, kt, model="inextensible")
    with np.errstate(divide="ignore"):
        values = stiff / ((1.0 - phi) * (n**2 - 1.0) ** 2)
    i = np.argmin(values, axis=-1)
    best = np.take_along_axis(values, i[..., None], axis=-1)[..., 0]
    return best, np.where(np.isfinite(best), n[i], 0.0)


def rotating_frequencies(
    n: ArrayLike,
    *,
    radius: float,
    thickness: float,
    modulus: float,
    density: float,
    speed: float,
    fraction: float = 1.0,
    foundation_modulus: float | None = None,
    K: float | None = None,
    pressure: float = 0.0,
    tangential_modulus: float = 0.0,
) -> tuple[FloatArray, FloatArray, StandingWave | None]:
    """Road-frame wave frequencies [Hz] of the band rolling at ``speed``, and its standing wave.

    The dimensional form of :func:`rotating_waves` and :func:`rotating_critical_parameter`:
    the spin parameter is ``sigma = V sqrt(rho/E)/alpha``, frequencies are ``alpha/(2 pi t0)``
    per unit of the report's time (``t0`` of :func:`~tireshell.band.groups.time_scale`), and
    the standing-wave speed is ``V = sqrt(E/rho) alpha sqrt(sigma^2)``.

    Parameters
    ----------
    n : array_like
        Mode orders, non-negative integers [-].
    radius, thickness : float
        Band radius ``a`` and thickness ``h`` [m].
    modulus : float
        Young's modulus ``E`` [Pa].
    density : float
        Band density ``rho`` [kg/m^3].
    speed : float
        Rolling speed ``V`` [m/s].
    fraction : float
        Share of the centrifugal force carried by the band as hoop tension, 0 to 1 [-].
    foundation_modulus, K : float, optional
        Foundation modulus ``k`` [Pa] or the ratio ``K`` [-] (one of them).
    pressure : float
        Inflation pressure ``p_i`` [Pa].
    tangential_modulus : float
        Tangential foundation modulus ``k_t`` [Pa].

    Returns
    -------
    forward, backward : ndarray
        Frequencies of the forward and backward waves [Hz].
    wave : StandingWave or None
        The lowest standing wave (speed [m/s], order, wavelength [m]), None when there is none.

    Raises
    ------
    ParameterError
        If an input is out of range, or a mode diverges in the ring frame (named ``spin``).

    Examples
    --------
    >>> fwd, bwd, wave = rotating_frequencies(
    ...     [2], radius=0.316, thickness=0.01, modulus=1.5e8, density=1100.0, speed=10.0,
    ...     foundation_modulus=6e5, tangential_modulus=1.5e5)
    >>> bool(fwd[0] > 0 and bwd[0] > 0), wave is None
    (True, True)
    """
    a2, k, s, kt = band_groups(
        radius, thickness, modulus, foundation_modulus, K, pressure, tangential_modulus
    )
    alpha = float(np.sqrt(a2))
    sigma = speed * np.sqrt(density / modulus) / alpha
    hz = alpha / (2 * np.pi * float(time_scale(radius, modulus, density)))
    forward, backward = rotating_waves(n, k, s, kt, spin=sigma, fraction=fraction)
    value, order = rotating_critical_parameter(k, s, kt, fraction=fraction)
    if not np.isfinite(value):
        return forward * hz, backward * hz, None
    v = float(np.sqrt(modulus / density) * alpha * np.sqrt(value))
    wave = StandingWave(np.asarray(v), np.asarray(order), np.asarray(2 * np.pi * radius / order))
    return forward * hz, backward * hz, wave
