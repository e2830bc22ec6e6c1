"""Command-line interface: ``tireshell patch | calibrate | stress | figures | reproduce``.

Quantities accept units (``14.4in``, ``0.366m``, ``24psi``, ``165kPa``); a bare number is SI.
With ``--json`` a command prints one JSON object, numbers in SI, each key suffixed by its unit.
Bad input exits with status 2 and one line naming the parameter.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, NoReturn

from ._validation import ParameterError, check_deflection, check_positive

DEFAULT_OUT = "tireshell-output"


class _Parser(argparse.ArgumentParser):
    """argparse with a one-line error message (no usage block) and status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message}\n")


def _quantity(kind: str, name: str) -> Callable[[str], float]:
    def convert(text: str) -> float:
        from .units import to_si

        try:
            return to_si(text, kind, name)
        except ParameterError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None

    convert.__name__ = kind  # argparse names the type in some messages
    return convert


def _number(name: str) -> Callable[[str], float]:
    return _quantity("dimensionless", name)


def _emit(payload: dict[str, Any], as_json: bool, lines: Sequence[str]) -> None:
    if as_json:
        print(json.dumps(payload, indent=2))
    else:
        print("\n".join(lines))


def _in(x: float) -> str:
    return f"{x / 0.0254:.4f} in ({x * 1000:.2f} mm)"


# ----------------------------------------------------------------------------- commands


def cmd_patch(args: argparse.Namespace) -> None:
    from .patch import min_deflection, report_patch_end

    check_deflection("--deflection", args.deflection, check_positive("--radius", args.radius))
    end = report_patch_end(args.deflection / args.radius, args.K)
    h_min = float(min_deflection(args.radius, args.K))
    payload = {
        "radius_m": args.radius,
        "deflection_m": args.deflection,
        "K": float(args.K),
        "theta0_rad": float(end.theta0),
        "half_angle_rad": float(end.half_angle),
        "patch_length_m": float(end.patch_length(args.radius)),
        "geometric_length_m": float(end.geometric_length(args.radius)),
        "has_patch": bool(end.has_patch),
        "min_deflection_m": h_min,
    }
    lines = [
        f"Eq. (16) patch end, K = {args.K:g}, radius {_in(args.radius)}",
        f"  deflection          {_in(args.deflection)}",
        f"  theta0 (Eq. 14)     {float(end.theta0):.6f} rad",
        f"  patch half-angle    {float(end.half_angle):.6f} rad",
        f"  patch length        {_in(payload['patch_length_m'])}",
        f"  geometric chord     {_in(payload['geometric_length_m'])}",
        f"  threshold deflection 7a/(K+8) = {_in(h_min)}",
    ]
    if not end.has_patch:
        lines.append(
            "  no patch: the deflection is at or below the threshold, where Eq. (16) has "
            "no root (the band touches the road at a point)"
        )
    _emit(payload, args.json, lines)


def cmd_calibrate(args: argparse.Namespace) -> None:
    from .calibration import calibrate_K, fit_K

    if args.data is not None:
        from .tables import read_table

        if args.deflection is not None or args.patch_length is not None:
            raise ParameterError("--data", args.data, "used without --deflection/--patch-length")
        cols = read_table(args.data, {"deflection": "length", "patch_length": "length"})
        fit = fit_K(cols["deflection"], cols["patch_length"], args.radius)
        payload = {
            "radius_m": args.radius,
            "K": fit.K,
            "K_stderr": fit.K_stderr,
            "rms_residual_m": fit.rms_residual,
            "n_points": fit.n_points,
        }
        lines = [
            f"Least-squares K from {fit.n_points} footprints (Eq. 16), radius {_in(args.radius)}",
            f"  K = {fit.K:.2f} +/- {fit.K_stderr:.2f} (standard error)",
            f"  rms patch-length residual {_in(fit.rms_residual)}",
        ]
    else:
        if args.deflection is None or args.patch_length is None:
            raise ParameterError(
                "--deflection/--patch-length", None, "both given, or --data FILE.csv instead"
            )
        K = float(calibrate_K(args.deflection, args.patch_length, args.radius))
        payload = {
            "radius_m": args.radius,
            "deflection_m": args.deflection,
            "patch_length_m": args.patch_length,
            "K": K,
        }
        lines = [
            f"K = {K:.2f} reproduces a patch of {_in(args.patch_length)} at "
            f"{_in(args.deflection)} deflection (Eq. 16), radius {_in(args.radius)}"
        ]
    _emit(payload, args.json, lines)


