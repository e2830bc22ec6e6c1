"""Semi-analytic solution of the contact problem (12) for symmetric smooth surfaces.

For the flat road and the drum the solution is symmetric about ``theta = 0`` and has one of two
forms:

* **Point contact.**  A line load ``P`` at ``theta = 0``: ``zeta = P G(theta)`` with ``G`` the
  ring's Green's function (:meth:`~tireshell.band.operator.BandOperator.green_function`) and
  ``P = g(0)/G(0)``.  Valid while the band stays off the surface near the load,
  ``P G''(0) >= g''(0)``.
* **Patch** ``|theta| <= beta``.  Inside, the band lies on the surface (``zeta = g``) under the
  distributed pressure ``q = L[g]``; outside it is free (``L[zeta] = 0``), given in closed form by
  :meth:`~tireshell.band.operator.BandOperator.arc_basis`.  At the edge ``zeta``, ``zeta'`` and
  ``zeta''`` are continuous (no concentrated moment), which fixes the two free constants and
  ``beta``; the jump of ``zeta'''`` is the edge line load ``P = c4 (zeta'''(beta+) - g'''(beta))``
  (``c4`` the coefficient of ``zeta''''`` in the operator, 1 in Eq. 12).

Every solution is checked against the contact conditions (``P >= 0``, ``q >= 0``, ``zeta >= g``)
before it is returned.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (12)-(14).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import brentq

from ..common.errors import ParameterError
from .criterion import patch_pressure
from .intersection import intersection_half_angle
from .problem import ContactProblem
from .solution import ContactSolution, ContactSolverError, LineLoad

__all__ = ["OUTPUT_POINTS", "curvature_mismatch", "solve_semianalytic"]

FloatArray = NDArray[np.float64]

#: Points on which a solution's contact conditions are checked and the band is returned.
OUTPUT_POINTS = 2048


def _matched_arc(
    problem: ContactProblem, beta: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Surface jets at ``beta``, and constants and lengths of the free arcs matched there.

    The free arc (``L[zeta] = 0`` on ``beta <= theta <= 2 pi - beta``) is fitted to ``g`` and
    ``g'`` at ``beta`` by Cramer's rule; vectorised over ``beta``.
    """
    g = problem.surface.jet(problem.radius, problem.deflection, beta, problem.operator.order)
    length = 2.0 * (np.pi - beta)
    v1, v2 = problem.operator.arc_basis(0.0, length, 0)
    s1, s2 = problem.operator.arc_basis(0.0, length, 1)
    det = v1 * s2 - v2 * s1
    c = np.stack([(g[0] * s2 - v2 * g[1]) / det, (v1 * g[1] - g[0] * s1) / det])
    return g, c, length


def _free_derivative(
    problem: ContactProblem,
    c: FloatArray,
    length: FloatArray | float,
    x: FloatArray | float,
    order: int,
) -> FloatArray:
    f1, f2 = problem.operator.arc_basis(x, length, order)
    return c[0] * f1 + c[1] * f2


def curvature_mismatch(problem: ContactProblem, beta: FloatArray | float) -> FloatArray:
    """``zeta''(beta+) - g''(beta)`` of the free arc matched in value and slope at ``beta``.

    Parameters
    ----------
    problem : ContactProblem
        On a smooth symmetric surface.
    beta : float or ndarray
        Candidate patch half-angles [rad].

    Returns
    -------
    ndarray
        The mismatch [-]; the patch edge is its first root.
    """
    b = np.asarray(beta, dtype=float)
    g, c, length = _matched_arc(problem, b)
    return _free_derivative(problem, c, length, 0.0, 2) - g[2]


def solve_semianalytic(problem: ContactProblem) -> ContactSolution:
    """Semi-analytic solution for a symmetric smooth surface (flat road, drum).

    Parameters
    ----------
    problem : ContactProblem
        On a smooth symmetric surface, with a symmetric band operator.

    Returns
    -------
    ContactSolution
        Checked against the contact conditions.

    Raises
    ------
    ContactSolverError
        When the closed form does not cover the contact set, or the problem has a tread
        layer (the caller falls back to the discretised solution).
    """
    if not problem.surface.symmetric_smooth:
        raise ContactSolverError(f"no semi-analytic solution for {type(problem.surface).__name__}")
    if problem.tread_compliance != 0.0:
        raise ContactSolverError(
            f"no semi-analytic solution with a tread layer (tread_compliance = "
            f"{problem.tread_compliance:g}): the discretised one (method='discrete') takes it"
        )
    _check_distinct_rates(problem)
    theta = np.linspace(-np.pi, np.pi, OUTPUT_POINTS, endpoint=False)
    g0 = problem.surface.jet(problem.radius, problem.deflection, np.array(0.0), 2)
    op = problem.operator
    if g0[0] <= 0.0:
        return ContactSolution.build(problem, "exact", theta=theta, zeta=np.zeros_like(theta))
    point_load = float(g0[0] / op.green_function(0.0))
    if point_load * float(op.green_function(0.0, 2)) >= g0[2]:
        return _point(problem, theta, point_load)
    return _patch(problem, theta, _edge_angle(problem))


