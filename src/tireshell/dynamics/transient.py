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

**The inextensible band** (``model="inextensible"``) keeps the tangential inertia that
inextensibility implies (:mod:`tireshell.dynamics.modes`), convected through the contact at
``V`` as in :mod:`tireshell.dynamics.speed` (no centrifugal term): per order ``m`` of
``zeta = sum Z_m exp(i m theta)``,

    mu_m (Z_m'' - 2 i m Omega Z_m' - m^2 Omega^2 Z_m) + gamma (Z_m' - i m Omega Z_m)
        + (P_m + K_t/m^2) Z_m = q_m,     mu_m = mu (1 + 1/m^2),

with ``P_m`` the band symbol and ``K_t`` the tangential foundation; ``Z_0 = 0`` (the mean
deflection of an inextensible ring is held by its hoop stress).  At rest its orders vibrate at
``omega0^2 (m^2 P_m + K_t)/(m^2 + 1)`` (modes), and a standing wave stands at the speed of
:func:`~tireshell.dynamics.speed.critical_speed`.  On the grid ``m^2`` is ``(4/h^2)
sin^2(m h/2)`` and ``m`` in the first derivatives ``sin(m h)/h``, as in the band operator's
difference form.  Its symbols are rational in ``m``: its steps are solved in the compliance
form (:mod:`tireshell.contact.stepping`) without the general solver's fallback.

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
from functools import partial
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..band.operator import BandOperator
from ..common.checks import check_nonnegative, check_scalar_positive
from ..common.errors import ParameterError
from ..contact.grid import check_nodes, grid
from ..contact.lcp import solve_lcp
from ..contact.limits import check_resolution, check_tread_compliance
from ..contact.solution import ContactSolverError, resultants
from ..contact.stepping import SteppingLcp
from ..contact.surfaces import Surface
from .axle import AxleState, QuarterCar
from .modes import check_model
from .scheme import Scheme

