"""Load-deflection curves, vertical stiffness and calibration with the exact contact solution.

The contact solution gives the dimensionless load ``F(H/a; K)`` carried on a surface
(:mod:`tireshell.contact`); the force is ``W = S F`` with the load scale
``S = b E h^3/(12 a^2)`` [N] (:attr:`tireshell.BandParameters.load_scale`).  From measurements:

* :func:`fit_K_exact`: ``K`` from (deflection, patch length) pairs, by least squares on the
  patch length of the exact solution (the report's calibration, Section V, with the exact
  contact in place of Eq. 16);
* :func:`fit_load_scale`: ``S`` (hence ``E h^3`` with ``b``, and ``k`` with ``K``) from
  (deflection, load) pairs at a known ``K``, by linear least squares, or ``K`` and ``S``
  together when ``K`` is not given.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Sections IV-V.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import optimize

from ._validation import ParameterError, check_deflection, check_positive
from .contact import Method, solve_contact
from .patch import K_MAX, check_K
from .surfaces import FlatRoad, Surface

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class LoadDeflectionCurve:
    """Load against deflection on one surface.

    Attributes
    ----------
    deflection : ndarray
        Deflections ``H`` [m].
    load_parameter : ndarray
        Vertical load ``F`` [-] at each deflection.
    stiffness_parameter : ndarray
        ``dF/dH`` [1/m] (second-order differences along the curve).
    patch_length : ndarray
        Total contact length on the road [m].
    regime : list of str
        Contact regime at each deflection.
    radius, K : float
        Band radius [m] and foundation ratio [-].
    """

    deflection: FloatArray
    load_parameter: FloatArray
    stiffness_parameter: FloatArray
    patch_length: FloatArray
    regime: list[str]
    radius: float
    K: float

    def load(self, load_scale: float) -> FloatArray:
        """Vertical force [N] for the load scale ``b E h^3/(12 a^2)`` [N]."""
        return self.load_parameter * float(check_positive("load_scale", load_scale))

    def stiffness(self, load_scale: float) -> FloatArray:
        """Vertical stiffness ``dW/dH`` [N/m]."""
        return self.stiffness_parameter * float(check_positive("load_scale", load_scale))


def load_deflection(
    deflections: ArrayLike,
    radius: float,
    K: float,
    surface: Surface | None = None,
    method: Method = "exact",
    nodes: int | None = None,
) -> LoadDeflectionCurve:
    """Load-deflection curve: the contact problem solved at each deflection.

    Parameters
    ----------
    deflections : array_like
        Deflections ``H`` [m], increasing, ``0 <= H < a``.
    radius : float
        Band radius ``a`` [m].
    K : float
        Foundation ratio (Eq. 17) [-].
    surface : Surface, optional
        Default the flat road.
    method, nodes
        As in :func:`tireshell.contact.solve_contact`.

    Examples
    --------
    >>> curve = load_deflection([0.005, 0.01, 0.02], 0.35, 336.0)
    >>> bool(np.all(np.diff(curve.load_parameter) > 0))
    True
    """
    a = float(check_positive("radius", radius))
    h = np.atleast_1d(check_deflection("deflections", deflections, a))
    if h.ndim != 1 or (h.size > 1 and np.any(np.diff(h) <= 0)):
        raise ParameterError("deflections", "not increasing", "a 1-D increasing sequence")
    road = FlatRoad() if surface is None else surface
    solutions = [solve_contact(road, a, float(x), K, method=method, nodes=nodes) for x in h]
    loads = np.array([s.load_parameter for s in solutions])
    slope = np.gradient(loads, h) if h.size > 1 else np.full(1, np.nan)
    return LoadDeflectionCurve(
        deflection=h,
        load_parameter=loads,
        stiffness_parameter=slope,
        patch_length=np.array([s.patch_length for s in solutions]),
        regime=[s.regime for s in solutions],
        radius=a,
        K=float(check_K(K)),
    )


def exact_patch_length(
    deflection: float, radius: float, K: float, surface: Surface | None = None
) -> float:
    """Patch length [m] of the exact contact solution (semi-analytic on smooth surfaces)."""
    return solve_contact(
        FlatRoad() if surface is None else surface, radius, deflection, K
    ).patch_length


def calibrate_K_exact(
    deflection: float, patch_length: float, radius: float, surface: Surface | None = None
) -> float:
    """``K`` for which the exact contact patch has the measured length (one pair) [-].

    The exact patch length grows monotonically with ``K`` towards the geometric chord.

    Examples
    --------
    >>> K = calibrate_K_exact(0.0254, 0.1, 0.3665)
    >>> round(exact_patch_length(0.0254, 0.3665, K), 9)
    0.1
    """
    a = float(check_positive("radius", radius))
    h = float(check_deflection("deflection", deflection, a))
    length = float(check_positive("patch_length", patch_length))
    road = FlatRoad() if surface is None else surface

    def mismatch(log_k: float) -> float:
        return exact_patch_length(h, a, float(np.exp(log_k)), road) - length

    lo, hi = np.log(1e-2), np.log(K_MAX)
    if mismatch(lo) >= 0.0 or mismatch(hi) <= 0.0:
        raise ParameterError(
            "patch_length", length, "between the exact patch lengths at K = 0.01 and K = 1e12"
        )
    return float(np.exp(optimize.brentq(mismatch, lo, hi, xtol=1e-12)))


@dataclass(frozen=True)
class ExactKFit:
    """``K`` fitted to patch lengths with the exact contact solution."""

    K: float
    K_stderr: float
    rms_residual: float
    n_points: int


def fit_K_exact(
    deflections: ArrayLike,
    patch_lengths: ArrayLike,
    radius: float,
    surface: Surface | None = None,
) -> ExactKFit:
    """Least-squares ``K`` from measured (deflection, patch length) pairs, exact contact.

    The exact patch is shorter than the Eq. (16) one, so the ``K`` found is larger than the
    report's calibration of the same data (:func:`tireshell.fit_K`).

    Parameters
    ----------
    deflections, patch_lengths : array_like
        Measurements [m], at least two pairs.
    radius : float
        Band radius [m].
    surface : Surface, optional
        Default the flat road.

    Examples
    --------
    >>> H = np.array([0.03, 0.04, 0.05])
    >>> L = [exact_patch_length(x, 0.35, 500.0) for x in H]
    >>> round(fit_K_exact(H, L, 0.35).K, 3)
    500.0
    """
    a = float(check_positive("radius", radius))
    h = np.atleast_1d(check_deflection("deflections", deflections, a))
    length = np.atleast_1d(np.asarray(patch_lengths, dtype=float))
    _check_pairs(h, length, "patch_lengths")

    def model(log_k: float) -> FloatArray:
        return np.array([exact_patch_length(x, a, float(np.exp(log_k)), surface) for x in h])

    # start from the median single-pair calibration: a fixed start can sit where every pair is
    # a point contact, with zero patch length and no gradient
    singles = []
    for x, y in zip(h, length, strict=True):
        try:
            singles.append(np.log(calibrate_K_exact(float(x), float(y), a, surface)))
        except ParameterError:
            continue
    if not singles:
        raise ParameterError(
            "patch_lengths",
            "none calibratable",
            "with at least one pair whose exact patch can have that length",
        )
    fit = _scalar_least_squares(model, length, start=float(np.median(singles)))
    return ExactKFit(
        K=float(np.exp(fit[0])),
        K_stderr=float(np.exp(fit[0]) * fit[1]),
        rms_residual=fit[2],
        n_points=int(h.size),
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
    """

    load_scale: float
    load_scale_stderr: float
    K: float
    K_stderr: float
    rms_residual: float

    def modulus_thickness_cubed(self, radius: float, width: float) -> float:
        """``E h^3`` [N m] of the band implied by the load scale (12 times the bending stiffness
        per unit width)."""
        b = float(check_positive("width", width))
        return 12.0 * float(check_positive("radius", radius)) ** 2 * self.load_scale / b

    def foundation_modulus(self, radius: float, width: float) -> float:
        """``k = K E h^3/(12 a^3)`` [Pa] implied (Eq. 17)."""
        b = float(check_positive("width", width))
        return self.K * self.load_scale / (float(check_positive("radius", radius)) * b)


