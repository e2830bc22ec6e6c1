"""Benchmark: the transient cleat run, generalised-alpha steps against scipy's Radau with a penalty.

Run:  python benchmarks/bench_transient.py [--duration 1] [--nodes 4096 16384]
          [--reference-nodes 2048] [--reference-duration 0.02] [--control-duration 0.03]
          [--penalty 100] [--rtol 1e-3]

The run is the cleat run of ``tests/test_transient_cli.py`` (issue 10): the band of radius
14.43 in, thickness 0.3 in, width 7 in, ``E = 3e4 psi``, ``rho = 1100 kg/m^3``, ``K = 336``,
foundation damping 200 Pa s, rolling at 40 km/h with the axle held 1 in down, over a
10 mm x 20 mm rectangular cleat 200 mm ahead; ``dt = 0.2 ms``, ``rho_inf = 0.8``.

1. tireshell: :func:`~tireshell.dynamics.transient.run_transient` for ``--duration`` at each
   of ``--nodes``: steps, wall time, time per step, the real-time factor (simulated time over
   solve time), the steps whose contact went to the general solver, and the growth of the cost
   per step with ``N`` (log of the ratio of per-step costs over log of the ratio of ``N``).

2. The baseline: a general-purpose stiff integrator, ``scipy.integrate.solve_ivp`` ('Radau',
   implicit Runge-Kutta of order 5 with error control, the sparse Jacobian given), on the
   method-of-lines form of the same equation on the same difference operator,

       zeta_t = v,
       mu v_t = q + f0 - L_V[zeta] - gamma v + 2 mu Omega delta v + mu H'' cos(theta)/a,
       q = k_p max(g(t) - zeta, 0)          (a penalty for the unilateral contact),

   ``L_V`` the steady rolling operator's difference form (its ``fd_symbol`` applied by FFT, as
   in ``transient.py``; its 5-point stencil in the Jacobian), ``delta`` the central difference,
   ``f0 = -M`` the uniform centrifugal pressure, ``g`` the surface's gap seen from the axle at
   ``t`` (by the library's ``Surface.gap_values``) and the last term the band's inertia in the
   frame of an axle moving down at ``H''`` (zero for the cleat run, whose axle is held).
   ``k_p`` is ``--penalty`` times the step operator's stiffness ``K + m_f mu + v_f gamma``
   (``step_operator(band, dt).K``, 1.94e6 here; default 100 times, 1.94e8).  It starts from the
   same steady rolling state as the run (``run.zeta[0]``, at rest in the axle frame), relaxed to
   the penalty's own equilibrium (semi-smooth Newton from the run's contact set): the band sinks
   ``q/k_p``, 3.4e-6 of the radius at the patch ends.  The generalised-alpha run is repeated on
   the baseline's grid and duration and both are timed.  BDF is no good here: its orders 3 to 5
   are not A-stable, and the band's nearly undamped node-scale modes (up to 3e6 rad/s at 2048
   nodes) hold it at steps of 0.2 us whatever the tolerance (10,500 steps for the first 2 ms,
against Radau's 2,200; 2 to 3 times Radau's time).

3. The agreement of the axle forces ``F_z`` and ``F_x`` (N by the load scale), relative to the
   static load: max and RMS differences over the run, the peak and the mean vertical load.  The
   penalty's forces are compared both as averages over each time step (the integrator carries
   their time integrals as two more states: a step's contact force is an impulse over ``dt``)
   and at the sampled instants.

4. A control on the same grid: the level road, the axle pressed 2 mm further and back in 20 ms
   (``sin^4``, the acceleration continuous).  The contact stays a smooth patch, so the two must
   agree up to the penalty's sinking ``q/k_p`` and the steps' error ``O(dt^2)``.

What to expect of the agreement.  The penalty lets the band sink ``q/k_p`` into the surface:
negligible for the static load (a few 1e-6 of it) and in the control.  Not over the rectangular
cleat.  At ``t = 0`` the band, grown 21 mm by the centrifugal pressure (the report's band has no
membrane to hold it), already touches the cleat's corner, and from then on the cleat strikes
it: ahead of the axle a node's ray sees the cleat's near wall, whose gap rises by the cleat's
height (0.027 in ``zeta``) within 0.1-0.2 ms (along the ray the wall comes in at
``V/tan(theta)``, 63 m/s at 10 degrees); behind the axle the ray sees the top's edge appear, a
jump of the gap.  These are impacts.  The exact contact of a step projects the struck node onto
the cleat, an impulse over ``dt`` that depends on ``dt`` (a perfectly plastic impact); the
penalty spring returns the node's energy (an elastic one) with an impulse that depends on
``k_p``.  Neither has a limit on the grid, and with the axle held the band then leaves the road
and strikes it again: the run's peak moves with ``dt``, with ``N`` and with rounding (the
script prints the generalised-alpha run at ``dt``, ``dt/2`` and ``dt/4`` on twice the grid).
A critically damped penalty (``q = k_p d + 2 sqrt(k_p mu) d_t``, a plastic impact) was tried
and does not bring the histories closer (over the first 4 ms its peak is 1105 N against the
run's 1554 N, at 3 times the cost).  So over the cleat the histories agree in the static load
and in the mean force (the momentum the surface gives the band), not spike by spike.

BLAS is held to one thread (threadpoolctl, when installed): on the 2-core machine, shared with
other jobs, multithreaded OpenBLAS made Radau's many small products 5 times slower, and the
thread count changes the rounding, which can change the cleat run's peak (see above).
"""

