"""Exact unilateral contact of the band, Eq. (12) on the whole circle.

    L[zeta] = zeta'''' + 2 zeta'' + (1 + K) zeta = q,   zeta >= g,   q >= 0,   q (zeta - g) = 0,

``F = int q cos(theta)`` (line loads included).  The checks are independent of the solvers where
they can be: the ring's Green's function superposed over the returned loads, the load balance
``F = K int zeta cos`` (the bending part of ``L`` annihilates ``cos``), a dense
finite-difference compliance with OSQP, the geometric and ``K -> infinity`` limits, and the
report's Eq. (16).

Observed convergence of the discretised solution to the semi-analytic one (flat road and drum,
log-log fit of the relative error over N = 512..8192, see ``CONVERGENCE`` below):

* half-angle of the patch: second order, slopes 1.9-2.2;
* edge line load: about second order, slopes 1.65-2.7 (it is recovered from the balance of the
  zone: nodal forces against the distributed pressure fitted on the interior nodes; the earlier
  recovery from the two end nodes alone was first order, slopes 0.93-1.2);
* load ``F``: slopes 1.5-2.9 (errors already 1e-5..1e-7 at N = 512 and erratic in sign, as the
  edge moves within a grid cell); the fit is noisy, so only a slope >= 1 is guaranteed.
"""

from __future__ import annotations

import itertools
import math
from functools import cache

import numpy as np
import pytest
from scipy import integrate
from scipy.linalg import circulant

from tireshell._validation import ParameterError
from tireshell.contact import ContactSolution, grid, solve_contact
from tireshell.contact_discrete import solve_lcp, solve_lcp_nnls, solve_nested
from tireshell.patch import interior_pressure, report_patch_end
from tireshell.ring import fd_symbol, free_arc_basis, green_function
from tireshell.surfaces import Cleat, Drum, FlatRoad, Profile, Surface, surface_point


@cache
def solve(
    surface: Surface, a: float, h: float, K: float, method: str = "exact", nodes: int | None = None
) -> ContactSolution:
    return solve_contact(surface, a, h, K, method=method, nodes=nodes)  # type: ignore[arg-type]


def holding_pressure(surface: Surface, theta: np.ndarray, a: float, h: float, K: float):
    """``L[g]`` from the surface's derivatives (the pressure holding the band on it)."""
    jet = surface.jet(np.asarray(theta, dtype=float), a, h, 4)
    return jet[4] + 2.0 * jet[2] + (1.0 + K) * jet[0]


def mirror_index(n: int) -> np.ndarray:
    """Index of ``-theta_j`` for the grid ``theta_j = 2 pi j/n`` (mod 2 pi)."""
    return (-np.arange(n)) % n


def dense_compliance(nodes: int, K: float) -> np.ndarray:
    """``zeta = C f``: inverse of the dense periodic difference matrix of ``L``, over ``h``."""
    h = 2.0 * np.pi / nodes
    col = np.zeros(nodes)
    col[0] = 6.0 / h**4 - 4.0 / h**2 + 1.0 + K
    col[1] = col[-1] = -4.0 / h**4 + 2.0 / h**2
    col[2] = col[-2] = 1.0 / h**4
    return np.linalg.inv(circulant(col)) / h


PATCH_CASES = [
    (FlatRoad(), 0.3665, 0.0254, 336.0),  # the report's tire: a = 14.43 in, H = 1 in
    (FlatRoad(), 0.35, 0.05, 1000.0),
    (FlatRoad(), 0.35, 0.04, 336.0),
    (Drum(0.8), 0.35, 0.05, 336.0),
    (Drum(1.0), 0.35, 0.03, 336.0),
]
PATCH_IDS = ["report-tire", "flat-K1000", "flat-K336", "drum-0.8", "drum-1.0"]


# --------------------------------------------------------------------------------------------
# Semi-analytic against discretised: convergence and agreement
# --------------------------------------------------------------------------------------------

NODES = [512, 1024, 2048, 4096, 8192]

# (case, observed slopes of the relative error in F, half-angle, edge line load)
CONVERGENCE = [
    ((FlatRoad(), 0.3665, 0.0254, 336.0), (1.55, 2.19, 2.68)),
    ((FlatRoad(), 0.35, 0.05, 1000.0), (1.51, 2.22, 2.41)),
    ((FlatRoad(), 0.35, 0.04, 336.0), (2.65, 1.93, 1.82)),
    ((FlatRoad(), 0.35, 0.03, 3000.0), (1.73, 1.97, 2.05)),
    ((Drum(1.0), 0.35, 0.03, 336.0), (2.12, 1.91, 1.65)),
    ((Drum(0.8), 0.35, 0.05, 336.0), (2.06, 2.10, 2.11)),
    ((Drum(2.0), 0.35, 0.04, 500.0), (1.23, 2.26, 2.58)),
]


