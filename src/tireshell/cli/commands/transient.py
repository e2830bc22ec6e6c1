"""``tireshell transient``: the band rolling over a surface in time (Eq. 9 with contact)."""

from __future__ import annotations

import argparse
import time
from typing import Any

import numpy as np

from ...band.groups import pressure_scale
from ...band.parameters import load_scale
from ...common.errors import ParameterError
from ...dynamics.axle import GRAVITY, QuarterCar
from ...dynamics.modes import band_groups
from ...dynamics.speed import critical_speed
from ...dynamics.transient import (
    Scheme,
    TransientBand,
    TransientRun,
    axle_frame_frequencies,
    dominant_frequency,
    run_transient,
)
from ...io.axle_motion import read_axle_motion
from ...io.files import check_target
from ...io.tables import write_table
from ..contact_options import (
    TREAD,
    add_tread_options,
    check_plot_targets,
    solver_errors,
    tread_compliance_from,
)
from ..dynamics_options import BAND_GROUPS, add_dynamic_band_options, check_speed, dynamic_band
from ..options import (
    Parser,
    add_surface_options,
    count,
    group_errors,
    length,
    number,
    quantity,
    speed,
)
from ..output import Output, Row
from ..progress import progress_bar

__all__ = ["AXLES", "HELP", "configure", "run"]

#: The axle conditions of ``--axle``.
AXLES = ("fixed", "prescribed", "quarter-car")

HELP = "The band rolling over a cleat, a profile or a flat road in time: axle forces, spectrum"


