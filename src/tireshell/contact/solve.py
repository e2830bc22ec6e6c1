"""Contact of the band with a rigid surface: the unilateral problem of Eq. (12).

On the whole circumference (periodic in ``theta``, axle fixed, frictionless, radial band
displacement as in the report)

    L[zeta] = zeta'''' + 2 zeta'' + (1 + K) zeta = q,
    zeta - g >= 0,   q >= 0,   q (zeta - g) = 0,

with ``g`` the gap function of the surface (:mod:`tireshell.surfaces`) and ``q = pbar/alpha^2``
the contact pressure, positive inward, which may contain concentrated line loads.  Three methods:

``method="exact"``
    For symmetric smooth surfaces (flat road, drum) the semi-analytic solution
    (:mod:`tireshell.contact_semianalytic`); for any other surface the discretised solution.
``method="discrete"``
    Finite differences on ``nodes`` points and a block-pivoting (active-set) solution of the
    resulting linear complementarity problem (:mod:`tireshell.contact_discrete`).
``method="report"``
    The report's criterion (Eq. 16) generalised: the band conforms to the surface wherever the
    pressure ``L[g]`` that holds it there is positive (inside the geometric intersection).

The vertical load carried is ``F = integral of q cos(theta)`` (line loads included), the force
``W = b E h^3/(12 a^2) F`` [N] (:attr:`tireshell.BandParameters.load_scale`).  The horizontal force
on the tire, positive forward, is ``-integral of q sin(theta)``.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (12)-(16).
.. [2] Hintermüller, M., Ito, K. and Kunisch, K., "The primal-dual active set strategy as a
   semismooth Newton method", SIAM J. Optim. 13 (2003) 865-888.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from ._validation import ParameterError
from .patch import check_K
from .surfaces import FlatRoad, Surface, _check_setting, surface_point  # noqa: F401

FloatArray = NDArray[np.float64]
Method = Literal["exact", "discrete", "report"]
METHODS = ("exact", "discrete", "report")
DEFAULT_NODES = 4096


class ContactSolverError(RuntimeError):
    """A solver failed to produce a solution satisfying the contact conditions."""


@dataclass(frozen=True)
class LineLoad:
    """A concentrated line load on the band: angle [rad] and magnitude ``F`` [-]."""

    theta: float
    magnitude: float


@dataclass(frozen=True)
class ContactSolution:
    """Solution of the contact problem, dimensionless (pressures as ``pbar/alpha^2``).

    Attributes
    ----------
    method : str
        ``"exact"`` (semi-analytic), ``"discrete"`` or ``"report"``.
    regime : str
        ``"none"``, ``"point"``, ``"patch"`` or ``"multiple"``.
    zones : list of (float, float)
        Contact zones as ``(start, end)`` angles [rad]; a point contact has ``start == end``.
    zones_road : list of (float, float)
        The same zones as road positions ``x`` [m] (from below the axle, forward positive).
    line_loads : list of LineLoad
        Concentrated loads (zone edges, point contacts).
    pressure_theta, pressure : ndarray
        Distributed pressure ``q`` [-] at angles [rad] inside the zones (line loads excluded).
    theta, zeta : ndarray
        The deformed band on the whole circumference, ``zeta(theta)`` [-].
    load_parameter : float
        Vertical load ``F = int q cos(theta) dtheta`` [-], line loads included.
    horizontal_load_parameter : float
        Horizontal force on the tire, ``-int q sin(theta) dtheta`` [-], positive forward.
    radius, deflection, K : float
        The problem: band radius [m], deflection against the level road [m], foundation ratio.
    nodes : int
        Grid size of the discretised solution (0 for the semi-analytic one).
    solve_seconds : float
        Time spent in the solve alone [s].
    diagnostics : dict
        Solver figures (iterations, least gap, ...).
    note : str
        Why ``method="exact"`` fell back to the discretised solution, if it did.
    """

    method: str
    regime: str
    zones: list[tuple[float, float]]
    zones_road: list[tuple[float, float]]
    line_loads: list[LineLoad]
    pressure_theta: FloatArray
    pressure: FloatArray
    theta: FloatArray
    zeta: FloatArray
    load_parameter: float
    horizontal_load_parameter: float
    radius: float
    deflection: float
    K: float
    nodes: int = 0
    solve_seconds: float = 0.0
    diagnostics: dict[str, float] = field(default_factory=dict)
    note: str = ""

    @property
    def half_angle(self) -> float:
        """Half-angle of a single symmetric patch [rad]; 0 for a point contact."""
        if self.regime == "point" or not self.zones:
            return 0.0
        if self.regime != "patch":
            raise ParameterError("half_angle", self.regime, "defined for a single patch only")
        start, end = self.zones[0]
        return 0.5 * (end - start)

    @property
    def patch_length(self) -> float:
        """Total contact length on the road [m] (sum over the zones)."""
        return float(sum(x1 - x0 for x0, x1 in self.zones_road))

    @property
    def edge_line_load(self) -> float:
        """Line load at each edge of a single patch (mean of the two) [-]."""
        if self.regime != "patch" or len(self.line_loads) != 2:
            raise ParameterError(
                "edge_line_load", self.regime, "defined for a single patch with two edge loads"
            )
        return 0.5 * (self.line_loads[0].magnitude + self.line_loads[1].magnitude)

    def load(self, load_scale: float) -> float:
        """Vertical force [N] for ``load_scale = b E h^3/(12 a^2)`` [N]."""
        return self.load_parameter * load_scale


def solve_contact(
    surface: Surface,
    radius: float,
    deflection: float,
    K: float,
    method: Method = "exact",
    nodes: int | None = None,
) -> ContactSolution:
    """Solve the unilateral contact of the band with ``surface`` (Eq. 12).

    Parameters
    ----------
    surface : Surface
        The rigid surface (:mod:`tireshell.surfaces`).
    radius : float
        Band radius ``a`` [m].
    deflection : float
        Deflection ``H`` against the level road [m], ``0 <= H < a``.
    K : float
        Foundation ratio ``kbar/alpha^2`` (Eq. 17) [-].
    method : {"exact", "discrete", "report"}
        See the module docstring.  ``"exact"`` on a surface without a semi-analytic solution
        uses the discretised one.
    nodes : int, optional
        Grid size for the discretised methods, ``m 2^k`` with ``m <= 256``, 64 to 65536;
        default 4096.

    Examples
    --------
    >>> sol = solve_contact(FlatRoad(), 0.3665, 0.0254, 336.0)
    >>> sol.regime, round(sol.half_angle, 4)
    ('patch', 0.0559)
    >>> disc = solve_contact(FlatRoad(), 0.3665, 0.0254, 336.0, method="discrete")
    >>> bool(abs(disc.load_parameter / sol.load_parameter - 1) < 1e-3)
    True
    """
    a, h = _check_setting(radius, deflection)
    k = float(check_K(K))
    if method not in METHODS:
        raise ParameterError("method", method, f"one of {', '.join(METHODS)}")
    n = _check_nodes(DEFAULT_NODES if nodes is None else nodes)
    surface.validate(a, h)
    start = time.perf_counter()
    if method == "exact" and surface.symmetric_smooth:
        from .contact_discrete import solve_discrete
        from .contact_semianalytic import solve_semianalytic

        try:
            sol = solve_semianalytic(surface, a, h, k)
        except ContactSolverError as exc:
            # a regime the closed form does not cover (e.g. two separate contacts on a soft
            # foundation): the discretised solution handles any contact set
            sol = _replace(solve_discrete(surface, a, h, k, n), note=str(exc))
    elif method == "report":
        sol = solve_report(surface, a, h, k, n)
    else:
        from .contact_discrete import solve_discrete

        sol = solve_discrete(surface, a, h, k, n)
    elapsed = time.perf_counter() - start
    return _replace(sol, solve_seconds=elapsed)


def _replace(sol: ContactSolution, **changes: object) -> ContactSolution:
    from dataclasses import replace

    return replace(sol, **changes)  # type: ignore[arg-type]


#: Largest grid: beyond it the compliance block is too badly conditioned to resolve the zones.
MAX_NODES = 65536


def _check_nodes(nodes: int) -> int:
    valid = f"an integer m 2^k with m <= 256, from 64 to {MAX_NODES} (e.g. 4096)"
    if not isinstance(nodes, int | np.integer) or not 64 <= nodes <= MAX_NODES:
        raise ParameterError("nodes", nodes, valid)
    m = int(nodes)
    while m > 256 and m % 2 == 0:
        m //= 2
    if m > 256 or m % 2:
        raise ParameterError("nodes", nodes, valid)
    return int(nodes)


def grid(nodes: int) -> FloatArray:
    """Uniform periodic grid ``theta_j = 2 pi j/N`` mapped to ``(-pi, pi]`` (node 0 at 0)."""
    theta = 2.0 * np.pi * np.arange(nodes) / nodes
    return np.where(theta > np.pi, theta - 2.0 * np.pi, theta)


def apply_compliance(force: FloatArray, symbol: FloatArray) -> FloatArray:
    """Band deflection ``zeta`` [-] under nodal forces ``force`` (pressure times ``h``)."""
    nodes = force.shape[-1]
    h = 2.0 * np.pi / nodes
    return np.fft.irfft(np.fft.rfft(force) / symbol, n=nodes) / h


def runs(mask: NDArray[np.bool_]) -> list[NDArray[np.intp]]:
    """Index runs where ``mask`` is true on a periodic grid (a run may wrap round)."""
    n = mask.size
    if not mask.any():
        return []
    if mask.all():
        return [np.arange(n)]
    first_gap = int(np.flatnonzero(~mask)[0])
    order = (np.arange(n) + first_gap) % n  # start the scan on a gap, so no run wraps
    m = mask[order]
    edges = np.flatnonzero(np.diff(np.concatenate(([0], m.astype(np.int8), [0]))))
    return [order[s:e] for s, e in zip(edges[::2], edges[1::2], strict=True)]


def classify(zones: list[tuple[float, float]], point_flags: list[bool]) -> str:
    """Regime name from the zones found."""
    if not zones:
        return "none"
    if len(zones) > 1:
        return "multiple"
    return "point" if point_flags[0] else "patch"


def road_zones(
    surface: Surface, zones: list[tuple[float, float]], a: float, h: float
) -> list[tuple[float, float]]:
    """Road positions ``x`` [m] of the zone ends."""
    out = []
    for start, end in zones:
        x, _ = surface_point(surface, np.array([start, end]), a, h)
        out.append((float(x[0]), float(x[1])))
    return out


def loads(theta: FloatArray, force: FloatArray) -> tuple[float, float]:
    """Vertical and forward horizontal resultants of radial inward loads [-]."""
    # "+ 0.0" turns a -0.0 into 0.0
    return float(np.sum(force * np.cos(theta))) + 0.0, float(-np.sum(force * np.sin(theta))) + 0.0


def solve_report(surface: Surface, a: float, h: float, K: float, nodes: int) -> ContactSolution:
    """The report's criterion on any surface: conform where ``L[g] > 0`` and ``g > 0``.

    ``L[g]`` is the pressure needed to hold the band on the surface; for the flat road the zone
    ends at the root of Eq. (16).  ``L[g]`` needs four derivatives of ``g``, so on surfaces with
    walls or kinks (cleats, measured profiles linear between their points) it is evaluated only
    where the difference stencil stays on one smooth piece: the band cannot conform across a
    kink without a line load, which the criterion does not have.  On a measured profile the
    criterion therefore says little unless the profile is smooth on the scale of the grid; the
    exact method has no such limit.  The criterion has no line loads; where ``L[g] <= 0`` even at
    the first point of contact it gives no patch (regime ``"none"``).  Smooth symmetric surfaces
    use the exact derivatives of ``g``, others central differences on the grid.  The band shape
    returned is the ring's response to that pressure: it conforms to the surface only
    approximately, which is the criterion's approximation.
    """
    theta = grid(nodes)
    dtheta = 2.0 * np.pi / nodes
    if surface.symmetric_smooth:
        beta = _report_half_angle(surface, a, h, K)
        zones = [(-beta, beta)] if beta > 0.0 else []
        q_theta = np.linspace(-beta, beta, 401) if zones else np.zeros(0)
        q_vals = _holding_pressure(surface, q_theta, a, h, K)
        force = (
            np.where(
                np.abs(theta) < beta,
                _holding_pressure(surface, np.where(np.abs(theta) < beta, theta, 0.0), a, h, K),
                0.0,
            )
            * dtheta
        )
        x, w = np.polynomial.legendre.leggauss(64)
        fv = float(
            beta * np.sum(w * _holding_pressure(surface, beta * x, a, h, K) * np.cos(beta * x))
        )
        fh = 0.0
    else:
        g = surface._gap(theta, a, h)
        needed = _fd_operator(g, K, dtheta, surface.pieces(theta, a, h))
        holding = np.isfinite(g) & (g > 0.0) & (needed > 0.0)
        chunks = sorted(runs(holding), key=lambda r: float(theta[r[0]]))
        zones = [
            (float(theta[r[0]] - 0.5 * dtheta), float(theta[r[-1]] + 0.5 * dtheta)) for r in chunks
        ]
        force = np.where(holding, needed, 0.0) * dtheta
        q_theta, q_vals = theta[holding], needed[holding]
        fv, fh = loads(theta, force)
    from .ring import fd_symbol

    return ContactSolution(
        method="report",
        regime=classify(zones, [False] * len(zones)),
        zones=zones,
        zones_road=road_zones(surface, zones, a, h),
        line_loads=[],
        pressure_theta=q_theta,
        pressure=q_vals,
        theta=theta,
        zeta=apply_compliance(force, fd_symbol(nodes, K)),
        load_parameter=fv,
        horizontal_load_parameter=fh,
        radius=a,
        deflection=h,
        K=K,
        nodes=nodes,
    )


def _holding_pressure(
    surface: Surface, theta: FloatArray, a: float, h: float, K: float
) -> FloatArray:
    """``L[g]``, the pressure that holds the band on a smooth surface (Eq. 12 with zeta = g)."""
    jet = surface.jet(np.asarray(theta, dtype=float), a, h, 4)
    return jet[4] + 2.0 * jet[2] + (1.0 + K) * jet[0]


def _report_half_angle(surface: Surface, a: float, h: float, K: float) -> float:
    """Root of ``L[g] = 0`` inside the geometric intersection (Eq. 16 on the flat road)."""
    from scipy.optimize import brentq

    if h == 0.0 or _holding_pressure(surface, np.array(0.0), a, h, K) <= 0.0:
        return 0.0
    edge = intersection_half_angle(surface, a, h)
    return float(
        brentq(
            lambda t: float(_holding_pressure(surface, np.array(t), a, h, K)),
            0.0,
            edge,
            xtol=1e-15,
            rtol=4 * np.finfo(float).eps,
        )
    )


def intersection_half_angle(surface: Surface, a: float, h: float) -> float:
    """Half-angle where the undeformed circle leaves a symmetric surface (``g = 0``) [rad]."""
    from scipy.optimize import brentq

    known = surface.intersection_half_angle(a, h)
    if known is not None:
        return known

    def g(t: float) -> float:
        value = float(surface._gap(np.array(t), a, h))
        return value if np.isfinite(value) else -1.0

    hi = 0.5 * np.pi * (1.0 - 1e-12)
    while g(hi) > 0.0:  # pragma: no cover - only for surfaces wrapping half the tire
        hi = 0.5 * (hi + np.pi)
    return float(brentq(g, 0.0, hi, xtol=1e-15)) if g(0.0) > 0.0 else 0.0


def _fd_operator(g: FloatArray, K: float, dtheta: float, pieces: NDArray[np.intp]) -> FloatArray:
    """``L[g]`` by central differences; ``-inf`` where the five-point stencil leaves one smooth
    piece of the surface (across a wall or a kink ``L[g]`` is not a pressure but a line load)."""
    same = np.ones(g.shape, dtype=bool)
    for shift in (-2, -1, 1, 2):
        same &= np.roll(pieces, shift) == pieces
    ok = same & (pieces >= 0)
    gg = np.where((pieces >= 0) & np.isfinite(g), g, 0.0)
    d2 = (np.roll(gg, -1) - 2.0 * gg + np.roll(gg, 1)) / dtheta**2
    d4 = (
        np.roll(gg, -2) - 4.0 * np.roll(gg, -1) + 6.0 * gg - 4.0 * np.roll(gg, 1) + np.roll(gg, 2)
    ) / dtheta**4
    return np.where(ok, d4 + 2.0 * d2 + (1.0 + K) * gg, -np.inf)
