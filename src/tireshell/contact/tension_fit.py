"""Joint calibration: ``K``, the tension group ``S`` and the load scale from footprints and loads.

From (deflection, patch length) pairs and (deflection, load) pairs measured at one inflation,
:func:`fit_K_and_tension` fits the three parameters of the inflated band's static model, the
foundation ratio ``K`` (Eq. 17), the tension group ``S = 12 p_i a^3/(E h^3)`` (issue 8, point
1) and the load scale ``Lambda = b E h^3/(12 a^2)`` [N], by least squares on the exact contact
solution (:func:`~tireshell.contact.solve.solve_contact`): the patch length ``L(H; K, S)``
and the load ``W = Lambda F(H; K, S)``.

Identifiability
---------------
Outside the patch the band is free, ``zeta'''' + (2 - S) zeta'' + (1 - S + K) zeta = 0``
(Eq. 12 with the tension), with the characteristic roots
``lambda^2 = (S - 2)/2 +- sqrt((S - 2)^2/4 - (1 - S + K))``.  For ``K >> 1`` and
``|S| << 2 sqrt(K)`` that is ``lambda^2 ~ (S +- 2 i sqrt(K))/2``, whence

    Re(lambda) ~ K^(1/4)/sqrt(2) (1 + S/(4 sqrt(K))),
    Im(lambda) ~ K^(1/4)/sqrt(2) (1 - S/(4 sqrt(K))):

``K`` sets the length ``K^(-1/4)`` of the boundary layer at the patch edges and ``S`` enters
only through the ratio ``S/(2 sqrt(K))`` (the classical tension ratio ``T/(2 sqrt(k EI))`` of
a beam on a foundation, at which the roots turn real).  Hence:

* At one deflection a change of ``K`` can be traded for one of ``S`` that keeps the patch
  length, and the load then fixes ``Lambda``: one (L, W) pair is two equations for three
  unknowns.  A single deflection never identifies ``S`` (refused).
* Over a range of deflections the trade differs: ``(dL/dS)/(dL/d log K)`` changes with ``H``
  (the tension shortens the small patches relatively more), so it is the curvature of the
  patch-length and load curves, not their level, that carries ``S``.  Data over a narrow range
  of deflections, or scatter larger than that curvature, leave ``S`` poorly determined: the
  fit is returned with a warning when the standard error of ``S`` exceeds both ``|S|`` and
  ``sqrt(K)`` (the data cannot then tell the band from one with half the tension
  ``2 sqrt(K)`` at which its boundary layer stops oscillating).
* In the point-contact regime the patch is empty and ``F = (H/a)/G(0; K, S)`` is linear in
  ``H``: such data fix ``Lambda/G(0)`` alone.  Data that leave the Jacobian of the residuals
  rank-deficient (parameters correlated to within rounding) are refused.

The two kinds of data have their own units and scatter.  Each residual is divided by the
scatter ``sigma_L`` [m] or ``sigma_W`` [N] of its kind, estimated from the fit itself: the
residual sum of squares of each kind over its share of the degrees of freedom,
``n_g - sum_(i in g) h_ii`` with ``h_ii`` the leverages (the diagonal of the hat matrix of the
weighted Jacobian), iterated to a fixed point (the two shares add up to ``n - 3``).  The load
scale enters linearly and is eliminated at each ``(K, S)`` (variable projection): with one
scatter for all loads its best value is ``sum(F W)/sum(F^2)``.  The standard errors and the
correlations are those of the linearised model, ``(J^T J)^-1`` of the weighted Jacobian in
``(log K, S, log Lambda)``.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (12), (17), Section V.
.. [2] Hetenyi, M., *Beams on Elastic Foundation*, University of Michigan Press (1946),
   the beam on a foundation under axial force.
.. [3] Golub, G. H. and Pereyra, V., "The differentiation of pseudo-inverses and nonlinear
   least squares problems whose variables separate", SIAM J. Numer. Anal. 10 (1973) 413-432.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import optimize

from ..band.groups import product_of_powers
from ..band.operator import stability_margin
from ..common.checks import (
    check_deflection,
    check_nonnegative,
    check_positive,
    check_scalar_positive,
    reject_first,
)
from ..common.errors import ParameterError
from ..report.criterion import K_MAX
from .calibration import LoadScaleFit, _check_loads, _check_pairs, calibrate_K_exact
from .solve import solve_contact
from .surfaces import Surface, check_surface

__all__ = ["TensionFit", "fit_K_and_tension"]

FloatArray = NDArray[np.float64]

#: Rounds of re-estimating the scatter of each kind of data (a fixed point, reached in 2-4).
_WEIGHT_ROUNDS = 8
#: Least scatter of a kind of data, relative to its rms value: noise-free data are fitted to
#: the accuracy of the contact solution, not to zero.
_LEAST_SCATTER = 1e-10
#: Least share of the degrees of freedom of a kind of data for its scatter to be estimated.
_LEAST_DOF = 0.25
#: Condition number of the column-scaled Jacobian beyond which two parameters are taken as
#: indistinguishable (correlation within about 1e-10 of +-1).
_MAX_CONDITION = 1e8


@dataclass(frozen=True, eq=False)
class TensionFit(LoadScaleFit):
    """``K``, the tension group and the load scale fitted jointly (:func:`fit_K_and_tension`).

    Attributes
    ----------
    load_scale, load_scale_stderr : float
        ``Lambda = b E h^3/(12 a^2)`` and its standard error [N].
    K, K_stderr : float
        Foundation ratio (Eq. 17) and its standard error [-].
    rms_residual : float
        Root-mean-square load residual [N].
    S, S_stderr : float
        Tension group ``12 p_i a^3/(E h^3)``, fitted, and its standard error [-].
    correlation : ndarray
        3 x 3 correlation matrix of ``(K, S, Lambda)`` [-].
    rms_patch_residual : float
        Root-mean-square patch-length residual [m].
    n_footprints, n_loads : int
        Numbers of (deflection, patch length) and (deflection, load) pairs.
    warning : str
        Why ``S`` is poorly determined by the data; empty when it is identified.
    """

    S_stderr: float = 0.0
    correlation: FloatArray = field(default_factory=lambda: np.eye(3))
    rms_patch_residual: float = 0.0
    n_footprints: int = 0
    n_loads: int = 0
    warning: str = ""

    def to_dict(self) -> dict[str, object]:
        """SI JSON of the fit (unit-suffixed keys).

        Returns
        -------
        dict
            As :meth:`LoadScaleFit.to_dict`, with ``tension_group_S_stderr`` [-], the
            correlations ``correlation_K_S``, ``correlation_K_load_scale`` and
            ``correlation_S_load_scale`` [-], ``rms_patch_residual_m`` [m], ``n_footprints``,
            ``n_loads``, ``tension_group_identified`` and ``warning`` (None when identified).
        """
        c = self.correlation
        return {
            **super().to_dict(),
            "tension_group_S_stderr": self.S_stderr,
            "correlation_K_S": float(c[0, 1]),
            "correlation_K_load_scale": float(c[0, 2]),
            "correlation_S_load_scale": float(c[1, 2]),
            "rms_patch_residual_m": self.rms_patch_residual,
            "n_footprints": self.n_footprints,
            "n_loads": self.n_loads,
            "tension_group_identified": not self.warning,
            "warning": self.warning or None,
        }

    def inflation_pressure(self, radius: float, width: float) -> float:
        """Inflation pressure ``p_i = S E h^3/(12 a^3) = S Lambda/(a b)`` [Pa] the fit implies.

        A check of the fit against the pressure the tire was tested at.

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m], > 0.
        width : float
            Band width ``b`` [m], > 0.

        Returns
        -------
        float
            ``p_i`` [Pa] (negative for a fitted ``S < 0``, an external pressure).
        """
        a = float(check_positive("radius", radius))
        b = float(check_positive("width", width))
        magnitude = product_of_powers(
            "p_i = |S| Lambda/(a b)",
            1.0,
            S=(abs(self.S), 1.0),
            load_scale=(self.load_scale, 1.0),
            radius=(a, -1.0),
            width=(b, -1.0),
        )
        return float(np.copysign(magnitude, self.S))


@dataclass(frozen=True)
class _Data:
    """The measurements, checked, and the distinct deflections to solve at."""

    radius: float
    surface: Surface
    lengths: FloatArray
    loads: FloatArray
    unique: FloatArray  # distinct deflections of both kinds, sorted
    at_length: NDArray[np.int_]  # index into unique of each footprint
    at_load: NDArray[np.int_]  # index into unique of each load


def fit_K_and_tension(
    radius: float,
    deflections: ArrayLike,
    patch_lengths: ArrayLike,
    load_deflections: ArrayLike,
    loads: ArrayLike,
    *,
    surface: Surface | None = None,
    patch_scatter: float | None = None,
    load_scatter: float | None = None,
) -> TensionFit:
    """Fit ``K``, the tension group ``S`` and the load scale to footprints and loads.

    See the module docstring for the model, the weighting of the two kinds of data and what
    identifies ``S``.

    Parameters
    ----------
    radius : float
        Band radius ``a`` [m].
    deflections, patch_lengths : array_like
        Measured footprints: deflections ``H`` [m] (> 0) and patch lengths ``L`` [m], at
        least two pairs.
    load_deflections, loads : array_like
        Measured loads: deflections ``H`` [m] and vertical loads ``W`` [N], at least two
        pairs, at the same inflation as the footprints.
    surface : Surface, optional
        Default the flat road or a drum (the semi-analytic solution); others are refused.
    patch_scatter : float, optional
        Known standard deviation of a patch-length measurement [m], > 0; estimated from the
        residuals when omitted.
    load_scatter : float, optional
        Known standard deviation of a load measurement [N], > 0; estimated when omitted.
        With both scatters known the standard errors follow from them alone; estimated from
        few pairs, the scatter is itself uncertain, which makes the weights of the fit noisy
        and the standard errors optimistic (by some 30 % with six pairs of each kind).

    Returns
    -------
    TensionFit
        With ``warning`` set when ``S`` is poorly determined.

    Raises
    ------
    ParameterError
        For bad input (a pair no band explains names its element), fewer than five pairs in
        all, a single deflection, or data that do not separate the three parameters (``K``
        not identified, or parameters correlated to within rounding).

    Examples
    --------
    Data made by the solver with ``K = 400``, ``S = 30`` and a load scale of 250 N:

    >>> H = np.array([0.02, 0.03, 0.04, 0.05])
    >>> sols = [solve_contact(0.35, x, 400.0, S=30.0) for x in H]
    >>> L = [s.patch_length for s in sols]
    >>> W = [250.0 * s.load_parameter for s in sols]
    >>> fit = fit_K_and_tension(0.35, H, L, H, W)
    >>> round(fit.K, 3), round(fit.S, 3), round(fit.load_scale, 3), fit.warning
    (400.0, 30.0, 250.0, '')
    """
    data = _checked(radius, deflections, patch_lengths, load_deflections, loads, surface)
    known = [
        None if v is None else check_scalar_positive(name, v)
        for name, v in (("patch_scatter", patch_scatter), ("load_scatter", load_scatter))
    ]
    model = _Model(data)
    x = np.array([_starting_log_K(data), 0.0])
    sigma = np.array(
        [
            _rms(v) if k is None else k
            for v, k in zip((data.lengths, data.loads), known, strict=True)
        ]
    )
    for _ in range(_WEIGHT_ROUNDS):
        x = _weighted_fit(model, x, sigma)
        _check_inside(x)
        jac, res = _full_jacobian(model, x, sigma)
        updated = _scatter(model, jac, res, sigma, known)
        # the rows of each kind scale as 1/sigma: the Jacobian of the new weights
        jac = jac * _row_weights(model.data, sigma / updated)[:, None]
        converged = np.allclose(updated, sigma, rtol=1e-2)  # weights to 1 %: x to far less
        sigma = updated
        if converged:
            break
    return _result(model, x, jac, sigma)


def _row_weights(data: _Data, per_kind: FloatArray) -> FloatArray:
    """``per_kind[0]`` for each footprint row, ``per_kind[1]`` for each load row."""
    return np.repeat(per_kind, [data.lengths.size, data.loads.size])


def _checked(
    radius: float,
    deflections: ArrayLike,
    patch_lengths: ArrayLike,
    load_deflections: ArrayLike,
    loads: ArrayLike,
    surface: Surface | None,
) -> _Data:
    """The measurements checked as :func:`fit_K_exact` and :func:`fit_load_scale` check them,
    and the structural conditions of the joint fit (five pairs, two deflections)."""
    a = check_scalar_positive("radius", radius)
    h = np.atleast_1d(check_deflection("deflections", deflections, a))
    length = np.atleast_1d(check_nonnegative("patch_lengths", patch_lengths))
    _check_pairs(h, length, "patch_lengths")
    reject_first("deflections", h, h == 0, "> 0 (no deflection, no footprint)")
    hw = np.atleast_1d(check_deflection("load_deflections", load_deflections, a))
    w = np.atleast_1d(check_nonnegative("loads", loads))
    try:
        _check_pairs(hw, w, "loads")
    except ParameterError as exc:
        raise (exc.renamed("load_deflections") if exc.name == "deflections" else exc) from None
    _check_loads(hw, w)
    if not np.any(length > 0.0):
        raise ParameterError(
            "patch_lengths", "all zero", "some > 0: point contacts only bound K, not identify it"
        )
    if not np.any(w > 0.0):
        raise ParameterError("loads", "all zero", "some > 0: no load, no load scale")
    if h.size + hw.size < 5:
        raise ParameterError(
            "deflections",
            f"{h.size} footprints and {hw.size} loads",
            ">= 5 pairs in all: three parameters and the scatter of each kind of data",
        )
    unique, back = np.unique(np.concatenate([h, hw]), return_inverse=True)
    if unique.size < 2:
        raise ParameterError(
            "deflections",
            "a single deflection",
            "two or more distinct deflections: at one deflection a change of K can be traded "
            "for one of S (and the load scale), so S cannot be identified",
        )
    road = check_surface(surface)
    if not road.symmetric_smooth:
        raise ParameterError(
            "surface",
            type(road).__name__,
            "the flat road or a drum: the joint fit needs the semi-analytic contact solution, "
            "smooth in K and S",
        )
    return _Data(a, road, length, w, unique, back[: h.size], back[h.size :])


class _Model:
    """Patch lengths [m] and load parameters [-] at the data's deflections for ``(K, S)``,
    the last ones kept (the fit asks again where it has just been)."""

    def __init__(self, data: _Data) -> None:
        self.data = data
        self._last: tuple[tuple[float, float], FloatArray, FloatArray] | None = None
        self.discretised: list[float] = []

    def __call__(self, K: float, S: float) -> tuple[FloatArray, FloatArray]:
        if self._last is not None and self._last[0] == (K, S):
            return self._last[1], self._last[2]
        d = self.data
        sols = [solve_contact(d.radius, float(x), K, d.surface, S=S) for x in d.unique]
        length = np.array([s.patch_length for s in sols])[d.at_length]
        f = np.array([s.load_parameter for s in sols])[d.at_load]
        self._last = ((K, S), length, f)
        # the discretised fallback (several contact zones) is not smooth in K and S: its
        # patch edges move by grid steps
        self.discretised = [
            float(x) for x, s in zip(d.unique, sols, strict=True) if s.method != "exact"
        ]
        return length, f

    def feasible(self, x: FloatArray) -> bool:
        """Whether the band of ``(K, S) = (exp x0, x1)`` is stable (has a static state)."""
        return bool(stability_margin(float(np.exp(x[0])), float(x[1])) > 0.0)


def _starting_log_K(data: _Data) -> float:
    """``log K`` of the untensioned band reproducing the median footprint with a patch (the
    start of the fit, at ``S = 0``); ``log 300`` when none has one or no ``K`` gives it."""
    order = np.argsort(data.lengths)
    middle = [i for i in order if data.lengths[i] > 0.0]
    if middle:
        i = int(middle[len(middle) // 2])
        h = float(data.unique[data.at_length[i]])
        try:
            return float(np.log(calibrate_K_exact(data.radius, h, data.lengths[i], data.surface)))
        except ParameterError:
            pass  # longer than any untensioned band's patch: the fit moves S
    return float(np.log(300.0))


def _rms(values: FloatArray) -> float:
    return float(np.sqrt(np.mean(values**2)))


def _scale_of(f: FloatArray, w: FloatArray) -> float:
    """The load scale minimising ``|Lambda f - w|`` (0 when no load is carried)."""
    ff = float(np.dot(f, f))
    return float(np.dot(f, w)) / ff if ff > 0.0 else 0.0


def _residuals(model: _Model, x: FloatArray, sigma: FloatArray) -> FloatArray:
    """Weighted residuals at ``x = (log K, S)``, the load scale eliminated."""
    length, f = model(float(np.exp(x[0])), float(x[1]))
    d = model.data
    return np.concatenate(
        [(length - d.lengths) / sigma[0], (_scale_of(f, d.loads) * f - d.loads) / sigma[1]]
    )


#: Least ``K`` the fit searches (the contact solvers' lower limit).
_K_LOW = 1e-3


def _weighted_fit(model: _Model, start: FloatArray, sigma: FloatArray) -> FloatArray:
    """``(log K, S)`` minimising the weighted residuals, from ``start``.

    Unstable bands have no static state: the residuals there are a large constant, which the
    trust-region solver steps back from.
    """
    d = model.data
    wall = 1e3 * (1.0 + float(np.sum(_residuals(model, start, sigma) ** 2)))
    n = d.lengths.size + d.loads.size

    def residual(x: FloatArray) -> FloatArray:
        if not model.feasible(x):
            return np.full(n, np.sqrt(wall / n))
        return _residuals(model, x, sigma)

    sol = optimize.least_squares(
        residual,
        start,
        bounds=([np.log(_K_LOW), -np.inf], [np.log(K_MAX), np.inf]),
        x_scale=np.array([1.0, max(1.0, float(np.sqrt(np.exp(start[0]))))]),
        diff_step=1e-7,
        xtol=1e-12,
        ftol=1e-12,
        gtol=1e-12,
    )
    return np.asarray(sol.x, dtype=float)


def _check_inside(x: FloatArray) -> None:
    """Refuse a fit that ran to a bound of ``K``: no band of the model explains the data."""
    K = float(np.exp(x[0]))
    if not _K_LOW * (1.0 + 1e-6) < K < K_MAX * (1.0 - 1e-6):
        raise ParameterError(
            "footprints and loads",
            f"fitted K = {K:.6g}",
            f"explained by a band with K inside [{_K_LOW:g}, {K_MAX:g}]; the fit ran to the "
            "bound, so no band of this model carries these loads with these patch lengths "
            "(are they of the same tire, at the same inflation?)",
        )


def _full_jacobian(
    model: _Model, x: FloatArray, sigma: FloatArray
) -> tuple[FloatArray, FloatArray]:
    """Weighted Jacobian in ``(log K, S, log Lambda)`` by central differences (analytic in
    ``log Lambda``), and the weighted residuals, at ``x = (log K, S)``."""
    d = model.data
    K, S = float(np.exp(x[0])), float(x[1])
    length, f = model(K, S)
    scale = _scale_of(f, d.loads)

    def weighted(k: float, s: float) -> FloatArray:
        length_, f_ = model(k, s)
        return np.concatenate([length_ / sigma[0], scale * f_ / sigma[1]])

    step_k, step_s = 1e-5, 1e-5 * max(1.0, float(np.sqrt(K)))
    columns = [
        (weighted(K * np.exp(step_k), S) - weighted(K * np.exp(-step_k), S)) / (2.0 * step_k),
        (weighted(K, S + step_s) - weighted(K, S - step_s)) / (2.0 * step_s),
        np.concatenate([np.zeros(d.lengths.size), scale * f / sigma[1]]),
    ]
    res = np.concatenate([(length - d.lengths) / sigma[0], (scale * f - d.loads) / sigma[1]])
    return np.column_stack(columns), res


def _scatter(
    model: _Model,
    jac: FloatArray,
    res: FloatArray,
    sigma: FloatArray,
    known: list[float | None],
) -> FloatArray:
    """Scatter of each kind of data: known, or from its residuals over its share of the
    degrees of freedom, ``n_g - sum of its leverages`` (the module docstring)."""
    d = model.data
    q, _ = np.linalg.qr(_scaled(jac)[0])
    leverage = np.sum(q**2, axis=1)
    groups = (slice(0, d.lengths.size), slice(d.lengths.size, None))
    updated = []
    for g, kind, values, name, given in zip(
        groups, sigma, (d.lengths, d.loads), ("patch_lengths", "loads"), known, strict=True
    ):
        if given is not None:
            updated.append(given)
            continue
        dof = leverage[g].size - float(np.sum(leverage[g]))
        if not dof > _LEAST_DOF:
            raise ParameterError(
                name,
                f"{leverage[g].size} pairs, {dof:.2g} degrees of freedom left by the fit",
                "more pairs of this kind: the fit uses them up, leaving none to estimate "
                "their scatter",
            )
        rss = float(np.sum((res[g] * kind) ** 2))
        updated.append(max(np.sqrt(rss / dof), _LEAST_SCATTER * _rms(values)))
    return np.array(updated)


def _scaled(jac: FloatArray) -> tuple[FloatArray, FloatArray]:
    """The Jacobian with unit columns, and the column norms (0 columns left 0)."""
    norms = np.linalg.norm(jac, axis=0)
    return jac / np.where(norms > 0.0, norms, 1.0), norms


def _result(model: _Model, x: FloatArray, jac: FloatArray, sigma: FloatArray) -> TensionFit:
    """The fit with its standard errors and correlations; refused when not identified."""
    d = model.data
    K, S = float(np.exp(x[0])), float(x[1])
    unit, norms = _scaled(jac)
    if np.any(norms == 0.0) or not np.linalg.cond(unit) < _MAX_CONDITION:
        raise ParameterError(
            "patch_lengths",
            "K, S and the load scale not separable",
            "footprints and loads that reach patch contact over a range of deflections (at "
            "point contacts, or one deflection, they fix only combinations of the three)",
        )
    inner = np.linalg.inv(unit.T @ unit)
    cov = inner / np.outer(norms, norms)
    err = np.sqrt(np.diag(cov))
    length, f = model(K, S)
    if model.discretised:
        raise ParameterError(
            "deflections",
            f"{model.discretised[0]:.6g} m",
            f"where the band of the fit (K = {K:.4g}, S = {S:.4g}) has a single patch: it "
            "touches in several zones there, solved on a grid, whose patch length is not "
            "smooth in K and S (leave out the deepest or the shallowest data, or give S)",
        )
    scale = _scale_of(f, d.loads)
    fit = TensionFit(
        load_scale=scale,
        load_scale_stderr=scale * float(err[2]),
        K=K,
        K_stderr=K * float(err[0]),
        rms_residual=_rms(scale * f - d.loads),
        S=S,
        S_stderr=float(err[1]),
        correlation=cov / np.outer(err, err),
        rms_patch_residual=_rms(length - d.lengths),
        n_footprints=int(d.lengths.size),
        n_loads=int(d.loads.size),
    )
    if not fit.K_stderr <= fit.K:
        raise ParameterError(
            "patch_lengths",
            f"K = {fit.K:.4g} +- {fit.K_stderr:.2g}",
            "data that identify K (standard error below K)",
        )
    return _with_warning(fit)


def _with_warning(fit: TensionFit) -> TensionFit:
    """The fit, warned when ``S`` is poorly determined (the module docstring's criterion)."""
    bound = max(abs(fit.S), float(np.sqrt(fit.K)))
    if fit.S_stderr <= bound:
        return fit
    return replace(
        fit,
        warning=(
            f"the tension group is not identified by these data: S = {fit.S:.4g} +- "
            f"{fit.S_stderr:.2g}, a standard error above both |S| and sqrt(K) = "
            f"{np.sqrt(fit.K):.3g}; measure over a wider range of deflections (the curvature "
            "of patch length and load against deflection carries S), or give S"
        ),
    )
