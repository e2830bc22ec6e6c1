"""The report's criterion on any surface: ``method="report"``.

The report ends the patch where the pressure that holds the band on the road vanishes
(Eq. 16).  Generalised, the band conforms to the surface wherever that pressure ``L[g]`` is
positive and the undeformed band would penetrate (``g > 0``).  ``L[g]`` needs four derivatives
of ``g``: smooth symmetric surfaces (flat road, drum) take them exactly from Taylor jets, the
others by the difference form of the band operator on the grid, only where its stencil stays on
one smooth piece of the surface (across a wall or a kink ``L[g]`` is a line load, not a
pressure, which the criterion does not have).  On a measured profile, linear between its
points, the criterion therefore says little unless the profile is smooth on the scale of the
grid; the exact method has no such limit.

Where ``L[g] <= 0`` even at the first point of contact the criterion has no patch, and the band
touches the surface at one point: the solution is then the point contact of the ring under a
line load (the ring's Green's function, as in the exact solution below the patch threshold).
The band shape returned is the ring's response to the criterion's pressure: it conforms to the
surface only approximately, which is the criterion's approximation.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (12)-(16).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq

from ..band.operator import BandOperator
from ..common.checks import as_float_array, check_scalar_positive, reject_first
from ..common.errors import ParameterError
from ..report.criterion import report_patch_end
from .discrete import solve_discrete
from .grid import grid, runs
from .intersection import intersection_half_angle
from .limits import check_contact_K, check_resolution
from .problem import ContactProblem
from .solution import ContactSolution, LineLoad, resultants
from .surfaces import Drum, FlatRoad

__all__ = [
    "drum_deflection_limit",
    "holding_pressure",
    "patch_pressure",
    "report_half_angle",
    "solve_report",
]

FloatArray = NDArray[np.float64]

_PRESSURE_POINTS = 401
_QUADRATURE = np.polynomial.legendre.leggauss(64)
_SCAN_POINTS = 65  # samples of L[g] over the intersection, to bracket its first zero


def holding_pressure(problem: ContactProblem, theta: ArrayLike) -> FloatArray:
    """``L[g]``, the pressure that holds the band on a smooth surface (Eq. 12 with zeta = g).

    Parameters
    ----------
    problem : ContactProblem
        On a :attr:`~tireshell.contact.surfaces.Surface.symmetric_smooth` surface.
    theta : array_like
        Angles [rad], on rays from the axle that meet the surface.

    Returns
    -------
    ndarray
        ``q`` [-].

    Raises
    ------
    ParameterError
        If the surface is not smooth and symmetric, or an angle is not finite or its ray
        misses the surface.
    """
    _check_smooth(problem)
    t = as_float_array("theta", theta)
    reject_first(
        "theta", t, ~np.isfinite(problem.gap(t)), "on a ray from the axle that meets the surface"
    )
    return _raw_pressure(problem, t)


def _raw_pressure(problem: ContactProblem, theta: FloatArray) -> FloatArray:
    """``L[g]`` from the Taylor jet of the surface's gap."""
    jet = problem.surface.jet(problem.radius, problem.deflection, theta, problem.operator.order)
    return problem.operator.apply_to_jet(jet)


def patch_pressure(problem: ContactProblem, beta: float) -> tuple[FloatArray, FloatArray, float]:
    """The holding pressure on the patch ``|theta| <= beta`` and the vertical load it carries.

    Parameters
    ----------
    problem : ContactProblem
        On a :attr:`~tireshell.contact.surfaces.Surface.symmetric_smooth` surface.
    beta : float
        Half-angle of the patch [rad], > 0.

    Returns
    -------
    theta : ndarray
        401 equally spaced angles over the patch [rad].
    q : ndarray
        :func:`holding_pressure` there [-].
    vertical : float
        ``integral of q cos(theta)`` over the patch (64-point Gauss-Legendre) [-].

    Examples
    --------
    >>> from tireshell.contact.solve import contact_problem
    >>> theta, q, vertical = patch_pressure(contact_problem(0.35, 0.02, 336.0), 0.2)
    >>> bool(abs(vertical - np.trapezoid(q * np.cos(theta), theta)) < 1e-4 * vertical)
    True
    """
    b = check_scalar_positive("beta", beta)
    edge = intersection_half_angle(problem.surface, problem.radius, problem.deflection)
    if b > edge:
        raise ParameterError("beta", b, f"<= the intersection half-angle {edge:g} rad")
    return _on_patch(lambda t: holding_pressure(problem, t), b)


