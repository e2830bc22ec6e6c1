"""Benchmark: vectorised Eq. (16) solve against a per-element scipy brentq loop.

Run:  python benchmarks/bench_patch_end.py [--pairs 1000000] [--subset 2000]

Both methods run in the same process on the same random (H/a, K) pairs; the script prints the
time per pair of each, their ratio, and the largest disagreement on the subset.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from scipy.optimize import brentq

from tireshell.geometry import theta0_from_deflection
from tireshell.patch import interior_pressure, min_deflection_ratio, report_patch_end


def random_pairs(n: int, seed: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Deflection ratios between the Eq. (16) threshold and 0.5, K log-uniform in [10, 1e4]."""
    rng = np.random.default_rng(seed)
    K = 10.0 ** rng.uniform(1.0, 4.0, n)
    low = np.asarray(min_deflection_ratio(K))
    return low + (0.5 - low) * rng.uniform(1e-6, 1.0, n), K


def brentq_loop(ratio: np.ndarray, K: np.ndarray) -> np.ndarray:
    """Reference: scipy brentq on the trigonometric interior pressure, element by element."""
    out = np.empty_like(ratio)
    for i, (r, k) in enumerate(zip(ratio, K, strict=True)):
        t0 = float(theta0_from_deflection(r, 1.0))
        out[i] = brentq(lambda t, t0=t0, k=k: interior_pressure(t, t0, k), 0.0, t0, xtol=1e-15)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=1_000_000)
    parser.add_argument("--subset", type=int, default=2000)
    args = parser.parse_args()
    ratio, K = random_pairs(args.pairs)
    report_patch_end(ratio[:1000], K[:1000])  # warm-up

    start = time.perf_counter()
    end = report_patch_end(ratio, K)
    vectorised = time.perf_counter() - start

    sub = slice(0, args.subset)
    start = time.perf_counter()
    reference = brentq_loop(ratio[sub], K[sub])
    looped = time.perf_counter() - start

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
