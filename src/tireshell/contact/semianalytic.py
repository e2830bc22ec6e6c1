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
    _holding_pressure,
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


def _matched_arc(
    surface: Surface, beta: FloatArray, a: float, h: float, K: float
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Surface jets at ``beta``, and constants and lengths of the free arcs matched there.

    The free arc (``L[zeta] = 0`` on ``beta <= theta <= 2 pi - beta``) is fitted to ``g`` and
    ``g'`` at ``beta`` by Cramer's rule; vectorised over ``beta``.
    """
    g = surface.jet(beta, a, h, 4)
    length = 2.0 * (np.pi - beta)
    v1, v2 = free_arc_basis(0.0, length, K, 0)
    s1, s2 = free_arc_basis(0.0, length, K, 1)
    det = v1 * s2 - v2 * s1
    c = np.stack([(g[0] * s2 - v2 * g[1]) / det, (v1 * g[1] - g[0] * s1) / det])
    return g, c, length


def _free_derivative(
    c: FloatArray, length: FloatArray | float, K: float, x: FloatArray | float, order: int
) -> FloatArray:
    f1, f2 = free_arc_basis(x, length, K, order)
    return c[0] * f1 + c[1] * f2


def curvature_mismatch(
    surface: Surface, beta: FloatArray | float, a: float, h: float, K: float
) -> FloatArray:
    """``zeta''(beta+) - g''(beta)`` of the free arc matched in value and slope at ``beta``."""
    b = np.asarray(beta, dtype=float)
    g, c, length = _matched_arc(surface, b, a, h, K)
    return _free_derivative(c, length, K, 0.0, 2) - g[2]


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
    betas = edge * np.concatenate(([1e-9], np.linspace(0.0, 1.0, 65)[1:]))
    mismatch = curvature_mismatch(surface, betas, a, h, K)
    crossing = np.flatnonzero((mismatch[:-1] < 0.0) & (mismatch[1:] >= 0.0))
    if crossing.size == 0:
        raise ContactSolverError("no patch edge satisfies the matching conditions")
    lo, hi = betas[crossing[0]], betas[crossing[0] + 1]
    # one more vectorised pass narrows the bracket 64-fold before Brent's method
    fine = np.linspace(lo, hi, 65)
    mismatch = curvature_mismatch(surface, fine, a, h, K)
    i = int(np.flatnonzero((mismatch[:-1] < 0.0) & (mismatch[1:] >= 0.0))[0])
    lo, hi = fine[i], fine[i + 1]
    return float(
        brentq(
            lambda b: float(curvature_mismatch(surface, b, a, h, K)),
            lo,
            hi,
            xtol=1e-14,
            rtol=4 * np.finfo(float).eps,
        )
    )


def _band(
    gap: FloatArray,
    K: float,
    theta: FloatArray,
    beta: float,
    c: FloatArray,
    length: FloatArray | float,
) -> FloatArray:
    inside = np.abs(theta) <= beta
    zeta = np.empty_like(theta)
    zeta[inside] = gap[inside]
    x = np.mod(theta[~inside] - beta, 2.0 * np.pi)
    zeta[~inside] = _free_derivative(c, length, K, x, 0)
    return zeta


def _patch(
    surface: Surface, a: float, h: float, K: float, theta: FloatArray, beta: float
) -> ContactSolution:
    g, c, length = _matched_arc(surface, np.asarray(beta), a, h, K)
    edge_load = float(_free_derivative(c, length, K, 0.0, 3)) - float(g[3])
    q_theta = np.linspace(-beta, beta, _PRESSURE_POINTS)
    q = _holding_pressure(surface, q_theta, a, h, K)
    x, w = _QUADRATURE
    distributed = beta * float(
        np.sum(w * _holding_pressure(surface, beta * x, a, h, K) * np.cos(beta * x))
    )
    load = distributed + 2.0 * edge_load * np.cos(beta)
    gap = surface._gap(theta, a, h)
    zeta = _band(gap, K, theta, beta, c, length)
    _check(gap, zeta, min(edge_load, float(q.min())), "patch")
    zones = [(-beta, beta)]
    return ContactSolution(
        method="exact",
        regime="patch",
        zones=zones,
        zones_road=road_zones(surface, zones, a, h),
        line_loads=[LineLoad(-beta, edge_load), LineLoad(beta, edge_load)],
        pressure_theta=q_theta,
        pressure=q,
        theta=theta,
        zeta=zeta,
        load_parameter=float(load),
        horizontal_load_parameter=0.0,
        radius=a,
        deflection=h,
        K=K,
        diagnostics={"distributed_load": distributed, "edge_line_load": edge_load},
    )


def _point(
    surface: Surface, a: float, h: float, K: float, theta: FloatArray, load: float
) -> ContactSolution:
    zeta = load * green_function(theta, K)
    _check(surface._gap(theta, a, h), zeta, load, "point")
    zones = [(0.0, 0.0)]
    return ContactSolution(
        method="exact",
        regime="point",
        zones=zones,
        zones_road=road_zones(surface, zones, a, h),
        line_loads=[LineLoad(0.0, load)],
        pressure_theta=np.zeros(0),
        pressure=np.zeros(0),
        theta=theta,
        zeta=zeta,
        load_parameter=load,
        horizontal_load_parameter=0.0,
        radius=a,
        deflection=h,
        K=K,
    )


def _no_contact(
    surface: Surface, a: float, h: float, K: float, theta: FloatArray
) -> ContactSolution:
    return ContactSolution(
        method="exact",
        regime="none",
        zones=[],
        zones_road=[],
        line_loads=[],
        pressure_theta=np.zeros(0),
        pressure=np.zeros(0),
        theta=theta,
        zeta=np.zeros_like(theta),
        load_parameter=0.0,
        horizontal_load_parameter=0.0,
        radius=a,
        deflection=h,
        K=K,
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