def _on_patch(
    pressure: Callable[[FloatArray], FloatArray], beta: float
) -> tuple[FloatArray, FloatArray, float]:
    """``pressure`` on 401 points of ``|theta| <= beta`` and its vertical resultant (Gauss)."""
    x, w = _QUADRATURE
    vertical = float(beta * np.sum(w * pressure(beta * x) * np.cos(beta * x)))
    theta = np.linspace(-beta, beta, _PRESSURE_POINTS)
    return theta, pressure(theta), vertical


def report_half_angle(problem: ContactProblem) -> float:
    """Root of ``L[g] = 0`` inside the geometric intersection (Eq. 16 on the flat road) [rad].

    0 where ``L[g] <= 0`` at the centre (no patch by the criterion).  On the flat road with the
    band operator of Eq. (12) the root of the quintic
    (:func:`~tireshell.report.criterion.report_patch_end`, exact threshold test); otherwise the
    first zero of ``L[g]`` from the centre, bracketed on 65 samples of the intersection and
    refined by Brent's method (the whole intersection if ``L[g]`` stays positive on it).

    Parameters
    ----------
    problem : ContactProblem
        On a :attr:`~tireshell.contact.surfaces.Surface.symmetric_smooth` surface; on a drum
        ``H`` below :func:`drum_deflection_limit`.

    Returns
    -------
    float
        Half-angle ``beta`` of the criterion's patch [rad], 0 for no patch.

    Raises
    ------
    ParameterError
        If the surface is not smooth and symmetric, or a drum hides the crossing.
    """
    _check_smooth(problem)
    if problem.deflection == 0.0:
        return 0.0
    if _is_report_flat_road(problem):
        return float(
            report_patch_end(problem.deflection / problem.radius, problem.K, problem.S).half_angle
        )
    _check_visible_crossing(problem)
    edge = intersection_half_angle(problem.surface, problem.radius, problem.deflection)
    t = np.linspace(0.0, edge, _SCAN_POINTS)
    q = _bounded_pressure(problem, t)
    if not q[0] > 0.0:
        return 0.0
    down = np.flatnonzero(q <= 0.0)
    if down.size == 0:
        return float(edge)
    i = int(down[0])
    return float(
        brentq(
            lambda x: float(_bounded_pressure(problem, np.array([x]))[0]),
            float(t[i - 1]),
            float(t[i]),
            xtol=1e-15,
            rtol=4 * np.finfo(float).eps,
        )
    )


def drum_deflection_limit(radius: float, drum_radius: float) -> float:
    """Deflection beyond which a drum hides its crossing with the undeformed circle [m].

    The circle of radius ``a`` about the axle meets the drum (radius ``R``, centre
    ``d = a - H + R`` below the axle) where the axle sees it while ``a^2 <= d^2 - R^2`` (the
    crossing no farther than the tangent from the axle), i.e. while
    ``H <= a + R - sqrt(a^2 + R^2) = 2 a R/(a + R + sqrt(a^2 + R^2))`` (plane geometry; the
    second form without cancellation).  Beyond it the rays between the crossing and the
    tangent pass through the drum and the radial gap ends in a wall.

    Parameters
    ----------
    radius : float
        Band radius ``a`` [m].
    drum_radius : float
        Drum radius ``R`` [m].

    Returns
    -------
    float
        ``H_max`` [m], below ``min(a, R)``.

    Examples
    --------
    >>> round(drum_deflection_limit(0.35, 1e9), 6)  # a large drum is a flat road: H < a
    0.35
    """
    a = check_scalar_positive("radius", radius)
    r = check_scalar_positive("drum_radius", drum_radius)
    return 2.0 * a * r / (a + r + math.hypot(a, r))


