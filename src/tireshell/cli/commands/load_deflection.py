"""``tireshell load-deflection``: load, stiffness and patch length against deflection."""

from __future__ import annotations

import argparse
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from ...common.errors import ParameterError
from ...contact.intersection import intersection_length
from ...contact.loaddeflection import MAX_POINTS, load_deflection
from ...contact.solution import REGIMES
from ...io.files import check_target
from ...io.tables import write_table
from ...plots.contact import describe_surface
from ..contact_options import (
    INFLATION,
    TREAD,
    add_contact_options,
    add_inflation_options,
    add_tread_options,
    check_plot_targets,
    load_scale_from,
    solver_errors,
    tension_group_from,
    tread_compliance_from,
)
from ..options import Parser, count, group_errors, length, lengths, surface_from
from ..output import Output, format_value
from ..progress import progress_bar

__all__ = ["HELP", "REGIME_CODES", "configure", "run"]

HELP = "Load, stiffness and patch length against deflection (exact contact)"
#: Regime codes of the ``regime_code`` column of ``--out``.
REGIME_CODES = {name: code for code, name in enumerate(REGIMES)}


def configure(p: Parser) -> None:
    """Add the options of ``tireshell load-deflection``: the contact options, the deflections,
    ``--out``, ``--plot``, ``--patch-plot``.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    add_contact_options(p, with_deflection=False)
    add_inflation_options(p)
    add_tread_options(p)
    group = p.add_mutually_exclusive_group(required=True)
    group.add_argument(
        "--max-deflection",
        type=length("--max-deflection"),
        help="deflections 0 .. H in --points equal steps",
    )
    group.add_argument(
        "--deflections",
        type=lengths("--deflections"),
        nargs="+",
        help="deflections, comma- or space-separated, e.g. 5mm,10mm,0.75in",
    )
    p.add_argument(
        "--points", type=count("--points"), help="number of deflections with --max-deflection (51)"
    )
    p.add_argument(
        "--out",
        required=True,
        help="CSV to write, units in the header; regime_code 0 none, 1 point, 2 patch, 3 multiple",
    )
    p.add_argument("--plot", help="write load and stiffness against deflection; .png, .svg, .pdf")
    p.add_argument(
        "--patch-plot",
        help="write patch length against deflection: exact, report criterion, geometric",
    )


def _deflections(args: argparse.Namespace) -> Any:
    if args.deflections is not None:
        if args.points is not None:
            raise ParameterError("--points", args.points, "used only with --max-deflection")
        values = [v for group in args.deflections for v in group]
        if not values:
            raise ParameterError("--deflections", "", "a comma-separated list such as 5mm,10mm")
        if len(values) > MAX_POINTS:
            raise ParameterError("--deflections", f"{len(values)} values", f"at most {MAX_POINTS}")
        return np.array(values)
    points = 51 if args.points is None else args.points
    if not 2 <= points <= MAX_POINTS:
        raise ParameterError("--points", points, f"from 2 to {MAX_POINTS}")
    if not args.max_deflection > 0.0:
        raise ParameterError("--max-deflection", args.max_deflection, "> 0")
    return np.linspace(0.0, args.max_deflection, points)


def run(args: argparse.Namespace) -> Output:
    """The load-deflection curve for the options given, written to ``--out`` (and plotted).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options: ``radius`` [m], ``K`` [-], the surface and band options,
        ``tension_group`` [-] or ``pressure`` [Pa], ``tread_compliance`` [-] or
        ``tread_stiffness`` [Pa/m], ``method``, ``nodes``,
        ``max_deflection`` [m] with ``points``, or ``deflections``
        [m], ``out`` (a CSV path), ``plot`` and ``patch_plot`` (figure paths or None).

    Returns
    -------
    Output
        The curve (:meth:`~tireshell.contact.loaddeflection.LoadDeflectionCurve.to_dict`:
        deflections and patch lengths [m], load parameters [-], loads [N] when the band
        options give a load scale), the ``geometric_length_m`` [m], the regime codes and the
        files written.

    Raises
    ------
    ParameterError
        If an input, the CSV path or a plot path is bad.
    CommandError
        If the contact solver fails.
    """
    check_plot_targets(("--plot", args.plot), ("--patch-plot", args.patch_plot))
    if not str(args.out).lower().endswith(".csv"):
        raise ParameterError("--out", args.out, "a file name ending in .csv")
    check_target(args.out, "--out")
    surface, info = surface_from(args)
    scale = load_scale_from(args)
    tension = tension_group_from(args)
    tread = tread_compliance_from(args)
    if (tension != 0.0 or tread != 0.0) and args.patch_plot is not None:
        raise ParameterError(
            "--patch-plot",
            args.patch_plot,
            "given without --pressure/--tension-group/--tread-stiffness/--tread-compliance "
            "(its comparison curves are the report's uninflated bare band)",
        )
    h = _deflections(args)
    with (
        group_errors(args, INFLATION),
        group_errors(args, TREAD),
        solver_errors(args.profile),
        progress_bar("load-deflection") as update,
    ):
        try:
            curve = load_deflection(
                args.radius,
                h,
                args.K,
                surface,
                method=args.method,
                nodes=args.nodes,
                progress=update,
                S=tension,
                tread_compliance=tread,
            )
        except ParameterError as exc:  # the deflections came from --max-deflection
            if exc.name == "deflections" and args.max_deflection is not None:
                raise ParameterError("--max-deflection", exc.value, exc.valid) from None
            raise
    chord = np.array([intersection_length(surface, args.radius, float(x)) for x in h])
    out = write_table(args.out, _columns(curve, scale, chord), name="--out")
    plots = _plots(args, curve, scale, surface, chord)
    payload: dict[str, Any] = {
        "method": args.method,
        "surface": info,
        **curve.to_dict(scale),
        "geometric_length_m": chord.tolist(),
        "regime_codes": REGIME_CODES,
        "out": str(out),
        "plots": [str(p) for p in plots],
    }
    notes = [REPORT_LOAD_NOTE] if args.method == "report" else []
    return Output(payload, *_table(args, curve, scale, surface, out, plots), notes)


#: Why the report method's loads are not a load-deflection curve of the band.
REPORT_LOAD_NOTE = (
    "note: Eq. (16) ends the patch where the holding pressure vanishes and carries no edge line "
    "loads, so above its threshold 7a/(K+8) the load is that of the patch pressure alone and "
    "drops below the point load just under the threshold; for the band's loads use --method "
    "exact"
)


def _columns(curve: Any, scale: float | None, chord: Any) -> dict[str, tuple[str, Any]]:
    columns: dict[str, tuple[str, Any]] = {"deflection": ("mm", curve.deflection)}
    columns["load_parameter"] = ("-", curve.load_parameter)
    if scale is not None:
        columns["load"] = ("N", curve.load(scale))
    if curve.deflection.size > 1:  # no slope from one point: no column rather than NaN
        if scale is not None:
            columns["stiffness"] = ("N/m", curve.stiffness(scale))
        else:
            columns["stiffness_parameter"] = ("1/m", curve.stiffness_parameter)
    columns["patch_length"] = ("mm", curve.patch_length)
    columns["geometric_length"] = ("mm", chord)
    columns["regime_code"] = ("-", [REGIME_CODES[r] for r in curve.regime])
    return columns


def _plots(
    args: argparse.Namespace, curve: Any, scale: float | None, surface: Any, chord: Any
) -> list[Path]:
    from ...plots.base import save_figure

    plots = []
    if args.plot is not None:
        from ...plots.curves import load_deflection_figure

        fig = load_deflection_figure(curve, load_scale=scale, surface=surface)
        plots.append(save_figure(fig, args.plot, "--plot"))
    if args.patch_plot is not None:
        from ...plots.curves import patch_length_figure

        with solver_errors():
            fig = patch_length_figure(
                args.radius,
                curve.deflection,
                args.K,
                surface,
                nodes=args.nodes,
                exact=curve if args.method == "exact" else None,
                report=curve if args.method == "report" else None,
                chord=chord,
            )
        plots.append(save_figure(fig, args.patch_plot, "--patch-plot"))
    return plots


def _table(
    args: argparse.Namespace,
    curve: Any,
    scale: float | None,
    surface: Any,
    out: Path,
    plots: list[Path],
) -> tuple[Callable[[], str], list[str]]:
    h = curve.deflection

    def title() -> str:
        return (
            f"Load against deflection on a {describe_surface(surface)} ({args.method}), "
            f"K = {args.K:g}{f', S = {curve.S:g}' if curve.S else ''}"
            f"{f', c = {curve.tread_compliance:g}' if curve.tread_compliance else ''}, "
            f"radius {format_value('radius_m', curve.radius)}"
        )

    load_head = "load [N]" if scale is not None else "F [-]"
    rows = [
        f"{h.size} deflections from {format_value('h_m', float(h[0]))} "
        f"to {format_value('h_m', float(h[-1]))}",
        f"{'H [mm]':>9} {load_head:>12} {'patch [mm]':>11}  regime",
    ]
    loads = curve.load(scale) if scale is not None else curve.load_parameter
    shown = range(h.size) if h.size <= 12 else np.unique(np.linspace(0, h.size - 1, 11).round())
    for i in (int(j) for j in shown):
        rows.append(
            f"{h[i] * 1000:9.3f} {loads[i]:12.6g} {curve.patch_length[i] * 1000:11.3f}  "
            f"{curve.regime[i]}"
        )
    if h.size > 12:
        rows.append(f"({h.size - 11} more rows in the file)")
    rows.append(f"wrote {out}")
    rows += [f"wrote {p}" for p in plots]
    return title, rows
