"""Transient rolling: Eq. (9) in time with the unilateral contact, on the band operator.

In the frame of the axle the band material moves through the contact at ``V = Omega a``
(``d/dt -> d/dt - Omega d/dtheta``, as for steady rolling, :mod:`tireshell.dynamics.steady`).
Divided by the pressure scale ``E h^3/(12 a^3)`` (:func:`~tireshell.band.groups.pressure_scale`)
Eq. (9) with the convention's damping pressure ``-c dzeta/dt`` reads

    mu (zeta_tt - 2 Omega zeta_t' ) + gamma zeta_t + L_V[zeta] = q - M,

with ``mu = 1/omega_0^2``, ``omega_0^2 = E h^2/(12 rho a^4)`` (the modes are
``omega_n^2 = omega_0^2 Lhat(n)``), ``gamma = 12 a^3 c/(E h^3)`` [s], ``L_V`` the steady rolling
operator ``BandOperator(K, S, M, D)`` (which holds the convected inertia ``mu Omega^2 zeta''``,
the centrifugal softening and the convected damping ``-gamma Omega zeta'``:
``M = mu Omega^2``, ``D = gamma Omega``) and ``-M`` the uniform part of the centrifugal pressure.
The term ``-2 mu Omega zeta_t'`` is gyroscopic: it does no work.

**The scheme** is the generalised-alpha method of Chung and Hulbert (:class:`Scheme`):
second order and A-stable for any spectral radius ``rho_inf`` in ``[0, 1]``.  ``rho_inf = 1`` is
Newmark's average acceleration (the trapezoidal rule), which for this linear system conserves
the energy exactly when nothing works on the band; below 1 (default 0.8) the modes beyond the
step are damped, so the nodes that strike the surface do not ring.  With Newmark's updates
(``beta``, ``gamma_N``) the equation at ``t + (1 - alpha) dt`` is

    L_step[zeta_+] = q_+ + r,
    L_step = L_V + m_f mu + v_f gamma + v_f (-2 mu Omega d/dtheta),

(``m_f = 4/dt^2``, ``v_f = 2/dt`` for the trapezoidal rule, :meth:`Scheme.mass_factor`) with
``r`` known from the step before.  ``L_step`` is again a band operator: ``L_V`` with
``K + m_f mu + v_f gamma`` in place of ``K`` and ``D + 2 v_f mu Omega`` in place of ``D``
(:func:`step_operator`).  So every step is the static contact problem of Eq. (12) for that
operator against the gap less the band's free motion ``L_step^-1 r``, solved in ``O(N)`` by the
contact solver (:func:`~tireshell.contact.lcp.solve_lcp`) from the previous step's contact set.

**Energy** (the trapezoidal rule): with ``E = (1/2) mu |zeta_t|^2 + (1/2) zeta . E_V zeta
+ M . zeta`` (``E_V`` the even part of ``L_V``), the scheme gives exactly, per step,

    E_+ - E = dt [ q_m . v_m - gamma v_m . (v_m - Omega delta zeta_m) ],

``m`` the averages over the step, ``delta`` the central difference: the power of the contact
pressure less the damper's dissipation in the material (``v - Omega zeta'`` is ``Dzeta/Dt``).

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (9), (12).
.. [2] Newmark, N. M., "A method of computation for structural dynamics", J. Eng. Mech. Div.
   ASCE 85 (1959) 67-94 (the average-acceleration scheme).
.. [4] Chung, J. and Hulbert, G. M., "A time integration algorithm for structural dynamics
   with improved numerical dissipation: the generalized-alpha method", J. Appl. Mech. 60
   (1993) 371-375.
.. [3] Hughes, T. J. R., *The Finite Element Method*, Dover, 2000, Sec. 9.1 (its order and
   stability, the energy identity for the trapezoidal rule).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from ..band.operator import BandOperator
from ..common.checks import check_nonnegative, check_scalar_positive
from ..common.errors import ParameterError
from ..contact.grid import check_nodes, grid
from ..contact.lcp import solve_lcp
from ..contact.limits import check_resolution, check_tread_compliance
from ..contact.solution import resultants
from ..contact.stepping import SteppingLcp
from ..contact.surfaces import Surface

__all__ = [
    "Scheme",
    "TransientBand",
    "TransientRun",
    "dominant_frequency",
    "force_spectrum",
    "moved_surface",
    "run_transient",
    "step_operator",
]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class TransientBand:
    """The band's groups and time scales for a transient run.

    Attributes
    ----------
    radius : float
        Band radius ``a`` [m].
    K, S : float
        Foundation ratio (Eq. 17) and tension group [-].
    omega0 : float
        ``sqrt(E h^2/(12 rho a^4))`` [rad/s]: ``omega_n = omega0 sqrt(Lhat(n))``.
    gamma : float
        ``12 a^3 c/(E h^3)`` [s], the damping's time scale (``c`` the foundation damping [Pa s]).
    speed : float
        Rolling speed ``V`` [m/s], ``>= 0``.
    tread_compliance : float
        Tread compliance group [-]; default 0.
    """

    radius: float
    K: float
    S: float = 0.0
    omega0: float = 1.0
    gamma: float = 0.0
    speed: float = 0.0
    tread_compliance: float = 0.0

    def __post_init__(self) -> None:
        check_scalar_positive("radius", self.radius)
        check_scalar_positive("omega0", self.omega0)
        check_nonnegative("gamma", self.gamma)
        check_nonnegative("speed", self.speed)
        check_tread_compliance(self.tread_compliance)

    @classmethod
    def of_band(
        cls,
        radius: float,
        thickness: float,
        modulus: float,
        density: float,
        K: float,
        *,
        S: float = 0.0,
        damping: float = 0.0,
        speed: float = 0.0,
        tread_compliance: float = 0.0,
    ) -> TransientBand:
        """The band from its dimensions: ``omega0 = alpha/(a sqrt(rho/E))`` (Section III's
        time scale, :func:`~tireshell.band.groups.time_scale`) and ``gamma = D a/V`` with the
        damping group of :func:`~tireshell.band.groups.damping_group`.

        Parameters
        ----------
        radius, thickness : float
            ``a``, ``h`` [m].
        modulus : float
            ``E`` [Pa].
        density : float
            ``rho`` [kg/m^3].
        K : float
            Foundation ratio [-].
        S : float, optional
            Tension group [-].
        damping : float, optional
            Foundation damping ``c`` [Pa s].
        speed : float, optional
            ``V`` [m/s].
        tread_compliance : float, optional
            Tread compliance group [-].

        Returns
        -------
        TransientBand

        Examples
        --------
        >>> b = TransientBand.of_band(0.3665, 0.0076, 2.07e8, 1100.0, 336.0)
        >>> round(float(b.omega0 * np.sqrt(336.0) / (2 * np.pi)), 1)  # the n = 1 mode [Hz]
        20.7
        """
        from ..band.groups import alpha_squared, damping_group, time_scale

        omega0 = float(np.sqrt(alpha_squared(radius, thickness))) / float(
            time_scale(radius, modulus, density)
        )
        gamma = float(damping_group(radius, thickness, modulus, damping, 1.0)) * radius
        return cls(radius, float(K), float(S), omega0, gamma, float(speed), tread_compliance)

    @property
    def mu(self) -> float:
        """``1/omega0^2`` [s^2]."""
        return 1.0 / self.omega0**2

    @property
    def spin(self) -> float:
        """``Omega = V/a`` [rad/s]."""
        return self.speed / self.radius

    @property
    def M(self) -> float:
        """Speed group ``mu Omega^2`` [-]."""
        return self.mu * self.spin**2

    @property
    def D(self) -> float:
        """Damping group ``gamma Omega`` [-]."""
        return self.gamma * self.spin

    def steady_operator(self) -> BandOperator:
        """``L_V``: the steady rolling operator.

        Returns
        -------
        BandOperator
            ``BandOperator(K, S, M, D)``.

        Raises
        ------
        ParameterError
            Naming ``speed`` at or above a standing wave.
        """
        try:
            return BandOperator(self.K, self.S, self.M, self.D)
        except ParameterError as exc:
            if exc.name != "M":
                raise
            raise ParameterError(
                "speed", self.speed, "below the standing-wave speed of the band (see modes)"
            ) from None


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


def step_operator(band: TransientBand, dt: float, scheme: Scheme | None = None) -> BandOperator:
    """``L_step`` of a generalised-alpha step ``dt`` (module docstring).

    Parameters
    ----------
    band : TransientBand
        The band.
    dt : float
        Time step [s], ``> 0``.
    scheme : Scheme, optional
        Default :class:`Scheme` ``()`` (``rho_inf = 0.8``).

    Returns
    -------
    BandOperator
        ``L_V`` with ``K + m_f mu + v_f gamma`` and ``D + 2 v_f mu Omega`` (``m_f``, ``v_f``
        the :meth:`Scheme.mass_factor` and :meth:`Scheme.velocity_factor`; ``4/dt^2`` and
        ``2/dt`` for the trapezoidal rule).

    Examples
    --------
    >>> b = TransientBand(0.3, 336.0, omega0=30.0)
    >>> op = step_operator(b, 1e-3, Scheme(1.0))
    >>> round(op.K - 336.0, 6) == round(4 / 30.0**2 / 1e-6, 6)
    True
    """
    step = check_scalar_positive("dt", dt)
    s = scheme or Scheme()
    mass, velocity = s.mass_factor(step), s.velocity_factor(step)
    added = mass * band.mu + velocity * band.gamma
    return BandOperator(
        band.K + added, band.S, band.M, band.D + 2.0 * velocity * band.mu * band.spin
    )


def moved_surface(surface: Surface, distance: float) -> Surface:
    """The road-fixed ``surface`` seen from the axle after it has moved ``distance`` forward.

    Parameters
    ----------
    surface : Surface
        Positions measured at ``t = 0`` from below the axle.
    distance : float
        Distance travelled [m].

    Returns
    -------
    Surface
        A cleat or profile shifted back by ``distance``; a flat road or a drum (which turns
        under the fixed axle) unchanged.

    Raises
    ------
    ParameterError
        For a surface that does not move with the road (:meth:`Surface.travelled`).

    Examples
    --------
    >>> from tireshell.contact.surfaces import Cleat
    >>> moved_surface(Cleat(0.01, 0.02, position=0.5), 0.2).position
    0.3
    """
    if distance == 0.0:
        return surface
    return surface.travelled(distance)


@dataclass
class TransientRun:
    """Time histories of a transient run (dimensionless loads in units of the load scale).

    Attributes
    ----------
    time : ndarray
        Times [s] (``0`` the start).
    vertical, horizontal : ndarray
        ``F_z`` and ``F_x`` (positive forward) on the tire [-].
    energy : ndarray
        ``E`` of the module docstring [-] (times ``b a`` and the pressure scale: a work).
    contact_work, dissipated : ndarray
        The contact pressure's work on the band and the damper's term
        ``gamma v . (v - Omega delta zeta)`` of the energy identity, integrated since the start
        [-] (in the axle frame; not the material dissipation ``gamma |Dzeta/Dt|^2``, which
        differs by the road's work through the convected damping).
    contact_nodes : ndarray
        Nodes in contact.
    zeta : ndarray
        The band at the recorded times, shape ``(times, nodes)`` [-].
    theta : ndarray
        Node angles [rad].
    steps : int
        Time steps taken.
    pressure : ndarray
        The contact pressure at the recorded times [-].
    general_solves : int
        Steps whose contact did not settle from the previous step's set and went to the
        general solver (:class:`~tireshell.contact.stepping.SteppingLcp`).
    """

    time: FloatArray
    vertical: FloatArray
    horizontal: FloatArray
    energy: FloatArray
    contact_work: FloatArray
    dissipated: FloatArray
    contact_nodes: NDArray[np.int64]
    zeta: FloatArray
    theta: FloatArray
    steps: int
    pressure: FloatArray = field(default_factory=lambda: np.zeros((0, 0)))
    general_solves: int = 0


class _Spectral:
    """The difference forms on the grid as ``rfft`` multipliers, and inner products by
    Parseval's identity (the state of a run is kept as ``rfft`` coefficients)."""

    def __init__(self, band: TransientBand, dt: float, nodes: int, scheme: Scheme) -> None:
        h = 2.0 * np.pi / nodes
        m = np.fft.rfftfreq(nodes, d=1.0 / nodes)
        self.nodes, self.h = nodes, h
        self.steady = band.steady_operator()
        self.step = step_operator(band, dt, scheme)
        even = BandOperator(band.K, band.S, band.M) if band.M else BandOperator(band.K, band.S)
        self.even = np.real(np.asarray(even.fd_symbol(nodes)))
        self.rest = np.real(np.asarray(BandOperator(band.K, band.S).fd_symbol(nodes)))
        self.steady_symbol = np.asarray(self.steady.fd_symbol(nodes), dtype=complex)
        self.step_symbol = np.asarray(self.step.fd_symbol(nodes), dtype=complex)
        slope = np.sin(m * h) / h  # the central difference, i s_h
        self.delta = 1j * slope
        self.gyro = -2.0 * band.mu * band.spin * self.delta
        # x . y = sum(weights * Re(X conj(Y))) for real x, y of rfft X, Y
        self.weights = np.full(m.size, 2.0 / nodes)
        self.weights[0] = 1.0 / nodes
        if nodes % 2 == 0:
            self.weights[-1] = 1.0 / nodes

    def apply(self, multiplier: NDArray[np.complex128], values: FloatArray) -> FloatArray:
        return np.fft.irfft(np.fft.rfft(values) * multiplier, n=self.nodes)

    def solve(self, multiplier: NDArray[np.complex128], values: FloatArray) -> FloatArray:
        return np.fft.irfft(np.fft.rfft(values) / multiplier, n=self.nodes)

    def dot(self, x: NDArray[np.complex128], y: NDArray[np.complex128]) -> float:
        return float(np.sum(self.weights * (x.real * y.real + x.imag * y.imag)))

    def energy(
        self, z: NDArray[np.complex128], v: NDArray[np.complex128], mu: float, f0: float
    ) -> float:
        """``E`` of the module docstring from the coefficients of ``zeta`` and ``zeta_t``."""
        stiff = float(np.sum(self.weights * self.even * (z.real**2 + z.imag**2)))
        return 0.5 * self.h * (mu * self.dot(v, v) + stiff) - self.h * f0 * float(z[0].real)


def run_transient(
    band: TransientBand,
    surface: Surface,
    height: Callable[[float], float] | float,
    duration: float,
    dt: float,
    nodes: int = 4096,
    *,
    start: FloatArray | None = None,
    snapshots: int | None = None,
    scheme: Scheme | None = None,
    progress: Callable[[float], None] | None = None,
) -> TransientRun:
    """Integrate Eq. (9) with the unilateral contact (module docstring).

    Parameters
    ----------
    band : TransientBand
        The band.
    surface : Surface
        The road-fixed surface, positions at ``t = 0`` from below the axle.
    height : float or callable
        Deflection ``H`` of the axle against the level road [m]: fixed, or a function of
        time [s].
    duration : float
        Simulated time [s], ``> 0``.
    dt : float
        Time step [s], ``> 0``.
    nodes : int, optional
        Grid size; default 4096.
    start : ndarray, optional
        The band at ``t = 0``, still in the axle frame (``zeta_t = 0``), held where it
        touches the surface by the pressure of the band at rest (``L_0 zeta``, e.g. a static
        contact solution); default the steady rolling solution on the surface at ``t = 0``.
    snapshots : int, optional
        Keep the band (and its pressure) at about this many times, evenly spaced, besides
        ``t = 0``; default every step.
    scheme : Scheme, optional
        The generalised-alpha parameters; default ``Scheme()`` (``rho_inf = 0.8``: the
        trapezoidal rule, ``Scheme(1.0)``, lets the nodes that strike the surface ring).
    progress : callable, optional
        Called with the fraction of the run done.

    Returns
    -------
    TransientRun

    Raises
    ------
    ParameterError
        For a value out of range (``dt``, ``duration``, ``nodes`` too coarse for the step
        operator, a speed at a standing wave).
    ContactSolverError
        If a step's contact problem is not solved.
    """
    T = check_scalar_positive("duration", duration)
    step = check_scalar_positive("dt", dt)
    n = check_nodes(nodes)
    if step > T:
        raise ParameterError("dt", step, f"<= the duration {T:g} s")
    count = int(np.ceil(T / step - 1e-9))
    record_every = 1 if snapshots is None else max(1, count // max(int(snapshots), 1))
    if count > 10_000_000:
        raise ParameterError("dt", step, f">= {T / 1e7:g} s (at most 1e7 steps for {T:g} s)")
    at = height if callable(height) else (lambda _t, h=float(height): h)
    plan = scheme or Scheme()
    spectral = _Spectral(band, step, n, plan)
    check_resolution(n, band.K, band.S)
    try:  # a step spreads a load over (mu/dt^2)^(-1/4): the grid must resolve that too
        check_resolution(n, spectral.step.K, band.S)
    except ParameterError as exc:
        raise ParameterError(
            "nodes", n, f"{exc.valid} (the step operator of dt = {step:g} s), or a larger dt"
        ) from None
    theta = grid(n)
    h = spectral.h
    mu, gamma, omega = band.mu, band.gamma, band.spin
    tread = band.tread_compliance
    f0 = -band.M  # the uniform part of the centrifugal pressure, in units of q
    f0_hat = np.zeros(n // 2 + 1, dtype=complex)
    f0_hat[0] = f0 * n  # rfft of the constant f0
    contact = SteppingLcp.of_operator(spectral.step, n, tread=tread)

    def gap(t: float) -> FloatArray:
        seen = moved_surface(surface, band.speed * t)
        return seen.gap_values(band.radius, at(t), theta)

    # the start: at rest in the axle frame, steady under the pressure it carries
    growth = spectral.solve(spectral.steady_symbol, np.full(n, f0))
    if start is None:
        first = solve_lcp(gap(0.0) - growth, spectral.steady, tread=tread)
        zeta = growth + first.deflection
        force = first.force
    else:  # held at rest by the pressure of the band at rest where it touches the surface
        zeta = np.asarray(start, dtype=float)
        touching = zeta - gap(0.0) <= 1e-9 * max(float(np.max(np.abs(zeta))), 1e-300)
        at_rest = spectral.apply(spectral.rest, zeta)
        force = np.where(touching, np.maximum(at_rest, 0.0), 0.0) * h
    # the acceleration the equation gives at t = 0 (zero for a steady start)
    a = (force / h + f0 - spectral.apply(spectral.steady_symbol, zeta)) / mu
    if start is None:
        a[:] = 0.0
    Z, A, F = np.fft.rfft(zeta), np.fft.rfft(a), np.fft.rfft(force)
    V = np.zeros_like(Z)
    active = np.flatnonzero(force > 0.0)

    records: dict[str, list[float]] = {
        "time": [0.0], "vertical": [], "horizontal": [],
        "energy": [spectral.energy(Z, V, mu, f0)],
        "contact_work": [0.0], "dissipated": [0.0], "contact": [active.size],
    }  # fmt: skip
    fz, fx = resultants(theta, force)
    records["vertical"].append(fz)
    records["horizontal"].append(fx)
    shapes = [zeta.copy()]
    pressures = [force / h]
    work = lost = 0.0
    am, af, gn, bn = plan.alpha_m, plan.alpha_f, plan.gamma, plan.beta
    damper = gamma + spectral.gyro  # on the velocity: the damping and the gyroscopic term
    for k in range(1, count + 1):
        t = k * step
        # everything of the generalised-alpha equation at t + (1 - alpha) dt but L_step zeta_+
        # and q_+, divided by 1 - alpha_f (module docstring), for the rfft coefficients
        reach = Z + step * V + step**2 * (0.5 - bn) * A  # zeta_+ with a_+ = 0
        a_known = -reach / (bn * step**2)
        v_known = V + step * (1.0 - gn) * A - gn / (bn * step) * reach
        blend = (1.0 - af) * v_known + af * V  # the velocity the damping and gyro act on
        history = f0_hat + (
            af * (F / h + f0_hat)
            - am * mu * A
            - (1.0 - am) * mu * a_known
            - damper * blend
            - af * spectral.steady_symbol * Z
        ) / (1.0 - af)
        free_hat = history / spectral.step_symbol
        free = np.fft.irfft(free_hat, n=n)
        result = contact.solve(gap(t) - free, active)
        new = free_hat + result.force_hat * contact.symbol
        a_new = (new - reach) / (bn * step**2)
        v_new = V + step * ((1.0 - gn) * A + gn * a_new)
        v_mid, z_mid = 0.5 * (V + v_new), 0.5 * (Z + new)
        work += step * spectral.dot(0.5 * (F + result.force_hat), v_mid)
        material = v_mid - omega * spectral.delta * z_mid
        lost += step * h * gamma * spectral.dot(v_mid, material)
        Z, V, A, F, force = new, v_new, a_new, result.force_hat, result.force
        active = np.flatnonzero(force > 0.0)
        fz, fx = resultants(theta, force)
        for key, value in (("time", t), ("vertical", fz), ("horizontal", fx),
                           ("energy", spectral.energy(Z, V, mu, f0)), ("contact_work", work),
                           ("dissipated", lost), ("contact", active.size)):  # fmt: skip
            records[key].append(value)
        if k % record_every == 0:
            shapes.append(free + result.deflection)
            pressures.append(force / h)
        if progress is not None and (k % 64 == 0 or k == count):
            progress(k / count)
    return TransientRun(
        time=np.array(records["time"]),
        vertical=np.array(records["vertical"]),
        horizontal=np.array(records["horizontal"]),
        energy=np.array(records["energy"]),
        contact_work=np.array(records["contact_work"]),
        dissipated=np.array(records["dissipated"]),
        contact_nodes=np.array(records["contact"], dtype=np.int64),
        zeta=np.array(shapes),
        theta=theta,
        steps=count,
        pressure=np.array(pressures),
        general_solves=contact.general_solves,
    )


def force_spectrum(time: FloatArray, force: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Amplitude spectrum of a force history sampled at equal steps, its mean removed.

    A Hann window; amplitudes scaled so that a sine of amplitude ``A`` on a bin shows ``A``.

    Parameters
    ----------
    time : ndarray
        Equally spaced times [s], at least 2.
    force : ndarray
        The force at those times [N].

    Returns
    -------
    frequency, amplitude : ndarray
        Frequencies [Hz] from 0 to Nyquist, and amplitudes [N].

    Examples
    --------
    >>> t = np.arange(0.0, 1.0, 1e-3)
    >>> f, amp = force_spectrum(t, 5.0 + 2.0 * np.sin(2 * np.pi * 50.0 * t))
    >>> float(f[np.argmax(amp)]), round(float(amp.max()), 2)
    (50.0, 2.0)
    """
    window = np.hanning(force.size)
    amplitude = 2.0 * np.abs(np.fft.rfft((force - force.mean()) * window)) / window.sum()
    frequency = np.fft.rfftfreq(force.size, d=float(time[1] - time[0]))
    return np.asarray(frequency, dtype=float), np.asarray(amplitude, dtype=float)


def dominant_frequency(time: FloatArray, force: FloatArray, after: float = 0.0) -> float:
    """Frequency [Hz] of the largest peak of :func:`force_spectrum` over ``time >= after``.

    Parameters
    ----------
    time : ndarray
        Equally spaced times [s].
    force : ndarray
        The force [N].
    after : float, optional
        Start of the part analysed [s] (after an obstacle); default 0.

    Returns
    -------
    float
        The frequency of the highest non-zero bin [Hz]; 0 for fewer than 8 samples.

    Examples
    --------
    >>> t = np.arange(0.0, 1.0, 1e-3)
    >>> dominant_frequency(t, np.sin(2 * np.pi * 37.0 * t))
    37.0
    """
    keep = time >= after
    if np.count_nonzero(keep) < 8:
        return 0.0
    frequency, amplitude = force_spectrum(time[keep], force[keep])
    return float(frequency[1 + int(np.argmax(amplitude[1:]))])
