"""``tireshell figures``: the report's Figs. 5, 7 and 8 as PNG and SVG."""

from __future__ import annotations

import argparse
from pathlib import Path

from ...common.errors import ParameterError
from ..options import Parser
from ..output import Output
from ..progress import progress_bar

__all__ = ["DEFAULT_OUT", "HELP", "configure", "run", "write_figures"]

HELP = "Write the report's Figs. 5, 7 and 8 (PNG and SVG)"
DEFAULT_OUT = "tireshell-output"


def configure(p: Parser) -> None:
    """Add the options of ``tireshell figures``: ``--out``.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    p.add_argument("--out", default=DEFAULT_OUT, help=f"output folder (default {DEFAULT_OUT})")


def write_figures(out: str) -> list[Path]:
    """Write the figures into the folder ``out`` (created if needed).

    Parameters
    ----------
    out : str
        Output folder, as ``--out`` gave it.

    Returns
    -------
    list of pathlib.Path
        The files written (PNG and SVG of Figs. 5, 7 and 8).

    Raises
    ------
    ParameterError
        If matplotlib is missing, ``out`` is empty or it is a file.
    """
    from ...plots.base import require_matplotlib
    from ...plots.report_figures import write_report_figures

    try:
        require_matplotlib()
    except ImportError as exc:
        raise ParameterError("figures", "unavailable", f"matplotlib installed ({exc})") from None
    if not out.strip():
        raise ParameterError("--out", out, "a folder name")
    folder = Path(out)  # made, or refused naming --out, by write_report_figures
    with progress_bar("figures") as update:
        return write_report_figures(folder, name="--out", progress=update)


def run(args: argparse.Namespace) -> Output:
    """Write the report's figures into the folder ``--out``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options: ``out``, the output folder.

    Returns
    -------
    Output
        The paths written (``figures``).

    Raises
    ------
    ParameterError
        If matplotlib is missing or ``--out`` is a file.
    """
    paths = write_figures(str(args.out))
    return Output({"figures": [str(p) for p in paths]}, "Figures", [f"wrote {p}" for p in paths])
