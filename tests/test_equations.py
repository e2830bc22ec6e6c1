"""Equations (4)-(12): linearisation, rigid-body modes, ring vibration, the static band.

The references are independent of the residuals: second-order excess of the nonlinear forms,
the rigid translation, the classical vibration of a free ring (Hoppe's inextensional
frequencies and the extensional ones), Newton's law for a band element in dimensional units,
the load balance of the band, and two independent solutions of Eq. (12): the closed-form Green's
function superposed over the load, and the finite-difference solution, each with its
convergence rate.
"""

from __future__ import annotations

import numpy as np
import pytest

from tireshell.band.equations import (
    BandFields,
    goodier_mcivor_first,
    goodier_mcivor_second,
    linear_shell,
    periodic_derivative,
    static_band,
    tire_band,
)
from tireshell.band.operator import BandOperator
from tireshell.band.parameters import BandParameters
from tireshell.common.errors import ParameterError

N = 64
THETA = 2 * np.pi * np.arange(N) / N


def grid(nodes: int) -> np.ndarray:
    return 2.0 * np.pi * np.arange(nodes) / nodes


def fields(eps: float) -> BandFields:
    zeta = eps * (0.3 * np.cos(2 * THETA) + 0.2 * np.sin(3 * THETA) + 0.1 * np.cos(5 * THETA))
    psi = eps * (0.4 * np.sin(2 * THETA) - 0.25 * np.cos(3 * THETA) + 0.05 * np.sin(THETA))
    return BandFields.from_samples(zeta, psi)


def smooth_load(theta: np.ndarray) -> np.ndarray:
    """A smooth, not band-limited pressure ``q`` on the circle."""
    return np.exp(np.cos(theta)) + 0.3 * np.sin(2.0 * theta) / (2.0 + np.cos(theta))


def test_spectral_derivative_exact_on_trig_polynomials() -> None:
    f = np.sin(3 * THETA) + np.cos(7 * THETA)
    for order, expected in [
        (0, f),
        (1, 3 * np.cos(3 * THETA) - 7 * np.sin(7 * THETA)),
        (2, -9 * np.sin(3 * THETA) - 49 * np.cos(7 * THETA)),
        (4, 81 * np.sin(3 * THETA) + 2401 * np.cos(7 * THETA)),
    ]:
        # exact up to the rounding of the samples, amplified by at most (N/2)^order
        atol = 1e-14 * (N / 2) ** order * np.abs(f).max()
        np.testing.assert_allclose(periodic_derivative(f, order), expected, rtol=0, atol=atol)


def test_spectral_derivative_converges_on_a_smooth_function() -> None:
    # d/dtheta exp(cos) = -sin exp(cos): spectral accuracy, to rounding at 32 nodes
    theta = grid(32)
    got = periodic_derivative(np.exp(np.cos(theta)), 1)
    np.testing.assert_allclose(got, -np.sin(theta) * np.exp(np.cos(theta)), rtol=0, atol=1e-13)


# --------------------------------------------------------------------------------------------
# Eqs. (4)-(7): the shell equations
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("form", [goodier_mcivor_first, goodier_mcivor_second])
def test_nonlinear_forms_differ_from_linear_at_second_order(form) -> None:
    # halving the amplitude must divide the nonlinear excess by four
    excess = []
    for eps in (1e-2, 5e-3, 2.5e-3):
        f = fields(eps)
        nonlinear = form(f, 1e-3, pbar=0.01 * np.cos(THETA))
        linear = linear_shell(f, 1e-3, pbar=0.01 * np.cos(THETA))
        excess.append(
            max(np.abs(nonlinear[0] - linear[0]).max(), np.abs(nonlinear[1] - linear[1]).max())
        )
    ratios = np.array(excess[:-1]) / np.array(excess[1:])
    np.testing.assert_allclose(ratios, 4.0, rtol=0.05)


def test_forms_4_and_5_differ_only_in_their_quadratic_terms() -> None:
    f = fields(1e-2)
    r4, r5 = goodier_mcivor_first(f, 1e-3), goodier_mcivor_second(f, 1e-3)
    np.testing.assert_array_equal(r4[1], r5[1])  # (4b) and (5b) are the same equation
    # (4a) - (5a) = zeta^2 + psi'^2 - 2 zeta psi' = (psi' - zeta)^2, the squared membrane strain
    expected = (f.p1 - f.zeta) ** 2
    np.testing.assert_allclose(r4[0] - r5[0], expected, rtol=0, atol=1e-15)


