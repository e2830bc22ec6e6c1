"""Load-deflection curves, vertical stiffness and calibration with the exact contact solution.

Point regime, by derivation: a line load ``P`` at ``theta = 0`` deflects the band by
``zeta = P G(theta)``; touching the level road at one point means ``zeta(0) = g(0) = H/a``, so
``F = P = (H/a)/G(0)`` is linear in ``H`` with ``dF/dH = 1/(a G(0))`` [1/m], and the force
``W = S F`` with ``S = b E h^3/(12 a^2)`` (a pressure ``p`` on the band of width ``b`` gives
``p b a dtheta`` per angle, and ``pbar/alpha^2 = 12 p a^3/(E h^3)``).  ``G(0)`` is taken from the
Fourier series ``(1/2 pi) sum_m 1/((m^2 - 1)^2 + K)``, independent of the closed form.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tireshell.band.operator import BandOperator
from tireshell.band.parameters import BandParameters
from tireshell.common.errors import ParameterError
from tireshell.contact.calibration import (
    calibrate_K_exact,
    exact_patch_length,
    fit_K_exact,
    fit_load_scale,
)
from tireshell.contact.loaddeflection import load_deflection
from tireshell.contact.surfaces import Drum

A = 0.35


def series_G0(K: float, terms: int = 200_000) -> float:
    """``G(0) = (1/2 pi) sum_n 1/Lhat(n)`` over all integers ``n``, from the operator's symbol."""
    m = np.arange(1, terms + 1, dtype=float)
    symbol = BandOperator(K).symbol
    return float((1.0 / symbol(0.0) + 2.0 * np.sum(1.0 / symbol(m))) / (2 * np.pi))


def point_limit(K: float) -> float:
    """Largest ``H/a`` of the flat-road point regime: ``P G''(0) = g''(0)`` (see test_operator)."""
    op = BandOperator(K)
    return 1.0 / (1.0 - float(op.green_function(0.0, 2) / op.green_function(0.0)))


# --------------------------------------------------------------------------------------------
# Curves and stiffness
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("surface", [None, Drum(1.0)], ids=["flat", "drum"])
@pytest.mark.parametrize("K", [100.0, 336.0, 1000.0])
def test_load_increases_and_stiffens_with_deflection(surface, K: float) -> None:
    h = np.linspace(0.002, 0.08, 40)
    curve = load_deflection(A, h, K, surface=surface)
    assert np.all(np.diff(curve.load_parameter) > 0.0)
    # the stiffness never falls (constant in the point regime, rising once a patch forms)
    assert np.all(np.diff(curve.stiffness_parameter) > -1e-9 * curve.stiffness_parameter.max())
    assert curve.stiffness_parameter[-1] > 1.2 * curve.stiffness_parameter[0]
    assert curve.regime[0] == "point" and curve.regime[-1] == "patch"
    assert np.all(curve.patch_length[np.array(curve.regime) == "point"] == 0.0)
    assert np.all(np.diff(curve.patch_length[np.array(curve.regime) == "patch"]) > 0.0)
    assert curve.radius == A and curve.K == K


@pytest.mark.parametrize("K", [30.0, 336.0, 3000.0])
def test_point_regime_is_linear_with_stiffness_one_over_a_G0(K: float) -> None:
    limit = point_limit(K) * A
    h = np.linspace(0.05, 0.95, 7) * limit
    curve = load_deflection(A, h, K)
    assert set(curve.regime) == {"point"}
    G0 = series_G0(K)
    np.testing.assert_allclose(curve.load_parameter, h / (A * G0), rtol=1e-10)
    np.testing.assert_allclose(curve.stiffness_parameter, 1.0 / (A * G0), rtol=1e-9)
    # in force units: W = S F, dW/dH = S/(a G(0))
    band = BandParameters(radius=A, width=0.2, thickness=0.01, modulus=1e8, foundation_modulus=1e5)
    S = band.load_scale
    np.testing.assert_allclose(curve.load(S), S * h / (A * G0), rtol=1e-10)
    np.testing.assert_allclose(curve.stiffness(S), S / (A * G0), rtol=1e-9)


def test_point_stiffness_tends_to_beam_on_elastic_foundation() -> None:
    # for large K, G(0) -> (1/2 pi) int dm/(m^4 + K) = 1/(2 sqrt(2) K^(3/4)): the stiffness of
    # a beam on an elastic foundation, 2 sqrt(2) K^(3/4)/a
    for K, tol in [(1e4, 6e-3), (1e6, 6e-4), (1e8, 6e-5)]:
        h = 0.5 * point_limit(K) * A
        curve = load_deflection(A, [0.5 * h, h], K)
        assert curve.regime == ["point", "point"]
        scaled = curve.stiffness_parameter[0] * A / K**0.75
        assert scaled == pytest.approx(2.0 * math.sqrt(2.0), rel=tol)


