"""The band operator of Eq. (12), :class:`tireshell.band.operator.BandOperator`.

Eq. (12) of the report is stated once, in :func:`eq12` below, with sympy: it is the specification
the library's operator is checked against.  Everything else here is derived from it (the symbol
on ``exp(i n theta)``, the characteristic polynomial on ``exp(lambda theta)``, the coefficients
on ``theta^k/k!``) or independent of the library: the Fourier series of the Green's function
(with the slowly converging tails of its derivatives summed in closed form by Kummer's method),
the weak form ``int G L[phi] = phi(0)``, a dense circulant matrix built from the stencil (its
FFT eigenvalues, ``numpy.linalg.solve``), manufactured solutions with the second-order rate of
the difference form, and the point contact of the contact solver.
"""

from __future__ import annotations

import itertools
from functools import cache

import numpy as np
import pytest
import sympy as sp
from scipy.linalg import circulant

from tireshell.band.operator import BandOperator
from tireshell.common.errors import ParameterError
from tireshell.contact.solve import solve_contact
from tireshell.contact.surfaces import Drum, FlatRoad

KS = [0.5, 3.0, 336.0, 1.0e4, 1.0e6]

# --------------------------------------------------------------------------------------------
# The specification: Eq. (12) of the report, stated once
# --------------------------------------------------------------------------------------------

THETA, K_SYM, N_SYM, LAM = sp.symbols("theta K n lambda")


def eq12(zeta: sp.Expr, K: sp.Expr | float = K_SYM) -> sp.Expr:
    """Left side of Eq. (12), ``zeta'''' + 2 zeta'' + (1 + K) zeta``: the specification."""
    return sp.diff(zeta, THETA, 4) + 2 * sp.diff(zeta, THETA, 2) + (1 + K) * zeta


#: Derived from the specification: its action on exp(i n theta), on exp(lambda theta), and on
#: theta^k/k! at theta = 0 (the coefficient of d^k/dtheta^k).
_SYMBOL_EXPR = sp.expand(
    sp.simplify(eq12(sp.exp(sp.I * N_SYM * THETA)) / sp.exp(sp.I * N_SYM * THETA))
)
SPEC_SYMBOL = sp.lambdify((N_SYM, K_SYM), _SYMBOL_EXPR, modules="numpy")
CHARACTERISTIC = sp.Poly(
    sp.expand(sp.simplify(eq12(sp.exp(LAM * THETA)) / sp.exp(LAM * THETA))), LAM
)
SPEC_COEFFICIENTS = [
    sp.expand(eq12(THETA**k / sp.factorial(k)).subs(THETA, 0))
    for k in range(CHARACTERISTIC.degree() + 1)
]
ORDER = CHARACTERISTIC.degree()


def spec_coefficients(K: float) -> np.ndarray:
    return np.array([float(c.subs(K_SYM, K)) for c in SPEC_COEFFICIENTS])


def characteristic(lam: complex | np.ndarray, K: float) -> complex | np.ndarray:
    """The characteristic polynomial of Eq. (12) (``L[exp(lambda theta)] / exp(lambda theta)``)."""
    coefficients = [complex(c.subs(K_SYM, K)) for c in CHARACTERISTIC.all_coeffs()]
    return np.polyval(coefficients, lam)


def spec_roots(K: float) -> list[complex]:
    """Roots of the characteristic polynomial, by sympy's root finder."""
    return [complex(r) for r in sp.Poly(CHARACTERISTIC.as_expr().subs(K_SYM, K), LAM).nroots()]


@cache
def spec_numeric(f: sp.Expr, K: float):
    """``L[f]`` by the specification, as a numpy function of theta."""
    return sp.lambdify(THETA, eq12(f, K), modules="numpy")


@cache
def derivative_numeric(f: sp.Expr, k: int):
    """The ``k``-th theta-derivative of ``f``, by sympy, as a numpy function."""
    return sp.lambdify(THETA, sp.diff(f, THETA, k), modules="numpy")


