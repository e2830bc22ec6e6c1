"""Steady rolling contact (issue 8, point 5): the steady operator of Eq. (9) in the road frame.

Checked against things that can fail: the band at rest, the exact discrete power identity and
the power balance of the horizontal force, the rigid-ring limit f_r -> c V/(k a), the mirror
symmetry of the damping, Lemke's dense solution of the same LCP, mesh convergence, and the
centrifugal growth of a band held by its foundation.
"""

from __future__ import annotations

import numpy as np
import pytest

from tireshell.band.groups import damping_group, foundation_ratio, speed_group
from tireshell.band.operator import BandOperator
from tireshell.common.errors import ParameterError
from tireshell.contact.complementarity import first_touch
from tireshell.contact.face import compliance_block, compliance_column
from tireshell.contact.grid import grid
from tireshell.contact.lcp import solve_lcp
from tireshell.contact.lemke import lemke
from tireshell.contact.solve import contact_problem, solve_contact
from tireshell.contact.surfaces import Drum
from tireshell.dynamics.speed import critical_speed_parameter
from tireshell.dynamics.steady import solve_rolling

A, H, K = 0.3665, 0.0254, 336.0


def test_at_rest_the_rolling_band_is_the_static_band():
    # vanishing groups through the rolling path (discrete, Lemke at the coarsest level) against
    # the static discrete solve (NNLS): the same contact to the size of the groups
    static = solve_contact(A, H, K, method="discrete")
    slow = solve_rolling(A, H, K, M=1e-10, D=1e-10, method="discrete").solution
    assert slow.load_parameter == pytest.approx(static.load_parameter, rel=1e-8)
    assert np.allclose(slow.zones, static.zones, atol=1e-9)
    assert abs(slow.horizontal_load_parameter) < 1e-8 * static.load_parameter
    exact = solve_rolling(A, H, K)  # M = D = 0: the closed form, as ``contact``
    assert exact.solution.method == "exact"
    assert exact.rolling_resistance == 0.0 and exact.dissipation == 0.0


@pytest.mark.parametrize(
    ("surface", "S", "M", "D"),
    [(None, 0.0, 10.0, 5.0), (None, 50.0, 5.0, 50.0), (Drum(0.85), 0.0, 10.0, 20.0)],
)
def test_the_pressure_does_the_work_the_damper_dissipates(surface, S, M, D):
    # the discrete identity q . delta zeta = -D |delta zeta|^2 (delta antisymmetric and
    # commuting with the even part): exact to rounding
    r = solve_rolling(A, H, K, surface, S=S, M=M, D=D)
    assert r.dissipation > 0.0
    assert r.pressure_power == pytest.approx(r.dissipation, rel=1e-9)


def test_the_horizontal_force_balances_the_dissipation_to_the_order_of_the_linear_theory():
    # -F_x V = P up to the inclination of the road to the rays: on the contact zeta' = g' =
    # -sin(theta) cos(theta0)/cos^2(theta), so -F_x V cos(theta0) = P (1 + O(beta^2))
    for deflection in (0.04, 0.03, 0.02):
        r = solve_rolling(A, deflection, K, D=5.0)
        sol = r.solution
        assert sol.regime == "patch"
        beta = max(abs(t) for zone in sol.zones for t in zone)
        balance = -sol.horizontal_load_parameter * (1.0 - deflection / A)
        assert balance == pytest.approx(r.dissipation, rel=2.0 * beta**2)


def test_rigid_ring_limit_of_the_rolling_resistance():
    # a foundation stiff against bending: q -> K zeta - D zeta', and with the exact gap
    # f_r = D int g cos / (K int g cos) = D/K = c V/(k a) (by parts, g = 0 at the patch ends);
    # the bending boundary layers at the patch ends (width K^(-1/4)) make the approach, with
    # the damping small against them (D << K^(3/4))
    errors = []
    for stiffness, nodes in ((1e6, 16384), (1e8, 32768), (1e10, 65536)):
        D = 1e-2 * stiffness**0.75
        r = solve_rolling(0.3, 0.01, stiffness, D=D, nodes=nodes)
        beta = 0.5 * (r.solution.zones[0][1] - r.solution.zones[0][0])
        error = abs(r.rolling_resistance / (D / stiffness) - 1.0)
        assert error < 1.5 / (stiffness**0.25 * beta)
        errors.append(error)
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 0.02


def test_the_groups_give_the_rigid_ring_coefficient_in_si():
    # D/K with the groups of the dimensional band is c V/(k a), whatever h, E and rho
    a, h, E, k, c, V = 0.31, 0.011, 2.3e8, 3.1e5, 1.7e3, 23.0
    ratio = damping_group(a, h, E, c, V) / foundation_ratio(a, h, E, k)
    assert float(ratio) == pytest.approx(c * V / (k * a), rel=1e-12)


