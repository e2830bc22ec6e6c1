"""``tireshell reproduce``: the report's results and figures recomputed (the main job)."""

from __future__ import annotations

import argparse
from pathlib import Path

from ...studies.reproduce import reproduce_report
from ..options import Parser
from ..output import Output
from ..report_text import format_report
from .figures import DEFAULT_OUT, write_figures

__all__ = ["HELP", "configure", "run"]

HELP = "Recompute the report's results and figures (the main job)"


def configure(p: Parser) -> None:
    """Add the options of ``tireshell reproduce``: ``--out``.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    p.add_argument("--out", default=DEFAULT_OUT, help=f"figure folder (default {DEFAULT_OUT})")


def run(args: argparse.Namespace) -> Output:
    """The report's results recomputed, and its figures written to ``--out`` (with matplotlib).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options: ``out``, the figure folder.

    Returns
    -------
    Output
        The results of :func:`~tireshell.studies.reproduce.reproduce_report` (SI) and the
        figure paths (``figures``, empty without matplotlib), with the text tables as title.

    Raises
    ------
    ParameterError
        If ``--out`` is a file.
    """
    from ...plots.base import require_matplotlib

    results = reproduce_report()
    try:
        require_matplotlib()
    except ImportError:
        figures: list[str] = []
        notes = ['figures skipped: matplotlib is not installed (pip install "tireshell[plot]")']
    else:
        figures = [str(p) for p in write_figures(str(args.out))]
        notes = [f"Figures 5, 7 and 8 written to {Path(args.out).resolve()}/:"]
        notes += [f"  {Path(p).name}" for p in figures]
    return Output({**results, "figures": figures}, format_report(results), (), ["", *notes])
