"""``tireshell response``: the band's and the hub's frequency response (transfer functions)."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np

from ...common.errors import ParameterError
from ...dynamics.modes import MODELS, natural_frequencies, radial_share
from ...dynamics.response import EXCITATIONS, FrequencyResponse, frequency_response
from ...io.files import check_target
from ...io.tables import write_table
from ..contact_options import check_plot_targets
from ..dynamics_options import (
    BAND_ALIASES,
    BAND_GROUPS,
    add_dynamic_band_options,
    dynamic_band,
)
from ..options import Parser, angle, count, frequency, group_errors
from ..output import Output, Text

__all__ = ["ALIASES", "HELP", "MAX_POINTS", "configure", "run"]

HELP = "Frequency response of the band to a harmonic line load or hub displacement"

ALIASES = {**BAND_ALIASES, "excitation": "--input"}

#: Largest ``--points``.
MAX_POINTS = 1_001  # as the other commands' --points (README, Limits)


def configure(p: Parser) -> None:
    """Add the options of ``tireshell response``: the band of ``modes``, the input, the range.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    add_dynamic_band_options(p)
    p.add_argument("--model", choices=MODELS, default="report", help="inertia model")
    p.add_argument(
        "--input",
        choices=EXCITATIONS,
        default="force",
        help="force: a radial line load at theta = 0, axle fixed; displacement: the hub shaken",
    )
    p.add_argument(
        "--f-min", type=frequency("--f-min"), default=10.0, help="lowest frequency (10Hz)"
    )
    p.add_argument(
        "--f-max", type=frequency("--f-max"), default=500.0, help="highest frequency (500Hz)"
    )
    p.add_argument(
        "--points", type=count("--points"), default=300, help="frequencies, log-spaced (300)"
    )
    p.add_argument(
        "--angle",
        type=angle("--angle"),
        default=float(np.pi),
        help="where the band's transfer receptance is taken, from the load point (180deg)",
    )
    p.add_argument("--out", help="CSV to write: magnitude, phase, real, imag of each function")
    p.add_argument("--plot", help="write the Bode plot; .png, .svg, .pdf")


def _frequencies(args: argparse.Namespace) -> Any:
    if not args.f_min > 0.0:
        raise ParameterError("--f-min", args.f_min, "> 0 (the range is log-spaced)")
    if not args.f_max > args.f_min:
        raise ParameterError("--f-max", args.f_max, f"> --f-min = {args.f_min:g} Hz")
    if not 2 <= args.points <= MAX_POINTS:
        raise ParameterError("--points", args.points, f"from 2 to {MAX_POINTS}")
    return np.geomspace(args.f_min, args.f_max, args.points)


def run(args: argparse.Namespace) -> Output:
    """The transfer functions over the frequency range, summarised, written and plotted.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options (SI units; frequencies in Hz, the angle in rad).

    Returns
    -------
    Output
        ``model``, ``input``, ``angle_rad``, ``f_min_Hz``, ``f_max_Hz``, ``points``,
        ``orders`` and ``truncation_bound`` of the modal sum, ``transfer_functions`` (per
        function its ``unit``, ``static`` value, ``peak_frequency_Hz`` and ``peak_magnitude``,
        the last two at the largest sampled magnitude; value keys suffixed by the unit),
        ``natural_frequencies`` in the range (``n``, ``frequency_Hz``, ``excited``), ``out``
        and ``plots``.

    Raises
    ------
    ParameterError
        If an input is out of range.
    """
    check_plot_targets(("--plot", args.plot))
    if args.out is not None:
        if not str(args.out).lower().endswith(".csv"):
            raise ParameterError("--out", args.out, "a file name ending in .csv")
        check_target(args.out, "--out")
    f = _frequencies(args)
    band = dynamic_band(args)
    common = {**band, "width": args.width, "damping": args.damping, "model": args.model}
    common |= {"excitation": args.input, "angle": [0.0, args.angle]}
    with group_errors(args, BAND_GROUPS):
        response = _response(f, common, args)
        static = _static(common)
        natural = _natural(args, band, response.orders)
    transfers = _transfers(response)
    payload: dict[str, Any] = {
        "model": args.model,
        "input": args.input,
        "angle_rad": args.angle,
        "f_min_Hz": args.f_min,
        "f_max_Hz": args.f_max,
        "points": args.points,
        "orders": response.orders,
        "truncation_bound": response.truncation,
        "transfer_functions": {
            name: _summary(f, unit, values, None if static is None else static[name][1])
            for name, (unit, values) in transfers.items()
        },
        "natural_frequencies": natural,
        "out": None,
    }
    if args.out is not None:
        payload["out"] = str(write_table(args.out, _columns(f, transfers), name="--out"))
    plots = [] if args.plot is None else [_plot(args, f, transfers, natural)]
    payload["plots"] = [str(p) for p in plots]
    return Output(payload, _title(args), _rows(payload))