def test_load_scale_is_force_per_unit_dimensionless_load() -> None:
    # a uniform pressure p [Pa] on the band over an angle: force p b a per radian, and
    # q = pbar/alpha^2 per radian in the dimensionless problem, so S = p b a/q
    band = BandParameters(radius=A, width=0.2, thickness=0.01, modulus=1e8, foundation_modulus=1e5)
    p = 2.0e5
    q = float(band.pbar(p)) / band.alpha_squared
    assert band.load_scale == pytest.approx(p * 0.2 * A / q, rel=1e-12)
    assert band.load_scale == pytest.approx(0.2 * 1e8 * 0.01**3 / (12 * A**2), rel=1e-12)


def test_discrete_curve_agrees_with_exact() -> None:
    h = [0.01, 0.03, 0.05]
    exact = load_deflection(A, h, 336.0)
    disc = load_deflection(A, h, 336.0, method="discrete", nodes=4096)
    np.testing.assert_allclose(disc.load_parameter, exact.load_parameter, rtol=1e-4)
    assert disc.regime == exact.regime


def test_curve_rejects_bad_input() -> None:
    for bad, name in [
        ([0.02, 0.01], "deflections"),
        ([0.01, 0.01], "deflections"),
        ([-0.01, 0.01], "deflections"),
        ([0.01, A], "deflections"),
    ]:
        with pytest.raises(ParameterError) as info:
            load_deflection(A, bad, 336.0)
        assert info.value.name == name
    curve = load_deflection(A, [0.01, 0.02], 336.0)
    for scale in (0.0, -1.0):
        with pytest.raises(ParameterError) as info:
            curve.load(scale)
        assert info.value.name == "load_scale"
    with pytest.raises(ParameterError) as info:
        load_deflection(A, [0.01, 0.02], 0.0)
    assert info.value.name == "K"
    single = load_deflection(A, 0.02, 336.0)
    assert single.deflection.shape == (1,) and np.isnan(single.stiffness_parameter[0])


# --------------------------------------------------------------------------------------------
# K from patch lengths
# --------------------------------------------------------------------------------------------

H_FIT = np.array([0.02, 0.025, 0.03, 0.035, 0.04, 0.05])


@pytest.mark.parametrize(
    ("K", "surface"),
    [(150.0, None), (500.0, None), (2000.0, None), (150.0, Drum(1.5)), (500.0, Drum(1.5))],
    ids=["flat-150", "flat-500", "flat-2000", "drum-150", "drum-500"],
)
def test_fit_K_exact_recovers_K_without_noise(K: float, surface) -> None:
    h = np.linspace(1.5, 3.0, 6) * point_limit(K) * A
    lengths = [exact_patch_length(A, float(x), K, surface) for x in h]
    assert min(lengths) > 0.0  # all in the patch regime
    fit = fit_K_exact(A, h, lengths, surface=surface)
    assert fit.K == pytest.approx(K, rel=1e-6)
    assert fit.K_stderr < 1e-5 * K
    assert fit.rms_residual < 1e-8
    assert fit.n_points == h.size


def test_fit_K_exact_stiff_foundation_small_deflections() -> None:
    K = 5000.0
    h = np.linspace(1.5, 3.0, 6) * point_limit(K) * A  # 7-15 mm on a 350 mm band
    lengths = [exact_patch_length(A, float(x), K) for x in h]
    assert min(lengths) > 0.0
    assert max(exact_patch_length(A, float(x), 300.0) for x in h) == 0.0
    fit = fit_K_exact(A, h, lengths)
    assert fit.K == pytest.approx(K, rel=1e-4)


def test_fit_K_exact_with_noise_has_sensible_standard_error() -> None:
    K, noise = 400.0, 0.002
    clean = np.array([exact_patch_length(A, float(x), K) for x in H_FIT])
    rng = np.random.default_rng(11)
    fits = [
        fit_K_exact(A, H_FIT, clean + noise * rng.standard_normal(clean.size)) for _ in range(20)
    ]
    values = np.array([f.K for f in fits])
    errors = np.array([f.K_stderr for f in fits])
    spread = float(np.std(values, ddof=1))
    assert 0.5 < float(np.mean(errors)) / spread < 2.0
    assert abs(float(np.mean(values)) - K) < 3.0 * spread / math.sqrt(values.size) + 0.01 * K
    assert np.mean(np.abs(values - K) < 3.0 * errors) >= 0.9
    rms = np.array([f.rms_residual for f in fits])
    assert 0.5 * noise < float(np.mean(rms)) < 1.5 * noise


