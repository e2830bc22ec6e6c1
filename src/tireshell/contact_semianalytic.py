"""Semi-analytic solution of the contact problem (12) for symmetric smooth surfaces.

For the flat road and the drum the solution is symmetric about ``theta = 0`` and has one of two
forms:

* **Point contact.**  A line load ``P`` at ``theta = 0``: ``zeta = P G(theta)`` with ``G`` the
  ring's Green's function (:func:`tireshell.ring.green_function`) and ``P = g(0)/G(0)``.  Valid
  while the band stays off the surface near the load, ``P G''(0) >= g''(0)``.
* **Patch** ``|theta| <= beta``.  Inside, the band lies on the surface (``zeta = g``) under the
  distributed pressure ``q = L[g]``; outside it is free (``L[zeta] = 0``), given in closed form by
  :func:`tireshell.ring.free_arc_basis`.  At the edge ``zeta``, ``zeta'`` and ``zeta''`` are
  continuous (no concentrated moment), which fixes the two free constants and ``beta``; the jump
  of ``zeta'''`` is the edge line load ``P = zeta'''(beta+) - g'''(beta)``.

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

from .contact import (
    ContactSolution,
    ContactSolverError,
    LineLoad,
    intersection_half_angle,
    road_zones,
)
from .ring import free_arc_basis, green_function
from .surfaces import Surface

FloatArray = NDArray[np.float64]

#: Points on which a solution's contact conditions are checked and the band is returned.
OUTPUT_POINTS = 2048
_PRESSURE_POINTS = 401
_QUADRATURE = np.polynomial.legendre.leggauss(64)


def _edge_jet(surface: Surface, beta: float, a: float, h: float) -> FloatArray:
    return surface.jet(np.array(beta), a, h, 4)


def _free_constants(beta: float, g: FloatArray, K: float) -> tuple[FloatArray, float]:
    """Constants of the free arc matched to ``g, g'`` at ``beta``, and the arc length."""
    length = 2.0 * (np.pi - beta)
    m = np.array([free_arc_basis(0.0, length, K, 0), free_arc_basis(0.0, length, K, 1)])
    return np.linalg.solve(m, g[:2]), length


def _free_derivative(c: FloatArray, length: float, K: float, x: FloatArray | float,
                     order: int) -> FloatArray:
    f1, f2 = free_arc_basis(x, length, K, order)
    return c[0] * f1 + c[1] * f2


def curvature_mismatch(surface: Surface, beta: float, a: float, h: float, K: float) -> float:
    """``zeta''(beta+) - g''(beta)`` of the free arc matched in value and slope at ``beta``."""
    g = _edge_jet(surface, beta, a, h)
    c, length = _free_constants(beta, g, K)
    return float(_free_derivative(c, length, K, 0.0, 2)) - float(g[2])


def solve_semianalytic(surface: Surface, a: float, h: float, K: float) -> ContactSolution:
    """Semi-analytic solution for a symmetric smooth surface (flat road, drum)."""
    if not surface.symmetric_smooth:
        raise ContactSolverError(f"no semi-analytic solution for {type(surface).__name__}")
    theta = np.linspace(-np.pi, np.pi, OUTPUT_POINTS, endpoint=False)
    g0 = surface.jet(np.array(0.0), a, h, 2)
    if g0[0] <= 0.0:
        return _no_contact(surface, a, h, K, theta)
    point_load = float(g0[0] / green_function(0.0, K))
    if point_load * float(green_function(0.0, K, 2)) >= g0[2]:
        return _point(surface, a, h, K, theta, point_load)
    beta = _edge_angle(surface, a, h, K)
    return _patch(surface, a, h, K, theta, beta)


def _edge_angle(surface: Surface, a: float, h: float, K: float) -> float:
    """Patch half-angle: first root of the curvature mismatch inside the intersection."""
    edge = intersection_half_angle(surface, a, h)
    betas = edge * np.linspace(0.0, 1.0, 33)[1:]
    mismatch = [curvature_mismatch(surface, b, a, h, K) for b in betas]
    for lo, hi, m_lo, m_hi in zip(betas[:-1], betas[1:], mismatch[:-1], mismatch[1:], strict=True):
        if m_lo < 0.0 <= m_hi:
            return float(brentq(lambda b: curvature_mismatch(surface, b, a, h, K), lo, hi,
                                xtol=1e-15, rtol=4 * np.finfo(float).eps))
    if mismatch[0] >= 0.0:  # the root lies below the first sample
        return float(brentq(lambda b: curvature_mismatch(surface, b, a, h, K),
                            1e-12 * edge, betas[0], xtol=1e-16, rtol=4 * np.finfo(float).eps))
    raise ContactSolverError("no patch edge satisfies the matching conditions")


