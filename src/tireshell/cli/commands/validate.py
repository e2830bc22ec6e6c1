"""``tireshell validate``: the band fitted on part of public tire data, predicting the rest."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from ...common.errors import ParameterError
from ...fitting.identify import FIT_MODELS
from ...io.files import make_folder
from ...io.validation import validate_case, validation_cases
from ..options import Parser
from ..output import Output, Text
from ..progress import progress_bar

__all__ = ["HELP", "configure", "run"]

HELP = "Validate the band's models on public tire data: fit on part, predict the rest"


def configure(p: Parser) -> None:
    """Add the options of ``tireshell validate``.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    p.add_argument("--data", help="a folder of .tir files (default the shipped ones)")
    p.add_argument(
        "--models",
        default="report,inflated",
        help=f"comma-separated models of {', '.join(FIT_MODELS)} (tread is slow: a grid solve "
        "per sample; default report,inflated)",
    )
    p.add_argument("--plot", help="a folder for the error plots (loads.png, footprints.png)")


def run(args: argparse.Namespace) -> Output:
    """Every validation case, for every model asked for.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options.

    Returns
    -------
    Output
        ``results``: one record per case and model (held-out ``<kind>_rms_error`` SI and
        ``<kind>_relative_error``, or ``error``), and ``plots``.
    """
    models = [m.strip() for m in str(args.models).split(",") if m.strip()]
    if not models or any(model not in FIT_MODELS for model in models):
        raise ParameterError("--models", args.models, f"models among {', '.join(FIT_MODELS)}")
    cases = validation_cases(args.data)
    results: list[dict[str, Any]] = []
    with progress_bar("validate") as update:
        total = len(cases) * len(models)
        for i, case in enumerate(cases):
            for j, model in enumerate(models):
                results.append(validate_case(case, model))
                update((i * len(models) + j + 1) / total)
    plots = _plots(args.plot, results) if args.plot else []
    payload = {"results": results, "plots": plots}
    return Output(payload, "Validation: held-out errors of the band's models", _rows(results))


def _plots(folder: str, results: list[dict[str, Any]]) -> list[str]:
    from ...plots.base import save_figure
    from ...plots.validation import validation_figure

    out = make_folder(Path(folder), "--plot")
    paths = []
    for kind in ("loads", "footprints"):
        if any(f"{kind}_relative_error" in r for r in results):
            path = save_figure(
                validation_figure(results, kind), Path(out) / f"{kind}.png", "--plot"
            )
            paths.append(str(path))
    return paths


def _rows(results: list[dict[str, Any]]) -> list[Text | str]:
    rows: list[Text | str] = []
    for r in results:
        if "error" in r:
            text = f"not fitted: {r['error']}"
        else:
            parts = [
                f"{kind} {100 * r[f'{kind}_relative_error']:.1f} %"
                for kind in ("loads", "footprints")
                if f"{kind}_relative_error" in r
            ]
            text = "held out: " + ", ".join(parts)
        rows.append(Text(f"{r['case']} [{r['model']}]", text))
    return rows