from __future__ import annotations

import argparse
import contextlib
import time
from itertools import pairwise

import numpy as np
import scipy.sparse as sp
from scipy.integrate import solve_ivp
from scipy.sparse.linalg import splu

from tireshell.band.groups import load_scale
from tireshell.contact.grid import grid
from tireshell.contact.surfaces import Cleat, FlatRoad
from tireshell.dynamics.transient import (
    Scheme,
    TransientBand,
    TransientRun,
    moved_surface,
    run_transient,
    step_operator,
)
from tireshell.io.units import to_si

try:
    from threadpoolctl import threadpool_limits
except ImportError:  # pragma: no cover - then BLAS keeps its threads
    threadpool_limits = None

# the band of tests/test_transient_cli.py, converted as the command line converts it
RADIUS = to_si("14.43in", "length", "--radius")
THICKNESS = to_si("0.3in", "length", "--thickness")
WIDTH = to_si("7in", "length", "--width")
MODULUS = to_si("3e4psi", "pressure", "--modulus")
DENSITY = to_si("1100kg/m^3", "density", "--density")
DEFLECTION = to_si("1in", "length", "--deflection")
SPEED = to_si("40km/h", "speed", "--speed")
K, DAMPING = 336.0, 200.0
CLEAT = Cleat(height=0.010, width=0.020, position=0.200)
DT = 2e-4
PRESS, PRESS_TIME = 2e-3, 0.020  # the control: the axle pressed 2 mm further and back in 20 ms

BAND = TransientBand.of_band(RADIUS, THICKNESS, MODULUS, DENSITY, K, damping=DAMPING, speed=SPEED)
SCALE = float(load_scale(RADIUS, WIDTH, thickness=THICKNESS, modulus=MODULUS))  # N per unit


def timed_run(
    duration: float, nodes: int, dt: float = DT, *, control: bool = False
) -> tuple[float, TransientRun]:
    surface, height = (FlatRoad(), pressed) if control else (CLEAT, DEFLECTION)
    began = time.perf_counter()
    run = run_transient(BAND, surface, height, duration, dt, nodes, snapshots=1)
    return time.perf_counter() - began, run


# ---------------------------------------------------------------------------- the baseline


def circulant(nodes: int, weights, offsets) -> sp.csr_matrix:
    """The periodic stencil ``(A v)_i = sum_k w_k v_{i + o_k}`` as a sparse matrix."""
    rows = np.arange(nodes)
    data = np.concatenate([np.full(nodes, float(w)) for w in weights])
    cols = np.concatenate([(rows + o) % nodes for o in offsets])
    return sp.csr_matrix((data, (np.tile(rows, len(offsets)), cols)), shape=(nodes, nodes))