def configure(p: Parser) -> None:
    """Add the options of ``tireshell transient``.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    add_dynamic_band_options(p)
    p.add_argument(
        "--model",
        choices=("report", "inextensible"),
        default="report",
        help="report: radial inertia, Eq. (9); inextensible: with the tangential inertia",
    )
    p.add_argument(
        "--deflection", required=True, type=length("--deflection"), help="axle deflection H"
    )
    p.add_argument("--speed", required=True, type=speed("--speed"), help="rolling speed V")
    add_surface_options(p)
    p.add_argument(
        "--duration", required=True, type=number("--duration"), help="simulated time T [s]"
    )
    p.add_argument("--dt", type=number("--dt"), default=1e-4, help="time step [s] (1e-4)")
    p.add_argument("--nodes", type=count("--nodes"), default=4096, help="grid (4096)")
    p.add_argument(
        "--rho-inf",
        type=number("--rho-inf"),
        default=0.8,
        help="generalised-alpha spectral radius in [0, 1] (0.8; 1 = trapezoidal rule)",
    )
    _add_axle_options(p)
    add_tread_options(p)
    p.add_argument("--out", help="write the time histories (.csv)")
    p.add_argument("--plot", help="write the axle forces and their spectrum (.png, .svg, .pdf)")


def _add_axle_options(p: Parser) -> None:
    p.add_argument(
        "--axle",
        choices=AXLES,
        default="fixed",
        help="fixed: held at --deflection (the cleat test, default); prescribed: moved by "
        "--axle-motion; quarter-car: carried by a quarter car from rest at --deflection",
    )
    p.add_argument(
        "--axle-motion",
        help="prescribed axle: CSV of 'time [s]' and 'height [mm]' (up, from the start), "
        "linear between rows, held after the last",
    )
    p.add_argument(
        "--unsprung-mass", type=quantity("mass", "--unsprung-mass"), help="quarter car: m_u"
    )
    p.add_argument(
        "--sprung-mass",
        type=quantity("mass", "--sprung-mass"),
        help="quarter car: m_s (default: the tire's load at --deflection over g, less m_u, "
        "so that the car starts at rest)",
    )
    p.add_argument(
        "--suspension-stiffness",
        type=quantity("stiffness", "--suspension-stiffness"),
        default=0.0,
        help="quarter car: spring k_s (0)",
    )
    p.add_argument(
        "--suspension-damping",
        type=quantity("line_damping", "--suspension-damping"),
        default=0.0,
        help="quarter car: damper c_s (0)",
    )


def run(args: argparse.Namespace) -> Output:
    """Run the band over the surface and report the axle forces.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options (SI units).

    Returns
    -------
    Output
        ``static_load_N``, ``peak_vertical_load_N``, ``min_vertical_load_N``,
        ``peak_horizontal_load_N``, ``final_vertical_load_N``, ``final_horizontal_load_N``,
        ``dominant_frequency_Hz`` (the hub's forces: the road's less the band's momentum
        rate), the road's ``contact_*`` loads, ``steps``, ``nodes``, ``simulated_seconds``,
        ``solve_seconds``, ``realtime_factor``, the ``axle`` and the band's
        ``mode_frequencies_Hz`` and ``axle_frame_frequencies_Hz``.

    Raises
    ------
    ParameterError
        For a value out of range (``--dt``, ``--duration``, a speed at a standing wave).
    """
    from ..options import surface_from

    check_plot_targets(("--plot", args.plot))
    if args.out is not None:
        if not str(args.out).lower().endswith(".csv"):
            raise ParameterError("--out", args.out, "a file name ending in .csv")
        check_target(args.out, "--out")
    scheme = Scheme(args.rho_inf)  # checked before any work; dt and duration by the run
    band = dynamic_band(args)
    with group_errors(args, BAND_GROUPS):
        _, K, S, _ = band_groups(**{k: v for k, v in band.items() if k != "density"})
        wave = critical_speed(**band, model=args.model)
    check_speed(args.speed, wave)
    surface, info = surface_from(args)
    surface.validate(args.radius, args.deflection)
    _check_reach(surface, args)
    args.tread_compliance = tread_compliance_from(args)
    dynamic = TransientBand.of_band(
        args.radius, args.thickness, args.modulus, args.density, float(K), S=float(S),
        damping=args.damping, speed=args.speed, tread_compliance=args.tread_compliance,
        model=args.model, tangential_modulus=band["tangential_modulus"],
    )  # fmt: skip
    scale = load_scale(args.radius, args.width, thickness=args.thickness, modulus=args.modulus)
    height, car, axle_info = _axle(args, dynamic, surface, float(scale))
    began = time.perf_counter()
    with (
        group_errors(args, BAND_GROUPS),
        group_errors(args, TREAD),
        solver_errors(),
        progress_bar("transient") as update,
    ):
        history = run_transient(
            dynamic, surface, height, args.duration, args.dt, args.nodes,
            snapshots=200, scheme=scheme, progress=update, axle=car, load_scale=float(scale),
        )  # fmt: skip
    seconds = time.perf_counter() - began
    payload = _payload(args, history, float(scale), seconds, info, surface)
    payload["axle"] = axle_info
    payload["model"] = args.model
    payload["mode_frequencies_Hz"] = mode_frequencies(band, args.model)
    orders = np.arange(0 if args.model == "report" else 1, 6)
    forward, backward = axle_frame_frequencies(dynamic, orders)
    payload["axle_frame_frequencies_Hz"] = {
        "orders": orders.tolist(),
        "forward": forward.tolist(),
        "backward": backward.tolist(),
    }
    if args.out is not None:
        payload["out"] = str(write_table(args.out, _columns(history, scale), name="--out"))
    if args.plot is not None:
        from ...plots.base import save_figure
        from ...plots.transient import transient_figure

        fig = transient_figure(
            history, float(scale), mode_frequencies(band, args.model),
            [float(f[1 - orders[0]]) for f in (forward, backward)],
            pressure_scale=float(
                pressure_scale(args.radius, thickness=args.thickness, modulus=args.modulus)
            ),
        )  # fmt: skip
        payload["plot"] = str(save_figure(fig, args.plot, "--plot"))
    return Output(payload, _title(args, info), _rows())


def _axle(
    args: argparse.Namespace, band: TransientBand, surface: Any, scale: float
) -> tuple[Any, QuarterCar | None, dict[str, Any]]:
    """The deflection (a number or a function of time), the quarter car, and their record."""
    given = {
        "--axle-motion": args.axle_motion, "--unsprung-mass": args.unsprung_mass,
        "--sprung-mass": args.sprung_mass,
    }  # fmt: skip
    needs = {"prescribed": ("--axle-motion",), "quarter-car": ("--unsprung-mass",)}
    for option in needs.get(args.axle, ()):
        if given[option] is None:
            raise ParameterError(option, None, f"given with --axle {args.axle}")
    for option, value in given.items():
        allowed = option in needs.get(args.axle, ()) or (
            option == "--sprung-mass" and args.axle == "quarter-car"
        )
        if value is not None and not allowed:
            raise ParameterError(option, value, f"not given with --axle {args.axle}")
    if args.axle == "prescribed":
        motion = read_axle_motion(args.axle_motion)
        return motion.deflection(args.deflection), None, {"type": "prescribed", **motion.info()}
    if args.axle == "fixed":
        return args.deflection, None, {"type": "fixed"}
    load = _start_load(band, surface, args.deflection, args.nodes) * scale
    sprung = args.sprung_mass
    if sprung is None:
        sprung = load / GRAVITY - args.unsprung_mass
        if sprung < 0.0:
            raise ParameterError(
                "--unsprung-mass", args.unsprung_mass,
                f"below the tire's load at --deflection over g, {load / GRAVITY:.4g} kg "
                "(or give --sprung-mass: the car is then released)",
            )  # fmt: skip
    car = QuarterCar(  # its errors name sprung_mass etc.: the options' destinations
        sprung, args.unsprung_mass, args.suspension_stiffness, args.suspension_damping
    )
    return args.deflection, car, {
        "type": "quarter-car", "sprung_mass_kg": sprung, "unsprung_mass_kg": args.unsprung_mass,
        "suspension_stiffness_N_per_m": args.suspension_stiffness,
        "suspension_damping_Ns_per_m": args.suspension_damping, "start_load_N": load,
        "weight_N": car.weight,
    }  # fmt: skip


def _start_load(band: TransientBand, surface: Any, deflection: float, nodes: int) -> float:
    """The tire's axle load at the start (steady rolling at ``t = 0``) [-]."""
    from ...dynamics.transient import start_axle_load

    with solver_errors():
        return start_axle_load(band, surface, deflection, nodes)


