"""``tireshell fit``: identify the band from measured footprints, load curves and frequencies."""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from ...band.tire import Tire
from ...common.errors import ParameterError
from ...fitting.identify import FIT_MODELS, BandFit, Measurements, band_at_load, fit_band
from ...fitting.mftyre import LOAD_RANGE, NOMINAL_RANGE
from ...io.files import check_target
from ...io.tables import read_table_lines, table_columns
from ...io.tir import find_tir, read_tir
from ...io.tir_band import tir_measurements
from ...io.tirefile import write_tire
from ..contact_options import check_plot_targets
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
    "footprints_by_load": ("load", "patch_length", "length"),
    "stiffnesses": ("load", "stiffness", "stiffness"),
}
#: Where each kind with loads holds them: kind -> column.
_LOADS = (("loads", 1), ("footprints_by_load", 0), ("stiffnesses", 0))
#: The unit kind of each x column.
_X_KINDS = {"deflection": "length", "load": "force", "n": "dimensionless"}


def configure(p: Parser) -> None:
    """Add the options of ``tireshell fit``.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    add_radius(p, required=False)
    p.add_argument(
        "--data",
        action="append",
        help="CSV of measurements, by its columns: 'deflection, patch_length' (footprints), "
        "'deflection, load' (a load curve), 'n, frequency' (modes), 'load, patch_length' "
        "(footprints by load) or 'load, stiffness' (tangent vertical stiffness), each with an "
        "optional 'pressure' column; give --data once per file",
    )
    p.add_argument(
        "--tir",
        help="an MF-Tyre/MF-Swift property file (or a shipped one by name, e.g. mf61): its "
        "vertical curve, contact length and rigid-ring frequencies over its load range",
    )
    p.add_argument(
        "--range",
        choices=("full", "nominal"),
        default="full",
        help="with --tir: the load curve and contact length at 0.05-1.5 FNOMIN (full), or "
        "the tangent stiffness and contact length by load at 0.9-1.1 FNOMIN (nominal: the "
        "band matches VERTICAL_STIFFNESS and the contact length at FNOMIN, not the deflection)",
    )
    p.add_argument(
        "--width", type=length("--width"), help="band width b (several pressures, modes)"
    )
    p.add_argument("--out", help="write the fitted band as a tire file (.toml)")
    p.add_argument("--plot", help="draw the fitted band against the data; .png, .svg, .pdf")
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
    check_plot_targets(("--plot", args.plot))
    if args.out is not None:
        if not str(args.out).lower().endswith(".toml"):
            raise ParameterError("--out", args.out, "a file name ending in .toml")
        check_target(args.out, "--out")
    data, source = _measurements(args)
    with progress_bar("fit") as update:
        fit = fit_band(data, args.model, inertia=args.inertia, progress=update)
    payload: dict[str, Any] = {"radius_m": data.radius, "width_m": data.width, **fit.to_dict()}
    payload["data_sources"] = source.get("sources", {})
    payload.update(_at_nominal(args, fit, data, source.get("nominal_load_N")))
    if args.out is not None:
        write_tire(_tire(fit, data, payload), args.out)
    payload["out"] = args.out
    if args.plot is not None:
        from ...plots.base import save_figure
        from ...plots.fit import fit_figure

        payload["plot"] = str(save_figure(fit_figure(fit, data), args.plot, "--plot"))
    return Output(payload, _title(args, data), _rows(fit, payload))


def _measurements(args: argparse.Namespace) -> tuple[Measurements, dict[str, Any]]:
    """The data: a property file's curves (``--tir``) or the CSV files (``--data``)."""
    if args.tir is not None:
        if args.data:
            raise ParameterError("--tir", args.tir, "given instead of --data, not with it")
        load_range = LOAD_RANGE if args.range == "full" else NOMINAL_RANGE
        data, info = tir_measurements(
            read_tir(find_tir(args.tir)), load_range, by_load=args.range == "nominal"
        )
        if args.radius is not None or args.width is not None:
            raise ParameterError("--radius/--width", "given", "left out with --tir (the file's)")
        if data.count("frequencies") and args.inertia == "report":
            args.inertia = "inextensible"  # the rigid ring's n = 0 needs the tangential foundation
        return data, info
    if not args.data:
        raise ParameterError("--data", None, "given: at least one CSV of measurements, or --tir")
    if args.radius is None:
        raise ParameterError("--radius", None, "given with --data")
    series: dict[str, list[tuple[Any, ...]]] = {kind: [] for kind in _TABLES}
    for path in args.data:
        kind, columns = _read(path)
        series[kind].append(columns)
    try:
        data = Measurements.of(
            args.radius,
            width=args.width,
            **{kind: _joined(parts) for kind, parts in series.items() if parts},
        )
    except ParameterError as exc:
        if exc.name.split()[0] not in _TABLES:
            raise
        # a row no band takes (a deflection beyond a/2 of this --radius): the files' fault
        raise ParameterError(
            "--data", f"{exc.name} {exc.value}", f"{exc.valid} (with --radius {args.radius:g} m)"
        ) from None
    return data, {}


