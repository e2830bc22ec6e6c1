"""``tireshell modes``: natural frequencies of the band (axle fixed) and its standing-wave speed."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np

from ...common.errors import ParameterError
from ...dynamics.modes import MODELS, damping_ratio, natural_frequencies
from ...dynamics.rotating import rotating_frequencies
from ...dynamics.speed import StandingWave, critical_speed
from ..contact_options import check_plot_targets
from ..dynamics_options import (
    BAND_ALIASES,
    BAND_GROUPS,
    add_dynamic_band_options,
    dynamic_band,
)
from ..options import Parser, count, group_errors, number, speed
from ..output import Output, Row, Text

__all__ = ["ALIASES", "HELP", "configure", "run"]

HELP = "Natural frequencies of the band (axle fixed) and its standing-wave speed"

ALIASES = {**BAND_ALIASES, "fraction": "--tension-fraction"}

#: Highest order drawn by ``--shapes-plot``.
SHAPES_SHOWN = 5


def configure(p: Parser) -> None:
    """Add the options of ``tireshell modes``.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    add_dynamic_band_options(p)
    p.add_argument("--speed", type=speed("--speed"), help="rolling speed V, against V_crit")
    p.add_argument(
        "--model",
        choices=(*MODELS, "rotating"),
        default="report",
        help="inertia model; rotating: the inextensible band spinning at --speed",
    )
    p.add_argument(
        "--tension-fraction",
        type=number("--tension-fraction"),
        default=1.0,
        help="rotating model: share of the centrifugal force carried as hoop tension, 0..1",
    )
    p.add_argument("--max-order", type=count("--max-order"), default=10, help="modes 0..N")
    p.add_argument("--plot", help="write frequency against n; .png, .svg, .pdf")
    p.add_argument(
        "--shapes-plot",
        help="write the shapes of modes 0..min(N, 5), exaggerated; .png, .svg, .pdf",
    )


def run(args: argparse.Namespace) -> Output:
    """The natural frequencies of modes ``0..--max-order`` and the standing-wave speed.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options (SI units).

    Returns
    -------
    Output
        ``model``, ``modes`` (``n``, ``frequency_Hz``, ``damping_ratio``),
        ``critical_speed_m_s``, ``critical_order``, ``critical_wavelength_m`` (None for the
        uniform mode ``n = 0``), ``band_mass_kg``, and with ``--speed`` ``speed_m_s`` and
        ``below_critical``.

    Raises
    ------
    ParameterError
        If an input is out of range.
    """
    check_plot_targets(("--plot", args.plot), ("--shapes-plot", args.shapes_plot))
    if args.max_order < 0 or args.max_order > 100_000:
        raise ParameterError("--max-order", args.max_order, "0 .. 100000")
    if args.speed is not None and args.speed < 0:
        raise ParameterError("--speed", args.speed, ">= 0")
    if args.model == "rotating" and args.speed is None:
        raise ParameterError("--speed", None, "given with --model rotating (the spin)")
    band = dynamic_band(args)
    inertia = "inextensible" if args.model == "rotating" else args.model
    n = np.arange(args.max_order + 1)
    with group_errors(args, BAND_GROUPS):
        f = natural_frequencies(n, model=inertia, **band)
    tau = 2 * np.pi * f * args.radius * np.sqrt(args.density / args.modulus)
    zeta = damping_ratio(
        n, thickness=args.thickness, modulus=args.modulus, density=args.density,
        damping=args.damping, omega=tau, model=inertia,
    )  # fmt: skip
    spinning = _spinning(args, band, n) if args.model == "rotating" else None
    wave = critical_speed(model=inertia, **band) if spinning is None else spinning[2]
    payload = _payload(args, n, f, zeta, wave)
    if spinning is not None:
        for mode, forward, backward in zip(payload["modes"], *spinning[:2], strict=True):
            mode["forward_Hz"], mode["backward_Hz"] = float(forward), float(backward)
    plots = [] if args.plot is None else [_plot(args, n, f, spinning)]
    if args.shapes_plot is not None:
        plots.append(_shapes_plot(args, n, f))
    payload["plots"] = [str(p) for p in plots]
    return Output(payload, _title(args), _rows(payload))