class CleatGap:
    """``g(t)``, the cleat's gap seen from the axle, on the grid.

    The level road's gap does not move; only the nodes whose rays can meet the cleat are
    recomputed (by the library's own ray intersection, ``Surface.gap_values``), which the
    constructor checks against the full evaluation.
    """

    @staticmethod
    def acceleration(t: float) -> float:
        """The axle's downward acceleration ``H''`` [m/s^2]: held."""
        return 0.0

    def __init__(self, theta: np.ndarray) -> None:
        self.theta = theta
        # the level road as the cleat's own evaluation gives it (the same rounding)
        self.flat = moved_surface(CLEAT, 1e3).gap_values(RADIUS, DEFLECTION, theta)
        self.base = RADIUS - DEFLECTION  # the road's depth below the axle
        for t in np.linspace(0.0, 0.05, 23):
            full = moved_surface(CLEAT, SPEED * t).gap_values(RADIUS, DEFLECTION, theta)
            if not np.array_equal(self(t), full):
                raise AssertionError(f"the windowed gap differs from the full one at t = {t}")

    def __call__(self, t: float) -> np.ndarray:
        cleat = moved_surface(CLEAT, SPEED * t)
        half = 0.5 * CLEAT.width
        x = cleat.position + np.array([-half, -half, half, half])
        depth = self.base - np.array([0.0, CLEAT.height, 0.0, CLEAT.height])
        corners = np.arctan2(x, depth)  # the rays through the cleat's corners
        lo, hi = corners.min() - 2e-3, corners.max() + 2e-3
        window = np.flatnonzero((self.theta >= lo) & (self.theta <= hi))
        g = self.flat.copy()
        if window.size:
            g[window] = cleat.gap_values(RADIUS, DEFLECTION, self.theta[window])
        return g


def pressed(t: float) -> float:
    """The control case's axle deflection: 1 in, pressed ``PRESS`` further and back in
    ``PRESS_TIME`` (``sin^4``: the axle's acceleration is continuous)."""
    return DEFLECTION + PRESS * np.sin(np.pi * min(t / PRESS_TIME, 1.0)) ** 4


def pressed_acceleration(t: float) -> float:
    """``H''(t)`` of :func:`pressed` [m/s^2]."""
    if t >= PRESS_TIME:
        return 0.0
    w = np.pi / PRESS_TIME
    s, c = np.sin(w * t), np.cos(w * t)
    return 4.0 * PRESS * w**2 * (3.0 * s**2 * c**2 - s**4)


class PressedGap:
    """``g(t)`` of the level road under the pressed axle (:func:`pressed`)."""

    acceleration = staticmethod(pressed_acceleration)

    def __init__(self, theta: np.ndarray) -> None:
        self.theta = theta

    def __call__(self, t: float) -> np.ndarray:
        return FlatRoad().gap_values(RADIUS, pressed(t), self.theta)


