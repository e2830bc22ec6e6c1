"""``tireshell rolling``: steady rolling contact, rolling resistance and the damper's power."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np

from ...band.groups import damping_group, speed_group
from ...band.parameters import load_scale
from ...common.errors import ParameterError
from ...contact.surfaces import Drum, FlatRoad, Surface
from ...dynamics.modes import band_groups
from ...dynamics.speed import StandingWave, critical_speed
from ...dynamics.steady import SteadyRolling, solve_rolling
from ..contact_options import (
    TREAD,
    add_tread_options,
    check_plot_targets,
    solver_errors,
    tread_compliance_from,
)
from ..dynamics_options import BAND_GROUPS, add_dynamic_band_options, check_speed, dynamic_band
from ..options import Parser, count, group_errors, length, speed
from ..output import Output, Row, Text
from ..progress import progress_bar

__all__ = ["HELP", "configure", "run"]

HELP = "Steady rolling contact on a flat road or a drum: load, rolling resistance, power"

#: Speeds of the ``--speed-plot`` sweep, from rest to :data:`SWEEP_TOP` of the critical speed.
SWEEP_POINTS = 12
SWEEP_TOP = 0.95


def configure(p: Parser) -> None:
    """Add the options of ``tireshell rolling``.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    add_dynamic_band_options(p, tangential=False)
    p.add_argument("--speed", type=speed("--speed"), help="rolling speed V, below V_crit")
    p.add_argument(
        "--deflection",
        required=True,
        type=length("--deflection"),
        help="deflection H of the axle, from the band at rest",
    )
    p.add_argument("--surface", choices=("flat", "drum"), default=None, help="default flat")
    p.add_argument("--drum-radius", type=length("--drum-radius"), help="test drum under the tire")
    p.add_argument(
        "--method",
        choices=("exact", "discrete"),
        default="exact",
        help="exact: the closed form at rest, else discretised (default); discrete: always",
    )
    p.add_argument(
        "--nodes", type=count("--nodes"), help="grid of the discretised solution (default 4096)"
    )
    add_tread_options(p)
    p.add_argument("--plot", help="write the rolling pressure against the static one")
    p.add_argument(
        "--speed-plot", help="write f_r and the centroid shift against speed up to V_crit"
    )


def run(args: argparse.Namespace) -> Output:
    """Solve the steady rolling contact for the options given.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options (SI units).

    Returns
    -------
    Output
        ``load_N``, ``horizontal_load_N`` (negative: a resistance),
        ``rolling_resistance_coefficient``,
        ``zones_rad``, ``zones_road_m``, ``pressure_centroid_m``, ``dissipated_power_W``,
        ``pressure_power_W``, ``horizontal_power_W`` (``-F_x V``), ``critical_speed_m_s``,
        ``critical_order``, the groups ``K``, ``tension_group_S``, ``speed_group_M``,
        ``damping_group_D``, ``centrifugal_growth_m``, the line loads, ``nodes`` and
        ``solve_seconds``.

    Raises
    ------
    ParameterError
        If an input is out of range: ``--speed`` at or above the standing-wave speed names it.
    CommandError
        If the contact solver fails.
    """
    check_plot_targets(("--plot", args.plot), ("--speed-plot", args.speed_plot))
    if args.speed is None:
        raise ParameterError("--speed", None, "given: the rolling speed V >= 0")
    band = dynamic_band(args)
    with group_errors(args, BAND_GROUPS):
        _, K, S, _ = band_groups(**{k: v for k, v in band.items() if k != "density"})
        wave = critical_speed(**band)
    check_speed(args.speed, wave)
    surface = _surface(args)
    args.tread_compliance = tread_compliance_from(args)
    with (
        group_errors(args, BAND_GROUPS),
        group_errors(args, TREAD),
        solver_errors(),
        progress_bar("rolling") as update,
    ):
        rolling = _solve(args, float(K), float(S), surface, args.speed, update)
    scale = load_scale(args.radius, args.width, thickness=args.thickness, modulus=args.modulus)
    payload = _payload(args, rolling, scale, wave)
    plots = []
    if args.plot is not None:
        with solver_errors():
            plots.append(_pressure_plot(args, rolling, float(K), float(S), surface))
    if args.speed_plot is not None:
        with solver_errors():
            plots.append(_speed_plot(args, float(K), float(S), surface, wave))
    payload["plots"] = [str(p) for p in plots]
    return Output(payload, _title(args, surface), _rows(payload))


def _surface(args: argparse.Namespace) -> Surface:
    if args.surface == "drum" or (args.surface is None and args.drum_radius is not None):
        if args.drum_radius is None:
            raise ParameterError("--drum-radius", None, "given with --surface drum")
        return Drum(args.drum_radius)
    if args.drum_radius is not None:
        raise ParameterError("--drum-radius", args.drum_radius, "used only with --surface drum")
    return FlatRoad()