def _slope(errors: list[float]) -> float:
    return float(-np.polyfit(np.log(NODES), np.log(np.abs(errors)), 1)[0])


@pytest.mark.parametrize(("case", "observed"), CONVERGENCE, ids=lambda v: repr(v)[:40])
def test_discrete_converges_to_semianalytic(case: tuple, observed: tuple) -> None:
    exact = solve(*case)
    assert exact.regime == "patch"
    errors: dict[str, list[float]] = {"F": [], "beta": [], "P": []}
    for n in NODES:
        d = solve(*case, method="discrete", nodes=n)
        assert d.regime == "patch"
        errors["F"].append(d.load_parameter / exact.load_parameter - 1.0)
        errors["beta"].append(d.half_angle / exact.half_angle - 1.0)
        errors["P"].append(d.edge_line_load / exact.edge_line_load - 1.0)
    rates = [_slope(errors[k]) for k in ("F", "beta", "P")]
    margins = (0.5, 0.3, 0.3)
    for rate, seen, margin in zip(rates, observed, margins, strict=True):
        assert rate >= seen - margin
    assert rates[0] >= 1.0 and rates[1] >= 1.7 and rates[2] >= 1.3
    # error levels at the finest grid
    assert abs(errors["F"][-1]) < 2e-6
    assert abs(errors["beta"][-1]) < 2e-5
    assert abs(errors["P"][-1]) < 1e-5


AGREEMENT_CASES = [
    (FlatRoad(), 0.3665, 0.0254, 336.0),
    (FlatRoad(), 0.35, 0.0245, 336.0),
    (FlatRoad(), 0.35, 0.035, 336.0),
    (FlatRoad(), 0.35, 0.07, 336.0),
    (FlatRoad(), 0.35, 0.035, 100.0),
    (FlatRoad(), 0.35, 0.0525, 100.0),
    (FlatRoad(), 0.35, 0.03, 200.0),
    (Drum(0.8), 0.35, 0.05, 336.0),
    (Drum(1.0), 0.35, 0.03, 336.0),
]