__all__ = [
    "Scheme",
    "TransientBand",
    "TransientRun",
    "axle_frame_frequencies",
    "dominant_frequency",
    "force_spectrum",
    "moved_surface",
    "run_transient",
    "start_axle_load",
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
    model : {"report", "inextensible"}
        The inertia (module docstring); default ``"report"``.
    K_t : float
        Tangential foundation ratio ``12 (k_t/E)(a/h)^3`` [-] (``inextensible`` only).
    """

    radius: float
    K: float
    S: float = 0.0
    omega0: float = 1.0
    gamma: float = 0.0
    speed: float = 0.0
    tread_compliance: float = 0.0
    model: str = "report"
    K_t: float = 0.0

    def __post_init__(self) -> None:
        check_scalar_positive("radius", self.radius)
        check_scalar_positive("omega0", self.omega0)
        check_nonnegative("gamma", self.gamma)
        check_nonnegative("speed", self.speed)
        check_tread_compliance(self.tread_compliance)
        check_model(self.model)
        check_nonnegative("K_t", self.K_t)
        if self.model == "report" and self.K_t != 0.0:
            raise ParameterError("K_t", self.K_t, "0 for the report model (radial inertia only)")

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
        model: str = "report",
        tangential_modulus: float = 0.0,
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
        model : {"report", "inextensible"}, optional
            The inertia model.
        tangential_modulus : float, optional
            Tangential foundation modulus ``k_t`` [Pa] (``inextensible``).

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
        K_t = 12.0 * tangential_modulus / modulus * (radius / thickness) ** 3
        return cls(
            radius, float(K), float(S), omega0, gamma, float(speed), tread_compliance, model, K_t
        )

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
        ``E`` of the module docstring [-] (times ``a^2 b`` and the pressure scale, i.e. the
        load scale times ``a``: a work [J]).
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
    deflection : ndarray
        The axle's deflection ``H`` against the level road at every time [m].
    sprung_height : ndarray
        The sprung mass's height from its start [m] (zero without a quarter car).
    axle_vertical, axle_horizontal : ndarray
        The force on the hub [-]: the road's force (``vertical``, ``horizontal``) less the
        rate of the band's momentum (:meth:`_Stepper.axle_force`); equal to the road's in
        steady rolling.
    snapshot_time : ndarray
        The times of ``zeta`` and ``pressure`` [s].
    radius : float
        The band's radius ``a`` [m].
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
    deflection: FloatArray = field(default_factory=lambda: np.zeros(0))
    sprung_height: FloatArray = field(default_factory=lambda: np.zeros(0))
    axle_vertical: FloatArray = field(default_factory=lambda: np.zeros(0))
    axle_horizontal: FloatArray = field(default_factory=lambda: np.zeros(0))
    snapshot_time: FloatArray = field(default_factory=lambda: np.zeros(0))
    radius: float = 1.0


class _Spectral:
    """The difference forms on the grid as ``rfft`` multipliers, per model, and inner products
    by Parseval's identity (the state of a run is kept as ``rfft`` coefficients).

    ``mass`` is the inertia per radial amplitude of each order: ``mu`` (``report``) or
    ``mu (1 + 1/m_h^2)`` (``inextensible``, ``m_h^2 = (4/h^2) sin^2(m h/2)`` the grid's
    ``m^2``); ``steady_symbol`` the steady rolling operator, ``step_symbol`` a step's
    (``None`` without ``dt``), ``gyro`` the multiplier of the velocity's gyroscopic term.
    Where ``zeta_0`` is held at 0 (``inextensible``) the symbols are infinite at ``m = 0``.
    """

    def __init__(self, band: TransientBand, dt: float | None, nodes: int, scheme: Scheme) -> None:
        h = 2.0 * np.pi / nodes
        m = np.asarray(np.fft.rfftfreq(nodes, d=1.0 / nodes), dtype=float)
        self.nodes, self.h = nodes, h
        slope = np.sin(m * h) / h  # the central difference, i s_h
        self.delta = 1j * slope
        # x . y = sum(weights * Re(X conj(Y))) for real x, y of rfft X, Y
        self.weights = np.full(m.size, 2.0 / nodes)
        self.weights[0] = 1.0 / nodes
        if nodes % 2 == 0:
            self.weights[-1] = 1.0 / nodes
        self.rest = np.real(np.asarray(BandOperator(band.K, band.S).fd_symbol(nodes)))
        self.steady: BandOperator | None = None
        if band.model == "report":
            self.mass = np.full(m.size, band.mu)
            self.steady = band.steady_operator()
            even = BandOperator(band.K, band.S, band.M) if band.M else None
            self.even = self.rest if even is None else np.real(np.asarray(even.fd_symbol(nodes)))
            self.steady_symbol = np.asarray(self.steady.fd_symbol(nodes), dtype=complex)
        else:
            self._inextensible(band, m, slope)
        self.gyro = -2.0 * self.mass * band.spin * self.delta
        self.step_symbol: NDArray[np.complex128] | None = None
        if dt is not None:
            mf, vf = scheme.mass_factor(dt), scheme.velocity_factor(dt)
            if band.model == "report":
                self.step = step_operator(band, dt, scheme)
                self.step_symbol = np.asarray(self.step.fd_symbol(nodes), dtype=complex)
            else:
                added = mf * self.mass + vf * (band.gamma + self.gyro)
                self.step_symbol = np.asarray(self.steady_symbol + added, dtype=complex)

    def _inextensible(self, band: TransientBand, m: FloatArray, slope: FloatArray) -> None:
        """The symbols of the inextensible band (module docstring), ``zeta_0`` held at 0."""
        m2 = (4.0 / self.h**2) * np.sin(0.5 * m * self.h) ** 2
        order = m2 > 0.0
        self.mass = np.full(m.size, band.mu)
        self.mass[order] = band.mu * (1.0 + 1.0 / m2[order])
        self.rest = self.rest.copy()
        self.rest[order] += band.K_t / m2[order]
        self.rest[~order] = np.inf
        self.even = self.rest - self.mass * band.spin**2 * m2
        if np.any(self.even[order] <= 0.0):
            raise ParameterError(
                "speed", band.speed, "below the standing-wave speed of the band (see modes)"
            )
        self.steady_symbol = self.even - 1j * band.gamma * band.spin * slope
        self.even[~order] = 0.0  # zeta_0 = 0: no energy there

    def dot(self, x: NDArray[np.complex128], y: NDArray[np.complex128]) -> float:
        return float(np.sum(self.weights * (x.real * y.real + x.imag * y.imag)))

    def energy(self, z: NDArray[np.complex128], v: NDArray[np.complex128], f0: float) -> float:
        """``E`` of the module docstring from the coefficients of ``zeta`` and ``zeta_t``."""
        stiff = float(np.sum(self.weights * self.even * (z.real**2 + z.imag**2)))
        kinetic = float(np.sum(self.weights * self.mass * (v.real**2 + v.imag**2)))
        return 0.5 * self.h * (kinetic + stiff) - self.h * f0 * float(z[0].real)

    def compliance(self, symbol: NDArray[np.complex128], tread: float) -> SteppingLcp:
        """The stepping LCP of ``symbol`` (its band operator for the fallback, if any)."""
        operator = None
        if self.steady is not None:
            operator = self.step if symbol is self.step_symbol else self.steady
        return SteppingLcp(_inverse(symbol) / self.h, self.nodes, tread=tread, operator=operator)


def _times(symbol: NDArray[Any], Z: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """``symbol * Z``, 0 where the symbol is infinite (an order held at 0)."""
    out = np.zeros(Z.shape, dtype=complex)
    finite = np.isfinite(symbol)
    out[finite] = symbol[finite] * Z[finite]
    return out


def _inverse(symbol: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """``1/symbol``, 0 where the symbol is infinite (an order held at 0)."""
    out = np.zeros_like(symbol)
    finite = np.isfinite(symbol)
    out[finite] = 1.0 / symbol[finite]
    return out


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
    axle: QuarterCar | None = None,
    load_scale: float | None = None,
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
    axle : QuarterCar, optional
        A free axle carried by a quarter car (:mod:`tireshell.dynamics.axle`), from the
        deflection ``height`` (a number) at ``t = 0``; default the axle held at ``height``.
        Each step's contact and the axle's motion are solved together (by a secant
        iteration on the axle height, to ``1e-12 a``).
    load_scale : float, optional
        Force per unit dimensionless load [N] (:func:`~tireshell.band.groups.load_scale`);
        needed with ``axle``.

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
    if axle is not None:
        if callable(height):
            raise ParameterError("height", height, "a number (the start) with a quarter car")
        if load_scale is None:
            raise ParameterError(
                "load_scale", None, "the force per unit load [N] with a quarter car"
            )
        scale = check_scalar_positive("load_scale", load_scale)
    plan = scheme or Scheme()
    spectral = _Spectral(band, step, n, plan)
    check_resolution(n, band.K, band.S)
    try:  # a step spreads a load over (mu/dt^2)^(-1/4): the grid must resolve that too
        stepped = spectral.step if band.model == "report" else step_operator(band, step, plan)
        check_resolution(n, stepped.K, band.S)
    except ParameterError as exc:
        raise ParameterError(
            "nodes", n, f"{exc.valid} (the step operator of dt = {step:g} s), or a larger dt"
        ) from None
    theta = grid(n)
    assert spectral.step_symbol is not None
    contact = spectral.compliance(spectral.step_symbol, band.tread_compliance)
    stepper = _Stepper(band, spectral, plan, step, contact, theta)

    def gap(t: float, deflection: float) -> FloatArray:
        seen = moved_surface(surface, band.speed * t)
        return seen.gap_values(band.radius, deflection, theta)

    start_deflection = float(at(0.0))
    state = stepper.start(gap(0.0, start_deflection), start)
    fz, fx = resultants(theta, state.force)
    hz, hx = fz, fx  # at rest in the axle frame: the hub carries the road's load
    records: dict[str, list[float]] = {
        "time": [0.0], "vertical": [fz], "horizontal": [fx], "axle_vertical": [hz],
        "axle_horizontal": [hx], "energy": [stepper.energy(state)], "contact_work": [0.0],
        "dissipated": [0.0], "contact": [int(np.count_nonzero(state.force))],
        "deflection": [start_deflection], "sprung": [0.0],
    }  # fmt: skip
    car = axle.start(hz * scale) if axle is not None else None
    lift = 0.0 if car is None else float(car.a[0])  # the axle's upward acceleration [m/s^2]
    state.A = state.A + lift * stepper.lift_hat / spectral.mass  # a released axle pulls it
    shapes, pressures, shot_times = [state.zeta.copy()], [state.force / spectral.h], [0.0]
    work = lost = 0.0
    # the dense blocks of a step's contact are a few hundred nodes: BLAS threads on them only
    # contend (on a loaded machine a factorisation took 100x longer with two threads)
    from threadpoolctl import threadpool_limits

    with threadpool_limits(1, user_api="blas"):
        for k in range(1, count + 1):
            t = k * step
            known = stepper.known(state, lift)
            if axle is None or car is None:
                deflection = float(at(t))
                lift_next = -_second_difference(at, t, step)
                new = stepper.advance(known, gap(t, deflection), lift_next)
            else:
                new, car = _axle_step(
                    stepper, known, partial(gap, t), axle, car, hz * scale, scale, start_deflection
                )
                deflection, lift_next = start_deflection - float(car.y[0]), float(car.a[0])
            w, d = stepper.powers(state, new)
            work, lost = work + w, lost + d
            state, lift = new, lift_next
            fz, fx = stepper.road_force(state.force)
            hz, hx = stepper.axle_force(state, lift)
            touching = float(np.count_nonzero(state.force))
            for key, value in (("time", t), ("vertical", fz), ("horizontal", fx),
                               ("axle_vertical", hz), ("axle_horizontal", hx),
                               ("energy", stepper.energy(state)), ("contact_work", work),
                               ("dissipated", lost), ("contact", touching),
                               ("deflection", deflection),
                               ("sprung", 0.0 if car is None else float(car.y[1]))):  # fmt: skip
                records[key].append(value)
            if k % record_every == 0:
                shapes.append(state.zeta)
                pressures.append(state.force / spectral.h)
                shot_times.append(t)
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
        general_solves=stepper.contact.general_solves,
        deflection=np.array(records["deflection"]),
        sprung_height=np.array(records["sprung"]),
        axle_vertical=np.array(records["axle_vertical"]),
        axle_horizontal=np.array(records["axle_horizontal"]),
        snapshot_time=np.array(shot_times),
        radius=band.radius,
    )


def start_axle_load(
    band: TransientBand, surface: Surface, deflection: float, nodes: int = 4096
) -> float:
    """The vertical force on the hub at the start of a run [-]: the road's, steady.

    The band rolling steadily on ``surface`` at ``t = 0`` (the default start of
    :func:`run_transient`); in units of the load scale.

    Parameters
    ----------
    band : TransientBand
        The band.
    surface : Surface
        The surface at ``t = 0``.
    deflection : float
        ``H`` [m].
    nodes : int, optional
        Grid size; default 4096.

    Returns
    -------
    float
        ``F_z`` on the hub [-].

    Examples
    --------
    >>> from tireshell.contact.surfaces import FlatRoad
    >>> from tireshell.contact.solve import solve_contact
    >>> b = TransientBand(0.3665, 336.0)
    >>> load = start_axle_load(b, FlatRoad(), 0.0254, 2048)
    >>> static = solve_contact(0.3665, 0.0254, 336.0, method="discrete", nodes=2048)
    >>> round(load / static.load_parameter, 9)  # at rest: the road's load
    1.0
    """
    n = check_nodes(nodes)
    theta = grid(n)
    spectral = _Spectral(band, None, n, Scheme())
    _, force = _steady_start(spectral, band, surface.gap_values(band.radius, deflection, theta))
    return resultants(theta, force)[0]


def _steady_start(
    spectral: _Spectral, band: TransientBand, g: FloatArray
) -> tuple[FloatArray, FloatArray]:
    """The band rolling steadily against the gap ``g``: ``zeta`` and the nodal forces.

    The report's band by the general contact solver on its steady operator, after its
    centrifugal growth; the inextensible band (no centrifugal term, a rational symbol) by
    the compliance form.
    """
    if spectral.steady is not None:
        steady = spectral.steady
        growth = steady.fd_solve(np.full(g.size, -band.M))  # the centrifugal growth
        first = solve_lcp(g - growth, steady, tread=band.tread_compliance)
        return growth + first.deflection, first.force
    result = spectral.compliance(spectral.steady_symbol, band.tread_compliance).solve(g)
    return result.deflection, result.force


def _second_difference(at: Callable[[float], float], t: float, dt: float) -> float:
    """``H''(t)`` of a prescribed deflection by the central difference (0 at the start)."""
    before = float(at(max(t - dt, 0.0)))
    return (float(at(t + dt)) - 2.0 * float(at(t)) + before) / dt**2


@dataclass
class _State:
    """The band at a time: ``rfft`` coefficients of ``zeta``, ``zeta_t``, ``zeta_tt`` and of
    the nodal contact forces, the forces and ``zeta`` on the grid."""

    Z: NDArray[np.complex128]
    V: NDArray[np.complex128]
    A: NDArray[np.complex128]
    F: NDArray[np.complex128]
    force: FloatArray
    zeta: FloatArray


@dataclass
class _Known:
    """What a step knows before its contact: the predictors and the free motion."""

    reach: NDArray[np.complex128]
    free_hat: NDArray[np.complex128]
    free: FloatArray
    previous: _State


class _Stepper:
    """The generalised-alpha step of the band (module docstring) on the ``rfft``
    coefficients, its contact by the stepping LCP, the axle force and the energy terms."""

    def __init__(
        self, band: TransientBand, spectral: _Spectral, scheme: Scheme, dt: float,
        contact: SteppingLcp, theta: FloatArray,
    ) -> None:  # fmt: skip
        self.band, self.spectral, self.scheme, self.dt = band, spectral, scheme, dt
        self.contact, self.theta = contact, theta
        self.cos, self.sin = np.cos(theta), np.sin(theta)
        if spectral.step_symbol is None:
            raise ParameterError("dt", None, "a time step for the step operator")
        self.step_symbol = spectral.step_symbol
        self.step_inverse = _inverse(spectral.step_symbol)
        n = spectral.nodes
        # the uniform part of the centrifugal pressure, in units of q (none: inextensible)
        self.f0 = -band.M if band.model == "report" else 0.0
        self.f0_hat = np.zeros(n // 2 + 1, dtype=complex)
        self.f0_hat[0] = self.f0 * n  # rfft of the constant f0
        self.damper = band.gamma + spectral.gyro  # the damping and the gyroscopic term
        # an axle accelerating up at 1 m/s^2 pulls the band by -mass_1 cos(theta)/a (the
        # inertia of its absolute motion, in the n = 1 order it loads alone): its rfft, and
        # the free motion it causes
        self.lift_hat = np.zeros(n // 2 + 1, dtype=complex)
        self.lift_hat[1] = -spectral.mass[1] / band.radius * n / 2.0
        self.lift_free_hat = (
            self.lift_hat * self.step_inverse * (1.0 - scheme.alpha_m) / (1.0 - scheme.alpha_f)
        )
        self.lift_free = np.fft.irfft(self.lift_free_hat, n=n)

    def start(self, g: FloatArray, start: FloatArray | None) -> _State:
        """At rest in the axle frame: steady rolling, or ``start`` held by its pressure."""
        sp, n, h = self.spectral, self.spectral.nodes, self.spectral.h
        if start is None:
            zeta, force = _steady_start(sp, self.band, g)
            Z, F = np.fft.rfft(zeta), np.fft.rfft(force)
            return _State(Z, np.zeros_like(Z), np.zeros_like(Z), F, force, zeta)
        # held at rest by the pressure of the band at rest where it touches the surface
        zeta = np.asarray(start, dtype=float)
        Z = np.fft.rfft(zeta)
        if sp.steady is None and abs(Z[0]) > 1e-9 * n * max(float(np.max(np.abs(zeta))), 1e-300):
            raise ParameterError("start", "a band of nonzero mean", "of zero mean (inextensible)")
        Z[0] = 0.0 if sp.steady is None else Z[0]
        touching = zeta - g <= 1e-9 * max(float(np.max(np.abs(zeta))), 1e-300)
        at_rest = np.fft.irfft(_times(sp.rest, Z), n=n)
        force = np.where(touching, np.maximum(at_rest, 0.0), 0.0) * h
        F = np.fft.rfft(force)
        A = (F / h + self.f0_hat - _times(sp.steady_symbol, Z)) / sp.mass
        if sp.steady is None:
            A[0] = 0.0  # zeta_0 held
        return _State(Z, np.zeros_like(Z), A, F, force, zeta)

    def known(self, s: _State, lift: float) -> _Known:
        """Everything of the equation at ``t + (1 - alpha) dt`` but ``L_step zeta_+``, ``q_+``
        and the axle's acceleration at the end of the step, divided by ``1 - alpha_f``."""
        am, af, gn, bn = (self.scheme.alpha_m, self.scheme.alpha_f, self.scheme.gamma,
                          self.scheme.beta)  # fmt: skip
        dt, mu, h = self.dt, self.spectral.mass, self.spectral.h
        reach = s.Z + dt * s.V + dt**2 * (0.5 - bn) * s.A  # zeta_+ with a_+ = 0
        a_known = -reach / (bn * dt**2)
        v_known = s.V + dt * (1.0 - gn) * s.A - gn / (bn * dt) * reach
        blend = (1.0 - af) * v_known + af * s.V  # the velocity the damping and gyro act on
        history = self.f0_hat + (
            af * (s.F / h + self.f0_hat)
            + am * lift * self.lift_hat
            - am * mu * s.A
            - (1.0 - am) * mu * a_known
            - self.damper * blend
            - af * self.steady_part(s.Z)
        ) / (1.0 - af)
        free_hat = history * self.step_inverse
        return _Known(reach, free_hat, np.fft.irfft(free_hat, n=self.spectral.nodes), s)

    def steady_part(self, Z: NDArray[np.complex128]) -> NDArray[np.complex128]:
        """``L_V zeta`` (0 at a held ``zeta_0 = 0``, where the symbol is infinite)."""
        return _times(self.spectral.steady_symbol, Z)

    def advance(
        self, known: _Known, g: FloatArray, lift: float, start: _State | None = None
    ) -> _State:
        """The band at the end of the step against the gap ``g``, the axle accelerating up
        by ``lift`` [m/s^2] then; the contact from the set of ``start`` (default the step
        before's)."""
        free = known.free + lift * self.lift_free
        begin = known.previous if start is None else start
        result = self.contact.solve(g - free, np.flatnonzero(begin.force))
        Z = known.free_hat + lift * self.lift_free_hat + result.force_hat * self.contact.symbol
        gn, bn, dt = self.scheme.gamma, self.scheme.beta, self.dt
        A = (Z - known.reach) / (bn * dt**2)
        V = known.previous.V + dt * ((1.0 - gn) * known.previous.A + gn * A)
        return _State(Z, V, A, result.force_hat, result.force, free + result.deflection)

    def road_force(self, force: FloatArray) -> tuple[float, float]:
        """:func:`~tireshell.contact.solution.resultants` of the nodal forces, with the
        angles' cosines and sines kept (the run asks twice a step)."""
        return float(force @ self.cos) + 0.0, float(-(force @ self.sin)) + 0.0

    def axle_force(self, s: _State, lift: float) -> tuple[float, float]:
        """``(F_z, F_x)`` on the hub [-]: the road's force less the rate of the band's momentum.

        The band's absolute radial acceleration is ``zeta_tt + (y''/a) cos(theta)`` (``y''``
        the axle's, up); its ``n = 1`` part, times ``mu``, is the band's momentum rate in the
        report's radial inertia.  The convected parts of Eq. (9) in the axle frame
        (``-2 mu Omega zeta_t'``, ``mu Omega^2 zeta''`` and the centrifugal ``-M zeta``) are
        left out of it: a band translated while it spins carries no net inertial force (its
        tangential inertia, which the report leaves out, cancels them), so in steady rolling
        the hub carries the road's load.
        """
        n, h = self.spectral.nodes, self.spectral.h
        fz, fx = self.road_force(s.force)
        rate = self.spectral.mass[1] * (s.A[1] + lift * n / (2.0 * self.band.radius))
        # sum x cos(theta) = Re X_1 and -sum x sin(theta) = Im X_1 (the signs of resultants)
        return fz - h * float(np.real(rate)) + 0.0, fx - h * float(np.imag(rate)) + 0.0

    def energy(self, s: _State) -> float:
        return self.spectral.energy(s.Z, s.V, self.f0)

    def powers(self, s: _State, new: _State) -> tuple[float, float]:
        """The contact's work and the damper's term of the energy identity over the step."""
        sp, dt = self.spectral, self.dt
        v_mid, z_mid = 0.5 * (s.V + new.V), 0.5 * (s.Z + new.Z)
        work = dt * sp.dot(0.5 * (s.F + new.F), v_mid)
        material = v_mid - self.band.spin * sp.delta * z_mid
        return work, dt * sp.h * self.band.gamma * sp.dot(v_mid, material)


def _axle_step(
    stepper: _Stepper,
    known: _Known,
    gap_at: Callable[[float], FloatArray],
    car: QuarterCar,
    state: AxleState,
    force_now: float,
    scale: float,
    start_deflection: float,
) -> tuple[_State, AxleState]:
    """One step of the band and the quarter car together.

    The axle height ``y`` at the end of the step fixes the gap and the axle's acceleration,
    hence the band, the hub force and (by the scheme's step of the quarter car) ``y`` again:
    a scalar fixed point, found by the secant method from the axle's predicted height.
    """
    matrices = car.matrices()
    scheme, dt = stepper.scheme, stepper.dt
    y_known = float(state.y[0] + dt * state.v[0] + dt**2 * (0.5 - scheme.beta) * state.a[0])

    latest: list[_State] = []  # the last iterate's band: its contact set starts the next

    def image(y: float) -> tuple[float, _State, AxleState]:
        lift = (y - y_known) / (scheme.beta * dt**2)
        band = stepper.advance(
            known, gap_at(start_deflection - y), lift, latest[-1] if latest else None
        )
        latest[:] = [band]
        fz = stepper.axle_force(band, lift)[0] * scale
        y1, v1, a1 = scheme.step(
            matrices, state.y, state.v, state.a, car.load(force_now), car.load(fz), dt
        )
        return float(y1[0]), band, AxleState(y1, v1, a1)

    guess = float(state.y[0] + dt * state.v[0] + 0.5 * dt**2 * state.a[0])
    tolerance = 1e-12 * stepper.band.radius
    previous: tuple[float, float] | None = None
    for _ in range(30):
        y_new, band, new_state = image(guess)
        residual = y_new - guess
        if abs(residual) <= tolerance:
            return band, new_state
        if previous is not None and residual != previous[1]:  # the secant's root
            step = -residual * (guess - previous[0]) / (residual - previous[1])
        else:  # the fixed point's image
            step = residual
        previous = (guess, residual)
        guess += step
    raise ContactSolverError(
        "the axle and the contact did not agree on the axle height in 30 iterations"
    )


def axle_frame_frequencies(band: TransientBand, orders: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """The free band's frequencies of order ``n`` seen from the axle at the band's speed [Hz].

    A wave ``exp(i (n theta - lambda t))`` of the undamped band solves
    ``mass_n (lambda^2 - 2 n Omega lambda) = E_n``, ``E_n`` the conservative part of the
    steady symbol (``report``: ``P_n - M (n^2 + 1)``; ``inextensible``: ``P_n + K_t/n^2 -
    mass_n n^2 Omega^2``) and ``mass_n`` the inertia per radial amplitude (module docstring):
    ``lambda = n Omega +- sqrt(n^2 Omega^2 + E_n/mass_n)``.  At rest both are the band's natural
    frequency (``modes``); at speed a forward and a backward wave split about it (for the
    inextensible band exactly by ``n Omega``: its waves are the modes at rest carried round).

    Parameters
    ----------
    band : TransientBand
        The band.
    orders : array_like
        Orders ``n >= 0`` (``n >= 1`` for the inextensible band).

    Returns
    -------
    forward, backward : ndarray
        ``|lambda_+|/(2 pi)`` and ``|lambda_-|/(2 pi)`` [Hz].

    Examples
    --------
    >>> b = TransientBand.of_band(0.3665, 0.00762, 2.0684e8, 1100.0, 336.0, speed=40 / 3.6)
    >>> forward, backward = axle_frame_frequencies(b, [1])
    >>> round(float(forward[0]), 1), round(float(backward[0]), 1)  # about 20.7 Hz at rest
    (25.0, 15.3)
    """
    n = np.asarray(orders, dtype=float)
    u = n**2 - 1.0
    P = u**2 + band.S * u + band.K
    W = band.spin
    if band.model == "report":
        mass = np.full(n.shape, band.mu)
        conservative = P - band.M * (n**2 + 1.0)
    else:
        if np.any(n < 1):
            raise ParameterError("orders", orders, ">= 1 for the inextensible band")
        mass = band.mu * (1.0 + 1.0 / n**2)
        conservative = P + band.K_t / n**2 - mass * n**2 * W**2
    root = np.sqrt(n**2 * W**2 + conservative / mass)
    return np.abs(n * W + root) / (2 * np.pi), np.abs(n * W - root) / (2 * np.pi)


def force_spectrum(time: FloatArray, force: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Amplitude spectrum of a force history sampled at equal steps, its linear trend removed.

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
    >>> f, amp = force_spectrum(t, 5.0 + 3.0 * t + 2.0 * np.sin(2 * np.pi * 50.0 * t))
    >>> float(f[np.argmax(amp)]), round(float(amp.max()), 2)
    (50.0, 2.0)
    """
    trend = np.polyval(np.polyfit(time, force, 1), time) if force.size > 1 else force.mean()
    window = np.hanning(force.size)
    amplitude = 2.0 * np.abs(np.fft.rfft((force - trend) * window)) / window.sum()
    frequency = np.fft.rfftfreq(force.size, d=float(time[1] - time[0]))
    return np.asarray(frequency, dtype=float), np.asarray(amplitude, dtype=float)


def dominant_frequency(time: FloatArray, force: FloatArray, after: float = 0.0) -> float:
    """Frequency [Hz] of the largest peak of :func:`force_spectrum` over ``time >= after``.

    The two lowest bins above 0 are left out: a decaying transient leaks its change of mean
    into them.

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
        The frequency of the highest bin from the third on [Hz]; 0 for fewer than 8 samples.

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
    return float(frequency[3 + int(np.argmax(amplitude[3:]))])
