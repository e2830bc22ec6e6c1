"""Throughput of studies (``tireshell sweep``) against a plain Python loop over the API.

Two studies, each run with one worker (in this process), with two workers (the local Dask
cluster ``--workers 2`` starts) and on a separately started ``LocalCluster`` of two workers
reached by its address (``--scheduler``), each in a fresh process so that its peak memory is its
own:

- *contact*: the exact flat-road contact (``tireshell contact``, semi-analytic) over a grid of
  deflections x K, 10^5 cases by default, run case by case (each a command line in process);
- *patch*: the Eq. (16) patch end (``tireshell patch``) over 10^7 grid points, vectorised in
  chunks of 65,536 cases, streamed to Zarr.

The baseline is the loop a user would write in the same run: ``tireshell.solve_contact`` and
``tireshell.report_patch_end`` called once per case (on the first ``--loop-cases`` cases, then
cases per second).  The studies' values are checked against the loop's on those cases, and the
runs against each other (identical Datasets).  Each study also runs at a tenth of its size, to
print how the cost grows with the number of cases.

Run: ``python benchmarks/bench_studies.py [--contact-cases 100000] [--patch-cases 10000000]
[--loop-cases 2000]``; ``--quick`` runs 10^4 and 10^6 cases.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

INCH = 0.0254
RADIUS = 14.43 * INCH


def contact_study(cases: int, output: str) -> dict:
    n_k = 10 ** max(1, round(math.log10(cases) / 2))
    return {
        "command": "contact",
        "output": output,
        "inputs": {"radius": "14.43in"},
        "grid": {
            "deflection": {"linspace": ["0.3in", "2.5in", cases // n_k]},
            "K": {"logspace": [2, 4, n_k]},
        },
    }


def patch_study(cases: int, output: str) -> dict:
    n_k = 10 ** max(1, round(math.log10(cases) / 2))
    return {
        "command": "patch",
        "output": output,
        "inputs": {"radius": "14.43in"},
        "grid": {
            "deflection": {"linspace": ["0.2in", "3in", cases // n_k]},
            "K": {"logspace": [1, 4, n_k]},
        },
    }


def peak_memory_mb() -> float:
    """This process's peak resident memory [MB] (Linux ``VmHWM``: ``ru_maxrss`` would carry the
    peak of the process that started it)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return float(line.split()[1]) / 1024
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def run_one(config: dict) -> dict:
    """One study in this (fresh) process: time, counts and peak memory."""
    from tireshell.cli.study.sweep import run_sweep

    cluster = None
    scheduler = None
    if config["where"] == "scheduler":
        from distributed import LocalCluster

        cluster = LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0"
        )
        scheduler = cluster.scheduler_address
    workers = {"here": 1, "workers": 2, "scheduler": None}[config["where"]]
    start = time.perf_counter()
    done = run_sweep(config["study"], workers=workers, scheduler=scheduler)
    seconds = time.perf_counter() - start
    worker_peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    if cluster is not None:
        from distributed import Client

        with Client(cluster) as client:
            worker_peak = max(client.run(peak_memory_mb).values())
        cluster.close()
    return {
        "seconds": seconds,
        "cases": done.run.cases,
        "failed": done.run.failed,
        "chunks": done.chunks,
        "peak_self_MB": peak_memory_mb(),
        "peak_worker_MB": worker_peak,
    }


def in_fresh_process(study: dict, where: str) -> dict:
    text = json.dumps({"study": study, "where": where})
    done = subprocess.run(
        [sys.executable, __file__, "--one", text], capture_output=True, text=True, check=False
    )
    if done.returncode != 0:
        raise RuntimeError(done.stderr[-2000:])
    return json.loads(done.stdout.strip().splitlines()[-1])


def api_loop(study: dict, count: int, case) -> tuple[float, np.ndarray]:
    """The user's loop: ``case(deflection, K)`` per case of the grid (C order), cases/s, values."""
    from tireshell.cli.study.file import load_study

    deflections, ks = (a.values for a in load_study(study).design.axes)
    values = []
    start = time.perf_counter()
    for i in range(count):
        row, column = divmod(i, len(ks))
        values.append(case(float(deflections[row]), float(ks[column])))
    return count / (time.perf_counter() - start), np.array(values, dtype=float)


