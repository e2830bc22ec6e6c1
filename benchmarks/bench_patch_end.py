"""Benchmark: vectorised Eq. (16) solve against a plain scalar scipy brentq loop.

Run:  python benchmarks/bench_patch_end.py [--pairs 1000000] [--subset 2000]

Both methods run in the same process on the same random (H/a, K) pairs.  The baseline is the
printed Eq. (16) in trigonometric form, evaluated with the math module and solved by
``scipy.optimize.brentq`` pair by pair (no input checks in the loop: the cost of the root finder
alone).  The script prints the time per pair of each, their ratio, and the largest disagreement
on the subset.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np
from scipy.optimize import brentq

from tireshell.report.criterion import min_deflection_ratio, report_patch_end


def random_pairs(n: int, seed: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Deflection ratios between the Eq. (16) threshold and 0.5, K log-uniform in [10, 1e4]."""
    rng = np.random.default_rng(seed)
    K = 10.0 ** rng.uniform(1.0, 4.0, n)
    low = np.asarray(min_deflection_ratio(K))
    return low + (0.5 - low) * rng.uniform(1e-6, 1.0, n), K


def eq16_residual(theta: float, c0: float, K: float) -> float:
    """Eq. (16) as printed, right side minus left: zero at the patch end."""
    s, c = math.sin(theta), math.cos(theta)
    s2 = s * s
    bracket = 1.0 + K + 2.0 * (1.0 + s2) / (c * c) + (5.0 + 18.0 * s2 + s2 * s2) / c**4
    return c0 / c * bracket - (1.0 + K)


def brentq_loop(ratio: np.ndarray, K: np.ndarray) -> np.ndarray:
    """Baseline: scipy brentq on the printed Eq. (16), pair by pair, plain floats."""
    out = np.empty_like(ratio)
    for i, (r, k) in enumerate(zip(ratio.tolist(), K.tolist(), strict=True)):
        c0 = 1.0 - r
        out[i] = brentq(eq16_residual, 0.0, math.acos(c0), args=(c0, k), xtol=1e-15)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=1_000_000)
    parser.add_argument("--subset", type=int, default=2000)
    parser.add_argument("--repeat", type=int, default=3, help="best of this many timings")
    args = parser.parse_args()
    ratio, K = random_pairs(args.pairs)
    report_patch_end(ratio[:1000], K[:1000])  # warm-up

    vectorised = np.inf
    for _ in range(args.repeat):
        start = time.perf_counter()
        end = report_patch_end(ratio, K)
        vectorised = min(vectorised, time.perf_counter() - start)

    sub = slice(0, args.subset)
    looped = np.inf
    for _ in range(args.repeat):
        start = time.perf_counter()
        reference = brentq_loop(ratio[sub], K[sub])
        looped = min(looped, time.perf_counter() - start)

    per_vec = vectorised / args.pairs
    per_loop = looped / args.subset
    error = np.abs(np.asarray(end.half_angle)[sub] - reference).max()
    print(
        f"vectorised Eq. (16): {args.pairs} pairs in {vectorised:.3f} s "
        f"({per_vec * 1e9:.0f} ns/pair)"
    )
    print(
        f"brentq loop:         {args.subset} pairs in {looped:.3f} s ({per_loop * 1e6:.1f} us/pair)"
    )
    print(f"speed-up per pair:   {per_loop / per_vec:.0f}x")
    print(f"max |difference| on the subset: {error:.2e} rad")


if __name__ == "__main__":
    main()
