"""Validation on data nobody here tuned to: fit the band on part of a tire's data, predict the rest.

The data are public property files (shipped: :func:`tireshell.io.tir.shipped_files`):

* **Within a file** (every file): the file's load curve and contact length sampled over its load
  range (:func:`~tireshell.io.tir_band.tir_measurements`), the band fitted to every other
  sample and asked for the ones between.
* **Across pressures** (the FED Goodyear 335/65R22.5 of Project Chrono): the measured
  load-deflection tables at 40 and 95 psi fit one band (load scale shared, ``k(p)`` linear,
  ``S = p a b/Lambda``: :mod:`tireshell.fitting.identify`), which predicts the 70 psi table.
  (The 60 psi table comes from another source, see ``data/tir/SOURCES.md``, and is validated
  on its own.)
* **Across pressures in MF** (a 6.x file with ``PFZ1``): the MF curves at 0.8 and 1.2 times
  ``NOMPRES`` fit the band, which predicts those at ``NOMPRES``.

For each model (``report``, ``inflated``, ``tread``) the errors of the held-out predictions are
reported: rms load error [N] and relative to the rms load, rms contact-length error [m] and
relative.  Where a model cannot follow the data, the numbers say so.
"""

from __future__ import annotations

import copy
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..common.errors import ParameterError
from ..fitting.identify import FIT_MODELS, MEASUREMENT_KINDS, Measurements, fit_band
from .tir import TirFile, read_tir, shipped_files
from .tir_band import tir_measurements

__all__ = ["PSI", "Case", "validate_case", "validation_cases"]

FloatArray = NDArray[np.float64]

PSI = 6894.757293168361  # Pa per psi
#: The FED files and their pressures [psi] (the files' INFLATION_PRESSURE is in bar, in a
#: section of Goodyear's own, and the file names give the pressure).
_FED = {"fed_40psi": 40.0, "fed_70psi": 70.0, "fed_95psi": 95.0}
#: Fewest load samples a file needs for the every-other-sample case.
_ALTERNATED = 8


@dataclass(frozen=True)
class Case:
    """A validation case: training and held-out measurements of one tire.

    Attributes
    ----------
    name : str
        What it is.
    train, test : Measurements
        The data fitted, and the data predicted.
    """

    name: str
    train: Measurements
    test: Measurements


def _subset(data: Measurements, keep: Callable[[str, int], NDArray[np.bool_]]) -> Measurements:
    """The rows of ``data`` that ``keep(kind, rows)`` selects."""
    parts: dict[str, tuple[FloatArray, ...]] = {}
    for kind in MEASUREMENT_KINDS:
        columns = getattr(data, kind)
        mask = keep(kind, columns[0].size)
        parts[kind] = tuple(c[mask] for c in columns)
    return Measurements(data.radius, data.width, **parts)  # type: ignore[arg-type]


def _alternate(data: Measurements, offset: int) -> Measurements:
    """Every other static sample (from ``offset``), no frequencies (a fit of the statics)."""
    return _subset(
        data,
        lambda kind, n: (
            (np.arange(n) % 2 == offset) if kind != "frequencies" else np.zeros(n, bool)
        ),
    )


def _with_pressure(data: Measurements, pressure: float) -> Measurements:
    """``data`` with every row at ``pressure``."""

    def at(columns: tuple[FloatArray, ...]) -> tuple[FloatArray, FloatArray, FloatArray]:
        return columns[0], columns[1], np.full(columns[0].size, pressure)

    parts = {kind: at(getattr(data, kind)) for kind in MEASUREMENT_KINDS}
    return Measurements(data.radius, data.width, **parts)  # type: ignore[arg-type]


def _joined(parts: list[Measurements]) -> Measurements:
    kinds = {}
    for kind in MEASUREMENT_KINDS:
        kinds[kind] = tuple(np.concatenate([getattr(p, kind)[i] for p in parts]) for i in range(3))
    return Measurements(parts[0].radius, parts[0].width, **kinds)  # type: ignore[arg-type]


