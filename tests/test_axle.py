"""The axle of a transient run: a shaken hub against the frequency response, a quarter car's
wheel hop against the tire's static stiffness, equilibrium kept, and the scheme's own step."""

from __future__ import annotations

import numpy as np
import pytest

from tireshell.band.groups import load_scale
from tireshell.common.errors import ParameterError
from tireshell.contact.solve import solve_contact
from tireshell.contact.surfaces import FlatRoad
from tireshell.dynamics.axle import GRAVITY, QuarterCar
from tireshell.dynamics.response import frequency_response
from tireshell.dynamics.scheme import Scheme
from tireshell.dynamics.transient import TransientBand, run_transient

A, K, H = 0.3665, 336.0, 0.0254
BAND = {"radius": A, "thickness": 0.00762, "modulus": 2.07e8, "density": 1100.0}


def test_a_shaken_hub_carries_the_frequency_response_force():
    # the hub moved down by u0 sin(w t), the road out of reach: after the start decays, the
    # hub force is the displacement frequency response of dynamics.response (modal, exact in
    # time), to the scheme's O(dt^2): the band's inertia in the moving axle frame, the
    # foundation's force on the hub
    c, width, f, u0 = 3000.0, 0.1778, 12.0, 1e-3
    band = TransientBand.of_band(**BAND, K=K, damping=c)
    scale = float(load_scale(A, width, thickness=BAND["thickness"], modulus=BAND["modulus"]))
    w = 2 * np.pi * f
    reference = frequency_response(
        [f], **BAND, width=width, K=K, damping=c, excitation="displacement"
    )
    expected = abs(reference.hub_force[0]) * u0
    errors = []
    for dt in (1e-3, 5e-4):
        run = run_transient(
            band, FlatRoad(), lambda t: -0.05 + u0 * np.sin(w * t), 1.0, dt, 2048, snapshots=1
        )
        keep = run.time > 0.6
        t, force = run.time[keep], run.axle_vertical[keep] * scale
        basis = np.column_stack([np.sin(w * t), np.cos(w * t), np.ones_like(t)])
        coef = np.linalg.lstsq(basis, force, rcond=None)[0]
        errors.append(abs(np.hypot(coef[0], coef[1]) / expected - 1.0))
    assert errors[0] < 1e-3
    assert 3.0 < errors[0] / errors[1] < 5.0  # second order in dt


def _hop(weight_ratio: float, omega0: float):
    nodes, scale = 1024, 10.0
    loads = [
        solve_contact(A, x, K, method="discrete", nodes=nodes).load_parameter * scale
        for x in (H - 1e-5, H, H + 1e-5)
    ]
    stiffness = (loads[2] - loads[0]) / 2e-5  # the tire's static vertical stiffness [N/m]
    mass = weight_ratio * loads[1] / GRAVITY
    band = TransientBand(A, K, omega0=omega0)
    run = run_transient(
        band, FlatRoad(), H, 1.0, 1e-3, nodes, axle=QuarterCar(0.0, mass),
        load_scale=scale, snapshots=1,
    )  # fmt: skip
    return run, stiffness, mass, loads[1]


def test_a_quarter_car_at_its_weight_stays_at_rest():
    run, *_ = _hop(1.0, 30.0)
    assert np.ptp(run.deflection) < 1e-12


def test_the_wheel_hop_is_the_tire_stiffness_on_the_axle_mass():
    # a light band (its modes near 900 Hz and up): the axle released 0.2 % heavier than the
    # tire's load oscillates at sqrt(k_t/m_u) about the deflection where they balance, k_t the
    # static contact's stiffness (an independent solver)
    run, stiffness, mass, load = _hop(1.002, 300.0)
    y = run.deflection - 0.5 * (run.deflection.max() + run.deflection.min())
    up = np.flatnonzero((y[:-1] < 0.0) & (y[1:] >= 0.0))
    crossings = run.time[up] - y[up] * (run.time[up + 1] - run.time[up]) / (y[up + 1] - y[up])
    frequency = (crossings.size - 1) / (crossings[-1] - crossings[0])
    assert frequency == pytest.approx(np.sqrt(stiffness / mass) / (2 * np.pi), rel=5e-4)
    assert np.ptp(run.deflection) == pytest.approx(2 * 0.002 * load / stiffness, rel=1e-3)


def test_the_scheme_step_is_second_order():
    # y'' + y = 0 from y = 1: the error at t = 1 falls 4x per halving
    m, c, k = np.eye(1), np.zeros((1, 1)), np.eye(1)
    errors = []
    for steps in (20, 40, 80):
        dt = 1.0 / steps
        y, v, a = np.ones(1), np.zeros(1), -np.ones(1)
        for _ in range(steps):
            y, v, a = Scheme(0.8).step((m, c, k), y, v, a, np.zeros(1), np.zeros(1), dt)
        errors.append(abs(y[0] - np.cos(1.0)))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(np.abs(orders - 2.0) < 0.1), orders


def test_bad_axle_input_is_named():
    band = TransientBand(A, K, omega0=30.0)
    with pytest.raises(ParameterError, match="unsprung_mass"):
        QuarterCar(10.0, 0.0)
    with pytest.raises(ParameterError, match="load_scale"):
        run_transient(band, FlatRoad(), H, 0.01, 1e-3, 1024, axle=QuarterCar(0.0, 10.0))
    with pytest.raises(ParameterError, match="height"):
        run_transient(
            band, FlatRoad(), lambda t: H, 0.01, 1e-3, 1024, axle=QuarterCar(0.0, 10.0),
            load_scale=1.0,
        )  # fmt: skip