def _response(f: Any, common: dict[str, Any], args: argparse.Namespace) -> FrequencyResponse:
    try:
        return frequency_response(f, **common)
    except ParameterError as exc:
        if exc.name == "rtol":  # too many orders for the range: the range is the cause
            raise ParameterError("--f-max", args.f_max, "lower (" + exc.valid + ")") from None
        if exc.name == "frequency":
            hit = f"> 0: {exc.value:g} Hz is {exc.valid}"
            raise ParameterError("--damping", args.damping, hit) from None
        raise


def _static(common: dict[str, Any]) -> dict[str, tuple[str, complex]] | None:
    """The transfer functions at ``omega = 0``; None for a band without static stiffness."""
    try:
        at_rest = frequency_response(0.0, **common)
    except ParameterError as exc:
        if exc.name != "frequency":
            raise
        return None
    return {name: (unit, complex(v[0])) for name, (unit, v) in _transfers(at_rest).items()}


def _natural(args: argparse.Namespace, band: dict[str, Any], orders: int) -> list[dict[str, Any]]:
    n = np.arange(max(orders, 1) + 1)
    f = natural_frequencies(n, model=args.model, **band)
    excited = radial_share(n, args.model) > 0 if args.input == "force" else n == 1
    inside = (f >= args.f_min) & (f <= args.f_max)
    return [
        {"n": int(i), "frequency_Hz": float(fi), "excited": bool(e)}
        for i, fi, e in zip(n[inside], f[inside], excited[inside], strict=True)
    ]


def _transfers(r: FrequencyResponse) -> dict[str, tuple[str, Any]]:
    return {
        "band_at_0": (r.band_unit, r.band[:, 0]),
        "band_at_angle": (r.band_unit, r.band[:, 1]),
        "hub_force": (r.hub_unit, r.hub_force),
    }


def _suffix(unit: str) -> str:
    """The key suffix of a unit: ``m/N`` -> ``_m_per_N``; none for ``m/m`` and ``N/N``."""
    top, bottom = unit.split("/")
    return "" if top == bottom else f"_{top}_per_{bottom}"


def _summary(f: Any, unit: str, values: Any, static: complex | None) -> dict[str, Any]:
    i = int(np.argmax(np.abs(values)))
    sfx = _suffix(unit)
    return {
        "unit": unit,
        f"static{sfx}": None if static is None else float(static.real),
        "peak_frequency_Hz": float(f[i]),
        f"peak_magnitude{sfx}": float(np.abs(values[i])),
    }


def _columns(f: Any, transfers: dict[str, tuple[str, Any]]) -> dict[str, tuple[str, Any]]:
    columns: dict[str, tuple[str, Any]] = {"frequency": ("Hz", f)}
    for name, (unit, h) in transfers.items():
        columns[f"{name}_magnitude"] = (unit, np.abs(h))
        columns[f"{name}_phase"] = ("deg", np.angle(h))
        columns[f"{name}_real"] = (unit, h.real)
        columns[f"{name}_imag"] = (unit, h.imag)
    return columns


def _plot(
    args: argparse.Namespace, f: Any, transfers: dict[str, Any], natural: list[dict[str, Any]]
) -> Path:
    from ...plots.base import save_figure
    from ...plots.response import bode_figure

    marked = [m["frequency_Hz"] for m in natural if m["excited"]]
    figure = bode_figure(f, transfers, marked, title=_title(args))
    return save_figure(figure, args.plot, "--plot")


def _title(args: argparse.Namespace) -> str:
    where = "line load at theta = 0, axle fixed" if args.input == "force" else "hub displacement"
    return f"Frequency response, {args.model} model, {where}"


def _rows(payload: dict[str, Any]) -> list[Text | str]:
    rows: list[Text | str] = []
    for name, summary in payload["transfer_functions"].items():
        unit = summary["unit"]
        values = list(summary.values())  # unit, static, peak frequency, peak magnitude
        static = "none (no static stiffness)" if values[1] is None else f"{values[1]:.6g} {unit}"
        peak = f"largest {values[3]:.6g} {unit} at {values[2]:.4g} Hz"
        rows.append(Text(name, f"static {static}; {peak}"))
    shown = ", ".join(
        f"n = {m['n']}: {m['frequency_Hz']:.4g} Hz{'' if m['excited'] else ' (not excited)'}"
        for m in payload["natural_frequencies"]
    )
    rows.append(Text("natural frequencies", shown or "none in the range"))
    bound = payload["truncation_bound"]
    rows.append(Text("modes summed", f"n = 0..{payload['orders']} (tail below {bound:.1g})"))
    if payload["out"] is not None:
        rows.append(f"wrote {payload['out']}")
    rows += [f"wrote {p}" for p in payload["plots"]]
    return rows
