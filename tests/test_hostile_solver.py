"""Hostile input to the contact solvers and load-deflection curves (issue 7, points 4 and 6).

Each case is either checked against something independent of the code path under test
(mirror symmetry, a dense NNLS solution, convexity of the value function, the semi-analytic
solution) or asserted to be a clear error naming the parameter.
"""

from __future__ import annotations

import time

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tireshell import ContactSolverError, ParameterError, load_deflection, solve_contact
from tireshell.band.operator import BandOperator
from tireshell.contact.complementarity import GAP_TOLERANCE, solve_lcp_nnls
from tireshell.contact.grid import grid, runs
from tireshell.contact.limits import K_MAX, K_MIN, MAX_DEFLECTION_RATIO, nodes_for
from tireshell.contact.surfaces import Cleat, Drum, FlatRoad, Profile
from tireshell.contact.zones import zone

A = 0.3665  # the report's tire [m]


def _least_load(sol) -> float:  # type: ignore[no-untyped-def]
    loads = [p.magnitude for p in sol.line_loads] + [sol.load_parameter]
    return min(min(loads), float(np.min(sol.pressure, initial=0.0)))


# ---------------------------------------------------------------- 1. monotone load


def _surface(kind: str, h_max: float):  # type: ignore[no-untyped-def]
    if kind == "drum":
        return Drum(0.854)
    if kind == "cleat":
        return Cleat(height=min(0.01, 0.5 * (A - h_max)), width=0.02, position=0.03)
    return FlatRoad()


@settings(max_examples=15, deadline=None)
@given(
    log_k=st.floats(0.0, 4.0),
    kind=st.sampled_from(["flat", "drum", "cleat"]),
    ratios=st.lists(st.floats(0.002, MAX_DEFLECTION_RATIO), min_size=2, max_size=5, unique=True),
)
def test_load_never_decreases_with_deflection(log_k: float, kind: str, ratios: list[float]) -> None:
    h = np.sort(np.array(ratios)) * A
    if np.any(np.diff(h) < 1e-6 * A):
        return  # deflections equal to rounding: no order to test
    curve = load_deflection(A, h, 10.0**log_k, _surface(kind, float(h[-1])), nodes=4096)
    assert np.all(curve.load_parameter >= 0.0)
    assert np.all(np.diff(curve.load_parameter) >= -1e-9 * curve.load_parameter[1:])


def test_issue_curve_beyond_the_limit_is_refused_up_front() -> None:
    # load-deflection --K 3.47 --max-deflection 0.363 --radius 0.3665 fell at H/a = 0.97
    with pytest.raises(ParameterError, match=r"deflections = 0\.363.*<= 0\.5 radius"):
        load_deflection(A, np.linspace(0.0, 0.363, 51), 3.47)


def test_the_fall_beyond_the_limit_is_the_model_not_the_solver() -> None:
    # a dense NNLS solution (no cascade, no pivoting) shows the same fall of the vertical load
    # F = sum f cos(theta) at H/a = 0.95 -> 0.99, while the derivative of the convex value
    # function, sum f dg/dH (g affine in H on the flat road), still grows: the limit is the
    # radial model's, not a solver defect
    theta = grid(1024)
    op = BandOperator(3.47)
    vertical, conjugate = [], []
    for ratio in (0.95, 0.99):
        result = solve_lcp_nnls(FlatRoad().gap_values(A, ratio * A, theta), op)
        vertical.append(np.sum(result.force * np.cos(theta)))
        loaded = result.force > 0.0
        conjugate.append(np.sum(result.force[loaded] / np.cos(theta[loaded])))
    assert vertical[1] < vertical[0]
    assert conjugate[1] > conjugate[0]
    limited = solve_contact(A, MAX_DEFLECTION_RATIO * A, 3.47, nodes=1024)
    # (the same dense solution at the limit: the cascade agrees with it)
    dense = solve_lcp_nnls(FlatRoad().gap_values(A, MAX_DEFLECTION_RATIO * A, theta), op)
    assert limited.load_parameter == pytest.approx(np.sum(dense.force * np.cos(theta)), rel=1e-9)
    assert limited.load_parameter < vertical[0]


# ---------------------------------------------------------------- 2. never a negative load


def _rough_profile() -> Profile:
    x = np.linspace(-0.6, 0.6, 241)
    return Profile(x, 0.003 * np.sin(x / 0.037) + 0.0015 * np.cos(x / 0.011) + 0.002)


def test_stiff_foundation_on_a_coarse_grid_is_refused_naming_nodes() -> None:
    # --K 1e9 on a measured profile gave negative line loads on 4096 nodes
    with pytest.raises(ParameterError, match=r"nodes = 4096 .* >= 8939 for K = 1e\+09"):
        solve_contact(A, 0.02, 1e9, _rough_profile())


