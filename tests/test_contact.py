"""Exact unilateral contact of the band, Eq. (12) on the whole circle.

    L[zeta] = zeta'''' + 2 zeta'' + (1 + K) zeta = q,   zeta >= g,   q >= 0,   q (zeta - g) = 0,

``F = int q cos(theta)`` (line loads included).  The checks are independent of the solvers where
they can be: the ring's Green's function superposed over the returned loads (and, at the report's
tire, solved for the patch edge on its own), the Fourier series of the Green's function for a
point contact, the load balance ``F = K int zeta cos`` (the bending part of ``L`` annihilates
``cos``), a dense circulant compliance built from the library's stencil
(:meth:`tireshell.band.operator.BandOperator.stencil`) with OSQP, the geometric and
``K -> infinity`` limits, and the report's Eq. (16).  ``L`` itself is never restated here: the
tests apply the library's :class:`~tireshell.band.operator.BandOperator`.

Convergence of the discretised solution to the semi-analytic one (flat road and drum, log-log
fit of the relative error over N = 512..8192, see ``test_discrete_converges_to_semianalytic``):

* half-angle of the patch: second order, observed slopes 1.91-2.26; asserted 2 +- 0.35;
* edge line load: about second order, observed slopes 1.64-2.76 (it is recovered from the
  balance of the zone: nodal forces against the distributed pressure fitted on the interior
  nodes; the earlier recovery from the two end nodes alone was first order, slopes 0.93-1.2);
  asserted >= 2 - 0.5, which that first-order recovery fails;
* load ``F``: slopes 1.2-2.7 (errors already 1e-6..1e-7 at N = 512 and erratic in sign, as the
  edge moves within a grid cell); the fit is noisy, so only a slope >= 1 is asserted.

The fit needs N = 8192: over 512..4096 alone the sub-cell position of the edge makes the slopes
scatter (1.3-2.7 for the line load).
"""

from __future__ import annotations

import itertools
import math
from functools import cache

import numpy as np
import pytest
from scipy import integrate
from scipy.linalg import circulant
from scipy.optimize import brentq

from tireshell.band.operator import BandOperator
from tireshell.common.errors import ParameterError
from tireshell.contact.complementarity import LcpResult, solve_lcp_nnls
from tireshell.contact.discrete import solve_nested
from tireshell.contact.face import band_on_contact_set
from tireshell.contact.grid import grid
from tireshell.contact.intersection import intersection_half_angle, intersection_length
from tireshell.contact.lcp import solve_lcp
from tireshell.contact.solution import ContactSolution, ContactSolverError
from tireshell.contact.solve import contact_problem, solve_contact
from tireshell.contact.surfaces import Cleat, Drum, FlatRoad, Profile, Surface, surface_point
from tireshell.report.criterion import interior_pressure, report_patch_end, report_patch_length
from tireshell.report.reference import AUTO_DEFLECTION, AUTO_K, AUTO_PATCH_LENGTH, auto_radius


@cache
def solve(
    a: float,
    h: float,
    K: float,
    surface: Surface | None = None,
    method: str = "exact",
    nodes: int | None = None,
) -> ContactSolution:
    return solve_contact(a, h, K, surface, method=method, nodes=nodes)  # type: ignore[arg-type]


def holding_pressure(a: float, h: float, K: float, surface: Surface, theta) -> np.ndarray:
    """``L[g]`` from the surface's derivatives (the pressure holding the band on it)."""
    jet = surface.jet(a, h, np.asarray(theta, dtype=float), 4)
    return BandOperator(K).apply_to_jet(jet)


def green_series(theta, K: float, terms: int = 200_000) -> np.ndarray:
    """Ring's Green's function ``(1/2 pi) sum_n exp(i n theta)/Lhat(n)`` by its Fourier series.

    Independent of the residue formula of ``BandOperator.green_function``; the tail after
    ``terms`` is below ``1/(3 pi terms^3)``.
    """
    op = BandOperator(K)
    n = np.arange(1, terms + 1, dtype=float)
    t = np.atleast_1d(np.asarray(theta, dtype=float))
    weights = 1.0 / op.symbol(n)
    total = 1.0 / op.symbol(0.0) + 2.0 * np.array([np.sum(weights * np.cos(n * v)) for v in t])
    return total / (2.0 * np.pi)


def mirror_index(n: int) -> np.ndarray:
    """Index of ``-theta_j`` for the grid ``theta_j = 2 pi j/n`` (mod 2 pi)."""
    return (-np.arange(n)) % n


def dense_operator(nodes: int, K: float) -> np.ndarray:
    """The dense periodic difference matrix of ``L``: the circulant of the library's stencil."""
    h = 2.0 * np.pi / nodes
    weights = BandOperator(K).stencil(h)
    reach = (weights.size - 1) // 2
    col = np.zeros(nodes)
    for offset, weight in zip(range(-reach, reach + 1), weights, strict=True):
        col[(-offset) % nodes] = weight  # (A v)_i = sum_j w_j v_(i+j): A[i, i+j] = col[-j]
    return circulant(col)


def dense_compliance(nodes: int, K: float) -> np.ndarray:
    """``zeta = C f``: inverse of the dense difference matrix of ``L``, over ``h``.

    Inverted densely: an independent solver of the same discrete problem as the FFT and
    moment-form ones of the library.
    """
    return np.linalg.inv(dense_operator(nodes, K)) / (2.0 * np.pi / nodes)


PATCH_CASES = [
    (0.3665, 0.0254, 336.0, FlatRoad()),  # the report's tire: a = 14.43 in, H = 1 in
    (0.35, 0.05, 1000.0, FlatRoad()),
    (0.35, 0.04, 336.0, FlatRoad()),
    (0.35, 0.05, 336.0, Drum(0.8)),
    (0.35, 0.03, 336.0, Drum(1.0)),
]
PATCH_IDS = ["report-tire", "flat-K1000", "flat-K336", "drum-0.8", "drum-1.0"]


# --------------------------------------------------------------------------------------------
# Semi-analytic against discretised: convergence and agreement
# --------------------------------------------------------------------------------------------

# one of the two tests allowed beyond 4096 nodes (each solve is O(N): all of them take < 1 s)
NODES = [512, 1024, 2048, 4096, 8192]

CONVERGENCE = [
    (0.3665, 0.0254, 336.0, FlatRoad()),
    (0.35, 0.05, 1000.0, FlatRoad()),
    (0.35, 0.04, 336.0, FlatRoad()),
    (0.35, 0.03, 3000.0, FlatRoad()),
    (0.35, 0.03, 336.0, Drum(1.0)),
    (0.35, 0.05, 336.0, Drum(0.8)),
    (0.35, 0.04, 500.0, Drum(2.0)),
]


def _slope(errors: list[float]) -> float:
    return float(-np.polyfit(np.log(NODES), np.log(np.abs(errors)), 1)[0])


@pytest.mark.parametrize("case", CONVERGENCE, ids=lambda v: repr(v)[:40])
def test_discrete_converges_to_semianalytic(case: tuple) -> None:
    exact = solve(*case)
    assert exact.regime == "patch"
    errors: dict[str, list[float]] = {"F": [], "beta": [], "P": []}
    for n in NODES:
        d = solve(*case, method="discrete", nodes=n)
        assert d.regime == "patch"
        errors["F"].append(d.load_parameter / exact.load_parameter - 1.0)
        errors["beta"].append(d.half_angle / exact.half_angle - 1.0)
        errors["P"].append(d.edge_line_load / exact.edge_line_load - 1.0)
    rate_f, rate_beta, rate_p = (_slope(errors[k]) for k in ("F", "beta", "P"))
    # second order in the half-angle (observed 1.91-2.26), margin 0.35 either way
    assert abs(rate_beta - 2.0) <= 0.35, rate_beta
    # about second order in the edge line loads (observed 1.64-2.76: the sub-cell position of
    # the edge makes the fit noisy), margin 0.5 below; a first-order recovery (0.93-1.2) fails
    assert rate_p >= 2.0 - 0.5, rate_p
    # the load: errors small and erratic in sign from the coarsest grid on, at least first order
    assert rate_f >= 1.0, rate_f
    # error levels at the finest grid (h^2 ~ 6e-7): the constants of the O(h^2) terms are O(1-10)
    assert abs(errors["F"][-1]) < 2e-6
    assert abs(errors["beta"][-1]) < 2e-5
    assert abs(errors["P"][-1]) < 1e-5