def _check_visible_crossing(problem: ContactProblem) -> None:
    """The criterion needs the edge of the intersection where the gap vanishes, seen by the
    axle; on a drum beyond :func:`drum_deflection_limit` it is hidden (a wall)."""
    if isinstance(problem.surface, Drum):
        limit = drum_deflection_limit(problem.radius, problem.surface.radius)
        if not problem.deflection < limit:
            raise ParameterError(
                "deflection",
                problem.deflection,
                f"< {limit:g} = 2aR/(a + R + sqrt(a^2 + R^2)) for the report criterion on a "
                f"drum of radius R = {problem.surface.radius:g} (beyond it the drum hides its "
                "crossing with the undeformed circle from the axle); --method exact solves it",
            )


def _bounded_pressure(problem: ContactProblem, theta: FloatArray) -> FloatArray:
    """``L[g]``, with the unbounded values at a ray grazing the drum as the most negative
    float (the pressure falls without bound there), so that the root bracket stays finite."""
    with np.errstate(all="ignore"):
        q = _raw_pressure(problem, theta)
    return np.where(np.isfinite(q), q, -np.finfo(float).max)


def _is_report_flat_road(problem: ContactProblem) -> bool:
    """Flat road and the operator of Eq. (12): the quintic of the report applies.

    With a tension group ``S`` while its root is unique (``S < min(32, 12 + K/6)``,
    :func:`~tireshell.report.criterion.check_quintic_tension`); beyond, the criterion is found
    from the jet of ``g``, as on a drum."""
    op = problem.operator
    if not (isinstance(problem.surface, FlatRoad) and type(op) is BandOperator):
        return False
    return op.S < min(32.0, 12.0 + op.K / 6.0)


def _check_smooth(problem: ContactProblem) -> None:
    if not isinstance(problem, ContactProblem):
        raise ParameterError("problem", problem, "a ContactProblem (see contact_problem)")
    if not problem.surface.symmetric_smooth:
        raise ParameterError("problem", problem.surface, "on a flat road or a drum")


def solve_report(problem: ContactProblem, nodes: int) -> ContactSolution:
    """The report's criterion on any surface (see the module docstring).

    Parameters
    ----------
    problem : ContactProblem
        The band, its deflection and the surface.
    nodes : int
        Number of points ``N`` of the periodic grid of the band shape (and, off the smooth
        symmetric surfaces, of the difference form of ``L[g]``).

    Returns
    -------
    ContactSolution
        The criterion's solution (``method="report"``): a patch where ``L[g] > 0``, a point
        contact, or no contact.

    Raises
    ------
    ParameterError
        If the problem has a tread layer (``tread_compliance > 0``): the criterion is the bare
        band's.
    """
    if not isinstance(problem, ContactProblem):
        raise ParameterError("problem", problem, "a ContactProblem (see contact_problem)")
    check_contact_K(problem.K)
    if problem.tread_compliance != 0.0:
        raise ParameterError(
            "tread_compliance",
            problem.tread_compliance,
            "0 for the report's criterion, which is that of the bare band (Eq. 16); the exact "
            "or discrete method takes a tread layer",
        )
    theta = grid(nodes)
    if problem.surface.symmetric_smooth:
        return _finite(_smooth(problem, theta))
    dtheta = 2.0 * np.pi / nodes
    g = problem.gap(theta)
    pieces = problem.surface.pieces(problem.radius, problem.deflection, theta)
    needed = _difference_holding_pressure(problem, g, dtheta, pieces)
    holding = np.isfinite(g) & (g > 0.0) & (needed > 0.0)
    if not holding.any() and np.any(np.isfinite(g) & (g > 0.0)):
        # below the criterion's threshold nowhere holds the band, yet it meets the surface:
        # it touches at points, as on the smooth surfaces (the exact contact there)
        return _finite(_touching(problem, nodes))
    chunks = sorted(runs(holding), key=lambda r: float(theta[r[0]]))
    zones = [
        (float(theta[r[0]] - 0.5 * dtheta), float(theta[r[-1]] + 0.5 * dtheta)) for r in chunks
    ]
    force = np.where(holding, needed, 0.0) * dtheta
    return _finite(
        ContactSolution.build(
            problem,
            "report",
            theta=theta,
            zeta=problem.operator.fd_solve(force / dtheta),
            zones=zones,
            pressure_theta=theta[holding],
            pressure=needed[holding],
            loads=resultants(theta, force),
            nodes=nodes,
        )
    )