@pytest.mark.parametrize(("K", "nodes"), [(1e6, 4096), (1e6, 16384), (1e9, 16384), (1e12, 65536)])
def test_profile_loads_are_nonnegative_or_refused(K: float, nodes: int) -> None:
    try:
        sol = solve_contact(A, 0.02, K, _rough_profile(), nodes=nodes)
    except ContactSolverError:
        return  # refused: the clear error the command line shows
    assert _least_load(sol) >= 0.0


def _dense_load(surface, ratio: float, K: float, nodes: int = 1024):  # type: ignore[no-untyped-def]
    """Vertical load and contact runs of the dense NNLS solution (no cascade, no pivoting)."""
    theta = grid(nodes)
    g = surface.gap_values(A, ratio * A, theta)
    dense = solve_lcp_nnls(g, BandOperator(K))
    touching = (dense.force > 0.0) | (np.abs(dense.gap) <= 1e-12 * np.max(g))
    return float(np.sum(dense.force * np.cos(theta))), dense, runs(touching)


@pytest.mark.parametrize("edge_load", [0.0, 1e-4, 0.05])
@pytest.mark.parametrize("offset", [0.0, 0.25, 0.5, 0.75])
def test_zone_with_a_pressure_falling_to_zero_at_its_edge(edge_load: float, offset: float) -> None:
    # nodal forces of a zone on [-b, b] with the pressure 1 - (theta/b)^2 and line loads P at
    # its edges, each split between the two nodes around it in proportion to its position: the
    # edge loads are P to the distributed force on a node next to the edge, the edges within a
    # node of b, and no pressure or load is negative (the end nodes' pressure extrapolated from
    # the interior came out below zero, the edge load of P = 0 a node and more outside)
    nodes = 1024
    theta, h = grid(nodes), 2.0 * np.pi / nodes
    b = (48.0 + offset) * h
    force = h * np.where(np.abs(theta) <= b, 1.0 - (theta / b) ** 2, 0.0)
    for side in (-1.0, 1.0):
        x = side * b / h
        node = int(np.floor(x))
        force[node % nodes] += edge_load * (1.0 - (x - node))
        force[(node + 1) % nodes] += edge_load * (x - node)
    run = np.flatnonzero(force > 0.0)
    run = run[np.argsort(theta[run])]
    span, loads, _, pressure = zone(theta, force, run, h)
    near_edge = h * (2.0 / b) * h  # the distributed force on the node next to the edge
    assert [p.magnitude for p in loads] == pytest.approx([edge_load] * 2, abs=near_edge)
    assert min(p.magnitude for p in loads) >= 0.0 and pressure.min() >= 0.0
    assert np.allclose(span, [-b, b], atol=h)


#: Discretisation error of the load on 2048 or 4096 nodes against 1024 (O(h^2); at most 7e-5
#: measured for K = 10 to 100 and H/a = 0.3 to 0.5).
_GRID_AGREEMENT = 2e-4


def test_soft_foundation_at_large_deflection_is_the_dense_answer() -> None:
    # issue 7 point 6: on 1024 to 8192 nodes the discrete solution was refused with a negative
    # pressure (-0.132 against 23.7), though its nodal forces were the dense NNLS answer: the
    # pressure of the patch falls to zero a node short of its edges, where a line contact
    # sits, and the end nodes' pressure, extrapolated from the interior, came out below zero
    K, ratio = 10**1.53125, 0.46875
    reference, _, _ = _dense_load(FlatRoad(), ratio, K)
    loads = []
    for nodes in (1024, 2048, 4096, 8192):
        sol = solve_contact(A, ratio * A, K, method="discrete", nodes=nodes)
        assert _least_load(sol) >= 0.0
        rel = 1e-9 if nodes == 1024 else _GRID_AGREEMENT
        assert sol.load_parameter == pytest.approx(reference, rel=rel)
        loads.append(max(p.magnitude for p in sol.line_loads))
    # the edge loads (line contacts less than a node beyond the patch) agree between grids
    assert np.ptp(loads) < _GRID_AGREEMENT * reference
    exact = solve_contact(A, ratio * A, K, nodes=4096)  # the closed form's patch fails here
    assert _least_load(exact) >= 0.0
    assert exact.load_parameter == pytest.approx(reference, rel=_GRID_AGREEMENT)


