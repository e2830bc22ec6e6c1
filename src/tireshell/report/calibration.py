"""Calibration of the foundation ratio ``K = kbar/alpha^2`` from measured footprints.

The report (Section V) characterises a tire statically by ``K`` alone and fixes it from one
measured pair (deflection, patch length).  Eq. (16) with the patch end ``theta_e`` known is
linear in ``K``: in the notation of :mod:`tireshell.report.criterion`,
``q = E(-1) - cos(theta0) M(s)`` and ``K`` enters ``E(-1)`` and ``M(s)`` as ``K`` and ``K s``,
so a single pair gives, with ``r = H/a``, ``c0 = 1 - r``, ``s = sec(theta_e) = 1 + v`` and
``tan(theta_e) = L / (2 a c0)``,

    K = (c0 M_0(s) - E_0(-1)) / (1 - c0 s) = (8 c0 - 1 + c0 R(v)) / (r - c0 v),
    R(v) = 72 v + 192 v^2 + 224 v^3 + 120 v^4 + 24 v^5,

(``M_0``, ``E_0``: the same at ``K = 0``), which requires the patch to be shorter than the
geometric chord (``r > c0 v``).  Many pairs are fitted by least squares on the patch length,
with the derivative ``dL/dK`` from implicit differentiation of Eq. (16).

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Section V.
.. [2] Smiley, R. F. and Horne, W. B., NACA TN 4110 (1958).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from typing import Any, TypeVar

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import optimize

from ..band.geometry import geometric_length
from ..band.operator import BandOperator, check_tension_group, stability_margin
from ..band.polynomials import horner
from ..common.checks import (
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
from .criterion import K_MAX, check_K, check_quintic_tension, report_patch_end
from .quintic import flat_road_polynomial, taylor_at_one

__all__ = [
    "MAX_FIT_POINTS",
    "KFit",
    "calibrate_K",
    "check_identified",
    "fit_K",
    "footprint_length_parameter",
    "radius_for_K",
]

FloatArray = NDArray[np.float64]


def _sec_minus_one(tan_theta: FloatArray) -> FloatArray:
    # sec - 1 = tan^2 / (sec + 1), exact at small angles
    return tan_theta**2 / (np.sqrt(1.0 + tan_theta**2) + 1.0)


def _derivative(coefficients: list[Any]) -> list[Any]:
    """Coefficients of the derivative of ``sum_j c_j x^j``."""
    return [j * c for j, c in enumerate(coefficients)][1:]  # type: ignore[operator]


def _in_v(K: Any, S: float = 0.0) -> tuple[Any, list[Any]]:
    """``E(-1)`` and the coefficients of ``M(1 + v)`` for the band operator of ``K`` and ``S``."""
    constant, m = flat_road_polynomial(BandOperator(K, S))
    return constant, taylor_at_one(m)


@cache
def _at_zero(S: float = 0.0) -> tuple[float, tuple[float, ...]]:
    """:func:`_in_v` at ``K = 0`` and tension ``S``, once per ``S`` (a tuple: callers cannot
    change it).  Linear in the coefficients of ``E``: the ``S = 0`` part plus ``S`` times that
    of a unit tension (taken at ``K = 1``, where the unit-tension band is stable)."""
    constant, m = _in_v(0.0)
    if S == 0.0:
        return float(constant), tuple(float(c) for c in m)
    c1, m1 = _in_v(1.0, 1.0)
    c0, m0 = _in_v(1.0)
    return float(constant + S * (c1 - c0)), tuple(
        float(a + S * (b - c)) for a, b, c in zip(m, m1, m0, strict=True)
    )


@cache
def _K_part() -> tuple[float, tuple[float, ...]]:
    """How ``K`` enters: ``d E(-1)/dK`` and ``d M(1 + v)/dK`` (the criterion is linear in K).

    Computed once; a tuple, so callers cannot change it.
    """
    c1, m1 = _in_v(1.0)
    c0, m0 = _at_zero()
    return float(c1) - c0, tuple(float(a) - b for a, b in zip(m1, m0, strict=True))


def calibrate_K(
    radius: ArrayLike, deflection: ArrayLike, patch_length: ArrayLike, S: float = 0.0
) -> float | FloatArray:
    """``K`` that makes Eq. (16) reproduce one measured (deflection, patch length) pair.

    Parameters
    ----------
    radius : array_like
        Band radius ``a`` [m].
    deflection : array_like
        Measured deflection ``H`` [m], ``0 < H < a``.
    patch_length : array_like
        Measured contact patch length ``L`` [m], ``0 <= L < 2 sqrt(H (2a - H))``.
    S : float, optional
        Tension group ``12 p_i a^3/(E h^3)`` of the inflated band, known [-]; default 0.

    Returns
    -------
    float or ndarray
        ``K`` [-].

    Raises
    ------
    ParameterError
        If the patch is not shorter than the geometric chord, or no positive ``K`` fits.

    Examples
    --------
    The report's 8:00-14 tire (1.0 in deflection, 8.0 in patch), with a radius of 14.0 in:

    >>> round(calibrate_K(0.3556, 0.0254, 0.2032), 1)
    348.6
    """
    a, h, length = broadcast_checked(
        radius=check_positive("radius", radius),
        deflection=check_nonnegative("deflection", deflection),
        patch_length=check_nonnegative("patch_length", patch_length),
    )
    check_deflection("deflection", h, a)
    reject_first("deflection", h, h == 0, "> 0 for a calibration")
    chord = np.asarray(geometric_length(a, h))
    reject_first(
        "patch_length",
        length,
        length >= chord,
        lambda i: f"< the geometric chord 2*sqrt(H*(2a-H)) = {chord.ravel()[i]:g}",
    )
    r = h / a
    c0 = 1.0 - r
    v = _sec_minus_one(0.5 * (length / a) / c0)  # (not 2 a: it overflows near the largest a)
    tension = _check_tension(S)
    constant, m = _at_zero(tension)
    dconstant, dm = _K_part()
    numerator = c0 * horner(m, v) - constant
    # dE(-1)/dK - c0 dM(s)/dK (= r - c0 v for Eq. 12), formed without cancellation
    denominator = (dconstant - dm[0]) + r * dm[0] - c0 * v * horner(dm[1:], v)
    reject_first(
        "patch_length", length, numerator <= 0.0, "such that a positive K reproduces it (Eq. 16)"
    )
    # K <= K_MAX  <=>  numerator <= K_MAX * denominator; no division when the patch is
    # within rounding of the chord
    reject_first(
        "patch_length",
        length,
        ~(numerator <= K_MAX * denominator),
        lambda i: (
            f"shorter than the chord by enough that K <= {K_MAX:g} (chord {chord.ravel()[i]:g})"
        ),
    )
    k = numerator / denominator
    if tension != 0.0:
        check_quintic_tension(k, tension)  # the K found must leave Eq. (16) its unique root
    return scalar_or_array(k)


def _check_tension(S: object) -> float:
    """A single finite tension group ``S < 32`` [-]: beyond, Eq. (16) has a unique root for no
    ``K`` (:func:`~tireshell.report.criterion.check_quintic_tension`); the range that depends
    on ``K`` is checked on the ``K`` found."""
    t = check_tension_group(S)
    if not t < 32.0:
        raise ParameterError(
            "S", t, "< 32 for the report criterion Eq. (16) (its root is unique only there)"
        )
    return t


@dataclass(frozen=True)
class KFit:
    """Least-squares calibration of ``K`` from many footprints.

    Attributes
    ----------
    K : float
        Best-fit foundation ratio [-].
    K_stderr : float
        Standard error of ``K`` from the residual variance and the Jacobian [-].
    rms_residual : float
        Root-mean-square patch-length residual [m].
    n_points : int
        Number of (deflection, patch length) pairs used.
    S : float
        Tension group of the inflated band, given [-] (0 in the report).
    """

    K: float
    K_stderr: float
    rms_residual: float
    n_points: int
    S: float = 0.0

    def to_dict(self) -> dict[str, object]:
        """SI JSON of the fit (unit-suffixed keys).

        Returns
        -------
        dict
            ``K`` and ``K_stderr`` [-], ``tension_group_S`` [-], ``rms_residual_m`` [m] and
            ``n_points``.
        """
        return {
            "K": self.K,
            "K_stderr": self.K_stderr,
            "tension_group_S": self.S,
            "rms_residual_m": self.rms_residual,
            "n_points": self.n_points,
        }


_Fit = TypeVar("_Fit", bound=KFit)


def _length_and_slope(h: FloatArray, a: float, K: float, S: float) -> tuple[FloatArray, FloatArray]:
    """Eq. (16) patch length and its derivative ``dL/dK`` (implicit differentiation)."""
    end = report_patch_end(h / a, K, S)
    half = np.asarray(end.half_angle)
    r = h / a
    c0 = 1.0 - r
    v = 1.0 / np.cos(half) - 1.0
    length = np.asarray(end.patch_length(a))
    _, q = _in_v(K, S)
    dconstant, dm = _K_part()
    # implicit differentiation of Q(v) = (r M(1) - (M(1) - E(-1)))/c0 with respect to K
    drhs = (r * dm[0] - (dm[0] - dconstant)) / c0
    dv_dK = (drhs - v * horner(dm[1:], v)) / horner(_derivative(q), v)
    with np.errstate(divide="ignore", invalid="ignore"):
        dL_dv = np.where(v > 0, 2.0 * a * c0 * (1.0 + v) / np.sqrt(v * (2.0 + v)), 0.0)
    return length, np.where(np.asarray(end.has_patch), dL_dv * dv_dK, 0.0)


#: Most data points of an Eq. (16) fit of K: the fit evaluates the criterion at every point on
#: each of its steps; 10,000 points take about 2 s.
MAX_FIT_POINTS = 10_000


def fit_K(radius: float, deflections: ArrayLike, patch_lengths: ArrayLike, S: float = 0.0) -> KFit:
    """Least-squares ``K`` from measured (deflection, patch length) pairs, with standard error.

    Minimises the sum of squared patch-length residuals of Eq. (16).  Data no ``K`` can
    explain are refused, naming the pair (its element): a zero deflection, a patch not shorter
    than the geometric chord or otherwise out of reach of Eq. (16) for ``0 < K <= 1e12``; so
    are data that do not identify ``K`` (all patches zero, or a standard error larger than the
    fitted ``K``, see :func:`check_identified`).

    Parameters
    ----------
    radius : float
        Band radius ``a`` [m].
    deflections : array_like
        Measured deflections ``H`` [m] (at least two).
    patch_lengths : array_like
        Measured patch lengths ``L`` [m], same length.
    S : float, optional
        Tension group ``12 p_i a^3/(E h^3)`` of the inflated band, known [-]; default 0.  The
        fit keeps ``K`` where the band with ``S`` is stable and Eq. (16) has a unique root
        (:func:`~tireshell.report.criterion.check_quintic_tension`).

    Returns
    -------
    KFit
        Best-fit ``K`` [-], its standard error [-], the RMS patch-length residual [m] and the
        number of pairs.

    Raises
    ------
    ParameterError
        For bad input, a pair no ``K`` explains (``where`` names its element), or data that do
        not identify ``K``.

    Examples
    --------
    Data generated from ``K = 300`` are fitted back exactly:

    >>> from tireshell.report.criterion import report_patch_length
    >>> H = np.array([0.02, 0.025, 0.03])
    >>> fit = fit_K(0.35, H, report_patch_length(0.35, H, 300.0))
    >>> round(fit.K, 6), fit.n_points
    (300.0, 3)
    """
    a = check_scalar_positive("radius", radius)
    h = np.atleast_1d(check_deflection("deflections", deflections, a))
    length = np.atleast_1d(check_nonnegative("patch_lengths", patch_lengths))
    if h.shape != length.shape or h.ndim != 1:
        raise ParameterError(
            "patch_lengths",
            f"shape {length.shape}",
            f"a 1-D array of the same length as deflections ({h.shape})",
        )
    if h.size < 2:
        raise ParameterError(
            "deflections",
            f"{h.size} point(s)",
            "at least 2 points for a fit with a standard error (use calibrate_K for one pair)",
        )
    if h.size > MAX_FIT_POINTS:
        raise ParameterError("deflections", f"{h.size} points", f"at most {MAX_FIT_POINTS}")
    reject_first("deflections", h, h == 0, "> 0 (no deflection, no footprint: nothing on K)")
    tension = _check_tension(S)
    _each_explicable(a, h, length, tension)
    # Eq. (16) has a patch where (8 + K - 2 S) H/a > 7 - S
    threshold = (7.0 - tension) * a / float(h.max()) - 8.0 + 2.0 * tension
    if not np.any(length > 0.0):
        raise ParameterError(
            "patch_lengths",
            "all zero",
            f"some > 0: zero patches only bound K (K <= {threshold:.6g}, "
            "the Eq. (16) threshold), they do not identify it",
        )
    start = _starting_K(a, h, length, tension)
    last: dict[float, tuple[FloatArray, FloatArray]] = {}

    def at(log_K: float) -> tuple[FloatArray, FloatArray]:
        """:func:`_length_and_slope` at ``K = exp(log_K)``, the last point kept (the solver
        asks for the Jacobian where it has just asked for the residuals)."""
        if log_K not in last:
            last.clear()
            last[log_K] = _length_and_slope(h, a, float(np.exp(log_K)), tension)
        return last[log_K]

    def residuals(x: FloatArray) -> FloatArray:
        return at(float(x[0]))[0] - length

    def jacobian(x: FloatArray) -> FloatArray:
        K = float(np.exp(x[0]))
        return (at(float(x[0]))[1] * K)[:, None]

    # Fit log K: keeps K positive and the problem well scaled over decades of K.
    # below K = 7a/H_max - 8 no pair has a patch (Eq. 16 threshold): a flat, useless region in
    # which the solver could stop, so the search starts above it
    k_low = max(threshold, _least_K(tension), np.exp(-20.0))
    low = np.log(k_low) + 1e-9
    sol = optimize.least_squares(
        residuals,
        [max(np.log(start), low + 1e-6)],
        jac=jacobian,
        bounds=([low], [np.log(K_MAX)]),
        xtol=1e-14,
        ftol=1e-14,
    )
    K = float(np.exp(sol.x[0]))
    res, slope = at(float(sol.x[0]))
    res = res - length
    information = float(np.sum(slope**2))
    if information == 0.0:
        raise ParameterError(
            "deflections",
            "all below the Eq. (16) threshold",
            "such that at least one has a patch at the fitted K",
        )
    dof = h.size - 1
    sigma2 = float(np.sum(res**2)) / dof
    return check_identified(
        KFit(
            K=K,
            K_stderr=float(np.sqrt(sigma2 / information)),
            rms_residual=float(np.sqrt(np.mean(res**2))),
            n_points=int(h.size),
            S=tension,
        )
    )


def _least_K(S: float) -> float:
    """Least ``K`` with which the band of tension ``S`` is stable and Eq. (16) has a unique
    root: ``K > -min_n((n^2-1)^2 + S (n^2-1))`` (the stability margin is ``K`` plus it) and
    ``K > 6 S - 72`` (:func:`~tireshell.report.criterion.check_quintic_tension`); for
    ``S >= 32`` no ``K`` serves (refused by the criterion)."""
    if S == 0.0:
        return 0.0
    return max(-float(stability_margin(0.0, S)), 6.0 * S - 72.0) * (1.0 + 1e-9) + 1e-9


def _each_explicable(a: float, h: FloatArray, length: FloatArray, S: float = 0.0) -> None:
    """Every pair must be one that some ``K`` in ``(0, K_MAX]`` reproduces (Eq. 16).

    The patch grows with ``K`` from the threshold towards the chord, so a pair is explicable
    exactly when :func:`calibrate_K` solves it (a zero patch below ``H/a = 7/8`` is the
    threshold's ``K``); its errors name the pair by its element.
    """
    try:
        calibrate_K(a, h, length, S)
    except ParameterError as exc:  # named as fit_K's arguments
        plural = {"deflection": "deflections", "patch_length": "patch_lengths"}
        raise exc.renamed(plural.get(exc.name, exc.name)) from None


def check_identified(fit: _Fit) -> _Fit:
    """The fit, or an error when its data do not identify ``K``.

    ``K`` is taken as not identifiable when its standard error exceeds ``K`` itself (the
    footprints are insensitive to ``K``: patches near the chord, where ``K`` is in the
    rigid-foundation limit, or scatter larger than ``K`` moves them); that fit is refused
    rather than printed.

    Parameters
    ----------
    fit : KFit
        A least-squares fit.

    Returns
    -------
    KFit
        ``fit`` itself, with finite ``K`` and ``K_stderr <= K``.

    Raises
    ------
    ParameterError
        Naming ``patch_lengths``, the fitted ``K`` and its standard error.

    Examples
    --------
    >>> check_identified(KFit(336.0, 2.0, 1e-4, 3)).K
    336.0
    """
    if not (np.isfinite(fit.K) and np.isfinite(fit.K_stderr) and fit.K_stderr <= fit.K):
        raise ParameterError(
            "patch_lengths",
            f"K = {fit.K:.4g} +- {fit.K_stderr:.2g}",
            "data that identify K (standard error below K): these footprints are "
            "insensitive to K (near the chord, or scatter larger than K moves them)",
        )
    return fit


def _starting_K(a: float, h: FloatArray, length: FloatArray, S: float = 0.0) -> float:
    """Median of the single-pair calibrations that are valid; 300 when none is."""
    values = []
    for hi, li in zip(h, length, strict=True):
        try:
            values.append(float(calibrate_K(a, hi, li, S)))
        except ParameterError:
            continue
    return float(np.median(values)) if values else 300.0


def radius_for_K(deflection: float, K: float, patch_length: float) -> float:
    """Radius for which one measured pair calibrates to a given ``K`` [m].

    The report quotes ``K = 336`` for the 8:00-14 tire without the radius it used; this inverts
    :func:`calibrate_K` in the radius.  For a fixed pair, ``K`` grows without bound as the
    radius falls to the one whose chord equals the patch, decreases to a minimum, and grows
    again (roughly as ``7a/H``) at large radii, where the pair nears the Eq. (16) threshold.
    The smaller root, on the branch through realistic radii, is returned.

    Parameters
    ----------
    deflection : float
        Measured deflection ``H`` [m].
    K : float
        The foundation ratio to reproduce [-].
    patch_length : float
        Measured patch length ``L`` [m].

    Returns
    -------
    float
        Band radius ``a`` [m].

    Raises
    ------
    ParameterError
        If no radius gives ``K`` (it is below the least ``K`` of any radius for the pair).

    Examples
    --------
    >>> round(radius_for_K(0.0254, 336.0, 0.2032) / 0.0254, 3)
    14.43
    """
    target = float(check_K(check_scalar_positive("K", K)))
    h = check_scalar_positive("deflection", deflection)
    length = check_scalar_positive("patch_length", patch_length)
    # smallest radius whose chord exceeds the patch: 2 sqrt(h (2a - h)) = L
    ratio = length / h
    if not 1e-6 <= ratio <= 1e6:  # keeps the radius search (up to 1e4 chords) finite
        raise ParameterError(
            "patch_length", length, f"between 1e-6 and 1e6 times the deflection {h:g}"
        )
    a_chord = h * max((ratio**2 / 4.0 + 1.0) / 2.0, 1.0)

    def k_of(a: float) -> float:
        try:
            return float(calibrate_K(a, h, length))
        except ParameterError:
            # only next to a_chord, where K exceeds K_MAX: a finite stand-in above every
            # valid K keeps the bounded search's arithmetic finite (inf - inf is NaN)
            return 10.0 * K_MAX

    found = optimize.minimize_scalar(
        lambda log_a: k_of(float(np.exp(log_a))),
        bounds=(np.log(a_chord * (1.0 + 1e-9)), np.log(a_chord * 1e4)),
        method="bounded",
        options={"xatol": 1e-12},
    )
    a_min = float(np.exp(found.x))
    least = float(found.fun)  # k_of(a_min)
    if least > target:
        raise ParameterError(
            "K", target, f">= {least:.6g}, the least K any radius gives for this pair"
        )
    gap = 1e-3 * (a_min - a_chord)
    while k_of(a_chord + gap) < target:
        gap *= 0.1
    return float(
        optimize.brentq(
            lambda a: k_of(a) - target, a_chord + gap, a_min, xtol=1e-14 * a_chord, rtol=1e-14
        )
    )


def footprint_length_parameter(
    deflection_ratio_diameter: ArrayLike, K: ArrayLike
) -> float | FloatArray:
    """Footprint length over tire diameter, ``L/(2a)``, by Eq. (16) (Smiley and Horne's axes).

    Parameters
    ----------
    deflection_ratio_diameter : array_like
        Vertical-deflection parameter ``H/(2a)`` [-], in ``[0, 0.5)``.
    K : array_like
        Foundation ratio (Eq. 17) [-].

    Returns
    -------
    float or ndarray
        Footprint-length parameter ``L/(2a)`` [-].

    Examples
    --------
    >>> round(footprint_length_parameter(0.06, 284.0), 4)
    0.3709
    """
    d = check_range(
        "deflection_ratio_diameter", deflection_ratio_diameter, 0.0, 0.5, high_open=True
    )
    end = report_patch_end(2.0 * d, K)
    return end.patch_length(0.5)