def test_reversing_the_damping_mirrors_the_solution():
    ahead = solve_rolling(A, H, K, M=10.0, D=5.0).solution
    behind = solve_rolling(A, H, K, M=10.0, D=-5.0).solution
    assert ahead.horizontal_load_parameter < 0.0
    assert behind.horizontal_load_parameter == pytest.approx(
        -ahead.horizontal_load_parameter, rel=1e-9
    )
    mirrored = sorted((-e, -s) for s, e in ahead.zones)
    assert np.allclose(behind.zones, mirrored, atol=1e-9)
    assert ahead.load_centroid > 0.0 > behind.load_centroid


def test_undamped_rolling_is_symmetric_and_carries_no_horizontal_force():
    sol = solve_rolling(A, H, K, M=20.0).solution
    assert sol.zones[0][0] == pytest.approx(-sol.zones[0][1], abs=1e-12)
    assert abs(sol.horizontal_load_parameter) < 1e-9 * sol.load_parameter


def test_the_order_n_solver_agrees_with_lemke_on_the_whole_grid():
    # an independent, dense method on the same non-symmetric LCP: every node a candidate
    op = BandOperator(K, 0.0, 10.0, 30.0)
    problem = contact_problem(A, H, K, M=10.0, D=30.0)
    nodes = 512
    g = problem.gap(grid(nodes))
    fast = solve_lcp(g, op)
    finite = np.isfinite(g)
    idx = np.flatnonzero(finite)
    block = compliance_block(compliance_column(nodes, op), idx)
    dense = np.zeros(nodes)
    dense[idx] = lemke(block, -g[idx])
    scale = float(np.max(dense))
    assert np.max(np.abs(fast.force - dense)) < 1e-8 * scale
    assert first_touch(g).any()


def test_mesh_convergence_of_the_rolling_solution():
    # the load converges at second order, f_r (which moves with the zone ends on the grid)
    # at least at first order: observed orders over 1024..4096 nodes against 32768
    def solve(n):
        r = solve_rolling(A, H, K, M=10.0, D=5.0, nodes=n)
        return r.solution.load_parameter, r.rolling_resistance

    ref = np.array(solve(32768))
    sizes = np.array([1024, 2048, 4096])
    errors = np.abs(np.array([solve(int(n)) for n in sizes]) - ref)
    orders = -np.polyfit(np.log(sizes), np.log(errors), 1)[0]
    assert orders[0] > 1.5
    assert orders[1] > 0.9


def test_centrifugal_growth_of_a_band_held_by_its_foundation():
    # with no membrane stiffness the breathing mode is the foundation's (and the bending's 1):
    # w = rho h V^2/(k - p_i) when 12 (a/h)^3 (k - p_i)/E >> 1 >> M (centrifugal pressure
    # rho h a w^2 over the foundation pressure per unit w/a)
    a, h, E, rho, k, V = 0.3, 0.004, 1e9, 1200.0, 4e5, 2.0
    op = BandOperator(float(foundation_ratio(a, h, E, k)), M=float(speed_group(a, h, E, rho, V)))
    growth = -op.centrifugal_growth() * a
    assert growth == pytest.approx(rho * h * V**2 / k, rel=1e-3)


def test_at_the_standing_wave_speed_the_operator_is_refused():
    value, order = critical_speed_parameter(K)
    with pytest.raises(ParameterError, match="standing-wave"):
        BandOperator(K, M=float(value))
    BandOperator(K, M=0.999 * float(value))  # just below: every mode still stiff
    assert int(order) == 4


def test_rolling_is_refused_by_the_report_criterion():
    with pytest.raises(ParameterError, match="method"):
        solve_rolling(A, H, K, M=1.0, method="report")  # type: ignore[arg-type]


def test_rolling_on_a_tread_layer():
    # the layer is elastic: the pressure still does exactly the damper's work, now without
    # line loads, and the layer lengthens the rolling patch as it does the static one
    bare = solve_rolling(A, H, K, M=10.0, D=5.0)
    tread = solve_rolling(A, H, K, M=10.0, D=5.0, tread_compliance=1e-5)
    assert tread.solution.line_loads == []
    assert tread.pressure_power == pytest.approx(tread.dissipation, rel=1e-9)
    assert tread.solution.patch_length > bare.solution.patch_length
    assert tread.rolling_resistance > 0.0
    # and as c -> 0 it is the bare band's rolling contact
    thin = solve_rolling(A, H, K, M=10.0, D=5.0, tread_compliance=1e-11)
    assert thin.solution.load_parameter == pytest.approx(bare.solution.load_parameter, rel=1e-4)