AGREEMENT_CASES = [
    (0.3665, 0.0254, 336.0, FlatRoad()),
    (0.35, 0.0245, 336.0, FlatRoad()),
    (0.35, 0.035, 336.0, FlatRoad()),
    (0.35, 0.07, 336.0, FlatRoad()),
    (0.35, 0.035, 100.0, FlatRoad()),
    (0.35, 0.0525, 100.0, FlatRoad()),
    (0.35, 0.03, 200.0, FlatRoad()),
    (0.35, 0.05, 336.0, Drum(0.8)),
    (0.35, 0.03, 336.0, Drum(1.0)),
]


@pytest.mark.parametrize("case", AGREEMENT_CASES, ids=lambda v: repr(v)[:40])
def test_discrete_pressure_and_line_loads_at_4096_nodes(case: tuple) -> None:
    a, h, K, surface = case
    exact = solve(*case)
    d = solve(*case, method="discrete", nodes=4096)
    assert exact.regime == d.regime == "patch"
    step = 2.0 * np.pi / 4096
    away = np.abs(d.pressure_theta) <= exact.half_angle - 3.0 * step
    assert away.sum() >= 10
    reference = holding_pressure(a, h, K, surface, d.pressure_theta[away])
    np.testing.assert_allclose(d.pressure[away], reference, rtol=0.02)
    # the exact pressure itself, from the report's derivatives (15) on the flat road
    if isinstance(surface, FlatRoad):
        theta0 = math.acos(1.0 - h / a)
        np.testing.assert_allclose(
            exact.pressure, interior_pressure(theta0, K, exact.pressure_theta), rtol=1e-10
        )
    assert len(d.line_loads) == 2
    for load in d.line_loads:
        assert load.magnitude == pytest.approx(exact.edge_line_load, rel=0.01)
    assert d.half_angle == pytest.approx(exact.half_angle, rel=1e-3)
    assert d.load_parameter == pytest.approx(exact.load_parameter, rel=1e-4)


@pytest.mark.parametrize("K", [1000.0, 3000.0, 1.0e4])
@pytest.mark.parametrize("ratio", [0.1, 0.2])
def test_line_loads_at_high_K_within_one_percent_at_4096(K: float, ratio: float) -> None:
    # recovered from the zone balance, the line loads are within 2e-4 at 4096 nodes up to
    # K = 1e4 (the end-node recovery used before was 0.6-2.2 % off at K = 1000-1e4)
    exact = solve(0.35, ratio * 0.35, K)
    coarse = solve(0.35, ratio * 0.35, K, method="discrete", nodes=4096)
    for load in coarse.line_loads:
        assert load.magnitude == pytest.approx(exact.edge_line_load, rel=1e-3)
    assert abs(coarse.edge_line_load / exact.edge_line_load - 1.0) < 0.01


def test_discrete_point_load_converges_at_second_order() -> None:
    # below the patch threshold both solvers give one line load at theta = 0; the grid's
    # compliance differs from the ring's by O(h^2), so the load does too
    a, h, K = 0.35, 0.005, 336.0
    exact = solve(a, h, K)
    assert exact.regime == "point"
    errors = []
    for n in (1024, 2048, 4096):
        d = solve(a, h, K, method="discrete", nodes=n)
        assert d.regime == "point" and d.zones == [(0.0, 0.0)]
        errors.append(d.point_load / exact.point_load - 1.0)
    rates = [math.log2(errors[i] / errors[i + 1]) for i in range(2)]
    for rate in rates:
        assert rate == pytest.approx(2.0, abs=0.1)  # a clean h^2 (observed 2.00)
    assert abs(errors[-1]) < 1e-5


# --------------------------------------------------------------------------------------------
# Load balance: integrating (12) against cos and sin
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("case", PATCH_CASES, ids=PATCH_IDS)
def test_load_balance_semianalytic(case: tuple) -> None:
    sol = solve(*case)
    a, h, K, surface = case
    step = 2.0 * np.pi / sol.theta.size
    # periodic trapezoidal rule; zeta''' jumps at the edges, so the error is O(h^4)
    vertical = K * step * np.sum(sol.zeta * np.cos(sol.theta))
    horizontal = K * step * np.sum(sol.zeta * np.sin(sol.theta))
    assert sol.load_parameter == pytest.approx(vertical, rel=1e-7)
    assert abs(horizontal) < 1e-10 * sol.load_parameter
    assert sol.horizontal_load_parameter == 0.0
    # F is the distributed load plus the two edge line loads
    beta, P = sol.half_angle, sol.edge_line_load
    distributed, _ = integrate.quad(
        lambda t: float(holding_pressure(a, h, K, surface, t) * math.cos(t)),
        -beta,
        beta,
        epsabs=0,
        epsrel=1e-13,
    )
    assert sol.load_parameter == pytest.approx(distributed + 2.0 * P * math.cos(beta), rel=1e-11)


@pytest.mark.parametrize(
    "case",
    [
        (0.35, 0.03, 336.0, FlatRoad()),
        (0.35, 0.05, 336.0, Drum(0.8)),
        (0.35, 0.02, 336.0, Cleat(0.01, 0.02, 0.06)),
        (0.35, 0.03, 336.0, Cleat(0.01, 0.04, -0.05, "round")),
        (0.35, 0.03, 336.0, Cleat(0.005, 0.05, 0.0)),
    ],
    ids=["flat", "drum", "cleat-ahead", "round-cleat-behind", "wide-cleat"],
)
def test_load_balance_discrete(case: tuple) -> None:
    n = 4096
    sol = solve(*case, method="discrete", nodes=n)
    K = case[2]
    step = 2.0 * np.pi / n
    # the difference operator maps cos(theta) to ((sigma_1 - 1)^2 + K) cos(theta)
    symbol = BandOperator(K).fd_symbol(n)[1]
    cos_moment = step * np.sum(sol.zeta * np.cos(sol.theta))
    sin_moment = step * np.sum(sol.zeta * np.sin(sol.theta))
    assert sol.load_parameter == pytest.approx(symbol * cos_moment, rel=1e-10)
    assert sol.load_parameter == pytest.approx(K * cos_moment, rel=1e-9)
    assert sol.horizontal_load_parameter == pytest.approx(
        -symbol * sin_moment, rel=1e-8, abs=1e-10 * sol.load_parameter
    )
    # F sums the line loads and the distributed pressure integrated between the zone edges
    # (the pressure is returned at every node of a zone; a cubic spline through the samples)
    from scipy.interpolate import CubicSpline

    distributed = 0.0
    for start, end in sol.zones:
        if end == start:
            continue
        order = np.argsort(sol.pressure_theta)
        spline = CubicSpline(
            sol.pressure_theta[order], sol.pressure[order] * np.cos(sol.pressure_theta[order])
        )
        distributed += float(spline.integrate(start, end))
    lines = sum(p.magnitude * math.cos(p.theta) for p in sol.line_loads)
    assert distributed + lines == pytest.approx(sol.load_parameter, rel=1e-6)


# --------------------------------------------------------------------------------------------
# Matching conditions of the semi-analytic patch
# --------------------------------------------------------------------------------------------