class PenaltyBand:
    """The method-of-lines system in ``(zeta, v, I_z, I_x)``: ``I`` the time integrals of the
    penalty's vertical and horizontal resultants (for the step averages)."""

    def __init__(self, nodes: int, stiffness: float, gap_of: type) -> None:
        self.n = n = nodes
        self.h = h = 2.0 * np.pi / nodes
        self.theta = grid(nodes)
        self.gap = gap_of(self.theta)
        self.kp = stiffness
        steady = BAND.steady_operator()
        self.symbol = np.asarray(steady.fd_symbol(nodes), dtype=complex)
        m = np.fft.rfftfreq(nodes, d=1.0 / nodes)
        delta = 1j * np.sin(m * h) / h  # the central difference
        self.mu, self.f0 = BAND.mu, -BAND.M
        self.damper = BAND.gamma - 2.0 * BAND.mu * BAND.spin * delta  # on v
        self.cz, self.cx = h * np.cos(self.theta), -h * np.sin(self.theta)  # resultants
        self.stencil = circulant(n, steady.stencil(h), range(-2, 3))
        central = circulant(n, [-0.5 / h, 0.5 / h], [-1, 1])
        self.eye = sp.identity(n, format="csr")
        self.lower_v = -(BAND.gamma * self.eye - 2.0 * BAND.mu * BAND.spin * central) / BAND.mu
        self.frame = np.cos(self.theta) / RADIUS  # per m/s^2 of H'', divided by mu
        self.rhs_calls = 0
        self.jacobians = 0

    def pressure(self, t: float, zeta: np.ndarray) -> np.ndarray:
        return self.kp * np.maximum(self.gap(t) - zeta, 0.0)

    def rhs(self, t: float, y: np.ndarray) -> np.ndarray:
        self.rhs_calls += 1
        n = self.n
        zeta, v = y[:n], y[n : 2 * n]
        q = self.pressure(t, zeta)
        inner = np.fft.irfft(self.symbol * np.fft.rfft(zeta) + self.damper * np.fft.rfft(v), n=n)
        out = np.empty_like(y)
        out[:n] = v
        # in the axle's frame, accelerating down at H'', the band's inertia pulls it in by
        # mu H'' cos(theta)/a (the term transient.py adds for a moving axle)
        frame = self.frame * self.gap.acceleration(t)
        out[n : 2 * n] = (q + self.f0 - inner) / self.mu + frame
        out[2 * n] = self.cz @ q
        out[2 * n + 1] = self.cx @ q
        return out

    def jacobian(self, t: float, y: np.ndarray) -> sp.csc_matrix:
        self.jacobians += 1
        n = self.n
        touching = (self.gap(t) - y[:n] > 0.0) * self.kp
        lower = -(self.stencil + sp.diags(touching)) / self.mu
        forces = sp.csr_matrix(np.vstack([-self.cz * touching, -self.cx * touching]))
        blocks = [[None, self.eye, None], [lower, self.lower_v, None],
                  [forces, None, sp.csr_matrix((2, 2))]]  # fmt: skip
        return sp.bmat(blocks, format="csc", dtype=float)

    def equilibrium(self, zeta: np.ndarray) -> np.ndarray:
        """The penalty's steady state near ``zeta``, ``L_V z = f0 + k_p max(g - z, 0)``, by
        semi-smooth Newton from the contact set of ``zeta``."""
        g = self.gap(0.0)
        touching = g - zeta >= -1e-12
        for _ in range(50):
            matrix = (self.stencil + sp.diags(touching * self.kp)).tocsc()
            z = splu(matrix).solve(self.f0 + self.kp * np.where(touching, g, 0.0))
            if np.array_equal(g - z > 0.0, touching):
                return z
            touching = g - z > 0.0
        raise RuntimeError("the penalty's steady state did not settle")


def reference(
    start: np.ndarray,
    times: np.ndarray,
    penalty: float,
    rtol: float,
    gap_of: type = CleatGap,
) -> dict:
    """The penalty run by ``solve_ivp`` (Radau) from ``start`` at rest, sampled at ``times``."""
    band = PenaltyBand(start.size, penalty * step_operator(BAND, DT, Scheme()).K, gap_of)
    zeta0 = band.equilibrium(start)
    n = band.n
    y0 = np.concatenate([zeta0, np.zeros(n), [0.0, 0.0]])
    # absolute tolerances: rtol times a thousandth of the largest deflection, that over the
    # n = 1 mode's period for the velocities, and the static load times 1 ms for the impulses
    size = 1e-3 * float(np.max(np.abs(start)))
    rate = size * BAND.omega0 * np.sqrt(K)
    load = float(band.cz @ band.pressure(0.0, zeta0))
    atol = np.concatenate([np.full(n, rtol * size), np.full(n, rtol * rate),
                           np.full(2, rtol * load * 1e-3)])  # fmt: skip
    began = time.perf_counter()
    sol = solve_ivp(
        band.rhs, (0.0, float(times[-1])), y0, method="Radau", jac=band.jacobian, t_eval=times,
        rtol=rtol, atol=atol,
    )  # fmt: skip
    seconds = time.perf_counter() - began
    if not sol.success:
        raise RuntimeError(f"solve_ivp: {sol.message}")
    # the resultants averaged over each step, and at the sampled times
    vertical = np.diff(sol.y[2 * n]) / np.diff(sol.t)
    horizontal = np.diff(sol.y[2 * n + 1]) / np.diff(sol.t)
    at = np.array([band.pressure(t, sol.y[:n, k]) for k, t in enumerate(sol.t)])
    return {
        "seconds": seconds, "stiffness": band.kp, "static": load, "sinking": zeta0 - start,
        "vertical": vertical, "horizontal": horizontal,
        "vertical_at": at @ band.cz, "horizontal_at": at @ band.cx,
        "rhs": band.rhs_calls, "lu": sol.nlu, "jacobians": band.jacobians,
    }  # fmt: skip


