"""Frequency response of the band: a harmonic line load on the band, or the hub shaken.

Two inputs, both along the line ``d`` from the hub toward the band at ``theta = 0`` and
positive inward there (the direction of the road's push on a tire standing on it):

``force``
    A radial line load ``F0 exp(i omega t)`` across the band at ``theta = 0``, the axle fixed.
``displacement``
    The hub moves by ``u0 exp(i omega t)`` along ``d``, the band free; the foundation acts on
    the motion of the band relative to the hub.

**Modal superposition.**  With ``zeta = sum_n W_n cos(n theta)`` (the shapes of
:mod:`tireshell.dynamics.shapes`) each model's equation of motion (Eq. 9 with its foundation
damping, the pressure ``-c dzeta/dt``; or the inextensible band, whose modal mass per radial
amplitude is ``1/g_n``) decouples, in the report's time ``tau = t/(a sqrt(rho/E))``, into

    W_n'' + cbar g_n W_n' + alpha^2 lambda_n W_n = alpha^2 g_n q_n + [n = 1] g_1 f(Omega) Z,

with ``lambda_n = Omega_n^2/alpha^2`` (:func:`~tireshell.dynamics.modes.modal_stiffness`),
``g_n`` the radial share of the modal mass (:func:`~tireshell.dynamics.modes.radial_share`),
``cbar = c/(h sqrt(rho E))`` (:func:`~tireshell.dynamics.modes.damping_parameter`), ``q_n`` the
Fourier coefficient of the radial load ``q = pbar/alpha^2`` and ``Z = u0/a``.  A line load of
dimensionless magnitude ``F = F0/load_scale`` (``load_scale = b E h^3/(12 a^2)``, as in the
contact problem, :func:`~tireshell.band.groups.load_scale`) has ``q_0 = F/(2 pi)`` and
``q_n = F/pi``.  The hub's displacement ``Z (cos theta, sin theta)`` (radial inward,
tangential) is a rigid translation: it loads the ``n = 1`` mode alone, through the foundation's
dynamic stiffness per ``E h/a``

    f(Omega) = alpha^2 (K + K_t) + i Omega cbar

(radial springs and dampers, and the tangential springs ``k_t`` of the ``inextensible`` model;
``K_t = 0`` for ``report``).  Per mode the steady response is ``W_n = H_n(Omega) (q_n + ...)``
with the modal receptance

    H_n(Omega) = alpha^2 g_n / D_n(Omega),   D_n = alpha^2 lambda_n - Omega^2 + i Omega cbar g_n,

and the band's radial displacement is ``w(theta) = a sum_n W_n cos(n theta)`` [m].

**The hub force.**  The foundation presses on the band with ``-(k + i omega c)(zeta - zeta_h)``
(radial, inward) and ``-k_t (psi - psi_h)`` (tangential).  Along ``d`` only the ``cos theta``
and ``sin theta`` parts have a resultant (every other order integrates to zero over the
circle), so the force the foundation passes to the hub, positive along ``d``, is

    F_hub = pi b E h f(Omega) (W_1 - Z).

With the axle fixed (``Z = 0``) it is ``F0 f/(D_1/g_1)``: the transmissibility of a single
degree of freedom, 1 at ``omega = 0``.  With the hub shaken, ``W_1 = f g_1 Z/D_1`` and
``W_1 - Z = Omega^2 Z/D_1``: the band follows the hub at low frequency and the hub carries the
band's inertia, ``F_hub = M_1 omega^2 X`` with the band's (modal) mass ``M_1`` (the whole band
mass for ``inextensible``, half of it for ``report``, whose inertia is radial only) and its
displacement ``X``.

**Truncation** (force input; the hub input has ``n = 1`` only).  The orders ``0..N`` are kept,
``N`` chosen so that beyond it ``alpha^2 lambda_n >= 2 Omega^2`` and ``P_n >= (n^2-1)^2/2``;
then ``|H_n| <= 2/P_n <= 4/(n^2-1)^2`` and the terms left out are at most
``(F/pi) 4/(3 (N-1)^3)`` in ``zeta`` at any angle.  Each frequency's ``N`` makes that bound
at most ``rtol`` times the sum of the magnitudes of the terms kept (found from a lower bound of
that sum, the terms up to the first admissible order); :attr:`FrequencyResponse.truncation`
gives the bound reached, :attr:`FrequencyResponse.orders` the largest ``N``.  The bound is
relative to that sum, hence to the value itself where the terms add (at rest, all are
positive) but not near an antiresonance, where they cancel.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (7a), (9), (11), (17).
.. [2] Soedel, W., "Vibrations of Shells and Plates", 3rd ed., Marcel Dekker, 2004, Ch. 8
       (forced response of shells by modal expansion).
.. [3] Thomson, W. T., "Theory of Vibration with Applications", 4th ed., Prentice Hall, 1993,
       Ch. 3 (transmissibility of force and of base motion).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..band.groups import load_scale, time_scale
from ..common.checks import (
    as_float_array,
    check_nonnegative,
    check_positive,
    check_range,
    reject_first,
)
from ..common.errors import ParameterError
from .modes import band_groups, check_model, damping_parameter, modal_stiffness, radial_share

__all__ = ["EXCITATIONS", "FrequencyResponse", "frequency_response", "modal_receptance"]

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

#: The inputs of :func:`frequency_response`.
EXCITATIONS = ("force", "displacement")

#: Largest order kept in the modal sum (a tolerance needing more is refused).
MAX_ORDER = 1 << 20

#: Complex values computed at once (frequencies times orders), to bound the memory.
_BLOCK = 1 << 21


def modal_receptance(
    n: ArrayLike,
    omega: ArrayLike,
    K: ArrayLike,
    S: ArrayLike = 0.0,
    K_t: ArrayLike = 0.0,
    *,
    alpha2: ArrayLike,
    cbar: ArrayLike = 0.0,
    model: str = "report",
) -> ComplexArray:
    """``H_n = alpha^2 g_n/(alpha^2 lambda_n - Omega^2 + i Omega cbar g_n)``: ``W_n`` per ``q_n``.

    Parameters
    ----------
    n : array_like
        Mode orders, non-negative integers [-].
    omega : array_like
        Circular frequency in the report's time, ``Omega = omega a sqrt(rho/E)`` [-], ``>= 0``.
    K, S, K_t : array_like
        Foundation ratio, tension group and tangential foundation ratio [-].
    alpha2 : array_like
        ``alpha^2 = h^2/(12 a^2)`` [-], ``> 0``.
    cbar : array_like, optional
        Damping ``c/(h sqrt(rho E))`` [-], ``>= 0``.
    model : {"report", "inextensible"}
        The inertia model.

    Returns
    -------
    ndarray of complex
        ``H_n`` [-], broadcast over the inputs; 0 where the mode has no radial motion
        (``n = 0`` of ``inextensible``).

    Raises
    ------
    ParameterError
        Naming ``omega`` when it is an undamped natural frequency (the response is infinite).

    Examples
    --------
    At ``Omega = 0`` the report model's ``H_n`` is the static compliance ``1/P_n``:

    >>> modal_receptance([0, 2], 0.0, 336.0, alpha2=1e-4).real.tolist()
    [0.002967359050445104, 0.002898550724637681]
    """
    d, top = _denominator(n, omega, K, S, K_t, alpha2, cbar, model)
    return _divide(top, d, "omega", np.broadcast_to(as_float_array("omega", omega), d.shape))


def _denominator(
    n: ArrayLike,
    omega: ArrayLike,
    K: ArrayLike,
    S: ArrayLike,
    K_t: ArrayLike,
    alpha2: ArrayLike,
    cbar: ArrayLike,
    model: str,
) -> tuple[ComplexArray, FloatArray]:
    """``D_n(Omega)`` and the numerator ``alpha^2 g_n``, broadcast together."""
    w = check_nonnegative("omega", omega)
    a2 = check_positive("alpha2", alpha2)
    c = check_nonnegative("cbar", cbar)
    g = radial_share(n, model)
    d = a2 * modal_stiffness(n, K, S, K_t, model=model) - w**2 + 1j * w * c * g
    top = np.broadcast_to(a2 * g, d.shape)
    return d, top


def _divide(top: FloatArray, d: ComplexArray, name: str, value: FloatArray) -> ComplexArray:
    """``top/d``, 0 where ``top`` is 0; an infinite response is refused naming ``name``."""
    reject_first(
        name,
        value,
        (d == 0.0) & (top != 0.0),
        "not a natural frequency of the undamped band (the response is infinite; give damping)",
    )
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(top == 0.0, 0.0, top / np.where(d == 0.0, 1.0, d))


@dataclass(frozen=True)
class FrequencyResponse:
    """The band's and the hub's response per unit input, at each frequency.

    Attributes
    ----------
    frequency : ndarray
        Frequencies [Hz].
    angle : ndarray
        Angles ``theta`` of the band response [rad] (0 is the load point).
    band : ndarray of complex
        Radial displacement of the band (inward, absolute), frequencies by angles, per unit
        input: [m/N] for a force, [m/m] for a hub displacement.
    hub_force : ndarray of complex
        Force of the foundation on the hub along the input direction, per unit input: [N/N]
        (the force transmissibility) or [N/m].
    excitation : str
        ``"force"`` or ``"displacement"``.
    model : str
        ``"report"`` or ``"inextensible"``.
    orders : int
        Highest order ``N`` kept in the modal sum.
    truncation : float
        Bound on the terms left out, relative to the sum of the magnitudes of those kept [-]
        (0 for the hub input, which excites ``n = 1`` alone).
    """

    frequency: FloatArray
    angle: FloatArray
    band: ComplexArray
    hub_force: ComplexArray
    excitation: str
    model: str
    orders: int
    truncation: float

    @property
    def band_unit(self) -> str:
        """Unit of :attr:`band`: ``"m/N"`` or ``"m/m"``."""
        return "m/N" if self.excitation == "force" else "m/m"

    @property
    def hub_unit(self) -> str:
        """Unit of :attr:`hub_force`: ``"N/N"`` or ``"N/m"``."""
        return "N/N" if self.excitation == "force" else "N/m"


def frequency_response(
    frequency: ArrayLike,
    *,
    radius: float,
    thickness: float,
    width: float,
    modulus: float,
    density: float,
    foundation_modulus: float | None = None,
    K: float | None = None,
    pressure: float = 0.0,
    tangential_modulus: float = 0.0,
    damping: float = 0.0,
    model: str = "report",
    excitation: str = "force",
    angle: ArrayLike = 0.0,
    rtol: float = 1e-9,
) -> FrequencyResponse:
    """Band receptance and hub force of the band under a harmonic load or hub motion.

    See the module docstring for the equations.

    Parameters
    ----------
    frequency : array_like
        Frequencies ``f`` [Hz], ``>= 0``.
    radius, thickness, width : float
        Band radius ``a``, thickness ``h`` and width ``b`` [m].
    modulus : float
        Young's modulus ``E`` [Pa].
    density : float
        Band density ``rho`` [kg/m^3].
    foundation_modulus : float, optional
        Radial foundation modulus ``k`` [Pa]; or give ``K``.
    K : float, optional
        Foundation ratio (Eq. 17) [-], instead of ``foundation_modulus``.
    pressure : float
        Inflation pressure ``p_i`` [Pa] (the tension group ``S``).
    tangential_modulus : float
        Tangential foundation modulus ``k_t`` [Pa]; ``inextensible`` only.
    damping : float
        Foundation damping ``c`` [Pa s] (the pressure ``-c dzeta/dt``), ``>= 0``.
    model : {"report", "inextensible"}
        The inertia model.
    excitation : {"force", "displacement"}
        A line load at ``theta = 0`` (axle fixed) or a hub displacement.
    angle : array_like
        Angles ``theta`` at which the band's displacement is given [rad].
    rtol : float
        Truncation tolerance of the modal sum (relative, see the module docstring),
        ``1e-14 .. 1e-2``.

    Returns
    -------
    FrequencyResponse
        The transfer functions.

    Raises
    ------
    ParameterError
        If an input is out of range, or a frequency is an undamped natural frequency
        (named ``frequency``).

    Examples
    --------
    The force transmissibility to the hub is 1 at rest:

    >>> r = frequency_response([0.0, 50.0], radius=0.3, thickness=0.01, width=0.2,
    ...                        modulus=1.5e8, density=1100.0, foundation_modulus=6e5,
    ...                        damping=500.0)
    >>> round(float(abs(r.hub_force[0])), 12), r.band_unit
    (1.0, 'm/N')
    """
    check_model(model)
    scalars = {"radius": radius, "thickness": thickness, "width": width, "modulus": modulus}
    scalars |= {"density": density, "pressure": pressure, "damping": damping}
    for name, value in scalars.items():
        if np.ndim(value) != 0:
            raise ParameterError(name, value, "a single number")
    if excitation not in EXCITATIONS:
        raise ParameterError("excitation", excitation, f"one of {', '.join(EXCITATIONS)}")
    f = np.atleast_1d(check_nonnegative("frequency", frequency))
    theta = np.atleast_1d(as_float_array("angle", angle))
    if f.ndim != 1 or theta.ndim != 1:
        raise ParameterError("frequency", f"{f.ndim}-d", "a number or a 1-d array")
    tol = float(check_range("rtol", rtol, 1e-14, 1e-2))
    check_positive("width", width)
    if model == "report" and tangential_modulus != 0.0:
        raise ParameterError(
            "tangential_modulus", tangential_modulus, "0 for the report model (radial inertia)"
        )
    a2, k, s, kt = (
        float(x)
        for x in band_groups(
            radius, thickness, modulus, foundation_modulus, K, pressure, tangential_modulus
        )
    )
    cbar = float(
        damping_parameter(thickness=thickness, modulus=modulus, density=density, damping=damping)
    )
    omega = 2.0 * np.pi * f * float(time_scale(radius, modulus, check_positive("density", density)))
    band = _Band(a2, k, s, kt, cbar, model)
    # the foundation's dynamic stiffness on n = 1 per E h/a, and the hub force per unit W_1 - Z
    stiffness = a2 * (k + kt) + 1j * omega * cbar
    per_w = np.pi * width * modulus * thickness * stiffness  # [N]
    d1, top1 = _denominator(1, omega, k, s, kt, a2, cbar, model)
    _divide(top1, d1, "frequency", f)
    if excitation == "displacement":
        z = 1.0 / radius  # Z per metre of hub motion
        w1 = stiffness * radial_share(1, model) * z / d1
        shapes = radius * w1[:, None] * np.cos(theta)[None, :]
        hub = per_w * omega**2 * z / d1  # W_1 - Z = Omega^2 Z/D_1, without the cancellation
        return FrequencyResponse(f, theta, shapes, hub, excitation, model, 1, 0.0)
    scale = load_scale(radius, width, thickness=thickness, modulus=modulus)  # [N] per unit F
    shapes, orders, bound = _line_load(band, omega, f, theta, tol)
    hub = per_w * top1 / d1 / (np.pi * scale)  # W_1 = H_1 q_1, q_1 = F/pi
    return FrequencyResponse(
        f, theta, radius * shapes / scale, hub, excitation, model, orders, bound
    )


@dataclass(frozen=True)
class _Band:
    """The dimensionless groups of one band: ``alpha^2, K, S, K_t, cbar`` and the model."""

    a2: float
    K: float
    S: float
    K_t: float
    cbar: float
    model: str


def _line_load(
    band: _Band, omega: FloatArray, f: FloatArray, theta: FloatArray, rtol: float
) -> tuple[ComplexArray, int, float]:
    """``zeta(theta)`` per unit dimensionless line load at 0; the largest order kept and the
    truncation bound reached (the largest of the frequencies).

    Each frequency gets its ``N`` from a lower bound of the sum of the magnitudes kept (the
    terms up to its first admissible order, all positive), then frequencies are summed in
    blocks of at most :data:`_BLOCK` terms."""
    first = _first_order(omega, band)
    start_n = int(np.max(first))  # capped: a huge frequency must not wrap round in int64
    if start_n > MAX_ORDER:
        raise ParameterError("rtol", rtol, f"reachable with at most {MAX_ORDER} orders")
    lower = np.empty(omega.size)
    for part in _blocks(np.full(omega.size, start_n)):
        n = np.arange(start_n + 1, dtype=float)
        terms = _terms(band, omega[part], f[part], n)
        lower[part] = np.sum(np.abs(terms) * (n[None, :] <= first[part, None]), axis=1)
    with np.errstate(divide="ignore", over="ignore"):
        needed = 2 + np.ceil((4.0 / (3.0 * np.pi * rtol * lower)) ** (1.0 / 3.0))
    wanted = np.maximum(first, needed)
    if not np.all(wanted <= MAX_ORDER):  # NaN and inf included, before the cast to int64
        raise ParameterError("rtol", rtol, f"reachable with at most {MAX_ORDER} orders")
    orders = wanted.astype(np.int64)
    out = np.empty((omega.size, theta.size), dtype=complex)
    worst = 0.0
    for part in _blocks(orders):
        n_max = int(np.max(orders[part]))
        n = np.arange(n_max + 1, dtype=float)
        terms = _terms(band, omega[part], f[part], n)
        tail = 4.0 / (3.0 * np.pi * (n_max - 1.0) ** 3)
        worst = max(worst, float(np.max(tail / np.sum(np.abs(terms), axis=1))))
        out[part] = _cosine_sum(terms, n, theta)
    return out, int(np.max(orders)), worst


def _first_order(omega: FloatArray, band: _Band) -> NDArray[np.int64]:
    """Smallest ``N`` beyond which ``alpha^2 lambda_n >= 2 Omega^2`` and
    ``P_n >= (n^2-1)^2/2`` (the conditions of the tail bound), at least 8."""
    u = np.maximum(np.sqrt(8.0) * omega / np.sqrt(band.a2), max(-2.0 * band.S, 0.0))
    # capped above MAX_ORDER (which the caller refuses) so that the cast cannot overflow
    first = np.minimum(np.ceil(np.sqrt(1.0 + u)) + 1, MAX_ORDER + 1.0)
    return np.maximum(8, np.nan_to_num(first, nan=MAX_ORDER + 1.0)).astype(np.int64)


def _blocks(orders: NDArray[np.int64]) -> list[slice]:
    """Consecutive frequencies, each run summing at most :data:`_BLOCK` terms (one at least)."""
    blocks, start = [], 0
    while start < orders.size:
        stop, top = start + 1, int(orders[start])
        while stop < orders.size and (stop - start + 1) * (max(top, orders[stop]) + 1) <= _BLOCK:
            top, stop = max(top, int(orders[stop])), stop + 1
        blocks.append(slice(start, stop))
        start = stop
    return blocks


def _terms(band: _Band, omega: FloatArray, f: FloatArray, n: FloatArray) -> ComplexArray:
    """``W_n = H_n q_n`` per unit line load ``F``, frequencies by orders."""
    d, top = _denominator(
        n[None, :], omega[:, None], band.K, band.S, band.K_t, band.a2, band.cbar, band.model
    )
    weight = np.where(n == 0.0, 0.5, 1.0) / np.pi  # q_n per unit F
    return _divide(top, d, "frequency", np.broadcast_to(f[:, None], d.shape)) * weight


def _cosine_sum(terms: ComplexArray, n: FloatArray, theta: FloatArray) -> ComplexArray:
    """``sum_n terms[:, n] cos(n theta)``, a block of angles at a time (bounded memory)."""
    out = np.empty((terms.shape[0], theta.size), dtype=complex)
    step = max(1, _BLOCK // n.size)
    for start in range(0, theta.size, step):
        part = slice(start, start + step)
        out[:, part] = terms @ np.cos(np.outer(n, theta[part]))
    return out