_GAUSS = np.polynomial.legendre.leggauss(80)


def _quad(f, lo: float, hi: float) -> float:
    x, w = _GAUSS
    half = 0.5 * (hi - lo)
    return float(half * np.sum(w * f(half * x + 0.5 * (hi + lo))))


def superposed_band(sol: ContactSolution, surface: Surface, theta: float) -> float:
    """``zeta = int G(theta - phi) q(phi) dphi + P [G(theta - beta) + G(theta + beta)]``."""
    a, h, K = sol.radius, sol.deflection, sol.K
    beta, P = sol.half_angle, sol.edge_line_load
    op = BandOperator(K)
    cuts = sorted({-beta, beta, *([theta] if abs(theta) < beta else [])})

    def integrand(phi: np.ndarray) -> np.ndarray:
        return op.green_function(theta - phi) * holding_pressure(a, h, K, surface, phi)

    spread = sum(_quad(integrand, lo, hi) for lo, hi in itertools.pairwise(cuts))
    return spread + P * float(op.green_function(theta - beta) + op.green_function(theta + beta))


@pytest.mark.parametrize("case", PATCH_CASES, ids=PATCH_IDS)
def test_semianalytic_band_is_green_superposition_of_its_loads(case: tuple) -> None:
    a, h, _, surface = case
    sol = solve(*case)
    beta = sol.half_angle
    # inside the patch the loads hold the band exactly on the surface
    inside = np.linspace(-beta, beta, 11)
    on = np.array([superposed_band(sol, surface, float(t)) for t in inside])
    np.testing.assert_allclose(on, surface.gap(a, h, inside), rtol=0, atol=1e-12)
    # outside it is the ring's response to those loads
    pick = np.flatnonzero(np.abs(sol.theta) > beta)[::37]
    off = np.array([superposed_band(sol, surface, float(t)) for t in sol.theta[pick]])
    np.testing.assert_allclose(off, sol.zeta[pick], rtol=0, atol=1e-12)


@pytest.mark.parametrize("case", PATCH_CASES, ids=PATCH_IDS)
def test_semianalytic_matching_conditions_via_free_arc(case: tuple) -> None:
    a, h, K, surface = case
    op = BandOperator(K)
    sol = solve(*case)
    beta, P = sol.half_angle, sol.edge_line_load
    # the band off the patch is a free arc symmetric about pi: fit its two constants
    free = np.abs(sol.theta) > beta
    x = np.mod(sol.theta[free] - beta, 2.0 * np.pi)
    length = 2.0 * (np.pi - beta)
    basis = np.column_stack(op.arc_basis(x, length, 0))
    c, *_ = np.linalg.lstsq(basis, sol.zeta[free], rcond=None)
    assert np.max(np.abs(basis @ c - sol.zeta[free])) < 1e-12 * np.max(np.abs(sol.zeta))
    edge = [float(np.dot(c, op.arc_basis(0.0, length, k))) for k in range(4)]
    g = surface.jet(a, h, np.array([beta]), 3)[:, 0]
    # zeta, zeta', zeta'' continuous at the edge (no concentrated moment) ...
    for k in range(3):
        assert edge[k] == pytest.approx(g[k], rel=1e-8, abs=1e-10 * max(abs(g[k]), 1.0))
    # ... and zeta''' jumps by the edge line load
    assert edge[3] - g[3] == pytest.approx(P, rel=1e-8)
    assert P > 0.0
    # q >= 0 inside, zeta >= g outside
    assert np.all(sol.pressure >= 0.0)
    gap = surface.gap(a, h, sol.theta)
    outside = free & np.isfinite(gap)
    assert np.all(sol.zeta[outside] >= gap[outside])
    np.testing.assert_allclose(sol.zeta[~free], gap[~free], rtol=0, atol=1e-15)


@pytest.mark.parametrize("case", PATCH_CASES, ids=PATCH_IDS)
def test_semianalytic_band_leaves_the_surface_cubically(case: tuple) -> None:
    # zeta - g = P x^3/6 + O(x^4) just outside the edge: a jump in zeta, zeta' or zeta'' would
    # make the ratio below blow up as x -> 0 (finite differences on the returned band)
    a, h, _, surface = case
    sol = solve(*case)
    beta, P = sol.half_angle, sol.edge_line_load
    step = 2.0 * np.pi / sol.theta.size
    gap = surface.gap(a, h, sol.theta)
    for side in (1.0, -1.0):
        x = side * sol.theta - beta
        near = (x > 0.2 * step) & (x < 6.0 * step)
        ratio = (sol.zeta - gap)[near] / (P * x[near] ** 3 / 6.0)
        assert np.all(np.abs(ratio - 1.0) < 0.05)
        intercept = np.polyfit(x[near], ratio, 1)[1]
        assert intercept == pytest.approx(1.0, abs=2e-3)


def test_semianalytic_pressure_positive_and_band_off_surface_on_fine_grid() -> None:
    a, h, K, surface = 0.35, 0.07, 336.0, FlatRoad()
    sol = solve(a, h, K, surface)
    t = np.linspace(sol.half_angle, np.pi, 4001)[1:]
    band = np.array([superposed_band(sol, surface, float(v)) for v in t[::40]])
    gap = surface.gap(a, h, t[::40])
    ok = np.isfinite(gap)
    assert np.all(band[ok] > gap[ok])
    inside = np.linspace(-sol.half_angle, sol.half_angle, 2001)
    assert np.all(holding_pressure(a, h, K, surface, inside) > 0.0)


def _green_patch_edge(a: float, h: float, K: float, surface: Surface) -> tuple[float, float]:
    """Patch half-angle and edge load from the Green's function alone (no free-arc basis).

    With ``q = L[g]`` on ``|theta| < beta`` and ``P`` at each edge, the superposed band obeys
    ``L[zeta - g] = 0`` inside, and being even it equals ``g`` there iff ``zeta(0) = g(0)`` and
    ``zeta''(0) = g''(0)``; the first gives ``P``, the second is solved for ``beta``.  The
    matching at the edge is then automatic (``G`` is C^2).
    """
    op = BandOperator(K)
    g0 = surface.jet(a, h, np.array([0.0]), 2)[:, 0]

    def spread(beta: float, order: int) -> float:
        def f(phi: np.ndarray) -> np.ndarray:
            return op.green_function(phi, order) * holding_pressure(a, h, K, surface, phi)

        return _quad(f, -beta, 0.0) + _quad(f, 0.0, beta)  # G'' has a kink at 0

    def edge_load(beta: float) -> float:
        return (g0[0] - spread(beta, 0)) / (2.0 * float(op.green_function(beta)))

    def mismatch(beta: float) -> float:
        return spread(beta, 2) + 2.0 * edge_load(beta) * float(op.green_function(beta, 2)) - g0[2]

    theta0 = float(surface.intersection_half_angle(a, h))  # type: ignore[arg-type]
    betas = np.linspace(1e-4, 0.999 * theta0, 61)
    signs = np.sign([mismatch(float(b)) for b in betas])
    first = int(np.flatnonzero(np.diff(signs))[0])
    beta = brentq(mismatch, betas[first], betas[first + 1], xtol=1e-15, rtol=1e-15)
    return float(beta), edge_load(float(beta))


