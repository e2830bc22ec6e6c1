"""Equations (4)-(12): linearisation, rigid-body modes, the inextensional reduction."""

from __future__ import annotations

import numpy as np
import pytest

from tireshell._validation import ParameterError
from tireshell.equations import (
    BandFields,
    goodier_mcivor_first,
    goodier_mcivor_second,
    linear_shell,
    periodic_derivative,
    static_contact_operator,
    tire_band,
)

N = 64
THETA = 2 * np.pi * np.arange(N) / N


def fields(eps: float) -> BandFields:
    zeta = eps * (0.3 * np.cos(2 * THETA) + 0.2 * np.sin(3 * THETA) + 0.1 * np.cos(5 * THETA))
    psi = eps * (0.4 * np.sin(2 * THETA) - 0.25 * np.cos(3 * THETA) + 0.05 * np.sin(THETA))
    return BandFields.from_samples(zeta, psi)


def test_spectral_derivative_exact_on_trig_polynomials():
    f = np.sin(3 * THETA) + np.cos(7 * THETA)
    for order, expected in [
        (1, 3 * np.cos(3 * THETA) - 7 * np.sin(7 * THETA)),
        (4, 81 * np.sin(3 * THETA) + 2401 * np.cos(7 * THETA)),
    ]:
        assert np.allclose(periodic_derivative(f, order), expected, atol=1e-9)


@pytest.mark.parametrize("form", [goodier_mcivor_first, goodier_mcivor_second])
def test_nonlinear_forms_differ_from_linear_at_second_order(form):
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
    assert np.allclose(ratios, 4.0, rtol=0.05)


def test_forms_4_and_5_differ_only_in_their_quadratic_terms():
    f = fields(1e-2)
    r4, r5 = goodier_mcivor_first(f, 1e-3), goodier_mcivor_second(f, 1e-3)
    assert np.array_equal(r4[1], r5[1])  # (4b) and (5b) are the same equation
    # (4a) - (5a) = zeta^2 + psi'^2 - 2 zeta psi' = (psi' - zeta)^2, the squared membrane strain
    expected = (f.p1 - f.zeta) ** 2
    assert np.allclose(r4[0] - r5[0], expected, atol=1e-15)


def test_rigid_translation_strain_and_bending_free():
    eps = 1e-3
    f = BandFields.from_samples(eps * np.cos(THETA), eps * np.sin(THETA))
    r_a, r_b = linear_shell(f, 1e-3)
    assert np.abs(r_a).max() < 1e-15
    assert np.abs(r_b).max() < 1e-15


def test_inextensional_band_reduces_6a_to_9():
    zeta = 1e-3 * (np.cos(2 * THETA) + 0.5 * np.sin(4 * THETA))
    f = BandFields.from_samples(zeta)  # psi' = zeta, Eq. (7a)
    assert np.abs(f.membrane_strain()).max() < 1e-15
    pressure = 0.002 * np.cos(2 * THETA)
    r6, _ = linear_shell(f, 2e-4, pbar=pressure)
    r9 = tire_band(f, 2e-4, kbar=0.0, pbar=pressure)
    assert np.allclose(r6, r9, atol=1e-16)


@pytest.mark.parametrize("m", [0, 1, 2, 3, 6])
def test_static_operator_eigenvalues(m):
    # Eq. (12): cos(m theta) is an eigenfunction with eigenvalue (m^2 - 1)^2 + K
    K = 336.0
    out = static_contact_operator(np.cos(m * THETA), K)
    assert np.allclose(out, ((m * m - 1) ** 2 + K) * np.cos(m * THETA), atol=1e-8)


def test_tire_band_terms():
    zeta = 1e-3 * np.cos(2 * THETA)
    f = BandFields.from_samples(zeta)
    # static, no pressure: kbar zeta + alpha^2 * 9 zeta + spin (1 - zeta)
    r = tire_band(f, 1e-4, kbar=0.02, spin=1e-5)
    assert np.allclose(r, 0.02 * zeta + 1e-4 * 9 * zeta + 1e-5 * (1 - zeta), atol=1e-15)


def test_invalid_inputs():
    with pytest.raises(ParameterError, match="zeta"):
        BandFields.from_samples(np.ones(8))  # non-zero mean has no inextensional psi
    with pytest.raises(ParameterError, match="psi"):
        BandFields.from_samples(np.zeros(8), np.zeros(9))
    with pytest.raises(ParameterError, match="kbar"):
        tire_band(fields(1e-3), 1e-3, kbar=-1.0)