def test_rigid_translation_strain_and_bending_free() -> None:
    eps = 1e-3
    f = BandFields.from_samples(eps * np.cos(THETA), eps * np.sin(THETA))
    assert np.abs(f.membrane_strain()).max() < 1e-15
    # to the rounding of a spectral fourth derivative, eps (N/2)^4 |zeta|
    assert np.abs(f.bending()).max() < 1e-15 * (N / 2) ** 4 * eps
    for r in linear_shell(f, 1e-3):
        assert np.abs(r).max() < 1e-15


def test_inextensional_band_reduces_6a_to_9() -> None:
    zeta = 1e-3 * (np.cos(2 * THETA) + 0.5 * np.sin(4 * THETA))
    f = BandFields.from_samples(zeta)  # psi' = zeta, Eq. (7a)
    assert np.abs(f.membrane_strain()).max() < 1e-15
    pressure = 0.002 * np.cos(2 * THETA)
    r6, _ = linear_shell(f, 2e-4, pbar=pressure)
    r9 = tire_band(f, 2e-4, kbar=0.0, pbar=pressure)
    np.testing.assert_allclose(r6, r9, rtol=0, atol=1e-16)


def ring_stiffness(n: int, alpha2: float) -> np.ndarray:
    """The 2 x 2 static part of Eqs. (6a)-(6b) on ``zeta = A cos(n theta)``, ``psi = B sin``."""
    c, s = np.cos(n * THETA), np.sin(n * THETA)
    columns = []
    for zeta, psi in ((c, 0 * c), (0 * c, s)):
        r_a, r_b = linear_shell(BandFields.from_samples(zeta, psi), alpha2)
        columns.append([r_a @ c / (c @ c), r_b @ s / (s @ s)])
        # the mode is an eigenfunction: no other Fourier content
        scale = 1e-15 * (N / 2) ** 4
        np.testing.assert_allclose(r_a, columns[-1][0] * c, rtol=0, atol=scale)
        np.testing.assert_allclose(r_b, columns[-1][1] * s, rtol=0, atol=scale)
    return np.array(columns).T


@pytest.mark.parametrize("n", [2, 3, 4, 6])
@pytest.mark.parametrize("alpha2", [1e-4, 1e-6])
def test_free_ring_vibration_hoppe_and_extensional(n: int, alpha2: float) -> None:
    """Eq. (6) for a free ring, ``zeta_tt = -omega^2 zeta``, ``psi_tt = -omega^2 psi``.

    The classical thin ring (Hoppe 1871; Love, *Treatise*, Sec. 294) has per mode ``n`` an
    inextensional flexural frequency ``omega^2 = alpha^2 n^2 (n^2 - 1)^2/(n^2 + 1)`` (in units of
    ``E/(rho a^2)``, i.e. per ``tau``) and an extensional one ``omega^2 = n^2 + 1``; the
    thin-ring corrections are of relative order ``alpha^2`` (the coupling of the two modes).
    """
    stiffness = ring_stiffness(n, alpha2)
    low, high = np.sort(np.linalg.eigvals(stiffness).real)
    hoppe = alpha2 * n**2 * (n**2 - 1) ** 2 / (n**2 + 1)
    assert low == pytest.approx(hoppe, rel=alpha2)
    assert high == pytest.approx(n**2 + 1.0, rel=alpha2)
    # the flexural frequency is set by the bending: it scales with alpha^2
    low_thinner = np.sort(np.linalg.eigvals(ring_stiffness(n, alpha2 / 4)).real)[0]
    assert low / low_thinner == pytest.approx(4.0, rel=alpha2)


def test_free_ring_rigid_translation_and_breathing() -> None:
    alpha2 = 1e-4
    # n = 1: a rigid translation has no stiffness; the other mode is extensional, omega^2 = 2
    low, high = np.sort(np.linalg.eigvals(ring_stiffness(1, alpha2)).real)
    assert abs(low) < 1e-12
    assert high == pytest.approx(2.0, rel=1e-12)
    # n = 0: the breathing mode, omega = sqrt(E/rho)/a to within the bending term alpha^2
    zeta = np.full(N, 1e-3)
    r_a, r_b = linear_shell(BandFields.from_samples(zeta, 0 * zeta), alpha2, zeta_tt=-zeta)
    np.testing.assert_allclose(r_a, alpha2 * zeta, rtol=1e-12)
    assert np.abs(r_b).max() < 1e-18