def cmd_stress(args: argparse.Namespace) -> None:
    from .geometry import theta0_from_deflection
    from .stresses import (
        critical_pressure,
        inflation_stress,
        max_critical_pressure_parameter,
        outer_fibre_bending_stress,
        tension_margin,
    )

    check_deflection("--deflection", args.deflection, check_positive("--radius", args.radius))
    if args.thickness >= args.radius:
        raise ParameterError("--thickness", args.thickness, f"< radius = {args.radius:g}")
    t0 = float(theta0_from_deflection(args.deflection, args.radius))
    dims = (args.radius, args.modulus, args.thickness)
    p_crit = float(critical_pressure(t0, *dims))
    payload: dict[str, Any] = {
        "radius_m": args.radius,
        "thickness_m": args.thickness,
        "modulus_Pa": args.modulus,
        "deflection_m": args.deflection,
        "theta0_rad": t0,
        "critical_pressure_parameter": float(max_critical_pressure_parameter(t0)),
        "critical_pressure_Pa": p_crit,
        "max_compressive_bending_stress_Pa": float(outer_fibre_bending_stress(t0, t0, *dims)),
    }
    lines = [
        f"Running-band stresses (Eqs. 18-25) at deflection {_in(args.deflection)}",
        f"  critical pressure parameter p a^2/(E h^2) = "
        f"{payload['critical_pressure_parameter']:.5f} (Eq. 25)",
        f"  critical inflation pressure {p_crit:.6g} Pa = {p_crit / 6894.757293168361:.4g} psi",
        f"  outer-fibre bending stress at the patch end "
        f"{payload['max_compressive_bending_stress_Pa']:.6g} Pa (Eq. 22)",
    ]
    if args.pressure is not None:
        margin = float(tension_margin(args.pressure, t0, *dims))
        payload["pressure_Pa"] = args.pressure
        payload["inflation_stress_Pa"] = float(
            inflation_stress(args.pressure, args.radius, args.thickness)
        )
        payload["tension_margin_Pa"] = margin
        payload["in_tension"] = margin >= 0.0
        lines.append(
            f"  inflation stress {payload['inflation_stress_Pa']:.6g} Pa (Eq. 18); "
            f"tension margin {margin:.6g} Pa: "
            + ("band in tension" if margin >= 0 else "outer fibre in COMPRESSION")
        )
    _emit(payload, args.json, lines)


def cmd_figures(args: argparse.Namespace) -> None:
    paths = _write_figures(Path(args.out))
    _emit({"figures": [str(p) for p in paths]}, args.json, [f"wrote {p}" for p in paths])


def _write_figures(out: Path) -> list[Path]:
    try:
        from .figures import write_report_figures
    except ImportError as exc:  # pragma: no cover - depends on the install
        raise ParameterError("figures", "unavailable", f"matplotlib installed ({exc})") from None
    out.mkdir(parents=True, exist_ok=True)
    return write_report_figures(out)


def cmd_reproduce(args: argparse.Namespace) -> None:
    from .report import reproduce_report
    from .report_text import format_report

    results = reproduce_report()
    figures: list[str] = []
    note = ""
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        note = 'figures skipped: matplotlib is not installed (pip install "tireshell[plot]")'
    else:
        figures = [str(p) for p in _write_figures(Path(args.out))]
    if args.json:
        print(json.dumps({**results, "figures": figures}, indent=2))
        return
    print(format_report(results))
    print()
    if figures:
        print(f"Figures 5, 7 and 8 written to {Path(args.out).resolve()}/:")
        print("\n".join(f"  {Path(p).name}" for p in figures))
    else:
        print(note)


# ----------------------------------------------------------------------------- parser


def build_parser() -> argparse.ArgumentParser:
    """The ``tireshell`` argument parser."""
    from . import __version__

    parser = _Parser(prog="tireshell", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"tireshell {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    length, pressure = "length", "pressure"

    def command(name: str, helptext: str, func: Callable[[argparse.Namespace], None]) -> Any:
        p = sub.add_parser(name, help=helptext, description=helptext)
        p.add_argument("--json", action="store_true", help="print one JSON object (SI units)")
        p.set_defaults(func=func)
        return p

    p = command("patch", "Patch end and length on a flat road by the report's Eq. (16)", cmd_patch)
    p.add_argument("--radius", required=True, type=_quantity(length, "--radius"))
    p.add_argument("--deflection", required=True, type=_quantity(length, "--deflection"))
    p.add_argument("--K", required=True, type=_number("--K"), help="kbar/alpha^2, Eq. (17)")

    p = command("calibrate", "Calibrate K from measured deflection and patch length", cmd_calibrate)
    p.add_argument("--radius", required=True, type=_quantity(length, "--radius"))
    p.add_argument("--deflection", type=_quantity(length, "--deflection"))
    p.add_argument("--patch-length", type=_quantity(length, "--patch-length"))
    p.add_argument("--data", help="CSV with columns 'deflection [unit]' and 'patch_length [unit]'")

    p = command(
        "stress",
        "Running-band stresses and critical inflation pressure, Eqs. (18)-(25)",
        cmd_stress,
    )
    p.add_argument("--radius", required=True, type=_quantity(length, "--radius"))
    p.add_argument("--thickness", required=True, type=_quantity(length, "--thickness"))
    p.add_argument("--modulus", required=True, type=_quantity(pressure, "--modulus"))
    p.add_argument("--deflection", required=True, type=_quantity(length, "--deflection"))
    p.add_argument(
        "--pressure", type=_quantity(pressure, "--pressure"), help="inflation pressure (gauge)"
    )

    p = command("figures", "Write the report's Figs. 5, 7 and 8 (PNG and SVG)", cmd_figures)
    p.add_argument("--out", default=DEFAULT_OUT, help="output folder")

    p = command(
        "reproduce", "Recompute the report's results and figures (the main job)", cmd_reproduce
    )
    p.add_argument("--out", default=DEFAULT_OUT, help=f"figure folder (default {DEFAULT_OUT})")
    return parser


def _join_negative_values(argv: Sequence[str]) -> list[str]:
    """Turn ``--deflection -1in`` into ``--deflection=-1in``: argparse would take a value that
    starts with a minus sign for an option, and report a missing argument instead of the bad
    value."""
    out: list[str] = []
    for token in argv:
        if (
            out
            and out[-1].startswith("--")
            and "=" not in out[-1]
            and len(token) > 1
            and token[0] == "-"
            and (token[1].isdigit() or token[1] == ".")
        ):
            out[-1] = f"{out[-1]}={token}"
        else:
            out.append(token)
    return out


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``tireshell`` console script; returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(_join_negative_values(sys.argv[1:] if argv is None else argv))
    try:
        args.func(args)
    except ParameterError as exc:
        print(f"tireshell {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        print(f"tireshell {args.command}: error: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