def jet_of(f: sp.Expr, theta: np.ndarray, rows: int) -> np.ndarray:
    """``f`` and its theta-derivatives ``0..rows-1`` at ``theta``, by sympy."""
    out = np.empty((rows, theta.size))
    for k in range(rows):
        out[k] = np.broadcast_to(derivative_numeric(f, k)(theta), theta.shape)
    return out


def grid(nodes: int) -> np.ndarray:
    return 2.0 * np.pi * np.arange(nodes) / nodes


#: Smooth periodic manufactured functions (not band-limited).
PERIODIC = [
    sp.exp(sp.cos(THETA)),
    sp.sin(2 * THETA) / (2 + sp.cos(THETA)),
    sp.cos(3 * THETA) + sp.exp(sp.sin(THETA - 1)) * sp.cos(THETA),
]
#: Functions on a line (for the pointwise derivative form).
ANY = [
    *PERIODIC,
    THETA**5 - 3 * THETA**2,
    sp.exp(THETA / 3) * sp.sin(4 * THETA),
    sp.cosh(2 * THETA),
]


# --------------------------------------------------------------------------------------------
# Derivative form, symbol and spectral application against the specification
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("K", [0.0, *KS])
def test_derivative_coefficients_are_those_of_eq12(K: float) -> None:
    op = BandOperator(K)
    assert op.order == ORDER == 4
    np.testing.assert_allclose(op.derivative_coefficients, spec_coefficients(K), rtol=1e-15, atol=0)
    # an even operator: no odd derivatives, so its solutions may be taken symmetric
    assert op.is_symmetric


def test_derivative_coefficients_vectorised_in_K() -> None:
    ks = np.array(KS)
    coefficients = BandOperator(ks).derivative_coefficients
    for i, K in enumerate(KS):
        np.testing.assert_allclose(
            [np.broadcast_to(c, ks.shape)[i] for c in coefficients],
            spec_coefficients(K),
            rtol=1e-15,
        )


@pytest.mark.parametrize("K", [0.0, 3.0, 336.0, 1.0e6])
@pytest.mark.parametrize("f", ANY, ids=[str(f) for f in ANY])
def test_apply_to_jet_on_manufactured_functions(K: float, f: sp.Expr) -> None:
    theta = np.linspace(-2.0, 2.5, 37)
    jet = jet_of(f, theta, ORDER + 2)  # an extra row is ignored
    expected = spec_numeric(f, K)(theta)
    got = BandOperator(K).apply_to_jet(jet)
    scale = np.abs(jet[ORDER]).max() + (1 + K) * np.abs(jet[0]).max()
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-14 * scale)


def test_apply_to_jet_vectorised_in_K() -> None:
    # one operator per point: K varies along theta
    f = PERIODIC[0]
    theta = np.linspace(0.0, 3.0, len(KS))
    got = BandOperator(np.array(KS)).apply_to_jet(jet_of(f, theta, ORDER + 1))
    expected = [spec_numeric(f, K)(t) for K, t in zip(KS, theta, strict=True)]
    np.testing.assert_allclose(got, expected, rtol=1e-13)


def test_apply_to_jet_needs_every_derivative() -> None:
    with pytest.raises(ParameterError) as info:
        BandOperator(3.0).apply_to_jet(np.zeros((ORDER, 5)))
    assert info.value.name == "jet"


@pytest.mark.parametrize("K", [0.0, *KS])
def test_symbol_is_eq12_on_fourier_modes(K: float) -> None:
    n = np.concatenate([np.arange(0, 60), [0.5, 1.5, 100.25, -3.0]])
    np.testing.assert_allclose(BandOperator(K).symbol(n), SPEC_SYMBOL(n, K), rtol=1e-14, atol=0)
    assert np.isrealobj(BandOperator(K).symbol(n))  # L is real and even: a real symbol


def test_symbol_vectorised_in_K() -> None:
    ks = np.array(KS)
    for n in (0.0, 1.0, 2.0, 7.0):
        np.testing.assert_allclose(BandOperator(ks).symbol(n), SPEC_SYMBOL(n, ks), rtol=1e-15)


