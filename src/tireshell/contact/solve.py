"""Contact of the band with a rigid surface: the unilateral problem of Eq. (12).

On the whole circumference (periodic in ``theta``, axle fixed, frictionless, radial band
displacement as in the report)

    L[zeta] = zeta'''' + (2 - S) zeta'' + (1 - S + K) zeta = q,
    zeta - g >= 0,   q >= 0,   q (zeta - g) = 0,

(``S = 0`` in the report; ``S`` the tension group of the inflated band otherwise, see
:class:`~tireshell.band.operator.BandOperator`) with ``g`` the gap function of the surface
(:mod:`tireshell.contact.surfaces`) and ``q = pbar/alpha^2`` the contact pressure, positive
inward, which may contain concentrated line loads.  Three methods:

``method="exact"``
    For symmetric smooth surfaces (flat road, drum) the semi-analytic solution
    (:mod:`tireshell.contact.semianalytic`); for any other surface, or a contact set the closed
    form does not cover, the discretised solution.
``method="discrete"``
    Finite differences on ``nodes`` points and an ``O(N)`` active-set solution of the resulting
    linear complementarity problem (:mod:`tireshell.contact.discrete`).
``method="report"``
    The report's criterion (Eq. 16) generalised (:mod:`tireshell.contact.criterion`).

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (12)-(16).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import Literal

import numpy as np

from ..band.operator import BandOperator, check_tension_group
from ..common.errors import ParameterError
from .criterion import solve_report
from .discrete import solve_discrete
from .grid import DEFAULT_NODES, check_nodes
from .limits import (
    MAX_INCIDENCE,
    check_contact_deflection,
    check_contact_K,
    check_resolution,
    check_tread_compliance,
)
from .problem import ContactProblem
from .semianalytic import solve_semianalytic
from .solution import ContactSolution, ContactSolverError, LineLoad
from .surfaces import Drum, Surface, check_setting, check_surface

__all__ = [
    "METHODS",
    "Method",
    "check_method",
    "check_progress",
    "contact_problem",
    "solve_contact",
]

Method = Literal["exact", "discrete", "report"]
METHODS = ("exact", "discrete", "report")


def contact_problem(
    radius: float,
    deflection: float,
    K: float,
    surface: Surface | None = None,
    *,
    S: float = 0.0,
    M: float = 0.0,
    D: float = 0.0,
    tread_compliance: float = 0.0,
) -> ContactProblem:
    """The contact problem of a band of ``radius`` pressed ``deflection`` onto ``surface``.

    Parameters
    ----------
    radius : float
        Band radius ``a`` [m].
    deflection : float
        Deflection ``H`` against the level road [m], ``0 <= H <= 0.5 a``
        (:data:`~tireshell.contact.limits.MAX_DEFLECTION_RATIO`).
    K : float
        Foundation ratio ``kbar/alpha^2`` (Eq. 17) [-], in ``[1e-6, 1e12]``
        (:data:`~tireshell.contact.limits.K_MIN`, ``K_MAX``).
    surface : Surface, optional
        The rigid surface; default the flat road.
    S : float, optional
        Tension group ``T a^2/(E I) = 12 p_i a^3/(E h^3)`` of the inflated band [-]
        (:class:`~tireshell.band.operator.BandOperator`); default 0, the report's Eq. (12).
        Refused where the band would buckle (:func:`~tireshell.band.operator.stability_margin`).
    M, D : float, optional
        Speed and damping groups of the band in steady rolling [-]
        (:class:`~tireshell.band.operator.BandOperator`; built from the dimensional band by
        :func:`~tireshell.band.groups.speed_group` and
        :func:`~tireshell.band.groups.damping_group`); default 0, the band at rest.
    tread_compliance : float, optional
        Tread compliance group ``c = E h^3/(12 a^4 k_tr)`` [-] of a Winkler tread layer of
        stiffness ``k_tr`` [Pa/m] (:func:`~tireshell.band.groups.tread_compliance`), in
        ``[0, 1e6]`` (:data:`~tireshell.contact.limits.MAX_TREAD_COMPLIANCE`): the contact
        conditions become ``zeta + c q >= g``, ``q >= 0``, complementary.  Default 0, the bare
        band of the report.

    Returns
    -------
    ContactProblem
        Checked: the surface fits the tire.

    Raises
    ------
    ParameterError
        If a value is outside its range (:mod:`tireshell.contact.limits`) or the surface does
        not fit the tire.

    Examples
    --------
    >>> contact_problem(0.3665, 0.0254, 336.0).K
    336.0
    """
    a, h = check_setting(radius, deflection)
    check_contact_deflection("deflection", h, a)
    k = check_contact_K(K)
    road = check_surface(surface)
    road.validate(a, h)
    operator = BandOperator(k, check_tension_group(S), M, D)
    return ContactProblem(road, a, h, operator, check_tread_compliance(tread_compliance))


def solve_contact(
    radius: float,
    deflection: float,
    K: float,
    surface: Surface | None = None,
    *,
    method: Method = "exact",
    nodes: int | None = None,
    progress: Callable[[float], None] | None = None,
    S: float = 0.0,
    M: float = 0.0,
    D: float = 0.0,
    tread_compliance: float = 0.0,
) -> ContactSolution:
    """Solve the unilateral contact of the band with ``surface`` (Eq. 12).

    Parameters
    ----------
    radius : float
        Band radius ``a`` [m].
    deflection : float
        Deflection ``H`` against the level road [m], ``0 <= H <= 0.5 a``
        (:data:`~tireshell.contact.limits.MAX_DEFLECTION_RATIO`).
    K : float
        Foundation ratio ``kbar/alpha^2`` (Eq. 17) [-], in ``[1e-6, 1e12]``.
    surface : Surface, optional
        The rigid surface (:mod:`tireshell.contact.surfaces`); default the flat road.
    method : {"exact", "discrete", "report"}
        See the module docstring.  ``"exact"`` on a surface without a semi-analytic solution
        uses the discretised one.
    nodes : int, optional
        Grid size for the discretised methods, ``m 2^k`` with ``k >= 1`` and ``m <= 128``,
        64 to 65536; default 4096.  A discretised solution needs at least
        ``2 pi 8 K^(1/4)`` (:func:`~tireshell.contact.limits.nodes_for`).
    progress : callable, optional
        Called with the fraction of the work done (0 to 1) as the solve proceeds (after each
        grid of the coarse-to-fine cascade, and with 1.0 at the end).
    S : float, optional
        Tension group of the inflated band [-] (see :func:`contact_problem`); default 0.
    M, D : float, optional
        Speed and damping groups of steady rolling [-] (see :func:`contact_problem`); default
        0.  A rolling band (``M`` or ``D`` not 0) is solved by the discretised method (the
        closed forms and the report's criterion are for the band at rest).
    tread_compliance : float, optional
        Tread compliance group ``c`` [-] of a tread layer (see :func:`contact_problem`);
        default 0.  With ``c > 0`` the pressure is bounded (no line loads); ``"exact"`` is
        then the discretised solution (no closed form with the layer), and ``"report"`` is
        refused (the criterion is the bare band's).

    Returns
    -------
    ContactSolution
        Zones, line loads, pressure, the band and the load carried; no load, line load or
        pressure is negative.

    Raises
    ------
    ParameterError
        If a value is outside its range (:mod:`tireshell.contact.limits`).
    ContactSolverError
        If no solution satisfying the contact conditions is found on this grid.

    Examples
    --------
    >>> sol = solve_contact(0.3665, 0.0254, 336.0)
    >>> sol.regime, round(sol.half_angle, 4)
    ('patch', 0.0559)
    >>> disc = solve_contact(0.3665, 0.0254, 336.0, method="discrete")
    >>> bool(abs(disc.load_parameter / sol.load_parameter - 1) < 1e-3)
    True
    """
    problem = contact_problem(
        radius, deflection, K, surface, S=S, M=M, D=D, tread_compliance=tread_compliance
    )
    check_method(method)
    check_progress(progress)
    n = check_nodes(DEFAULT_NODES if nodes is None else nodes)
    rolling = problem.operator.M != 0.0 or problem.operator.D != 0.0
    if rolling and method == "report":
        raise ParameterError("method", method, "exact or discrete for a rolling band")
    start = time.perf_counter()
    if method == "exact" and problem.surface.symmetric_smooth and not rolling:
        try:
            sol = solve_semianalytic(problem)
        except ContactSolverError as exc:
            # a regime the closed form does not cover (e.g. two separate contacts on a soft
            # foundation): the discretised solution handles any contact set
            check_resolution(n, problem.K, problem.S)
            sol = solve_discrete(problem, n, progress).replaced(note=str(exc))
    elif method == "report":
        sol = solve_report(problem, n)
    else:
        check_resolution(n, problem.K, problem.S)
        sol = solve_discrete(problem, n, progress)
    if progress is not None:
        progress(1.0)
    _check_in_view(sol, problem)
    return _nonnegative(sol).replaced(solve_seconds=time.perf_counter() - start)


def check_method(method: object) -> None:
    """Refuse anything but one of :data:`METHODS`.

    Parameters
    ----------
    method : object
        The method asked for.

    Raises
    ------
    ParameterError
        If ``method`` is not one of the names in :data:`METHODS`.

    Examples
    --------
    >>> check_method("exact")
    """
    if not isinstance(method, str) or method not in METHODS:
        raise ParameterError("method", method, f"one of {', '.join(METHODS)}")


def check_progress(progress: object) -> None:
    """Refuse a progress callback that cannot be called.

    Parameters
    ----------
    progress : object
        None, or a function of the fraction done.

    Raises
    ------
    ParameterError
        If ``progress`` is neither None nor callable.

    Examples
    --------
    >>> check_progress(None)
    """
    if progress is not None and not callable(progress):
        raise ParameterError("progress", progress, "None or a function of the fraction done")


def _check_in_view(sol: ContactSolution, problem: ContactProblem) -> None:
    """Refuse a contact on a drum met by its rays at more than :data:`MAX_INCIDENCE`.

    Eq. (12) presses the band radially.  A ray from the axle at angle ``theta`` meets a drum of
    radius ``R`` whose centre is ``d = a - H + R`` away at the incidence ``phi`` to the drum's
    normal with ``sin(phi) = d sin(theta)/R`` (the sine rule); at the rays tangent to the drum
    it is 90 degrees.  A contact beyond :data:`MAX_INCIDENCE` (a small drum, deep) is the band
    wrapping round the drum, which radial pressures cannot describe.
    """
    surface = problem.surface
    if not isinstance(surface, Drum) or not sol.zones:
        return
    d = problem.radius - problem.deflection + surface.radius
    widest = math.asin(min(1.0, surface.radius * math.sin(MAX_INCIDENCE) / d))
    reach = max(max(abs(t0), abs(t1)) for t0, t1 in sol.zones)
    if reach > widest:
        raise ParameterError(
            "deflection",
            problem.deflection,
            f"small enough that the drum meets the band's rays at less than "
            f"{math.degrees(MAX_INCIDENCE):g} degrees to its normal (contact within "
            f"|theta| < {widest:.4g} rad; it reaches {reach:.4g}): deeper, the band wraps round "
            "the drum",
        )


#: Negative loads or pressures within this fraction of the largest are rounding, set to zero.
NEGATIVE_ROUNDING = 1e-9


def _nonnegative(sol: ContactSolution) -> ContactSolution:
    """The solution with rounding-level negatives set to zero; refused if any is more.

    Every load on the band is compressive in a solution of Eq. (12): a line load, a pressure
    or a vertical load below zero beyond :data:`NEGATIVE_ROUNDING` of the largest is a failed
    solve, never an answer.
    """
    magnitudes = np.array([p.magnitude for p in sol.line_loads] + [sol.load_parameter])
    scale = max(float(np.max(np.abs(magnitudes))), sol.peak_pressure, 0.0)
    least = min(float(np.min(magnitudes)), float(np.min(sol.pressure, initial=0.0)))
    if least >= 0.0:
        return sol
    if least < -NEGATIVE_ROUNDING * scale:
        raise ContactSolverError(
            f"the {sol.method} solution has a negative load ({least:.3g} against {scale:.3g}); "
            "refused (try a finer grid, or another method)"
        )
    line_loads = [LineLoad(p.theta, max(p.magnitude, 0.0)) for p in sol.line_loads]
    return sol.replaced(
        line_loads=line_loads,
        pressure=np.maximum(sol.pressure, 0.0),
        load_parameter=max(sol.load_parameter, 0.0),
    )