def _check_reach(surface: Any, args: argparse.Namespace) -> None:
    """A profile must cover the road the tire runs over: from its start to ``V T`` on."""
    from ...contact.surfaces import Profile
    from ...dynamics.transient import moved_surface

    if not isinstance(surface, Profile):
        return  # a cleat may be left behind; a flat road or a drum has no end
    travelled = args.speed * args.duration
    try:
        moved_surface(surface, travelled).validate(args.radius, args.deflection)
    except ParameterError as exc:
        raise ParameterError(
            "--profile",
            exc.value,
            f"{exc.valid} after the {travelled:g} m travelled in --duration {args.duration:g} s",
        ) from None


def mode_frequencies(band: dict[str, Any], model: str = "report") -> list[float]:
    """The band's natural frequencies of orders 0..5 [Hz] (``modes``), axle fixed.

    Parameters
    ----------
    band : dict
        The dimensional band (:func:`~tireshell.cli.dynamics_options.dynamic_band`).
    model : str, optional
        ``"report"`` or ``"inextensible"``.

    Returns
    -------
    list of float
        Frequencies [Hz].
    """
    from ...dynamics.modes import natural_frequencies

    inputs = dict(band) if model == "inextensible" else {
        k: v for k, v in band.items() if k != "tangential_modulus"
    }  # fmt: skip
    orders = np.arange(0, 6)
    return [float(f) for f in np.atleast_1d(natural_frequencies(orders, model=model, **inputs))]