def test_report_tire_exact_patch_is_under_a_fifth_of_eq16() -> None:
    # the report's calibration pair: H = 1 in with an 8 in patch gives K = 336 (Section V);
    # at the band radius that reproduces it (14.43 in), Eq. (16) gives back the 8 in ...
    a, h, K = auto_radius(), AUTO_DEFLECTION, AUTO_K
    assert report_patch_length(a, h, K) == pytest.approx(AUTO_PATCH_LENGTH, rel=1e-9)
    # ... while the exact patch, confirmed by an independent formulation (the Green's function
    # solved for the edge), is less than a fifth of it
    exact = solve(a, h, K)
    beta, load = _green_patch_edge(a, h, K, FlatRoad())
    assert exact.half_angle == pytest.approx(beta, rel=1e-9)
    assert exact.edge_line_load == pytest.approx(load, rel=1e-9)
    # on the flat road the edges are at x = +-(a - H) tan(beta)
    assert exact.patch_length == pytest.approx(2.0 * (a - h) * math.tan(beta), rel=1e-12)
    assert exact.patch_length < 0.2 * AUTO_PATCH_LENGTH


def test_point_contact_is_the_ring_under_one_line_load() -> None:
    # below the patch threshold the band touches at theta = 0 only: zeta = P G, P = g(0)/G(0);
    # G from its Fourier series (independent of the residue formula the solver uses)
    a, h, K = 0.35, 0.005, 336.0
    sol = solve(a, h, K)
    assert sol.regime == "point" and sol.zones == [(0.0, 0.0)]
    load = (h / a) / float(green_series(0.0, K)[0])
    assert sol.point_load == pytest.approx(load, rel=1e-10)
    assert sol.load_parameter == pytest.approx(load, rel=1e-10)  # F = P cos(0)
    pick = np.arange(0, sol.theta.size, 64)
    band = load * green_series(sol.theta[pick], K)
    np.testing.assert_allclose(sol.zeta[pick], band, rtol=0, atol=1e-12 * h / a)
    # a valid point contact: the band stays off the road everywhere else
    gap = FlatRoad().gap(a, h, sol.theta)
    finite = np.isfinite(gap) & (sol.theta != 0.0)
    assert np.all(sol.zeta[finite] > gap[finite])
    # no patch: no half-angle and no edge line loads
    assert sol.half_angle == 0.0 and sol.patch_length == 0.0
    with pytest.raises(ParameterError):
        _ = sol.edge_line_load
    patch = solve(0.35, 0.03, 336.0)
    with pytest.raises(ParameterError):
        _ = patch.point_load


# --------------------------------------------------------------------------------------------
# Complementarity of the discrete solution and independent solvers
# --------------------------------------------------------------------------------------------

LCP_CASES = [
    (0.35, 0.03, 336.0, FlatRoad()),
    (0.35, 0.05, 336.0, Drum(0.8)),
    (0.35, 0.03, 336.0, Cleat(0.005, 0.05, 0.0)),
    (0.35, 0.02, 336.0, Cleat(0.01, 0.02, 0.06)),
    (0.35, 0.03, 336.0, Cleat(0.01, 0.1, 0.0)),
]
LCP_IDS = ["flat", "drum", "wide-cleat", "cleat-ahead", "three-zones"]


def _assert_complementary(result: LcpResult, g: np.ndarray, name: str = "") -> None:
    """KKT of the discrete LCP to the rounding of the grid."""
    force, w = result.force, result.gap
    finite = np.isfinite(g)
    reach = float(np.max(g))
    assert np.all(force >= 0.0), name
    assert np.all(w[finite] >= -1e-13 * reach), name
    assert np.max(np.abs(force * np.where(finite, w, 0.0))) < 1e-13 * reach * force.max(), name
    assert np.all(force[~finite] == 0.0), name
    assert np.all(np.isposinf(w[~finite])), name


@pytest.mark.parametrize("case", LCP_CASES, ids=LCP_IDS)
def test_discrete_complementarity(case: tuple) -> None:
    a, h, K, surface = case
    result, g = solve_nested(contact_problem(a, h, K, surface), 4096)
    _assert_complementary(result, g)
    finite = np.isfinite(g)
    reach = float(np.max(g))
    # the band is the ring's response to the nodal forces (FFT, independent of the face
    # solves); the forces are fourth differences of the band, rounded to about 1e-7 at 4096
    # nodes (lcp.pressure_noise; contact nodes negative within 8 times that are clipped to
    # zero), which the compliance (about 5e-6 a node) maps back to ~2e-11 of max(g)
    nodes = g.size
    response = BandOperator(K).fd_solve(result.force * nodes / (2.0 * np.pi))
    np.testing.assert_allclose(result.deflection, response, rtol=0, atol=1e-10 * reach)
    sol = solve(*case, method="discrete", nodes=4096)
    assert sol.diagnostics["min_gap"] >= -1e-13 * reach
    gap = surface.gap(a, h, sol.theta)
    assert np.all(sol.zeta[finite] - gap[finite] >= -1e-13 * reach)
    np.testing.assert_allclose(sol.zeta - g, result.gap, rtol=0, atol=1e-14)


def _contact_sets(n: int) -> dict[str, np.ndarray]:
    """Contact sets of every shape the face solve distinguishes (indices on ``n`` nodes)."""
    r = n // 512
    return {
        "patch-and-point": np.r_[np.arange(-10 * r, 10 * r + 1) % n, 30 * r],
        "wrapping-run": np.r_[np.arange(n - 5 * r, n), np.arange(0, 7 * r), 40 * r],
        "points-only": np.array([0, 25 * r, n - 22 * r]),  # no run of two: coupled across the cut
        "one-node": np.array([3 * r]),
    }


@pytest.mark.parametrize("nodes", [512, 4096])
def test_face_solve_holds_the_band_on_its_contact_set(nodes: int) -> None:
    # zeta = g on the set and L_h zeta = 0 off it, checked by the FFT inverse of L_h (the
    # pressure maps back to the band) and, at 512 nodes, by a dense solve of the same system
    K = 336.0
    op = BandOperator(K)
    g = FlatRoad().gap(0.35, 0.03, grid(nodes))
    for name, index in _contact_sets(nodes).items():
        active = np.zeros(nodes, dtype=bool)
        active[index] = True
        zeta, q = band_on_contact_set(active, g, op)
        np.testing.assert_array_equal(zeta[active], g[active], err_msg=name)
        assert np.max(np.abs(q[~active])) < 1e-10 * np.max(np.abs(q)), name
        back = op.fd_solve(np.where(active, q, 0.0))
        np.testing.assert_allclose(back, zeta, rtol=0, atol=1e-10 * np.max(g), err_msg=name)
        if nodes == 512:
            # rows of the set replaced by zeta_i = g_i next to weights ~1/h^4 = 4e7: the dense
            # matrix has a condition number ~1e9, so it rounds at ~1e-9 of max(g) (observed)
            matrix = dense_operator(nodes, K)
            rows = np.flatnonzero(active)
            matrix[rows] = 0.0
            matrix[rows, rows] = 1.0
            rhs = np.where(active, g, 0.0)
            dense = np.linalg.solve(matrix, rhs)
            np.testing.assert_allclose(zeta, dense, rtol=0, atol=1e-8 * np.max(g), err_msg=name)


def _osqp_forces(g: np.ndarray, C: np.ndarray) -> np.ndarray:
    """``min 1/2 f'Cf - g'f, f >= 0`` by OSQP on the candidate nodes, then the active set
    re-solved exactly (OSQP alone is accurate to about 1e-6)."""
    osqp = pytest.importorskip("osqp")
    import scipy.sparse as sparse

    cand = np.flatnonzero(np.isfinite(g) & (g > -np.max(g)))
    block = C[np.ix_(cand, cand)]
    scale = 1.0 / np.max(block)
    modern = int(osqp.__version__.split(".")[0]) >= 1
    problem = osqp.OSQP()
    problem.setup(
        P=sparse.csc_matrix(np.triu(block * scale)),
        q=-g[cand] * scale,
        A=sparse.identity(cand.size, format="csc"),
        l=np.zeros(cand.size),
        u=np.full(cand.size, np.inf),
        eps_abs=1e-10,
        eps_rel=1e-10,
        max_iter=100_000,
        verbose=False,
        **{"polishing" if modern else "polish": True},
    )
    result = problem.solve(raise_error=False) if modern else problem.solve()
    rough = np.zeros(g.size)
    rough[cand] = result.x
    active = np.flatnonzero(rough > 1e-6 * rough.max())
    force = np.zeros(g.size)
    force[active] = np.linalg.solve(C[np.ix_(active, active)], g[active])
    return force