def test_line_contacts_beside_the_patch_are_real() -> None:
    # at H/a = 0.5 the same foundation gives a patch with tiny edge loads and a line contact
    # beyond each edge: the dense NNLS solution has the same three runs of contact nodes,
    # separated by a lift-off far above the rounding of the gap
    K = 10**1.53125
    reference, dense, dense_runs = _dense_load(FlatRoad(), 0.5, K)
    theta = grid(1024)
    lifted = (dense.force == 0.0) & (np.abs(theta) > 0.55) & (np.abs(theta) < 0.58)
    assert len(dense_runs) == 3
    reach = np.max(FlatRoad().gap_values(A, 0.5 * A, theta))
    assert np.min(dense.gap[lifted]) > 1e3 * GAP_TOLERANCE * reach
    for nodes in (1024, 2048, 4096):
        sol = solve_contact(A, 0.5 * A, K, method="discrete", nodes=nodes)
        assert sol.regime == "multiple" and len(sol.zones) == 3
        assert _least_load(sol) >= 0.0
        ends = np.sort(np.abs(np.array(sol.zones).ravel()))
        # patch edge and line contact where the dense runs put them, to a node of 1024
        assert np.allclose(ends[[0, -1]], [0.5584, 0.5847], atol=2 * np.pi / 1024)
        edge = sorted(sol.line_loads, key=lambda p: abs(p.theta))[0].magnitude
        assert edge < 1e-3 * reference  # the patch's own edge loads are tiny, not negative
        rel = 1e-9 if nodes == 1024 else _GRID_AGREEMENT
        assert sol.load_parameter == pytest.approx(reference, rel=rel)


@pytest.mark.parametrize("kind", ["flat", "drum"])
@pytest.mark.parametrize("K", np.geomspace(10.0, 100.0, 4).tolist())
def test_soft_foundations_at_large_deflection_agree_with_dense_nnls(kind: str, K: float) -> None:
    surface = _surface(kind, 0.0)
    for ratio in (0.3, 0.375, 0.4375, 0.5):
        reference, _, _ = _dense_load(surface, ratio, K)
        for nodes in (1024, 2048, 4096):
            sol = solve_contact(A, ratio * A, K, surface, method="discrete", nodes=nodes)
            assert _least_load(sol) >= 0.0, (ratio, nodes)
            rel = 1e-6 if nodes == 1024 else _GRID_AGREEMENT
            assert sol.load_parameter == pytest.approx(reference, rel=rel), (ratio, nodes)


# ---------------------------------------------------------------- 3. symmetric answers


def _mirror_error(sol) -> float:  # type: ignore[no-untyped-def]
    """Largest mismatch of the zones, line loads and pressure with their mirror images."""
    ends = np.array(sol.zones).ravel()
    loads = np.array([[p.theta, p.magnitude] for p in sol.line_loads])
    zone_error = np.max(np.abs(np.sort(ends) - np.sort(-ends)))
    mirrored = loads[::-1] * [-1.0, 1.0]
    load_error = np.max(np.abs(loads - mirrored)) / np.max(loads[:, 1])
    pressure_error = 0.0
    if sol.pressure.size:
        q = np.interp(-sol.pressure_theta, *_sorted(sol.pressure_theta, sol.pressure))
        pressure_error = np.max(np.abs(q - sol.pressure)) / sol.peak_pressure
    return float(max(zone_error / np.max(np.abs(ends)), load_error, pressure_error))


