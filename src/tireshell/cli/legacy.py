"""Command-line interface of tireshell, the cylindrical-shell analog of a pneumatic tire.

Commands: ``patch``, ``calibrate``, ``calibrate-load``, ``stress``, ``contact``,
``load-deflection``, ``figures`` and ``reproduce``.

Quantities accept units (``14.4in``, ``0.366m``, ``24psi``, ``165kPa``); a bare number is SI.
With ``--json`` a command prints one JSON object, numbers in SI, each key suffixed by its unit.
Bad input exits with status 2 and one line naming the parameter; a contact solver that fails
exits with status 1 and one line.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import warnings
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


def _non_finite(value: Any, key: str = "") -> str | None:
    """Key of the first NaN or infinite number in a payload (None if all are finite)."""
    if isinstance(value, float) and not math.isfinite(value):
        return key
    if isinstance(value, dict):
        found = (_non_finite(v, k) for k, v in value.items())
    elif isinstance(value, list | tuple):
        found = (_non_finite(v, key) for v in value)
    else:
        return None
    return next((f for f in found if f is not None), None)


def _emit(payload: dict[str, Any], as_json: bool, lines: Sequence[str]) -> None:
    bad = _non_finite(payload)
    if bad is not None:
        raise ParameterError(
            "input", "out of range", f"values giving finite results (the result '{bad}' overflowed)"
        )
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
    from .loaddeflection import calibrate_K_exact, fit_K_exact

    exact = args.method == "exact"
    label = "exact contact" if exact else "Eq. 16"
    if args.data is not None:
        from .tables import read_table

        if args.deflection is not None or args.patch_length is not None:
            raise ParameterError("--data", args.data, "used without --deflection/--patch-length")
        cols = read_table(args.data, {"deflection": "length", "patch_length": "length"})
        fitter = fit_K_exact if exact else fit_K
        fit = fitter(cols["deflection"], cols["patch_length"], args.radius)
        payload = {
            "method": args.method,
            "radius_m": args.radius,
            "K": fit.K,
            "K_stderr": fit.K_stderr,
            "rms_residual_m": fit.rms_residual,
            "n_points": fit.n_points,
        }
        lines = [
            f"Least-squares K from {fit.n_points} footprints ({label}), radius {_in(args.radius)}",
            f"  K = {fit.K:.2f} +/- {fit.K_stderr:.2f} (standard error)",
            f"  rms patch-length residual {_in(fit.rms_residual)}",
        ]
    else:
        if args.deflection is None or args.patch_length is None:
            raise ParameterError(
                "--deflection/--patch-length", None, "both given, or --data FILE.csv instead"
            )
        single = calibrate_K_exact if exact else calibrate_K
        K = float(single(args.deflection, args.patch_length, args.radius))
        payload = {
            "method": args.method,
            "radius_m": args.radius,
            "deflection_m": args.deflection,
            "patch_length_m": args.patch_length,
            "K": K,
        }
        lines = [
            f"K = {K:.2f} reproduces a patch of {_in(args.patch_length)} at "
            f"{_in(args.deflection)} deflection ({label}), radius {_in(args.radius)}"
        ]
    _emit(payload, args.json, lines)


def cmd_calibrate_load(args: argparse.Namespace) -> None:
    from .loaddeflection import fit_load_scale
    from .tables import read_table

    if args.width is not None:
        check_positive("--width", args.width)
    cols = read_table(args.data, {"deflection": "length", "load": "force"})
    fit = fit_load_scale(cols["deflection"], cols["load"], args.radius, K=args.K)
    payload: dict[str, Any] = {
        "radius_m": args.radius,
        "n_points": int(cols["load"].size),
        "K": fit.K,
        "K_stderr": fit.K_stderr,
        "load_scale_N": fit.load_scale,
        "load_scale_stderr_N": fit.load_scale_stderr,
        "rms_residual_N": fit.rms_residual,
    }
    fitted = "given" if args.K is not None else f"fitted, +/- {fit.K_stderr:.3g}"
    lines = [
        f"Load scale b E h^3/(12 a^2) from {payload['n_points']} loads (exact contact), "
        f"radius {_in(args.radius)}",
        f"  K = {fit.K:.4g} ({fitted})",
        f"  load scale S = {fit.load_scale:.6g} +/- {fit.load_scale_stderr:.3g} N",
        f"  rms load residual {fit.rms_residual:.4g} N",
    ]
    if args.width is not None:
        payload["E_h3_Nm"] = fit.modulus_thickness_cubed(args.radius, args.width)
        payload["foundation_modulus_Pa"] = fit.foundation_modulus(args.radius, args.width)
        lines.append(
            f"  with b = {_in(args.width)}: E h^3 = {payload['E_h3_Nm']:.6g} N m, "
            f"k = {payload['foundation_modulus_Pa']:.6g} Pa (Eq. 17)"
        )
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
    if out.exists() and not out.is_dir():
        raise ParameterError("--out", str(out), "a folder (this is a file)")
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


# ----------------------------------------------------------------------------- exact contact

SURFACES = ("flat", "drum", "cleat", "profile")
_SURFACE_OPTIONS = {
    "drum": ("drum_radius",),
    "cleat": ("cleat_height", "cleat_width", "cleat_position", "cleat_shape"),
    "profile": ("profile",),
}
#: Regime codes of the ``regime_code`` column of ``load-deflection --out``.
REGIME_CODES = {"none": 0, "point": 1, "patch": 2, "multiple": 3}
_ZONES_SHOWN = 8  # zones and line loads listed in the human summary


class _CommandError(Exception):
    """A command failed for a reason other than bad input (exit status 1)."""


def _solver_failed(exc: Exception) -> _CommandError:
    """The one-line error for a contact solver that failed."""
    return _CommandError(f"contact solver failed: {' '.join(str(exc).split())}")


def _option(dest: str) -> str:
    return "--" + dest.replace("_", "-")


#: Parameter names used by the library, as the options that set them.
_OPTION_NAMES = {
    "radius": "--radius",
    "deflection": "--deflection",
    "deflections": "--deflections",
    "K": "--K",
    "nodes": "--nodes",
    "method": "--method",
    "width": "--width",
    "thickness": "--thickness",
    "modulus": "--modulus",
    "exaggeration": "--exaggeration",
    "drum_radius": "--drum-radius",
    "cleat_height": "--cleat-height",
    "cleat_width": "--cleat-width",
    "cleat_position": "--cleat-position",
    "cleat_shape": "--cleat-shape",
    "patch_length": "--patch-length",
    "pressure": "--pressure",
    "foundation_modulus": "--foundation-modulus",
}


def _as_option(exc: ParameterError, profile: str | None = None) -> ParameterError:
    """The same error, naming the command-line option rather than the library parameter."""
    name = exc.name
    base, sep, rest = name.partition(" (")
    if base in _OPTION_NAMES:
        name = _OPTION_NAMES[base] + sep + rest
    elif profile is not None and (name.startswith("profile") or name.startswith(profile)):
        name = f"--profile {name}" if name.startswith(profile) else f"--profile {profile}: {name}"
    elif profile is not None and name == "data file":
        name = "--profile"
    else:
        return exc
    return ParameterError(name, exc.value, exc.valid)


def _surface_kind(args: argparse.Namespace) -> str:
    """The surface asked for: ``--surface``, or the one whose options are given (else flat)."""
    given = {
        kind: [o for o in opts if getattr(args, o) is not None]
        for kind, opts in _SURFACE_OPTIONS.items()
    }
    kinds = [k for k, opts in given.items() if opts]
    if args.surface is None:
        if len(kinds) > 1:
            dest = given[kinds[1]][0]
            raise ParameterError(
                _option(dest),
                getattr(args, dest),
                f"not mixed with {_option(given[kinds[0]][0])} (options of another surface)",
            )
        return kinds[0] if kinds else "flat"
    for kind in kinds:
        if kind != args.surface:
            dest = given[kind][0]
            raise ParameterError(
                _option(dest),
                getattr(args, dest),
                f"used only with --surface {kind}, not --surface {args.surface}",
            )
    return str(args.surface)


def _surface(args: argparse.Namespace) -> tuple[Any, dict[str, Any]]:
    """The surface from the options and its JSON description."""
    from .surfaces import Cleat, Drum, FlatRoad, Profile

    kind = _surface_kind(args)
    info: dict[str, Any] = {"type": kind}
    try:
        if kind == "flat":
            return FlatRoad(), info
        if kind == "drum":
            if args.drum_radius is None:
                raise ParameterError("--drum-radius", None, "given with --surface drum")
            info["drum_radius_m"] = args.drum_radius
            return Drum(args.drum_radius), info
        if kind == "cleat":
            for dest in ("cleat_height", "cleat_width"):
                if getattr(args, dest) is None:
                    raise ParameterError(_option(dest), None, "given with --surface cleat")
            position = 0.0 if args.cleat_position is None else args.cleat_position
            shape = "rect" if args.cleat_shape is None else args.cleat_shape
            info.update(
                cleat_height_m=args.cleat_height,
                cleat_width_m=args.cleat_width,
                cleat_position_m=position,
                cleat_shape=shape,
            )
            return Cleat(args.cleat_height, args.cleat_width, position, shape), info
        if args.profile is None:
            raise ParameterError("--profile", None, "a CSV file given with --surface profile")
        surface = Profile.from_csv(args.profile)
        info.update(profile=str(args.profile), profile_points=int(surface.x.size))
        return surface, info
    except ParameterError as exc:
        raise _as_option(exc, args.profile) from None


def _load_scale(args: argparse.Namespace) -> float | None:
    """``b E h^3/(12 a^2)`` [N] from --width with --thickness and --modulus, or with
    --foundation-modulus (``b k a/K`` by Eq. 17); None when no band dimension is given."""
    from .parameters import load_scale

    dims = {
        "width": args.width,
        "thickness": args.thickness,
        "modulus": args.modulus,
        "foundation_modulus": args.foundation_modulus,
    }
    given = [k for k, v in dims.items() if v is not None]
    if not given:
        return None
    if dims["foundation_modulus"] is not None and (
        dims["thickness"] is not None or dims["modulus"] is not None
    ):
        raise ParameterError(
            "--foundation-modulus",
            args.foundation_modulus,
            "given instead of --thickness/--modulus, not with them",
        )
    by_band = all(dims[k] is not None for k in ("width", "thickness", "modulus"))
    by_foundation = dims["width"] is not None and dims["foundation_modulus"] is not None
    if not (by_band or by_foundation):
        missing = "--width" if dims["width"] is None else "--thickness/--modulus"
        raise ParameterError(
            missing,
            None,
            "given with "
            + " and ".join(_option(k) for k in given)
            + " (for forces: --width with --thickness and --modulus, or with "
            "--foundation-modulus)",
        )
    try:
        if by_band:
            return load_scale(
                args.width, args.radius, modulus=args.modulus, thickness=args.thickness
            )
        return load_scale(
            args.width, args.radius, foundation_modulus=args.foundation_modulus, K=args.K
        )
    except ParameterError as exc:
        raise _as_option(exc) from None


def _check_plot_targets(*targets: tuple[str, str | None]) -> None:
    """Check --plot style options before any work (extension, folder, matplotlib)."""
    wanted = [(name, path) for name, path in targets if path is not None]
    if not wanted:
        return
    from .contact_plots import check_plot_path

    for name, path in wanted:
        check_plot_path(path, name)
    try:
        from .figures import _require_matplotlib

        _require_matplotlib()
    except ImportError as exc:
        raise ParameterError(wanted[0][0], wanted[0][1], f"matplotlib installed ({exc})") from None


def _solve(surface: Any, args: argparse.Namespace, deflection: float) -> Any:
    from .contact import ContactSolverError, solve_contact

    try:
        return solve_contact(
            surface, args.radius, deflection, args.K, method=args.method, nodes=args.nodes
        )
    except ParameterError as exc:
        raise _as_option(exc, args.profile) from None
    except ContactSolverError as exc:
        raise _solver_failed(exc) from None


def _or_none(value: float) -> float | None:
    return float(value) if math.isfinite(value) else None


def _solver(solution: Any) -> str:
    return {"exact": "semi-analytic", "discrete": "discrete", "report": "report"}[solution.method]


def _edge_line_load(solution: Any) -> float | None:
    """The load at each edge of a symmetric single patch (the two agree to 0.1 %), else None."""
    if solution.regime != "patch" or len(solution.line_loads) != 2:
        return None
    first, second = (p.magnitude for p in solution.line_loads)
    if abs(first - second) > 1e-3 * max(abs(first), abs(second)):
        return None
    return float(solution.edge_line_load)


def _mm_in(x: float) -> str:
    return f"{x * 1000:.2f} mm ({x / 0.0254:.4f} in)"


def cmd_contact(args: argparse.Namespace) -> None:
    import numpy as np

    from .contact_plots import describe_surface, intersection_length
    from .surfaces import surface_point

    _check_plot_targets(("--plot", args.plot))
    check_positive("--exaggeration", args.exaggeration)
    surface, info = _surface(args)
    scale = _load_scale(args)
    sol = _solve(surface, args, args.deflection)
    a, h = sol.radius, sol.deflection
    loads = sol.line_loads
    x_loads: list[float] = (
        surface_point(surface, np.array([p.theta for p in loads]), a, h)[0].tolist()
        if loads
        else []
    )
    half = None if sol.regime == "multiple" else float(sol.half_angle)
    edge = _edge_line_load(sol)
    chord = intersection_length(surface, a, h)
    payload: dict[str, Any] = {
        "method": args.method,
        "solver": _solver(sol),
        "surface": info,
        "radius_m": a,
        "deflection_m": h,
        "K": float(args.K),
        "regime": sol.regime,
        "zones_rad": [[float(s), float(e)] for s, e in sol.zones],
        "zones_road_m": [[float(s), float(e)] for s, e in sol.zones_road],
        "half_angle_rad": half,
        "patch_length_m": float(sol.patch_length),
        "geometric_length_m": chord,
        "load_parameter": float(sol.load_parameter),
        "horizontal_load_parameter": float(sol.horizontal_load_parameter),
        "edge_line_load_parameter": edge,
        "line_loads": [
            {"theta_rad": float(p.theta), "magnitude": float(p.magnitude), "x_m": float(x)}
            for p, x in zip(loads, x_loads, strict=True)
        ],
        "load_scale_N": scale,
        "load_N": None if scale is None else float(sol.load_parameter * scale),
        "horizontal_load_N": (
            None if scale is None else float(sol.horizontal_load_parameter * scale)
        ),
        "nodes": int(sol.nodes),
        "solve_seconds": float(sol.solve_seconds),
        "plot": args.plot,
    }
    solver = {
        "semi-analytic": "exact, semi-analytic",
        "discrete": f"exact, discretised on {sol.nodes} nodes",
        "report": "report criterion, Eq. 16 generalised",
    }[payload["solver"]]
    lines = [
        f"Contact on a {describe_surface(surface)} ({solver}), K = {args.K:g}",
        f"  radius               {_mm_in(a)}",
        f"  deflection           {_mm_in(h)}",
        f"  regime               {sol.regime}"
        + (f" ({len(sol.zones)} zones)" if sol.regime == "multiple" else ""),
    ]
    zones = sorted(zip(sol.zones, sol.zones_road, strict=True), key=lambda z: z[1][0])
    for (t0, t1), (x0, x1) in zones[:_ZONES_SHOWN]:
        where = (
            f"x = {x0 * 1000:.2f} mm" if t0 == t1 else f"x = {x0 * 1000:.2f} to {x1 * 1000:.2f} mm"
        )
        lines.append(
            f"  contact zone         {where} ({x0 / 0.0254:.4f} to {x1 / 0.0254:.4f} in), "
            f"theta = {t0:.5f} to {t1:.5f} rad"
        )
    if len(zones) > _ZONES_SHOWN:
        lines.append(f"  ({len(zones) - _ZONES_SHOWN} more zones; --json lists them all)")
    if half is not None:
        lines.append(f"  half-angle           {half:.6f} rad")
    lines += [
        f"  patch length         {_mm_in(sol.patch_length)}",
        f"  geometric chord      {_mm_in(chord)} (undeformed band into the surface)",
        f"  load parameter F     {sol.load_parameter:.6g}",
        f"  horizontal F         {sol.horizontal_load_parameter:.6g} (positive forward)",
    ]
    if edge is not None:
        lines.append(f"  edge line load       {edge:.6g} at each edge")
    for p, x in list(zip(loads, x_loads, strict=True))[:_ZONES_SHOWN]:
        lines.append(
            f"  line load            {p.magnitude:.6g} at theta = {p.theta:.5f} rad, "
            f"x = {x * 1000:.2f} mm ({x / 0.0254:.4f} in)"
        )
    if len(loads) > _ZONES_SHOWN:
        lines.append(f"  ({len(loads) - _ZONES_SHOWN} more line loads; --json lists them all)")
    if not loads and sol.method == "report":
        lines.append("  line loads           none (the report criterion has none)")
    if scale is not None:
        w, wh = payload["load_N"], payload["horizontal_load_N"]
        lines.append(
            f"  load W               {w:.6g} N ({w / 4.4482216152605:.5g} lbf), "
            f"horizontal {wh:.6g} N; load scale b E h^3/(12 a^2) = {scale:.6g} N"
        )
    lines.append(
        f"  solved in            {sol.solve_seconds * 1000:.2f} ms"
        + (f" on {sol.nodes} nodes" if sol.nodes else "")
    )
    if args.plot is not None:
        from .contact_plots import contact_figure, save_figure

        save_figure(
            contact_figure(sol, surface, exaggeration=args.exaggeration), args.plot, "--plot"
        )
        lines.append(f"wrote {args.plot}")
    _emit(payload, args.json, lines)


def _deflections(args: argparse.Namespace) -> Any:
    import numpy as np

    if args.deflections is not None:
        if args.points is not None:
            raise ParameterError("--points", args.points, "used only with --max-deflection")
        values = [v for group in args.deflections for v in group]
        if not values:
            raise ParameterError("--deflections", "", "a comma-separated list such as 5mm,10mm")
        return np.array(values)
    points = 51 if args.points is None else args.points
    if points < 2:
        raise ParameterError("--points", points, ">= 2")
    if not args.max_deflection > 0.0:
        raise ParameterError("--max-deflection", args.max_deflection, "> 0")
    return np.linspace(0.0, args.max_deflection, points)


def _length_list(text: str) -> list[float]:
    from .units import to_si

    try:
        return [to_si(item, "length", "--deflections") for item in text.split(",") if item.strip()]
    except ParameterError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def cmd_load_deflection(args: argparse.Namespace) -> None:
    import numpy as np

    from .contact import ContactSolverError
    from .contact_plots import describe_surface, intersection_length
    from .loaddeflection import load_deflection
    from .tables import write_table

    _check_plot_targets(("--plot", args.plot), ("--patch-plot", args.patch_plot))
    if not str(args.out).lower().endswith(".csv"):
        raise ParameterError("--out", args.out, "a file name ending in .csv")
    if not Path(args.out).resolve().parent.is_dir():
        raise ParameterError("--out", args.out, "in an existing folder")
    surface, info = _surface(args)
    scale = _load_scale(args)
    h = _deflections(args)
    try:
        curve = load_deflection(h, args.radius, args.K, surface, args.method, args.nodes)
        chord = np.array([intersection_length(surface, args.radius, float(x)) for x in h])
    except ParameterError as exc:
        raise _as_option(exc, args.profile) from None
    except ContactSolverError as exc:
        raise _solver_failed(exc) from None
    columns: dict[str, tuple[str, Any]] = {"deflection": ("mm", curve.deflection)}
    columns["load_parameter"] = ("-", curve.load_parameter)
    if scale is not None:
        columns["load"] = ("N", curve.load(scale))
        columns["stiffness"] = ("N/m", curve.stiffness(scale))
    else:
        columns["stiffness_parameter"] = ("1/m", curve.stiffness_parameter)
    columns["patch_length"] = ("mm", curve.patch_length)
    columns["geometric_length"] = ("mm", chord)
    columns["regime_code"] = ("-", [REGIME_CODES[r] for r in curve.regime])
    if h.size < 2:  # no slope from one point: leave the column out rather than write NaN
        columns.pop("stiffness", None)
        columns.pop("stiffness_parameter", None)
    out = write_table(args.out, columns)  # the data first: a failing plot leaves it intact
    plots = []
    if args.plot is not None:
        from .contact_plots import load_deflection_figure, save_figure

        fig = load_deflection_figure(curve, load_scale=scale, surface=surface)
        plots.append(save_figure(fig, args.plot, "--plot"))
    if args.patch_plot is not None:
        from .contact_plots import patch_length_figure, save_figure

        try:
            fig = patch_length_figure(
                h,
                args.radius,
                args.K,
                surface,
                nodes=args.nodes,
                exact=curve if args.method == "exact" else None,
            )
        except ContactSolverError as exc:
            raise _solver_failed(exc) from None
        plots.append(save_figure(fig, args.patch_plot, "--patch-plot"))
    payload: dict[str, Any] = {
        "method": args.method,
        "surface": info,
        "radius_m": curve.radius,
        "K": curve.K,
        "points": int(h.size),
        "out": str(out),
        "plots": [str(p) for p in plots],
        "deflection_m": curve.deflection.tolist(),
        "load_parameter": curve.load_parameter.tolist(),
        "stiffness_parameter_per_m": [_or_none(v) for v in curve.stiffness_parameter],
        "patch_length_m": curve.patch_length.tolist(),
        "geometric_length_m": chord.tolist(),
        "regime": list(curve.regime),
        "regime_codes": REGIME_CODES,
        "load_scale_N": scale,
        "load_N": None if scale is None else curve.load(scale).tolist(),
        "stiffness_N_per_m": (
            None if scale is None else [_or_none(v) for v in curve.stiffness(scale)]
        ),
    }
    lines = [
        f"Load against deflection on a {describe_surface(surface)} ({args.method}), "
        f"K = {args.K:g}, radius {_mm_in(curve.radius)}",
        f"  {h.size} deflections from {_mm_in(float(h[0]))} to {_mm_in(float(h[-1]))}",
    ]
    load_head = "load [N]" if scale is not None else "F [-]"
    lines.append(f"  {'H [mm]':>9} {load_head:>12} {'patch [mm]':>11}  regime")
    shown = range(h.size) if h.size <= 12 else np.unique(np.linspace(0, h.size - 1, 11).round())
    for i in (int(j) for j in shown):
        value = curve.load(scale)[i] if scale is not None else curve.load_parameter[i]
        lines.append(
            f"  {h[i] * 1000:9.3f} {value:12.6g} {curve.patch_length[i] * 1000:11.3f}  "
            f"{curve.regime[i]}"
        )
    if h.size > 12:
        lines.append(f"  ({h.size - 11} more rows in the file)")
    lines.append(f"wrote {out}")
    lines += [f"wrote {p}" for p in plots]
    _emit(payload, args.json, lines)


# ----------------------------------------------------------------------------- parser


def build_parser() -> argparse.ArgumentParser:
    """The ``tireshell`` argument parser."""
    from . import __version__

    parser = _Parser(
        prog="tireshell",
        description="Pneumatic tire mechanics from the cylindrical-shell analog. Quantities take "
        "units (14.4in, 366mm, 24psi, 165kPa); a bare number is SI.",
    )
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
    p.add_argument(
        "--method",
        choices=("report", "exact"),
        default="report",
        help="report: the Eq. (16) criterion (default); exact: the exact contact solution",
    )

    p = command(
        "calibrate-load",
        "Fit the load scale b E h^3/(12 a^2) (and K) to measured load against deflection",
        cmd_calibrate_load,
    )
    p.add_argument("--radius", required=True, type=_quantity(length, "--radius"))
    p.add_argument(
        "--data",
        required=True,
        help="CSV with columns 'deflection [unit]' and 'load [unit]' (e.g. lbf)",
    )
    p.add_argument("--K", type=_number("--K"), help="foundation ratio; fitted when omitted")
    p.add_argument(
        "--width", type=_quantity(length, "--width"), help="band width b: also report E h^3 and k"
    )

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

    p = command(
        "contact",
        "Exact contact of the band with a surface: regime, zones, line loads, load",
        cmd_contact,
    )
    _contact_options(p, with_deflection=True)
    p.add_argument("--plot", help="write a figure (pressure and deformed band); .png, .svg, .pdf")
    p.add_argument(
        "--exaggeration",
        type=_number("--exaggeration"),
        default=1.0,
        help="magnify radial departures from the undeformed circle in the plot (default 1)",
    )

    p = command(
        "load-deflection",
        "Load, stiffness and patch length against deflection (exact contact)",
        cmd_load_deflection,
    )
    _contact_options(p, with_deflection=False)
    group = p.add_mutually_exclusive_group(required=True)
    group.add_argument(
        "--max-deflection",
        type=_quantity(length, "--max-deflection"),
        help="deflections 0 .. H in --points equal steps",
    )
    group.add_argument(
        "--deflections",
        type=_length_list,
        nargs="+",
        help="deflections, comma- or space-separated, e.g. 5mm,10mm,0.75in",
    )
    p.add_argument("--points", type=int, help="number of deflections with --max-deflection (51)")
    p.add_argument(
        "--out",
        required=True,
        help="CSV to write, units in the header; regime_code 0 none, 1 point, 2 patch, 3 multiple",
    )
    p.add_argument("--plot", help="write load and stiffness against deflection; .png, .svg, .pdf")
    p.add_argument(
        "--patch-plot",
        help="write patch length against deflection: exact, report criterion, geometric",
    )

    p = command("figures", "Write the report's Figs. 5, 7 and 8 (PNG and SVG)", cmd_figures)
    p.add_argument("--out", default=DEFAULT_OUT, help="output folder")

    p = command(
        "reproduce", "Recompute the report's results and figures (the main job)", cmd_reproduce
    )
    p.add_argument("--out", default=DEFAULT_OUT, help=f"figure folder (default {DEFAULT_OUT})")
    return parser


def _contact_options(p: argparse.ArgumentParser, with_deflection: bool) -> None:
    """Options shared by ``contact`` and ``load-deflection``."""
    length, pressure = "length", "pressure"
    p.add_argument("--radius", required=True, type=_quantity(length, "--radius"))
    if with_deflection:
        p.add_argument("--deflection", required=True, type=_quantity(length, "--deflection"))
    p.add_argument("--K", required=True, type=_number("--K"), help="kbar/alpha^2, Eq. (17)")
    p.add_argument(
        "--surface",
        choices=SURFACES,
        help="default: the one whose options are given, else flat",
    )
    p.add_argument(
        "--drum-radius", type=_quantity(length, "--drum-radius"), help="test wheel under the tire"
    )
    p.add_argument(
        "--cleat-height", type=_quantity(length, "--cleat-height"), help="bar across the road"
    )
    p.add_argument("--cleat-width", type=_quantity(length, "--cleat-width"), help="its width")
    p.add_argument(
        "--cleat-position",
        type=_quantity(length, "--cleat-position"),
        help="centre of the cleat ahead of the axle (default 0)",
    )
    p.add_argument("--cleat-shape", choices=("rect", "round"), help="default rect")
    p.add_argument("--profile", help="CSV with columns 'x [unit]' and 'elevation [unit]'")
    p.add_argument(
        "--method",
        choices=("exact", "report", "discrete"),
        default="exact",
        help="exact: semi-analytic on flat road and drum, discretised otherwise (default)",
    )
    p.add_argument("--nodes", type=int, help="grid of the discretised solution (default 4096)")
    p.add_argument("--width", type=_quantity(length, "--width"), help="band width b, for forces")
    p.add_argument("--thickness", type=_quantity(length, "--thickness"), help="band thickness h")
    p.add_argument("--modulus", type=_quantity(pressure, "--modulus"), help="Young's modulus E")
    p.add_argument(
        "--foundation-modulus",
        type=_quantity(pressure, "--foundation-modulus"),
        help="foundation modulus k [pressure per unit w/a], instead of --thickness/--modulus",
    )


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
        with warnings.catch_warnings():
            # overflow in extreme inputs shows as a non-finite result, which _emit reports
            warnings.simplefilter("ignore", RuntimeWarning)
            args.func(args)
    except ParameterError as exc:
        print(f"tireshell {args.command}: error: {_as_option(exc)}", file=sys.stderr)
        return 2
    except (OSError, _CommandError) as exc:
        print(f"tireshell {args.command}: error: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