def fit_load_scale(
    deflections: ArrayLike,
    loads: ArrayLike,
    radius: float,
    K: float | None = None,
    surface: Surface | None = None,
) -> LoadScaleFit:
    """Load scale ``S`` (and ``K`` if not given) from measured load against deflection.

    With ``K`` given, ``W = S F(H)`` is linear in ``S``: ``S = sum(W F)/sum(F^2)``.  Otherwise
    ``K`` is found by least squares on the load, ``S`` being eliminated at each ``K``.

    Parameters
    ----------
    deflections : array_like
        Deflections ``H`` [m], at least two.
    loads : array_like
        Measured vertical loads ``W`` [N].
    radius : float
        Band radius [m].
    K : float, optional
        Foundation ratio; fitted when omitted (needs three or more points).
    surface : Surface, optional
        Default the flat road.

    Examples
    --------
    >>> H = np.array([0.01, 0.02, 0.03, 0.04])
    >>> W = 250.0 * load_deflection(H, 0.35, 400.0).load_parameter
    >>> fit = fit_load_scale(H, W, 0.35)
    >>> round(fit.K, 3), round(fit.load_scale, 6)
    (400.0, 250.0)
    """
    a = float(check_positive("radius", radius))
    h = np.atleast_1d(check_deflection("deflections", deflections, a))
    w = np.atleast_1d(np.asarray(loads, dtype=float))
    _check_pairs(h, w, "loads")

    if np.any(w < 0.0):
        raise ParameterError(
            "loads", float(w[w < 0.0][0]), ">= 0 (compressive, upward on the axle)"
        )
    unique, back = np.unique(h, return_inverse=True)  # measurements may repeat or be unsorted

    def shape(k: float) -> FloatArray:
        return load_deflection(unique, a, k, surface).load_parameter[back]

    if K is not None:
        k = float(check_K(K))
        f = shape(k)
        s, s_err, rms = _linear_scale(f, w)
        return LoadScaleFit(s, s_err, k, 0.0, rms)
    if h.size < 3:
        raise ParameterError("deflections", f"{h.size} points", ">= 3 to fit K and the load scale")

    def residual(log_k: float) -> FloatArray:
        f = shape(float(np.exp(log_k)))
        return _linear_scale(f, w)[0] * f

    log_k, _, _ = _scalar_least_squares(residual, w, start=np.log(300.0), dof_extra=1)
    k = float(np.exp(log_k))
    if all(x == "point" for x in load_deflection(unique, a, k, surface).regime):
        # F = (H/a)/G(0; K) is then linear in H: only S/G(0) can be found, not S and K
        raise ParameterError(
            "loads",
            "all in the point-contact regime",
            "reaching patch contact for K to be identified (or give K)",
        )
    f = shape(k)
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
    return LoadScaleFit(s, float(np.sqrt(cov[0, 0])), k, float(k * np.sqrt(cov[1, 1])), rms)


def _check_pairs(h: FloatArray, y: FloatArray, name: str) -> None:
    if h.shape != y.shape or h.ndim != 1:
        raise ParameterError(name, f"shape {y.shape}", f"a 1-D array like deflections {h.shape}")
    if h.size < 2:
        raise ParameterError("deflections", f"{h.size} point(s)", "at least 2 points")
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
    model: object, data: FloatArray, start: float, dof_extra: int = 0
) -> tuple[float, float, float]:
    """Fit one parameter ``x`` of ``model(x) ~ data``: value, standard error, rms residual."""

    def residual(x: FloatArray) -> FloatArray:
        return model(float(x[0])) - data  # type: ignore[operator]

    sol = optimize.least_squares(
        residual,
        [start],
        bounds=([np.log(1e-3)], [np.log(K_MAX)]),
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