@pytest.mark.parametrize("K", [0.0, 3.0, 336.0, 1.0e4])
@pytest.mark.parametrize("f", PERIODIC, ids=[str(f) for f in PERIODIC])
def test_spectral_apply_on_manufactured_functions(K: float, f: sp.Expr) -> None:
    """Spectrally accurate on smooth periodic functions; on a batch along the last axis too.

    64 nodes resolve the functions to rounding; the fourth derivative amplifies the rounding of
    the samples by about ``(N/2)^4 eps ~ 2e-10``, relative to the size of the two terms.
    """
    theta = grid(64)
    values = derivative_numeric(f, 0)(theta)
    expected = spec_numeric(f, K)(theta)
    got = BandOperator(K).apply(values)
    scale = np.abs(expected).max() + (1 + K) * np.abs(values).max()
    np.testing.assert_allclose(got, expected, rtol=0, atol=2e-10 * scale)
    batch = BandOperator(K).apply(np.stack([values, 2.0 * values]))
    np.testing.assert_allclose(batch[1], 2.0 * expected, rtol=0, atol=4e-10 * scale)


@pytest.mark.parametrize("K", [0.0, 3.0, 336.0])
def test_act_in_a_symbolic_representation(K: float) -> None:
    """``act`` with sympy expressions and sympy's d^2/dtheta^2 is Eq. (12) exactly."""
    for f in ANY[:4]:
        got = BandOperator(K).act(f, lambda x: sp.diff(x, THETA, 2))
        difference = sp.lambdify(THETA, got - eq12(f, K), "numpy")(np.linspace(-1.0, 2.0, 9))
        assert np.max(np.abs(difference)) < 1e-12 * (1.0 + K)


def test_grid_methods_need_a_single_K_and_K_is_checked() -> None:
    with pytest.raises(ParameterError) as info:
        BandOperator(np.array([1.0, 2.0])).apply(np.zeros(8))
    assert info.value.name == "K"
    for bad in (-1.0, float("nan"), float("inf")):
        with pytest.raises(ParameterError) as info:
            BandOperator(bad)
        assert info.value.name == "K"


# --------------------------------------------------------------------------------------------
# characteristic_roots
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("K", KS)
def test_characteristic_roots_are_roots(K: float) -> None:
    roots = BandOperator(K).characteristic_roots()
    assert roots.shape == (ORDER,)
    size = np.abs(roots) ** ORDER + 1.0 + K
    assert np.all(np.abs(characteristic(roots, K)) < 1e-13 * size)
    # the four roots are distinct, so they are all the roots of the quartic
    gaps = np.abs(roots[:, None] - roots[None, :]) + np.eye(ORDER)
    assert gaps.min() > 1e-6
    for r in spec_roots(K):
        assert np.min(np.abs(roots - r)) < 1e-12 * abs(r)
    # a real even operator: the roots are closed under negation and conjugation
    for r in roots:
        assert np.min(np.abs(roots + r)) < 1e-12 * abs(r)
        assert np.min(np.abs(roots - np.conj(r))) < 1e-12 * abs(r)
    # (lambda^2 + 1)^2 = -K: lambda^2 = -1 -+ i sqrt(K)
    squares = np.sort_complex(roots**2)
    closed = np.sort_complex(np.array([-1 - 1j * np.sqrt(K)] * 2 + [-1 + 1j * np.sqrt(K)] * 2))
    np.testing.assert_allclose(squares, closed, rtol=1e-12)


# --------------------------------------------------------------------------------------------
# arc_basis: symmetric solutions of L = 0 on a free arc
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("K", [0.5, 3.0, 336.0, 1.0e4])
def test_arc_basis_solves_L_and_is_symmetric(K: float) -> None:
    op = BandOperator(K)
    length = 2.0 * np.pi - 0.4
    x = np.linspace(0.0, length, 57)
    d = [op.arc_basis(x, length, k) for k in range(ORDER + 1)]
    for j in range(2):
        jet = np.array([d[k][j] for k in range(ORDER + 1)])
        scale = np.abs(jet[ORDER]).max() + (1.0 + K) * np.abs(jet[0]).max()
        assert np.max(np.abs(op.apply_to_jet(jet))) < 1e-12 * scale
        # symmetric about length/2: even derivatives even, odd derivatives odd
        for k in range(ORDER + 1):
            sign = 1.0 if k % 2 == 0 else -1.0
            np.testing.assert_allclose(
                d[k][j][::-1], sign * d[k][j], rtol=0, atol=1e-12 * np.abs(d[k][j]).max()
            )


