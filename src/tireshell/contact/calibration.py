"""Calibration with the exact contact solution: ``K`` from footprints, the load scale from loads.

From measurements, with the load ``F(H/a; K)`` and patch length of the exact contact solution
(:mod:`tireshell.contact.solve`) in place of the report's criterion:

* :func:`fit_K_exact`: ``K`` from (deflection, patch length) pairs, by least squares on the
  patch length (the report's calibration, Section V, with the exact contact in place of Eq. 16);
* :func:`fit_load_scale`: the load scale ``S = b E h^3/(12 a^2)`` (hence ``E h^3`` with ``b``,
  and ``k`` with ``K``) from (deflection, load) pairs at a known ``K``, by linear least squares,
  or ``K`` and ``S`` together when ``K`` is not given.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Sections IV-V.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import optimize

from ..band.groups import product_of_powers
from ..band.operator import check_tension_group, stability_margin
from ..common.checks import (
    check_deflection,
    check_nonnegative,
    check_positive,
    check_scalar_positive,
    reject_first,
)
from ..common.errors import ParameterError
from ..report.calibration import KFit, check_identified
from ..report.criterion import K_MAX
from .grid import DEFAULT_NODES
from .limits import LAYER_NODES, check_contact_K, check_tread_compliance
from .loaddeflection import load_deflection
from .solve import solve_contact
from .surfaces import Surface, check_surface

__all__ = [
    "MAX_EXACT_FIT_POINTS",
    "ExactKFit",
    "LoadScaleFit",
    "calibrate_K_exact",
    "exact_patch_length",
    "fit_K_exact",
    "fit_load_scale",
]

FloatArray = NDArray[np.float64]


def exact_patch_length(
    radius: float,
    deflection: float,
    K: float,
    surface: Surface | None = None,
    S: float = 0.0,
    *,
    tread_compliance: float = 0.0,
) -> float:
    """Patch length of the exact contact solution (semi-analytic on smooth surfaces).

    Parameters
    ----------
    radius : float
        Band radius ``a`` [m].
    deflection : float
        Deflection ``H`` [m].
    K : float
        Foundation ratio (Eq. 17) [-].
    surface : Surface, optional
        Default the flat road.
    S : float, optional
        Tension group of the inflated band [-] (:func:`~tireshell.contact.solve.solve_contact`);
        default 0.
    tread_compliance : float, optional
        Tread compliance group ``c`` [-] of a tread layer
        (:func:`~tireshell.contact.solve.solve_contact`); default 0.  With ``c > 0`` the
        solution is the discretised one (no closed form).

    Returns
    -------
    float
        Total contact length on the road [m].

    Examples
    --------
    >>> round(exact_patch_length(0.3665, 0.0254, 336.0) / 0.0254, 2)
    1.5
    """
    road = check_surface(surface)
    return solve_contact(
        radius, deflection, K, road, S=S, tread_compliance=tread_compliance
    ).patch_length


def _largest_K(tread_compliance: float) -> float:
    """Largest ``K`` searched: ``K_MAX``, or with a tread layer (a discretised solve on the
    default grid) the largest whose boundary layer that grid resolves
    (:func:`~tireshell.contact.limits.nodes_for`)."""
    if check_tread_compliance(tread_compliance) == 0.0:
        return K_MAX
    return min(K_MAX, (DEFAULT_NODES / (2.0 * np.pi * LAYER_NODES)) ** 4 * (1.0 - 1e-9))


def _least_K(S: float) -> float:
    """Least ``K`` searched for a band of tension ``S``: 1e-3, or just above the least ``K``
    with which it is stable, ``-min_n((n^2-1)^2 + S (n^2-1))`` over ``n != 1``."""
    t = check_tension_group(S)
    return max(1e-3, -float(stability_margin(0.0, t)) * (1.0 + 1e-6) + 1e-9)


def calibrate_K_exact(
    radius: float,
    deflection: float,
    patch_length: float,
    surface: Surface | None = None,
    S: float = 0.0,
    *,
    tread_compliance: float = 0.0,
) -> float:
    """``K`` for which the exact contact patch has the measured length (one pair).

    The exact patch length grows monotonically with ``K`` towards the geometric chord.

    Parameters
    ----------
    radius : float
        Band radius ``a`` [m].
    deflection : float
        Measured deflection ``H`` [m].
    patch_length : float
        Measured patch length ``L`` [m].
    surface : Surface, optional
        Default the flat road.
    S : float, optional
        Tension group of the inflated band, known [-]; default 0.
    tread_compliance : float, optional
        Tread compliance group ``c`` [-], known (:func:`exact_patch_length`); default 0.
        With ``c > 0``, ``K`` is searched up to what the default grid resolves.

    Returns
    -------
    float
        ``K`` [-].

    Examples
    --------
    >>> K = calibrate_K_exact(0.3665, 0.0254, 0.1)
    >>> round(exact_patch_length(0.3665, 0.0254, K), 9)
    0.1
    """
    a = check_scalar_positive("radius", radius)
    h = float(check_deflection("deflection", check_scalar_positive("deflection", deflection), a))
    length = check_scalar_positive("patch_length", patch_length)
    road = check_surface(surface)
    floor = _least_K(S)

    def mismatch(log_k: float) -> float:
        k = float(np.exp(log_k))
        return exact_patch_length(a, h, k, road, S, tread_compliance=tread_compliance) - length

    lo, hi = np.log(max(1e-2, floor)), np.log(_largest_K(tread_compliance))
    low, high = mismatch(lo), mismatch(hi)
    if low >= 0.0 or high <= 0.0:
        raise ParameterError(
            "patch_length",
            length,
            f"in ({low + length:.6g}, {high + length:.6g}), the exact patch lengths at "
            f"K = {np.exp(lo):.4g} and K = {np.exp(hi):.4g}",
        )
    return float(np.exp(optimize.brentq(mismatch, lo, hi, xtol=1e-12)))


@dataclass(frozen=True)
class ExactKFit(KFit):
    """``K`` fitted to patch lengths with the exact contact solution (fields as :class:`KFit`,
    and the tread compliance group ``c`` [-] given, 0 for the bare band)."""

    tread_compliance: float = 0.0

    def to_dict(self) -> dict[str, object]:
        """SI JSON of the fit (unit-suffixed keys).

        Returns
        -------
        dict
            As :meth:`KFit.to_dict`, with ``tread_compliance_c`` [-].
        """
        return {**super().to_dict(), "tread_compliance_c": self.tread_compliance}


def fit_K_exact(
    radius: float,
    deflections: ArrayLike,
    patch_lengths: ArrayLike,
    surface: Surface | None = None,
    S: float = 0.0,
    *,
    tread_compliance: float = 0.0,
) -> ExactKFit:
    """Least-squares ``K`` from measured (deflection, patch length) pairs, exact contact.

    The exact patch is shorter than the Eq. (16) one, so the ``K`` found is larger than the
    report's calibration of the same data (:func:`tireshell.fit_K`).

    Parameters
    ----------
    radius : float
        Band radius [m].
    deflections, patch_lengths : array_like
        Measurements [m], at least two pairs.
    surface : Surface, optional
        Default the flat road.
    S : float, optional
        Tension group of the inflated band, known [-]; default 0.  ``K`` is searched where
        the band with ``S`` is stable.
    tread_compliance : float, optional
        Tread compliance group ``c`` [-], known (:func:`calibrate_K_exact`); default 0.

    Returns
    -------
    ExactKFit

    Examples
    --------
    >>> H = np.array([0.03, 0.04, 0.05])
    >>> L = [exact_patch_length(0.35, x, 500.0) for x in H]
    >>> round(fit_K_exact(0.35, H, L).K, 3)
    500.0
    """
    a = check_scalar_positive("radius", radius)
    h = np.atleast_1d(check_deflection("deflections", deflections, a))
    length = np.atleast_1d(check_nonnegative("patch_lengths", patch_lengths))
    _check_pairs(h, length, "patch_lengths")
    reject_first("deflections", h, h == 0, "> 0 (no deflection, no footprint: nothing on K)")
    road = check_surface(surface)
    floor = _least_K(S)

    def model(log_k: float) -> FloatArray:
        k = float(np.exp(log_k))
        return np.array(
            [exact_patch_length(a, x, k, road, S, tread_compliance=tread_compliance) for x in h]
        )

    # start from the median single-pair calibration: a fixed start can sit where every pair is
    # a point contact, with zero patch length and no gradient
    singles = []
    for i, (x, y) in enumerate(zip(h, length, strict=True)):
        if y == 0.0:
            continue  # a point contact: explained by every K small enough
        try:
            k = calibrate_K_exact(a, float(x), float(y), road, S, tread_compliance=tread_compliance)
            singles.append(np.log(k))
        except ParameterError as exc:  # no K in the range gives that exact patch
            raise ParameterError("patch_lengths", float(y), exc.valid, f"element {i}") from None
    if not singles:
        raise ParameterError(
            "patch_lengths", "all zero", "some > 0: point contacts only bound K, not identify it"
        )
    fit = _scalar_least_squares(model, length, start=float(np.median(singles)), floor=floor)
    return check_identified(
        ExactKFit(
            K=float(np.exp(fit[0])),
            K_stderr=float(np.exp(fit[0]) * fit[1]),
            rms_residual=fit[2],
            n_points=int(h.size),
            S=float(S),
            tread_compliance=float(tread_compliance),
        )
    )


@dataclass(frozen=True)
class LoadScaleFit:
    """Load scale fitted to load-deflection data.

    Attributes
    ----------
    load_scale : float
        ``S = b E h^3/(12 a^2)`` [N].
    load_scale_stderr : float
        Its standard error [N].
    K : float
        Foundation ratio used or fitted [-].
    K_stderr : float
        Standard error of ``K`` (0 when ``K`` was given).
    rms_residual : float
        Root-mean-square load residual [N].
    S : float
        Tension group of the inflated band, given [-] (0 in the report).
    tread_compliance : float
        Tread compliance group ``c`` [-], given (0: the bare band).
    """

    load_scale: float
    load_scale_stderr: float
    K: float
    K_stderr: float
    rms_residual: float
    S: float = 0.0
    tread_compliance: float = 0.0

    def to_dict(self) -> dict[str, object]:
        """SI JSON of the fit (unit-suffixed keys).

        Returns
        -------
        dict
            ``K`` and ``K_stderr`` [-], ``load_scale_N`` and ``load_scale_stderr_N`` [N],
            ``rms_residual_N`` [N], ``tension_group_S`` and ``tread_compliance_c`` [-].
        """
        return {
            "K": self.K,
            "K_stderr": self.K_stderr,
            "tension_group_S": self.S,
            "tread_compliance_c": self.tread_compliance,
            "load_scale_N": self.load_scale,
            "load_scale_stderr_N": self.load_scale_stderr,
            "rms_residual_N": self.rms_residual,
        }

    def modulus_thickness_cubed(self, radius: float, width: float) -> float:
        """``E h^3`` [N m] of the band implied by the load scale (12 times the bending stiffness
        per unit width).

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m], > 0.
        width : float
            Band width ``b`` [m], > 0.

        Returns
        -------
        float
            ``E h^3 = 12 a^2 S / b`` [N m] (Young's modulus [Pa] times thickness cubed [m^3]).
        """
        a = float(check_positive("radius", radius))
        b = float(check_positive("width", width))
        return float(
            product_of_powers(
                "E h^3 = 12 a^2 S / b",
                12.0,
                radius=(a, 2.0),
                load_scale=(self.load_scale, 1.0),
                width=(b, -1.0),
            )
        )

    def foundation_modulus(self, radius: float, width: float) -> float:
        """``k = K E h^3/(12 a^3)`` [Pa] implied (Eq. 17).

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m], > 0.
        width : float
            Band width ``b`` [m], > 0.

        Returns
        -------
        float
            Foundation modulus ``k = K S/(a b)`` [Pa] (pressure per unit ``zeta = w/a``).
        """
        a = float(check_positive("radius", radius))
        b = float(check_positive("width", width))
        return float(
            product_of_powers(
                "k = K S/(a b)",
                self.K,
                load_scale=(self.load_scale, 1.0),
                radius=(a, -1.0),
                width=(b, -1.0),
            )
        )


def fit_load_scale(
    radius: float,
    deflections: ArrayLike,
    loads: ArrayLike,
    *,
    K: float | None = None,
    surface: Surface | None = None,
    S: float = 0.0,
    tread_compliance: float = 0.0,
) -> LoadScaleFit:
    """Load scale ``S`` (and ``K`` if not given) from measured load against deflection.

    With ``K`` given, ``W = S F(H)`` is linear in ``S``: ``S = sum(W F)/sum(F^2)``.  Otherwise
    ``K`` is found by least squares on the load, ``S`` being eliminated at each ``K``.

    Parameters
    ----------
    radius : float
        Band radius [m].
    deflections : array_like
        Deflections ``H`` [m], at least two.
    loads : array_like
        Measured vertical loads ``W`` [N].
    K : float, optional
        Foundation ratio; fitted when omitted (needs three or more points).
    surface : Surface, optional
        Default the flat road.
    S : float, optional
        Tension group ``12 p_i a^3/(E h^3)`` of the inflated band, known [-] (not the load
        scale); default 0.  Note that the load scale fixes ``E h^3``, so ``S`` given with it
        stands for a known inflation pressure only through that ``E h^3``.
    tread_compliance : float, optional
        Tread compliance group ``c`` [-] of a tread layer, known
        (:func:`~tireshell.contact.loaddeflection.load_deflection`); default 0.

    Returns
    -------
    LoadScaleFit

    Examples
    --------
    >>> H = np.array([0.01, 0.02, 0.03, 0.04])
    >>> W = 250.0 * load_deflection(0.35, H, 400.0).load_parameter
    >>> fit = fit_load_scale(0.35, H, W)
    >>> round(fit.K, 3), round(fit.load_scale, 6)
    (400.0, 250.0)
    """
    a = check_scalar_positive("radius", radius)
    h = np.atleast_1d(check_deflection("deflections", deflections, a))
    w = np.atleast_1d(check_nonnegative("loads", loads))
    _check_pairs(h, w, "loads")
    _check_loads(h, w)
    road = check_surface(surface)
    floor = _least_K(S)
    c = check_tread_compliance(tread_compliance)
    unique, back = np.unique(h, return_inverse=True)  # measurements may repeat or be unsorted

    def shape(k: float) -> FloatArray:
        curve = load_deflection(a, unique, k, road, S=S, tread_compliance=tread_compliance)
        return curve.load_parameter[back]

    if K is not None:
        k = check_contact_K(K)
        f = shape(k)
        s, s_err, rms = _linear_scale(f, w)
        return LoadScaleFit(s, s_err, k, 0.0, rms, float(S), c)
    if unique.size < 3:
        raise ParameterError(
            "deflections",
            f"{unique.size} distinct value(s)",
            ">= 3 distinct deflections to fit K and the load scale (or give K)",
        )

    def residual(log_k: float) -> FloatArray:
        f = shape(float(np.exp(log_k)))
        return _linear_scale(f, w)[0] * f

    start = np.log(max(300.0, 2.0 * floor))
    log_k, _, _ = _scalar_least_squares(residual, w, start=start, dof_extra=1, floor=floor)
    k = float(np.exp(log_k))
    curve = load_deflection(a, unique, k, road, S=S, tread_compliance=c)
    if all(x == "point" for x in curve.regime):
        # F = (H/a)/G(0; K) is then linear in H: only S/G(0) can be found, not S and K
        raise ParameterError(
            "loads",
            "all in the point-contact regime",
            "reaching patch contact for K to be identified (or give K)",
        )
    f = curve.load_parameter[back]
    s, _, rms = _linear_scale(f, w)
    # S and K are correlated: standard errors from the covariance of both parameters
    step = 1e-4
    df = (shape(k * np.exp(step)) - shape(k * np.exp(-step))) / (2.0 * step)
    jac = np.column_stack([f, s * df])
    res = s * f - w
    sigma2 = float(np.dot(res, res)) / max(h.size - 2, 1)
    normal = jac.T @ jac
    if np.linalg.cond(normal) > 1e12:
        raise ParameterError(
            "loads",
            "K and the load scale not separable",
            "spanning enough deflections to identify both (or give K)",
        )
    cov = sigma2 * np.linalg.inv(normal)
    fit = LoadScaleFit(
        s, float(np.sqrt(cov[0, 0])), k, float(k * np.sqrt(cov[1, 1])), rms, float(S), c
    )
    if not fit.K_stderr <= fit.K:
        raise ParameterError(
            "loads",
            f"K = {fit.K:.4g} +- {fit.K_stderr:.2g}",
            "data that identify K (standard error below K), or give K",
        )
    return fit


def _check_loads(h: FloatArray, w: FloatArray) -> None:
    """Loads no band explains: the load is 0 exactly at zero deflection and grows with it.

    For every ``K`` the load ``S F(H)`` is zero at ``H = 0``, positive beyond, and increasing
    (``F`` is the derivative of the convex energy of the constrained band in ``H``).  A load
    that falls as the deflection grows contradicts every ``K``; repeated measurements at one
    deflection may differ.  Each error names the pair by its element.
    """
    reject_first("loads", w, (h == 0.0) & (w > 0.0), "0 at zero deflection (no contact)")
    reject_first(
        "loads", w, (h > 0.0) & (w == 0.0), "> 0 at a positive deflection (the band touches)"
    )
    order = np.argsort(h, kind="stable")
    hs, ws = h[order], w[order]
    _, start, group = np.unique(hs, return_index=True, return_inverse=True)
    below = np.concatenate([[-np.inf], np.maximum.accumulate(np.maximum.reduceat(ws, start))])
    falls = np.zeros(h.shape, dtype=bool)
    falls[order] = ws < below[group]  # below a load at a smaller deflection
    if np.any(falls):
        i = int(np.flatnonzero(falls)[0])
        j = int(np.flatnonzero((h < h[i]) & (w > w[i]))[0])
        raise ParameterError(
            "loads",
            float(w[i]),
            f">= {w[j]:g} N, the load at the smaller deflection {h[j]:g} m: the "
            "load grows with the deflection for every K",
            f"element {i}",
        )


#: Most data points of a fit by exact contact: each point is a contact solve at every step of
#: the fit (about 30 ms a point for K), so 500 points take some 15 s.
MAX_EXACT_FIT_POINTS = 500


def _check_pairs(h: FloatArray, y: FloatArray, name: str) -> None:
    if h.shape != y.shape or h.ndim != 1:
        raise ParameterError(name, f"shape {y.shape}", f"a 1-D array like deflections {h.shape}")
    if not 2 <= h.size <= MAX_EXACT_FIT_POINTS:
        raise ParameterError(
            "deflections", f"{h.size} point(s)", f"from 2 to {MAX_EXACT_FIT_POINTS} points"
        )
    if not np.all(np.isfinite(y)):
        raise ParameterError(name, "NaN or infinite", "finite")


def _linear_scale(f: FloatArray, w: FloatArray) -> tuple[float, float, float]:
    """``S`` minimising ``|S f - w|``, its standard error and the rms residual."""
    ff = float(np.dot(f, f))
    if ff == 0.0:
        raise ParameterError("deflections", "all without contact", "with some load carried")
    s = float(np.dot(f, w)) / ff
    res = s * f - w
    dof = max(f.size - 1, 1)
    return s, float(np.sqrt(np.dot(res, res) / dof / ff)), float(np.sqrt(np.mean(res**2)))


def _scalar_least_squares(
    model: object, data: FloatArray, start: float, dof_extra: int = 0, floor: float = 1e-3
) -> tuple[float, float, float]:
    """Fit one parameter ``x = log K`` of ``model(x) ~ data``, ``K`` in ``[floor, K_MAX]``:
    value, standard error, rms residual."""

    def residual(x: FloatArray) -> FloatArray:
        return model(float(x[0])) - data  # type: ignore[operator]

    sol = optimize.least_squares(
        residual,
        [max(start, np.log(floor) + 1e-9)],
        bounds=([np.log(floor)], [np.log(K_MAX)]),
        diff_step=1e-6,
        xtol=1e-12,
        ftol=1e-12,
    )
    res = sol.fun
    dof = max(data.size - 1 - dof_extra, 1)
    jac = sol.jac[:, 0]
    information = float(np.dot(jac, jac))
    stderr = float(np.sqrt(np.dot(res, res) / dof / information)) if information > 0 else np.inf
    return float(sol.x[0]), stderr, float(np.sqrt(np.mean(res**2)))