# --------------------------------------------------------------------------------------------
# Eq. (9): the tire band, term by term from a band element in dimensional units
# --------------------------------------------------------------------------------------------


def test_tire_band_is_newtons_law_for_a_band_element() -> None:
    """Eq. (9) divided by ``E h/a`` is Newton's law for a band element in SI units.

    Per unit area of the band, with ``w = a zeta`` inward and ``t`` in seconds, the inward
    pressure ``p`` balances the inertia ``rho h a zeta_dd``, the damping pressure
    ``c zeta_d`` (the report's ``-c dzeta/dt`` on the band), the foundation ``k zeta``, the ring
    bending ``D/a^4 (w'''' + 2 w'' + w)`` with ``D = E h^3/12`` (the band operator without
    foundation, ``BandOperator(0)``) and the centrifugal pressure ``rho h omega^2 r`` at the
    deformed radius ``r = a (1 - zeta)``.  With ``tau = t/T`` and ``T = a sqrt(rho/E)``:
    ``zeta_tau = T zeta_d``, ``zeta_tautau = T^2 zeta_dd``.  Each term is checked alone by
    leaving it out.
    """
    a, b, h, e, k, rho, c = 0.33, 0.18, 0.009, 2.5e8, 1.2e5, 1150.0, 4.0e4
    omega = 60.0  # [rad/s]
    band = BandParameters(
        radius=a, width=b, thickness=h, modulus=e, foundation_modulus=k, density=rho, damping=c
    )
    zeta = 1e-3 * (np.cos(2 * THETA) + 0.4 * np.sin(3 * THETA) - 0.2 * np.cos(5 * THETA))
    zeta_d = 0.3 * np.sin(2 * THETA)  # d zeta/dt [1/s]
    zeta_dd = 25.0 * np.cos(4 * THETA)  # [1/s^2]
    f = BandFields.from_samples(zeta)
    pressures = {
        "zeta_tt": rho * h * a * zeta_dd,
        "damping": c * zeta_d,
        "foundation": k * zeta,
        "bending": e * h**3 / 12.0 / a**4 * a * BandOperator(0.0).apply(zeta),
        "spin": rho * h * omega**2 * a * (1.0 - zeta),
    }
    T = band.time_scale
    terms = {
        "zeta_t": T * zeta_d,
        "zeta_tt": T**2 * zeta_dd,
        "damping": band.damping_parameter,
        "spin": rho * a**2 * omega**2 / e,
    }
    total = band.pbar(sum(pressures.values()))
    residual = tire_band(f, band.alpha_squared, band.kbar, pbar=total, **terms)
    scale = np.abs(total).max()
    assert np.abs(residual).max() < 1e-12 * scale
    for drop in ("zeta_tt", "damping", "spin"):
        off = tire_band(f, band.alpha_squared, band.kbar, pbar=total, **{**terms, drop: 0.0})
        expected = -np.asarray(band.pbar(pressures[drop]))
        assert np.abs(expected).max() > 1e-3 * scale  # the term matters
        np.testing.assert_allclose(off, expected, rtol=0, atol=1e-12 * scale)
    # the foundation and the bending: kbar and alpha^2 split the stiffness the same way
    no_foundation = tire_band(f, band.alpha_squared, 0.0, pbar=total, **terms)
    np.testing.assert_allclose(
        no_foundation, -band.pbar(pressures["foundation"]), rtol=0, atol=1e-12 * scale
    )


@pytest.mark.parametrize("K", [3.0, 336.0])
def test_static_tire_band_is_alpha2_times_eq12(K: float) -> None:
    """Eq. (12) is Eq. (10) (static Eq. 9) divided by alpha^2, with K = kbar/alpha^2."""
    alpha2 = 2.5e-4
    zeta = 1e-3 * (np.cos(2 * THETA) + 0.5 * np.sin(4 * THETA) + 0.1 * np.cos(THETA))
    q = 0.7 * smooth_load(THETA)
    r9 = tire_band(BandFields.from_samples(zeta), alpha2, K * alpha2, alpha2 * q)
    r12 = static_band(zeta, K, q)
    np.testing.assert_allclose(r9, alpha2 * r12, rtol=1e-13, atol=1e-16)


