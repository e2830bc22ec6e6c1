"""Benchmark: tireshell's contact solvers against general-purpose solvers on the same problems.

Run:  python benchmarks/bench_contact.py [--quick] [--repeats 5] [--deflections 50]
                       [--nodes 4096 16384] [--budget 60] [--osqp-eps 1e-10 1e-6]

Three parts, all in one process:

1. The semi-analytic flat-road solution, ``solve_contact(FlatRoad(), a, H, K)``, timed per
   deflection over a sweep of ``H`` (target: under 1 ms a deflection), and compared with the
   discretised 4096-node solution at a few deflections (load ``F`` and patch half-angle).
2. The discretised solution, ``solve_contact(..., method="discrete", nodes=N)`` (block principal
   pivoting, coarse to fine, :func:`tireshell.contact_discrete.solve_nested`), on a flat road and
   on a cleat, at 4096 nodes (target: under 50 ms) and 16384 nodes.  Its time is
   ``ContactSolution.solve_seconds``; its nodal forces come from ``solve_nested`` on the same
   input (the same deterministic computation; the script checks that the loads agree).
3. The same discrete problem ``min 1/2 f'Cf - g'f, f >= 0`` on the candidate nodes (finite ``g``
   and ``g > -max g``; the others cannot touch, which is checked afterwards) solved by
   (a) OSQP on the dense candidate QP (``P = C_cc`` upper triangle, ``q = -g_c``, ``A = I``,
   ``0 <= f``), polished, at a tight and a loose tolerance ``eps_abs = eps_rel`` (``--osqp-eps``;
   ``time_limit`` is the budget below), and (b) ``scipy.optimize.nnls`` after the Cholesky
   transform ``C_cc = R'R``, ``min |R f - R^-T g|`` (this script's own call, not
   ``solve_lcp_nnls``).  Building ``C_cc`` (and OSQP's sparse upper triangle) is timed apart
   and not counted in the solve time; OSQP's solve time is ``setup`` (which factorises the KKT
   matrix) plus ``solve``, the NNLS solve time is Cholesky plus triangular solve plus ``nnls``.

Times are the best of ``--repeats`` runs (``time.perf_counter``).  A baseline is run again only
while its total time, counting one more run, stays within ``--budget`` seconds; one whose
estimated time (cubic in the candidate count, from the previous grid) exceeds the budget, or
that ran out of time on the previous grid, is skipped with the reason printed.  Without
``osqp`` installed (``pip install osqp``) the OSQP baselines are skipped.

Agreement is reported as ``max |f - f_ref| / max f_ref`` over the nodes (``f_ref`` tireshell's),
the relative difference of ``F = sum f cos(theta)``, and the number of contact nodes
(``f > 1e-9 max f``).  Each solution's complementarity residuals are printed as well:
``min f / max f``, ``min w`` on all nodes and off the candidates, and ``max |f w|``, ``w``
relative to ``max g``, ``f w`` to ``max g max f``.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import scipy
from scipy.linalg import cholesky, solve_triangular
from scipy.optimize import nnls

import tireshell
from tireshell.contact import apply_compliance, grid, solve_contact
from tireshell.contact_discrete import GAP_TOLERANCE, compliance_column, solve_nested
from tireshell.ring import fd_symbol
from tireshell.surfaces import Cleat, FlatRoad, Surface

try:  # optional baseline
    import osqp
except ImportError:  # pragma: no cover - depends on the environment
    osqp = None

RADIUS = 0.3665  # band radius a [m]
K_RATIO = 336.0  # foundation ratio K
DEFLECTION = 0.0254  # H [m] for the discrete cases
CLEAT = Cleat(height=0.005, width=0.02, position=0.03)
CONTACT_TOL = 1e-9  # a node is in contact when f > CONTACT_TOL max f
SEMI_TARGET = 1e-3  # [s] per deflection
DISCRETE_TARGET = 0.05  # [s] at 4096 nodes
OSQP_SETTINGS = {  # eps_abs, eps_rel and time_limit are set per run
    "max_iter": 1_000_000,
    "polishing": True,
    "polish_refine_iter": 10,
    "verbose": False,
}


# ----------------------------------------------------------------------------- helpers


def best_of(fn: Callable[[], object], repeats: int, budget: float) -> tuple[float, object, int]:
    """Best wall time of up to ``repeats`` calls and the result of that call.

    A further call is made only while the total, counting one more call as long as the last,
    stays within ``budget`` seconds.
    """
    best, result, runs, total = math.inf, None, 0, 0.0
    for _ in range(max(repeats, 1)):
        start = time.perf_counter()
        out = fn()
        elapsed = time.perf_counter() - start
        runs, total = runs + 1, total + elapsed
        if elapsed < best:
            best, result = elapsed, out
        if total + elapsed > budget:
            break
    return best, result, runs


def skip_reason(estimate: float, budget: float) -> str:
    if math.isinf(estimate):
        return "skipped: ran out of time on the smaller grid"
    return f"skipped: estimated {estimate:.0f} s > budget {budget:g} s"


def ratio_text(ratio: float) -> str:
    return f"{ratio:.2g}x" if ratio < 10 else f"{ratio:.0f}x"


def fmt_time(seconds: float) -> str:
    if seconds < 1e-3:
        return f"{seconds * 1e6:.0f} us"
    if seconds < 1.0:
        return f"{seconds * 1e3:.2f} ms"
    return f"{seconds:.2f} s"


@dataclass
class Problem:
    """The discrete contact problem on ``nodes`` points."""

    name: str
    surface: Surface
    nodes: int
    theta: np.ndarray = field(init=False)
    g: np.ndarray = field(init=False)
    symbol: np.ndarray = field(init=False)
    column: np.ndarray = field(init=False)
    candidates: np.ndarray = field(init=False)
    reach: float = field(init=False)

    def __post_init__(self) -> None:
        self.theta = grid(self.nodes)
        self.g = self.surface._gap(self.theta, RADIUS, DEFLECTION)
        self.symbol = fd_symbol(self.nodes, K_RATIO)
        self.column = compliance_column(self.nodes, K_RATIO)
        self.reach = float(np.max(self.g))
        self.candidates = np.flatnonzero(np.isfinite(self.g) & (self.g > -self.reach))

    def dense_block(self) -> np.ndarray:
        c = self.candidates
        return self.column[(c[:, None] - c[None, :]) % self.nodes]

    def full(self, f_candidates: np.ndarray) -> np.ndarray:
        f = np.zeros(self.nodes)
        f[self.candidates] = f_candidates
        return f

    def load(self, f: np.ndarray) -> float:
        return float(np.sum(f * np.cos(self.theta)))

    def residuals(self, f: np.ndarray) -> dict[str, float]:
        """Complementarity residuals of nodal forces ``f`` on the whole grid."""
        w = apply_compliance(f, self.symbol) - self.g
        finite = np.isfinite(self.g)
        outside = finite.copy()
        outside[self.candidates] = False
        fmax = max(float(np.max(f)), 1e-300)
        return {
            "min_w": float(np.min(w[finite])) / self.reach,
            "min_w_outside": float(np.min(w[outside])) / self.reach if outside.any() else math.inf,
            "max_fw": float(np.max(np.abs(f[finite] * w[finite]))) / (self.reach * fmax),
            "min_f": float(np.min(f)) / fmax,
        }


@dataclass
class Result:
    name: str
    seconds: float | None = None
    runs: int = 0
    build: float | None = None
    force: np.ndarray | None = None
    note: str = ""
    converged: bool = True


def contact_nodes(f: np.ndarray) -> int:
    return int(np.count_nonzero(f > CONTACT_TOL * max(float(np.max(f)), 1e-300)))


# ----------------------------------------------------------------------------- solvers


def run_tireshell(p: Problem, repeats: int) -> Result:
    times = []
    for _ in range(max(repeats, 1)):
        sol = solve_contact(
            p.surface, RADIUS, DEFLECTION, K_RATIO, method="discrete", nodes=p.nodes
        )
        times.append(sol.solve_seconds)
    force, _, _, iterations = solve_nested(p.surface, RADIUS, DEFLECTION, K_RATIO, p.nodes)
    mismatch = abs(p.load(force) - sol.load_parameter)
    note = f"regime {sol.regime}, {iterations} pivoting steps"
    if mismatch > 1e-12 * abs(sol.load_parameter):
        note += f", WARNING solve_nested load differs by {mismatch:.1e}"
    return Result("tireshell", min(times), len(times), None, force, note)


def run_osqp(p: Problem, eps: float, repeats: int, budget: float, estimate: float | None) -> Result:
    res = Result(f"OSQP eps {eps:.0e}")
    if osqp is None:
        res.note = "skipped: osqp is not installed (pip install osqp)"
        return res
    if estimate is not None and estimate > budget:
        res.note = skip_reason(estimate, budget)
        return res
    import scipy.sparse as sp

    start = time.perf_counter()
    block = p.dense_block()
    P = sp.triu(sp.csc_matrix(block), format="csc")
    A = sp.identity(p.candidates.size, format="csc")
    q = -p.g[p.candidates]
    lower, upper = np.zeros(p.candidates.size), np.full(p.candidates.size, np.inf)
    res.build = time.perf_counter() - start
    settings = dict(OSQP_SETTINGS, eps_abs=eps, eps_rel=eps, time_limit=float(budget))

    def solve() -> tuple[object, dict[str, float]]:
        t0 = time.perf_counter()
        solver = osqp.OSQP()
        solver.setup(P, q, A, lower, upper, **settings)
        t1 = time.perf_counter()
        out = solver.solve(raise_error=False)
        return out, {"setup": t1 - t0, "solve": time.perf_counter() - t1}

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        res.seconds, best, res.runs = best_of(solve, repeats, budget)
    out, phases = best  # type: ignore[misc]
    info = out.info  # type: ignore[attr-defined]
    res.force = p.full(np.asarray(out.x))  # type: ignore[attr-defined]
    res.converged = info.status == "solved"
    polish = {1: "succeeded", 0: "not run", -1: "failed", -2: "linear-system error", 2: "skipped"}
    polish = polish.get(info.status_polish, str(info.status_polish))
    res.note = (
        f"status '{info.status}', {info.iter} iterations, polishing {polish}; "
        f"setup {fmt_time(phases['setup'])} + solve {fmt_time(phases['solve'])}; "
        f"P nnz {P.nnz:,}"
    )
    return res


def run_nnls(p: Problem, repeats: int, budget: float, estimate: float | None) -> Result:
    res = Result("scipy nnls (Cholesky)")
    if estimate is not None and estimate > budget:
        res.note = skip_reason(estimate, budget)
        return res
    start = time.perf_counter()
    block = p.dense_block()
    gc = p.g[p.candidates]
    res.build = time.perf_counter() - start

    def solve() -> tuple[np.ndarray, dict[str, float]]:
        t0 = time.perf_counter()
        r = cholesky(block)
        rhs = solve_triangular(r, gc, trans="T")
        t1 = time.perf_counter()
        x, _ = nnls(r, rhs, maxiter=50 * gc.size)
        return x, {"cholesky": t1 - t0, "nnls": time.perf_counter() - t1}

    res.seconds, best, res.runs = best_of(solve, repeats, budget)
    x, phases = best  # type: ignore[misc]
    res.force = p.full(np.asarray(x))
    res.note = f"Cholesky {fmt_time(phases['cholesky'])} + nnls {fmt_time(phases['nnls'])}"
    return res


# ----------------------------------------------------------------------------- parts


def semianalytic_sweep(count: int, repeats: int) -> None:
    print(
        f"== Semi-analytic flat road: a = {RADIUS} m, K = {K_RATIO:g}, {count} deflections "
        "H = 2..40 mm =="
    )
    deflections = np.linspace(0.002, 0.040, count)
    road = FlatRoad()
    for h in deflections[:: max(count // 5, 1)]:  # warm-up
        solve_contact(road, RADIUS, h, K_RATIO)
    wall = np.full((repeats, count), np.inf)
    inner = np.full((repeats, count), np.inf)
    regimes: dict[str, int] = {}
    for r in range(repeats):
        for i, h in enumerate(deflections):
            start = time.perf_counter()
            sol = solve_contact(road, RADIUS, h, K_RATIO)
            wall[r, i] = time.perf_counter() - start
            inner[r, i] = sol.solve_seconds
            if r == 0:
                regimes[sol.regime] = regimes.get(sol.regime, 0) + 1
    best_wall, best_inner = wall.min(axis=0), inner.min(axis=0)
    print(f"  regimes: {', '.join(f'{k} {v}' for k, v in sorted(regimes.items()))}")
    print(
        f"  call time per deflection, best of {repeats}: mean {fmt_time(best_wall.mean())}, "
        f"max {fmt_time(best_wall.max())}"
    )
    print(
        f"  solve_seconds per deflection, best of {repeats}: "
        f"mean {fmt_time(best_inner.mean())}, max {fmt_time(best_inner.max())}"
    )
    print(f"  all {wall.size} calls: mean {fmt_time(wall.mean())}, max {fmt_time(wall.max())}")
    ok = best_wall.max() < SEMI_TARGET
    print(f"  target < 1 ms a deflection: {'met' if ok else 'NOT met'} (max of best times)")


def semianalytic_vs_discrete(nodes: int) -> None:
    print(f"\n== Semi-analytic against discrete ({nodes} nodes), flat road ==")
    print(
        f"  {'H [mm]':>7} {'regime':>12} {'F exact':>11} {'F discrete':>11} {'rel dF':>9} "
        f"{'beta exact':>11} {'beta disc':>11} {'d beta/h':>9}"
    )
    step = 2.0 * np.pi / nodes
    for h_mm in (2.0, 5.0, 10.0, 20.0, 25.4, 40.0):
        h = h_mm * 1e-3
        exact = solve_contact(FlatRoad(), RADIUS, h, K_RATIO)
        disc = solve_contact(FlatRoad(), RADIUS, h, K_RATIO, method="discrete", nodes=nodes)
        rel = disc.load_parameter / exact.load_parameter - 1.0
        regime = exact.regime if exact.regime == disc.regime else f"{exact.regime}/{disc.regime}"
        try:
            b_exact, b_disc = exact.half_angle, disc.half_angle
            beta = f"{b_exact:11.6f} {b_disc:11.6f} {(b_disc - b_exact) / step:9.3f}"
        except tireshell.ParameterError:
            beta = f"{'-':>11} {'-':>11} {'-':>9}"
        print(
            f"  {h_mm:7.1f} {regime:>12} {exact.load_parameter:11.6f} "
            f"{disc.load_parameter:11.6f} {rel:9.1e} {beta}"
        )
    print(f"  (d beta/h: half-angle difference in grid steps h = 2 pi/{nodes})")


def discrete_case(
    p: Problem, args: argparse.Namespace, estimates: dict[str, float]
) -> dict[str, Result]:
    n = p.candidates.size
    print(
        f"\n== Discrete: {p.name}, N = {p.nodes} nodes, {n} candidate nodes "
        f"(dense C_cc {n} x {n}, {n * n * 8 / 2**20:.0f} MiB) =="
    )
    ts = run_tireshell(p, args.repeats)
    results = {"tireshell": ts}
    for eps in args.osqp_eps:
        key = f"osqp {eps:.0e}"
        results[key] = run_osqp(p, eps, args.repeats, args.budget, estimates.get(key))
    results["nnls"] = run_nnls(p, args.repeats, args.budget, estimates.get("nnls"))
    ref = ts.force
    assert ref is not None and ts.seconds is not None
    fmax, load = float(np.max(ref)), p.load(ref)
    print(
        f"  {'solver':<22} {'time':>10} {'build':>9} {'ratio':>8} {'max|df|/fmax':>12} "
        f"{'rel dF':>9} {'contact':>7} {'min f':>9} {'min w':>9} {'min w out':>9} {'max|fw|':>8}"
    )
    for res in results.values():
        if res.seconds is None or res.force is None:
            print(f"  {res.name:<22} {res.note}")
            continue
        chk = p.residuals(res.force)
        build = fmt_time(res.build) if res.build is not None else "-"
        ratio = f"{'>' if not res.converged else ''}{ratio_text(res.seconds / ts.seconds)}"
        ratio = "1" if res is ts else ratio
        err = float(np.max(np.abs(res.force - ref))) / fmax
        rel = p.load(res.force) / load - 1.0
        print(
            f"  {res.name:<22} {fmt_time(res.seconds):>10} {build:>9} {ratio:>8} "
            f"{err:12.1e} {rel:9.1e} {contact_nodes(res.force):7d} {chk['min_f']:9.1e} "
            f"{chk['min_w']:9.1e} {chk['min_w_outside']:9.1e} {chk['max_fw']:8.1e}"
        )
        outside_ok = chk["min_w_outside"] >= -GAP_TOLERANCE
        print(
            f"  {'':<22} best of {res.runs}; {res.note}; w >= 0 off the candidates: "
            f"{'yes' if outside_ok else 'NO'}"
        )
    if p.nodes == 4096:
        ok = ts.seconds < DISCRETE_TARGET
        print(f"  target < 50 ms at 4096 nodes: {'met' if ok else 'NOT met'}")
    print(f"  F = {load:.9f} (tireshell)")
    return results


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--quick",
        action="store_true",
        help="fast run: 10 deflections, 2 repeats, 4096 nodes, 10 s budget",
    )
    parser.add_argument("--repeats", type=int, default=None, help="repeats (default 5, quick 2)")
    parser.add_argument("--deflections", type=int, default=None, help="default 50, quick 10")
    parser.add_argument(
        "--nodes",
        type=int,
        nargs="+",
        default=None,
        help="grid sizes (default 4096 16384, quick 4096)",
    )
    parser.add_argument(
        "--budget",
        type=float,
        default=None,
        help="seconds for one baseline: its repeats and OSQP's time_limit (default 60, quick 10)",
    )
    parser.add_argument(
        "--osqp-eps",
        type=float,
        nargs="+",
        default=[1e-10, 1e-6],
        help="OSQP eps_abs = eps_rel, one baseline each (default 1e-10 1e-6)",
    )
    args = parser.parse_args()
    args.repeats = args.repeats or (2 if args.quick else 5)
    args.budget = args.budget or (10.0 if args.quick else 60.0)
    count = args.deflections or (10 if args.quick else 50)
    sizes = sorted(args.nodes or ([4096] if args.quick else [4096, 16384]))

    print(
        f"tireshell {tireshell.__version__}, numpy {np.__version__}, scipy {scipy.__version__}, "
        f"osqp {getattr(osqp, '__version__', 'not installed')}"
    )
    print(f"Python {platform.python_version()} on {platform.machine()}, {os.cpu_count()} CPUs")
    print(f"repeats {args.repeats}, budget {args.budget:g} s per baseline solve\n")

    semianalytic_sweep(count, args.repeats)
    semianalytic_vs_discrete(4096)

    cleat = (
        f"cleat {CLEAT.height * 1e3:g} x {CLEAT.width * 1e3:g} mm at "
        f"{CLEAT.position * 1e3:g} mm, H = 25.4 mm"
    )
    summary = []
    for name, surface in (("flat road, H = 25.4 mm", FlatRoad()), (cleat, CLEAT)):
        previous: dict[str, tuple[int, float | None]] = {}
        for nodes in sizes:
            p = Problem(name, surface, nodes)
            estimates = {
                key: (math.inf if t_prev is None else t_prev * (p.candidates.size / n_prev) ** 3)
                for key, (n_prev, t_prev) in previous.items()
            }
            results = discrete_case(p, args, estimates)
            for key, res in results.items():
                if res.seconds is not None:  # a run out of time makes larger ones hopeless
                    previous[key] = (p.candidates.size, res.seconds if res.converged else None)
            summary.append((p, results))

    print("\n== Summary: time (ratio baseline/tireshell, max|df|/fmax) ==")
    for p, results in summary:
        ts = results["tireshell"]
        assert ts.force is not None and ts.seconds is not None
        cells = [f"tireshell {fmt_time(ts.seconds)}"]
        for key, res in results.items():
            if key == "tireshell":
                continue
            if res.seconds is None or res.force is None:
                cells.append(f"{res.name} skipped")
                continue
            err = float(np.max(np.abs(res.force - ts.force))) / float(np.max(ts.force))
            flag = "" if res.converged else " not converged"
            cells.append(
                f"{res.name} {fmt_time(res.seconds)}{flag} "
                f"({ratio_text(res.seconds / ts.seconds)}, {err:.0e})"
            )
        print(f"  {p.name.split(',')[0]}, N = {p.nodes}: " + "; ".join(cells))


if __name__ == "__main__":
    main()
