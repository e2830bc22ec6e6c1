"""``tireshell modes``: natural frequencies of the band (axle fixed) and its standing-wave speed."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np

from ...common.errors import ParameterError
from ...common.records import plain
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

__all__ = ["ALIASES", "HELP", "arrays", "configure", "run", "vector_cost"]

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


def arrays(args: argparse.Namespace) -> dict[str, Any]:
    """The payload of :func:`run` element-wise, for band options given as arrays (a study).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options (SI); the band's numbers and ``--speed`` may be arrays of one
        shape, one value per case.

    Returns
    -------
    dict
        The keys of :func:`run` (no plots), each value a float or an array over the cases:
        ``modes`` lists, per order, its frequency and damping ratio over the cases; an
        infinite damping ratio or wavelength stands for :func:`run`'s None.

    Raises
    ------
    NotImplementedError
        For ``--model rotating``: the spinning band is solved one case at a time.
    ParameterError
        If an input is out of range (any element).
    """
    if args.model == "rotating":
        raise NotImplementedError("the spinning band is solved case by case")
    n, f, zeta, band = _at_rest(args)
    return _payload(args, n, f, zeta, critical_speed(model=args.model, **band))


def vector_cost(args: argparse.Namespace) -> int | None:
    """Numbers per case of a vectorised call (:func:`arrays`): one per order.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options.

    Returns
    -------
    int or None
        ``--max-order + 1``; None for ``--model rotating`` (solved case by case).
    """
    return None if args.model == "rotating" else int(args.max_order) + 1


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
    n, f, zeta, band = _at_rest(args)
    spinning = _spinning(args, band, n) if args.model == "rotating" else None
    inertia = "inextensible" if args.model == "rotating" else args.model
    wave = critical_speed(model=inertia, **band) if spinning is None else spinning[2]
    payload = _as_json(_payload(args, n, f, zeta, wave))
    if spinning is not None:
        for mode, forward, backward in zip(payload["modes"], *spinning[:2], strict=True):
            mode["forward_Hz"], mode["backward_Hz"] = float(forward), float(backward)
    plots = [] if args.plot is None else [_plot(args, n, f, spinning)]
    if args.shapes_plot is not None:
        plots.append(_shapes_plot(args, n, f))
    payload["plots"] = [str(p) for p in plots]
    return Output(payload, _title(args), _rows(payload))


def _at_rest(args: argparse.Namespace) -> tuple[Any, Any, Any, dict[str, Any]]:
    """Orders, frequencies [Hz] and damping ratios of the band at rest (orders last), and
    the band's keyword arguments; the options checked."""
    if args.max_order < 0 or args.max_order > 100_000:
        raise ParameterError("--max-order", args.max_order, "0 .. 100000")
    if args.speed is not None and np.any(np.asarray(args.speed) < 0):
        raise ParameterError("--speed", args.speed, ">= 0")
    if args.model == "rotating" and args.speed is None:
        raise ParameterError("--speed", None, "given with --model rotating (the spin)")
    band = dynamic_band(args)
    inertia = "inextensible" if args.model == "rotating" else args.model
    n = np.arange(args.max_order + 1)
    per_case = {k: _column(v) for k, v in band.items()}  # cases first, orders last
    with group_errors(args, BAND_GROUPS):
        f = natural_frequencies(n, model=inertia, **per_case)
    a, rho, e = (per_case[k] for k in ("radius", "density", "modulus"))
    tau = 2 * np.pi * f * a * np.sqrt(rho / e)
    zeta = damping_ratio(
        n, thickness=per_case["thickness"], modulus=e, density=rho,
        damping=_column(args.damping), omega=tau, model=inertia,
    )  # fmt: skip
    return n, f, zeta, band


def _column(value: Any) -> Any:
    """An option's value per case as a column (orders along the last axis); scalars as given."""
    return value if value is None or np.ndim(value) == 0 else np.asarray(value)[..., None]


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
    """The payload, element-wise over the cases (orders along the last axis of ``f``)."""
    payload: dict[str, Any] = {
        "model": args.model,
        "modes": [
            {"n": int(i), "frequency_Hz": f[..., j], "damping_ratio": zeta[..., j]}
            for j, i in enumerate(n)
        ],
        "critical_speed_m_s": None if wave is None else wave.speed,
        "critical_order": None if wave is None else wave.order,
        "critical_wavelength_m": None if wave is None else wave.wavelength,
        "band_mass_kg": 2 * np.pi * args.radius * args.width * args.thickness * args.density,
    }
    if args.speed is not None:
        payload["speed_m_s"] = args.speed
        payload["below_critical"] = True if wave is None else np.asarray(args.speed) < wave.speed
    return payload


def _as_json(payload: dict[str, Any]) -> dict[str, Any]:
    """One case's payload in plain numbers: None for an infinite damping ratio (a damped free
    mode), for the wavelength of the uniform mode and for a wave that does not exist."""
    out: dict[str, Any] = plain(payload)
    for mode in out["modes"]:
        mode["damping_ratio"] = _finite(mode["damping_ratio"])
    if out["critical_order"] is not None:
        out["critical_order"] = int(out["critical_order"])
        if out["critical_order"] == 0:
            out["critical_wavelength_m"] = None
    return out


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