def contact_case(deflection: float, K: float) -> float:
    """``tireshell.solve_contact``: the load parameter."""
    from tireshell import solve_contact

    return solve_contact(RADIUS, deflection, K).load_parameter


def patch_case(deflection: float, K: float) -> float:
    """``tireshell.report_patch_end``: the patch length [m]."""
    from tireshell import report_patch_end

    return float(report_patch_end(deflection / RADIUS, K).patch_length(RADIUS))


def check_against_loop(output: str, name: str, expected: np.ndarray) -> float:
    import xarray as xr

    values = xr.open_zarr(output)[name].values.ravel()[: len(expected)]
    return float(np.max(np.abs(values - expected) / np.maximum(np.abs(expected), 1e-300)))


def same_datasets(outputs: list[str]) -> str:
    """``identical``, or what differs, variable by variable (one at a time: bounded memory)."""
    import xarray as xr

    first = xr.open_zarr(outputs[0])
    differences = []
    for other in map(xr.open_zarr, outputs[1:]):
        if first.attrs != other.attrs or set(first.variables) != set(other.variables):
            differences.append(f"{other.encoding.get('source', '')}: attributes or variables")
            continue
        for name in first.variables:
            if not first[name].load().identical(other[name].load()):
                differences.append(f"{name} differs")
    return "identical" if not differences else "; ".join(differences)


def bench(kind: str, cases: int, loop_cases: int, folder: Path) -> None:
    make = contact_study if kind == "contact" else patch_study
    result = "load_parameter" if kind == "contact" else "patch_length_m"
    case = contact_case if kind == "contact" else patch_case
    print(f"\n== {kind} study ==")
    rates: dict[str, list[float]] = {}
    for size in (max(cases // 10, 100), cases):
        outputs = []
        for where in ("here", "workers", "scheduler"):
            output = str(folder / f"{kind}-{size}-{where}.zarr")
            run = in_fresh_process(make(size, output), where)
            outputs.append(output)
            rate = run["cases"] / run["seconds"]
            rates.setdefault(where, []).append(run["seconds"])
            print(
                f"{run['cases']:>10} cases  {where:<9}  {run['seconds']:8.1f} s  "
                f"{rate:10.0f} cases/s  {run['chunks']:>6} chunks  failed {run['failed']:>6}  "
                f"peak {run['peak_self_MB']:.0f} MB (largest worker {run['peak_worker_MB']:.0f} MB)"
            )
        print(f"    the three runs' Datasets: {same_datasets(outputs)}")
    for where, (small, large) in rates.items():
        growth = math.log(large / small) / math.log(10)
        print(f"    {where:<9}: time grows as cases^{growth:.2f} (from {cases // 10} to {cases})")
    study = make(cases, str(folder / f"{kind}-{cases}-here.zarr"))
    rate, expected = api_loop(study, loop_cases, case)
    worst = check_against_loop(study["output"], result, expected)
    print(
        f"    plain loop over the API ({loop_cases} cases): {rate:.0f} cases/s; the study's "
        f"{result} on them within {worst:.1e} (relative) of the loop's"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--contact-cases", type=int, default=100_000)
    parser.add_argument("--patch-cases", type=int, default=10_000_000)
    parser.add_argument("--loop-cases", type=int, default=2000)
    parser.add_argument("--quick", action="store_true", help="10^4 and 10^6 cases")
    parser.add_argument("--only", choices=("patch", "contact"), help="one of the two studies")
    parser.add_argument("--one", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.one:
        print(json.dumps(run_one(json.loads(args.one))))
        return
    if args.quick:
        args.contact_cases, args.patch_cases = 10_000, 1_000_000
    print(f"{os.cpu_count()} cores; each study in a fresh process")
    with tempfile.TemporaryDirectory() as folder:
        if args.only in (None, "patch"):
            bench("patch", args.patch_cases, args.loop_cases * 10, Path(folder))
        if args.only in (None, "contact"):
            bench("contact", args.contact_cases, args.loop_cases, Path(folder))


if __name__ == "__main__":
    main()