def _band(surface: Surface, a: float, h: float, K: float, theta: FloatArray, beta: float,
          c: FloatArray, length: float) -> FloatArray:
    inside = np.abs(theta) <= beta
    zeta = np.empty_like(theta)
    zeta[inside] = surface._gap(theta[inside], a, h)
    x = np.mod(theta[~inside] - beta, 2.0 * np.pi)
    zeta[~inside] = _free_derivative(c, length, K, x, 0)
    return zeta


def _patch(surface: Surface, a: float, h: float, K: float, theta: FloatArray,
           beta: float) -> ContactSolution:
    g = _edge_jet(surface, beta, a, h)
    c, length = _free_constants(beta, g, K)
    edge_load = float(_free_derivative(c, length, K, 0.0, 3)) - float(g[3])
    q_theta = np.linspace(-beta, beta, _PRESSURE_POINTS)
    q = _holding(surface, q_theta, a, h, K)
    x, w = _QUADRATURE
    distributed = beta * float(np.sum(w * _holding(surface, beta * x, a, h, K) * np.cos(beta * x)))
    load = distributed + 2.0 * edge_load * np.cos(beta)
    zeta = _band(surface, a, h, K, theta, beta, c, length)
    _check(surface, a, h, theta, zeta, min(edge_load, float(q.min())), "patch")
    zones = [(-beta, beta)]
    return ContactSolution(
        method="exact", regime="patch", zones=zones, zones_road=road_zones(surface, zones, a, h),
        line_loads=[LineLoad(-beta, edge_load), LineLoad(beta, edge_load)],
        pressure_theta=q_theta, pressure=q, theta=theta, zeta=zeta, load_parameter=float(load),
        horizontal_load_parameter=0.0, radius=a, deflection=h, K=K,
        diagnostics={"distributed_load": distributed, "edge_line_load": edge_load},
    )


def _point(surface: Surface, a: float, h: float, K: float, theta: FloatArray,
           load: float) -> ContactSolution:
    zeta = load * green_function(theta, K)
    _check(surface, a, h, theta, zeta, load, "point")
    zones = [(0.0, 0.0)]
    return ContactSolution(
        method="exact", regime="point", zones=zones, zones_road=road_zones(surface, zones, a, h),
        line_loads=[LineLoad(0.0, load)], pressure_theta=np.zeros(0), pressure=np.zeros(0),
        theta=theta, zeta=zeta, load_parameter=load, horizontal_load_parameter=0.0,
        radius=a, deflection=h, K=K,
    )


def _no_contact(surface: Surface, a: float, h: float, K: float,
                theta: FloatArray) -> ContactSolution:
    return ContactSolution(
        method="exact", regime="none", zones=[], zones_road=[], line_loads=[],
        pressure_theta=np.zeros(0), pressure=np.zeros(0), theta=theta, zeta=np.zeros_like(theta),
        load_parameter=0.0, horizontal_load_parameter=0.0, radius=a, deflection=h, K=K,
    )


def _holding(surface: Surface, theta: FloatArray, a: float, h: float, K: float) -> FloatArray:
    jet = surface.jet(theta, a, h, 4)
    return jet[4] + 2.0 * jet[2] + (1.0 + K) * jet[0]


def _check(surface: Surface, a: float, h: float, theta: FloatArray, zeta: FloatArray,
           least_load: float, regime: str) -> None:
    """Raise unless the loads are compressive and the band stays off the surface elsewhere."""
    gap = surface._gap(theta, a, h)
    scale = max(float(np.max(np.abs(zeta))), 1e-300)
    penetration = float(np.max(np.where(np.isfinite(gap), gap - zeta, -np.inf)))
    if least_load < -1e-9 * max(abs(least_load), 1.0) or penetration > 1e-9 * scale:
        raise ContactSolverError(
            f"the semi-analytic {regime} solution violates the contact conditions "
            f"(least load {least_load:.3g}, penetration {penetration:.3g}); "
            "use method='discrete'"
        )
