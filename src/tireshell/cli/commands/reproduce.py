"""``tireshell reproduce``: the report's results and figures recomputed (the main job)."""

from __future__ import annotations

import argparse
from pathlib import Path

from ...studies.reproduce import reproduce_report
from ..options import Parser
from ..output import Output
from ..report_text import format_report
from .figures import DEFAULT_OUT, write_figures

HELP = "Recompute the report's results and figures (the main job)"


def configure(p: Parser) -> None:
    p.add_argument("--out", default=DEFAULT_OUT, help=f"figure folder (default {DEFAULT_OUT})")


def run(args: argparse.Namespace) -> Output:
    results = reproduce_report()
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        figures: list[str] = []
        notes = ['figures skipped: matplotlib is not installed (pip install "tireshell[plot]")']
    else:
        figures = [str(p) for p in write_figures(Path(args.out))]
        notes = [f"Figures 5, 7 and 8 written to {Path(args.out).resolve()}/:"]
        notes += [f"  {Path(p).name}" for p in figures]
    return Output({**results, "figures": figures}, format_report(results), (), ["", *notes])
