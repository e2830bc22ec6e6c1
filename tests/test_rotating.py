"""The spinning inextensible band, :mod:`tireshell.dynamics.rotating`.

Checked against: the non-rotating inextensible band at zero spin; the rigid translation, which
the spin cannot change in the road frame; the forward/backward split ``4 n sigma/(n^2+1)`` in
the ring frame and Bryan's precession factor ``(n^2-1)/(n^2+1)``; no standing wave with all of
the centrifugal force carried as tension, one without it, found by a root search on the backward
wave's road-frame frequency.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

from tireshell.common.errors import ParameterError
from tireshell.dynamics.modes import modal_stiffness
from tireshell.dynamics.rotating import rotating_critical_parameter, rotating_waves

K, S, KT = 336.0, 40.0, 60.0


def test_zero_spin_is_the_inextensible_band() -> None:
    n = np.arange(0, 12)
    forward, backward = rotating_waves(n, K, S, KT, spin=0.0)
    still = np.sqrt(modal_stiffness(n, K, S, KT, model="inextensible"))
    assert forward == pytest.approx(still, rel=1e-14)
    assert backward == pytest.approx(still, rel=1e-14)


@pytest.mark.parametrize("fraction", [0.0, 0.4, 1.0])
def test_rigid_translation_ignores_the_spin_in_the_road_frame(fraction: float) -> None:
    for sigma in (0.5, 3.0, 10.0):
        forward, backward = rotating_waves(1, K, S, KT, spin=sigma, fraction=fraction)
        assert float(forward) == pytest.approx(np.sqrt((K + KT) / 2), rel=1e-12)
        assert float(backward) == pytest.approx(np.sqrt((K + KT) / 2), rel=1e-12)


@pytest.mark.parametrize("n", [2, 3, 5])
def test_split_and_bryan_factor(n: int) -> None:
    sigma = 1.7
    forward, backward = rotating_waves(n, K, S, KT, spin=sigma, fraction=0.7)
    ring_forward, ring_backward = forward - n * sigma, backward + n * sigma
    assert float(ring_backward - ring_forward) == pytest.approx(4 * n * sigma / (n**2 + 1))
    # a standing pattern (both waves) precesses in the road frame at (f - b)/(2n)
    precession = float(forward - backward) / (2 * n)
    assert precession == pytest.approx(sigma * (n**2 - 1) / (n**2 + 1), rel=1e-12)


def test_standing_wave_none_with_full_tension_one_without() -> None:
    value, order = rotating_critical_parameter(K, S, KT, fraction=1.0)
    assert np.isinf(value) and order == 0
    for sigma in (1.0, 30.0, 300.0):  # the backward wave never stops in the road frame
        assert np.all(rotating_waves(np.arange(2, 40), K, S, KT, spin=sigma)[1] > 0)
    value, order = rotating_critical_parameter(K, S, KT, fraction=0.0)
    # the lowest spin at which some backward wave stands still, by a root search per order
    roots = []
    for n in range(2, 30):

        def backward(sigma: float, n: int = n) -> float:
            return float(rotating_waves(n, K, S, KT, spin=sigma, fraction=0.0)[1])

        # below the ring-frame divergence, R^2 = (n^2+1)(n^2 P_n + K_t) - sigma^2 (n^2-1)^2
        stiff = (n**2 + 1) * float(modal_stiffness(n, K, S, KT, model="inextensible"))
        top = np.sqrt((n**2 + 1) * stiff) / (n**2 - 1) * (1 - 1e-12)
        roots.append((brentq(backward, 0.0, top, xtol=1e-14), n))
    sigma, n = min(roots)
    assert float(value) == pytest.approx(sigma**2, rel=1e-10)
    assert int(order) == n


def test_bad_input() -> None:
    with pytest.raises(ParameterError, match="fraction"):
        rotating_waves(2, K, spin=1.0, fraction=1.5)
    with pytest.raises(ParameterError, match="spin"):
        rotating_waves(2, K, spin=-1.0)
    with pytest.raises(ParameterError, match="spin"):  # divergence in the ring frame
        rotating_waves(3, 1.0, spin=1.0e3, fraction=0.0)