@pytest.mark.parametrize("case", AGREEMENT_CASES, ids=lambda v: repr(v)[:40])
def test_discrete_pressure_and_line_loads_at_4096_nodes(case: tuple) -> None:
    surface, a, h, K = case
    exact = solve(*case)
    d = solve(*case, method="discrete", nodes=4096)
    assert exact.regime == d.regime == "patch"
    step = 2.0 * np.pi / 4096
    away = np.abs(d.pressure_theta) <= exact.half_angle - 3.0 * step
    assert away.sum() >= 10
    reference = holding_pressure(surface, d.pressure_theta[away], a, h, K)
    np.testing.assert_allclose(d.pressure[away], reference, rtol=0.02)
    # the exact pressure itself, from the report's derivatives (15) on the flat road
    if isinstance(surface, FlatRoad):
        theta0 = math.acos(1.0 - h / a)
        np.testing.assert_allclose(
            exact.pressure, interior_pressure(exact.pressure_theta, theta0, K), rtol=1e-10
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
    exact = solve(FlatRoad(), 0.35, ratio * 0.35, K)
    coarse = solve(FlatRoad(), 0.35, ratio * 0.35, K, method="discrete", nodes=4096)
    for load in coarse.line_loads:
        assert load.magnitude == pytest.approx(exact.edge_line_load, rel=1e-3)
    assert abs(coarse.edge_line_load / exact.edge_line_load - 1.0) < 0.01


# --------------------------------------------------------------------------------------------
# Load balance: integrating (12) against cos and sin
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("case", PATCH_CASES, ids=PATCH_IDS)
def test_load_balance_semianalytic(case: tuple) -> None:
    sol = solve(*case)
    K = case[3]
    step = 2.0 * np.pi / sol.theta.size
    # periodic trapezoidal rule; zeta''' jumps at the edges, so the error is O(h^4)
    vertical = K * step * np.sum(sol.zeta * np.cos(sol.theta))
    horizontal = K * step * np.sum(sol.zeta * np.sin(sol.theta))
    assert sol.load_parameter == pytest.approx(vertical, rel=1e-7)
    assert abs(horizontal) < 1e-10 * sol.load_parameter
    assert sol.horizontal_load_parameter == 0.0
    # F is the distributed load plus the two edge line loads
    beta, P = sol.half_angle, sol.edge_line_load
    surface, a, h, _ = case
    distributed, _ = integrate.quad(
        lambda t: float(holding_pressure(surface, np.array(t), a, h, K) * math.cos(t)),
        -beta,
        beta,
        epsabs=0,
        epsrel=1e-13,
    )
    assert sol.load_parameter == pytest.approx(distributed + 2.0 * P * math.cos(beta), rel=1e-11)


@pytest.mark.parametrize(
    "case",
    [
        (FlatRoad(), 0.35, 0.03, 336.0),
        (Drum(0.8), 0.35, 0.05, 336.0),
        (Cleat(0.01, 0.02, 0.06), 0.35, 0.02, 336.0),
        (Cleat(0.01, 0.04, -0.05, "round"), 0.35, 0.03, 336.0),
        (Cleat(0.005, 0.05, 0.0), 0.35, 0.03, 336.0),
    ],
    ids=["flat", "drum", "cleat-ahead", "round-cleat-behind", "wide-cleat"],
)
def test_load_balance_discrete(case: tuple) -> None:
    n = 4096
    sol = solve(*case, method="discrete", nodes=n)
    K = case[3]
    step = 2.0 * np.pi / n
    # the difference operator maps cos(theta) to ((sigma_1 - 1)^2 + K) cos(theta)
    symbol = fd_symbol(n, K)[1]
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
    cuts = sorted({-beta, beta, *([theta] if abs(theta) < beta else [])})

    def integrand(phi: np.ndarray) -> np.ndarray:
        return green_function(theta - phi, K) * holding_pressure(surface, phi, a, h, K)

    spread = sum(_quad(integrand, lo, hi) for lo, hi in itertools.pairwise(cuts))
    return spread + P * float(green_function(theta - beta, K) + green_function(theta + beta, K))


@pytest.mark.parametrize("case", PATCH_CASES, ids=PATCH_IDS)
def test_semianalytic_band_is_green_superposition_of_its_loads(case: tuple) -> None:
    surface, a, h, _ = case
    sol = solve(*case)
    beta = sol.half_angle
    # inside the patch the loads hold the band exactly on the surface
    inside = np.linspace(-beta, beta, 11)
    on = np.array([superposed_band(sol, surface, float(t)) for t in inside])
    np.testing.assert_allclose(on, surface.gap(inside, a, h), rtol=0, atol=1e-12)
    # outside it is the ring's response to those loads
    pick = np.flatnonzero(np.abs(sol.theta) > beta)[::37]
    off = np.array([superposed_band(sol, surface, float(t)) for t in sol.theta[pick]])
    np.testing.assert_allclose(off, sol.zeta[pick], rtol=0, atol=1e-12)


@pytest.mark.parametrize("case", PATCH_CASES, ids=PATCH_IDS)
def test_semianalytic_matching_conditions_via_free_arc(case: tuple) -> None:
    surface, a, h, K = case
    sol = solve(*case)
    beta, P = sol.half_angle, sol.edge_line_load
    # the band off the patch is a free arc symmetric about pi: fit its two constants
    free = np.abs(sol.theta) > beta
    x = np.mod(sol.theta[free] - beta, 2.0 * np.pi)
    length = 2.0 * (np.pi - beta)
    basis = np.column_stack(free_arc_basis(x, length, K, 0))
    c, *_ = np.linalg.lstsq(basis, sol.zeta[free], rcond=None)
    assert np.max(np.abs(basis @ c - sol.zeta[free])) < 1e-12 * np.max(np.abs(sol.zeta))
    edge = [float(np.dot(c, free_arc_basis(0.0, length, K, k))) for k in range(4)]
    g = surface.jet(np.array([beta]), a, h, 3)[:, 0]
    # zeta, zeta', zeta'' continuous at the edge (no concentrated moment) ...
    for k in range(3):
        assert edge[k] == pytest.approx(g[k], rel=1e-8, abs=1e-10 * max(abs(g[k]), 1.0))
    # ... and zeta''' jumps by the edge line load
    assert edge[3] - g[3] == pytest.approx(P, rel=1e-8)
    assert P > 0.0
    # q >= 0 inside, zeta >= g outside
    assert np.all(sol.pressure >= 0.0)
    gap = surface.gap(sol.theta, a, h)
    outside = free & np.isfinite(gap)
    assert np.all(sol.zeta[outside] >= gap[outside])
    np.testing.assert_allclose(sol.zeta[~free], gap[~free], rtol=0, atol=1e-15)


@pytest.mark.parametrize("case", PATCH_CASES, ids=PATCH_IDS)
def test_semianalytic_band_leaves_the_surface_cubically(case: tuple) -> None:
    # zeta - g = P x^3/6 + O(x^4) just outside the edge: a jump in zeta, zeta' or zeta'' would
    # make the ratio below blow up as x -> 0 (finite differences on the returned band)
    surface, a, h, _ = case
    sol = solve(*case)
    beta, P = sol.half_angle, sol.edge_line_load
    step = 2.0 * np.pi / sol.theta.size
    gap = surface.gap(sol.theta, a, h)
    for side in (1.0, -1.0):
        x = side * sol.theta - beta
        near = (x > 0.2 * step) & (x < 6.0 * step)
        ratio = (sol.zeta - gap)[near] / (P * x[near] ** 3 / 6.0)
        assert np.all(np.abs(ratio - 1.0) < 0.05)
        intercept = np.polyfit(x[near], ratio, 1)[1]
        assert intercept == pytest.approx(1.0, abs=2e-3)


def test_semianalytic_pressure_positive_and_band_off_surface_on_fine_grid() -> None:
    surface, a, h, K = FlatRoad(), 0.35, 0.07, 336.0
    sol = solve(surface, a, h, K)
    t = np.linspace(sol.half_angle, np.pi, 4001)[1:]
    band = np.array([superposed_band(sol, surface, float(v)) for v in t[::40]])
    gap = surface.gap(t[::40], a, h)
    ok = np.isfinite(gap)
    assert np.all(band[ok] > gap[ok])
    inside = np.linspace(-sol.half_angle, sol.half_angle, 2001)
    assert np.all(holding_pressure(surface, inside, a, h, K) > 0.0)


# --------------------------------------------------------------------------------------------
# Complementarity of the discrete solution and independent solvers
# --------------------------------------------------------------------------------------------

LCP_CASES = [
    (FlatRoad(), 0.35, 0.03, 336.0),
    (Drum(0.8), 0.35, 0.05, 336.0),
    (Cleat(0.005, 0.05, 0.0), 0.35, 0.03, 336.0),
    (Cleat(0.01, 0.02, 0.06), 0.35, 0.02, 336.0),
    (Cleat(0.01, 0.1, 0.0), 0.35, 0.03, 336.0),
]
LCP_IDS = ["flat", "drum", "wide-cleat", "cleat-ahead", "three-zones"]


@pytest.mark.parametrize("case", LCP_CASES, ids=LCP_IDS)
def test_discrete_complementarity(case: tuple) -> None:
    surface, a, h, K = case
    force, w, g, _ = solve_nested(surface, a, h, K, 4096)
    finite = np.isfinite(g)
    reach = float(np.max(g))
    assert np.all(force >= 0.0)
    assert np.all(w[finite] >= -1e-13 * reach)
    assert np.max(np.abs(force * np.where(finite, w, 0.0))) < 1e-13 * reach * force.max()
    assert np.all(force[~finite] == 0.0)
    sol = solve(*case, method="discrete", nodes=4096)
    assert sol.diagnostics["min_gap"] >= -1e-13 * reach
    gap = surface.gap(sol.theta, a, h)
    assert np.all(sol.zeta[finite] - gap[finite] >= -1e-13 * reach)
    np.testing.assert_allclose(sol.zeta - g, w, rtol=0, atol=1e-14)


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
    surface, a, h, K = case
    n = 512
    g = surface.gap(grid(n), a, h)
    C = dense_compliance(n, K)
    reference = _osqp_forces(g, C)
    # the reference is a solution: KKT with the dense compliance
    w = C @ reference - g
    finite = np.isfinite(g)
    assert np.all(reference >= 0.0)
    assert np.all(w[finite] >= -1e-12 * np.max(g))
    scale = reference.max()
    for name, (force, gap, _) in {
        "active set": solve_lcp(g, K),
        "active set, bad start": solve_lcp(g, K, np.flatnonzero(finite & (g > -np.max(g)))),
        "nnls": solve_lcp_nnls(g, K),
    }.items():
        np.testing.assert_allclose(force, reference, rtol=0, atol=1e-9 * scale, err_msg=name)
        # the dense inverse rounds at about 1e-10 relative (condition number ~1e6)
        np.testing.assert_allclose(
            gap[finite], w[finite], rtol=0, atol=1e-9 * np.max(g), err_msg=name
        )
    sol = solve(*case, method="discrete", nodes=n)  # nested: NNLS on 256, pivoting on 512
    np.testing.assert_allclose(sol.zeta, C @ reference, rtol=0, atol=1e-11 * np.max(g))
    vertical = float(np.sum(reference * np.cos(grid(n))))
    assert sol.load_parameter == pytest.approx(vertical, rel=1e-9)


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
    np.testing.assert_allclose(d.zeta[mirror], d.zeta, rtol=0, atol=1e-12 * scale)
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
    ahead = solve(cleat, a, h, K, nodes=n)
    behind = solve(Cleat(cleat.height, cleat.width, -cleat.position, cleat.shape), a, h, K, nodes=n)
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
    flat = solve(FlatRoad(), a, h, K)
    big = solve(Drum(1e6), a, h, K)
    assert big.regime == "patch"
    assert big.half_angle == pytest.approx(flat.half_angle, rel=1e-5)
    assert big.load_parameter == pytest.approx(flat.load_parameter, rel=1e-6)
    assert big.edge_line_load == pytest.approx(flat.edge_line_load, rel=1e-6)
    assert big.patch_length == pytest.approx(flat.patch_length, rel=1e-5)
    # the departure from the flat road is proportional to 1/R
    dev = [solve(Drum(R), a, h, K).half_angle / flat.half_angle - 1.0 for R in (100.0, 1e4)]
    assert dev[0] / dev[1] == pytest.approx(100.0, rel=0.01)
    d_big = solve(Drum(1e4), a, h, K, method="discrete", nodes=4096)
    d_flat = solve(FlatRoad(), a, h, K, method="discrete", nodes=4096)
    assert d_big.load_parameter == pytest.approx(d_flat.load_parameter, rel=1e-4)


@pytest.mark.parametrize("h", [0.03, 0.05])
def test_smaller_drum_gives_shorter_patch(h: float) -> None:
    a, K = 0.35, 336.0
    radii = [0.5, 0.8, 1.0, 2.0, 5.0, 50.0]
    sols = [solve(Drum(R), a, h, K) for R in radii]
    flat = solve(FlatRoad(), a, h, K)
    lengths = [s.patch_length for s in sols] + [flat.patch_length]
    halves = [s.half_angle for s in sols] + [flat.half_angle]
    assert np.all(np.diff(lengths) > 0.0)
    assert np.all(np.diff(halves) > 0.0)
    loads = [s.load_parameter for s in sols] + [flat.load_parameter]
    assert np.all(np.diff(loads) > 0.0)  # the drum falls away faster: less load at equal H
    # a small enough drum is touched at a point only
    assert solve(Drum(0.3), a, 0.03, K).regime == "point"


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
    slope = -float(surface.jet(np.array([theta0]), a, h, 1)[1, 0])
    volume, _ = integrate.quad(
        lambda t: float(surface.gap(t, a, h)) * math.cos(t), -theta0, theta0, epsrel=1e-13
    )
    offsets, previous = [], math.inf
    for K in (1e4, 1e6, 1e8, 1e10):
        sol = solve(surface, a, h, K)
        assert sol.regime == "patch"
        scaled = (theta0 - sol.half_angle) * K**0.25
        error = abs(scaled / math.sqrt(2.0) - 1.0)
        assert error < previous
        previous = error
        offsets.append(scaled)
        gap = surface.gap(sol.theta, a, h)
        follow = np.max(np.abs(sol.zeta - np.maximum(np.where(np.isfinite(gap), gap, 0.0), 0.0)))
        assert follow < 0.5 * slope * K**-0.25  # the band follows g+ to within the layer
        assert sol.edge_line_load / (slope * math.sqrt(K)) == pytest.approx(1.0, abs=3 * K**-0.25)
        assert sol.load_parameter / (K * volume) == pytest.approx(1.0, abs=3 * K**-0.25)
    assert offsets[-1] == pytest.approx(math.sqrt(2.0), rel=1e-4)
    sol = solve(surface, a, h, 1e12)
    assert sol.half_angle == pytest.approx(theta0, abs=2e-3)
    inside = np.abs(sol.theta) < sol.half_angle
    np.testing.assert_allclose(sol.zeta[inside], surface.gap(sol.theta[inside], a, h), atol=1e-15)


# --------------------------------------------------------------------------------------------
# Cleats: several zones, horizontal force
# --------------------------------------------------------------------------------------------


def test_low_wide_cleat_under_the_tire_gives_two_zones() -> None:
    a, h, K, n = 0.35, 0.03, 336.0, 4096
    cleat = Cleat(height=0.005, width=0.05, position=0.0)
    sol = solve(cleat, a, h, K, nodes=n)
    assert sol.regime == "multiple"
    assert len(sol.zones) == 2
    # the band rides on the two top corners of the bar
    corner = math.atan(0.5 * cleat.width / (a - h - cleat.height))
    step = 2.0 * np.pi / n
    (s0, e0), (s1, e1) = sol.zones
    assert e0 - s0 <= 2 * step and e1 - s1 <= 2 * step
    assert s0 == pytest.approx(-corner, abs=1.01 * step)
    assert e1 == pytest.approx(corner, abs=1.01 * step)
    _, heights = surface_point(cleat, np.array([s0, e1]), a, h)
    np.testing.assert_allclose(heights, cleat.height, atol=1e-12)
    assert sol.line_loads[0].magnitude == pytest.approx(sol.line_loads[1].magnitude, rel=1e-6)
    assert abs(sol.horizontal_load_parameter) < 1e-8 * sol.load_parameter
    with pytest.raises(ParameterError):
        _ = sol.half_angle
    with pytest.raises(ParameterError):
        _ = sol.edge_line_load


def test_wider_cleat_gives_three_zones() -> None:
    a, h, K = 0.35, 0.03, 336.0
    sol = solve(Cleat(height=0.01, width=0.1, position=0.0), a, h, K, nodes=4096)
    assert sol.regime == "multiple"
    assert len(sol.zones) == 3
    (s0, _), (s1, e1), (_, e2) = sol.zones
    assert s1 == pytest.approx(-e1, rel=1e-8) and e1 > 0.0  # a patch on top in the middle
    assert s0 == pytest.approx(-e2, rel=1e-8)


@pytest.mark.parametrize("shape", ["rect", "round"])
def test_cleat_ahead_and_road_behind(shape: str) -> None:
    a, h, K = 0.35, 0.03, 336.0
    cleat = Cleat(height=0.01, width=0.02, position=0.08, shape=shape)
    sol = solve(cleat, a, h, K, nodes=4096)
    assert sol.regime == "multiple"
    assert len(sol.zones) >= 2
    xs = [x for zone in sol.zones_road for x in zone]
    _, heights = surface_point(cleat, np.array([z for zone in sol.zones for z in zone]), a, h)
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
        solve(Cleat(0.01, 0.02, x), a, h, K, nodes=2048).horizontal_load_parameter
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
    exact = solve(FlatRoad(), a, ratio * a, K)
    end = report_patch_end(ratio, K)
    assert end.has_patch
    assert exact.half_angle < 0.6 * float(end.half_angle)
    assert exact.patch_length < 0.6 * float(end.patch_length(a))


def test_report_tire_exact_patch_is_a_fifth_of_eq16() -> None:
    # the report's calibration point: a = 14 in, H = 1 in, K = 336 gives 8 in by Eq. (16)
    inch = 0.0254
    exact = solve(FlatRoad(), 14 * inch, inch, 336.0)
    eq16 = float(report_patch_end(1.0 / 14.0, 336.0).patch_length(14 * inch))
    assert eq16 / inch == pytest.approx(7.92, abs=0.01)
    assert exact.patch_length / inch == pytest.approx(1.62, abs=0.01)
    assert exact.patch_length < 0.25 * eq16


@pytest.mark.parametrize(("K", "ratio"), [(200.0, 0.05), (336.0, 0.03), (336.0, 0.05)])
def test_point_contact_where_eq16_predicts_a_patch(K: float, ratio: float) -> None:
    assert report_patch_end(ratio, K).has_patch
    assert solve(FlatRoad(), 0.35, ratio * 0.35, K).regime == "point"


def _eq16_residual(theta: float, theta0: float, K: float) -> float:
    s2, c = math.sin(theta) ** 2, math.cos(theta)
    bracket = 1 + K + 2 * (1 + s2) / c**2 + (5 + 18 * s2 + s2 * s2) / c**4
    return math.cos(theta0) / c * bracket - (1 + K)


@pytest.mark.parametrize("K", [100.0, 336.0, 1000.0])
@pytest.mark.parametrize("ratio", [0.03, 0.0714, 0.15])
def test_report_method_reproduces_eq16(K: float, ratio: float) -> None:
    a = 0.35
    sol = solve(FlatRoad(), a, ratio * a, K, method="report", nodes=1024)
    end = report_patch_end(ratio, K)
    assert sol.method == "report"
    assert sol.line_loads == []
    if not end.has_patch:
        assert sol.regime == "none" and sol.zones == []
        return
    assert sol.regime == "patch"
    assert sol.half_angle == pytest.approx(float(end.half_angle), abs=1e-12)
    assert sol.patch_length == pytest.approx(float(end.patch_length(a)), rel=1e-12)
    assert abs(_eq16_residual(sol.half_angle, float(end.theta0), K)) < 1e-9 * K
    assert sol.pressure[0] == pytest.approx(0.0, abs=1e-8 * K)
    assert np.all(sol.pressure[1:-1] > 0.0)
    theta0 = float(end.theta0)
    load, _ = integrate.quad(
        lambda t: float(interior_pressure(t, theta0, K)) * math.cos(t),
        -sol.half_angle,
        sol.half_angle,
        epsrel=1e-13,
    )
    assert sol.load_parameter == pytest.approx(load, rel=1e-10)


def test_report_method_on_a_drum_conforms_where_pressure_is_positive() -> None:
    a, h, K = 0.35, 0.05, 336.0
    drum = Drum(0.8)
    sol = solve(drum, a, h, K, method="report", nodes=1024)
    beta = sol.half_angle
    assert 0.0 < beta < drum.intersection_half_angle(a, h)
    assert float(holding_pressure(drum, np.array(beta), a, h, K)) == pytest.approx(0.0, abs=1e-8)
    assert float(holding_pressure(drum, np.array(0.99 * beta), a, h, K)) > 0.0
    assert float(holding_pressure(drum, np.array(1.01 * beta), a, h, K)) < 0.0
    # the exact drum patch is shorter, as on the road
    assert solve(drum, a, h, K).half_angle < 0.6 * beta


# --------------------------------------------------------------------------------------------
# Other surfaces and regimes
# --------------------------------------------------------------------------------------------


def test_no_contact_without_deflection() -> None:
    for method in ("exact", "discrete", "report"):
        sol = solve_contact(FlatRoad(), 0.35, 0.0, 336.0, method=method, nodes=256)
        assert sol.regime == "none"
        assert sol.zones == [] and sol.line_loads == []
        assert sol.load_parameter == 0.0
        assert np.all(sol.zeta == 0.0)
        assert sol.half_angle == 0.0


def test_profile_of_flat_road_solves_like_flat_road() -> None:
    x = np.linspace(-0.4, 0.4, 41)
    profile = Profile(x, np.zeros_like(x))
    a, h, K, n = 0.35, 0.03, 336.0, 2048
    p = solve_contact(profile, a, h, K, nodes=n)
    f = solve(FlatRoad(), a, h, K, method="discrete", nodes=n)
    assert p.method == "discrete"
    np.testing.assert_allclose(p.zeta, f.zeta, rtol=0, atol=1e-12)
    assert p.load_parameter == pytest.approx(f.load_parameter, rel=1e-10)
    np.testing.assert_allclose(p.zones, f.zones, rtol=0, atol=1e-10)


def test_solution_accessors() -> None:
    sol = solve(FlatRoad(), 0.35, 0.03, 336.0)
    assert sol.load(250.0) == pytest.approx(250.0 * sol.load_parameter)
    x0, x1 = sol.zones_road[0]
    assert sol.patch_length == pytest.approx(x1 - x0)
    assert x1 == pytest.approx((0.35 - 0.03) * math.tan(sol.half_angle), rel=1e-12)
    assert sol.diagnostics["edge_line_load"] == sol.edge_line_load
    assert sol.solve_seconds > 0.0
    point = solve(FlatRoad(), 0.35, 0.005, 336.0)
    with pytest.raises(ParameterError):
        _ = point.edge_line_load


@pytest.mark.parametrize("nodes", [256, 512, 1024])
def test_discrete_regime_agrees_with_zones_and_line_loads(nodes: int) -> None:
    # across the point-to-patch transition every "patch" has a width and two edge loads and
    # every "point" one load at a zero-width zone (short runs of nodes are points)
    seen = set()
    for h in np.linspace(0.01, 0.04, 16):
        sol = solve(FlatRoad(), 0.35, float(h), 336.0, method="discrete", nodes=nodes)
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


def test_huge_drum_gives_flat_road_answer() -> None:
    a, h, K = 0.35, 0.03, 336.0
    flat = solve(FlatRoad(), a, h, K)
    big = solve_contact(Drum(1e8), a, h, K)
    assert big.load_parameter == pytest.approx(flat.load_parameter, rel=1e-6)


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
        solve_contact(surface, 0.35, 0.03, 336.0, method=method, nodes=256)  # type: ignore[arg-type]
    assert info.value.name == name


def test_invalid_surface_parameters_are_rejected_at_construction() -> None:
    for make, name in [
        (lambda: Drum(0.0), "drum_radius"),
        (lambda: Drum(-2.0), "drum_radius"),
        (lambda: Profile([0.0, 0.0, 1.0], [0.0, 0.0, 0.0]), "profile x (point 2)"),
        (lambda: Profile([0.0, float("nan"), 1.0], [0.0, 0.0, 0.0]), "profile x (element 1)"),
    ]:
        with pytest.raises(ParameterError) as info:
            make()
        assert info.value.name == name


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
    ],
)
def test_solve_contact_rejects_bad_arguments(kwargs: dict, name: str) -> None:
    args = dict(surface=FlatRoad(), radius=0.35, deflection=0.03, K=336.0)
    args.update(kwargs)
    with pytest.raises(ParameterError) as info:
        solve_contact(**args)  # type: ignore[arg-type]
    assert info.value.name == name