def _check_distinct_rates(problem: ContactProblem) -> None:
    """Refuse, for the discretised solution to take over, an operator whose free-arc solutions
    coincide: a double characteristic root (``S = 2 sqrt(K)``, where ``u^2 + S u + K`` has one
    root) leaves :meth:`~tireshell.band.operator.BandOperator.arc_basis` one function short."""
    if problem.K <= 0.0:
        return  # the free ring: the Green's function refuses it, naming K
    try:
        problem.operator.arc_basis(0.0, 1.0)
    except ParameterError as exc:
        raise ContactSolverError(
            f"no closed-form free arc at K = {problem.K:g}, S = {problem.S:g} ({exc.valid}: a "
            "double characteristic root)"
        ) from None


def _edge_angle(problem: ContactProblem) -> float:
    """Patch half-angle: first root of the curvature mismatch inside the intersection."""
    edge = intersection_half_angle(problem.surface, problem.radius, problem.deflection)
    betas = edge * np.concatenate(([1e-9], np.linspace(0.0, 1.0, 65)[1:]))
    mismatch = curvature_mismatch(problem, betas)
    crossing = np.flatnonzero((mismatch[:-1] < 0.0) & (mismatch[1:] >= 0.0))
    if crossing.size == 0:
        raise ContactSolverError("no patch edge satisfies the matching conditions")
    lo, hi = betas[crossing[0]], betas[crossing[0] + 1]
    # one more vectorised pass narrows the bracket 64-fold before Brent's method
    fine = np.linspace(lo, hi, 65)
    mismatch = curvature_mismatch(problem, fine)
    i = int(np.flatnonzero((mismatch[:-1] < 0.0) & (mismatch[1:] >= 0.0))[0])
    lo, hi = fine[i], fine[i + 1]
    return float(
        brentq(
            lambda b: float(curvature_mismatch(problem, b)),
            lo,
            hi,
            xtol=1e-14,
            rtol=4 * np.finfo(float).eps,
        )
    )


def _band(
    problem: ContactProblem,
    gap: FloatArray,
    theta: FloatArray,
    beta: float,
    c: FloatArray,
    length: FloatArray | float,
) -> FloatArray:
    inside = np.abs(theta) <= beta
    zeta = np.empty_like(theta)
    zeta[inside] = gap[inside]
    x = np.mod(theta[~inside] - beta, 2.0 * np.pi)
    zeta[~inside] = _free_derivative(problem, c, length, x, 0)
    return zeta


def _patch(problem: ContactProblem, theta: FloatArray, beta: float) -> ContactSolution:
    g, c, length = _matched_arc(problem, np.asarray(beta))
    # the line load is the jump of the highest-order term: c4 times the jump of zeta'''
    lead = float(problem.operator.derivative_coefficients[-1])
    edge_load = lead * (float(_free_derivative(problem, c, length, 0.0, 3)) - float(g[3]))
    q_theta, q, distributed = patch_pressure(problem, beta)
    load = distributed + 2.0 * edge_load * np.cos(beta)
    gap = problem.gap(theta)
    zeta = _band(problem, gap, theta, beta, c, length)
    _check(gap, zeta, min(edge_load, float(q.min())), "patch")
    return ContactSolution.build(
        problem,
        "exact",
        theta=theta,
        zeta=zeta,
        zones=[(-beta, beta)],
        line_loads=[LineLoad(-beta, edge_load), LineLoad(beta, edge_load)],
        pressure_theta=q_theta,
        pressure=q,
        loads=(float(load), 0.0),
        diagnostics={"distributed_load": distributed, "edge_line_load": edge_load},
    )


def _point(problem: ContactProblem, theta: FloatArray, load: float) -> ContactSolution:
    zeta = load * problem.operator.green_function(theta)
    _check(problem.gap(theta), zeta, load, "point")
    return ContactSolution.build(
        problem,
        "exact",
        theta=theta,
        zeta=zeta,
        zones=[(0.0, 0.0)],
        line_loads=[LineLoad(0.0, load)],
        loads=(load, 0.0),
    )


def _check(gap: FloatArray, zeta: FloatArray, least_load: float, regime: str) -> None:
    """Raise unless the loads are compressive and the band stays off the surface elsewhere."""
    scale = max(float(np.max(np.abs(zeta))), 1e-300)
    penetration = float(np.max(np.where(np.isfinite(gap), gap - zeta, -np.inf)))
    if least_load < -1e-9 * max(abs(least_load), 1.0) or penetration > 1e-9 * scale:
        raise ContactSolverError(
            f"the semi-analytic {regime} solution violates the contact conditions "
            f"(least load {least_load:.3g}, penetration {penetration:.3g}); "
            "use method='discrete'"
        )