def _spinning(
    args: argparse.Namespace, band: dict[str, Any], n: Any
) -> tuple[Any, Any, StandingWave | None]:
    """Road-frame forward and backward frequencies [Hz] and the standing wave (or None)."""
    try:
        return rotating_frequencies(n, speed=args.speed, fraction=args.tension_fraction, **band)
    except ParameterError as exc:
        if exc.name != "spin":
            raise
        raise ParameterError(
            "--speed", args.speed, "below the speed at which a mode diverges in the ring frame"
        ) from None


def _payload(
    args: argparse.Namespace, n: Any, f: Any, zeta: Any, wave: StandingWave | None
) -> dict[str, Any]:
    order = None if wave is None else int(wave.order)
    payload: dict[str, Any] = {
        "model": args.model,
        "modes": [
            {"n": int(i), "frequency_Hz": float(fi), "damping_ratio": _finite(z)}
            for i, fi, z in zip(n, f, zeta, strict=True)
        ],
        "critical_speed_m_s": None if wave is None else float(wave.speed),
        "critical_order": order,
        "critical_wavelength_m": None if wave is None or order == 0 else float(wave.wavelength),
        "band_mass_kg": float(2 * np.pi * args.radius * args.width * args.thickness * args.density),
    }
    if args.speed is not None:
        payload["speed_m_s"] = args.speed
        payload["below_critical"] = wave is None or bool(args.speed < wave.speed)
    return payload


def _finite(value: Any) -> float | None:
    """A float, or None (JSON null) for an infinite damping ratio (a damped free mode)."""
    x = float(value)
    return x if np.isfinite(x) else None


def _plot(args: argparse.Namespace, n: Any, f: Any, spinning: Any) -> Path:
    """Frequency against ``n`` for both models at rest (the one asked for first), and the
    spinning band's road-frame waves when it spins."""
    from ...plots.base import save_figure
    from ...plots.modes import frequency_figure

    band = dynamic_band(args)
    inertia = "inextensible" if args.model == "rotating" else args.model
    lines = {f"{inertia} model": f}
    for other in MODELS:
        if other != inertia:  # the report model has no tangential foundation
            kt = band["tangential_modulus"] if other == "inextensible" else 0.0
            lines[f"{other} model"] = natural_frequencies(
                n, model=other, **{**band, "tangential_modulus": kt}
            )
    if spinning is not None:
        lines |= {"spinning: forward (road frame)": spinning[0], "spinning: backward": spinning[1]}
    return save_figure(frequency_figure(n, lines), args.plot, "--plot")


def _shapes_plot(args: argparse.Namespace, n: Any, f: Any) -> Path:
    from ...plots.base import save_figure
    from ...plots.modes import mode_shapes_figure

    shown = slice(0, SHAPES_SHOWN + 1)
    at_rest = None if args.model == "rotating" else f[shown]  # spinning: two waves per shape
    figure = mode_shapes_figure(n[shown], args.model, frequencies=at_rest)
    return save_figure(figure, args.shapes_plot, "--shapes-plot")


def _damped(ratio: float | None) -> str:
    if ratio is None:
        return ", overdamped (no stiffness)"
    return f", damping ratio {ratio:.3g}" if ratio > 0 else ""


def _waves(mode: dict[str, Any]) -> str:
    if "forward_Hz" not in mode:
        return ""
    return f"; spinning: forward {mode['forward_Hz']:.4g} Hz, backward {mode['backward_Hz']:.4g} Hz"


def _title(args: argparse.Namespace) -> str:
    return f"Natural frequencies, {args.model} model, axle fixed (modes 0..{args.max_order})"


def _rows(payload: dict[str, Any]) -> list[Row | Text | str]:
    rows: list[Row | Text | str] = [
        Text(f"n = {m['n']}", f"{m['frequency_Hz']:.4g} Hz{_damped(m['damping_ratio'])}{_waves(m)}")
        for m in payload["modes"]
    ]
    order = payload["critical_order"]
    if order is None:
        rows.append(Text("standing-wave speed", "none (the centrifugal tension keeps up)"))
    else:
        kind = "uniform divergence, n = 0" if order == 0 else f"order n = {order}"
        speed = payload["critical_speed_m_s"]
        rows.append(Text("standing-wave speed", f"{speed:.4g} m/s ({kind})"))
    rows.append(Row("wavelength", "critical_wavelength_m"))
    if "speed_m_s" in payload:
        side = "below" if payload["below_critical"] else "at or above"
        if payload["critical_order"] is None:
            side = "without a"
        rows.append(Text("speed", f"{payload['speed_m_s']:.4g} m/s, {side} the critical speed"))
    return rows
