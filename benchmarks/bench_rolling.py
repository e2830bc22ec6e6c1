"""Benchmark: one steady rolling solve, the O(N) contact solver against Lemke's method.

Run:  python benchmarks/bench_rolling.py [--lemke-up-to 8192]

The problem is a damped rolling band (K = 3000, H/a = 0.069, speed group
M = 1, damping group D = 50: a non-symmetric compliance).  tireshell solves it from 4096 to
65,536 nodes (coarse to fine, O(N) face solves, Lemke only on the small candidate sets).  The
baseline is the general-purpose dense solver of the same LCP: Lemke's method
(:func:`tireshell.contact.lemke.lemke`) on every node the undeformed band overlaps or comes
within the largest overlap of (the candidate set of the dense solves), with the circulant
compliance built by FFT.  Its cost grows like (candidates)^2 per pivot and one pivot per
contact node, about N^3; it is run up to ``--lemke-up-to`` nodes and, above, its time is
extrapolated from the measured log-log slope (printed as an estimate, not measured).  For
each size the script prints both times, their ratio and the largest difference of the nodal
forces relative to their peak.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from tireshell.band.operator import BandOperator
from tireshell.contact.face import compliance_block, compliance_column
from tireshell.contact.grid import grid
from tireshell.contact.lcp import solve_lcp
from tireshell.contact.lemke import lemke
from tireshell.contact.solve import contact_problem
from tireshell.dynamics.steady import solve_rolling

A, H, K, M, D = 0.3665, 0.0254, 3000.0, 1.0, 50.0


def lemke_forces(g: np.ndarray, op: BandOperator) -> np.ndarray:
    """Nodal forces by Lemke's method on the candidate nodes (dense)."""
    reach = float(np.max(g))
    idx = np.flatnonzero(np.isfinite(g) & (g > -reach))
    block = compliance_block(compliance_column(g.size, op), idx)
    force = np.zeros(g.size)
    force[idx] = lemke(block, -g[idx])
    return force


def timed(function, *args, repeat: int = 3, **kwargs):
    best, result = np.inf, None
    for _ in range(repeat):
        start = time.perf_counter()
        result = function(*args, **kwargs)
        best = min(best, time.perf_counter() - start)
    return best, result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--lemke-up-to",
        type=int,
        default=8192,
        help="largest grid Lemke is run on (2 sizes at least are needed to extrapolate beyond)",
    )
    args = parser.parse_args()
    op = BandOperator(K, 0.0, M, D)
    problem = contact_problem(A, H, K, M=M, D=D)
    solve_rolling(A, H, K, M=M, D=D, nodes=1024)  # warm-up
    print(f"steady rolling, K = {K:g}, H/a = {H / A:.3f}, M = {M:g}, D = {D:g}")
    print(f"{'nodes':>7} {'tireshell [s]':>14} {'Lemke [s]':>12} {'ratio':>8} {'agreement':>10}")
    measured: list[tuple[int, float]] = []
    for nodes in (4096, 8192, 16384, 32768, 65536):
        g = problem.gap(grid(nodes))
        fast_time, fast = timed(solve_lcp, g, op)
        full_time, _ = timed(solve_rolling, A, H, K, repeat=1, M=M, D=D, nodes=nodes)
        if nodes <= args.lemke_up_to:
            slow_time, slow = timed(lemke_forces, g, op, repeat=1)
            measured.append((nodes, slow_time))
            agreement = float(np.max(np.abs(fast.force - slow)) / np.max(slow))
            print(
                f"{nodes:7d} {fast_time:14.4f} {slow_time:12.3f} "
                f"{slow_time / fast_time:8.0f} {agreement:10.1e}"
            )
        elif len(measured) >= 2:
            (n0, t0), (n1, t1) = measured[-2], measured[-1]
            slope = np.log(t1 / t0) / np.log(n1 / n0)
            estimate = t1 * (nodes / n1) ** slope
            print(
                f"{nodes:7d} {fast_time:14.4f} {estimate:11.0f}* {estimate / fast_time:8.0f}"
                f" {'-':>10}"
            )
        else:
            print(f"{nodes:7d} {fast_time:14.4f} {'(not run)':>12}")
        print(f"{'':7} (whole solve_rolling with zones and powers: {full_time:.4f} s)")
    if len(measured) >= 2:
        print(f"* Lemke extrapolated with the measured slope {slope:.2f} (log time / log nodes)")


if __name__ == "__main__":
    main()