def _sorted(t: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    order = np.argsort(t)
    return t[order], q[order]


@pytest.mark.parametrize(
    ("radius", "deflection", "K", "surface"),
    [(0.254, 0.127, 8.64, FlatRoad()), (A, 0.05, 336.0, Drum(0.854)), (A, 0.18, 3.0, Drum(0.5))],
)
def test_symmetric_problem_gives_symmetric_answer(radius, deflection, K, surface) -> None:  # type: ignore[no-untyped-def]
    sol = solve_contact(radius, deflection, K, surface, method="discrete", nodes=8192)
    assert _least_load(sol) >= 0.0
    assert _mirror_error(sol) < 1e-6
    assert abs(sol.horizontal_load_parameter) < 1e-9 * sol.load_parameter


def test_symmetric_flat_road_on_too_fine_a_grid_is_refused_fast() -> None:
    # --radius 0.254 --deflection 0.127 --K 8.64 --nodes 32768 took 183 s and came out
    # asymmetric with a negative line load
    start = time.perf_counter()
    with pytest.raises(ContactSolverError, match="use 8192 nodes or fewer") as info:
        solve_contact(0.254, 0.127, 8.64, nodes=32768)
    assert time.perf_counter() - start < 20.0
    assert "8192" in str(info.value)
    suggested = solve_contact(0.254, 0.127, 8.64, nodes=8192)
    assert _mirror_error(suggested) < 1e-6


# ---------------------------------------------------------------- 4. bounded time, K range


@pytest.mark.parametrize(
    ("deflection", "K", "surface", "nodes"),
    [
        (MAX_DEFLECTION_RATIO * A, 336.0, FlatRoad(), 65536),
        (0.02, 1e6, Drum(0.854), 8192),
        (0.5 * A, 336.0, Cleat(0.01, 0.02, 0.03), 32768),
    ],
)
def test_hard_cases_end_quickly(deflection, K, surface, nodes) -> None:  # type: ignore[no-untyped-def]
    start = time.perf_counter()
    try:
        sol = solve_contact(A, deflection, K, surface, method="discrete", nodes=nodes)
        assert _least_load(sol) >= 0.0
    except ContactSolverError:
        pass  # refused, quickly
    assert time.perf_counter() - start < 30.0


@pytest.mark.parametrize("K", [1e-300, 0.5 * K_MIN, 2.0 * K_MAX, 1e300, float("nan")])
def test_K_outside_the_solvers_range_is_refused(K: float) -> None:
    for method in ("exact", "discrete"):
        with pytest.raises(ParameterError, match=r"^K = .* must be (.*0\.001, 1e\+12|finite)"):
            solve_contact(A, 0.02, K, method=method)  # type: ignore[arg-type]


def test_K_at_the_ends_of_the_range_is_right() -> None:
    # soft end: the load is K times a limit, the same for both solvers
    exact = solve_contact(A, 0.02, K_MIN)
    discrete = solve_contact(A, 0.02, K_MIN, method="discrete")
    assert discrete.load_parameter == pytest.approx(exact.load_parameter, rel=1e-5)
    # stiff end: the semi-analytic load approaches the Winkler foundation's K int g cos
    theta = np.linspace(-0.5, 0.5, 20001)
    g = np.clip(FlatRoad().gap_values(A, 0.02, theta), 0.0, None)
    winkler = (1.0 + K_MAX) * np.trapezoid(g * np.cos(theta), theta)
    assert solve_contact(A, 0.02, K_MAX).load_parameter == pytest.approx(winkler, rel=1e-3)
    assert nodes_for(K_MAX) <= 65536  # some grid resolves even the stiffest foundation


# ---------------------------------------------------------------- 5. progress


def test_progress_reports_increasing_fractions_to_one() -> None:
    seen: list[float] = []
    load_deflection(A, [0.01, 0.02, 0.03, 0.04], 336.0, progress=seen.append)
    assert seen == pytest.approx([0.25, 0.5, 0.75, 1.0])
    seen.clear()
    solve_contact(A, 0.02, 336.0, method="discrete", nodes=8192, progress=seen.append)
    assert len(seen) >= 3 and seen[-1] == 1.0 and np.all(np.diff(seen) >= 0.0)


# ---------------------------------------------------------------- 6. hostile API calls


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: solve_contact(None, 0.02, 336.0), "radius"),  # type: ignore[arg-type]
        (lambda: solve_contact(A, None, 336.0), "deflection"),  # type: ignore[arg-type]
        (lambda: solve_contact(A, 0.02, [336.0, 100.0]), "K"),  # type: ignore[arg-type]
        (lambda: solve_contact(A, 0.02, 336.0, "flat"), "surface"),  # type: ignore[arg-type]
        (lambda: solve_contact(A, 0.32, 336.0), "deflection"),
        (lambda: load_deflection(A, [], 336.0), "deflections"),
        (lambda: load_deflection(A, np.zeros((2, 2)), 336.0), "deflections"),
        (lambda: load_deflection(A, [0.02, 0.01], 336.0), "deflections"),
        (lambda: load_deflection(A, [0.01, np.nan], 336.0), "deflections"),
        (lambda: load_deflection(A, [0.01], np.array([336.0, 1.0])), "K"),
        (lambda: load_deflection([A, A], [0.01], 336.0), "radius"),
        (lambda: load_deflection(A, np.linspace(0.0, 0.1, 5000), 336.0), "deflections"),
    ],
)
def test_hostile_api_calls_name_the_parameter(call, name: str) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ParameterError) as info:
        call()
    assert info.value.name == name


def test_a_contact_wrapping_round_a_small_drum_is_refused() -> None:
    # a 50 mm drum, 120 mm deep: the line contacts sit at 0.172 rad, where the drum meets the
    # rays at more than 60 degrees to its normal (sin(phi) = d sin(theta)/R > sin 60)
    a, R, H = 0.35, 0.05, 0.12
    with pytest.raises(ParameterError, match="60 degrees") as info:
        solve_contact(a, H, 1e6, Drum(R))
    assert info.value.name == "deflection"
    d = a - H + R
    widest = float(np.arcsin(R * np.sin(np.pi / 3) / d))
    assert f"{widest:.4g}" in str(info.value)
    # shallower, or on a big drum, the same band is answered
    assert solve_contact(a, 0.03, 1e6, Drum(R)).regime == "patch"
    assert solve_contact(a, 0.0254, 336.0, Drum(0.854)).regime == "patch"