def validation_cases(folder: str | Path | None = None) -> list[Case]:
    """The validation cases of the shipped files, or of the ``.tir`` files in ``folder``.

    Parameters
    ----------
    folder : path-like, optional
        A folder of property files; default the shipped ones.

    Returns
    -------
    list of Case
        Within each file; across the FED pressures; across MF pressures (6.x with ``PFZ1``).

    Raises
    ------
    ParameterError
        If ``folder`` holds no ``.tir`` file.
    """
    if folder is None:
        files = shipped_files()
    else:
        files = {p.stem: p for p in sorted(Path(folder).glob("*.tir"))}
        if not files:
            raise ParameterError("--data", str(folder), "a folder with .tir files")
    cases = []
    tirs = {name: read_tir(path) for name, path in files.items()}
    for name, tir in tirs.items():
        data, _ = tir_measurements(tir)
        if data.count("loads") >= _ALTERNATED:  # a 3-point table leaves nothing to fit
            cases.append(
                Case(f"{name}: every other sample", _alternate(data, 0), _alternate(data, 1))
            )
    if all(name in tirs for name in _FED):
        cases.append(_fed_case(tirs))
    for name, tir in tirs.items():
        if isinstance(tir.value("PFZ1"), float) and isinstance(tir.value("NOMPRES"), float):
            cases.append(_mf_pressure_case(name, tir))
    return cases


def _fed_case(tirs: dict[str, TirFile]) -> Case:
    data = {
        name: _with_pressure(tir_measurements(tirs[name])[0], psi * PSI)
        for name, psi in _FED.items()
    }
    train = _joined([data["fed_40psi"], data["fed_95psi"]])
    return Case("FED 335/65R22.5: 40 and 95 psi predict 70 psi", train, data["fed_70psi"])


def _mf_pressure_case(name: str, tir: TirFile) -> Case:
    p0 = float(tir.value("NOMPRES"))

    def at(factor: float) -> Measurements:
        varied = copy.deepcopy(tir)
        varied.sections.setdefault("OPERATING_CONDITIONS", {})["INFLPRES"] = factor * p0
        data, _ = tir_measurements(varied)
        return _with_pressure(_subset(data, _statics), factor * p0)

    return Case(
        f"{name}: 0.8 and 1.2 NOMPRES predict NOMPRES", _joined([at(0.8), at(1.2)]), at(1.0)
    )


def _statics(kind: str, n: int) -> NDArray[np.bool_]:
    return np.full(n, kind != "frequencies")


def validate_case(case: Case, model: str) -> dict[str, Any]:
    """Fit ``model`` on the case's training data and predict the held-out data.

    Parameters
    ----------
    case : Case
        The case.
    model : {"report", "inflated", "tread"}
        The band's model.

    Returns
    -------
    dict
        ``case``, ``model``, the fit's ``rms_residuals``, and for each kind held out
        ``<kind>_rms_error`` (SI) and ``<kind>_relative_error`` (over the rms of the data), or
        ``error`` (the one-line reason) when the model cannot be fitted.
    """
    out: dict[str, Any] = {"case": case.name, "model": model}
    if model not in FIT_MODELS:
        raise ParameterError("model", model, f"one of {', '.join(FIT_MODELS)}")
    try:
        fit = fit_band(case.train, model)
        predicted = fit.predict(case.test)
    except ParameterError as exc:
        out["error"] = str(exc)
        return out
    out["rms_residuals"] = fit.rms_residuals
    out["warnings"] = list(fit.warnings)
    for kind, values in predicted.items():
        truth = getattr(case.test, kind)[1]
        rms = float(np.sqrt(np.mean((values - truth) ** 2)))
        out[f"{kind}_rms_error"] = rms
        out[f"{kind}_relative_error"] = rms / float(np.sqrt(np.mean(truth**2)))
    return out