def test_calibrate_K_exact_single_pair() -> None:
    for K in (150.0, 336.0, 2000.0):
        length = exact_patch_length(A, 0.03, K)
        assert calibrate_K_exact(A, 0.03, length) == pytest.approx(K, rel=1e-8)
    # longer than the undeformed chord: no K can do it
    chord = 2.0 * math.sqrt(A**2 - (A - 0.03) ** 2)
    with pytest.raises(ParameterError) as info:
        calibrate_K_exact(A, 0.03, 1.01 * chord)
    assert info.value.name == "patch_length"


def test_fit_K_exact_rejects_bad_input() -> None:
    for args, name in [
        (([0.03], [0.05]), "deflections"),
        (([0.03, 0.04], [0.05]), "patch_lengths"),
        (([0.03, 0.04], [0.05, float("nan")]), "patch_lengths"),
        (([0.03, A], [0.05, 0.06]), "deflections"),
    ]:
        with pytest.raises(ParameterError) as info:
            fit_K_exact(A, *args)
        assert info.value.name == name


# --------------------------------------------------------------------------------------------
# Load scale (and K) from load-deflection data
# --------------------------------------------------------------------------------------------

H_LOAD = np.array([0.01, 0.015, 0.02, 0.025, 0.03, 0.035, 0.04, 0.05])


def test_fit_load_scale_recovers_band_properties() -> None:
    band = BandParameters(radius=A, width=0.2, thickness=0.01, modulus=1e8, foundation_modulus=1e5)
    loads = band.load_scale * load_deflection(A, H_LOAD, band.K).load_parameter
    known = fit_load_scale(A, H_LOAD, loads, K=band.K)
    assert known.load_scale == pytest.approx(band.load_scale, rel=1e-12)
    assert known.K == band.K and known.K_stderr == 0.0
    assert known.load_scale_stderr < 1e-9 * band.load_scale
    free = fit_load_scale(A, H_LOAD, loads)
    assert free.K == pytest.approx(band.K, rel=1e-6)
    assert free.load_scale == pytest.approx(band.load_scale, rel=1e-6)
    for fit in (known, free):
        assert fit.modulus_thickness_cubed(A, 0.2) == pytest.approx(1e8 * 0.01**3, rel=1e-6)
        assert fit.foundation_modulus(A, 0.2) == pytest.approx(1e5, rel=1e-6)


def test_fit_load_scale_on_a_drum() -> None:
    drum = Drum(1.0)
    loads = 300.0 * load_deflection(A, H_LOAD, 600.0, surface=drum).load_parameter
    fit = fit_load_scale(A, H_LOAD, loads, surface=drum)
    assert fit.K == pytest.approx(600.0, rel=1e-6)
    assert fit.load_scale == pytest.approx(300.0, rel=1e-6)


def test_fit_load_scale_known_K_with_noise_has_sensible_standard_error() -> None:
    K, S = 400.0, 250.0
    clean = S * load_deflection(A, H_LOAD, K).load_parameter
    sigma = 0.01 * float(clean.mean())
    rng = np.random.default_rng(5)
    fits = [
        fit_load_scale(A, H_LOAD, clean + sigma * rng.standard_normal(clean.size), K=K)
        for _ in range(40)
    ]
    values = np.array([f.load_scale for f in fits])
    errors = np.array([f.load_scale_stderr for f in fits])
    spread = float(np.std(values, ddof=1))
    assert 0.6 < float(np.mean(errors)) / spread < 1.6
    assert abs(float(np.mean(values)) - S) < 4.0 * spread / math.sqrt(values.size)
    rms = np.array([f.rms_residual for f in fits])
    assert 0.6 * sigma < float(np.mean(rms)) < 1.2 * sigma


def _linearised_errors(fit, h: np.ndarray, loads: np.ndarray) -> np.ndarray:
    """Standard errors of (S, K) from the Jacobian of ``W = S F(H; K)`` at the fit."""

    def F(k: float) -> np.ndarray:
        return load_deflection(A, h, k).load_parameter

    dk = 1e-4 * fit.K
    jac = np.column_stack([F(fit.K), fit.load_scale * (F(fit.K + dk) - F(fit.K - dk)) / (2.0 * dk)])
    residual = fit.load_scale * F(fit.K) - loads
    variance = float(residual @ residual) / (h.size - 2)
    return np.sqrt(np.diag(variance * np.linalg.inv(jac.T @ jac)))


def _noisy_free_fit():
    clean = 250.0 * load_deflection(A, H_LOAD, 400.0).load_parameter
    rng = np.random.default_rng(3)
    loads = clean + 0.01 * float(clean.mean()) * rng.standard_normal(clean.size)
    return fit_load_scale(A, H_LOAD, loads), loads


