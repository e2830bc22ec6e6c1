"""Identify the band from footprints, load curves and modal frequencies, at one or more pressures.

The static model of a tire is the contact of Eq. (12)
(:func:`~tireshell.contact.solve.solve_contact`): the patch length ``L(H)`` and the load
``W(H) = Lambda F(H)`` at the deflection ``H``, with the foundation ratio ``K`` (Eq. 17), the
tension group ``S`` (issue 8, point 1), the tread compliance ``c`` (issue 8, point 2) and the
load scale ``Lambda = b E h^3/(12 a^2)`` [N].  Three models:

``report``
    ``K`` and ``Lambda``; inflation acts through the foundation only (``S = 0``).
``inflated``
    ``K``, ``S`` and ``Lambda``: the band linearised about its inflated state.
``tread``
    ``K``, ``S``, ``c`` and ``Lambda``: the inflated band on its tread.

**One pressure** (or data without a pressure): the groups themselves are the parameters.
**Several pressures** (a ``pressure`` column, and the band width ``b``): the band is one band,
``Lambda`` is shared, and each group follows from the physical parameters exactly,

    S(p) = 12 p a^3/(E h^3) = p a b/Lambda,        (the hoop tension T = p b a)
    K(p) = 12 k(p) a^3/(E h^3) = k(p) a b/Lambda,  k(p) = k_ref + k'(p - p_ref),
    c = E h^3/(12 a^4 k_tr) = Lambda/(a^2 b k_tr),

with the foundation modulus ``k_ref`` at the mean pressure ``p_ref`` of the data and its slope
``k' = dk/dp`` (the air's share of the foundation), and the tread stiffness ``k_tr``
(``S = 0`` in the report model, whose inflation acts through ``k(p)`` alone).

**Modal frequencies** (with loads, and the width ``b``) add the mass per unit area of the band
``m = rho h`` and, for the ``inextensible`` inertia, the tangential foundation ratio ``K_t``:
``omega_n^2 = Lambda lambda_n/(b m a^2)`` with ``lambda_n`` the modal stiffness of
:func:`~tireshell.dynamics.modes.modal_stiffness` (``E h^2/(12 rho a^4) = Lambda/(b m a^2)``).

Each kind of data is divided by its own scatter, estimated from the residuals of the fit
(the sum of squares of each kind over its share ``n_g (n - p)/n`` of the degrees of freedom,
iterated; given scatters are kept), and the parameters are found by trust-region least
squares on log-transformed positive parameters.  Standard errors and correlations are those
of the linearised model, ``(J^T J)^-1`` of the weighted Jacobian.  A parameter whose standard
error exceeds its value (or, for ``log`` parameters, a factor ``e``) is reported as not
identified by the data, with a warning; so is a parameter on which a direction of the
Jacobian singular to rounding bears (it trades against another without changing the fit):
its standard error is infinite (``null`` in JSON).

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (12), (17), Section V.
.. [2] Bates, D. M. and Watts, D. G., *Nonlinear Regression Analysis and Its Applications*,
   Wiley, 1988, Ch. 2 (linearised standard errors and correlations) and 4 (several responses).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import optimize

from ..common.checks import check_nonnegative, check_positive, check_scalar_positive
from ..common.errors import ParameterError
from ..contact.calibration import calibrate_K_exact
from ..contact.solution import ContactSolverError
from ..contact.solve import solve_contact
from ..dynamics.modes import modal_stiffness
from .mftyre import StaticBand

__all__ = [
    "FIT_MODELS",
    "MEASUREMENT_KINDS",
    "BandFit",
    "Groups",
    "Measurements",
    "band_at_load",
    "fit_band",
]

FloatArray = NDArray[np.float64]

FIT_MODELS = ("report", "inflated", "tread")
#: Finest scatter a kind of data is weighted by, relative to the rms of its values.
_RESOLUTION = 1e-6
#: Rounds of re-estimating the scatter of each kind of data.
_SCATTER_ROUNDS = 4
#: Kinds of data, in the order of the residual vector.
MEASUREMENT_KINDS = ("footprints", "loads", "frequencies", "footprints_by_load", "stiffnesses")
#: Kinds whose abscissa is a load, not a deflection (the band's deflection there is solved).
_BY_LOAD = ("footprints_by_load", "stiffnesses")
#: Kinds that fix the load scale.
_SCALED = ("loads", *_BY_LOAD)


@dataclass(frozen=True)
class Measurements:
    """The measurements of one tire, SI; each kind may be empty.

    Attributes
    ----------
    radius : float
        Band radius ``a`` [m].
    width : float or None
        Band width ``b`` [m] (needed for several pressures and for frequencies).
    footprints : tuple of ndarray
        Deflection [m], patch length [m], pressure [Pa] (NaN: the tire's one pressure).
    loads : tuple of ndarray
        Deflection [m], load [N], pressure [Pa].
    frequencies : tuple of ndarray
        Mode order [-], frequency [Hz], pressure [Pa].
    footprints_by_load : tuple of ndarray
        Load [N], patch length [m], pressure [Pa].
    stiffnesses : tuple of ndarray
        Load [N], tangent vertical stiffness ``dW/dH`` [N/m], pressure [Pa].
    """

    radius: float
    width: float | None = None
    footprints: tuple[FloatArray, FloatArray, FloatArray] = field(default_factory=lambda: _empty())
    loads: tuple[FloatArray, FloatArray, FloatArray] = field(default_factory=lambda: _empty())
    frequencies: tuple[FloatArray, FloatArray, FloatArray] = field(default_factory=lambda: _empty())
    footprints_by_load: tuple[FloatArray, FloatArray, FloatArray] = field(
        default_factory=lambda: _empty()
    )
    stiffnesses: tuple[FloatArray, FloatArray, FloatArray] = field(default_factory=lambda: _empty())

    @classmethod
    def of(
        cls,
        radius: float,
        *,
        width: float | None = None,
        footprints: tuple[ArrayLike, ...] | None = None,
        loads: tuple[ArrayLike, ...] | None = None,
        frequencies: tuple[ArrayLike, ...] | None = None,
        footprints_by_load: tuple[ArrayLike, ...] | None = None,
        stiffnesses: tuple[ArrayLike, ...] | None = None,
    ) -> Measurements:
        """Checked measurements from ``(x, y)`` or ``(x, y, pressure)`` tuples.

        Parameters
        ----------
        radius : float
            Band radius ``a`` [m].
        width : float, optional
            Band width ``b`` [m].
        footprints : tuple of array_like, optional
            Deflections [m] (``0 < H <= 0.5 a``), patch lengths [m] (``>= 0``), pressures [Pa].
        loads : tuple of array_like, optional
            Deflections [m], loads [N] (``>= 0``), pressures [Pa].
        frequencies : tuple of array_like, optional
            Mode orders (integers ``>= 0``), frequencies [Hz] (``> 0``), pressures [Pa].
        footprints_by_load : tuple of array_like, optional
            Loads [N] (``> 0``), patch lengths [m] (``>= 0``), pressures [Pa].
        stiffnesses : tuple of array_like, optional
            Loads [N] (``> 0``), tangent stiffnesses [N/m] (``> 0``), pressures [Pa].

        Returns
        -------
        Measurements

        Raises
        ------
        ParameterError
            Naming the data and the element out of range.

        Examples
        --------
        >>> m = Measurements.of(0.3, loads=([0.01, 0.02], [1000.0, 2100.0]))
        >>> m.loads[1].tolist(), bool(np.isnan(m.loads[2]).all())
        ([1000.0, 2100.0], True)
        """
        a = check_scalar_positive("radius", radius)
        b = None if width is None else check_scalar_positive("width", width)
        return cls(
            a,
            b,
            _series("footprints", footprints, "deflection", a, positive_y=False),
            _series("loads", loads, "deflection", a, positive_y=False),
            _series("frequencies", frequencies, "order", a, positive_y=True),
            _series("footprints_by_load", footprints_by_load, "load", a, positive_y=False),
            _series("stiffnesses", stiffnesses, "load", a, positive_y=True),
        )

    def count(self, kind: str) -> int:
        """Number of measurements of ``kind``.

        Parameters
        ----------
        kind : {"footprints", "loads", "frequencies", "footprints_by_load", "stiffnesses"}
            The kind.

        Returns
        -------
        int
            Its rows.
        """
        return int(getattr(self, kind)[0].size)

    @property
    def pressures(self) -> FloatArray:
        """The distinct finite pressures of the data [Pa]."""
        every = np.concatenate([getattr(self, k)[2] for k in MEASUREMENT_KINDS])
        return np.unique(every[np.isfinite(every)])


def _empty() -> tuple[FloatArray, FloatArray, FloatArray]:
    return (np.zeros(0), np.zeros(0), np.zeros(0))


def _series(
    name: str, data: tuple[ArrayLike, ...] | None, x_kind: str, radius: float, positive_y: bool
) -> tuple[FloatArray, FloatArray, FloatArray]:
    if data is None:
        return _empty()
    if len(data) not in (2, 3):
        raise ParameterError(name, f"{len(data)} columns", "(x, y) or (x, y, pressure)")
    x = np.atleast_1d(check_nonnegative(name, data[0])).astype(float)
    y = np.atleast_1d((check_positive if positive_y else check_nonnegative)(name, data[1]))
    p = np.full(x.shape, np.nan)
    if len(data) == 3 and data[2] is not None:
        p = np.atleast_1d(np.asarray(data[2], dtype=float))
        given = ~np.isnan(p)  # NaN: a row at the tire's one pressure
        check_nonnegative(f"{name} pressure", p[given])
    if not x.shape == y.shape == p.shape or x.ndim != 1:
        raise ParameterError(name, f"columns of shapes {x.shape}, {y.shape}, {p.shape}", "equal")
    if x_kind == "deflection" and np.any((x <= 0.0) | (x > 0.5 * radius)):
        raise ParameterError(name, "a deflection", f"in (0, {0.5 * radius:g}] m (0 < H <= a/2)")
    if x_kind == "order" and np.any(x != np.round(x)):
        raise ParameterError(name, "a mode order", "a whole number >= 0")
    if x_kind == "load" and np.any(x <= 0.0):
        raise ParameterError(name, "a load", "> 0 N")
    return x, np.asarray(y, dtype=float), p


# ------------------------------------------------------------------------ the parameters


@dataclass(frozen=True)
class _Layout:
    """Names of the fitted parameters, which are fitted in logs, and how groups follow."""

    names: tuple[str, ...]
    logs: tuple[bool, ...]
    physical: bool
    model: str
    inertia: str
    reference_pressure: float


def _layout(data: Measurements, model: str, inertia: str) -> _Layout:
    if model not in FIT_MODELS:
        raise ParameterError("model", model, f"one of {', '.join(FIT_MODELS)}")
    if inertia not in ("report", "inextensible"):
        raise ParameterError("inertia", inertia, "report or inextensible")
    pressures = data.pressures
    physical = pressures.size >= 2
    if physical:
        if data.width is None:
            raise ParameterError("width", None, "given for data at several pressures")
        for kind in MEASUREMENT_KINDS:
            if np.any(np.isnan(getattr(data, kind)[2])):
                raise ParameterError(kind, "a row without pressure", "pressures on every row")
        names = ["load_scale", "foundation_modulus", "foundation_pressure_slope"]
        logs = [True, True, False]
        if model == "tread":
            names.append("tread_stiffness")
            logs.append(True)
    else:
        names, logs = ["K"], [True]
        if model != "report":
            names.append("S")
            logs.append(False)
        if model == "tread":
            names.append("tread_compliance")
            logs.append(True)
        names.append("load_scale")
        logs.append(True)
    if data.count("frequencies"):
        if data.width is None or not any(data.count(k) for k in _SCALED):
            raise ParameterError(
                "frequencies",
                "given",
                "with loads or stiffnesses and the width (they fix the load scale)",
            )
        names.append("area_mass")
        logs.append(True)
        if inertia == "inextensible":
            names.append("tangential_foundation_modulus" if physical else "K_t")
            logs.append(False)
    if not any(data.count(k) for k in _SCALED) and "load_scale" in names:
        i = names.index("load_scale")
        del names[i], logs[i]
        if physical:
            raise ParameterError("loads", "none", "given (or stiffnesses) with several pressures")
    reference = float(np.mean(pressures)) if pressures.size else 0.0
    return _Layout(tuple(names), tuple(logs), physical, model, inertia, reference)


@dataclass(frozen=True)
class Groups:
    """The groups of the band at one pressure.

    Attributes
    ----------
    K, S, tread_compliance : float
        Foundation ratio, tension group, tread compliance [-].
    load_scale : float
        ``b E h^3/(12 a^2)`` [N] (NaN when not fitted).
    area_mass : float
        ``rho h`` [kg/m^2] (NaN when not fitted).
    K_t : float
        Tangential foundation ratio [-].
    """

    K: float
    S: float
    tread_compliance: float
    load_scale: float
    area_mass: float
    K_t: float


def _groups(layout: _Layout, values: dict[str, float], data: Measurements, p: float) -> Groups:
    """The groups at pressure ``p`` from the parameter values."""
    scale = values.get("load_scale", np.nan)
    mass = values.get("area_mass", np.nan)
    if not layout.physical:
        return Groups(
            values["K"],
            values.get("S", 0.0),
            values.get("tread_compliance", 0.0),
            scale,
            mass,
            values.get("K_t", 0.0),
        )
    a, b = data.radius, float(data.width)  # type: ignore[arg-type]  # checked in _layout
    k = values["foundation_modulus"] + values["foundation_pressure_slope"] * (
        p - layout.reference_pressure
    )
    if not k > 0.0:
        raise ParameterError("foundation_modulus", k, f"> 0 at the pressure {p:g} Pa")
    S = p * a * b / scale if layout.model != "report" else 0.0
    k_tr = values.get("tread_stiffness")
    c = scale / (a * a * b * k_tr) if k_tr else 0.0
    K_t = values.get("tangential_foundation_modulus", 0.0) * a * b / scale
    return Groups(k * a * b / scale, S, c, scale, mass, K_t)


# ------------------------------------------------------------------------ the model


def _vector(layout: _Layout, values: dict[str, float]) -> FloatArray:
    """The fitted variables (logs where the layout fits logs) of parameter values."""
    return np.array(
        [
            np.log(values[name]) if log else values[name]
            for name, log in zip(layout.names, layout.logs, strict=True)
        ]
    )


class _Model:
    """Model values of every measurement for a parameter vector, the last one kept."""

    def __init__(self, data: Measurements, layout: _Layout) -> None:
        self.data, self.layout = data, layout
        self._last: tuple[tuple[float, ...], FloatArray] | None = None
        self.last: FloatArray | None = None  # the last parameters asked for

    def values(self, x: FloatArray) -> dict[str, float]:
        return {
            name: float(np.exp(v)) if log else float(v)
            for name, v, log in zip(self.layout.names, x, self.layout.logs, strict=True)
        }

    def __call__(self, x: FloatArray) -> FloatArray:
        key = tuple(float(v) for v in x)
        self.last = np.array(key)
        if self._last is not None and self._last[0] == key:
            return self._last[1]
        values = self.values(x)
        out = np.concatenate([self._kind(kind, values) for kind in MEASUREMENT_KINDS])
        self._last = (key, out)
        return out

    def _kind(self, kind: str, values: dict[str, float]) -> FloatArray:
        x, _, p = getattr(self.data, kind)
        out = np.empty(x.size)
        for pressure in np.unique(p) if p.size else []:
            rows = (p == pressure) | (np.isnan(p) & np.isnan(pressure))
            groups = _groups(self.layout, values, self.data, float(pressure))
            out[rows] = _predict(kind, x[rows], groups, self.data, self.layout.inertia)
        return out


def _predict(kind: str, x: FloatArray, g: Groups, data: Measurements, inertia: str) -> FloatArray:
    """Patch lengths [m], loads [N], frequencies [Hz] or stiffnesses [N/m] of the band ``g``
    at ``x`` (deflections, mode orders or loads)."""
    if kind == "frequencies":
        lam = modal_stiffness(x, g.K, g.S, g.K_t, model=inertia)
        omega2 = g.load_scale * lam / (float(data.width) * g.area_mass * data.radius**2)  # type: ignore[arg-type]
        return np.sqrt(np.maximum(omega2, 0.0)) / (2.0 * np.pi)
    unique, back = np.unique(x, return_inverse=True)
    if kind in _BY_LOAD:  # the band's own deflection at each load, then its length or slope
        band = StaticBand(data.radius, g.K, g.S, g.tread_compliance, g.load_scale)
        heights = [band.deflection(float(w)) for w in unique]
        of = band.patch_length if kind == "footprints_by_load" else band.slope
        return np.array([of(h) for h in heights])[back]
    sols = [
        solve_contact(data.radius, float(h), g.K, S=g.S, tread_compliance=g.tread_compliance)
        for h in unique
    ]
    if kind == "footprints":
        return np.array([s.patch_length for s in sols])[back]
    return g.load_scale * np.array([s.load_parameter for s in sols])[back]


# ------------------------------------------------------------------------ the fit


@dataclass(frozen=True)
class BandFit:
    """The fitted band: parameters, their standard errors and correlation, the residuals.

    Attributes
    ----------
    model : str
        ``report``, ``inflated`` or ``tread``.
    names : tuple of str
        The fitted parameters.
    values, stderr : dict of str to float
        Values and standard errors (SI: ``load_scale`` [N], moduli [Pa], ``tread_stiffness``
        [Pa/m], ``area_mass`` [kg/m^2], the groups [-]).
    correlation : ndarray
        Correlation matrix of the parameters, in the order of ``names``.
    rms_residuals : dict of str to float
        Root-mean-square residual of each kind of data given (SI units of the kind).
    scatter : dict of str to float
        The scatter each kind was weighted by.
    warnings : tuple of str
        Parameters the data do not identify.
    reference_pressure : float
        ``p_ref`` [Pa] of ``k(p)`` (several pressures), else 0.
    """

    model: str
    names: tuple[str, ...]
    values: dict[str, float]
    stderr: dict[str, float]
    correlation: FloatArray
    rms_residuals: dict[str, float]
    scatter: dict[str, float]
    warnings: tuple[str, ...]
    reference_pressure: float
    layout: _Layout = field(repr=False)
    data: Measurements = field(repr=False)

    def groups(self, pressure: float | None = None) -> Groups:
        """The groups of the fitted band at ``pressure``.

        Parameters
        ----------
        pressure : float, optional
            Inflation pressure [Pa]; default the reference (or the data's one) pressure.

        Returns
        -------
        Groups
        """
        p = self.reference_pressure if pressure is None else float(pressure)
        return _groups(self.layout, self.values, self.data, p)

    def predict(self, data: Measurements) -> dict[str, FloatArray]:
        """The fitted band's values at the rows of other measurements of the same tire.

        Parameters
        ----------
        data : Measurements
            Rows to predict (with pressures when the fit was at several).

        Returns
        -------
        dict of str to ndarray
            Kind -> patch lengths [m], loads [N] or frequencies [Hz], for each kind given.
        """
        values = _Model(data, self.layout)(_vector(self.layout, self.values))
        out, start = {}, 0
        for kind in MEASUREMENT_KINDS:
            n = data.count(kind)
            if n:
                out[kind] = values[start : start + n]
            start += n
        return out

    def to_dict(self) -> dict[str, object]:
        """JSON of the fit: each parameter with ``_stderr``, the correlations, residuals.

        Returns
        -------
        dict
            ``model``, the parameters and their ``<name>_stderr``, ``correlation`` (names and
            matrix), ``rms_residuals`` and ``scatter`` per kind, ``warnings``.
        """
        out: dict[str, object] = {"model": self.model}
        for name in self.names:
            out[name] = self.values[name]
            error = self.stderr[name]
            out[f"{name}_stderr"] = error if np.isfinite(error) else None  # not identified
        matrix = [[v if np.isfinite(v) else None for v in row] for row in self.correlation.tolist()]
        out["correlation"] = {"names": list(self.names), "matrix": matrix}
        out["rms_residuals"] = dict(self.rms_residuals)
        out["scatter"] = dict(self.scatter)
        out["warnings"] = list(self.warnings)
        if self.layout.physical:
            out["reference_pressure_Pa"] = self.reference_pressure
        return out


def fit_band(
    data: Measurements,
    model: str = "report",
    *,
    inertia: str = "report",
    scatter: dict[str, float] | None = None,
    progress: Callable[[float], None] | None = None,
) -> BandFit:
    """Fit the band's parameters to ``data`` (see the module docstring).

    Parameters
    ----------
    data : Measurements
        The measurements.
    model : {"report", "inflated", "tread"}
        The static model.
    inertia : {"report", "inextensible"}
        The inertia of the modes, for frequencies.
    scatter : dict, optional
        Known standard deviation of a measurement per kind (``footprints`` [m], ``loads``
        [N], ``frequencies`` [Hz]); the others are estimated from the fit.
    progress : callable, optional
        Called with the fraction of the scatter rounds done.

    Returns
    -------
    BandFit

    Raises
    ------
    ParameterError
        For fewer data than parameters plus one, or a kind of data the model cannot use.
        Parameters the data cannot separate are returned with an infinite standard error
        and a warning.

    Examples
    --------
    Loads made by the solver for ``K = 336`` and a load scale of 300 N, fitted back:

    >>> H = np.array([0.01, 0.02, 0.03, 0.04])
    >>> W = [300.0 * solve_contact(0.35, h, 336.0).load_parameter for h in H]
    >>> P = [solve_contact(0.35, h, 336.0).patch_length for h in H]
    >>> fit = fit_band(Measurements.of(0.35, footprints=(H, P), loads=(H, W)))
    >>> round(fit.values["K"], 4), round(fit.values["load_scale"], 4)
    (336.0, 300.0)
    """
    layout = _layout(data, model, inertia)
    counts = [data.count(kind) for kind in MEASUREMENT_KINDS]
    total = sum(counts)
    if total < len(layout.names) + 1:
        raise ParameterError(
            "data", f"{total} measurements", f">= {len(layout.names) + 1} for {layout.names}"
        )
    measured = np.concatenate([getattr(data, kind)[1] for kind in MEASUREMENT_KINDS])
    model_of = _Model(data, layout)
    try:
        return _fit(model_of, model, inertia, scatter, progress, measured, counts)
    except (ParameterError, ContactSolverError) as exc:
        if isinstance(exc, ParameterError) and exc.name == "data":
            raise
        last = model_of.last
        values = (
            "?"
            if last is None
            else ", ".join(f"{k} = {v:.4g}" for k, v in model_of.values(last).items())
        )
        raise ParameterError(
            "data",
            "these measurements",
            f"explained by a band the contact solver takes (the {model} fit ran to {values}, "
            f"where {exc.args[0] if exc.args else exc}): the model cannot follow these data",
        ) from None


def _fit(
    model_of: _Model,
    model: str,
    inertia: str,
    scatter: dict[str, float] | None,
    progress: Callable[[float], None] | None,
    measured: FloatArray,
    counts: list[int],
) -> BandFit:
    """The fit proper (see :func:`fit_band`)."""
    data, layout = model_of.data, model_of.layout
    known = dict(scatter or {})
    sigma = {k: known.get(k, _initial_scatter(getattr(data, k)[1])) for k in MEASUREMENT_KINDS}
    floors = {k: _RESOLUTION / 1e-3 * sigma[k] for k in MEASUREMENT_KINDS}
    x = _start(data, layout)
    if model == "tread":  # from the bare inflated band's fit: the layer is a small change
        bare = fit_band(data, "inflated", inertia=inertia, scatter=scatter)
        x = _vector(layout, {**model_of.values(x), **bare.values})
    for round_ in range(_SCATTER_ROUNDS):
        weights = np.repeat([1.0 / sigma[k] for k in MEASUREMENT_KINDS], counts)
        x = _least_squares(model_of, x, measured, weights)
        residual = model_of(x) - measured
        updated = _estimated_scatter(residual, counts, len(layout.names), sigma, known, floors)
        if progress is not None:
            progress((round_ + 1) / _SCATTER_ROUNDS)
        converged = all(np.isclose(updated[k], sigma[k], rtol=1e-2) for k in MEASUREMENT_KINDS)
        sigma = updated
        if converged:
            break
    weights = np.repeat([1.0 / sigma[k] for k in MEASUREMENT_KINDS], counts)
    jac = _jacobian(model_of, x, weights)
    return _result(model_of, x, jac, measured, counts, sigma)


def _initial_scatter(values: FloatArray) -> float:
    scale = float(np.sqrt(np.mean(values**2))) if values.size else 1.0
    return 1e-3 * scale if scale > 0 else 1e-3


def _estimated_scatter(
    residual: FloatArray,
    counts: list[int],
    parameters: int,
    sigma: dict[str, float],
    known: dict[str, float],
    floors: dict[str, float],
) -> dict[str, float]:
    """Each kind's scatter from its sum of squares over its share of the degrees of freedom;
    a floor (:data:`_RESOLUTION` of the kind's values) keeps data fitted exactly (a kind with
    as many parameters as data, synthetic data) from taking all the weight."""
    total = sum(counts)
    out = dict(sigma)
    start = 0
    for kind, n in zip(MEASUREMENT_KINDS, counts, strict=True):
        part = residual[start : start + n]
        start += n
        if n == 0 or kind in known:
            continue
        dof = max(n * (total - parameters) / total, 0.5)
        out[kind] = max(float(np.sqrt(np.sum(part**2) / dof)), floors[kind])
    return out


def _least_squares(
    model: _Model, start: FloatArray, measured: FloatArray, weights: FloatArray
) -> FloatArray:
    def residual(x: FloatArray) -> FloatArray:
        try:
            return (model(x) - measured) * weights
        except (ParameterError, ContactSolverError, ZeroDivisionError):
            return np.full(measured.size, 1e6)  # outside the bands the solver takes

    low, high = _bounds(model.layout)
    sol = optimize.least_squares(
        residual, np.clip(start, low, high), bounds=(low, high), x_scale="jac",
        diff_step=1e-6, xtol=1e-12,
    )  # fmt: skip
    return np.asarray(sol.x, dtype=float)


#: Bounds of the fitted logarithms: ``K`` and ``K_t`` within what the contact solver takes
#: (:data:`~tireshell.contact.limits.K_MAX` with room for the Jacobian's steps), the others
#: within 24 decades.
_LOG_BOUNDS = {"K": (np.log(1e-3), np.log(1e11)), "K_t": (np.log(1e-3), np.log(1e11))}
_LOG_ANY = (np.log(1e-12), np.log(1e12))


def _bounds(layout: _Layout) -> tuple[FloatArray, FloatArray]:
    pairs = [
        _LOG_BOUNDS.get(name, _LOG_ANY) if log else (-np.inf, np.inf)
        for name, log in zip(layout.names, layout.logs, strict=True)
    ]
    return np.array([p[0] for p in pairs]), np.array([p[1] for p in pairs])


def _jacobian(model: _Model, x: FloatArray, weights: FloatArray) -> FloatArray:
    """Weighted Jacobian by central differences in the fitted variables."""
    columns = []
    for i in range(x.size):
        step = 1e-5 * max(1.0, abs(float(x[i])))
        up, down = x.copy(), x.copy()
        up[i] += step
        down[i] -= step
        columns.append((model(up) - model(down)) * weights / (2.0 * step))
    return np.column_stack(columns)


def _result(
    model: _Model,
    x: FloatArray,
    jac: FloatArray,
    measured: FloatArray,
    counts: list[int],
    sigma: dict[str, float],
) -> BandFit:
    layout = model.layout
    values = model.values(x)
    cov, separable = _covariance(jac)
    err_x = np.sqrt(np.abs(np.diag(cov)))
    stderr, warnings = {}, []
    for i, (name, v, log) in enumerate(zip(layout.names, x, layout.logs, strict=True)):
        e = float(err_x[i]) if separable[i] else np.inf
        stderr[name] = float(np.exp(v) * e) if log else e
        value = values[name]
        if not separable[i]:
            warnings.append(
                f"{name} is not identified by the data given: it trades against "
                "another parameter without changing the fit (give data over a wider range, "
                "or another kind)"
            )
        elif (log and e > 1.0) or (not log and stderr[name] > max(abs(value), 1e-12)):
            warnings.append(
                f"{name} is not identified by the data given (standard error "
                f"{stderr[name]:.3g} against {value:.3g})"
            )
    if values.get("S", 0.0) < 0.0:
        warnings.append(
            f"S = {values['S']:.4g} < 0: the data ask for a band in hoop compression, not an "
            "inflated one (its load curve then stiffens less with the load); the tension is "
            "not what the inflation pressure gives"
        )
    d = np.sqrt(np.abs(np.diag(cov)))
    with np.errstate(divide="ignore", invalid="ignore"):
        correlation = np.where(np.outer(separable, separable), cov / np.outer(d, d), np.nan)
    residual = model(x) - measured
    rms, start = {}, 0
    for kind, n in zip(MEASUREMENT_KINDS, counts, strict=True):
        if n:
            rms[kind] = float(np.sqrt(np.mean(residual[start : start + n] ** 2)))
        start += n
    used = {k: sigma[k] for k, n in zip(MEASUREMENT_KINDS, counts, strict=True) if n}
    return BandFit(
        layout.model, layout.names, values, stderr, correlation, rms, used, tuple(warnings),
        layout.reference_pressure, layout, model.data,
    )  # fmt: skip


#: Condition number of ``J^T J`` beyond which a direction counts as not identified.
_SINGULAR = 1e12


def _covariance(jac: FloatArray) -> tuple[FloatArray, NDArray[np.bool_]]:
    """``(J^T J)^-1`` on the identified directions (pseudo-inverse), and which parameters
    are separable: those without weight on an eigenvector of a tiny eigenvalue."""
    # columns scaled to unit length first: identifiability does not depend on the units
    norms = np.linalg.norm(jac, axis=0)
    norms = np.where(norms > 0.0, norms, 1.0)
    normal = (jac / norms).T @ (jac / norms)
    values, vectors = np.linalg.eigh(normal)
    top = float(np.max(values)) if values.size else 0.0
    weak = values <= top / _SINGULAR
    cov = (vectors[:, ~weak] / values[~weak]) @ vectors[:, ~weak].T / np.outer(norms, norms)
    involved = np.any(np.abs(vectors[:, weak]) > 1e-3, axis=1) if weak.any() else None
    separable = np.ones(jac.shape[1], dtype=bool) if involved is None else ~involved
    return cov, separable


def _start(data: Measurements, layout: _Layout) -> FloatArray:
    """Starting values: ``K`` from the median footprint, the load scale projected."""
    K = 300.0
    h, length, _ = data.footprints
    with_patch = np.flatnonzero(length > 0.0)
    if with_patch.size:
        i = int(with_patch[np.argsort(length[with_patch])[with_patch.size // 2]])
        try:
            K = float(calibrate_K_exact(data.radius, float(h[i]), float(length[i])))
        except ParameterError:
            pass
    hw, w, _ = data.loads
    scale = 1.0
    if hw.size:
        f = np.array([solve_contact(data.radius, float(x), K).load_parameter for x in hw])
        scale = float(np.dot(f, w) / np.dot(f, f)) if np.dot(f, f) > 0 else 1.0
    elif data.count("stiffnesses"):
        K, scale = _start_from_stiffness(data, K, with_patch.size > 0)
    start = {
        "K": K, "S": 0.0, "tread_compliance": 1e-7, "load_scale": scale, "K_t": 0.0,
        "foundation_modulus": K * scale / (data.radius * (data.width or 1.0)),
        "foundation_pressure_slope": 0.0, "tangential_foundation_modulus": 0.0,
    }  # fmt: skip
    start["tread_stiffness"] = scale / (data.radius**2 * (data.width or 1.0) * 1e-7)
    n, f_hz, _ = data.frequencies
    if n.size:
        lam = float(modal_stiffness(float(n[0]), K, 0.0, 0.0, model=layout.inertia))
        omega2 = (2.0 * np.pi * float(f_hz[0])) ** 2
        start["area_mass"] = scale * lam / (float(data.width or 1.0) * data.radius**2 * omega2)
    return _vector(layout, start)


def _start_from_stiffness(data: Measurements, K: float, known: bool) -> tuple[float, float]:
    """``K`` (unless ``known`` from footprints by deflection) and the load scale from the
    stiffnesses: the ``K`` of a coarse scan whose patch length at the median load of
    ``footprints_by_load`` is nearest the measured one."""
    loads, lengths, _ = data.footprints_by_load
    if known or not np.any(lengths > 0.0):
        return K, _scale_from_stiffness(data, K)
    i = _median_row(loads)
    best = (np.inf, K, 1.0)
    for trial in np.geomspace(10.0, 1e7, 13):
        scale = _scale_from_stiffness(data, float(trial))
        try:
            band = StaticBand(data.radius, float(trial), load_scale=scale)
            miss = abs(
                np.log(max(band.patch_length(band.deflection(float(loads[i]))), 1e-12) / lengths[i])
            )
        except (ParameterError, ContactSolverError):
            continue
        best = min(best, (miss, float(trial), scale))
    return best[1], best[2]


def _median_row(values: FloatArray) -> int:
    """The row of the median of ``values`` (the upper one of an even count)."""
    return int(np.argsort(values)[values.size // 2])


def _scale_from_stiffness(data: Measurements, K: float) -> float:
    """The load scale at which the band ``K`` has the median measured stiffness at its load:
    ``dW/dH / W = F'(H)/F(H)`` (the scale cancels) fixes ``H``, then ``Lambda = W/F(H)``."""
    loads, stiffness, _ = data.stiffnesses
    i = _median_row(loads)
    ratio = float(stiffness[i] / loads[i])  # [1/m]
    unit = StaticBand(data.radius, K)
    h = np.geomspace(1e-4, 0.5, 25) * data.radius
    f = np.array([unit.load(float(x)) for x in h])
    slope = np.gradient(f, h)
    with np.errstate(divide="ignore", invalid="ignore"):
        r = np.where(f > 0.0, slope / f, np.inf)
    j = int(np.argmin(np.abs(np.log(r / ratio))))
    return float(loads[i] / f[j]) if f[j] > 0.0 else 1.0


# ------------------------------------------------------------------------ the band at a load


def band_at_load(fit: BandFit, load: float, pressure: float | None = None) -> dict[str, float]:
    """Deflection, tangent vertical stiffness and contact length of the fitted band at ``load``.

    Parameters
    ----------
    fit : BandFit
        The fitted band (with a load scale).
    load : float
        Vertical load [N], ``> 0``.
    pressure : float, optional
        Inflation pressure [Pa]; default the fit's reference pressure.

    Returns
    -------
    dict
        ``deflection_m``, ``vertical_stiffness_N_m`` (``dW/dH``, central difference) and
        ``contact_length_m`` (the patch length).

    Raises
    ------
    ParameterError
        If the fit has no load scale or the load is beyond ``H = a/2``.
    """
    g = fit.groups(pressure)
    if not np.isfinite(g.load_scale):
        raise ParameterError("fit", "without loads", "fitted with loads (a load scale)")
    band = StaticBand(fit.data.radius, g.K, g.S, g.tread_compliance, g.load_scale)
    h = band.deflection(load)
    return {
        "deflection_m": h,
        "vertical_stiffness_N_m": band.slope(h),
        "contact_length_m": band.patch_length(h),
    }
