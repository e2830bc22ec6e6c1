"""Transient rolling (Eq. 9 in time, ``tireshell.dynamics.transient``) against closed forms,
the static and steady solvers, its energy identity and its order in dt."""

from __future__ import annotations

import numpy as np
import pytest

from tireshell.band.operator import BandOperator
from tireshell.common.errors import ParameterError
from tireshell.contact.solve import solve_contact
from tireshell.contact.surfaces import Cleat, FlatRoad
from tireshell.dynamics.steady import solve_rolling
from tireshell.dynamics.transient import (
    Scheme,
    TransientBand,
    moved_surface,
    run_transient,
    step_operator,
)

A, K, H = 0.3665, 336.0, 0.0254
OMEGA0 = 30.0  # rad/s: omega_1 = OMEGA0 sqrt(K), about 88 Hz


def test_the_step_operator_is_the_newmark_multiplier():
    # mu a + (gamma + G) v + L_V zeta = q with a = 4/dt^2 zeta + ..., v = 2/dt zeta + ...:
    # the multiplier of zeta_+ is Lhat_V + 4 mu/dt^2 + 2 gamma/dt - (2/dt) 2 mu Omega (i s_h)
    band = TransientBand(A, K, S=20.0, omega0=OMEGA0, gamma=0.02, speed=8.0)
    dt, nodes = 2e-4, 1024
    h = 2 * np.pi / nodes
    m = np.fft.rfftfreq(nodes, d=1.0 / nodes)
    steady = BandOperator(K, 20.0, band.M, band.D).fd_symbol(nodes)
    gyro = -2.0 * band.mu * band.spin * 1j * np.sin(m * h) / h
    expected = steady + 4 * band.mu / dt**2 + 2 * band.gamma / dt + 2.0 / dt * gyro
    assert np.allclose(step_operator(band, dt, Scheme(1.0)).fd_symbol(nodes), expected, rtol=1e-13)


def _free(n: int, dt: float, steps: int, nodes: int = 1024, rho: float = 1.0):
    """Mode ``cos(n theta)`` released from rest, the road out of reach, no damping."""
    band = TransientBand(A, K, omega0=OMEGA0)
    theta = 2 * np.pi * np.arange(nodes) / nodes
    start = 1e-3 * np.cos(n * theta)
    run = run_transient(
        band, FlatRoad(), -0.05, steps * dt, dt, nodes, start=start, scheme=Scheme(rho)
    )
    return band, run, theta


def test_a_free_mode_has_the_trapezoidal_frequency_and_keeps_its_energy():
    # the trapezoidal rule turns omega into (2/dt) arctan(omega dt/2) exactly and conserves
    # the energy of a linear system
    n, dt, nodes = 3, 2e-4, 1024
    _, run, theta = _free(n, dt, 400, nodes)
    symbol = float(BandOperator(K).fd_symbol(nodes)[n])
    omega = OMEGA0 * np.sqrt(symbol)
    numerical = 2.0 / dt * np.arctan(omega * dt / 2.0)
    amplitude = run.zeta @ np.cos(n * theta) * 2 / nodes
    assert np.allclose(amplitude, 1e-3 * np.cos(numerical * run.time), atol=1e-12)
    assert np.ptp(run.energy) < 1e-12 * run.energy[0]
    assert run.contact_nodes.max() == 0


@pytest.mark.parametrize("rho", [1.0, 0.8, 0.0])
def test_the_error_is_second_order_in_dt(rho):
    # against the exact cos(omega t) of the grid's mode: generalised alpha is second order
    # for every rho_inf (Chung and Hulbert 1993); the observed order must be 2 within 0.15
    n, nodes, T = 2, 2048, 0.02
    symbol = float(BandOperator(K).fd_symbol(nodes)[n])
    omega = OMEGA0 * np.sqrt(symbol)
    errors = []
    for dt in (4e-4, 2e-4, 1e-4):
        _, run, theta = _free(n, dt, round(T / dt), nodes, rho)
        amplitude = run.zeta[-1] @ np.cos(n * theta) * 2 / nodes
        errors.append(abs(amplitude - 1e-3 * np.cos(omega * run.time[-1])))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(np.abs(orders - 2.0) < 0.15), orders