@pytest.mark.parametrize("K", [0.5, 3.0, 336.0, 1.0e4])
def test_arc_basis_spans_the_symmetric_solutions(K: float) -> None:
    """cosh(lambda (x - l/2)) for a root lambda of Eq. (12) (sympy) lies in the span."""
    length = 5.0
    x = np.linspace(0.0, length, 41)
    f1, f2 = BandOperator(K).arc_basis(x, length)
    lam = spec_roots(K)[0]
    reference = np.cosh(lam * (x - 0.5 * length))
    basis = np.column_stack([f1, f2])
    for target in (reference.real, reference.imag):
        coef, *_ = np.linalg.lstsq(basis, target, rcond=None)
        assert np.max(np.abs(basis @ coef - target)) < 1e-10 * np.abs(target).max()
    # and the two are independent
    singular = np.linalg.svd(basis / np.abs(basis).max(axis=0), compute_uv=False)
    assert singular[1] > 1e-3 * singular[0]


@pytest.mark.parametrize("K", [3.0, 336.0])
def test_arc_basis_derivatives_match_finite_differences(K: float) -> None:
    op = BandOperator(K)
    length = 5.0
    x = np.linspace(0.3, 4.7, 23)
    step = 1e-5
    for k in range(ORDER):
        plus = op.arc_basis(x + step, length, k)
        minus = op.arc_basis(x - step, length, k)
        exact = op.arc_basis(x, length, k + 1)
        for j in range(2):
            fd = (plus[j] - minus[j]) / (2.0 * step)
            np.testing.assert_allclose(fd, exact[j], rtol=0, atol=1e-7 * np.abs(exact[j]).max())


# --------------------------------------------------------------------------------------------
# green_function against its Fourier series and against L[G] = delta
# --------------------------------------------------------------------------------------------

TERMS = 50_000


def series_green(theta: np.ndarray | float, K: float, order: int = 0) -> np.ndarray:
    """``order``-th derivative of ``G = (1/2 pi) sum_{m in Z} e^{i m theta} / Lhat(m)``.

    ``Lhat`` is the symbol derived from :func:`eq12`.  Folded onto ``m >= 0`` (the ``m`` and
    ``-m`` terms are equal), ``G = (1/2 pi) [1/Lhat(0) + 2 sum_{m>=1} cos(m theta)/Lhat(m)]``.
    The derivative series converge slowly (``G'''`` only conditionally), so the leading
    asymptotic term of ``m^k/Lhat(m) ~ m^(k-4)`` is summed in closed form (``0 <= t <= 2 pi``):

        sum sin(m t)/m^3 = pi^2 t/6 - pi t^2/4 + t^3/12
        sum cos(m t)/m^2 = pi^2/6 - pi t/2 + t^2/4
        sum sin(m t)/m   = (pi - t)/2            (0 < t < 2 pi; 0 at t = 0)

    and the remainders, ``O(m^-5)``, ``O(m^-4)`` and ``O(m^-3)``, are summed directly.
    """
    t = np.mod(np.atleast_1d(np.asarray(theta, dtype=float)), 2.0 * np.pi)
    m = np.arange(1, TERMS + 1, dtype=float)
    d = SPEC_SYMBOL(m, K)
    tm = t[:, None] * m[None, :]
    pi = np.pi
    if order == 0:
        total = 1.0 / SPEC_SYMBOL(0.0, K) + 2.0 * np.sum(np.cos(tm) / d, axis=1)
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


