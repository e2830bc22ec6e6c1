"""The solution of a contact problem, as every contact solver returns it.

A :class:`ContactSolution` is what a solver found for a
:class:`~tireshell.contact.problem.ContactProblem`: the contact zones, the concentrated line
loads, the distributed pressure, the band on the whole circumference and the resultants.  The
solvers build solutions with :meth:`ContactSolution.build`, which derives the regime, orders the
zones and loads and, unless given, computes the resultants.

Pressures are dimensionless, ``q = pbar/alpha^2`` (Eq. 12), positive inward; a line load ``P``
is the integral of ``q`` over its (vanishing) width.  The vertical load carried is
``F = integral of q cos(theta)`` (line loads included), the force ``W = b E h^3/(12 a^2) F``
[N] (:func:`tireshell.band.parameters.load_scale`); the horizontal force on the tire, positive
forward, is ``-integral of q sin(theta)``.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (11), (12).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..common.errors import ParameterError
from .intersection import intersection_length
from .problem import ContactProblem

__all__ = [
    "REGIMES",
    "ContactSolution",
    "ContactSolverError",
    "LineLoad",
    "resultants",
]

FloatArray = NDArray[np.float64]

#: Contact regimes, in the order of their codes (``load-deflection`` writes the code).
REGIMES = ("none", "point", "patch", "multiple")


class ContactSolverError(RuntimeError):
    """A solver failed to produce a solution satisfying the contact conditions."""


@dataclass(frozen=True)
class LineLoad:
    """A concentrated line load on the band: angle [rad] and magnitude ``P`` [-]."""

    theta: float
    magnitude: float


@dataclass(frozen=True, eq=False)
class ContactSolution:
    """Solution of the contact problem, dimensionless (pressures as ``pbar/alpha^2``).

    Attributes
    ----------
    problem : ContactProblem
        What was solved.
    method : str
        ``"exact"`` (semi-analytic), ``"discrete"`` or ``"report"``.
    regime : str
        ``"none"``, ``"point"``, ``"patch"`` or ``"multiple"``.
    zones : list of (float, float)
        Contact zones as ``(start, end)`` angles [rad], in order; a point contact has
        ``start == end``.
    line_loads : list of LineLoad
        Concentrated loads (zone edges, point contacts), in order of angle.
    pressure_theta, pressure : ndarray
        Distributed pressure ``q`` [-] at angles [rad] inside the zones (line loads excluded).
    theta, zeta : ndarray
        The deformed band on the whole circumference, ``zeta(theta)`` [-].
    load_parameter : float
        Vertical load ``F = int q cos(theta) dtheta`` [-], line loads included.
    horizontal_load_parameter : float
        Horizontal force on the tire, ``-int q sin(theta) dtheta`` [-], positive forward.
    nodes : int
        Grid size of the discretised solution (0 for the semi-analytic one).
    solve_seconds : float
        Time spent in the solve alone [s].
    diagnostics : dict
        Solver figures (iterations, least gap, ...).
    note : str
        Why ``method="exact"`` fell back to the discretised solution, if it did.
    """

    problem: ContactProblem
    method: str
    regime: str
    zones: list[tuple[float, float]]
    line_loads: list[LineLoad]
    pressure_theta: FloatArray
    pressure: FloatArray
    theta: FloatArray
    zeta: FloatArray
    load_parameter: float
    horizontal_load_parameter: float
    nodes: int = 0
    solve_seconds: float = 0.0
    diagnostics: dict[str, float] = field(default_factory=dict)
    note: str = ""

    @classmethod
    def build(
        cls,
        problem: ContactProblem,
        method: str,
        *,
        theta: FloatArray,
        zeta: FloatArray,
        zones: list[tuple[float, float]] = (),  # type: ignore[assignment]
        line_loads: list[LineLoad] = (),  # type: ignore[assignment]
        pressure_theta: FloatArray | None = None,
        pressure: FloatArray | None = None,
        loads: tuple[float, float] | None = None,
        **extra: Any,
    ) -> ContactSolution:
        """A solution from what a solver found: zones sorted, regime derived.

        ``loads`` are the vertical and horizontal resultants when the solver has them (the sum
        of its nodal forces); otherwise they are integrated from the pressure and line loads.

        Parameters
        ----------
        problem : ContactProblem
            What was solved.
        method : str
            ``"exact"``, ``"discrete"`` or ``"report"``.
        theta, zeta : ndarray
            The deformed band on the whole circumference: angles [rad] and ``zeta = w/a``
            [-], positive inward.
        zones : list of (float, float)
            Contact zones as ``(start, end)`` angles [rad], in any order; ``start == end``
            for a point contact.  Default none.
        line_loads : list of LineLoad
            Concentrated line loads ``P`` [-] (zone edges, point contacts), in any order.
        pressure_theta, pressure : ndarray, optional
            Distributed pressure ``q = pbar/alpha^2`` [-], positive inward, at angles [rad]
            inside the zones (line loads excluded); default none.
        loads : (float, float), optional
            Vertical load ``F`` and horizontal force (positive forward) [-], if the solver
            has them; default integrated (trapezoidal rule) from the pressure plus the line
            loads.
        **extra
            Further fields of :class:`ContactSolution` (``nodes``, ``solve_seconds``,
            ``diagnostics``, ``note``).

        Returns
        -------
        ContactSolution
            Zones and line loads sorted by angle, the regime derived from the zones.
        """
        order = sorted(range(len(zones)), key=lambda i: zones[i][0])
        ordered = [(float(zones[i][0]), float(zones[i][1])) for i in order]
        q_theta = np.zeros(0) if pressure_theta is None else np.asarray(pressure_theta, float)
        q = np.zeros(0) if pressure is None else np.asarray(pressure, float)
        loads_sorted = sorted(line_loads, key=lambda p: p.theta)
        if loads is None:
            loads = _integrated(q_theta, q, loads_sorted)
        return cls(
            problem=problem,
            method=method,
            regime=_regime(ordered),
            zones=ordered,
            line_loads=loads_sorted,
            pressure_theta=q_theta,
            pressure=q,
            theta=theta,
            zeta=zeta,
            load_parameter=float(loads[0]) + 0.0,
            horizontal_load_parameter=float(loads[1]) + 0.0,
            **extra,
        )

    def replaced(self, **changes: Any) -> ContactSolution:
        """A copy with some fields changed (timing, notes).

        Parameters
        ----------
        **changes
            New values of fields of :class:`ContactSolution`, by name (``solve_seconds``
            [s], ``note``, ...).

        Returns
        -------
        ContactSolution
            A new solution; this one is unchanged.  Derived fields (regime, loads) are not
            recomputed.
        """
        return replace(self, **changes)

    # ------------------------------------------------------------------ the problem

    @property
    def radius(self) -> float:
        """Band radius ``a`` [m]."""
        return self.problem.radius

    @property
    def deflection(self) -> float:
        """Deflection ``H`` against the level road [m]."""
        return self.problem.deflection

    @property
    def K(self) -> float:
        """Foundation ratio (Eq. 17) [-]."""
        return self.problem.K

    # ------------------------------------------------------------------ derived results

    @property
    def zones_road(self) -> list[tuple[float, float]]:
        """The zones as road positions ``x`` [m] (from below the axle, forward positive)."""
        if not self.zones:
            return []
        ends = np.array(self.zones, dtype=float).ravel()
        x = self.problem.road_position(ends).reshape(-1, 2)
        return [(float(x0), float(x1)) for x0, x1 in x]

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

    @property
    def point_load(self) -> float:
        """The line load of a point contact [-]."""
        if self.regime != "point":
            raise ParameterError("point_load", self.regime, "defined for a point contact only")
        return self.line_loads[0].magnitude

    @property
    def peak_pressure(self) -> float:
        """Largest distributed pressure ``q`` [-], line loads apart (0 without a patch)."""
        return float(np.max(self.pressure)) if self.pressure.size else 0.0

    @property
    def load_centroid(self) -> float:
        """Road position ``x`` [m] of the vertical load's line of action (0 without contact).

        The mean of the road positions of the loads weighted by their vertical components,
        ``q cos(theta)`` (each zone's pressure by the trapezoidal rule) and ``P cos(theta)``
        (line loads): forward of the axle (``x > 0``) when the pressure leans forward, as in
        rolling with damping.
        """
        angles, weights = [], []
        t = self.pressure_theta
        for start, end in self.zones:
            inside = (t >= start) & (t <= end)
            if np.count_nonzero(inside) > 1:
                ts = t[inside]
                spans = np.diff(ts)
                w = np.zeros(ts.size)
                w[:-1] += 0.5 * spans
                w[1:] += 0.5 * spans
                angles.append(ts)
                weights.append(w * self.pressure[inside] * np.cos(ts))
        for p in self.line_loads:
            angles.append(np.array([p.theta]))
            weights.append(np.array([p.magnitude * np.cos(p.theta)]))
        if not angles:
            return 0.0
        theta, weight = np.concatenate(angles), np.concatenate(weights)
        total = float(np.sum(weight))
        if total <= 0.0:
            return 0.0
        return float(np.sum(weight * self.problem.road_position(theta)) / total) + 0.0

    def load(self, load_scale: float) -> float:
        """Vertical force [N] for ``load_scale = b E h^3/(12 a^2)`` [N].

        Parameters
        ----------
        load_scale : float
            Load scale ``S = b E h^3/(12 a^2)`` [N].

        Returns
        -------
        float
            Vertical load ``W = S F`` on the axle [N].
        """
        return self.load_parameter * load_scale

    def to_dict(self, load_scale: float | None = None) -> dict[str, Any]:
        """SI JSON of the solution, keys suffixed by their unit.

        Parameters
        ----------
        load_scale : float, optional
            ``b E h^3/(12 a^2)`` [N]; adds the forces in newtons.

        Returns
        -------
        dict
            The problem (``radius_m``, ``deflection_m``, ``K``, ``tension_group_S``,
            ``tread_compliance_c``),
            ``method``, ``regime``, the
            zones as angles [rad] and road positions [m], ``half_angle_rad`` (None for
            several zones), ``patch_length_m`` and ``geometric_length_m``, the dimensionless
            loads and peak pressure [-] (``edge_line_load_parameter`` None unless a single
            patch has two equal edge loads; ``point_load_parameter`` None unless a point
            contact), the ``line_loads`` (angle [rad], ``P`` [-], road position [m]),
            ``load_scale_N``, ``load_N`` and ``horizontal_load_N`` (None without
            ``load_scale``), ``nodes`` and ``solve_seconds``.
        """
        x_loads = (
            self.problem.road_position(np.array([p.theta for p in self.line_loads]))
            if self.line_loads
            else np.zeros(0)
        )
        return {
            "method": self.method,
            "radius_m": self.radius,
            "deflection_m": self.deflection,
            "K": self.K,
            "tension_group_S": self.problem.S,
            "tread_compliance_c": self.problem.tread_compliance,
            "regime": self.regime,
            "zones_rad": [[s, e] for s, e in self.zones],
            "zones_road_m": [[s, e] for s, e in self.zones_road],
            "half_angle_rad": None if self.regime == "multiple" else self.half_angle,
            "patch_length_m": self.patch_length,
            "geometric_length_m": intersection_length(
                self.problem.surface, self.radius, self.deflection
            ),
            "load_parameter": self.load_parameter,
            "horizontal_load_parameter": self.horizontal_load_parameter,
            "edge_line_load_parameter": self._symmetric_edge_load(),
            "point_load_parameter": self.point_load if self.regime == "point" else None,
            "peak_pressure_parameter": self.peak_pressure,
            "line_loads": [
                {"theta_rad": p.theta, "magnitude": p.magnitude, "x_m": float(x)}
                for p, x in zip(self.line_loads, x_loads, strict=True)
            ],
            "load_scale_N": load_scale,
            "load_N": None if load_scale is None else self.load_parameter * load_scale,
            "horizontal_load_N": (
                None if load_scale is None else self.horizontal_load_parameter * load_scale
            ),
            "nodes": self.nodes,
            "solve_seconds": self.solve_seconds,
        }

    def _symmetric_edge_load(self) -> float | None:
        """The load at each edge of a single patch whose two edge loads agree to 0.1 %."""
        if self.regime != "patch" or len(self.line_loads) != 2:
            return None
        first, second = (p.magnitude for p in self.line_loads)
        if abs(first - second) > 1e-3 * max(abs(first), abs(second)):
            return None
        return self.edge_line_load


def resultants(theta: FloatArray, force: FloatArray) -> tuple[float, float]:
    """Vertical and forward horizontal resultants of radial inward loads [-].

    Parameters
    ----------
    theta : ndarray
        Angles of the loads [rad].
    force : ndarray
        Their magnitudes [-].

    Returns
    -------
    (float, float)
        ``sum f cos(theta)`` and ``-sum f sin(theta)``.

    Examples
    --------
    >>> resultants(np.array([0.0, 0.5 * np.pi]), np.array([2.0, 1.0]))
    (2.0, -1.0)
    """
    # "+ 0.0" turns a -0.0 into 0.0
    vertical = float(np.sum(force * np.cos(theta))) + 0.0
    return vertical, float(-np.sum(force * np.sin(theta))) + 0.0


def _regime(zones: list[tuple[float, float]]) -> str:
    if not zones:
        return "none"
    if len(zones) > 1:
        return "multiple"
    start, end = zones[0]
    return "point" if start == end else "patch"


def _integrated(
    theta: FloatArray, q: FloatArray, line_loads: list[LineLoad]
) -> tuple[float, float]:
    """Resultants of a sampled distributed pressure (trapezoidal rule) and line loads."""
    vertical = horizontal = 0.0
    if theta.size > 1:
        vertical = float(np.trapezoid(q * np.cos(theta), theta))
        horizontal = float(-np.trapezoid(q * np.sin(theta), theta))
    if line_loads:
        v, h = resultants(
            np.array([p.theta for p in line_loads]), np.array([p.magnitude for p in line_loads])
        )
        vertical, horizontal = vertical + v, horizontal + h
    return vertical, horizontal