def test_a_slow_press_gives_the_static_contact():
    # the axle lowered over 0.2 s (much slower than the band's 88 Hz and up), damped: the
    # load at the end is the static contact's at that deflection (the default rho_inf = 0.8
    # damps the nodes striking the road, which ring in the trapezoidal rule)
    band = TransientBand(A, K, omega0=OMEGA0, gamma=0.05)
    nodes = 2048
    static = solve_contact(A, H, K, method="discrete", nodes=nodes)
    run = run_transient(
        band, FlatRoad(), lambda t: H * min(t / 0.2, 1.0), 0.3, 1e-3, nodes,
        start=np.zeros(nodes),
    )  # fmt: skip
    assert run.vertical[0] == 0.0
    assert run.vertical[-1] == pytest.approx(static.load_parameter, rel=1e-3)


def test_rolling_from_rest_settles_to_steady_rolling():
    # released at speed from the static shape, the damped band settles on the steady
    # rolling solution (issue 10: loads within 0.5 %)
    band = TransientBand(A, K, omega0=OMEGA0, gamma=0.05, speed=10.0)
    nodes = 2048
    static = solve_contact(A, H, K, method="discrete", nodes=nodes)
    run = run_transient(band, FlatRoad(), H, 0.6, 1e-3, nodes, start=static.zeta)
    steady = solve_rolling(A, H, K, M=band.M, D=band.D, method="discrete", nodes=nodes)
    sol = steady.solution
    assert abs(run.vertical[0] / sol.load_parameter - 1) > 1e-3  # it did have to move
    assert run.vertical[-1] == pytest.approx(sol.load_parameter, rel=5e-3)
    assert run.horizontal[-1] == pytest.approx(sol.horizontal_load_parameter, rel=5e-3)
    assert run.horizontal[-1] < 0.0  # a resistance


def test_the_energy_identity_over_a_cleat():
    # E_end - E_0 = contact work - dissipation, exactly in the scheme (module docstring)
    band = TransientBand(A, K, omega0=OMEGA0, gamma=0.02, speed=11.0)
    cleat = Cleat(0.01, 0.02, position=0.08)
    run = run_transient(band, cleat, H, 0.03, 2e-4, 2048, scheme=Scheme(1.0))
    assert run.vertical.max() > 1.05 * run.vertical[0]  # it did hit the cleat
    balance = run.energy - run.energy[0] - (run.contact_work - run.dissipated)
    assert np.max(np.abs(balance)) < 1e-9 * run.energy[0]
    assert run.dissipated[-1] > 0.0


def test_without_damping_a_flat_road_keeps_the_energy():
    # c = 0, from the static shape at speed: the band rings on the flat road; the pressure
    # works only where the contact set changes, so the energy keeps to that work
    band = TransientBand(A, K, omega0=OMEGA0, speed=10.0)
    nodes = 2048
    static = solve_contact(A, H, K, method="discrete", nodes=nodes)
    run = run_transient(
        band, FlatRoad(), H, 0.05, 2e-4, nodes, start=static.zeta, scheme=Scheme(1.0)
    )
    assert np.ptp(run.vertical) > 1e-3 * run.vertical[0]  # it rings
    assert np.allclose(run.energy - run.energy[0], run.contact_work, atol=1e-12)
    assert np.max(np.abs(run.contact_work)) < 1e-3 * run.energy[0]


def test_the_road_moves_back_under_the_axle():
    assert moved_surface(Cleat(0.01, 0.02, position=0.5), 0.2).position == pytest.approx(0.3)
    assert isinstance(moved_surface(FlatRoad(), 3.0), FlatRoad)


def test_bad_input_is_named():
    band = TransientBand(A, K, omega0=OMEGA0)
    with pytest.raises(ParameterError, match="dt"):
        run_transient(band, FlatRoad(), H, 0.1, 0.0)
    with pytest.raises(ParameterError, match="duration"):
        run_transient(band, FlatRoad(), H, -1.0, 1e-3)
    with pytest.raises(ParameterError, match="speed"):
        fast = TransientBand(A, K, omega0=OMEGA0, speed=1e4)
        run_transient(fast, FlatRoad(), H, 0.1, 1e-3)