@pytest.mark.parametrize("case", LCP_CASES, ids=LCP_IDS)
def test_discrete_lcp_agrees_with_independent_solvers(case: tuple) -> None:
    a, h, K, surface = case
    n = 512
    op = BandOperator(K)
    g = surface.gap(a, h, grid(n))
    C = dense_compliance(n, K)
    reference = _osqp_forces(g, C)
    # the reference is a solution: KKT with the dense compliance
    w = C @ reference - g
    finite = np.isfinite(g)
    assert np.all(reference >= 0.0)
    assert np.all(w[finite] >= -1e-12 * np.max(g))
    scale = reference.max()
    for name, result in {
        "coarse to fine": solve_lcp(g, op),
        "nnls": solve_lcp_nnls(g, op),
    }.items():
        np.testing.assert_allclose(result.force, reference, rtol=0, atol=1e-9 * scale, err_msg=name)
        # the dense inverse rounds at about 1e-10 relative (condition number ~1e6)
        np.testing.assert_allclose(
            result.gap[finite], w[finite], rtol=0, atol=1e-9 * np.max(g), err_msg=name
        )
        np.testing.assert_allclose(
            result.deflection, C @ reference, rtol=0, atol=1e-9 * np.max(g), err_msg=name
        )
    sol = solve(*case, method="discrete", nodes=n)  # coarse to fine: NNLS on 256, then 512
    np.testing.assert_allclose(sol.zeta, C @ reference, rtol=0, atol=1e-11 * np.max(g))
    vertical = float(np.sum(reference * np.cos(grid(n))))
    assert sol.load_parameter == pytest.approx(vertical, rel=1e-9)


@pytest.mark.parametrize("nodes", [512, 4096])
@pytest.mark.parametrize("case", LCP_CASES, ids=LCP_IDS)
def test_lcp_settles_from_a_poor_start(case: tuple, nodes: int) -> None:
    # started from every node the undeformed band comes within max(g) of (several times the
    # true contact set), the solver must still reach the solution of the coarse-to-fine path:
    # the LCP (strictly monotone: C is positive definite) has exactly one
    a, h, K, surface = case
    op = BandOperator(K)
    g = surface.gap(a, h, grid(nodes))
    finite = np.isfinite(g)
    start = np.flatnonzero(finite & (g > -np.max(g)))
    reference = solve_lcp(g, op)
    assert start.size > 2 * np.count_nonzero(reference.force)  # the start is poor
    result = solve_lcp(g, op, active=start)
    _assert_complementary(result, g, "poor start")
    scale = reference.force.max()
    np.testing.assert_allclose(result.force, reference.force, rtol=0, atol=1e-9 * scale)
    np.testing.assert_allclose(
        result.deflection, reference.deflection, rtol=0, atol=1e-12 * np.max(g)
    )


# --------------------------------------------------------------------------------------------
# Symmetry
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("case", PATCH_CASES[:1] + PATCH_CASES[3:4], ids=["flat", "drum"])
def test_symmetric_surfaces_give_symmetric_solutions(case: tuple) -> None:
    exact = solve(*case)
    n = exact.theta.size
    # the output grid is theta_j = -pi + 2 pi j/n: the mirror of j is n - j (mod n)
    mirrored = np.exp(1j * exact.theta[(n - np.arange(n)) % n])
    np.testing.assert_allclose(mirrored, np.exp(-1j * exact.theta), atol=1e-14)
    np.testing.assert_allclose(exact.zeta[(n - np.arange(n)) % n], exact.zeta, atol=1e-15)
    assert exact.zones[0][0] == -exact.zones[0][1]
    assert exact.line_loads[0].magnitude == exact.line_loads[1].magnitude
    assert exact.line_loads[0].theta == -exact.line_loads[1].theta
    np.testing.assert_allclose(exact.pressure, exact.pressure[::-1], rtol=1e-12)
    x0, x1 = exact.zones_road[0]
    assert x0 == pytest.approx(-x1, rel=1e-12)

    d = solve(*case, method="discrete", nodes=4096)
    mirror = mirror_index(4096)
    scale = np.max(np.abs(d.zeta))
    # the O(N) face solve orders its unknowns from a cut inside the contact run, not about
    # theta = 0, so the mirror image holds to its rounding only: about 1e-12 of the band (the
    # new solver's stated agreement with the old dense one), and two such errors meet here
    # (observed 1.1e-12 of the band at 4096 nodes; the old dense solve was tested at 1e-12)
    np.testing.assert_allclose(d.zeta[mirror], d.zeta, rtol=0, atol=5e-12 * scale)
    assert d.zones[0][0] == pytest.approx(-d.zones[0][1], rel=1e-8)
    assert d.line_loads[0].magnitude == pytest.approx(d.line_loads[1].magnitude, rel=1e-5)
    assert d.line_loads[0].theta == pytest.approx(-d.line_loads[1].theta, rel=1e-8)
    assert abs(d.horizontal_load_parameter) < 1e-8 * d.load_parameter


@pytest.mark.parametrize(
    "cleat",
    [Cleat(0.01, 0.02, 0.06), Cleat(0.01, 0.04, 0.05, "round"), Cleat(0.004, 0.1, 0.08)],
    ids=repr,
)
def test_mirrored_cleat_gives_mirrored_solution(cleat: Cleat) -> None:
    a, h, K, n = 0.35, 0.02, 336.0, 4096
    ahead = solve(a, h, K, cleat, nodes=n)
    behind = solve(a, h, K, Cleat(cleat.height, cleat.width, -cleat.position, cleat.shape), nodes=n)
    assert ahead.method == behind.method == "discrete"  # "exact" falls back for a cleat
    scale = np.max(np.abs(ahead.zeta))
    np.testing.assert_allclose(behind.zeta[mirror_index(n)], ahead.zeta, rtol=0, atol=1e-9 * scale)
    assert behind.load_parameter == pytest.approx(ahead.load_parameter, rel=1e-9)
    assert behind.horizontal_load_parameter == pytest.approx(
        -ahead.horizontal_load_parameter, rel=1e-7
    )
    assert ahead.horizontal_load_parameter < 0.0 < behind.horizontal_load_parameter
    assert len(ahead.zones) == len(behind.zones)
    for (s0, e0), (s1, e1) in zip(ahead.zones, reversed(behind.zones), strict=True):
        assert s0 == pytest.approx(-e1, abs=1e-9)
        assert e0 == pytest.approx(-s1, abs=1e-9)
    for p, q in zip(ahead.line_loads, reversed(behind.line_loads), strict=True):
        assert p.theta == pytest.approx(-q.theta, abs=1e-9)
        assert p.magnitude == pytest.approx(q.magnitude, rel=1e-7)


# --------------------------------------------------------------------------------------------
# Drums: large radius -> flat road, small radius -> shorter patch
# --------------------------------------------------------------------------------------------


