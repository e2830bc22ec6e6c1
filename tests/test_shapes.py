"""Mode shapes, :mod:`tireshell.dynamics.shapes`.

Checked against geometry and energy computed here from the shapes alone: the length of the
deformed midsurface (inextensible to first order), the rigid translation and rotation as
displacement vectors, orthogonality under each model's mass, and the Rayleigh quotient of each
shape from the bending, tension and foundation energies (derivatives by FFT), which must be
the modal stiffness of :mod:`tireshell.dynamics.modes`.
"""

from __future__ import annotations

import numpy as np
import pytest

from tireshell.common.errors import ParameterError
from tireshell.dynamics.modes import modal_stiffness
from tireshell.dynamics.shapes import SHAPE_MODELS, displacement_vector, mode_shape

NODES = 256
THETA = 2 * np.pi * np.arange(NODES) / NODES


def derivative(values: np.ndarray, order: int = 1) -> np.ndarray:
    m = np.fft.rfftfreq(NODES, d=1.0 / NODES)
    return np.fft.irfft(np.fft.rfft(values) * (1j * m) ** order, n=NODES)


def mean(values: np.ndarray) -> float:
    return float(np.mean(values))


@pytest.mark.parametrize("model", ["inextensible", "rotating"])
@pytest.mark.parametrize("n", range(7))
def test_inextensible_shapes_keep_the_midsurface_length(model: str, n: int) -> None:
    zeta, psi = mode_shape(n, THETA, model)
    assert np.allclose(derivative(psi), zeta, atol=1e-12)  # Eq. (7a), psi' = zeta
    # the deformed circle e_r + eps u: its arc length per radian is 1 + O(eps^2)
    for eps in (1e-3, 1e-4):
        ux, uy = displacement_vector(zeta, psi, THETA)
        x, y = np.cos(THETA) + eps * ux, np.sin(THETA) + eps * uy
        stretch = np.hypot(derivative(x), derivative(y)) - 1.0
        assert np.max(np.abs(stretch)) <= 3 * eps**2 * max(n, 1) ** 2


def test_report_shapes_stretch_the_midsurface() -> None:
    # radial motion alone changes the length at first order: strain -zeta (inward positive)
    zeta, psi = mode_shape(3, THETA, "report")
    eps = 1e-5
    ux, uy = displacement_vector(zeta, psi, THETA)
    stretch = np.hypot(derivative(np.cos(THETA) + eps * ux), derivative(np.sin(THETA) + eps * uy))
    assert np.allclose((stretch - 1.0) / eps, -zeta, atol=1e-4)
    assert np.all(psi == 0.0)


def test_n1_is_a_rigid_translation_and_n0_a_rigid_rotation() -> None:
    ux, uy = displacement_vector(*mode_shape(1, THETA, "inextensible"), THETA)
    assert np.allclose(ux, -1.0, atol=1e-14) and np.allclose(uy, 0.0, atol=1e-14)
    ux, uy = displacement_vector(*mode_shape(0, THETA, "inextensible"), THETA)
    radial = ux * np.cos(THETA) + uy * np.sin(THETA)
    assert np.allclose(radial, 0.0, atol=1e-14) and np.allclose(np.hypot(ux, uy), 1.0)
    # the report's n = 1 moves radially only: not a rigid body (its speed varies round the ring)
    ux, uy = displacement_vector(*mode_shape(1, THETA, "report"), THETA)
    assert np.ptp(np.hypot(ux, uy)) == pytest.approx(1.0)


@pytest.mark.parametrize("model", SHAPE_MODELS)
def test_distinct_orders_are_orthogonal_under_the_mass(model: str) -> None:
    shapes = [mode_shape(n, THETA, model) for n in range(8)]
    gram = np.array([[mean(z1 * z2 + p1 * p2) for z2, p2 in shapes] for z1, p1 in shapes])
    assert np.allclose(gram - np.diag(np.diag(gram)), 0.0, atol=1e-14)
    assert np.all(np.diag(gram) > 0)


@pytest.mark.parametrize("model", ["report", "inextensible"])
@pytest.mark.parametrize("n", [0, 1, 2, 3, 6])
def test_rayleigh_quotient_is_the_modal_stiffness(model: str, n: int) -> None:
    K, S, K_t = 40.0, 3.0, 0.0 if model == "report" else 7.0
    zeta, psi = mode_shape(n, THETA, model)
    z1, z2 = derivative(zeta), derivative(zeta, 2)
    # per E h alpha^2/a: bending (zeta'' + zeta)^2, hoop tension S (zeta'^2 - zeta^2),
    # radial and tangential foundation; kinetic energy from both components of the motion
    potential = mean((z2 + zeta) ** 2 + S * (z1**2 - zeta**2) + K * zeta**2 + K_t * psi**2)
    quotient = potential / mean(zeta**2 + psi**2)
    assert quotient == pytest.approx(float(modal_stiffness(n, K, S, K_t, model=model)), rel=1e-12)


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: mode_shape(1.5, THETA), "n"),
        (lambda: mode_shape(-1, THETA), "n"),
        (lambda: mode_shape([1, 2], THETA), "n"),
        (lambda: mode_shape(2, [np.nan]), "theta"),
        (lambda: mode_shape(2, THETA, "rolling"), "model"),
    ],
)
def test_bad_input_is_named(call, name: str) -> None:
    with pytest.raises(ParameterError) as info:
        call()
    assert info.value.name == name
