"""Benchmark: tireshell's contact solvers, their growth with the grid, and general-purpose solvers
of the same discrete problem, all in one process.

Run:  python benchmarks/bench_contact.py [--quick] [--repeats 3] [--budget 60]

1. The semi-analytic flat-road solution, timed per deflection over a sweep of ``H``.
2. The discretised solution (``solve_lcp``: coarse to fine, ``O(N)`` face solves) on a flat
   road, on a large patch (a = 14.43 in, H = 2.886 in, K = 1e4) and on a cleat, from 4096 to
   262,144 nodes: time (best of ``--repeats``), face solves over all grids, the load against a
   reference (the semi-analytic solution; for the cleat the 65,536-node value), and the
   log-log slope of the time against the nodes.  Grids beyond 65,536 nodes lie outside the
   public range (``tireshell.contact.grid.MAX_NODES``): they are timed here to measure the
   growth, and their loads show why the range stops there (the rounding of the gap, amplified
   by the fourth difference, swamps the distributed pressure).
3. The same discrete problem ``min 1/2 f'Cf - g'f, f >= 0`` on the candidate nodes (finite
   ``g > -max g``) solved by OSQP (dense QP, polished, ``eps_abs = eps_rel = 1e-6``) and by
   ``scipy.optimize.nnls`` after the Cholesky transform ``C_cc = R'R``, at 4096 and 16384 nodes:
   time (building ``C_cc`` excluded), ratio to tireshell, and agreement
   ``max |f - f_tireshell| / max f_tireshell``.  A baseline whose estimated time (cubic in the
   candidates) exceeds ``--budget`` is skipped with the reason printed.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import time
from collections.abc import Callable

import numpy as np
from scipy.linalg import cholesky, solve_triangular
from scipy.optimize import nnls

from tireshell.contact.face import compliance_column
from tireshell.contact.grid import grid
from tireshell.contact.lcp import solve_lcp
from tireshell.contact.solve import contact_problem, solve_contact
from tireshell.contact.surfaces import Cleat, FlatRoad

try:  # optional baseline
    import osqp
except ImportError:  # pragma: no cover - depends on the environment
    osqp = None

INCH = 0.0254
CASES = {  # name: (radius [m], deflection [m], K, surface)
    "flat road": (0.3665, 0.0254, 336.0, FlatRoad()),
    "large patch": (14.43 * INCH, 2.886 * INCH, 1.0e4, FlatRoad()),
    "cleat 5 x 20 mm": (0.3665, 0.0254, 336.0, Cleat(height=0.005, width=0.02, position=0.03)),
}
GRIDS = (4096, 8192, 16384, 32768, 65536, 131072, 262144)


def best_of(fn: Callable[[], object], repeats: int) -> tuple[float, object]:
    best, result = math.inf, None
    for _ in range(max(repeats, 1)):
        start = time.perf_counter()
        out = fn()
        elapsed = time.perf_counter() - start
        if elapsed < best:
            best, result = elapsed, out
    return best, result


def fmt_time(seconds: float) -> str:
    if seconds < 1e-3:
        return f"{seconds * 1e6:.0f} us"
    return f"{seconds * 1e3:.1f} ms" if seconds < 1.0 else f"{seconds:.2f} s"


def semi_analytic(deflections: int, repeats: int) -> None:
    print("1. Semi-analytic flat road, a = 0.3665 m, K = 336")
    h = np.linspace(0.002, 0.04, deflections)
    times = [best_of(lambda x=x: solve_contact(0.3665, float(x), 336.0), repeats)[0] for x in h]
    print(
        f"   {deflections} deflections from 2 to 40 mm: mean {fmt_time(float(np.mean(times)))}, "
        f"max {fmt_time(max(times))} a deflection\n"
    )


def scaling(grids: tuple[int, ...], repeats: int) -> None:
    print("2. Discretised contact (solve_lcp, coarse to fine), growth with the grid")
    header = f"   {'case':<16} {'nodes':>7} {'time':>10} {'solves':>7} {'load F':>14} {'vs ref':>9}"
    print(header)
    for name, (a, h, K, surface) in CASES.items():
        problem = contact_problem(a, h, K, surface)
        reference = (
            solve_contact(a, h, K, surface).load_parameter
            if surface.symmetric_smooth
            else solve_contact(a, h, K, surface, method="discrete", nodes=65536).load_parameter
        )
        times = []
        for n in grids:
            theta = grid(n)
            g = problem.gap(theta)
            elapsed, result = best_of(lambda g=g, op=problem.operator: solve_lcp(g, op), repeats)
            load = float(np.sum(result.force * np.cos(theta)))  # type: ignore[attr-defined]
            times.append(elapsed)
            print(
                f"   {name:<16} {n:>7} {fmt_time(elapsed):>10} "
                f"{result.iterations:>7} {load:>14.8g} {load / reference - 1:>9.1e}"  # type: ignore[attr-defined]
            )
        slope = np.polyfit(np.log(grids), np.log(times), 1)[0]
        inside = [i for i, n in enumerate(grids) if n <= 65536]
        slope_in = np.polyfit(np.log(np.array(grids)[inside]), np.log(np.array(times)[inside]), 1)[
            0
        ]
        print(
            f"   {name:<16} log-log slope {slope:.2f} over {grids[0]}-{grids[-1]} nodes, "
            f"{slope_in:.2f} up to 65536\n"
        )


def _candidate_qp(g: np.ndarray, K: float) -> tuple[np.ndarray, np.ndarray]:
    from tireshell.band.operator import BandOperator

    nodes = g.size
    cand = np.flatnonzero(np.isfinite(g) & (g > -np.max(g)))
    column = compliance_column(nodes, BandOperator(K))
    return cand, column[(cand[:, None] - cand[None, :]) % nodes]


def baselines(grids: tuple[int, ...], repeats: int, budget: float) -> None:
    print("3. The same discrete problem by general-purpose solvers (building C_cc excluded)")
    print(
        f"   {'case':<16} {'nodes':>6} {'cand.':>6} {'tireshell':>10} {'nnls':>18} "
        f"{'OSQP eps 1e-6':>24}"
    )
    for name, (a, h, K, surface) in CASES.items():
        if name == "large patch":
            continue
        problem = contact_problem(a, h, K, surface)
        estimate_nnls = estimate_osqp = 0.0
        for n in grids:
            g = problem.gap(grid(n))
            ours_t, ours = best_of(lambda g=g, op=problem.operator: solve_lcp(g, op), repeats)
            f_ref = ours.force  # type: ignore[attr-defined]
            cand, block = _candidate_qp(g, K)
            scale = float(np.max(f_ref))
            cells = []
            for label, estimate, run in (
                ("nnls", estimate_nnls, lambda b=block, gc=g[cand]: _nnls(b, gc)),
                ("osqp", estimate_osqp, lambda b=block, gc=g[cand]: _osqp(b, gc, budget)),
            ):
                if label == "osqp" and osqp is None:
                    cells.append("osqp not installed")
                    continue
                if estimate > budget:
                    cells.append(f"skipped (~{estimate:.0f} s)")
                    continue
                elapsed, forces = best_of(run, 1 if estimate > 1 else repeats)
                full = np.zeros(n)
                full[cand] = forces  # type: ignore[index]
                off = float(np.max(np.abs(full - f_ref)) / scale)
                cells.append(f"{fmt_time(elapsed)} ({elapsed / ours_t:.0f}x; {off:.0e})")
                growth = 8.0 * elapsed  # cubic in the candidates, which double with the grid
                if label == "nnls":
                    estimate_nnls = growth
                else:
                    estimate_osqp = growth
            print(
                f"   {name:<16} {n:>6} {cand.size:>6} {fmt_time(ours_t):>10} {cells[0]:>18} "
                f"{cells[1]:>24}"
            )
    print()


def _nnls(block: np.ndarray, g: np.ndarray) -> np.ndarray:
    r = cholesky(block)
    forces, _ = nnls(r, solve_triangular(r, g, trans="T"), maxiter=50 * g.size)
    return forces


def _osqp(block: np.ndarray, g: np.ndarray, budget: float) -> np.ndarray:
    import scipy.sparse as sparse

    scale = 1.0 / float(np.max(block))
    solver = osqp.OSQP()
    solver.setup(
        P=sparse.csc_matrix(np.triu(block * scale)),
        q=-g * scale,
        A=sparse.identity(g.size, format="csc"),
        l=np.zeros(g.size),
        u=np.full(g.size, np.inf),
        eps_abs=1e-6,
        eps_rel=1e-6,
        max_iter=1_000_000,
        time_limit=budget,
        polishing=True,
        verbose=False,
    )
    return np.asarray(solver.solve(raise_error=False).x)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="smaller grids and fewer repeats")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--budget", type=float, default=60.0, help="[s] per baseline run")
    args = parser.parse_args()
    repeats = 1 if args.quick else args.repeats
    print(
        f"Python {platform.python_version()}, NumPy {np.__version__}, {os.cpu_count()} cores, "
        f"{platform.machine()}\n"
    )
    semi_analytic(10 if args.quick else 50, repeats)
    scaling(GRIDS[:4] if args.quick else GRIDS, repeats)
    baselines((4096,) if args.quick else (4096, 16384), repeats, args.budget)


if __name__ == "__main__":
    main()