def _touching(problem: ContactProblem, nodes: int) -> ContactSolution:
    """The band touching a surface nowhere held by the criterion: the exact (discretised)
    contact, which below the threshold is made of point contacts."""
    check_resolution(nodes, problem.K, problem.S)
    sol = solve_discrete(problem, nodes)
    note = "below the criterion's threshold: the band touches at points (exact contact)"
    return sol.replaced(method="report", note=note)


def _smooth(problem: ContactProblem, theta: FloatArray) -> ContactSolution:
    """Flat road and drum: the criterion's patch from the exact derivatives of ``g``."""
    nodes = theta.size
    beta = report_half_angle(problem)
    if beta == 0.0:
        return _point_contact(problem, theta)
    pressure_on = _criterion_pressure(problem)
    inside = np.abs(theta) < beta
    pressure = np.zeros_like(theta)
    pressure[inside] = pressure_on(theta[inside])  # the jet inside the patch only
    q_theta, q, vertical = _on_patch(pressure_on, beta)
    return ContactSolution.build(
        problem,
        "report",
        theta=theta,
        zeta=problem.operator.fd_solve(pressure),
        zones=[(-beta, beta)],
        pressure_theta=q_theta,
        pressure=q,
        loads=(vertical, 0.0),
        nodes=nodes,
    )


def _criterion_pressure(problem: ContactProblem) -> Callable[[FloatArray], FloatArray]:
    """``L[g]`` on the criterion's patch, where it is positive by definition.

    On the flat road (Eq. 12) in the factored form of
    :meth:`~tireshell.report.criterion.PatchEnd.pressure`, non-negative by construction and
    accurate where the terms of Eq. (12) cancel (near the patch ends and the threshold); on a
    drum from the jet, where values below zero are the rounding of that cancellation and are
    set to zero.
    """
    if _is_report_flat_road(problem):
        end = report_patch_end(problem.deflection / problem.radius, problem.K, problem.S)
        return lambda t: np.asarray(end.pressure(t), dtype=float)
    return lambda t: np.maximum(holding_pressure(problem, t), 0.0)


def _finite(solution: ContactSolution) -> ContactSolution:
    """The solution, or an error naming the inputs when any of its numbers is not finite."""
    parts = [solution.zeta, solution.pressure, [solution.load_parameter]]
    parts += [[p.magnitude for p in solution.line_loads]]
    if not all(np.all(np.isfinite(np.asarray(x, dtype=float))) for x in parts):
        raise ParameterError(
            "radius",
            solution.problem.radius,
            f"a magnitude for which the report criterion's solution is finite (deflection "
            f"{solution.problem.deflection:g}, K = {solution.K:g}, {solution.problem.surface})",
        )
    return solution


def _point_contact(problem: ContactProblem, theta: FloatArray) -> ContactSolution:
    """No patch by the criterion: the band touches at the first point of contact (or not at all).

    A smooth symmetric surface is first touched at ``theta = 0``; the ring carries the line
    load ``P = g(0)/G(0)`` there, with ``G`` the ring's Green's function.
    """

    g0 = float(problem.gap(np.array(0.0)))
    if g0 <= 0.0:
        return ContactSolution.build(
            problem, "report", theta=theta, zeta=np.zeros_like(theta), nodes=theta.size
        )
    load = g0 / float(problem.operator.green_function(0.0))
    return ContactSolution.build(
        problem,
        "report",
        theta=theta,
        zeta=load * problem.operator.green_function(theta),
        zones=[(0.0, 0.0)],
        line_loads=[LineLoad(0.0, load)],
        loads=(load, 0.0),
        nodes=theta.size,
    )


def _difference_holding_pressure(
    problem: ContactProblem, g: FloatArray, dtheta: float, pieces: NDArray[np.intp]
) -> FloatArray:
    """``L_h[g]`` by the difference form; ``-inf`` where the stencil leaves one smooth piece."""
    reach = (problem.operator.stencil(dtheta).size - 1) // 2
    same = np.ones(g.shape, dtype=bool)
    for shift in range(-reach, reach + 1):
        same &= np.roll(pieces, shift) == pieces
    ok = same & (pieces >= 0)
    values = np.where((pieces >= 0) & np.isfinite(g), g, 0.0)
    return np.where(ok, problem.operator.apply_stencil(values, dtheta), -np.inf)
