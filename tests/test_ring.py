"""The static ring operator of Eq. (12): decay rates, free-arc basis, Green's function, FD symbol.

``L[zeta] = zeta'''' + 2 zeta'' + (1 + K) zeta``.  The references here are independent of the
closed forms in :mod:`tireshell.ring`: the Fourier series of the Green's function (summed over
all integers ``m``, with the slowly converging tails of the derivatives removed by Kummer's
method against the Bernoulli-polynomial series), a dense finite-difference matrix and the
characteristic polynomial of ``L``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.linalg import circulant

from tireshell._validation import ParameterError
from tireshell.contact import solve_contact
from tireshell.ring import decay_rate, fd_symbol, free_arc_basis, green_function
from tireshell.surfaces import Drum, FlatRoad

KS = [0.5, 3.0, 336.0, 1.0e4, 1.0e6]
TERMS = 50_000

# --------------------------------------------------------------------------------------------
# Independent reference: G = (1/2 pi) sum_{m in Z} e^{i m theta} / ((m^2 - 1)^2 + K)
# --------------------------------------------------------------------------------------------


def series_green(theta: np.ndarray | float, K: float, order: int = 0) -> np.ndarray:
    """``order``-th derivative of the Fourier series of the ring's Green's function.

    The series over all integers is folded onto ``m >= 0`` (the ``m`` and ``-m`` terms are equal):
    ``G = (1/2 pi) [1/(1 + K) + 2 sum_{m>=1} cos(m theta)/d_m]``, ``d_m = (m^2 - 1)^2 + K``.
    The derivative series converge slowly (``G'''`` only conditionally), so the leading
    asymptotic term of ``m^k/d_m`` is summed in closed form (for ``0 <= t <= 2 pi``):

        sum sin(m t)/m^3 = pi^2 t/6 - pi t^2/4 + t^3/12
        sum cos(m t)/m^2 = pi^2/6 - pi t/2 + t^2/4
        sum sin(m t)/m   = (pi - t)/2            (0 < t < 2 pi; 0 at t = 0)

    and the remainders, ``O(m^-5)``, ``O(m^-4)`` and ``O(m^-3)``, are summed directly.
    """
    t = np.mod(np.atleast_1d(np.asarray(theta, dtype=float)), 2.0 * np.pi)
    m = np.arange(1, TERMS + 1, dtype=float)
    d = (m * m - 1.0) ** 2 + K
    tm = t[:, None] * m[None, :]
    pi = np.pi
    if order == 0:
        total = 1.0 / (1.0 + K) + 2.0 * np.sum(np.cos(tm) / d, axis=1)
    elif order == 1:
        closed = pi**2 * t / 6.0 - pi * t**2 / 4.0 + t**3 / 12.0
        rest = np.sum(np.sin(tm) * (m / d - 1.0 / m**3), axis=1)
        total = -2.0 * (closed + rest)
    elif order == 2:
        closed = pi**2 / 6.0 - pi * t / 2.0 + t**2 / 4.0
        rest = np.sum(np.cos(tm) * (m**2 / d - 1.0 / m**2), axis=1)
        total = -2.0 * (closed + rest)
    elif order == 3:
        closed = np.where(t == 0.0, 0.0, (pi - t) / 2.0)
        rest = np.sum(np.sin(tm) * (m**3 / d - 1.0 / m), axis=1)
        total = 2.0 * (closed + rest)
    else:  # pragma: no cover - not used
        raise ValueError(order)
    return total / (2.0 * pi)


THETAS = np.array([1e-3, 0.05, 0.3, 1.0, 2.0, 3.0, np.pi, 4.0, 6.0, -0.3, -2.5, 7.5])


# --------------------------------------------------------------------------------------------
# decay_rate and free_arc_basis
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("K", KS)
def test_decay_rate_roots_of_characteristic_polynomial(K: float) -> None:
    # L[exp(lambda x)] = (lambda^4 + 2 lambda^2 + 1 + K) exp(lambda x): lambda = -kappa is a root
    k = decay_rate(K)
    lam = -k
    residual = lam**4 + 2.0 * lam**2 + 1.0 + K
    assert abs(residual) < 1e-12 * (1.0 + K)
    assert k.real > 0.0  # exp(-kappa x) decays
    root = math.sqrt(1.0 + K)
    assert k.real**2 == pytest.approx((root - 1.0) / 2.0, rel=1e-12)
    assert k.imag**2 == pytest.approx((root + 1.0) / 2.0, rel=1e-12)


@pytest.mark.parametrize("K", [3.0, 336.0, 1.0e4])
def test_free_arc_basis_solves_L_and_is_symmetric(K: float) -> None:
    length = 2.0 * np.pi - 0.4
    x = np.linspace(0.0, length, 57)
    d = [free_arc_basis(x, length, K, k) for k in range(5)]
    for j in range(2):
        residual = d[4][j] + 2.0 * d[2][j] + (1.0 + K) * d[0][j]
        scale = np.max(np.abs(d[4][j])) + (1.0 + K) * np.max(np.abs(d[0][j]))
        assert np.max(np.abs(residual)) < 1e-12 * scale
        # symmetric about length/2: even derivatives even, odd derivatives odd
        for k in range(4):
            sign = 1.0 if k % 2 == 0 else -1.0
            np.testing.assert_allclose(
                d[k][j][::-1], sign * d[k][j], atol=1e-12 * np.max(np.abs(d[k][j]))
            )


@pytest.mark.parametrize("K", [3.0, 336.0])
def test_free_arc_basis_derivatives_match_finite_differences(K: float) -> None:
    length = 5.0
    x = np.linspace(0.3, 4.7, 23)
    step = 1e-5
    for k in range(4):
        plus = free_arc_basis(x + step, length, K, k)
        minus = free_arc_basis(x - step, length, K, k)
        exact = free_arc_basis(x, length, K, k + 1)
        for j in range(2):
            fd = (plus[j] - minus[j]) / (2.0 * step)
            np.testing.assert_allclose(fd, exact[j], atol=1e-7 * np.max(np.abs(exact[j])))


# --------------------------------------------------------------------------------------------
# green_function against the Fourier series
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("K", KS)
@pytest.mark.parametrize("order", [0, 1, 2, 3])
def test_green_function_matches_fourier_series(K: float, order: int) -> None:
    reference = series_green(THETAS, K, order)
    value = green_function(THETAS, K, order)
    scale = np.max(np.abs(reference))
    np.testing.assert_allclose(value, reference, rtol=0, atol=1e-9 * scale)


@pytest.mark.parametrize("K", KS)
def test_green_function_at_the_load(K: float) -> None:
    # G(0) from the series; G'(0) = 0 (even); G''' jumps by 1 across the load: +-1/2
    assert green_function(0.0, K) == pytest.approx(float(series_green(0.0, K)[0]), rel=1e-12)
    assert green_function(0.0, K, 1) == 0.0
    assert green_function(2.0 * np.pi, K, 1) == 0.0
    assert green_function(1e-12, K, 3) == pytest.approx(0.5, abs=1e-6)
    assert green_function(-1e-12, K, 3) == pytest.approx(-0.5, abs=1e-6)
    assert float(series_green(0.0, K, 2)[0]) == pytest.approx(
        float(green_function(0.0, K, 2)), rel=1e-9
    )


@pytest.mark.parametrize("K", [3.0, 336.0, 1.0e4])
def test_green_function_even_periodic_and_solves_L_off_the_load(K: float) -> None:
    t = np.linspace(0.05, 2.0 * np.pi - 0.05, 41)
    for order in range(4):
        sign = 1.0 if order % 2 == 0 else -1.0
        g = green_function(t, K, order)
        np.testing.assert_allclose(
            green_function(-t, K, order), sign * g, atol=1e-15 + 1e-12 * g.max()
        )
        np.testing.assert_allclose(
            green_function(t + 4.0 * np.pi, K, order), g, atol=1e-15 + 1e-11 * np.abs(g).max()
        )
    # L[G] = 0 away from the load, with G'''' = d/dtheta G''' by central differences
    step = 1e-5
    g4 = (green_function(t + step, K, 3) - green_function(t - step, K, 3)) / (2.0 * step)
    residual = g4 + 2.0 * green_function(t, K, 2) + (1.0 + K) * green_function(t, K)
    assert np.max(np.abs(residual)) < 1e-6 * (1.0 + K) * green_function(0.0, K)


@pytest.mark.parametrize("K", [3.0, 336.0, 1.0e4])
def test_green_function_derivatives_match_finite_differences(K: float) -> None:
    t = np.linspace(0.1, 6.1, 31)
    step = 1e-5
    for order in range(3):
        fd = (green_function(t + step, K, order) - green_function(t - step, K, order)) / (2 * step)
        exact = green_function(t, K, order + 1)
        np.testing.assert_allclose(fd, exact, atol=1e-7 * np.max(np.abs(exact)))


@pytest.mark.parametrize("K", [0.5, 336.0, 1.0e4])
def test_green_function_moments(K: float) -> None:
    # integral of G is 1/(1 + K) (mode 0); integral of G cos is 1/K (modes +-1); the periodic
    # trapezoidal rule is exact for these modes (G is smooth enough: error O(h^4) from the kink)
    n = 4096
    t = 2.0 * np.pi * np.arange(n) / n
    g = green_function(t, K)
    h = 2.0 * np.pi / n
    assert h * np.sum(g) == pytest.approx(1.0 / (1.0 + K), rel=1e-9)
    assert h * np.sum(g * np.cos(t)) == pytest.approx(1.0 / K, rel=1e-9)
    assert abs(h * np.sum(g * np.sin(t))) < 1e-12 / K


def test_green_function_rejects_bad_K() -> None:
    for bad in (0.0, -1.0, float("nan"), 2e12):
        with pytest.raises(ParameterError) as info:
            green_function(0.0, bad)
        assert info.value.name == "K"


# --------------------------------------------------------------------------------------------
# fd_symbol against a dense finite-difference matrix
# --------------------------------------------------------------------------------------------


def dense_fd_operator(nodes: int, K: float) -> np.ndarray:
    """Periodic second-order central differences of ``L`` as a dense circulant matrix."""
    h = 2.0 * np.pi / nodes
    col = np.zeros(nodes)
    col[0] = 6.0 / h**4 - 4.0 / h**2 + 1.0 + K
    col[1] = col[-1] = -4.0 / h**4 + 2.0 / h**2
    col[2] = col[-2] = 1.0 / h**4
    return circulant(col)


@pytest.mark.parametrize("nodes", [64, 96])
@pytest.mark.parametrize("K", [3.0, 336.0])
def test_fd_symbol_is_spectrum_of_the_difference_operator(nodes: int, K: float) -> None:
    matrix = dense_fd_operator(nodes, K)
    symbol = fd_symbol(nodes, K)
    theta = 2.0 * np.pi * np.arange(nodes) / nodes
    for m in range(nodes // 2 + 1):
        mode = np.cos(m * theta)
        np.testing.assert_allclose(
            matrix @ mode, symbol[m] * mode, atol=1e-9 * np.max(np.abs(symbol))
        )
    eig = np.sort(np.linalg.eigvalsh(matrix))
    full = np.sort(np.concatenate([symbol, symbol[1 : nodes // 2]]))
    np.testing.assert_allclose(eig, full, rtol=1e-9, atol=1e-9 * full.max())


def test_fd_symbol_tends_to_ring_symbol() -> None:
    K = 336.0
    m = np.arange(0, 9)
    exact = (m**2 - 1.0) ** 2 + K
    errors = [np.max(np.abs(fd_symbol(n, K)[: m.size] / exact - 1.0)) for n in (256, 512, 1024)]
    # second order: halving h divides the error by four
    assert errors[0] / errors[1] == pytest.approx(4.0, rel=0.02)
    assert errors[1] / errors[2] == pytest.approx(4.0, rel=0.02)
    assert errors[2] < 1e-3


# --------------------------------------------------------------------------------------------
# The point-contact regime: zeta = P G, P = g(0)/G(0)
# --------------------------------------------------------------------------------------------


def point_threshold(K: float) -> float:
    """``H/a`` where the flat-road point contact stops being admissible.

    ``zeta = P G`` with ``P = g(0)/G(0) = r/G(0)`` stays off the road near the load while
    ``P G''(0) >= g''(0) = -cos(theta0) = -(1 - r)`` (Eq. 15 at ``theta = 0``), i.e.
    ``r <= 1/(1 - G''(0)/G(0))``; the series supplies ``G`` and ``G''``.
    """
    ratio = float(series_green(0.0, K, 2)[0] / series_green(0.0, K, 0)[0])
    return 1.0 / (1.0 - ratio)


@pytest.mark.parametrize("K", [100.0, 336.0, 1000.0])
@pytest.mark.parametrize("fraction", [0.2, 0.6, 0.95])
def test_point_contact_is_P_times_green_function(K: float, fraction: float) -> None:
    a = 0.35
    r = fraction * point_threshold(K)
    sol = solve_contact(FlatRoad(), a, r * a, K)
    assert sol.regime == "point"
    assert sol.zones == [(0.0, 0.0)]
    P = r / float(series_green(0.0, K)[0])
    assert sol.load_parameter == pytest.approx(P, rel=1e-10)
    assert len(sol.line_loads) == 1
    assert sol.line_loads[0].theta == 0.0
    assert sol.line_loads[0].magnitude == pytest.approx(P, rel=1e-10)
    assert sol.half_angle == 0.0
    sample = slice(None, None, 97)
    reference = P * series_green(sol.theta[sample], K)
    np.testing.assert_allclose(sol.zeta[sample], reference, rtol=1e-9)
    # the band touches at theta = 0 only
    gap = FlatRoad().gap(sol.theta, a, r * a)
    outside = np.isfinite(gap) & (sol.theta != 0.0)
    assert np.all(sol.zeta[outside] > gap[outside])


@pytest.mark.parametrize("K", [100.0, 336.0, 1000.0])
def test_point_to_patch_transition_at_green_function_threshold(K: float) -> None:
    a = 0.35
    r = point_threshold(K)
    below = solve_contact(FlatRoad(), a, r * (1.0 - 1e-6) * a, K)
    above = solve_contact(FlatRoad(), a, r * (1.0 + 1e-6) * a, K)
    assert below.regime == "point"
    assert above.regime == "patch"
    assert 0.0 < above.half_angle < 1e-5  # the patch grows out of the point continuously
    assert above.load_parameter == pytest.approx(below.load_parameter, rel=1e-5)
    further = solve_contact(FlatRoad(), a, r * 1.05 * a, K)
    assert further.half_angle > 100.0 * above.half_angle


def test_point_contact_on_a_drum() -> None:
    a, H, K, R = 0.35, 0.005, 336.0, 0.8
    drum = Drum(R)
    sol = solve_contact(drum, a, H, K)
    assert sol.regime == "point"
    g0 = float(drum.gap(0.0, a, H))
    assert g0 == pytest.approx(H / a, rel=1e-12)  # the drum's top is at the level-road height
    P = g0 / float(series_green(0.0, K)[0])
    assert sol.load_parameter == pytest.approx(P, rel=1e-10)
    np.testing.assert_allclose(sol.zeta[::128], P * series_green(sol.theta[::128], K), rtol=1e-9)


@pytest.mark.parametrize("K", [336.0, 1000.0])
def test_discrete_point_contact_matches_green_function(K: float) -> None:
    a = 0.35
    r = 0.5 * point_threshold(K)
    sol = solve_contact(FlatRoad(), a, r * a, K, method="discrete", nodes=4096)
    assert sol.regime == "point"
    assert len(sol.line_loads) == 1
    assert abs(sol.line_loads[0].theta) < 1e-12
    P = r / float(series_green(0.0, K)[0])
    # the FD Green's function differs from G by O(h^2)
    assert sol.load_parameter == pytest.approx(P, rel=1e-5)
    assert sol.line_loads[0].magnitude == pytest.approx(P, rel=1e-5)