def _surface_info(surface: Surface) -> dict[str, Any]:
    if isinstance(surface, Drum):
        return {"type": "drum", "drum_radius_m": surface.radius}
    return {"type": "flat"}


def _groups(args: argparse.Namespace, speed: float) -> tuple[float, float]:
    """The speed and damping groups ``M``, ``D`` at ``speed``."""
    a, h, e = args.radius, args.thickness, args.modulus
    M = speed_group(a, h, e, args.density, speed)
    D = damping_group(a, h, e, args.damping, speed)
    return float(M), float(D)


def _solve(
    args: argparse.Namespace,
    K: float,
    S: float,
    surface: Surface,
    speed: float,
    progress: Any = None,
) -> SteadyRolling:
    M, D = _groups(args, speed)
    return solve_rolling(
        args.radius, args.deflection, K, surface, S=S, M=M, D=D,
        tread_compliance=args.tread_compliance, method=args.method, nodes=args.nodes,
        progress=progress,
    )  # fmt: skip


def _payload(
    args: argparse.Namespace, rolling: SteadyRolling, scale: float, wave: StandingWave
) -> dict[str, Any]:
    sol = rolling.solution
    op = sol.problem.operator
    payload = sol.to_dict(scale)
    speed = args.speed
    payload.update(
        speed_m_s=speed,
        critical_speed_m_s=float(wave.speed),
        critical_order=int(wave.order),
        speed_group_M=op.M,
        damping_group_D=op.D,
        centrifugal_growth_m=-op.centrifugal_growth() * args.radius,
        rolling_resistance_coefficient=rolling.rolling_resistance,
        pressure_centroid_m=sol.load_centroid,
        dissipated_power_W=rolling.dissipation * scale * speed,
        pressure_power_W=rolling.pressure_power * scale * speed,
        horizontal_power_W=-sol.horizontal_load_parameter * scale * speed,
        surface=_surface_info(sol.problem.surface),
        plot=args.plot,
        speed_plot=args.speed_plot,
    )
    return payload


def _pressure_plot(
    args: argparse.Namespace, rolling: SteadyRolling, K: float, S: float, surface: Surface
) -> Path:
    from ...plots.base import save_figure
    from ...plots.rolling import rolling_pressure_figure

    at_rest = _solve(args, K, S, surface, 0.0).solution
    fig = rolling_pressure_figure(rolling.solution, at_rest, args.speed)
    return save_figure(fig, args.plot, "--plot")


def _speed_plot(
    args: argparse.Namespace, K: float, S: float, surface: Surface, wave: StandingWave
) -> Path:
    from ...plots.base import save_figure
    from ...plots.rolling import rolling_speed_figure

    speeds = np.linspace(0.0, SWEEP_TOP * float(wave.speed), SWEEP_POINTS)
    runs = [_solve(args, K, S, surface, float(v)) for v in speeds]
    resistance = np.array([r.rolling_resistance for r in runs])
    shift = np.array([r.solution.load_centroid for r in runs])
    fig = rolling_speed_figure(speeds, resistance, shift, float(wave.speed))
    return save_figure(fig, args.speed_plot, "--speed-plot")


def _title(args: argparse.Namespace, surface: Surface) -> str:
    where = "a flat road" if isinstance(surface, FlatRoad) else "a drum"
    return f"Steady rolling on {where} at {args.speed:.4g} m/s"


def _rows(payload: dict[str, Any]) -> list[Row | Text | str]:
    rows: list[Row | Text | str] = [
        Row("speed", "speed_m_s"),
        Row("standing-wave speed", "critical_speed_m_s"),
        Row("deflection", "deflection_m"),
        Row("centrifugal growth", "centrifugal_growth_m"),
        Text("regime", str(payload["regime"])),
    ]
    for (t0, t1), (x0, x1) in zip(payload["zones_rad"], payload["zones_road_m"], strict=True):
        rows.append(
            Text(
                "contact zone",
                f"x = {x0 * 1000:.2f} to {x1 * 1000:.2f} mm, theta = {t0:.5f} to {t1:.5f} rad",
            )
        )
    rows += [
        Row("patch length", "patch_length_m"),
        Row("load W", "load_N"),
        Row("horizontal force (forward +)", "horizontal_load_N"),
        Row("rolling resistance f_r", "rolling_resistance_coefficient"),
        Row("pressure centroid", "pressure_centroid_m"),
        Row("dissipated power", "dissipated_power_W"),
        Row("-F_x V", "horizontal_power_W"),
        Row("solved in", "solve_seconds"),
    ]
    return rows