# --------------------------------------------------------------------------------------------
# Eq. (12): the static band, against independent solutions
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("K", [3.0, 336.0, 1.0e4])
def test_static_band_vanishes_on_the_green_function_superposition(K: float) -> None:
    """``zeta = int G(theta - phi) q(phi) dphi`` (the closed-form Green's function) solves (12).

    The trapezoidal convolution misses the unit jump of ``G'''`` by ``h^4/720 q`` (the
    Euler-Maclaurin term), so the residual falls as ``h^4``.
    """
    op = BandOperator(K)
    errors = []
    for nodes in (32, 64, 128):
        theta = grid(nodes)
        h = 2.0 * np.pi / nodes
        q = smooth_load(theta)
        zeta = h * op.green_function(theta[:, None] - theta[None, :]) @ q
        residual = static_band(zeta, K, q)
        errors.append(np.abs(residual).max() / np.abs(q).max())
    rates = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(np.abs(rates - 4.0) < 0.1), rates
    # and the residual is the Euler-Maclaurin term, L[h^4/720 q]
    predicted = h**4 / 720.0 * op.apply(q)
    assert np.abs(residual - predicted).max() < 0.05 * np.abs(residual).max()


@pytest.mark.parametrize("K", [3.0, 336.0, 1.0e4])
def test_static_band_vanishes_on_the_difference_solution_at_second_order(K: float) -> None:
    """The solution of the second-order difference form satisfies (12) up to ``O(h^2)``."""
    op = BandOperator(K)
    errors = []
    for nodes in (64, 128, 256, 512):
        q = smooth_load(grid(nodes))
        errors.append(np.abs(static_band(op.fd_solve(q), K, q)).max() / np.abs(q).max())
    rates = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(np.abs(rates - 2.0) < 0.1), rates


def test_static_band_rigid_translation_is_held_by_the_foundation() -> None:
    # cos and sin are rigid translations (no strain, no bending, above): q = K zeta
    for K in (3.0, 336.0):
        for zeta in (np.cos(THETA), np.sin(THETA), 0.3 * np.cos(THETA + 1.0)):
            residual = static_band(zeta, K, K * zeta)
            # to the rounding of the spectral fourth derivative, eps (N/2)^4
            np.testing.assert_allclose(residual, 0.0, rtol=0, atol=1e-15 * (K + (N / 2) ** 4))


@pytest.mark.parametrize("K", [0.5, 336.0])
def test_static_band_load_balance(K: float) -> None:
    """The bending of the ring is self-equilibrated: the net load ``int q (cos, sin)`` that holds
    any shape equals the foundation's ``K int zeta (cos, sin)``."""
    rng = np.random.default_rng(3)
    spectrum = (rng.standard_normal(N // 2 + 1) + 1j * rng.standard_normal(N // 2 + 1)) / (
        1.0 + np.arange(N // 2 + 1) ** 4
    )
    zeta = np.fft.irfft(spectrum, n=N)
    q = static_band(zeta, K)  # with no load the residual is the pressure that holds zeta
    h = 2.0 * np.pi / N
    for mode in (np.cos(THETA), np.sin(THETA)):
        assert h * q @ mode == pytest.approx(K * h * zeta @ mode, rel=1e-12)


def test_invalid_inputs() -> None:
    with pytest.raises(ParameterError, match="zeta") as info:
        BandFields.from_samples(np.ones(8))  # non-zero mean has no inextensional psi
    assert info.value.name == "zeta"
    with pytest.raises(ParameterError, match="psi") as info:
        BandFields.from_samples(np.zeros(8), np.zeros(9))
    assert info.value.name == "psi"
    for call, name in (
        (lambda: tire_band(fields(1e-3), 1e-3, kbar=-1.0), "kbar"),
        (lambda: tire_band(fields(1e-3), 0.0, kbar=1.0), "alpha2"),
        (lambda: tire_band(fields(1e-3), 1e-3, kbar=1.0, damping=-1.0), "damping"),
        (lambda: tire_band(fields(1e-3), 1e-3, kbar=1.0, spin=-1.0), "spin"),
        (lambda: static_band(np.zeros(8), 0.0), "K"),
        (lambda: static_band(np.array([0.0, np.nan]), 3.0), "zeta"),
        (lambda: periodic_derivative(np.zeros(8), -1), "order"),
    ):
        with pytest.raises(ParameterError) as info:
            call()
        assert info.value.name == name