@pytest.mark.parametrize("K", KS)
@pytest.mark.parametrize("order", [0, 1, 2, 3])
def test_green_function_matches_fourier_series(K: float, order: int) -> None:
    reference = series_green(THETAS, K, order)
    value = BandOperator(K).green_function(THETAS, order)
    np.testing.assert_allclose(value, reference, rtol=0, atol=1e-9 * np.abs(reference).max())


@pytest.mark.parametrize("K", KS)
def test_green_function_jump_at_the_load(K: float) -> None:
    """L[G] = delta: G, G', G'' are continuous at the load and G''' jumps by 1/c_4 = 1."""
    op = BandOperator(K)
    c4 = float(SPEC_COEFFICIENTS[ORDER])
    eps = 1e-12
    g0 = float(series_green(0.0, K)[0])
    assert op.green_function(0.0) == pytest.approx(g0, rel=1e-12)
    assert op.green_function(eps) == pytest.approx(op.green_function(-eps), rel=1e-12)
    # G is even: G'(0) = 0, and G'' is continuous
    for t in (0.0, 2.0 * np.pi):
        assert abs(op.green_function(t, 1)) < 1e-12 * g0
    assert op.green_function(eps, 2) == pytest.approx(op.green_function(-eps, 2), rel=1e-9)
    assert float(op.green_function(0.0, 2)) == pytest.approx(
        float(series_green(0.0, K, 2)[0]), rel=1e-9
    )
    jump = op.green_function(eps, 3) - op.green_function(-eps, 3)
    assert jump == pytest.approx(1.0 / c4, abs=1e-6)
    assert op.green_function(eps, 3) == pytest.approx(0.5 / c4, abs=1e-6)
    # at the load itself the mean of the two sides
    assert abs(op.green_function(0.0, 3)) < 1e-9


@pytest.mark.parametrize("K", [0.5, 3.0, 336.0, 1.0e4])
def test_green_function_weak_form(K: float) -> None:
    """``int G(theta - psi) L[phi](theta) dtheta = phi(psi)`` for smooth periodic ``phi``.

    ``L`` is self-adjoint, so this is ``L[G] = delta`` tested against ``phi``; ``L[phi]`` comes
    from the specification.  With the load on a node the periodic trapezoidal rule is off by
    the Euler-Maclaurin term of the unit jump of ``G'''``: ``T - I = (-B_4 h^4/4!) (-[G''']
    L[phi](psi)) = h^4/720 L[phi](psi)`` (the next term, from the jump of ``G^(5)``, is
    ``O(h^6)``); off the nodes the error is bounded by the same size.
    """
    op = BandOperator(K)
    nodes = 2048
    theta = grid(nodes)
    h = 2.0 * np.pi / nodes
    euler_maclaurin = h**4 / 720.0
    for phi in [sp.Integer(1), sp.cos(THETA), sp.sin(THETA), *PERIODIC]:
        l_phi = np.broadcast_to(spec_numeric(phi, K)(theta), theta.shape)
        phi_n = derivative_numeric(phi, 0)
        scale = np.abs(l_phi).max() * h * np.sum(np.abs(op.green_function(theta)))
        for node in (0, 300, 1300):
            psi = theta[node]
            error = h * np.sum(op.green_function(theta - psi) * l_phi) - float(phi_n(psi))
            assert abs(error - euler_maclaurin * l_phi[node]) < 1e-12 * scale
        for psi in (1.3, 4.0):
            error = h * np.sum(op.green_function(theta - psi) * l_phi) - float(phi_n(psi))
            assert abs(error) < euler_maclaurin * np.abs(l_phi).max() + 1e-12 * scale


