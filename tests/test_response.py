"""Frequency response, :mod:`tireshell.dynamics.response`.

Checked against things that do not go through the modal sum: the static Green's function of
the band operator (closed form by residues) and, for the undamped report model below its first
resonance, the same closed form with the foundation softened by the inertia; the
single-degree-of-freedom transmissibilities built from :func:`natural_frequencies`; the
momentum balance of the band (hub force = applied force + band mass x acceleration); the power
balance (power put in = power dissipated in the dampers, Parseval on a grid of angles); the
half-power bandwidth against :func:`damping_ratio`; reciprocity between the two inputs;
symmetry; and convergence of the truncated sum.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar

from tireshell.band.groups import alpha_squared, foundation_ratio, load_scale, time_scale
from tireshell.band.operator import BandOperator
from tireshell.common.errors import ParameterError
from tireshell.dynamics.modes import damping_ratio, modal_stiffness, natural_frequencies
from tireshell.dynamics.response import frequency_response, modal_receptance

A, H, B, E, RHO = 0.316, 0.01, 0.19, 1.5e8, 1100.0
BAND = {"radius": A, "thickness": H, "modulus": E, "density": RHO}
K_FOUND, KT, P, C = 6.0e5, 1.5e5, 2.2e5, 300.0
MASS = 2 * np.pi * A * B * H * RHO
SCALE = load_scale(A, B, thickness=H, modulus=E)
# the grid of the balances: more angles than twice the orders kept, so that the sums over it are
# the integrals of the (truncated) series exactly; both balances hold mode by mode, so they
# hold for the truncated series too
ANGLES = 2 * np.pi * np.arange(4096) / 4096
COARSE = 1e-6  # rtol of the modal sum in the balances (orders well below 2048)


def response(f, *, model="report", kt=0.0, **kw):
    kw = {"pressure": P, **({} if "K" in kw else {"foundation_modulus": K_FOUND}), **kw}
    return frequency_response(f, width=B, model=model, tangential_modulus=kt, **BAND, **kw)


def modal_mass(model: str) -> float:
    """The band mass moving with the n = 1 mode: radial inertia only sees half of it."""
    return MASS / 2 if model == "report" else MASS


MODELS = [("report", 0.0), ("inextensible", 0.0), ("inextensible", KT)]


def test_static_point_receptance_is_the_greens_function_scaled_to_si() -> None:
    theta = np.array([0.0, 0.4, 1.5, np.pi])
    K = float(foundation_ratio(A, H, E, K_FOUND))
    S = 12 * P * A**3 / (E * H**3)
    green = BandOperator(K, S).green_function(theta)  # zeta per unit F; F = F0/load_scale
    r = response(0.0, angle=theta, damping=C)
    close = {"rtol": 0.0, "atol": 1e-8 * abs(r.band[0, 0])}  # rtol of the sum of |terms|
    assert np.allclose(r.band[0], A * green / SCALE, **close)
    assert r.truncation <= 1e-9
    # the inextensible ring cannot breathe: the n = 0 term 1/(2 pi P_0) is missing
    r = response(0.0, angle=theta, model="inextensible")
    breathing = 1.0 / (2 * np.pi * (1.0 - S + K))
    assert np.allclose(r.band[0], A * (green - breathing) / SCALE, **close)


def test_undamped_report_band_below_resonance_is_the_softened_greens_function() -> None:
    # P_n - Omega^2/alpha^2: the operator of Eq. (12) with K -> K - Omega^2/alpha^2 (stable
    # while 1 - S + K - Omega^2/alpha^2 > 0: below the n = 1 resonance without pressure)
    theta = np.array([0.0, 0.7, np.pi])
    K = float(foundation_ratio(A, H, E, K_FOUND))
    for p, fractions in ((0.0, (0.3, 0.9, 0.99)), (P, (0.3,))):
        S = 12 * p * A**3 / (E * H**3)
        f1 = float(natural_frequencies(1, foundation_modulus=K_FOUND, pressure=p, **BAND))
        for f in np.array(fractions) * f1:
            omega = 2 * np.pi * f * float(time_scale(A, E, RHO))
            softened = K - omega**2 / float(alpha_squared(A, H))
            green = BandOperator(softened, S).green_function(theta)
            r = response(f, angle=theta, pressure=p)
            close = {"rtol": 0.0, "atol": 1e-8 * abs(r.band[0, 0])}
            assert np.allclose(r.band[0].real, A * green / SCALE, **close)
            assert np.all(r.band.imag == 0.0)


@pytest.mark.parametrize(("model", "kt"), MODELS)
def test_undamped_n1_is_a_single_degree_of_freedom(model: str, kt: float) -> None:
    f1 = float(natural_frequencies(1, model=model, foundation_modulus=K_FOUND,
                                   tangential_modulus=kt, pressure=P, **BAND))  # fmt: skip
    f = np.array([0.2, 0.7, 1.3, 3.0]) * f1
    w, w1 = 2 * np.pi * f, 2 * np.pi * f1
    sdof = w1**2 / (w1**2 - w**2)
    force = response(f, model=model, kt=kt)
    assert np.allclose(force.hub_force, sdof, rtol=1e-10)  # force transmissibility
    shaken = response(f, model=model, kt=kt, excitation="displacement", angle=[0.0, 1.0])
    assert np.allclose(shaken.band[:, 0], sdof, rtol=1e-10)  # motion transmissibility
    assert np.allclose(shaken.band[:, 1], sdof * np.cos(1.0), rtol=1e-10)
    # the hub carries the inertia of the band that follows it
    assert np.allclose(shaken.hub_force, modal_mass(model) * w**2 * sdof, rtol=1e-10)


@pytest.mark.parametrize(("model", "kt"), MODELS)
@pytest.mark.parametrize("excitation", ["force", "displacement"])
def test_momentum_balance_of_the_band(model: str, kt: float, excitation: str) -> None:
    # M X'' = F0 + (foundation on the band) = F0 - F_hub, X the band's mean displacement along
    # the input; radially (1/2 pi) int w cos, and as much again tangentially when inextensible
    f = np.array([20.0, 51.0, 140.0])
    r = response(f, model=model, kt=kt, damping=C, excitation=excitation, angle=ANGLES, rtol=COARSE)
    assert r.orders < ANGLES.size // 2
    share = 1.0 if model == "report" else 2.0
    x = share * np.mean(r.band * np.cos(ANGLES), axis=1)
    applied = 1.0 if excitation == "force" else 0.0
    assert np.allclose(r.hub_force, applied + MASS * (2 * np.pi * f) ** 2 * x, rtol=1e-11)


@pytest.mark.parametrize(("model", "kt"), MODELS)
@pytest.mark.parametrize("excitation", ["force", "displacement"])
def test_power_put_in_is_the_power_dissipated(model: str, kt: float, excitation: str) -> None:
    f = np.array([15.0, 52.0, 90.0, 260.0])
    w = 2 * np.pi * f
    r = response(f, model=model, kt=kt, damping=C, excitation=excitation, angle=ANGLES, rtol=COARSE)
    assert r.orders < ANGLES.size // 2
    if excitation == "force":  # unit force at theta = 0 moving with the band there
        put_in = 0.5 * np.real(np.conj(1j * w * r.band[:, 0]))
        relative = r.band  # [m/N]; the hub does not move
    else:  # the hub, driven by -F_hub, moving at i w per metre
        put_in = 0.5 * np.real(-r.hub_force * np.conj(1j * w))
        relative = r.band - np.cos(ANGLES)  # radial motion of the band against the hub
    # the dampers: pressure c d(zeta)/dt on velocity a d(zeta)/dt over b a d(theta)
    dissipated = 0.5 * C * w**2 * B * 2 * np.pi * np.mean(np.abs(relative) ** 2, axis=1)
    assert np.allclose(put_in, dissipated, rtol=1e-11)
    assert np.all(put_in > 0)


def test_resonance_peaks_at_the_natural_frequencies() -> None:
    # a soft foundation separates the modes; light damping puts each peak on f_n
    band = {"K": 20.0, "damping": 0.2, "pressure": 0.0}  # damping ratios 5e-4 to 5e-5
    fn = natural_frequencies([2, 3, 4, 6], K=20.0, **BAND)
    for f_n in fn:
        peak = minimize_scalar(
            lambda f: -abs(response(f, **band).band[0, 0]),
            bounds=(0.99 * f_n, 1.01 * f_n),
            method="bounded",
            options={"xatol": 1e-7 * f_n},
        )
        assert peak.x == pytest.approx(f_n, rel=1e-5)


@pytest.mark.parametrize("model", ["report", "inextensible"])
@pytest.mark.parametrize("n", [1, 2, 5])
def test_half_power_bandwidth_is_twice_the_damping_ratio(model: str, n: int) -> None:
    K, a2 = 30.0, 1e-4
    w_n = float(np.sqrt(a2 * modal_stiffness(n, K, model=model)))
    cbar = 0.05 * w_n  # a damping ratio of 0.0125 to 0.025
    zeta = float(damping_ratio(n, thickness=1.0, modulus=1.0, density=1.0, damping=cbar,
                               omega=w_n, model=model))  # fmt: skip
    mag = lambda w: abs(complex(modal_receptance(n, w, K, alpha2=a2, cbar=cbar, model=model)))  # noqa: E731
    top = -minimize_scalar(lambda w: -mag(w), bounds=(0.9 * w_n, 1.1 * w_n), method="bounded",
                           options={"xatol": 1e-12}).fun  # fmt: skip
    half = lambda w: mag(w) - top / np.sqrt(2)  # noqa: E731
    low, high = brentq(half, 0.9 * w_n, w_n), brentq(half, w_n, 1.1 * w_n)
    assert 0.01 < zeta < 0.1
    assert (high - low) / w_n == pytest.approx(2 * zeta, rel=zeta)  # exact to O(zeta^2)


def test_point_receptance_half_power_of_an_isolated_mode() -> None:
    band = {"K": 20.0, "damping": 10.0, "pressure": 0.0}
    f3 = float(natural_frequencies(3, K=20.0, **BAND))
    omega3 = 2 * np.pi * f3 * float(time_scale(A, E, RHO))
    zeta = float(damping_ratio(3, thickness=H, modulus=E, density=RHO, damping=10.0,
                               omega=omega3))  # fmt: skip
    mag = lambda f: abs(response(f, **band).band[0, 0])  # noqa: E731
    top = -minimize_scalar(lambda f: -mag(f), bounds=(0.95 * f3, 1.05 * f3), method="bounded",
                           options={"xatol": 1e-7 * f3}).fun  # fmt: skip
    half = lambda f: mag(f) - top / np.sqrt(2)  # noqa: E731
    low, high = brentq(half, 0.9 * f3, f3), brentq(half, f3, 1.1 * f3)
    assert 0.005 < zeta < 0.05
    assert (high - low) / f3 == pytest.approx(2 * zeta, rel=0.03)  # the other modes' share


def test_reciprocity_of_the_two_inputs() -> None:
    # the band's motion at the load point per unit hub motion (band free) equals the hub force
    # per unit load at that point (hub fixed), at every frequency and with damping
    f = np.geomspace(5.0, 400.0, 30)
    for model, kt in MODELS:
        force = response(f, model=model, kt=kt, damping=C)
        shaken = response(f, model=model, kt=kt, damping=C, excitation="displacement")
        assert np.allclose(force.hub_force, shaken.band[:, 0], rtol=1e-12)


def test_symmetry_and_periodicity_in_the_angle() -> None:
    theta = np.array([0.3, 1.1, 2.9])
    both = np.concatenate([theta, -theta, theta + 2 * np.pi])
    r = response([30.0, 120.0], damping=C, model="inextensible", kt=KT, angle=both)
    assert np.allclose(r.band[:, :3], r.band[:, 3:6], rtol=1e-12)
    assert np.allclose(r.band[:, :3], r.band[:, 6:], rtol=1e-12)


def test_truncation_converges_within_its_bound() -> None:
    f = [0.0, 300.0]
    coarse = response(f, damping=C, rtol=1e-5)
    fine = response(f, damping=C, rtol=1e-12)
    assert coarse.orders < fine.orders and coarse.truncation <= 1e-5 >= fine.truncation * 1e7
    # at rest every term is positive, so the bound is relative to the value itself
    assert abs(coarse.band[0, 0] - fine.band[0, 0]) <= coarse.truncation * abs(fine.band[0, 0])


def test_the_hub_input_excites_n1_alone_and_the_band_follows_at_rest() -> None:
    r = response([0.0, 10.0], excitation="displacement", damping=C, angle=[0.0, np.pi / 2])
    assert r.orders == 1 and r.truncation == 0.0
    assert r.band[0, 0] == pytest.approx(1.0) and abs(r.band[0, 1]) < 1e-16
    assert r.hub_force[0] == 0.0
    assert (r.band_unit, r.hub_unit) == ("m/m", "N/m")


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"frequency": -1.0}, "frequency"),
        ({"frequency": np.nan}, "frequency"),
        ({"excitation": "velocity"}, "excitation"),
        ({"model": "rotating"}, "model"),
        ({"damping": -1.0}, "damping"),
        ({"kt": 1e4}, "tangential_modulus"),
        ({"width": -0.1}, "width"),
        ({"rtol": 0.5}, "rtol"),
        ({"angle": np.inf}, "angle"),
        ({"density": [1.0, 2.0]}, "density"),
        ({"foundation_modulus": None, "K": 0.0, "frequency": 0.0}, "frequency"),  # free, at rest
    ],
)
def test_bad_input_is_named(kwargs: dict, name: str) -> None:
    kwargs = dict(kwargs)
    f = kwargs.pop("frequency", 10.0)
    band = {**BAND, "density": kwargs.pop("density", RHO)}
    kw = {"foundation_modulus": K_FOUND, "width": B, **kwargs}
    if "kt" in kw:
        kw["tangential_modulus"] = kw.pop("kt")
    with pytest.raises(ParameterError) as info:
        frequency_response(f, **band, **kw)
    assert info.value.name == name


def test_modal_receptance_refuses_an_undamped_resonance() -> None:
    with pytest.raises(ParameterError) as info:
        modal_receptance(1, 0.0, 0.0, alpha2=1e-4)
    assert info.value.name == "omega"
    assert complex(modal_receptance(0, 0.0, 0.0, alpha2=1e-4, model="inextensible")) == 0.0