def test_large_drum_gives_flat_road_answer() -> None:
    a, h, K = 0.35, 0.03, 336.0
    flat = solve(a, h, K)
    big = solve(a, h, K, Drum(1e6))
    assert big.regime == "patch"
    assert big.half_angle == pytest.approx(flat.half_angle, rel=1e-5)
    assert big.load_parameter == pytest.approx(flat.load_parameter, rel=1e-6)
    assert big.edge_line_load == pytest.approx(flat.edge_line_load, rel=1e-6)
    assert big.patch_length == pytest.approx(flat.patch_length, rel=1e-5)
    # the departure from the flat road is proportional to 1/R
    dev = [solve(a, h, K, Drum(R)).half_angle / flat.half_angle - 1.0 for R in (100.0, 1e4)]
    assert dev[0] / dev[1] == pytest.approx(100.0, rel=0.01)
    d_big = solve(a, h, K, Drum(1e4), method="discrete", nodes=4096)
    d_flat = solve(a, h, K, method="discrete", nodes=4096)
    assert d_big.load_parameter == pytest.approx(d_flat.load_parameter, rel=1e-4)


def test_huge_drum_gives_flat_road_answer() -> None:
    a, h, K = 0.35, 0.03, 336.0
    flat = solve(a, h, K)
    big = solve_contact(a, h, K, Drum(1e8))
    assert big.load_parameter == pytest.approx(flat.load_parameter, rel=1e-6)


@pytest.mark.parametrize("h", [0.03, 0.05])
def test_smaller_drum_gives_shorter_patch(h: float) -> None:
    a, K = 0.35, 336.0
    radii = [0.5, 0.8, 1.0, 2.0, 5.0, 50.0]
    sols = [solve(a, h, K, Drum(R)) for R in radii]
    flat = solve(a, h, K)
    lengths = [s.patch_length for s in sols] + [flat.patch_length]
    halves = [s.half_angle for s in sols] + [flat.half_angle]
    assert np.all(np.diff(lengths) > 0.0)
    assert np.all(np.diff(halves) > 0.0)
    loads = [s.load_parameter for s in sols] + [flat.load_parameter]
    assert np.all(np.diff(loads) > 0.0)  # the drum falls away faster: less load at equal H
    # a small enough drum is touched at a point only
    assert solve(a, 0.03, K, Drum(0.3)).regime == "point"


# --------------------------------------------------------------------------------------------
# K -> infinity: the band follows the surface, the patch tends to the geometric intersection
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("surface", [FlatRoad(), Drum(1.0)], ids=["flat", "drum"])
def test_rigid_foundation_limit(surface: Surface) -> None:
    """Large K: a boundary layer of width ``K^(-1/4)`` at the intersection.

    Near ``theta0`` the gap is linear, ``g = m (theta0 - theta)``, and ``L ~ d^4 + K``; the free
    band ``e^(-b x)(A cos bx + B sin bx)``, ``b = K^(1/4)/sqrt 2``, matched to ``g, g'`` with
    ``zeta'' = 0`` at the edge gives ``B = 0`` and an edge ``sqrt(2) K^(-1/4)`` inside
    ``theta0``, and the edge load ``P = zeta'''(edge+) = m sqrt(K)``.  The load tends to
    ``K int g+ cos`` (load balance with ``zeta -> g+``).
    """
    a, h = 0.35, 0.02
    theta0 = float(surface.intersection_half_angle(a, h))  # type: ignore[arg-type]
    slope = -float(surface.jet(a, h, np.array([theta0]), 1)[1, 0])
    volume, _ = integrate.quad(
        lambda t: float(surface.gap(a, h, t)) * math.cos(t), -theta0, theta0, epsrel=1e-13
    )
    offsets, previous = [], math.inf
    for K in (1e4, 1e6, 1e8, 1e10):
        sol = solve(a, h, K, surface)
        assert sol.regime == "patch"
        scaled = (theta0 - sol.half_angle) * K**0.25
        error = abs(scaled / math.sqrt(2.0) - 1.0)
        assert error < previous
        previous = error
        offsets.append(scaled)
        gap = surface.gap(a, h, sol.theta)
        follow = np.max(np.abs(sol.zeta - np.maximum(np.where(np.isfinite(gap), gap, 0.0), 0.0)))
        assert follow < 0.5 * slope * K**-0.25  # the band follows g+ to within the layer
        assert sol.edge_line_load / (slope * math.sqrt(K)) == pytest.approx(1.0, abs=3 * K**-0.25)
        assert sol.load_parameter / (K * volume) == pytest.approx(1.0, abs=3 * K**-0.25)
    assert offsets[-1] == pytest.approx(math.sqrt(2.0), rel=1e-4)
    sol = solve(a, h, 1e12, surface)
    assert sol.half_angle == pytest.approx(theta0, abs=2e-3)
    inside = np.abs(sol.theta) < sol.half_angle
    np.testing.assert_allclose(sol.zeta[inside], surface.gap(a, h, sol.theta[inside]), atol=1e-15)


# --------------------------------------------------------------------------------------------
# Cleats: several zones, horizontal force
# --------------------------------------------------------------------------------------------


def test_low_wide_cleat_under_the_tire_gives_two_zones() -> None:
    a, h, K, n = 0.35, 0.03, 336.0, 4096
    cleat = Cleat(height=0.005, width=0.05, position=0.0)
    sol = solve(a, h, K, cleat, nodes=n)
    assert sol.regime == "multiple"
    assert len(sol.zones) == 2
    # the band rides on the two top corners of the bar
    corner = math.atan(0.5 * cleat.width / (a - h - cleat.height))
    step = 2.0 * np.pi / n
    (s0, e0), (s1, e1) = sol.zones
    assert e0 - s0 <= 2 * step and e1 - s1 <= 2 * step
    assert s0 == pytest.approx(-corner, abs=1.01 * step)
    assert e1 == pytest.approx(corner, abs=1.01 * step)
    _, heights = surface_point(cleat, a, h, np.array([s0, e1]))
    np.testing.assert_allclose(heights, cleat.height, atol=1e-12)
    assert sol.line_loads[0].magnitude == pytest.approx(sol.line_loads[1].magnitude, rel=1e-6)
    assert abs(sol.horizontal_load_parameter) < 1e-8 * sol.load_parameter
    with pytest.raises(ParameterError):
        _ = sol.half_angle
    with pytest.raises(ParameterError):
        _ = sol.edge_line_load


def test_wider_cleat_gives_three_zones() -> None:
    a, h, K = 0.35, 0.03, 336.0
    sol = solve(a, h, K, Cleat(height=0.01, width=0.1, position=0.0), nodes=4096)
    assert sol.regime == "multiple"
    assert len(sol.zones) == 3
    (s0, _), (s1, e1), (_, e2) = sol.zones
    assert s1 == pytest.approx(-e1, rel=1e-8) and e1 > 0.0  # a patch on top in the middle
    assert s0 == pytest.approx(-e2, rel=1e-8)


@pytest.mark.parametrize("shape", ["rect", "round"])
def test_cleat_ahead_and_road_behind(shape: str) -> None:
    a, h, K = 0.35, 0.03, 336.0
    cleat = Cleat(height=0.01, width=0.02, position=0.08, shape=shape)
    sol = solve(a, h, K, cleat, nodes=4096)
    assert sol.regime == "multiple"
    assert len(sol.zones) >= 2
    xs = [x for zone in sol.zones_road for x in zone]
    _, heights = surface_point(cleat, a, h, np.array([z for zone in sol.zones for z in zone]))
    on_road = [x for x, y in zip(xs, heights, strict=True) if abs(y) < 1e-12]
    on_cleat = [x for x, y in zip(xs, heights, strict=True) if y > 1e-4]
    assert on_road and min(on_road) < 0.0  # the road behind the axle carries load
    assert on_cleat and all(abs(x - cleat.position) <= 0.5 * cleat.width + 1e-9 for x in on_cleat)
    # a cleat ahead of the axle pushes the tire backwards
    assert sol.horizontal_load_parameter < 0.0
    lines = -sum(p.magnitude * math.sin(p.theta) for p in sol.line_loads)
    assert lines < 0.0  # the load on the cleat (sin > 0) outweighs the road's behind