@pytest.mark.parametrize("K", [3.0, 336.0, 1.0e4])
def test_green_function_even_periodic_and_solves_L_off_the_load(K: float) -> None:
    op = BandOperator(K)
    t = np.linspace(0.05, 2.0 * np.pi - 0.05, 41)
    for order in range(ORDER):
        sign = 1.0 if order % 2 == 0 else -1.0
        g = op.green_function(t, order)
        np.testing.assert_allclose(
            op.green_function(-t, order), sign * g, atol=1e-15 + 1e-12 * np.abs(g).max()
        )
        np.testing.assert_allclose(
            op.green_function(t + 4.0 * np.pi, order), g, atol=1e-15 + 1e-11 * np.abs(g).max()
        )
    # L[G] = 0 away from the load, with G'''' = d/dtheta G''' by central differences
    step = 1e-5
    g4 = (op.green_function(t + step, 3) - op.green_function(t - step, 3)) / (2.0 * step)
    jet = np.array([*(op.green_function(t, k) for k in range(ORDER)), g4])
    residual = op.apply_to_jet(jet)
    assert np.max(np.abs(residual)) < 1e-6 * (1.0 + K) * op.green_function(0.0)


@pytest.mark.parametrize("K", [3.0, 336.0, 1.0e4])
def test_green_function_derivatives_match_finite_differences(K: float) -> None:
    op = BandOperator(K)
    t = np.linspace(0.1, 6.1, 31)
    step = 1e-5
    for order in range(ORDER - 1):
        fd = (op.green_function(t + step, order) - op.green_function(t - step, order)) / (2 * step)
        exact = op.green_function(t, order + 1)
        np.testing.assert_allclose(fd, exact, rtol=0, atol=1e-7 * np.abs(exact).max())


def test_green_function_rejects_bad_K_and_order() -> None:
    # the free ring (K = 0) moves rigidly under a load: no Green's function
    with pytest.raises(ParameterError) as info:
        BandOperator(0.0).green_function(0.0)
    assert info.value.name == "K"
    for bad in (-1, ORDER, 1.5):
        with pytest.raises(ParameterError) as info:
            BandOperator(3.0).green_function(0.0, bad)  # type: ignore[arg-type]
        assert info.value.name == "order"


# --------------------------------------------------------------------------------------------
# The finite-difference form: stencil, fd_symbol, apply_stencil, fd_solve
# --------------------------------------------------------------------------------------------


def stencil_matrix(op: BandOperator, nodes: int) -> np.ndarray:
    """The dense periodic matrix of ``(L_h v)_i = sum_j w_j v_{i+j}`` from ``op.stencil(h)``."""
    weights = op.stencil(2.0 * np.pi / nodes)
    reach = (weights.size - 1) // 2
    column = np.zeros(nodes)
    for j, w in zip(range(-reach, reach + 1), weights, strict=True):
        column[-j % nodes] += w  # circulant: C[i, k] = column[(i - k) mod N], k = i + j
    return circulant(column)


