"""Benchmark: natural frequencies for 10^6 (parameter set, n) pairs in one vectorised call.

Run:  python benchmarks/bench_modes.py [--sets 10000] [--orders 100] [--subset 20000]

The sets are random passenger-car-sized bands (radius, thickness, foundation, inflation).  The
baseline evaluates the same frequencies pair by pair with the math module from the formulas
(``report``: ``alpha^2 P_n``; ``inextensible``: ``alpha^2 (n^2 P_n + K_t)/(n^2+1)``, with
``P_n = (n^2-1)^2 + S (n^2-1) + K``) on a subset; the script prints the time per pair of each,
their ratio and the largest relative disagreement, and the time of the standing-wave speeds of
all the sets.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

from tireshell.dynamics.modes import natural_frequencies
from tireshell.dynamics.speed import critical_speed

E, RHO = 2.0e8, 1100.0


def random_sets(count: int, seed: int = 1) -> dict[str, np.ndarray]:
    """Bands: a 0.25-0.4 m, h 6-12 mm, k 300-800 kPa, k_t = 0.2 k, p_i 150-250 kPa."""
    rng = np.random.default_rng(seed)
    k = rng.uniform(3e5, 8e5, count)
    return {
        "radius": rng.uniform(0.25, 0.4, count),
        "thickness": rng.uniform(0.006, 0.012, count),
        "foundation_modulus": k,
        "tangential_modulus": 0.2 * k,
        "pressure": rng.uniform(1.5e5, 2.5e5, count),
    }


def scalar_frequency(n: int, a: float, h: float, k: float, kt: float, p: float, model: str):
    """Baseline: one frequency [Hz] from the formulas, plain floats."""
    a2 = h * h / (12 * a * a)
    K, Kt, S = (12 * x / E * (a / h) ** 3 for x in (k, kt, p))
    u = n * n - 1.0
    lam = u * u + S * u + K
    if model == "inextensible":
        lam = (n * n * lam + Kt) / (n * n + 1.0)
    return math.sqrt(a2 * lam) / (2 * math.pi * a * math.sqrt(RHO / E))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sets", type=int, default=10_000)
    parser.add_argument("--orders", type=int, default=100)
    parser.add_argument("--subset", type=int, default=20_000)
    args = parser.parse_args()
    sets = random_sets(args.sets)
    n = np.arange(args.orders)
    pairs = args.sets * args.orders
    natural_frequencies(n, radius=0.3, thickness=0.01, modulus=E, density=RHO, K=300.0)  # warm-up
    for model in ("report", "inextensible"):
        band = {name: v[:, None] for name, v in sets.items()}
        if model == "report":
            band["tangential_modulus"] = np.zeros_like(band["radius"])
        start = time.perf_counter()
        f = natural_frequencies(n, modulus=E, density=RHO, model=model, **band)
        vectorised = time.perf_counter() - start
        flat = [(i % args.orders, i // args.orders) for i in range(min(args.subset, pairs))]
        start = time.perf_counter()
        base = [
            scalar_frequency(j, *(float(band[x][s, 0]) for x in band_keys()), model)
            for j, s in flat
        ]
        looped = (time.perf_counter() - start) / len(flat)
        mine = np.array([f[s, j] for j, s in flat])
        worst = float(np.max(np.abs(mine / np.array(base) - 1.0)))
        print(
            f"{model:>12}: {pairs:,} pairs in {vectorised:.3f} s "
            f"({vectorised / pairs * 1e9:.1f} ns/pair); scalar loop {looped * 1e9:.0f} ns/pair, "
            f"ratio {looped / (vectorised / pairs):.0f}x; largest relative difference {worst:.1e}"
        )
        start = time.perf_counter()
        critical_speed(modulus=E, density=RHO, model=model, **{x: band[x][:, 0] for x in band})
        print(f"{'':>12}  standing-wave speeds of {args.sets:,} sets in "
              f"{time.perf_counter() - start:.3f} s")  # fmt: skip


def band_keys() -> tuple[str, ...]:
    return ("radius", "thickness", "foundation_modulus", "tangential_modulus", "pressure")


if __name__ == "__main__":
    main()
