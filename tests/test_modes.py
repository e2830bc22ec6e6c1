"""Vibration modes and the standing-wave speed, :mod:`tireshell.dynamics`.

Checked against things derived here independently of the library: Hoppe's free ring; the rigid
translation and rotation of the ring from its total mass, moment of inertia and the foundation
stiffness integrated over the circle; the extensible ring (radial and tangential motion, membrane
and bending energy) whose lower branch tends to the inextensible model as the band gets thin;
the beam on an elastic foundation under a moving load as the radius grows; and a brute-force scan
of the phase speeds of the modes.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import eigh

from tireshell.common.errors import ParameterError
from tireshell.dynamics.modes import damping_ratio, modal_stiffness, natural_frequencies
from tireshell.dynamics.speed import critical_speed, critical_speed_parameter

BAND = {"radius": 0.3, "thickness": 0.008, "modulus": 2.0e8, "density": 1100.0}
WIDTH = 0.18  # any width: per unit width the results do not depend on it


def hz(omega_squared: float) -> float:
    return float(np.sqrt(omega_squared) / (2 * np.pi))


@pytest.mark.parametrize("n", [2, 3, 4, 7, 12])
def test_free_ring_is_hoppe(n: int) -> None:
    a, h, e, rho = (BAND[k] for k in ("radius", "thickness", "modulus", "density"))
    inertia, area = WIDTH * h**3 / 12, WIDTH * h
    hoppe = e * inertia / (rho * area * a**4) * n**2 * (n**2 - 1) ** 2 / (n**2 + 1)
    f = natural_frequencies(n, K=0.0, model="inextensible", **BAND)
    assert float(f) == pytest.approx(hz(hoppe), rel=1e-12)


def test_rigid_translation_and_rotation() -> None:
    k, kt = 2.5e5, 6.0e4  # pressures per unit zeta and psi: k/a, kt/a per metre
    a, h, rho = BAND["radius"], BAND["thickness"], BAND["density"]
    theta = np.linspace(0.0, 2 * np.pi, 4001)[:-1]
    dtheta = theta[1] - theta[0]
    mass = rho * h * WIDTH * 2 * np.pi * a
    # translation x: radial displacement cos, tangential -sin, on springs k/a and kt/a per m^2
    push = np.sum((k / a) * np.cos(theta) ** 2 + (kt / a) * np.sin(theta) ** 2) * a * WIDTH
    torsion = np.sum((kt / a) * a**2 * np.ones_like(theta)) * a * WIDTH
    f = natural_frequencies(
        [0, 1], foundation_modulus=k, tangential_modulus=kt, model="inextensible", **BAND
    )
    assert f[1] == pytest.approx(hz(push * dtheta / mass), rel=1e-10)
    assert f[0] == pytest.approx(hz(torsion * dtheta / (mass * a**2)), rel=1e-10)
    # the report model: radial inertia only, the translation on k alone
    f_report = natural_frequencies(1, foundation_modulus=k, **BAND)
    assert float(f_report) == pytest.approx(hz(k / (a * rho * h)), rel=1e-12)


def extensible_ring_lower(n: int, a: float, h: float, e: float, rho: float, k: float, kt: float):
    """Lower natural frequency [Hz] of the extensible ring on radial and tangential springs.

    Per unit width, w = W cos(n theta) outward, v = V sin(n theta): membrane strain
    (v' + w)/a, change of curvature (v' - w'')/a^2, springs k/a and kt/a per unit area.
    """
    ea, ei = e * h, e * h**3 / 12
    strain = np.array([1.0, n]) / a  # coefficients of (W, V)
    bend = np.array([n**2, n]) / a**2
    stiff = ea * np.outer(strain, strain) + ei * np.outer(bend, bend) + np.diag([k, kt]) / a
    mass = rho * h * np.eye(2)
    return hz(eigh(stiff, mass, eigvals_only=True)[0])


@pytest.mark.parametrize("n", [1, 2, 3, 5])
def test_inextensible_is_the_thin_limit_of_the_extensible_ring(n: int) -> None:
    # k scaled with h^3 keeps K fixed (here 1.2e4), while the membrane stiffness E h/a
    # grows against bending and foundation as h^-2: the error falls a hundredfold
    a, e, rho, k, kt = 0.3, 2.0e8, 1100.0, 2.0e2, 5.0e1
    for h, tol in ((3e-4, 2e-3), (3e-5, 2e-5)):
        band = {"radius": a, "thickness": h, "modulus": e, "density": rho}
        f = natural_frequencies(
            n,
            foundation_modulus=k * (h / 3e-4) ** 3,
            tangential_modulus=kt * (h / 3e-4) ** 3,
            model="inextensible",
            **band,
        )
        exact = extensible_ring_lower(n, a, h, e, rho, k * (h / 3e-4) ** 3, kt * (h / 3e-4) ** 3)
        assert float(f) == pytest.approx(exact, rel=tol)


def test_external_pressure_buckles_n2_at_3EI_over_a3() -> None:
    # S = -3 is an external pressure 3 E I/a^3 on the free ring: the n = 2 mode loses its
    # stiffness there (the operator refuses S = -3 itself), in both models
    for model in ("report", "inextensible"):
        lam = modal_stiffness([2, 3], 0.0, -3.0 + 1e-9, model=model)
        assert lam[0] == pytest.approx(0.0, abs=1e-8)
        assert lam[1] > 1.0
    with pytest.raises(ParameterError, match="S"):
        modal_stiffness(2, 0.0, -3.0)


def test_vectorised_over_a_million_pairs() -> None:
    rng = np.random.default_rng(1)
    K = rng.uniform(0.0, 2000.0, size=(10_000, 1))
    S = rng.uniform(0.0, 1.0, size=(10_000, 1)) * (K + 1.0)  # stable: S < 1 + K
    n = np.arange(100)
    lam = modal_stiffness(n, K, S, 0.5 * K, model="inextensible")
    assert lam.shape == (10_000, 100)
    i, j = 1234, 17
    assert lam[i, j] == pytest.approx(
        float(modal_stiffness(j, K[i, 0], S[i, 0], 0.5 * K[i, 0], model="inextensible"))
    )


def phase_speed_scan(model: str, **band: float) -> tuple[float, int]:
    """The lowest speed at which a mode stands still in the road frame, by brute force."""
    n = np.arange(0, 3000)
    f = natural_frequencies(n, model=model, **band)
    a = band["radius"]
    omega = 2 * np.pi * f
    if model == "report":  # radial inertia with the centrifugal softening of Eq. (9)
        speeds = a * omega / np.sqrt(n**2 + 1.0)
    else:  # the phase speed a omega_n/n of the travelling mode
        speeds = np.where(n == 0, np.inf, a * omega / np.maximum(n, 1))
    return float(speeds.min()), int(np.argmin(speeds))


@pytest.mark.parametrize("model", ["report", "inextensible"])
@pytest.mark.parametrize("k, p, kt", [(2.5e5, 0.0, 0.0), (4.0e5, 2.2e5, 3e4), (5.0, 0.0, 0.0)])
def test_critical_speed_against_a_direct_scan(model: str, k: float, p: float, kt: float) -> None:
    if model == "report":
        kt = 0.0
    band = dict(BAND, foundation_modulus=k, pressure=p, tangential_modulus=kt)
    wave = critical_speed(model=model, **band)
    speed, order = phase_speed_scan(model, **band)
    assert float(wave.speed) == pytest.approx(speed, rel=1e-12)
    assert int(wave.order) == order
    # n = 0 (the report model with a strong tension, 1 + K - S < K/2) is a uniform divergence
    length = np.inf if order == 0 else 2 * np.pi * BAND["radius"] / order
    assert float(wave.wavelength) == pytest.approx(length)


@pytest.mark.parametrize("model", ["report", "inextensible"])
def test_large_radius_is_the_beam_on_a_foundation(model: str) -> None:
    # per unit length of the band: m = rho b h, E I = E b h^3/12, T = p_i b a, k_l = k b/a
    h, e, rho, b = 0.01, 1.0e8, 1000.0, 0.2
    k_l, p_i = 1.0e6, 1.0e4  # foundation [Pa/m], inflation [Pa]
    beam = None
    for a in (20.0, 80.0):
        m, ei, tension = rho * b * h, e * b * h**3 / 12, p_i * b * a
        beam = np.sqrt((tension + 2 * np.sqrt(k_l * b * ei)) / m)
        wave = critical_speed(
            radius=a,
            thickness=h,
            modulus=e,
            density=rho,
            foundation_modulus=k_l * a,
            pressure=p_i,
            model=model,
        )
        assert float(wave.speed) == pytest.approx(beam, rel=2e-4 * (20.0 / a) ** 2)
        # the wave number of the beam's critical wave, (k_l/EI)^(1/4) per metre
        assert float(wave.order) / a == pytest.approx((k_l * b / ei) ** 0.25, rel=0.01)
    assert beam is not None


def test_critical_speed_vectorised_matches_scalar() -> None:
    K = np.array([0.0, 3.0, 336.0, 5.0e4])
    S = np.array([0.0, 3.5, 50.0, 0.0])
    value, order = critical_speed_parameter(K, S, model="report")
    for i in range(4):
        v, o = critical_speed_parameter(K[i], S[i], model="report")
        n = np.arange(0, 200)
        brute = (((n**2 - 1.0) ** 2 + S[i] * (n**2 - 1.0) + K[i]) / (n**2 + 1.0)).min()
        assert value[i] == v == pytest.approx(brute, rel=1e-14) and order[i] == o


def test_damping_ratio_of_a_single_degree_of_freedom() -> None:
    # report model, n = 1: m w'' + c w'/a + (k/a) w = 0 per unit area, m = rho h
    k, c = 2.5e5, 800.0
    a, h, e, rho = (BAND[x] for x in ("radius", "thickness", "modulus", "density"))
    omega = 2 * np.pi * float(natural_frequencies(1, foundation_modulus=k, **BAND))
    tau_omega = omega * a * np.sqrt(rho / e)
    ratio = damping_ratio(1, thickness=h, modulus=e, density=rho, damping=c, omega=tau_omega)
    assert float(ratio) == pytest.approx((c / a) / (2 * np.sqrt((k / a) * rho * h)), rel=1e-12)


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: natural_frequencies(2, K=1.0, **dict(BAND, density=-1.0)), "density"),
        (lambda: natural_frequencies(2, K=1.0, model="rolling", **BAND), "model"),
        (lambda: natural_frequencies(1.5, K=1.0, **BAND), "n"),
        (lambda: natural_frequencies(-1, K=1.0, **BAND), "n"),
        (lambda: natural_frequencies(2, K=1.0, pressure=-1.0, **BAND), "pressure"),
        (lambda: natural_frequencies(2, **BAND), "K"),
        (lambda: natural_frequencies(2, K=1.0, tangential_modulus=1.0, **BAND), "K_t"),
        (
            lambda: damping_ratio(
                2, thickness=0.01, modulus=1e8, density=1e3, damping=-1.0, omega=1.0
            ),
            "damping",
        ),
        (lambda: critical_speed(K=1.0, model="rotating", **BAND), "model"),
    ],
)
def test_bad_input_is_named(call, name: str) -> None:
    with pytest.raises(ParameterError) as info:
        call()
    assert info.value.name == name