@pytest.mark.parametrize("nodes", [64, 96, 100])
@pytest.mark.parametrize("K", [0.0, 3.0, 336.0])
def test_fd_symbol_is_the_spectrum_of_the_stencil_matrix(nodes: int, K: float) -> None:
    op = BandOperator(K)
    matrix = stencil_matrix(op, nodes)
    symbol = op.fd_symbol(nodes)
    assert symbol.shape == (nodes // 2 + 1,)
    # the eigenvalues of a circulant are the DFT of its first column, mode m of exp(i m theta)
    eigen = np.fft.fft(matrix[:, 0])
    size = np.abs(eigen).max()
    np.testing.assert_allclose(eigen.imag, 0.0, atol=1e-12 * size)  # symmetric stencil
    np.testing.assert_allclose(symbol, eigen.real[: nodes // 2 + 1], rtol=0, atol=1e-12 * size)
    # modes m and N - m (cos and sin of the same wave) share the eigenvalue
    np.testing.assert_allclose(eigen.real[1:], eigen.real[1:][::-1], rtol=0, atol=1e-12 * size)
    # and by a dense symmetric eigensolver
    full = np.sort(np.concatenate([symbol, symbol[1 : (nodes + 1) // 2]]))
    np.testing.assert_allclose(np.linalg.eigvalsh(matrix), full, rtol=0, atol=1e-9 * size)


@pytest.mark.parametrize("K", [0.0, 3.0, 336.0])
def test_stencil_is_a_consistent_symmetric_difference_form(K: float) -> None:
    """Taylor moments ``sum_j w_j (j h)^k/k!`` tend to the coefficients of Eq. (12), as h^2."""
    op = BandOperator(K)
    spec = np.concatenate([spec_coefficients(K), np.zeros(3)])
    errors = []
    for h in (0.2, 0.1, 0.05):
        w = op.stencil(h)
        np.testing.assert_allclose(w, w[::-1], rtol=1e-15)  # even operator: symmetric weights
        offsets = np.arange(w.size) - (w.size - 1) // 2
        moments = np.array(
            [np.sum(w * (offsets * h) ** k) / float(sp.factorial(k)) for k in range(spec.size)]
        )
        errors.append(np.abs(moments - spec))
    errors = np.array(errors)
    assert np.all(errors[-1] < 1e-2 * np.abs(spec).max())
    # the moments that are not exact converge at second order: the error falls by 4 per halving
    inexact = errors[0] > 1e-9 * np.abs(spec).max()
    assert inexact.any()
    for coarse, fine in itertools.pairwise(errors):
        rates = np.log2(coarse[inexact] / fine[inexact])
        assert np.all(np.abs(rates - 2.0) < 0.1)


@pytest.mark.parametrize("K", [3.0, 336.0])
def test_fd_symbol_converges_to_the_symbol_at_second_order(K: float) -> None:
    op = BandOperator(K)
    m = np.arange(0, 9)
    exact = SPEC_SYMBOL(m, K)
    sizes = (128, 256, 512, 1024)
    errors = [np.max(np.abs(op.fd_symbol(n)[: m.size] / exact - 1.0)) for n in sizes]
    rates = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    np.testing.assert_allclose(rates, 2.0, atol=0.02)
    assert errors[-1] < 1e-3


def test_difference_forms_are_kept_read_only_and_per_grid() -> None:
    """``fd_symbol`` and ``stencil`` are built once per grid and shared: read-only, and the
    same as a fresh operator's for each grid."""
    op = BandOperator(336.0)
    for nodes in (64, 96):
        symbol = op.fd_symbol(nodes)
        assert op.fd_symbol(nodes) is symbol
        assert not symbol.flags.writeable
        np.testing.assert_array_equal(symbol, BandOperator(336.0).fd_symbol(nodes))
        h = 2.0 * np.pi / nodes
        weights = op.stencil(h)
        assert op.stencil(h) is weights
        assert not weights.flags.writeable
        np.testing.assert_array_equal(weights, BandOperator(336.0).stencil(h))
    assert op.fd_symbol(64).shape == (33,) and op.fd_symbol(96).shape == (49,)
    with pytest.raises(ValueError, match="read-only"):
        op.fd_symbol(64)[0] = 0.0


@pytest.mark.parametrize("K", [0.0, 3.0, 336.0])
def test_apply_stencil_is_the_dense_product(K: float) -> None:
    op = BandOperator(K)
    nodes = 96
    rng = np.random.default_rng(7)
    v = rng.standard_normal((2, nodes))
    matrix = stencil_matrix(op, nodes)
    got = op.apply_stencil(v, 2.0 * np.pi / nodes)
    scale = np.abs(matrix).max() * np.abs(v).max()
    np.testing.assert_allclose(got, v @ matrix.T, rtol=0, atol=1e-12 * scale)


@pytest.mark.parametrize("K", [0.5, 336.0, 1.0e4])
def test_fd_solve_inverts_apply_stencil(K: float) -> None:
    op = BandOperator(K)
    nodes = 128
    h = 2.0 * np.pi / nodes
    rng = np.random.default_rng(11)
    q = rng.standard_normal(nodes)
    v = op.fd_solve(q)
    np.testing.assert_allclose(op.apply_stencil(v, h), q, rtol=0, atol=1e-9 * np.abs(q).max())
    # the same as an independent dense solve of the stencil matrix
    dense = np.linalg.solve(stencil_matrix(op, nodes), q)
    np.testing.assert_allclose(v, dense, rtol=0, atol=1e-9 * np.abs(dense).max())
    # and the other way round
    np.testing.assert_allclose(op.fd_solve(op.apply_stencil(q, h)), q, rtol=0, atol=1e-9)


@pytest.mark.parametrize("K", [3.0, 336.0])
@pytest.mark.parametrize("f", PERIODIC, ids=[str(f) for f in PERIODIC])
def test_fd_solve_converges_to_a_manufactured_solution_at_second_order(
    K: float, f: sp.Expr
) -> None:
    """``L_h zeta_h = L[zeta]`` (the specification) gives ``zeta_h - zeta = O(h^2)``."""
    op = BandOperator(K)
    errors = []
    for nodes in (64, 128, 256, 512):
        theta = grid(nodes)
        q = spec_numeric(f, K)(theta)
        zeta = derivative_numeric(f, 0)(theta)
        errors.append(np.abs(op.fd_solve(q) - zeta).max() / np.abs(zeta).max())
    rates = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(np.abs(rates - 2.0) < 0.1), rates


# --------------------------------------------------------------------------------------------
# The point contact of the contact solver is P times the Green's function (series)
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
    sol = solve_contact(a, r * a, K)
    assert sol.regime == "point"
    assert sol.zones == [(0.0, 0.0)]
    P = r / float(series_green(0.0, K)[0])
    assert sol.load_parameter == pytest.approx(P, rel=1e-10)
    assert len(sol.line_loads) == 1
    assert sol.line_loads[0].theta == 0.0
    assert sol.line_loads[0].magnitude == pytest.approx(P, rel=1e-10)
    assert sol.point_load == pytest.approx(P, rel=1e-10)
    assert sol.half_angle == 0.0
    sample = slice(None, None, 97)
    reference = P * series_green(sol.theta[sample], K)
    np.testing.assert_allclose(sol.zeta[sample], reference, rtol=1e-9)
    # the band touches at theta = 0 only
    gap = FlatRoad().gap(a, r * a, sol.theta)
    outside = np.isfinite(gap) & (sol.theta != 0.0)
    assert np.all(sol.zeta[outside] > gap[outside])


@pytest.mark.parametrize("K", [100.0, 336.0, 1000.0])
def test_point_to_patch_transition_at_green_function_threshold(K: float) -> None:
    a = 0.35
    r = point_threshold(K)
    below = solve_contact(a, r * (1.0 - 1e-6) * a, K)
    above = solve_contact(a, r * (1.0 + 1e-6) * a, K)
    assert below.regime == "point"
    assert above.regime == "patch"
    assert 0.0 < above.half_angle < 1e-5  # the patch grows out of the point continuously
    assert above.load_parameter == pytest.approx(below.load_parameter, rel=1e-5)
    further = solve_contact(a, r * 1.05 * a, K)
    assert further.half_angle > 100.0 * above.half_angle


def test_point_contact_on_a_drum() -> None:
    a, H, K, R = 0.35, 0.005, 336.0, 0.8
    drum = Drum(R)
    sol = solve_contact(a, H, K, drum)
    assert sol.regime == "point"
    g0 = float(drum.gap(a, H, 0.0))
    assert g0 == pytest.approx(H / a, rel=1e-12)  # the drum's top is at the level-road height
    P = g0 / float(series_green(0.0, K)[0])
    assert sol.load_parameter == pytest.approx(P, rel=1e-10)
    np.testing.assert_allclose(sol.zeta[::128], P * series_green(sol.theta[::128], K), rtol=1e-9)


@pytest.mark.parametrize("K", [336.0, 1000.0])
def test_discrete_point_contact_matches_green_function(K: float) -> None:
    a = 0.35
    r = 0.5 * point_threshold(K)
    sol = solve_contact(a, r * a, K, method="discrete", nodes=4096)
    assert sol.regime == "point"
    assert len(sol.line_loads) == 1
    assert abs(sol.line_loads[0].theta) < 1e-12
    P = r / float(series_green(0.0, K)[0])
    # the FD Green's function differs from G by O(h^2)
    assert sol.load_parameter == pytest.approx(P, rel=1e-5)
    assert sol.line_loads[0].magnitude == pytest.approx(P, rel=1e-5)
