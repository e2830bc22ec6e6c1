"""The band operator of Eq. (12), held once, in every form the solvers need.

The static band of the report (Eq. 12) is

    L[zeta] = zeta'''' + 2 zeta'' + (1 + K) zeta = q,        q = pbar/alpha^2,

a constant-coefficient operator on the circle.  On a Fourier mode ``exp(i n theta)`` it is a
number, its symbol.  With ``u = n^2 - 1`` the report's symbol is ``u^2 + K``: the rigid
translation ``n = 1`` is resisted by the foundation alone, every other mode also by bending.
This module writes the symbol as

    Lhat(n) = E(u) + i n O(u),        u = n^2 - 1,

with a polynomial ``E`` (the even part) and ``O`` (the odd part, for operators with first or
third derivatives), and derives every other form from those two polynomials:

* the coefficients ``c_k`` of ``L = sum_k c_k d^k/dtheta^k``, to apply ``L`` to a function given
  with its derivatives (the pressure that holds the band on a surface, Eq. 16);
* the spectral application by FFT (the residuals of Eqs. 4-12);
* the second-order finite-difference form, with ``-d^2/dtheta^2`` replaced by ``-delta^2/h^2``
  and ``d/dtheta`` by the central difference: its stencil, its symbol
  ``E(u_h) + i s_h O(u_h)`` with ``u_h = (4/h^2) sin^2(m h/2) - 1`` and ``s_h = sin(m h)/h``,
  and its inverse by FFT (the compliance of the discretised contact problem);
* the characteristic roots, and from them the closed-form solutions of ``L[zeta] = 0`` on a
  free arc and the periodic Green's function (the band under a unit line load), written in
  :mod:`tireshell.band.closed_forms` and inherited from its :class:`ClosedForms`.

A new term of the band equation (a hoop tension, the convective terms of rolling) is a new
coefficient of ``E`` or ``O`` in :attr:`BandOperator.even` / :attr:`BandOperator.odd`, and every
solver, the report's criterion and the residuals take it from there.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (10)-(12).
.. [2] Flügge, W., "Stresses in Shells", Springer, 1960 (the ring operator ``(n^2 - 1)^2``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..common.checks import (
    as_float_array,
    broadcast_checked,
    check_nonnegative,
    check_single,
    reject_first,
)
from ..common.errors import ParameterError
from .closed_forms import ClosedForms
from .polynomials import (
    add,
    centred_sum,
    horner,
    horner_apply,
    kernel_polynomial,
    periodic_convolve,
    polynomial_in,
)

__all__ = [
    "BandOperator",
    "check_tension_group",
    "periodic_convolve",
    "stability_margin",
    "stiffness_margin",
]

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]
Coefficient = Any  # a float, or an array of them for vectorised scalar kernels


@dataclass(frozen=True, eq=False)
class BandOperator(ClosedForms):
    """The band operator ``L`` of Eq. (12): ``zeta'''' + 2 zeta'' + (1 + K) zeta``.

    Parameters
    ----------
    K : float or array_like
        Foundation ratio ``kbar/alpha^2`` (Eq. 17) [-], ``>= 0``.  An array gives one operator
        per element for the vectorised kernels (:meth:`symbol`, :meth:`derivative_coefficients`,
        :meth:`apply_to_jet`); the grid methods need a single ``K``.
    S : float or array_like, optional
        Tension group ``T a^2/(E I) = 12 p_i a^3/(E h^3)`` of the inflated band [-]
        (:attr:`even`); default 0, the report's Eq. (12).
    M : float, optional
        Speed group of steady rolling, ``wbar^2/alpha^2`` with ``wbar = V sqrt(rho/E)`` [-]
        (:attr:`even`); default 0, the band at rest.
    D : float, optional
        Damping group of steady rolling, ``cbar wbar/alpha^2`` with ``cbar = c/(h sqrt(rho
        E))`` [-] (:attr:`odd`); default 0.

    Examples
    --------
    The symbol is ``(n^2 - 1)^2 + K``; the rigid translation ``n = 1`` feels the foundation
    only:

    >>> op = BandOperator(336.0)
    >>> op.symbol(np.array([0.0, 1.0, 2.0]))
    array([337., 336., 345.])
    >>> op.derivative_coefficients
    (337.0, 0.0, 2.0, 0.0, 1.0)
    """

    K: Coefficient
    S: Coefficient = 0.0
    M: float = 0.0
    D: float = 0.0

    def __post_init__(self) -> None:
        k = check_nonnegative("K", self.K)
        object.__setattr__(self, "K", float(k) if k.ndim == 0 else k)
        t = as_float_array("S", self.S)
        reject_first("S", t, ~np.isfinite(t), "finite")
        broadcast_checked(K=k, S=t)  # mismatched shapes are named, not NumPy's error
        object.__setattr__(self, "S", float(t) if t.ndim == 0 else t)
        _check_stable(self.K, self.S)
        if not (_is_zero(self.M) and _is_zero(self.D)):
            self._check_rolling()

    def _check_rolling(self) -> None:
        """The rolling terms: single finite numbers, ``M >= 0``, and every mode still stiff."""
        m = check_single("M", self.M, check_nonnegative("M", self.M))
        d = check_single("D", self.D, as_float_array("D", self.D))
        reject_first("D", np.asarray(d), ~np.isfinite(np.asarray(d)), "finite")
        object.__setattr__(self, "M", float(m))
        object.__setattr__(self, "D", float(d))
        if np.ndim(self.K) or np.ndim(self.S):
            raise ParameterError("K", self.K, "a single number for a rolling band")
        margin = float(np.min(stiffness_margin(self.even)))
        if margin <= 0.0:
            raise ParameterError(
                "M",
                self.M,
                "below the standing-wave value, where a mode of the steady symbol "
                f"E(n^2 - 1) loses its stiffness (least value here {margin:.6g})",
            )

    # ------------------------------------------------------------------ the two polynomials

    @property
    def even(self) -> tuple[Coefficient, ...]:
        """Coefficients of ``E(u)``, lowest power first: ``K + S u + u^2 - M (u + 2)``.

        Eq. (12) of the report has ``S = M = 0``; the band linearised about its inflated state
        carries the hoop tension ``T = p_i b a`` and gains ``S u`` with the tension group
        ``S = T a^2/(E I) = 12 p_i a^3/(E h^3)`` (a membrane prestress ``T`` adds
        ``-T/a^2 (w'' + w)`` to the ring's radial equation, i.e. ``S (n^2 - 1)`` per mode).

        Steady rolling at ``V = w a`` (Eq. 9 in the road frame, ``d/dt -> d/dt - w d/dtheta``,
        issue 8 point 4): the convected radial inertia ``zeta_tautau/alpha^2 -> (wbar^2/alpha^2)
        zeta''`` (symbol ``-M n^2``) and the centrifugal pressure ``rho h a w^2 (1 - zeta)``,
        whose ``-zeta`` part softens every mode by ``M``: together ``-M (n^2 + 1) = -M (u + 2)``.
        (Its constant part, a uniform outward pressure, grows the band; see
        :meth:`centrifugal_growth`.)
        """
        if self.M == 0.0:
            return (self.K, self.S, 1.0)
        return (self.K - 2.0 * self.M, self.S - self.M, 1.0)

    @property
    def odd(self) -> tuple[Coefficient, ...]:
        """Coefficients of ``O(u)`` (symbol ``E(u) + i n O(u)``): ``-D`` when rolling damped.

        Eq. (12) has none.  Steady rolling (Eq. 9 in the road frame, ``d/dt -> d/dt -
        w d/dtheta``) turns the damping pressure ``-c dzeta/dt`` into ``c w zeta'``: the odd
        term ``-D zeta'`` of ``L``, symbol ``-i D n``.
        """
        return () if self.D == 0.0 else (-self.D,)

    @property
    def is_symmetric(self) -> bool:
        """True when ``L`` has even derivatives only (real symbol, symmetric solutions)."""
        return not any(np.any(np.asarray(c) != 0.0) for c in self.odd)

    def centrifugal_growth(self) -> float:
        """Uniform radial displacement ``zeta_0`` of the band rolling at the speed group ``M``.

        The constant part of the centrifugal pressure ``rho h a w^2 (1 - zeta)`` is a uniform
        outward pressure, ``-M`` in the units of ``q`` (Eq. 12); the breathing mode ``n = 0``
        (symbol ``E(-1) = 1 + K - S - M``) carries it: ``zeta_0 = -M/(1 + K - S - M)``,
        negative (outward).  Deflections are measured against the band at rest, so the gap a
        rolling band must close is ``g - zeta_0``.

        Returns
        -------
        float
            ``zeta_0`` [-]; 0 at rest.

        Examples
        --------
        >>> BandOperator(9.0, M=1.0).centrifugal_growth()
        -0.1111111111111111
        """
        op = self.scalar()
        return -op.M / float(horner(op.even, -1.0)) if op.M else 0.0

    # ------------------------------------------------------------------ derivative form

    @cached_property
    def derivative_coefficients(self) -> tuple[Coefficient, ...]:
        """``c_k`` of ``L = sum_k c_k d^k/dtheta^k``, ``k = 0..4``.

        ``E(u)`` with ``u`` the operator ``-d^2/dtheta^2 - 1``, plus ``O(u) d/dtheta``.
        """
        u = (-1.0, 0.0, -1.0)  # -1 - D^2
        total = polynomial_in(u, self.even, start=(1.0,))
        if not self.is_symmetric:
            total = add(total, polynomial_in(u, self.odd, start=(0.0, 1.0)))
        return tuple(total)

    @property
    def order(self) -> int:
        """Highest derivative in ``L`` (4 for the band)."""
        return len(self.derivative_coefficients) - 1

    def apply_to_jet(self, jet: ArrayLike) -> FloatArray:
        """``L[f]`` from ``f`` and its derivatives: ``sum_k c_k jet[k]``.

        Parameters
        ----------
        jet : array_like
            Rows ``k = 0..order``: ``f`` and its ``theta``-derivatives (more rows are ignored).

        Returns
        -------
        ndarray
            ``L[f]``, the shape of one row [-].

        Examples
        --------
        On ``f = cos(theta)`` (rows ``cos, -sin, -cos, sin, cos`` at ``theta = 0``):

        >>> float(BandOperator(10.0).apply_to_jet([1.0, 0.0, -1.0, 0.0, 1.0]))
        10.0
        """
        rows = np.asarray(jet, dtype=float)
        coefficients = self.derivative_coefficients
        if rows.shape[0] < len(coefficients):
            raise ParameterError("jet", f"{rows.shape[0]} rows", f">= {len(coefficients)} rows")
        return sum((c * rows[k] for k, c in enumerate(coefficients)), np.zeros(rows.shape[1:]))

    # ------------------------------------------------------------------ Fourier forms

    def symbol(self, n: ArrayLike) -> Any:
        """``Lhat(n) = E(n^2 - 1) + i n O(n^2 - 1)``: ``L`` on ``exp(i n theta)`` [-].

        Real (a float array) for a symmetric operator, complex otherwise.

        Parameters
        ----------
        n : array_like
            Wave numbers (circumferential harmonics) [-].

        Returns
        -------
        ndarray
            ``Lhat(n)`` [-].
        """
        m = np.asarray(n, dtype=float)
        return self._evaluate((m - 1.0) * (m + 1.0), m)

    def _evaluate(self, u: FloatArray, s: FloatArray) -> Any:
        value = horner(self.even, u)
        if self.is_symmetric:
            return value
        return value + 1j * s * horner(self.odd, u)

    def apply(self, values: ArrayLike) -> FloatArray:
        """``L[values]`` spectrally, for samples on ``theta_j = 2 pi j/N`` (last axis).

        Exact for band-limited fields; the Nyquist mode of an even grid has no odd derivative.

        Parameters
        ----------
        values : array_like
            Samples of ``zeta`` [-] at ``N`` equally spaced angles from ``theta = 0`` (last axis).

        Returns
        -------
        ndarray
            ``L[values]``, same shape [-].

        Examples
        --------
        >>> theta = 2 * np.pi * np.arange(32) / 32
        >>> bool(np.allclose(BandOperator(10.0).apply(np.cos(theta)), 10 * np.cos(theta)))
        True
        """
        v = as_float_array("values", values)
        nodes = v.shape[-1]
        m = np.fft.rfftfreq(nodes, d=1.0 / nodes)
        multiplier = np.asarray(self.scalar().symbol(m), dtype=complex)
        if nodes % 2 == 0 and not self.is_symmetric:
            multiplier[-1] = multiplier[-1].real
        return np.fft.irfft(np.fft.rfft(v, axis=-1) * multiplier, n=nodes, axis=-1)

    # ------------------------------------------------------------------ finite differences

    def fd_symbol(self, nodes: int) -> Any:
        """Eigenvalues of the second-order finite-difference ``L`` on ``nodes`` points.

        For the ``rfft`` modes ``m = 0..nodes/2``: ``E(u_h) + i s_h O(u_h)`` with
        ``u_h = (4/h^2) sin^2(m h/2) - 1``, ``s_h = sin(m h)/h``, ``h = 2 pi/nodes``; they tend
        to :meth:`symbol` as ``h -> 0``, with an error of order ``h^2``.

        Parameters
        ----------
        nodes : int
            Grid size ``N``.

        Returns
        -------
        ndarray
            The eigenvalues for ``m = 0..N/2`` [-] (real for a symmetric operator); computed
            once per grid size and returned read-only.
        """
        op = self.scalar()
        known = isinstance(nodes, int | np.integer)  # anything else fails below, as it did
        if known and nodes in self._fd_symbols:
            return self._fd_symbols[nodes]
        h = 2.0 * np.pi / nodes
        m = np.fft.rfftfreq(nodes, d=1.0 / nodes)
        u = (4.0 / h**2) * np.sin(0.5 * m * h) ** 2 - 1.0
        symbol = _read_only(op._evaluate(u, np.sin(m * h) / h))
        if known:
            self._fd_symbols[nodes] = symbol
        return symbol

    # the difference forms already built, per grid size and per step: the contact solver asks
    # for the same ones many times per solve (the operator is frozen, so they never go stale)

    @cached_property
    def _fd_symbols(self) -> dict[int, Any]:
        return {}

    @cached_property
    def _stencils(self) -> dict[float, FloatArray]:
        return {}

    @staticmethod
    def difference_kernels(spacing: float) -> tuple[FloatArray, FloatArray]:
        """The 3-point kernels of the difference form: ``u_h`` and ``d/dtheta``.

        ``u_h v = -(v_{i+1} - 2 v_i + v_{i-1})/h^2 - v_i`` (the discrete ``u = -d^2 - 1``) and
        ``(v_{i+1} - v_{i-1})/(2h)``, as weights of the offsets ``-1, 0, 1``.  Every difference
        form of ``L`` (stencil, Horner application, the second-order system of the contact
        solver) is built from these two.

        Parameters
        ----------
        spacing : float
            Grid step ``h`` [rad].

        Returns
        -------
        u, d : ndarray
            The weights of ``u_h`` and of the central first difference, 3 each.

        Examples
        --------
        >>> u, d = BandOperator.difference_kernels(1.0)
        >>> u.tolist(), d.tolist()
        ([-1.0, 1.0, -1.0], [-0.5, 0.0, 0.5])
        """
        h = float(spacing)
        u = np.array([-1.0, 2.0, -1.0]) / h**2 - np.array([0.0, 1.0, 0.0])
        return u, np.array([-0.5, 0.0, 0.5]) / h

    def stencil(self, spacing: float) -> FloatArray:
        """Weights ``w_j`` of the difference form, ``(L_h v)_i = sum_j w_j v_{i+j}``.

        Offsets ``j = -q..q`` (``q = 2`` for the band), in that order.

        Parameters
        ----------
        spacing : float
            Grid step ``h`` [rad].

        Returns
        -------
        ndarray
            The ``2 q + 1`` weights; computed once per step and returned read-only.

        Examples
        --------
        >>> BandOperator(0.0).stencil(1.0)
        array([ 1., -2.,  3., -2.,  1.])
        """
        op = self.scalar()
        h = float(spacing)
        if h in self._stencils:
            return self._stencils[h]
        u, d = self.difference_kernels(h)
        weights = kernel_polynomial(u, op.even, np.array([1.0]))
        if not op.is_symmetric:
            weights = centred_sum(weights, kernel_polynomial(u, op.odd, d))
        weights = _read_only(weights)
        if h == h and h != 0.0:  # NaN never matches itself; 0.0 and -0.0 would share a key
            self._stencils[h] = weights
        return weights

    def apply_stencil(self, values: ArrayLike, spacing: float) -> FloatArray:
        """``L_h[values]`` on a periodic grid of step ``spacing`` (last axis).

        By :meth:`act` with the kernels of :meth:`difference_kernels`: nested application
        (``K v + u_h[u_h[v]]`` for Eq. 12) keeps the rounding of the factored symbol instead of
        summing weights of size ``1/h^4``.

        Parameters
        ----------
        values : array_like
            Periodic samples [-] (last axis).
        spacing : float
            Grid step ``h`` [rad].

        Returns
        -------
        ndarray
            ``L_h[values]``, same shape [-].

        Examples
        --------
        >>> h = 2 * np.pi / 64
        >>> v = np.cos(2 * np.pi * np.arange(64) / 64)
        >>> op = BandOperator(3.0)
        >>> bool(np.allclose(op.apply_stencil(v, h), op.fd_symbol(64)[1] * v))
        True
        """
        v = as_float_array("values", values)
        u, d = self.difference_kernels(spacing)
        # act() applies u = -d^2 - 1 as -second(x) - x: pass the kernel's d^2 part
        second = -(u + np.array([0.0, 1.0, 0.0]))
        return self.scalar().act(
            v, lambda x: periodic_convolve(x, second), lambda x: periodic_convolve(x, d)
        )

    def act(
        self,
        value: Any,
        second_derivative: Callable[[Any], Any],
        first_derivative: Callable[[Any], Any] | None = None,
    ) -> Any:
        """``L[value]`` in any representation in which ``d^2/dtheta^2`` (and ``d/dtheta``) act.

        ``E(u)[value] + O(u)[value']`` with ``u = -d^2/dtheta^2 - 1``, by Horner's rule in
        ``u``; ``value`` may be anything that adds and scales (samples, coefficient arrays of a
        polynomial).  The difference form passes the second difference, the flat-road criterion
        the action of ``d^2/dtheta^2`` on powers of ``sec(theta)``.

        Parameters
        ----------
        value : array_like
            The function, in the chosen representation.
        second_derivative : callable
            ``d^2/dtheta^2`` in that representation.
        first_derivative : callable, optional
            ``d/dtheta``; needed only when the operator has odd derivatives.

        Returns
        -------
        object
            ``L[value]``, in the same representation.

        Examples
        --------
        On ``cos(n theta)`` represented by its amplitude, ``d^2 -> -n^2``:

        >>> float(BandOperator(336.0).act(1.0, lambda x: -4.0 * x))
        345.0
        """

        def u(x: Any) -> Any:
            return -second_derivative(x) - x

        out = horner_apply(u, self.even, value)
        if not self.is_symmetric:
            if first_derivative is None:
                raise ParameterError(
                    "first_derivative", None, "given for an operator with odd terms"
                )
            out = out + horner_apply(u, self.odd, first_derivative(value))
        return out

    def fd_solve(self, rhs: ArrayLike) -> FloatArray:
        """Periodic solution ``v`` of ``L_h[v] = rhs`` on ``len(rhs)`` points, by FFT.

        Parameters
        ----------
        rhs : array_like
            Samples of the right-hand side, a pressure ``q`` [-], at ``theta_j = 2 pi j/N``
            (last axis).

        Returns
        -------
        ndarray
            ``v`` [-], same shape.

        Examples
        --------
        >>> op = BandOperator(336.0)
        >>> q = np.cos(2 * np.pi * np.arange(64) / 64)
        >>> bool(np.allclose(op.apply_stencil(op.fd_solve(q), 2 * np.pi / 64), q))
        True
        """
        q = as_float_array("rhs", rhs)
        nodes = q.shape[-1]
        return np.fft.irfft(np.fft.rfft(q, axis=-1) / self.fd_symbol(nodes), n=nodes, axis=-1)

    def scalar(self) -> BandOperator:
        """This operator, checked to have a single ``K`` (grid methods and closed forms).

        Returns
        -------
        BandOperator
            ``self``.

        Raises
        ------
        ParameterError
            If ``K`` is an array.
        """
        if np.ndim(self.K) != 0:
            raise ParameterError("K", self.K, "a single number for a grid or closed form")
        return self


def _is_zero(value: object) -> bool:
    """True for a plain number equal to 0 (anything else is checked as given)."""
    return isinstance(value, int | float) and not isinstance(value, bool) and value == 0.0


def _read_only(array: NDArray[Any]) -> NDArray[Any]:
    """``array``, made read-only (it is cached and shared by every caller)."""
    array.flags.writeable = False
    return array


def stability_margin(K: ArrayLike, S: ArrayLike) -> FloatArray:
    """Least symbol ``(n^2 - 1)^2 + S (n^2 - 1) + K`` over the modes ``n = 0, 2, 3, ...``.

    The rigid translation ``n = 1`` has the symbol ``K`` whatever ``S``; every other mode must
    stay stiff: a margin ``<= 0`` is a band that buckles (an external pressure, ``S < 0``, buckles
    mode ``n`` at ``S = -(u^2 + K)/u``: the free ring in ``n = 2`` at ``S = -3``, Levy's
    ``3 E I/a^3``) or whose breathing mode ``n = 0`` has lost its stiffness (``S >= 1 + K``).

    Parameters
    ----------
    K : array_like
        Foundation ratio [-].
    S : array_like
        Tension group ``T a^2/(E I)`` [-].

    Returns
    -------
    ndarray
        The least symbol over ``n != 1`` [-].

    Examples
    --------
    >>> float(stability_margin(0.0, -3.0))  # the free ring at its buckling pressure
    0.0
    >>> float(stability_margin(336.0, 0.0))  # n = 2: 9 + 336
    337.0
    """
    k, t = np.broadcast_arrays(np.asarray(K, dtype=float), np.asarray(S, dtype=float))
    # the quadratic in u is least at u = -S/2: the modes on either side of it, and n = 0, 2
    n_star = np.sqrt(np.maximum(-0.5 * t + 1.0, 4.0))
    candidates = [np.zeros_like(t), np.full_like(t, 2.0), np.floor(n_star), np.ceil(n_star)]
    u = [n * n - 1.0 for n in candidates]
    return np.min([v * v + t * v + k for v in u], axis=0)


def stiffness_margin(even: tuple[Coefficient, ...]) -> FloatArray:
    """Least value of a quadratic ``E(u) = e0 + e1 u + u^2`` over every mode ``u = n^2 - 1``.

    Over ``n = 0, 1, 2, ...`` (the rigid translation ``n = 1`` included): the quadratic is
    least at ``u = -e1/2``, so the modes on either side of it and ``n = 0, 1`` are enough.

    Parameters
    ----------
    even : tuple
        ``(e0, e1, 1)``, the coefficients of :attr:`BandOperator.even` [-].

    Returns
    -------
    ndarray
        ``min_n E(n^2 - 1)`` [-].

    Examples
    --------
    >>> float(stiffness_margin((336.0, 0.0, 1.0)))  # n = 1: K
    336.0
    >>> float(stiffness_margin((336.0 - 40.0, -20.0, 1.0)))  # M = 20: n = 3, 64 - 160 + 296
    200.0
    """
    e0, e1 = (np.asarray(c, dtype=float) for c in even[:2])
    n_star = np.sqrt(np.maximum(1.0 - 0.5 * e1, 0.0))
    candidates = [np.zeros_like(e1), np.ones_like(e1), np.floor(n_star), np.ceil(n_star)]
    return np.min([(n * n - 1.0) ** 2 + e1 * (n * n - 1.0) + e0 for n in candidates], axis=0)


def check_tension_group(S: object) -> float:
    """A single finite tension group ``S = 12 p_i a^3/(E h^3)`` [-], as a float.

    Its range depends on ``K`` (:func:`stability_margin`), checked with the operator.

    Parameters
    ----------
    S : object
        The tension group as given.

    Returns
    -------
    float
        ``S`` [-].

    Raises
    ------
    ParameterError
        If ``S`` is not a single finite number.

    Examples
    --------
    >>> check_tension_group(12)
    12.0
    """
    return check_single("S", S, as_float_array("S", S))  # type: ignore[arg-type]


def _check_stable(K: Coefficient, S: Coefficient) -> None:
    margin = stability_margin(K, S)
    reject_first(
        "S",
        np.broadcast_to(np.asarray(S, dtype=float), margin.shape),
        margin <= 0.0,
        lambda i: (
            "such that every mode but the rigid translation stays stiff: "
            "(n^2-1)^2 + S (n^2-1) + K > 0 for n = 0, 2, 3, ... (a band past buckling, or "
            "without breathing stiffness, has no static state)"
        ),
    )
