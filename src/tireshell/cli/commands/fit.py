"""``tireshell fit``: identify the band from measured footprints, load curves and frequencies."""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from ...common.errors import ParameterError
from ...fitting.identify import FIT_MODELS, BandFit, Measurements, band_at_load, fit_band
from ...io.tables import read_table_lines, table_columns
from ..options import Parser, add_radius, force, length, pressure
from ..output import Output, Row, Text
from ..progress import progress_bar

__all__ = ["HELP", "configure", "run"]

HELP = "Identify the band (K, S, tread, load scale, k(p), mass) from measured tire data"

#: What a data file is, by the columns of its header: kind -> (x column, y column, y kind).
_TABLES = {
    "footprints": ("deflection", "patch_length", "length"),
    "loads": ("deflection", "load", "force"),
    "frequencies": ("n", "frequency", "frequency"),
}


def configure(p: Parser) -> None:
    """Add the options of ``tireshell fit``.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    add_radius(p)
    p.add_argument(
        "--data",
        action="append",
        help="CSV of measurements, by its columns: 'deflection, patch_length' (footprints), "
        "'deflection, load' (a load curve) or 'n, frequency' (modes), each with an optional "
        "'pressure' column; give --data once per file",
    )
    p.add_argument(
        "--width", type=length("--width"), help="band width b (several pressures, modes)"
    )
    p.add_argument(
        "--model",
        choices=FIT_MODELS,
        default="report",
        help="report: K; inflated: K and S (or k(p) at several pressures); tread: also c",
    )
    p.add_argument(
        "--inertia",
        choices=("report", "inextensible"),
        default="report",
        help="the modes' inertia, for frequencies (inextensible also fits k_t)",
    )
    p.add_argument(
        "--nominal-load",
        type=force("--nominal-load"),
        help="load at which to report the band's stiffness and contact length (default: the "
        "largest measured load)",
    )
    p.add_argument(
        "--at-pressure",
        type=pressure("--at-pressure"),
        help="pressure of that report, for data at several pressures (default their mean)",
    )


def run(args: argparse.Namespace) -> Output:
    """Fit the band to the data files and report it at the nominal load.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options (SI units).

    Returns
    -------
    Output
        The fit (:meth:`~tireshell.fitting.identify.BandFit.to_dict`: every parameter with
        ``_stderr``, ``correlation``, ``rms_residuals``, ``warnings``), ``nominal_load_N``,
        ``deflection_at_nominal_load_m``, ``vertical_stiffness_N_m`` and
        ``contact_length_at_nominal_load_m``.

    Raises
    ------
    ParameterError
        For a missing or unreadable data file, or data the model cannot be fitted to.
    """
    if not args.data:
        raise ParameterError("--data", None, "given: at least one CSV of measurements")
    series: dict[str, list[tuple[Any, ...]]] = {kind: [] for kind in _TABLES}
    for path in args.data:
        kind, columns = _read(path)
        series[kind].append(columns)
    data = Measurements.of(
        args.radius,
        width=args.width,
        **{kind: _joined(parts) for kind, parts in series.items() if parts},
    )
    with progress_bar("fit") as update:
        fit = fit_band(data, args.model, inertia=args.inertia, progress=update)
    payload: dict[str, Any] = {"radius_m": args.radius, "width_m": args.width, **fit.to_dict()}
    payload.update(_at_nominal(args, fit, data))
    return Output(payload, _title(args, data), _rows(fit, payload))


def _read(path: str) -> tuple[str, tuple[Any, ...]]:
    """The kind of a data file and its columns (x, y, pressure or None), SI."""
    names = set(table_columns(path))
    for kind, (x, y, y_kind) in _TABLES.items():
        if {x, y} <= names:
            kinds = {x: "length" if x == "deflection" else "dimensionless", y: y_kind}
            if "pressure" in names:
                kinds["pressure"] = "pressure"
            cols, _ = read_table_lines(path, kinds)
            return kind, (cols[x], cols[y], cols.get("pressure"))
    raise ParameterError(
        "--data",
        path,
        "a CSV whose header names 'deflection' and 'patch_length', 'deflection' and 'load', "
        "or 'n' and 'frequency' (with units in brackets)",
    )


def _joined(parts: list[tuple[Any, ...]]) -> tuple[Any, ...]:
    """The files of one kind as one series (a file without pressures: NaN, the one pressure)."""
    x = np.concatenate([p[0] for p in parts])
    y = np.concatenate([p[1] for p in parts])
    pressures = np.concatenate(
        [np.full(p[0].size, np.nan) if p[2] is None else p[2] for p in parts]
    )
    return x, y, pressures


def _at_nominal(args: argparse.Namespace, fit: BandFit, data: Measurements) -> dict[str, Any]:
    """The fitted band at the nominal load: deflection, tangent stiffness, contact length."""
    if "load_scale" not in fit.values:
        return {}
    load = args.nominal_load if args.nominal_load is not None else float(np.max(data.loads[1]))
    at = band_at_load(fit, load, args.at_pressure)
    return {
        "nominal_load_N": load,
        "deflection_at_nominal_load_m": at["deflection_m"],
        "vertical_stiffness_N_m": at["vertical_stiffness_N_m"],
        "contact_length_at_nominal_load_m": at["contact_length_m"],
    }


def _title(args: argparse.Namespace, data: Measurements) -> str:
    given = [f"{data.count(k)} {k}" for k in _TABLES if data.count(k)]
    return f"Band fitted ({args.model} model) to {', '.join(given)}"


def _rows(fit: BandFit, payload: dict[str, Any]) -> list[Row | Text | str]:
    rows: list[Row | Text | str] = []
    for name in fit.names:
        rows.append(Text(name, f"{fit.values[name]:.6g} +- {fit.stderr[name]:.3g}"))
    for kind, value in fit.rms_residuals.items():
        rows.append(Text(f"rms residual, {kind}", f"{value:.4g}"))
    rows += [
        Row("nominal load", "nominal_load_N"),
        Row("deflection there", "deflection_at_nominal_load_m"),
        Row("vertical stiffness", "vertical_stiffness_N_m"),
        Row("contact length", "contact_length_at_nominal_load_m"),
    ]
    rows += [f"warning: {w}" for w in fit.warnings]
    return rows