def _payload(
    args: argparse.Namespace,
    run: TransientRun,
    scale: float,
    seconds: float,
    info: Any,
    surface: Any,
) -> dict[str, Any]:
    """The issue's keys on the axle (hub) forces; the road's contact force as ``contact_*``."""
    axle_z, axle_x = run.axle_vertical * scale, run.axle_horizontal * scale
    road_z, road_x = run.vertical * scale, run.horizontal * scale
    simulated = float(run.time[-1])
    after = _after(surface, args.speed, run)
    return {
        "static_load_N": float(axle_z[0]),
        "peak_vertical_load_N": float(axle_z.max()),
        "min_vertical_load_N": float(axle_z.min()),
        "peak_horizontal_load_N": float(axle_x[np.argmax(np.abs(axle_x))]),
        "final_vertical_load_N": float(axle_z[-1]),
        "final_horizontal_load_N": float(axle_x[-1]),
        "dominant_frequency_Hz": dominant_frequency(run.time, axle_z, after),
        "peak_contact_vertical_load_N": float(road_z.max()),
        "min_contact_vertical_load_N": float(road_z.min()),
        "peak_contact_horizontal_load_N": float(road_x[np.argmax(np.abs(road_x))]),
        "contact_dominant_frequency_Hz": dominant_frequency(run.time, road_z, after),
        "min_deflection_m": float(run.deflection.min()),
        "max_deflection_m": float(run.deflection.max()),
        "general_solves": run.general_solves,
        "steps": run.steps,
        "nodes": int(run.theta.size),
        "dt_s": args.dt,
        "simulated_seconds": simulated,
        "solve_seconds": seconds,
        "realtime_factor": simulated / seconds if seconds > 0 else float("inf"),
        "surface": info,
    }


def _after(surface: Any, speed: float, run: TransientRun) -> float:
    """When the axle has passed the obstacle (its far edge), else the start."""
    far = surface.obstacle_end()
    if far is None or speed <= 0.0:
        return 0.0
    return min(max(far / speed, 0.0), float(run.time[-1]))


def _columns(run: TransientRun, scale: float) -> dict[str, tuple[str, Any]]:
    return {
        "time": ("s", run.time),
        "vertical_load": ("N", run.vertical * scale),
        "horizontal_load": ("N", run.horizontal * scale),
        "axle_vertical_load": ("N", run.axle_vertical * scale),
        "axle_horizontal_load": ("N", run.axle_horizontal * scale),
        "deflection": ("m", run.deflection),
        "contact_nodes": ("", run.contact_nodes),
        # the energies are per a^2 b and the pressure scale: load scale times a [J]
        "energy": ("J", run.energy * scale * run.radius),
        "contact_work": ("J", run.contact_work * scale * run.radius),
        "dissipated": ("J", run.dissipated * scale * run.radius),
    }


def _title(args: argparse.Namespace, info: dict[str, Any]) -> str:
    return (
        f"Transient run on a {info['type']} surface at {args.speed:.4g} m/s for {args.duration:g} s"
    )


def _rows() -> list[Row | str]:
    return [
        Row("static axle load", "static_load_N"),
        Row("peak vertical axle load", "peak_vertical_load_N"),
        Row("least vertical axle load", "min_vertical_load_N"),
        Row("peak horizontal axle load", "peak_horizontal_load_N"),
        Row("final vertical axle load", "final_vertical_load_N"),
        Row("final horizontal axle load", "final_horizontal_load_N"),
        Row("axle dominant frequency", "dominant_frequency_Hz"),
        Row("peak contact vertical load", "peak_contact_vertical_load_N"),
        Row("contact dominant frequency", "contact_dominant_frequency_Hz"),
        Row("time steps", "steps"),
        Row("real-time factor", "realtime_factor"),
    ]