# ---------------------------------------------------------------------------- the report


def agreement(run: TransientRun, ref: dict) -> None:
    """Max and RMS differences of ``F_z``, ``F_x`` relative to the static load, peaks, means."""
    static = float(run.vertical[0])
    # the run's force at step k against the penalty's average over (t_{k-1}, t_k), and
    # against the penalty's force at t_k
    pairs = (
        (
            "step averages",
            ref["vertical"] - run.vertical[1:],
            ref["horizontal"] - run.horizontal[1:],
        ),
        ("instants", ref["vertical_at"] - run.vertical, ref["horizontal_at"] - run.horizontal),
    )
    print(f"  agreement, relative to the static load {static * SCALE:.2f} N:")
    for name, dz, dx in pairs:
        print(
            f"    {name + ':':15} F_z max {np.max(np.abs(dz)) / static:.3g}, RMS"
            f" {np.sqrt(np.mean(dz**2)) / static:.3g};  F_x max {np.max(np.abs(dx)) / static:.3g},"
            f" RMS {np.sqrt(np.mean(dx**2)) / static:.3g}"
        )
    print(
        f"    peak F_z: generalised-alpha {run.vertical.max() * SCALE:.1f} N, penalty"
        f" {ref['vertical'].max() * SCALE:.1f} N (step averages;"
        f" {ref['vertical_at'].max() * SCALE:.1f} N at the instants)"
    )
    print(
        f"    mean F_z: generalised-alpha {run.vertical[1:].mean() * SCALE:.2f} N, penalty"
        f" {ref['vertical'].mean() * SCALE:.2f} N"
    )