def test_observed_order_in_nodes_is_two_for_a_free_band():
    # a smooth shape released at speed, damped, the road out of reach: the difference forms
    # are second order in h, so zeta at the end converges at order 2 against a 16384-node run
    # (the same dt everywhere: the time error is common to all grids to leading order)
    band = TransientBand(A, K, omega0=OMEGA0, gamma=0.01, speed=10.0)
    shapes = {}
    for nodes in (512, 1024, 2048, 4096, 16384):
        theta = 2 * np.pi * np.arange(nodes) / nodes
        start = 1e-3 * np.exp(np.cos(theta)) * np.cos(3 * theta)
        run = run_transient(band, FlatRoad(), -0.05, 0.02, 2e-3, nodes, start=start, snapshots=1)
        shapes[nodes] = run.zeta[-1]
    reference = shapes.pop(16384)
    errors = [np.abs(z - reference[:: 16384 // z.size]).max() for z in shapes.values()]
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(np.abs(orders - 2.0) < 0.15), orders


def test_the_peak_load_over_a_round_cleat_converges_in_nodes():
    # with a tread layer (the contact of each node local) the peak vertical load over a
    # round cleat converges with the grid; the contact edges move node by node, so the
    # observed order scatters about 2: a fit over 1024..8192 against 16384 nodes, in [1.5, 3.5]
    band = TransientBand(A, K, omega0=OMEGA0, gamma=0.05, speed=10.0, tread_compliance=1e-5)
    cleat = Cleat(0.005, 0.02, position=0.05, shape="round")
    peaks = {
        nodes: run_transient(band, cleat, H, 0.01, 2e-4, nodes, snapshots=1).vertical.max()
        for nodes in (1024, 2048, 4096, 8192, 16384)
    }
    reference = peaks.pop(16384)
    sizes = np.array(list(peaks))
    errors = np.abs(np.array(list(peaks.values())) - reference)
    order = -np.polyfit(np.log(sizes), np.log(errors), 1)[0]
    assert 1.5 < order < 3.5, order
    assert errors[-1] < 1e-4 * reference


def test_a_spinning_report_mode_has_the_axle_frame_frequencies():
    # cos(3 theta) released at rest in the axle frame at 8 m/s, undamped, no contact: its
    # e^{3 i theta} coefficient is c+ e^{i l+ t} + c- e^{i l- t} with l+- the forward and
    # backward waves of axle_frame_frequencies (the continuous symbols: the grid and the
    # trapezoidal rule are O(h^2) and O(dt^2) off them)
    from tireshell.dynamics.transient import axle_frame_frequencies

    n, nodes, dt, speed = 3, 4096, 2e-5, 8.0
    band = TransientBand(A, K, omega0=OMEGA0, speed=speed)
    theta = 2 * np.pi * np.arange(nodes) / nodes
    run = run_transient(
        band, FlatRoad(), -0.05, 0.02, dt, nodes, start=1e-3 * np.cos(n * theta),
        scheme=Scheme(1.0), snapshots=1,
    )  # fmt: skip
    forward, backward = (2 * np.pi * f[0] for f in axle_frame_frequencies(band, [n]))
    lp, lm = forward, 2 * n * band.spin - forward  # the roots sum to 2 n Omega
    assert abs(abs(lm) - backward) < 1e-9 * forward
    cp, cm = np.linalg.solve([[1, 1], [lp, lm]], [0.5e-3, 0.0])
    t = run.time[-1]
    coefficient = np.sum(run.zeta[-1] * np.exp(-1j * n * theta)) / nodes
    expected = cp * np.exp(1j * lp * t) + cm * np.exp(1j * lm * t)
    assert abs(coefficient - expected) < 5e-4 * 0.5e-3


@pytest.mark.parametrize("rise", [0.004, -0.004])
def test_after_a_step_the_band_settles_to_the_rolling_load_at_the_new_level(rise):
    # a step up (down) of s: once rolled past it and damped out, the axle carries the steady
    # rolling load at the deflection H + s of the new level (an independent steady solve)
    from tireshell.contact.surfaces import Step
    from tireshell.dynamics.transient import start_axle_load

    band = TransientBand(A, K, omega0=OMEGA0, gamma=0.05, speed=10.0, tread_compliance=1e-5)
    run = run_transient(band, Step(rise, position=0.1, ramp=0.04), H, 0.4, 5e-4, 2048)
    expected = start_axle_load(band, FlatRoad(), H + rise, 2048)
    assert run.vertical[-1] == pytest.approx(expected, rel=5e-3)
    assert run.axle_vertical[-1] == pytest.approx(expected, rel=5e-3)
    assert abs(run.vertical[0] - start_axle_load(band, FlatRoad(), H, 2048)) < 1e-9 * expected
