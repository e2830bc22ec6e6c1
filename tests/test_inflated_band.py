"""The inflated band (issue 8, point 1): the tension group S in the one band operator.

Linearised about the inflated state the band carries the hoop tension ``T = p_i b a``; the
static operator becomes ``zeta'''' + (2 - S) zeta'' + (1 - S + K) zeta`` with
``S = T a^2/(E I) = 12 p_i a^3/(E h^3)``, per mode ``(n^2 - 1)^2 + S (n^2 - 1) + K``.  Every form
of the operator is checked against that symbol, and the classical limits against their own
closed forms.
"""

from __future__ import annotations

import numpy as np
import pytest

from tireshell.band.operator import BandOperator, stability_margin
from tireshell.common.errors import ParameterError

CASES = [(336.0, 0.0), (336.0, 40.0), (50.0, -5.0), (1.0, 0.5), (1e4, 300.0)]


def expected_symbol(n, K, S):
    u = n * n - 1.0
    return u * u + S * u + K


@pytest.mark.parametrize(("K", "S"), CASES)
def test_every_form_has_the_inflated_symbol(K, S):
    op = BandOperator(K, S)
    n = np.arange(0, 12, dtype=float)
    np.testing.assert_allclose(op.symbol(n), expected_symbol(n, K, S), rtol=1e-14)
    # the derivative form on exp(i n theta): sum c_k (i n)^k
    c = op.derivative_coefficients
    on_mode = sum(ck * (1j * n) ** k for k, ck in enumerate(c))
    np.testing.assert_allclose(on_mode.real, expected_symbol(n, K, S), rtol=1e-13, atol=1e-9)
    assert c[1] == 0.0 and c[3] == 0.0
    assert c[2] == pytest.approx(2.0 - S) and c[0] == pytest.approx(1.0 - S + K)
    # spectral application to a Fourier mode
    theta = np.linspace(0.0, 2 * np.pi, 32, endpoint=False)  # few modes: little amplified rounding
    for m in (0, 1, 2, 5):
        applied = op.apply(np.cos(m * theta))
        np.testing.assert_allclose(
            applied,
            expected_symbol(m, K, S) * np.cos(m * theta),
            atol=1e-9 * (1.0 + abs(expected_symbol(m, K, S))),
        )


@pytest.mark.parametrize(("K", "S"), CASES)
def test_rigid_translation_ignores_the_tension(K, S):
    # n = 1: a rigid shift of the ring stretches nothing; only the foundation resists
    assert BandOperator(K, S).symbol(np.array([1.0]))[0] == pytest.approx(K, rel=1e-15)


@pytest.mark.parametrize(("K", "S"), CASES)
def test_green_function_with_tension_is_the_mode_sum(K, S):
    # the band under a unit line load: G(theta) = (1/2 pi) sum_n cos(n theta)/symbol(n)
    op = BandOperator(K, S)
    n = np.arange(1, 200001, dtype=float)
    for theta in (0.0, 0.3, 2.0):
        series = (
            1.0 / expected_symbol(0.0, K, S)
            + 2.0 * np.sum(np.cos(n * theta) / expected_symbol(n, K, S))
        ) / (2 * np.pi)
        assert op.green_function(theta) == pytest.approx(series, rel=1e-7, abs=1e-12)


def test_free_ring_buckles_in_n2_at_three_EI_over_a_cubed():
    # Levy's ring: an external pressure p buckles the free ring (K = 0) in n = 2 at
    # p = 3 E I/a^3 (per unit width); here T = -p a, S = T a^2/(E I) = -3
    E, h, a = 2e9, 0.01, 0.3
    EI = E * h**3 / 12.0
    p_cr = 3.0 * EI / a**3
    S = -p_cr * a * a**2 / EI
    assert S == pytest.approx(-3.0, rel=1e-14)
    assert float(stability_margin(0.0, S)) == pytest.approx(0.0, abs=1e-12)
    assert float(stability_margin(0.0, 0.99 * S)) > 0.0
    with pytest.raises(ParameterError, match="S = "):
        BandOperator(0.0, 1.01 * S)
    # on a foundation mode n buckles at S_n = -(u^2 + K)/u, u = n^2 - 1: the first to go is the
    # one with the least |S_n| (n = 3 for K = 30: -11.75, before n = 2 at -13)
    K = 30.0
    u = np.arange(2, 50) ** 2 - 1.0
    s_crit = np.max(-(u * u + K) / u)
    assert s_crit == pytest.approx(-11.75)
    assert float(stability_margin(K, s_crit)) == pytest.approx(0.0, abs=1e-9)
    assert float(stability_margin(K, s_crit + 1e-6)) > 0.0


def test_tension_beyond_the_breathing_stiffness_is_refused():
    # n = 0: 1 - S + K; a tension group S >= 1 + K leaves the breathing mode without stiffness
    with pytest.raises(ParameterError, match="S = "):
        BandOperator(10.0, 11.0)
    BandOperator(10.0, 10.9)  # just inside


@pytest.mark.parametrize("S", [float("nan"), float("inf")])
def test_non_finite_tension_is_refused(S):
    with pytest.raises(ParameterError, match="S"):
        BandOperator(336.0, S)


def test_difference_symbol_tends_to_the_symbol_at_second_order():
    op = BandOperator(336.0, 40.0)
    m = np.array([2.0, 5.0])
    errors = []
    for nodes in (256, 512, 1024):
        h = 2 * np.pi / nodes
        errors.append(np.abs(op.fd_symbol(nodes)[m.astype(int)] - expected_symbol(m, 336.0, 40.0)))
        assert h > 0
    rates = (
        np.log2(np.array(errors[0]) / np.array(errors[1])),
        np.log2(np.array(errors[1]) / np.array(errors[2])),
    )
    for rate in rates:
        np.testing.assert_allclose(rate, 2.0, atol=0.05)