def test_cleat_pushes_tire_back_harder_further_ahead() -> None:
    # the horizontal component of the load on the cleat grows with its angle
    a, h, K = 0.35, 0.005, 336.0
    forces = [
        solve(a, h, K, Cleat(0.01, 0.02, x), nodes=2048).horizontal_load_parameter
        for x in (0.0, 0.02, 0.05)
    ]
    assert forces[0] == pytest.approx(0.0, abs=1e-10)
    assert forces[0] > forces[1] > forces[2]


# --------------------------------------------------------------------------------------------
# The report's criterion, Eq. (16)
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("K", [200.0, 336.0, 500.0])
@pytest.mark.parametrize("ratio", [0.07, 0.1, 0.15])
def test_exact_patch_much_shorter_than_eq16(K: float, ratio: float) -> None:
    a = 0.35
    exact = solve(a, ratio * a, K)
    end = report_patch_end(ratio, K)
    assert end.has_patch
    assert exact.half_angle < 0.6 * float(end.half_angle)
    assert exact.patch_length < 0.6 * float(end.patch_length(a))


@pytest.mark.parametrize(("K", "ratio"), [(200.0, 0.05), (336.0, 0.03), (336.0, 0.05)])
def test_point_contact_where_eq16_predicts_a_patch(K: float, ratio: float) -> None:
    assert report_patch_end(ratio, K).has_patch
    assert solve(0.35, ratio * 0.35, K).regime == "point"


def _eq16_residual(theta: float, theta0: float, K: float) -> float:
    s2, c = math.sin(theta) ** 2, math.cos(theta)
    bracket = 1 + K + 2 * (1 + s2) / c**2 + (5 + 18 * s2 + s2 * s2) / c**4
    return math.cos(theta0) / c * bracket - (1 + K)


@pytest.mark.parametrize("K", [100.0, 336.0, 1000.0])
@pytest.mark.parametrize("ratio", [0.03, 0.0714, 0.15])
def test_report_method_reproduces_eq16(K: float, ratio: float) -> None:
    a = 0.35
    sol = solve(a, ratio * a, K, method="report", nodes=1024)
    end = report_patch_end(ratio, K)
    assert sol.method == "report"
    if not end.has_patch:
        # below the threshold of Eq. (16) the band touches the road at one point: the ring
        # under the line load g(0)/G(0) (G by its Fourier series)
        assert sol.regime == "point" and sol.zones == [(0.0, 0.0)]
        assert len(sol.line_loads) == 1 and sol.line_loads[0].theta == 0.0
        load = ratio / float(green_series(0.0, K)[0])
        assert sol.point_load == pytest.approx(load, rel=1e-10)
        assert sol.load_parameter == pytest.approx(load, rel=1e-10)
        assert sol.pressure.size == 0
        return
    assert sol.line_loads == []
    assert sol.regime == "patch"
    assert sol.half_angle == pytest.approx(float(end.half_angle), abs=1e-12)
    assert sol.patch_length == pytest.approx(float(end.patch_length(a)), rel=1e-12)
    assert abs(_eq16_residual(sol.half_angle, float(end.theta0), K)) < 1e-9 * K
    assert sol.pressure[0] == pytest.approx(0.0, abs=1e-8 * K)
    assert np.all(sol.pressure[1:-1] > 0.0)
    theta0 = float(end.theta0)
    load, _ = integrate.quad(
        lambda t: float(interior_pressure(theta0, K, t)) * math.cos(t),
        -sol.half_angle,
        sol.half_angle,
        epsrel=1e-13,
    )
    assert sol.load_parameter == pytest.approx(load, rel=1e-10)


def test_report_method_on_a_drum_conforms_where_pressure_is_positive() -> None:
    a, h, K = 0.35, 0.05, 336.0
    drum = Drum(0.8)
    sol = solve(a, h, K, drum, method="report", nodes=1024)
    beta = sol.half_angle
    assert 0.0 < beta < drum.intersection_half_angle(a, h)
    assert float(holding_pressure(a, h, K, drum, beta)) == pytest.approx(0.0, abs=1e-8)
    assert float(holding_pressure(a, h, K, drum, 0.99 * beta)) > 0.0
    assert float(holding_pressure(a, h, K, drum, 1.01 * beta)) < 0.0
    # the exact drum patch is shorter, as on the road
    assert solve(a, h, K, drum).half_angle < 0.6 * beta


# --------------------------------------------------------------------------------------------
# Other surfaces and regimes
# --------------------------------------------------------------------------------------------


def test_no_contact_without_deflection() -> None:
    for method in ("exact", "discrete", "report"):
        sol = solve_contact(0.35, 0.0, 336.0, FlatRoad(), method=method, nodes=256)
        assert sol.regime == "none"
        assert sol.zones == [] and sol.line_loads == []
        assert sol.load_parameter == 0.0
        assert np.all(sol.zeta == 0.0)
        assert sol.half_angle == 0.0


def test_profile_of_flat_road_solves_like_flat_road() -> None:
    x = np.linspace(-0.4, 0.4, 41)
    profile = Profile(x, np.zeros_like(x))
    a, h, K, n = 0.35, 0.03, 336.0, 2048
    p = solve_contact(a, h, K, profile, nodes=n)
    f = solve(a, h, K, method="discrete", nodes=n)
    assert p.method == "discrete"
    np.testing.assert_allclose(p.zeta, f.zeta, rtol=0, atol=1e-12)
    assert p.load_parameter == pytest.approx(f.load_parameter, rel=1e-10)
    np.testing.assert_allclose(p.zones, f.zones, rtol=0, atol=1e-10)


@pytest.mark.parametrize("nodes", [256, 512, 1024])
def test_discrete_regime_agrees_with_zones_and_line_loads(nodes: int) -> None:
    # across the point-to-patch transition every "patch" has a width and two edge loads and
    # every "point" one load at a zero-width zone (short runs of nodes are points)
    seen = set()
    for h in np.linspace(0.01, 0.04, 16):
        sol = solve(0.35, float(h), 336.0, method="discrete", nodes=nodes)
        seen.add(sol.regime)
        start, end = sol.zones[0]
        if sol.regime == "patch":
            assert end > start
            assert len(sol.line_loads) == 2
            assert sol.half_angle == pytest.approx(0.5 * (end - start))
            assert sol.edge_line_load > 0.0
        else:
            assert sol.regime == "point"
            assert start == end
            assert len(sol.line_loads) == 1
            assert sol.half_angle == 0.0
    assert seen == {"point", "patch"}


def test_geometric_intersection_of_the_undeformed_band() -> None:
    # Fig. 3: the road chord cut by the undeformed circle, 2 sqrt(H (2a - H)), at theta0 (Eq. 14)
    a, h = 0.35, 0.03
    chord = 2.0 * math.sqrt(h * (2.0 * a - h))
    theta0 = math.acos(1.0 - h / a)
    assert intersection_length(FlatRoad(), a, h) == pytest.approx(chord, rel=1e-12)
    assert intersection_half_angle(FlatRoad(), a, h) == pytest.approx(theta0, rel=1e-12)
    # a flat profile has no closed form: root-finding and the scan of g > 0 find the same
    x = np.linspace(-0.4, 0.4, 81)
    profile = Profile(x, 0.0 * x)
    assert intersection_half_angle(profile, a, h) == pytest.approx(theta0, rel=1e-12)
    assert intersection_length(profile, a, h) == pytest.approx(chord, rel=1e-10)
    # a bar wholly inside the circle: rays along its walls keep their x, so the road length
    # inside is still the chord
    assert intersection_length(Cleat(0.005, 0.05, 0.0), a, h) == pytest.approx(chord, rel=1e-10)
    # a drum: where the two circles cross, x^2 + y^2 = a^2 and x^2 + (y + d)^2 = R^2
    R = 0.8
    d = a - h + R
    y = (R * R - a * a - d * d) / (2.0 * d)
    half = math.sqrt(a * a - y * y)
    assert intersection_length(Drum(R), a, h) == pytest.approx(2.0 * half, rel=1e-12)
    assert intersection_half_angle(Drum(R), a, h) == pytest.approx(math.asin(half / a), rel=1e-12)
    # no deflection: the band only touches
    assert intersection_length(FlatRoad(), a, 0.0) == 0.0


