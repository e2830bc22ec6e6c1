"""``tireshell figures``: the report's Figs. 5, 7 and 8 as PNG and SVG."""

from __future__ import annotations

import argparse
from pathlib import Path

from ...common.errors import ParameterError
from ..options import Parser
from ..output import Output

HELP = "Write the report's Figs. 5, 7 and 8 (PNG and SVG)"
DEFAULT_OUT = "tireshell-output"


def configure(p: Parser) -> None:
    p.add_argument("--out", default=DEFAULT_OUT, help=f"output folder (default {DEFAULT_OUT})")


def write_figures(out: Path) -> list[Path]:
    """Write the figures into the folder ``out`` (created if needed)."""
    try:
        from ...plots.report_figures import write_report_figures
    except ImportError as exc:  # pragma: no cover - depends on the install
        raise ParameterError("figures", "unavailable", f"matplotlib installed ({exc})") from None
    if out.exists() and not out.is_dir():
        raise ParameterError("--out", str(out), "a folder (this is a file)")
    out.mkdir(parents=True, exist_ok=True)
    return write_report_figures(out)


def run(args: argparse.Namespace) -> Output:
    paths = write_figures(Path(args.out))
    return Output({"figures": [str(p) for p in paths]}, "Figures", [f"wrote {p}" for p in paths])
