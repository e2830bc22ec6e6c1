"""``tireshell plot``: a study's result against one of its inputs (lines, heat map, scatter)."""

from __future__ import annotations

import argparse
from pathlib import Path

from ...common.errors import ParameterError
from ..options import Parser
from ..output import Output, Row

__all__ = ["HELP", "configure", "run"]

HELP = "Plot a study (tireshell sweep): a result against an input, lines or a heat map"


def configure(p: Parser) -> None:
    """Add the arguments of ``tireshell plot``: the study, ``--x``, ``--y``, ``--hue``, ``--at``.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    p.add_argument("study", help="the study's .zarr store or .nc file")
    p.add_argument("--x", required=True, help="the input along the x axis (deflection)")
    p.add_argument("--y", required=True, help="the result to plot (patch_length_m)")
    p.add_argument("--hue", help="an input drawn as one line per value (K)")
    p.add_argument(
        "--at",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="the value of an input not on the plot (nearest; a bare SI number), repeatable",
    )
    p.add_argument("--out", help="the figure (.png, .svg, .pdf); default: STUDY_Y.png")


def run(args: argparse.Namespace) -> Output:
    """Draw ``--y`` against ``--x`` from the study ``args.study``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments.

    Returns
    -------
    Output
        ``plot`` (the file written) and ``kind`` (``lines``, ``heatmap`` or ``scatter``).

    Raises
    ------
    ParameterError
        Naming ``--x``, ``--y``, ``--hue``, ``--at`` or the study when they do not fit.
    """
    from ...plots.base import check_plot_path, save_figure
    from ...plots.study import study_figure
    from ...studies.store import open_study

    study = Path(args.study)
    out = args.out or str(Path(study.name).with_suffix("").with_name(f"{study.stem}_{args.y}.png"))
    check_plot_path(out, "--out")
    at: dict[str, str] = {}
    for item in args.at:
        name, eq, value = item.partition("=")
        if not eq or not name or not value:
            raise ParameterError("--at", item, "NAME=VALUE (K=336)")
        at[name] = value
    figure, kind = study_figure(open_study(study), args.x, args.y, args.hue, at)
    path = save_figure(figure, out, "--out")
    return Output(
        {"plot": str(path), "kind": kind, "x": args.x, "y": args.y, "hue": args.hue},
        f"Study plot ({kind})",
        [Row("figure", "plot")],
    )