# --------------------------------------------------------------------------------------------
# Invalid input
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("surface", "name"),
    [
        (Cleat(0.01, 0.71, 0.0), "cleat_width"),
        (Cleat(0.01, 0.2, 0.3), "cleat_width"),
        (Cleat(0.33, 0.02, 0.0), "cleat_height"),
        (Profile([-0.1, 0.5], [0.0, 0.0]), "profile x range"),
        (Profile([-0.5, 0.5], [0.4, 0.4]), "profile elevation"),
    ],
    ids=["cleat-wide", "cleat-reach", "cleat-high", "profile-short", "profile-high"],
)
@pytest.mark.parametrize("method", ["exact", "discrete", "report"])
def test_solve_contact_rejects_surfaces_that_do_not_fit(
    surface: Surface, name: str, method: str
) -> None:
    with pytest.raises(ParameterError, match=name) as info:
        solve_contact(0.35, 0.03, 336.0, surface, method=method, nodes=256)  # type: ignore[arg-type]
    assert info.value.name == name


@pytest.mark.parametrize(
    ("make", "name", "where"),
    [
        (lambda: Drum(0.0), "drum_radius", ""),
        (lambda: Drum(-2.0), "drum_radius", ""),
        (lambda: Profile([0.0, 0.0, 1.0], [0.0, 0.0, 0.0]), "profile x", "point 2"),
        (lambda: Profile([0.0, float("nan"), 1.0], [0.0, 0.0, 0.0]), "profile x", "element 1"),
    ],
    ids=["drum-zero", "drum-negative", "profile-repeated-x", "profile-nan-x"],
)
def test_invalid_surface_parameters_are_rejected_at_construction(
    make, name: str, where: str
) -> None:
    with pytest.raises(ParameterError) as info:
        make()
    # the bare parameter name, the position in it apart (the message shows both)
    assert info.value.name == name
    assert info.value.where == where
    label = f"{name} ({where})" if where else name
    assert str(info.value).startswith(f"{label} = ")


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        (dict(nodes=4097), "nodes"),
        (dict(nodes=32), "nodes"),
        (dict(nodes=62), "nodes"),
        (dict(nodes=4096.0), "nodes"),
        (dict(nodes=-64), "nodes"),
        (dict(method="fem"), "method"),
        (dict(method="Exact"), "method"),
        (dict(K=0.0), "K"),
        (dict(K=-1.0), "K"),
        (dict(K=float("nan")), "K"),
        (dict(deflection=-0.01), "deflection"),
        (dict(deflection=0.35), "deflection"),
        (dict(radius=0.0), "radius"),
        (dict(surface="flat"), "surface"),
    ],
)
def test_solve_contact_rejects_bad_arguments(kwargs: dict, name: str) -> None:
    args = dict(radius=0.35, deflection=0.03, K=336.0, surface=FlatRoad())
    args.update(kwargs)
    with pytest.raises(ParameterError) as info:
        solve_contact(**args)  # type: ignore[arg-type]
    assert info.value.name == name


def test_smallest_even_grid_is_accepted() -> None:
    # a soft foundation: 64 nodes resolve its boundary layer (contact.limits.nodes_for)
    sol = solve_contact(0.35, 0.05, 1.0, method="discrete", nodes=64)
    assert sol.nodes == 64 and sol.theta.size == 64
    assert sol.load_parameter > 0.0


# --------------------------------------------------------------------------------------------
# The report criterion on piecewise surfaces
# --------------------------------------------------------------------------------------------


def test_report_criterion_on_flat_profile_is_eq16() -> None:
    a, h, K = 0.3665, 0.0254, 336.0
    x = np.linspace(-0.4, 0.4, 81)  # collinear segments: one smooth stretch
    on_profile = solve_contact(a, h, K, Profile(x, 0.0 * x), method="report", nodes=4096)
    end = report_patch_end(h / a, K)
    assert on_profile.regime == "patch"
    step = 2 * np.pi / 4096
    assert on_profile.zones[0][1] == pytest.approx(end.half_angle, abs=step)
    flat = solve_contact(a, h, K, FlatRoad(), method="report")
    assert on_profile.load_parameter == pytest.approx(flat.load_parameter, rel=1e-4)


def test_report_criterion_skips_cleat_walls() -> None:
    # across a wall L[g] is a line load, not a pressure: the criterion must not blow up there
    a, h, K = 0.3665, 0.0254, 336.0
    cleat = Cleat(0.005, 0.05, 0.0)
    report = solve_contact(a, h, K, cleat, method="report")
    exact = solve_contact(a, h, K, cleat)
    assert report.regime == "multiple"
    assert 0.0 < report.load_parameter < exact.load_parameter
    assert np.all(np.isfinite(report.pressure)) and report.pressure.max() < 10 * K


def test_fine_grid_keeps_one_patch() -> None:
    # on the finest grid this case accepts (32768 nodes, see the next test) the zone-finding
    # must still see one patch closed by two edge line loads, at the exact patch end
    a, h, K = 14.43 * 0.0254, 0.0254, 336.0
    exact = solve_contact(a, h, K)
    fine = solve_contact(a, h, K, FlatRoad(), method="discrete", nodes=32768)
    assert fine.regime == "patch" and len(fine.zones) == 1 and len(fine.line_loads) == 2
    assert fine.half_angle == pytest.approx(exact.half_angle, rel=1e-4)
    assert fine.edge_line_load == pytest.approx(exact.edge_line_load, rel=2e-3)


@pytest.mark.parametrize("nodes", [1000000000, 131072, 2 * 257, 96 * 3 + 1])
def test_nodes_out_of_range(nodes: int) -> None:
    with pytest.raises(ParameterError, match="nodes"):
        solve_contact(0.35, 0.02, 336.0, FlatRoad(), method="discrete", nodes=nodes)


@pytest.mark.parametrize(
    ("radius", "ratio", "K", "surface"),
    [(0.3665, 0.33, 30.0, FlatRoad()), (0.3665, 0.08, 336.0, Drum(0.854))],
)
def test_grid_too_fine_for_the_rounding_of_the_gap_is_refused(
    radius: float, ratio: float, K: float, surface: Surface
) -> None:
    # inside a patch the pressure is the fourth difference of the gap, whose rounding grows
    # like N^4 (16 times per doubling): on 32768 nodes it moves the distributed pressure by
    # several per cent, on 65536 by more than its own size; the solver refuses both and names
    # the finest grid whose pressure still agrees with the one on half as many nodes, where
    # load and peak agree with the semi-analytic solution (discretisation error ~ N^-2)
    exact = solve_contact(radius, ratio * radius, K, surface)
    for nodes in (32768, 65536):
        with pytest.raises(ContactSolverError, match="use 16384 nodes or fewer"):
            solve_contact(radius, ratio * radius, K, surface, method="discrete", nodes=nodes)
    safe = solve_contact(radius, ratio * radius, K, surface, method="discrete", nodes=16384)
    assert safe.diagnostics["pressure_difference_to_coarser"] <= 0.01
    assert safe.load_parameter == pytest.approx(exact.load_parameter, rel=1e-6)
    assert safe.peak_pressure == pytest.approx(exact.peak_pressure, rel=1e-2)
