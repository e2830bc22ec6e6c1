"""``tireshell sweep``: a study (a grid of options, random draws) run on this machine or a cluster.

The study file names a command and its options (:mod:`tireshell.cli.study.file`); the result is
an xarray Dataset in a Zarr store, written chunk by chunk and resumable, or a netCDF file.
"""

from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path
from typing import Any

from ..options import Parser, count
from ..output import Output, Row
from ..progress import progress_bar

__all__ = ["HELP", "configure", "run"]

HELP = "Run a study: a command over a grid of options and random draws (Dask, Zarr, resumable)"


def configure(p: Parser) -> None:
    """Add the arguments of ``tireshell sweep``: the study, ``--workers`` or ``--scheduler``.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    p.add_argument(
        "study", help="the study file (TOML): command, output, [inputs], [grid], [sample]"
    )
    where = p.add_mutually_exclusive_group()
    where.add_argument(
        "--workers",
        type=count("--workers"),
        help="worker processes of a local Dask cluster (1: run here); default: the cores",
    )
    where.add_argument(
        "--scheduler",
        help="address of a running Dask distributed scheduler (tcp://host:8786) to run on",
    )
    p.add_argument(
        "--resume",
        action="store_true",
        help="go on with the study in the output where an interrupted run stopped",
    )


def run(args: argparse.Namespace) -> Output:
    """Run the study of ``args.study``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments: ``study``, ``workers``, ``scheduler``, ``resume``.

    Returns
    -------
    Output
        ``cases``, ``failed``, ``seconds``, ``output``, and ``command``, ``dims``,
        ``results``, ``resumed_cases``, ``chunks``, ``workers``.

    Raises
    ------
    ParameterError
        For a bad study (naming its key), ``--workers``, ``--scheduler`` or the output.
    """
    from .file import load_study
    from .sweep import run_sweep

    study = load_study(args.study)
    if study.output is None:  # the command line keeps its result: beside, named for the study
        study = replace(study, output=Path(f"{Path(args.study).stem}.zarr"))
    with progress_bar("sweep") as update:
        done = run_sweep(
            study,
            args.workers,
            args.scheduler,
            args.resume,
            lambda finished, total: update(finished / total),
        )
    dataset = done.dataset
    payload: dict[str, Any] = {
        "cases": done.run.cases,
        "failed": done.run.failed,
        "seconds": done.run.seconds,
        "output": None if done.output is None else str(done.output),
        "command": dataset.attrs.get("command", ""),
        "dims": {str(d): int(n) for d, n in dataset.sizes.items()},
        "results": sorted(str(v) for v in dataset.data_vars if v != "status"),
        "resumed_cases": done.run.resumed,
        "chunks": done.chunks,
        "workers": done.workers,
    }
    return Output(
        payload,
        f"Study of tireshell {payload['command']}: "
        + " x ".join(f"{d} {n}" for d, n in payload["dims"].items()),
        [
            Row("cases", "cases"),
            Row("failed", "failed"),
            Row("done before (resumed)", "resumed_cases"),
            Row("seconds", "seconds"),
            Row("output", "output"),
        ],
        [f"  {done.run.seconds:.3g} s on {done.workers} worker(s), {done.chunks} chunk(s)"],
    )
