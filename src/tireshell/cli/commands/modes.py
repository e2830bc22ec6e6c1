"""``tireshell modes``: natural frequencies of the band (axle fixed) and its standing-wave speed."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np

from ...common.errors import ParameterError
from ...dynamics.modes import MODELS, damping_ratio, natural_frequencies
from ...dynamics.speed import StandingWave, critical_speed
from ..contact_options import check_plot_targets
from ..options import Parser, add_K, add_radius, count, damping, density, length, pressure, speed
from ..output import Output, Row, Text

__all__ = ["ALIASES", "HELP", "configure", "run"]

HELP = "Natural frequencies of the band (axle fixed) and its standing-wave speed"

ALIASES = {"tangential_modulus": "--tangential-foundation-modulus"}


def configure(p: Parser) -> None:
    """Add the options of ``tireshell modes``.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    add_radius(p)
    p.add_argument("--thickness", required=True, type=length("--thickness"), help="thickness h")
    p.add_argument("--width", required=True, type=length("--width"), help="band width b")
    p.add_argument("--modulus", required=True, type=pressure("--modulus"), help="Young's E")
    p.add_argument("--density", required=True, type=density("--density"), help="band density")
    p.add_argument(
        "--foundation-modulus",
        type=pressure("--foundation-modulus"),
        help="radial foundation modulus k [pressure per unit w/a]; or --K",
    )
    add_K(p, required=False, help="kbar/alpha^2, Eq. (17), instead of --foundation-modulus")
    p.add_argument(
        "--tangential-foundation-modulus",
        type=pressure("--tangential-foundation-modulus"),
        default=0.0,
        help="tangential foundation modulus k_t (inextensible model)",
    )
    p.add_argument("--pressure", type=pressure("--pressure"), default=0.0, help="inflation p_i")
    p.add_argument("--damping", type=damping("--damping"), default=0.0, help="foundation c")
    p.add_argument("--speed", type=speed("--speed"), help="rolling speed V, against V_crit")
    p.add_argument("--model", choices=MODELS, default="report", help="inertia model")
    p.add_argument("--max-order", type=count("--max-order"), default=10, help="modes 0..N")
    p.add_argument("--plot", help="write frequency against n; .png, .svg, .pdf")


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
    check_plot_targets(("--plot", args.plot))
    if (args.foundation_modulus is None) == (args.K is None):
        raise ParameterError("--K", args.K, "given, or --foundation-modulus instead (exactly one)")
    if args.max_order < 0 or args.max_order > 100_000:
        raise ParameterError("--max-order", args.max_order, "0 .. 100000")
    if args.model == "report" and args.tangential_foundation_modulus != 0.0:
        raise ParameterError(
            "--tangential-foundation-modulus",
            args.tangential_foundation_modulus,
            "0 for the report model (radial inertia only; use --model inextensible)",
        )
    if args.speed is not None and args.speed < 0:
        raise ParameterError("--speed", args.speed, ">= 0")
    band = _band(args)
    n = np.arange(args.max_order + 1)
    f = natural_frequencies(n, model=args.model, **band)
    tau = 2 * np.pi * f * args.radius * np.sqrt(args.density / args.modulus)
    zeta = damping_ratio(
        n, thickness=args.thickness, modulus=args.modulus, density=args.density,
        damping=args.damping, omega=tau, model=args.model,
    )  # fmt: skip
    wave = critical_speed(model=args.model, **band)
    payload = _payload(args, n, f, zeta, wave)
    plots = [] if args.plot is None else [_plot(args, n, f)]
    payload["plots"] = [str(p) for p in plots]
    return Output(payload, _title(args), _rows(payload))


def _band(args: argparse.Namespace) -> dict[str, Any]:
    return {
        "radius": args.radius,
        "thickness": args.thickness,
        "modulus": args.modulus,
        "density": args.density,
        "foundation_modulus": args.foundation_modulus,
        "K": args.K,
        "pressure": args.pressure,
        "tangential_modulus": args.tangential_foundation_modulus,
    }


def _payload(
    args: argparse.Namespace, n: Any, f: Any, zeta: Any, wave: StandingWave
) -> dict[str, Any]:
    order = int(wave.order)
    payload: dict[str, Any] = {
        "model": args.model,
        "modes": [
            {"n": int(i), "frequency_Hz": float(fi), "damping_ratio": _finite(z)}
            for i, fi, z in zip(n, f, zeta, strict=True)
        ],
        "critical_speed_m_s": float(wave.speed),
        "critical_order": order,
        "critical_wavelength_m": None if order == 0 else float(wave.wavelength),
        "band_mass_kg": float(2 * np.pi * args.radius * args.width * args.thickness * args.density),
    }
    if args.speed is not None:
        payload["speed_m_s"] = args.speed
        payload["below_critical"] = bool(args.speed < wave.speed)
    return payload


def _finite(value: Any) -> float | None:
    """A float, or None (JSON null) for an infinite damping ratio (a damped free mode)."""
    x = float(value)
    return x if np.isfinite(x) else None


def _plot(args: argparse.Namespace, n: Any, f: Any) -> Path:
    from ...plots.base import save_figure
    from ...plots.modes import frequency_figure

    return save_figure(frequency_figure(n, {args.model: f}), args.plot, "--plot")


def _damped(ratio: float | None) -> str:
    if ratio is None:
        return ", overdamped (no stiffness)"
    return f", damping ratio {ratio:.3g}" if ratio > 0 else ""


def _title(args: argparse.Namespace) -> str:
    return f"Natural frequencies, {args.model} model, axle fixed (modes 0..{args.max_order})"


def _rows(payload: dict[str, Any]) -> list[Row | Text | str]:
    rows: list[Row | Text | str] = [
        Text(f"n = {m['n']}", f"{m['frequency_Hz']:.4g} Hz{_damped(m['damping_ratio'])}")
        for m in payload["modes"]
    ]
    order = payload["critical_order"]
    kind = "uniform divergence, n = 0" if order == 0 else f"order n = {order}"
    rows.append(Text("standing-wave speed", f"{payload['critical_speed_m_s']:.4g} m/s ({kind})"))
    rows.append(Row("wavelength", "critical_wavelength_m"))
    if "speed_m_s" in payload:
        side = "below" if payload["below_critical"] else "at or above"
        rows.append(Text("speed", f"{payload['speed_m_s']:.4g} m/s, {side} the critical speed"))
    return rows
