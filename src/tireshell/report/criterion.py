"""The report's patch-end criterion on the flat road, Eq. (16).

Inside the patch the band is held on the road shape (13).  The pressure needed to hold it there
follows from Eq. (12), ``q(theta) = L[zeta]`` on ``zeta = 1 - cos(theta0) sec(theta)``, and the
report puts the patch end where ``q`` vanishes (Eq. 16).

The band operator is ``L = E(u)`` with ``u = -d^2/dtheta^2 - 1``
(:class:`~tireshell.band.operator.BandOperator`), and ``d^2/dtheta^2`` maps powers of
``s = sec(theta)`` to powers of ``s`` (``(s^n)'' = n (n + 1) s^(n+2) - n^2 s^n``), so

    q = E(-1) - cos(theta0) M(s),        M(s) = E(u)[sec],

a polynomial equation in ``s``.  For Eq. (12), ``E(u) = K + u^2``, ``u[sec] = -2 s^3`` and
``u^2[sec] = 24 s^5 - 16 s^3``: Eq. (16) is the quintic

    cos(theta0) (24 s^5 - 16 s^3 + K s) = 1 + K.

Writing ``s = 1 + v`` and ``r = H/a = 1 - cos(theta0)`` gives

    Q(v) = (72 + K) v + 192 v^2 + 224 v^3 + 120 v^4 + 24 v^5 = ((8 + K) r - 7) / (1 - r),

whose coefficients are all positive: ``Q`` is increasing and convex on ``v >= 0``, so the root is
unique, exists exactly when ``(8 + K) r > 7``, and Newton's method started from an upper bound
converges monotonically.  The threshold deflection below which Eq. (16) has no root is therefore

    H_min / a = 7 / (K + 8):

below it ``q`` is negative everywhere on the shape (13) (even at the centre), the criterion
predicts no patch, and the band touches the road at one point.

**The inflated band.**  With the tension group ``S``
(:class:`~tireshell.band.operator.BandOperator`, ``E(u) = K + S u + u^2``) the same steps
give ``M(s) = 24 s^5 - (16 + 2 S) s^3 + K s``,
``E(-1) = 1 - S + K`` and

    Q(v) = (72 + K - 6 S) v + (192 - 6 S) v^2 + (224 - 2 S) v^3 + 120 v^4 + 24 v^5
         = ((8 + K - 2 S) r - (7 - S)) / (1 - r),

so the root stays unique (and Newton's method monotone) while every coefficient is positive,
``S < min(32, 12 + K/6)``; larger ``S`` is refused (:func:`check_quintic_tension`).  The
threshold becomes ``H_min/a = (7 - S)/(8 + K - 2 S)`` (0 for ``S >= 7``).  For ``S > 7`` the
pressure at the edge of the intersection, ``1 - S + (16 + 2 S) sec^2(theta0) - 24 sec^4(theta0)``,
can be positive: Eq. (16) then has no root inside the intersection, and the criterion's patch is
the whole intersection (``half_angle = theta0``, with the pressure :attr:`PatchEnd.end_pressure`
left at its end).

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Section IV, Eqs. (12)-(16).
.. [2] Dekker, T. J., "A floating-point technique for extending the available precision",
   Numer. Math. 18 (1971) 224-242 (the error-free sums and products of the threshold test).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..band.geometry import check_theta, check_theta0, shape_derivatives
from ..band.operator import BandOperator
from ..common.checks import (
    as_float_array,
    broadcast_checked,
    check_deflection,
    check_nonnegative,
    check_positive,
    check_range,
    check_scalar_positive,
    reject_first,
    scalar_or_array,
)
from ..common.errors import ParameterError
from ..common.records import plain
from .quintic import flat_road_polynomial, solve_quintic, taylor_at_one, threshold_excess

__all__ = [
    "K_MAX",
    "PatchEnd",
    "check_K",
    "check_deflection_ratio",
    "check_quintic_tension",
    "flat_road_polynomial",
    "interior_pressure",
    "min_deflection",
    "min_deflection_ratio",
    "report_patch_end",
    "report_patch_length",
    "taylor_at_one",
]

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

#: Largest K accepted (a bound on the input range, well past any tire: measured K are in the
#: hundreds); beyond it the band is in the rigid-foundation limit for all practical purposes.
K_MAX = 1.0e12


def check_K(K: ArrayLike) -> FloatArray:
    """Validate the foundation ratio ``K`` (Eq. 17): finite, ``0 < K <= 1e12``.

    Parameters
    ----------
    K : array_like
        Foundation ratio [-].

    Returns
    -------
    ndarray
        ``K`` as a float array.

    Examples
    --------
    >>> float(check_K(336))
    336.0
    """
    k = check_positive("K", K)
    reject_first("K", k, k > K_MAX, f"in (0, {K_MAX:g}]")
    return k


def check_deflection_ratio(ratio: ArrayLike) -> FloatArray:
    """Validate the deflection ratio ``H/a``: ``0 <= H/a < 1``.

    Parameters
    ----------
    ratio : array_like
        ``H/a`` [-].

    Returns
    -------
    ndarray
        The ratio as a float array.

    Examples
    --------
    >>> float(check_deflection_ratio(0.07))
    0.07
    """
    return check_range("deflection_ratio", ratio, 0.0, 1.0, high_open=True)


def check_quintic_tension(K: ArrayLike, S: ArrayLike) -> BandOperator:
    """The band operator for Eq. (16) with the tension group ``S``, its quintic root unique.

    The coefficients of ``Q(v)`` (module docstring) are ``72 + K - 6 S``, ``192 - 6 S``,
    ``224 - 2 S``, 120 and 24: all positive, and the root of Eq. (16) unique, exactly while
    ``S < min(32, 12 + K/6)``.

    Parameters
    ----------
    K : array_like
        Foundation ratio (Eq. 17) [-].
    S : array_like
        Tension group ``12 p_i a^3/(E h^3)`` [-], broadcast against ``K``.

    Returns
    -------
    BandOperator
        ``BandOperator(K, S)``, checked also to be stable.

    Raises
    ------
    ParameterError
        If ``S`` is not finite, buckles the band, or reaches ``min(32, 12 + K/6)``.

    Examples
    --------
    >>> check_quintic_tension(336.0, 20.0).derivative_coefficients
    (317.0, 0.0, -18.0, 0.0, 1.0)
    """
    k = check_K(K)
    t = as_float_array("S", S) if np.ndim(S) else S
    op = BandOperator(k, t)
    tension, bound = np.broadcast_arrays(
        np.asarray(op.S, dtype=float), np.minimum(32.0, 12.0 + k / 6.0)
    )
    reject_first(
        "S",
        tension,
        ~(tension < bound),
        lambda i: (
            f"< min(32, 12 + K/6) = {float(bound.ravel()[i]):g} for the report criterion Eq. (16) "
            "(beyond it the quintic in sec(theta) loses its positive coefficients and its root "
            "need not be unique; method exact or discrete solves the contact)"
        ),
    )
    return op


def interior_pressure(
    theta0: ArrayLike, K: ArrayLike, theta: ArrayLike, S: ArrayLike = 0.0
) -> float | FloatArray:
    """Pressure holding the band flat, ``q = pbar/alpha^2``: Eq. (12) on the shape (13).

    ``q = L[zeta]`` with ``zeta`` of Eq. (13) and its derivatives (15); positive inward.  Its
    zero in ``theta`` is the report's patch end, Eq. (16).

    Parameters
    ----------
    theta0 : array_like
        Geometric half-angle [rad] (Eq. 14).
    K : array_like
        Foundation ratio ``kbar/alpha^2`` (Eq. 17) [-].
    theta : array_like
        Angle from the patch centre [rad], ``|theta| < pi/2``.
    S : array_like, optional
        Tension group of the inflated band [-]
        (:class:`~tireshell.band.operator.BandOperator`); default 0.

    Returns
    -------
    float or ndarray
        ``q`` [-].

    Examples
    --------
    At the patch centre ``q = (1 + K)(1 - cos theta0) - 7 cos theta0``:

    >>> t0 = 0.4
    >>> bool(np.isclose(interior_pressure(t0, 336.0, 0.0), 337 * (1 - np.cos(t0)) - 7 * np.cos(t0)))
    True
    """
    t0, k, t, tension = broadcast_checked(
        theta0=check_theta0(theta0),
        K=check_K(K),
        theta=check_theta(theta),
        S=as_float_array("S", S),
    )
    jet = shape_derivatives(2.0 * np.sin(0.5 * t0) ** 2, t, 4)  # 1 - cos(theta0) = H/a
    return scalar_or_array(BandOperator(k, tension).apply_to_jet(jet))


def min_deflection_ratio(K: ArrayLike, S: ArrayLike = 0.0) -> float | FloatArray:
    """Deflection ratio below which Eq. (16) has no root: ``H_min/a = 7/(K + 8)``.

    At ``H = H_min`` the pressure (12) needed at the patch centre is zero; below it the
    pressure is negative everywhere on the shape (13).  With the tension group ``S``,
    ``(7 - S)/(8 + K - 2 S)``, and 0 for ``S >= 7`` (module docstring).

    Parameters
    ----------
    K : array_like
        Foundation ratio (Eq. 17) [-].
    S : array_like, optional
        Tension group (:func:`check_quintic_tension`) [-]; default 0, the report's band.

    Returns
    -------
    float or ndarray
        ``H_min/a`` [-].

    Examples
    --------
    >>> min_deflection_ratio(336.0)
    0.020348837209302327
    """
    constant, m = flat_road_polynomial(check_quintic_tension(K, S))
    at_one = np.asarray(sum(m), dtype=float)  # M(1), > 0 wherever M(1) - E(-1) = 7 - S > 0
    excess_at_zero = np.asarray(at_one - constant, dtype=float)
    with np.errstate(all="ignore"):
        ratio = np.where(excess_at_zero > 0.0, excess_at_zero / at_one, 0.0)
    return scalar_or_array(ratio)


def min_deflection(radius: ArrayLike, K: ArrayLike) -> float | FloatArray:
    """Threshold deflection ``H_min = 7 a/(K + 8)`` below which Eq. (16) has no root.

    Parameters
    ----------
    radius : array_like
        Band radius ``a`` [m].
    K : array_like
        Foundation ratio (Eq. 17) [-].

    Returns
    -------
    float or ndarray
        ``H_min`` [m].

    Examples
    --------
    >>> round(min_deflection(0.35, 336.0), 6)
    0.007122
    """
    a, k = broadcast_checked(radius=check_positive("radius", radius), K=check_K(K))
    return scalar_or_array(a * np.asarray(min_deflection_ratio(k)))


def _sec_minus_one(theta: FloatArray) -> FloatArray:
    """``sec(theta) - 1 = 2 sin^2(theta/2)/cos(theta)``, without cancellation at small angles."""
    return 2.0 * np.sin(0.5 * theta) ** 2 / np.cos(theta)


@dataclass(frozen=True)
class PatchEnd:
    """Solution of the report's patch-end criterion, Eq. (16).

    Attributes
    ----------
    deflection_ratio : float or ndarray
        ``H/a`` [-].
    K : float or ndarray
        Foundation ratio (Eq. 17) [-].
    theta0 : float or ndarray
        Geometric half-angle (Eq. 14) [rad].
    half_angle : float or ndarray
        Angle of the patch end from the patch centre [rad]; 0 where ``has_patch`` is False.
    has_patch : bool or ndarray
        Whether Eq. (16) has a root, i.e. ``H/a > 7/(K + 8)``.
    S : float or ndarray
        Tension group of the inflated band [-] (0 in the report).
    end_pressure : float or ndarray
        Pressure left at the patch end [-]: 0 where Eq. (16) holds there, positive where the
        criterion's pressure stays positive on the whole intersection (``S > 7`` only) and
        ``half_angle = theta0``.
    """

    deflection_ratio: float | FloatArray
    K: float | FloatArray
    theta0: float | FloatArray
    half_angle: float | FloatArray
    has_patch: bool | BoolArray
    S: float | FloatArray = 0.0
    end_pressure: float | FloatArray = 0.0

    @property
    def min_deflection_ratio(self) -> float | FloatArray:
        """Threshold ``H_min/a = 7/(K + 8)`` below which there is no root [-]."""
        return min_deflection_ratio(self.K, self.S)

    def patch_length(self, radius: ArrayLike) -> float | FloatArray:
        """Patch length on the road, ``2 a cos(theta0) tan(half_angle)`` [m].

        Parameters
        ----------
        radius : array_like
            Band radius ``a`` [m].

        Returns
        -------
        float or ndarray
            Patch length ``L`` on the road [m]; 0 where ``has_patch`` is False.
        """
        a, r, half = broadcast_checked(
            radius=check_positive("radius", radius),
            deflection_ratio=self.deflection_ratio,
            half_angle=self.half_angle,
        )
        return scalar_or_array(2.0 * a * (1.0 - r) * np.tan(half))

    def geometric_length(self, radius: ArrayLike) -> float | FloatArray:
        """Chord of the undeformed circle, ``2 a sin(theta0)`` [m].

        Parameters
        ----------
        radius : array_like
            Band radius ``a`` [m].

        Returns
        -------
        float or ndarray
            Length of the chord the level road cuts from the undeformed circle [m].
        """
        a, t0 = broadcast_checked(radius=check_positive("radius", radius), theta0=self.theta0)
        return scalar_or_array(2.0 * a * np.sin(t0))

    def pressure(self, theta: ArrayLike) -> float | FloatArray:
        """The holding pressure (12) on the patch, ``q = L[zeta]`` of the shape (13), >= 0.

        With ``v = sec(theta) - 1``, ``v_e`` its value at the patch end and ``Q`` the quintic
        of the module docstring, ``q = cos(theta0) (Q(v_e) - Q(v))`` (Eq. 16 holds at
        ``v_e``), evaluated as ``cos(theta0) (v_e - v) sum_j Q_j sum_k v_e^k v^(j-1-k)``: every
        factor is non-negative on the patch, so the pressure is too, to the last bit, and it
        keeps its relative accuracy where the terms of Eq. (12) cancel (near the patch end
        and near the threshold).

        Parameters
        ----------
        theta : array_like
            Angle from the patch centre [rad], ``|theta| < pi/2``, broadcast against the
            solution.

        Returns
        -------
        float or ndarray
            ``q = pbar/alpha^2`` [-]; 0 outside the patch and where there is none.

        Examples
        --------
        >>> end = report_patch_end(0.05, 336.0)
        >>> t = 0.5 * end.half_angle
        >>> bool(np.isclose(end.pressure(t), interior_pressure(end.theta0, 336.0, t)))
        True
        """
        t, r, k, tension, half, rest = broadcast_checked(
            theta=check_theta(theta),
            deflection_ratio=self.deflection_ratio,
            K=self.K,
            S=self.S,
            half_angle=self.half_angle,
            end_pressure=self.end_pressure,
        )
        v_end, v = _sec_minus_one(half), _sec_minus_one(t)
        _, m = flat_road_polynomial(BandOperator(k, tension))
        coefficients = taylor_at_one(m)
        total = np.zeros(t.shape)
        for j in range(1, len(coefficients)):
            powers = sum(v_end**i * v ** (j - 1 - i) for i in range(j))
            total += coefficients[j] * powers
        on_patch = np.where((v <= v_end) & (half > 0.0), rest, 0.0)
        return scalar_or_array((1.0 - r) * np.maximum(v_end - v, 0.0) * total + on_patch)

    def fields(self, radius: ArrayLike) -> dict[str, object]:
        """The solution's SI fields for a band of ``radius`` [m], element-wise.

        Parameters
        ----------
        radius : array_like
            Band radius ``a`` [m], > 0, broadcast against the solution.

        Returns
        -------
        dict
            The keys of :meth:`to_dict`, each a float or an array of the broadcast shape.

        Examples
        --------
        >>> end = report_patch_end(np.array([0.01, 0.07]), 336.0)
        >>> end.fields(0.3)["has_patch"].tolist()
        [False, True]
        """
        a = check_positive("radius", radius)
        return {
            "radius_m": scalar_or_array(a),
            "deflection_m": np.asarray(self.deflection_ratio) * a,
            "K": self.K,
            "tension_group_S": self.S,
            "theta0_rad": self.theta0,
            "half_angle_rad": self.half_angle,
            "patch_length_m": self.patch_length(a),
            "geometric_length_m": self.geometric_length(a),
            "has_patch": self.has_patch,
            "min_deflection_m": np.asarray(self.min_deflection_ratio) * a,
        }

    def to_dict(self, radius: float) -> dict[str, object]:
        """SI JSON of the solution for a band of ``radius`` [m] (unit-suffixed keys).

        For a scalar solution (one deflection ratio and one ``K``).

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m], > 0.

        Returns
        -------
        dict
            ``radius_m``, ``deflection_m``, ``K``, ``tension_group_S``, ``theta0_rad``,
            ``half_angle_rad``, ``patch_length_m``, ``geometric_length_m``, ``has_patch`` and
            ``min_deflection_m`` (the threshold deflection ``7 a/(K + 8)``).
        """
        a = check_scalar_positive("radius", radius)
        if np.ndim(self.half_angle) != 0:
            raise ParameterError(
                "solution", f"shape {np.shape(self.half_angle)}", "a scalar solution for to_dict"
            )
        return dict(plain(self.fields(a)))


def report_patch_end(deflection_ratio: ArrayLike, K: ArrayLike, S: ArrayLike = 0.0) -> PatchEnd:
    """Patch end on the flat road by the report's criterion, Eq. (16), vectorised.

    Solves ``q(theta) = 0`` (Eq. 16) for ``theta`` in ``(0, theta0)`` as the quintic in
    ``sec(theta)`` described in the module docstring; the result is accurate to about 1e-15 rad
    (absolute) for every valid input.

    Parameters
    ----------
    deflection_ratio : array_like
        ``H/a`` [-], ``0 <= H/a < 1``.
    K : array_like
        Foundation ratio ``kbar/alpha^2`` (Eq. 17) [-], broadcast against ``deflection_ratio``.
    S : array_like, optional
        Tension group ``12 p_i a^3/(E h^3)`` of the inflated band [-], broadcast likewise,
        ``S < min(32, 12 + K/6)`` (:func:`check_quintic_tension`); default 0, the report's.

    Returns
    -------
    PatchEnd
        ``half_angle`` is 0 and ``has_patch`` False where ``H/a <= 7/(K + 8)``.

    Examples
    --------
    >>> end = report_patch_end(1.0 / 14.0, 336.0)
    >>> bool(end.has_patch), round(end.half_angle, 10)
    (True, 0.2956641974)
    >>> report_patch_end(0.01, 336.0).has_patch
    False
    """
    r0 = check_deflection_ratio(deflection_ratio)
    op = check_quintic_tension(K, S)  # K as given (a scalar stays one): the kernels broadcast
    r, k, tension = broadcast_checked(deflection_ratio=r0, K=op.K, S=op.S)
    excess = threshold_excess(r, op)
    has_patch = (excess > 0.0) & (r > 0.0)
    v = np.zeros(r.shape)
    coefficients = taylor_at_one(flat_road_polynomial(op)[1])
    if np.any(has_patch):
        q = [
            row if np.ndim(row) == 0 else np.broadcast_to(row, r.shape)[has_patch]
            for row in coefficients
        ]
        v[has_patch] = solve_quintic(excess[has_patch] / (1.0 - r[has_patch]), q)
    v, rest = _within_intersection(v, r, excess, coefficients)
    # sec(theta) = 1 + v  =>  sin^2(theta/2) = v / (2 (1 + v)), well conditioned at small theta
    half_angle = 2.0 * np.arcsin(np.sqrt(v / (2.0 * (1.0 + v))))
    theta0 = 2.0 * np.arcsin(np.sqrt(r / 2.0))
    return PatchEnd(
        deflection_ratio=scalar_or_array(r),
        K=scalar_or_array(k),
        theta0=scalar_or_array(theta0),
        half_angle=scalar_or_array(half_angle),
        has_patch=bool(has_patch) if has_patch.ndim == 0 else has_patch,
        S=scalar_or_array(tension),
        end_pressure=scalar_or_array(rest),
    )


def _within_intersection(
    v: FloatArray, r: FloatArray, excess: FloatArray, coefficients: list[object]
) -> tuple[FloatArray, FloatArray]:
    """The root ``v`` capped at the edge of the intersection, ``sec(theta0) - 1 = r/(1 - r)``,
    and the pressure ``excess - (1 - r) Q(v_edge)`` left at a capped end (0 elsewhere).

    Only a tension ``S > 7`` puts the root beyond the edge (module docstring)."""
    edge = r / (1.0 - r)
    capped = v > edge
    if not np.any(capped):
        return v, np.zeros(v.shape)
    q_edge = sum(np.asarray(c) * edge**j for j, c in enumerate(coefficients) if j)
    rest = np.where(capped, np.maximum(excess - (1.0 - r) * q_edge, 0.0), 0.0)
    return np.minimum(v, edge), rest


def report_patch_length(
    radius: ArrayLike, deflection: ArrayLike, K: ArrayLike, S: ArrayLike = 0.0
) -> float | FloatArray:
    """Patch length on the flat road by Eq. (16), ``2 a cos(theta0) tan(theta_end)``.

    Zero where the deflection is below the threshold ``7 a/(K + 8)`` (no root).

    Parameters
    ----------
    radius : array_like
        Band radius ``a`` [m].
    deflection : array_like
        Tire deflection ``H`` [m], ``0 <= H < a``.
    K : array_like
        Foundation ratio (Eq. 17) [-].
    S : array_like, optional
        Tension group (:func:`report_patch_end`) [-]; default 0.

    Returns
    -------
    float or ndarray
        Patch length on the road [m].

    Examples
    --------
    >>> round(report_patch_length(0.3556, 0.0254, 336.0), 6)
    0.201152
    """
    k = check_K(K)
    a, h0, _ = broadcast_checked(
        radius=check_positive("radius", radius),
        deflection=check_nonnegative("deflection", deflection),
        K=k,
    )
    h = check_deflection("deflection", h0, a)
    return report_patch_end(h / a, k, S).patch_length(a)