def compare(title: str, nodes: int, duration: float, args: argparse.Namespace) -> None:
    """The generalised-alpha run and the penalty baseline on one grid, timed and compared."""
    control = title.startswith("control")
    print(f"\n{title}: {nodes} nodes, {1e3 * duration:g} ms")
    seconds, run = timed_run(duration, nodes, control=control)
    gap_of = PressedGap if control else CleatGap
    ref = reference(run.zeta[0], run.time, args.penalty, args.rtol, gap_of)
    simulated = float(run.time[-1])
    print(
        f"  penalty k_p = {args.penalty:g} x {ref['stiffness'] / args.penalty:.4g} ="
        f" {ref['stiffness']:.3g}: the band sinks up to {np.max(np.abs(ref['sinking'])):.2g} a"
        f" at rest; static load {ref['static'] * SCALE:.3f} N against"
        f" {run.vertical[0] * SCALE:.3f} N"
    )
    print(
        f"  generalised-alpha: {seconds:8.3f} s = {seconds / simulated:9.4g} s per simulated s"
        f" ({run.steps} steps, {run.general_solves} general solves)"
    )
    print(
        f"  solve_ivp Radau:   {ref['seconds']:8.1f} s = {ref['seconds'] / simulated:9.4g} s per"
        f" simulated s ({ref['rhs']} right-hand sides, {ref['lu']} LU, {ref['jacobians']}"
        " Jacobians)"
    )
    print(f"  ratio {ref['seconds'] / seconds:.0f}")
    agreement(run, ref)
    if control:
        return
    # the exact contact's own dependence on the step, on a grid that resolves dt/4
    for dt in (DT, DT / 2.0, DT / 4.0):
        _, fine = timed_run(duration, 2 * nodes, dt)
        print(
            f"  generalised-alpha at dt = {dt:g} s on {2 * nodes} nodes: peak F_z"
            f" {fine.vertical.max() * SCALE:.1f} N, mean {fine.vertical[1:].mean() * SCALE:.2f} N"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=1.0, help="simulated time [s] (1)")
    parser.add_argument(
        "--nodes", type=int, nargs="+", default=[4096, 16384], help="grids (4096 16384)"
    )
    parser.add_argument(
        "--reference-nodes", type=int, default=2048, help="the baseline's grid (2048)"
    )
    parser.add_argument(
        "--reference-duration",
        type=float,
        default=0.02,
        help="the baseline's cleat run [s] (0.02; 0 skips it)",
    )
    parser.add_argument(
        "--control-duration",
        type=float,
        default=0.03,
        help="the baseline's control run, the axle pressed on a level road [s] (0.03; 0 skips)",
    )
    parser.add_argument(
        "--penalty",
        type=float,
        default=100.0,
        help="penalty stiffness over the step operator's K + m_f mu + v_f gamma (100)",
    )
    parser.add_argument("--rtol", type=float, default=1e-3, help="solve_ivp rtol (1e-3)")
    args = parser.parse_args()
    limits = threadpool_limits(1, "blas") if threadpool_limits else contextlib.nullcontext()
    with limits:
        run_all(args)


def run_all(args: argparse.Namespace) -> None:
    """The benchmark's sections (:func:`main` parses the options)."""
    threads = "1 (threadpoolctl)" if threadpool_limits else "as the library sets them"
    timed_run(0.002, 2048)  # warm-up: imports, FFT plans
    print(
        f"cleat run: K = {K:g}, 40 km/h, H = 1 in, c = {DAMPING:g} Pa s, 10 x 20 mm cleat at"
        f" 200 mm, dt = {DT:g} s, rho_inf = {Scheme().rho_inf:g}; load scale {SCALE:.4f} N;"
        f" BLAS threads {threads}"
    )
    print(
        f"{'nodes':>7} {'steps':>6} {'wall [s]':>9} {'per step [ms]':>14} {'realtime x':>11}"
        f" {'general':>8} {'peak F_z [N]':>13}"
    )
    costs: list[tuple[int, float]] = []
    for nodes in args.nodes:
        seconds, run = timed_run(args.duration, nodes)
        per_step = seconds / run.steps
        costs.append((nodes, per_step))
        print(
            f"{nodes:7d} {run.steps:6d} {seconds:9.2f} {1e3 * per_step:14.3f}"
            f" {float(run.time[-1]) / seconds:11.3g} {run.general_solves:8d}"
            f" {run.vertical.max() * SCALE:13.0f}"
        )
    for (n0, c0), (n1, c1) in pairwise(costs):
        print(
            f"  cost per step {n0} -> {n1}: x{c1 / c0:.2f} for x{n1 / n0:g} nodes,"
            f" exponent {np.log(c1 / c0) / np.log(n1 / n0):.2f}"
        )
    if args.reference_duration > 0.0 or args.control_duration > 0.0:
        print(
            f"\nbaseline: solve_ivp Radau (sparse Jacobian, rtol {args.rtol:g}) on the same"
            " difference equations, penalty contact"
        )
    if args.reference_duration > 0.0:
        compare("cleat", args.reference_nodes, args.reference_duration, args)
    if args.control_duration > 0.0:
        compare(
            f"control (level road, the axle pressed {1e3 * PRESS:g} mm and back in"
            f" {1e3 * PRESS_TIME:g} ms)",
            args.reference_nodes,
            args.control_duration,
            args,
        )


if __name__ == "__main__":
    main()