def test_smallest_even_grid_is_accepted() -> None:
    sol = solve_contact(FlatRoad(), 0.35, 0.05, 336.0, method="discrete", nodes=64)
    assert sol.nodes == 64 and sol.theta.size == 64
    assert sol.load_parameter > 0.0


# --------------------------------------------------------------------------------------------
# The report criterion on piecewise surfaces
# --------------------------------------------------------------------------------------------


def test_report_criterion_on_flat_profile_is_eq16() -> None:
    a, h, K = 0.3665, 0.0254, 336.0
    x = np.linspace(-0.4, 0.4, 81)  # collinear segments: one smooth stretch
    on_profile = solve_contact(Profile(x, 0.0 * x), a, h, K, method="report", nodes=4096)
    end = report_patch_end(h / a, K)
    assert on_profile.regime == "patch"
    step = 2 * np.pi / 4096
    assert on_profile.zones[0][1] == pytest.approx(end.half_angle, abs=step)
    flat = solve_contact(FlatRoad(), a, h, K, method="report")
    assert on_profile.load_parameter == pytest.approx(flat.load_parameter, rel=1e-4)


def test_report_criterion_skips_cleat_walls() -> None:
    # across a wall L[g] is a line load, not a pressure: the criterion must not blow up there
    a, h, K = 0.3665, 0.0254, 336.0
    cleat = Cleat(0.005, 0.05, 0.0)
    report = solve_contact(cleat, a, h, K, method="report")
    exact = solve_contact(cleat, a, h, K)
    assert report.regime == "multiple"
    assert 0.0 < report.load_parameter < exact.load_parameter
    assert np.all(np.isfinite(report.pressure)) and report.pressure.max() < 10 * K


def test_fine_grid_keeps_one_patch() -> None:
    # on fine grids rounding leaves some touching nodes without force: still one zone
    a, h, K = 14.43 * 0.0254, 0.0254, 336.0
    exact = solve_contact(FlatRoad(), a, h, K)
    fine = solve_contact(FlatRoad(), a, h, K, method="discrete", nodes=65536)
    assert fine.regime == "patch" and len(fine.zones) == 1 and len(fine.line_loads) == 2
    assert fine.half_angle == pytest.approx(exact.half_angle, rel=1e-4)
    assert fine.edge_line_load == pytest.approx(exact.edge_line_load, rel=2e-3)


@pytest.mark.parametrize("nodes", [1000000000, 131072, 2 * 257, 96 * 3 + 1])
def test_nodes_out_of_range(nodes: int) -> None:
    with pytest.raises(ParameterError, match="nodes"):
        solve_contact(FlatRoad(), 0.35, 0.02, 336.0, method="discrete", nodes=nodes)