def test_fit_load_scale_free_K_standard_error_of_K() -> None:
    fit, loads = _noisy_free_fit()
    _, k_err = _linearised_errors(fit, H_LOAD, loads)
    assert fit.K_stderr == pytest.approx(k_err, rel=0.05)
    assert abs(fit.K - 400.0) < 3.0 * fit.K_stderr


def test_fit_load_scale_free_K_standard_errors_match_the_spread_of_repeated_fits() -> None:
    # Monte Carlo, independent of the covariance formula: the standard errors reported with K
    # free must match the scatter of S and K over repeated noisy measurements of one band
    K, S = 400.0, 250.0
    clean = S * load_deflection(A, H_LOAD, K).load_parameter
    sigma = 0.01 * float(clean.mean())
    rng = np.random.default_rng(7)
    fits = [
        fit_load_scale(A, H_LOAD, clean + sigma * rng.standard_normal(clean.size))
        for _ in range(16)
    ]
    for values, errors, truth in (
        (np.array([f.load_scale for f in fits]), np.array([f.load_scale_stderr for f in fits]), S),
        (np.array([f.K for f in fits]), np.array([f.K_stderr for f in fits]), K),
    ):
        spread = float(np.std(values, ddof=1))
        assert 0.5 < float(np.mean(errors)) / spread < 2.0
        assert abs(float(np.mean(values)) - truth) < 4.0 * spread / math.sqrt(values.size)
    # S and K are correlated: with K free the error of S is far larger than with K known
    known = fit_load_scale(A, H_LOAD, clean + sigma * rng.standard_normal(clean.size), K=K)
    assert float(np.mean([f.load_scale_stderr for f in fits])) > 1.5 * known.load_scale_stderr


def test_fit_load_scale_rejects_bad_input() -> None:
    cases: list[tuple[tuple, dict, str]] = [
        (([0.01], [10.0]), {}, "deflections"),
        (([0.01, 0.02], [10.0]), {}, "loads"),
        (([0.01, 0.02], [10.0, float("inf")]), {}, "loads"),
        (([0.01, 0.02], [10.0, 20.0]), {}, "deflections"),  # K free needs three points
        (([0.01, 0.02], [10.0, 20.0]), {"K": -1.0}, "K"),
    ]
    for (h, w), kwargs, name in cases:
        with pytest.raises(ParameterError) as info:
            fit_load_scale(A, h, w, **kwargs)
        assert info.value.name == name


def test_default_surface_is_the_limit_of_a_large_drum() -> None:
    # the default (flat road) against an independent surface: a drum of radius R has the same
    # g(0) = H/a, so the same point contact, and adds about x^2/(2 R a) to the gap over a
    # patch of half-length x ~ sqrt(2 a H): the patch solution departs by O(a/R), first order
    h = [0.002, 0.01, 0.03]
    flat = load_deflection(A, h, 336.0)
    assert flat.regime == ["point", "point", "patch"]
    misfit = []
    for radius in (1e2, 1e4):
        drum = load_deflection(A, h, 336.0, surface=Drum(radius))
        assert drum.regime == flat.regime
        np.testing.assert_allclose(drum.load_parameter[:2], flat.load_parameter[:2], rtol=1e-12)
        load = abs(drum.load_parameter[2] / flat.load_parameter[2] - 1.0)
        length = abs(drum.patch_length[2] / flat.patch_length[2] - 1.0)
        assert 0.0 < load < 5.0 * A / radius and 0.0 < length < 5.0 * A / radius
        misfit.append((load, length))
    # a hundred times the drum radius, a hundredth of the departure
    np.testing.assert_allclose(np.divide(*misfit), 100.0, rtol=0.05)


def test_fit_load_scale_rejects_unidentifiable_K() -> None:
    # all loads in the point regime: F = (H/a)/G(0) is linear in H, K cannot be separated
    h = np.array([0.001, 0.002, 0.003, 0.004])
    w = 50.0 * load_deflection(A, h, 3000.0).load_parameter
    assert all(r == "point" for r in load_deflection(A, h, 3000.0).regime)
    with pytest.raises(ParameterError, match="loads"):
        fit_load_scale(A, h, w)


def test_fit_load_scale_unsorted_repeated_and_negative() -> None:
    h = np.array([0.03, 0.01, 0.02, 0.02, 0.04])
    w = (
        80.0
        * load_deflection(A, np.unique(h), 400.0).load_parameter[
            np.unique(h, return_inverse=True)[1]
        ]
    )
    fit = fit_load_scale(A, h, w, K=400.0)
    assert fit.load_scale == pytest.approx(80.0, rel=1e-10)
    with pytest.raises(ParameterError, match="loads"):
        fit_load_scale(A, h, -w, K=400.0)
    with pytest.raises(ParameterError, match="width"):
        fit.foundation_modulus(A, 0.0)
