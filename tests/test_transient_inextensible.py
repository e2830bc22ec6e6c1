"""The inextensible band in time: its modes convected at the spin (the exact dispersion of the
grid), the modal frequencies of dynamics.modes, its energy, its standing-wave speed, and a
slow press against an independent dense solve of its static contact."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import nnls

from tireshell.band.operator import BandOperator
from tireshell.common.errors import ParameterError
from tireshell.contact.grid import grid
from tireshell.contact.surfaces import FlatRoad
from tireshell.dynamics.modes import natural_frequencies
from tireshell.dynamics.speed import critical_speed
from tireshell.dynamics.transient import Scheme, TransientBand, run_transient

A, K, KT, H = 0.3665, 336.0, 40.0, 0.0254
OMEGA0 = 30.0


def _grid_symbols(nodes: int, n: int):
    h = 2 * np.pi / nodes
    m2 = (4 / h**2) * np.sin(n * h / 2) ** 2
    P = float(BandOperator(K).fd_symbol(nodes)[n])
    return m2, np.sin(n * h) / h, P + KT / m2, (1 + 1 / m2) / OMEGA0**2


def test_a_spinning_mode_is_two_waves_of_the_grid_dispersion():
    # zeta = W cos(n theta) released at rest in the axle frame, the road out of reach, no
    # damping: Z_n(t) = c+ exp(i l+ t) + c- exp(i l- t), l the roots of
    # mass (-l^2 + 2 s_h Omega l - m_h^2 Omega^2) + P_t = 0 (the grid's symbols), to the
    # trapezoidal rule's O(dt^2) phase error, l -> (2/dt) arctan(l dt/2)
    n, nodes, dt, speed = 3, 2048, 1e-4, 8.0
    band = TransientBand(A, K, omega0=OMEGA0, speed=speed, model="inextensible", K_t=KT)
    theta = grid(nodes)
    run = run_transient(
        band, FlatRoad(), -0.05, 0.02, dt, nodes, start=1e-3 * np.cos(n * theta),
        scheme=Scheme(1.0),
    )  # fmt: skip
    m2, s, stiffness, mass = _grid_symbols(nodes, n)
    spin = speed / A
    lp, lm = np.roots([-mass, 2 * mass * s * spin, stiffness - mass * m2 * spin**2])
    # from rest: c+ + c- = W, c+ l+ + c- l- = 0 (for the e^{+i n theta} coefficient; the
    # trapezoidal rule's velocity of a mode is i l times it, its phase per step 2 arctan(l dt/2))
    cp, cm = np.linalg.solve([[1, 1], [lp, lm]], [0.5e-3, 0.0])
    t = run.time[-1]
    coefficient = np.sum(run.zeta[-1] * np.exp(-1j * n * theta)) / nodes
    phase = [2 / dt * np.arctan(root * dt / 2) * t for root in (lp, lm)]
    expected = cp * np.exp(1j * phase[0]) + cm * np.exp(1j * phase[1])
    assert abs(coefficient - expected) < 1e-9 * 0.5e-3
    assert np.ptp(run.energy) < 1e-11 * run.energy[0]  # gyroscopic: no work


def test_its_modes_are_those_of_dynamics_modes():
    # at rest, the mode's frequency on a fine grid tends to the inextensible natural
    # frequency of modes.py: (n^2 P_n + K_t)/(n^2 + 1), here within the O(h^2) of the grid
    band = TransientBand.of_band(
        A, 0.00762, 2.07e8, 1100.0, K, model="inextensible", tangential_modulus=3e4
    )
    nodes, dt = 4096, 1e-4
    theta = grid(nodes)
    for n in (1, 2, 4):
        run = run_transient(
            band, FlatRoad(), -0.05, 0.1, dt, nodes, start=1e-3 * np.cos(n * theta),
            scheme=Scheme(1.0),
        )  # fmt: skip
        amplitude = run.zeta @ np.cos(n * theta) * 2 / nodes
        crossings = np.flatnonzero((amplitude[:-1] > 0) & (amplitude[1:] <= 0))
        step = run.time[1] - run.time[0]
        times = (
            run.time[crossings]
            + amplitude[crossings] / (amplitude[crossings] - amplitude[crossings + 1]) * step
        )
        measured = (times.size - 1) / (times[-1] - times[0])
        expected = natural_frequencies(
            n, radius=A, thickness=0.00762, modulus=2.07e8, density=1100.0, K=K,
            tangential_modulus=3e4, model="inextensible",
        )  # fmt: skip
        assert measured == pytest.approx(float(expected), rel=2e-4), n


def test_above_its_standing_wave_speed_it_is_refused():
    dims = {"radius": A, "thickness": 0.00762, "modulus": 2.07e8, "density": 1100.0, "K": K}
    wave = critical_speed(**dims, tangential_modulus=3e4, model="inextensible")
    for factor, refused in ((0.98, False), (1.02, True)):
        band = TransientBand.of_band(
            A, 0.00762, 2.07e8, 1100.0, K, model="inextensible", tangential_modulus=3e4,
            speed=factor * float(wave.speed),
        )  # fmt: skip
        if refused:
            with pytest.raises(ParameterError, match="speed"):
                run_transient(band, FlatRoad(), -0.05, 1e-3, 1e-4, 4096)
        else:
            run_transient(band, FlatRoad(), -0.05, 1e-3, 1e-4, 4096)


def test_a_slow_press_gives_the_static_contact_of_an_independent_dense_solve():
    # the inextensible band pressed slowly (damped) onto a flat road against the static LCP
    # solved by NNLS on the compliance of its static symbol (m = 0 held: no mean deflection)
    nodes = 1024
    band = TransientBand(A, K, omega0=OMEGA0, gamma=0.05, model="inextensible", K_t=KT)
    run = run_transient(
        band, FlatRoad(), lambda t: H * min(t / 0.2, 1.0), 0.3, 1e-3, nodes,
        start=np.zeros(nodes),
    )  # fmt: skip
    h = 2 * np.pi / nodes
    m = np.arange(nodes // 2 + 1)
    m2 = (4 / h**2) * np.sin(m * h / 2) ** 2
    symbol = np.asarray(BandOperator(K).fd_symbol(nodes), dtype=float).copy()
    symbol[1:] += KT / m2[1:]
    compliance = np.zeros(m.size)
    compliance[1:] = 1.0 / (h * symbol[1:])
    column = np.fft.irfft(compliance, n=nodes)
    g = FlatRoad().gap_values(A, H, grid(nodes))
    candidates = np.flatnonzero(np.isfinite(g) & (g > -0.02))
    block = column[np.subtract.outer(candidates, candidates) % nodes]
    r = np.linalg.cholesky(block).T
    forces, _ = nnls(r, np.linalg.solve(r.T, g[candidates]), maxiter=20 * candidates.size)
    assert run.vertical[-1] == pytest.approx(float(forces @ np.cos(grid(nodes)[candidates])),
                                             rel=1e-3)  # fmt: skip
    assert abs(np.mean(run.zeta[-1])) < 1e-12  # inextensible: the mean deflection stays 0
