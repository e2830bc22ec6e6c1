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

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import brentq

from .grid import grid, runs
from .intersection import intersection_half_angle
from .problem import ContactProblem
from .solution import ContactSolution, LineLoad, resultants

__all__ = ["holding_pressure", "patch_pressure", "report_half_angle", "solve_report"]

FloatArray = NDArray[np.float64]

_PRESSURE_POINTS = 401
_QUADRATURE = np.polynomial.legendre.leggauss(64)


def holding_pressure(problem: ContactProblem, theta: FloatArray) -> FloatArray:
    """``L[g]``, the pressure that holds the band on a smooth surface (Eq. 12 with zeta = g).

    Parameters
    ----------
    problem : ContactProblem
        On a :attr:`~tireshell.contact.surfaces.Surface.symmetric_smooth` surface.
    theta : ndarray
        Angles [rad].

    Returns
    -------
    ndarray
        ``q`` [-].
    """
    jet = problem.surface.jet(
        problem.radius, problem.deflection, np.asarray(theta, dtype=float), problem.operator.order
    )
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
    x, w = _QUADRATURE
    vertical = float(beta * np.sum(w * holding_pressure(problem, beta * x) * np.cos(beta * x)))
    theta = np.linspace(-beta, beta, _PRESSURE_POINTS)
    return theta, holding_pressure(problem, theta), vertical


def report_half_angle(problem: ContactProblem) -> float:
    """Root of ``L[g] = 0`` inside the geometric intersection (Eq. 16 on the flat road) [rad].

    0 where ``L[g] <= 0`` at the centre (no patch by the criterion).

    Parameters
    ----------
    problem : ContactProblem
        On a :attr:`~tireshell.contact.surfaces.Surface.symmetric_smooth` surface.

    Returns
    -------
    float
        Half-angle ``beta`` of the criterion's patch [rad], 0 for no patch.
    """
    if problem.deflection == 0.0 or holding_pressure(problem, np.array(0.0)) <= 0.0:
        return 0.0
    edge = intersection_half_angle(problem.surface, problem.radius, problem.deflection)
    return float(
        brentq(
            lambda t: float(holding_pressure(problem, np.array(t))),
            0.0,
            edge,
            xtol=1e-15,
            rtol=4 * np.finfo(float).eps,
        )
    )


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
    """
    theta = grid(nodes)
    if problem.surface.symmetric_smooth:
        return _smooth(problem, theta)
    dtheta = 2.0 * np.pi / nodes
    g = problem.gap(theta)
    pieces = problem.surface.pieces(problem.radius, problem.deflection, theta)
    needed = _difference_holding_pressure(problem, g, dtheta, pieces)
    holding = np.isfinite(g) & (g > 0.0) & (needed > 0.0)
    chunks = sorted(runs(holding), key=lambda r: float(theta[r[0]]))
    zones = [
        (float(theta[r[0]] - 0.5 * dtheta), float(theta[r[-1]] + 0.5 * dtheta)) for r in chunks
    ]
    force = np.where(holding, needed, 0.0) * dtheta
    return ContactSolution.build(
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


def _smooth(problem: ContactProblem, theta: FloatArray) -> ContactSolution:
    """Flat road and drum: the criterion's patch from the exact derivatives of ``g``."""
    nodes = theta.size
    beta = report_half_angle(problem)
    if beta == 0.0:
        return _point_contact(problem, theta)
    inside = np.abs(theta) < beta
    pressure = np.zeros_like(theta)
    pressure[inside] = holding_pressure(problem, theta[inside])  # the jet inside the patch only
    q_theta, q, vertical = patch_pressure(problem, beta)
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