def _tire(fit: BandFit, data: Measurements, payload: dict[str, Any]) -> Tire:
    """The fitted band as a tire file: its groups (at the reference pressure) and load scale,
    the rest of the fit in ``[fit]``."""
    g = fit.groups()
    scale = g.load_scale if np.isfinite(g.load_scale) else None
    pressure = fit.reference_pressure if fit.layout.physical else None
    record = {
        k: v for k, v in payload.items() if isinstance(v, int | float | str) and v is not None
    }
    record["warnings"] = "; ".join(fit.warnings)
    return Tire(
        name=f"fitted by tireshell fit ({fit.model} model)",
        inflation_pressure=pressure,
        radius=data.radius,
        width=data.width,
        K=g.K,
        S=g.S if fit.model != "report" else None,
        tread_compliance=g.tread_compliance if fit.model == "tread" else None,
        load_scale=scale,
        foundation_pressure_slope=fit.values.get("foundation_pressure_slope", 0.0),
        fit=record,
    )


def _read(path: str) -> tuple[str, tuple[Any, ...]]:
    """The kind of a data file and its columns (x, y, pressure or None), SI."""
    names = set(table_columns(path))
    for kind, (x, y, y_kind) in _TABLES.items():
        if {x, y} <= names:
            kinds = {x: _X_KINDS[x], y: y_kind}
            if "pressure" in names:
                kinds["pressure"] = "pressure"
            cols, _ = read_table_lines(path, kinds)
            return kind, (cols[x], cols[y], cols.get("pressure"))
    raise ParameterError(
        "--data",
        path,
        "a CSV whose header names 'deflection' and 'patch_length', 'deflection' and 'load', "
        "'n' and 'frequency', 'load' and 'patch_length', or 'load' and 'stiffness' (with "
        "units in brackets)",
    )


def _joined(parts: list[tuple[Any, ...]]) -> tuple[Any, ...]:
    """The files of one kind as one series (a file without pressures: NaN, the one pressure)."""
    x = np.concatenate([p[0] for p in parts])
    y = np.concatenate([p[1] for p in parts])
    pressures = np.concatenate(
        [np.full(p[0].size, np.nan) if p[2] is None else p[2] for p in parts]
    )
    return x, y, pressures


def _at_nominal(
    args: argparse.Namespace, fit: BandFit, data: Measurements, nominal: float | None
) -> dict[str, Any]:
    """The fitted band at the nominal load: deflection, tangent stiffness, contact length."""
    if "load_scale" not in fit.values:
        return {}
    load = args.nominal_load if args.nominal_load is not None else nominal
    if load is None:  # the largest load measured
        load = max(float(np.max(getattr(data, k)[i])) for k, i in _LOADS if data.count(k))
    at = band_at_load(fit, load, args.at_pressure)
    return {
        "nominal_load_N": float(load),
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
        error = fit.stderr[name]
        spread = f"+- {error:.3g}" if np.isfinite(error) else "(not identified by these data)"
        rows.append(Text(name, f"{fit.values[name]:.6g} {spread}"))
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
