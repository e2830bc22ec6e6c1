"""``tireshell contact``: exact contact of the band with a surface."""

from __future__ import annotations

import argparse

from ...common.checks import check_positive
from ...contact.solve import solve_contact
from ...plots.contact import describe_surface, solver_name
from ..contact_options import (
    INFLATION,
    TREAD,
    add_contact_options,
    add_inflation_options,
    add_tread_options,
    check_plot_targets,
    load_scale_from,
    pressure_scale_from,
    solver_errors,
    tension_group_from,
    tread_compliance_from,
)
from ..options import Parser, group_errors, number, surface_from
from ..output import Output, Row, Text
from ..progress import progress_bar

__all__ = ["HELP", "configure", "run"]

HELP = "Exact contact of the band with a surface: regime, zones, line loads, load"
_SHOWN = 8  # zones and line loads listed in the text


def configure(p: Parser) -> None:
    """Add the options of ``tireshell contact``: the contact options and the plot.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    add_contact_options(p, with_deflection=True)
    add_inflation_options(p)
    add_tread_options(p)
    p.add_argument("--plot", help="write a figure (pressure and deformed band); .png, .svg, .pdf")
    p.add_argument(
        "--exaggeration",
        type=number("--exaggeration"),
        default=1.0,
        help="magnify radial departures from the undeformed circle in the plot (default 1)",
    )


def run(args: argparse.Namespace) -> Output:
    """Solve the contact problem for the options given, and draw it with ``--plot``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options: ``radius``, ``deflection`` [m], ``K`` [-], the surface and band
        options, ``tension_group`` [-] or ``pressure`` [Pa], ``tread_compliance`` [-] or
        ``tread_stiffness`` [Pa/m], ``method``, ``nodes``, ``plot``
        (a figure path or None) and ``exaggeration`` [-].

    Returns
    -------
    Output
        The solution (:meth:`~tireshell.contact.solution.ContactSolution.to_dict`: regime,
        zones, line loads, load parameters [-], lengths [m], forces [N] when the band options
        give a load scale), ``peak_pressure_Pa`` (the largest distributed pressure [Pa] when
        ``--thickness`` and ``--modulus``, or ``--foundation-modulus``, are given; None
        otherwise) with the method, solver, surface and plot path.

    Raises
    ------
    ParameterError
        If an input or the plot path is bad.
    CommandError
        If the contact solver fails.
    """
    check_plot_targets(("--plot", args.plot))
    check_positive("exaggeration", args.exaggeration)
    surface, info = surface_from(args)
    scale = load_scale_from(args)
    per_q = pressure_scale_from(args)
    tension = tension_group_from(args)
    tread = tread_compliance_from(args)
    with (
        group_errors(args, INFLATION),
        group_errors(args, TREAD),
        solver_errors(args.profile),
        progress_bar("contact") as update,
    ):
        sol = solve_contact(
            args.radius,
            args.deflection,
            args.K,
            surface,
            method=args.method,
            nodes=args.nodes,
            progress=update,
            S=tension,
            tread_compliance=tread,
        )
    payload = sol.to_dict(scale)
    # p = q E h^3/(12 a^3): Eq. (12)'s q = pbar/alpha^2 with pbar = p a/(E h) (Eq. 11)
    payload["peak_pressure_Pa"] = None if per_q is None else sol.peak_pressure * per_q
    payload.update(method=args.method, solver=_solver(sol.method), surface=info, plot=args.plot)
    rows: list[Row | Text | str] = [
        Row("radius", "radius_m"),
        Row("deflection", "deflection_m"),
        *([Row("tension group S", "tension_group_S")] if tension else []),
        *([Row("tread compliance c", "tread_compliance_c")] if tread else []),
        Text(
            "regime",
            sol.regime + (f" ({len(sol.zones)} zones)" if sol.regime == "multiple" else ""),
        ),
    ]
    for (t0, t1), (x0, x1) in list(zip(sol.zones, sol.zones_road, strict=True))[:_SHOWN]:
        where = (
            f"x = {x0 * 1000:.2f} mm" if t0 == t1 else f"x = {x0 * 1000:.2f} to {x1 * 1000:.2f} mm"
        )
        rows.append(Text("contact zone", f"{where}, theta = {t0:.5f} to {t1:.5f} rad"))
    if len(sol.zones) > _SHOWN:
        rows.append(f"({len(sol.zones) - _SHOWN} more zones; --json lists them all)")
    rows += [
        Row("half-angle", "half_angle_rad"),
        Row("patch length", "patch_length_m"),
        Row("geometric chord", "geometric_length_m"),
        Row("load parameter F", "load_parameter"),
        Row("horizontal F (positive forward)", "horizontal_load_parameter"),
        Row("edge line load (each edge)", "edge_line_load_parameter"),
        Row("point load", "point_load_parameter"),
        Row("peak pressure q (line loads apart)", "peak_pressure_parameter"),
        Row("peak pressure", "peak_pressure_Pa"),
    ]
    for p in payload["line_loads"][:_SHOWN]:
        rows.append(
            Text(
                "line load",
                f"{p['magnitude']:.6g} at theta = {p['theta_rad']:.5f} rad, "
                f"x = {p['x_m'] * 1000:.2f} mm",
            )
        )
    if len(sol.line_loads) > _SHOWN:
        rows.append(f"({len(sol.line_loads) - _SHOWN} more line loads; --json lists them all)")
    if not sol.line_loads and sol.method == "report" and sol.regime != "none":
        rows.append(Text("line loads", "none (the report criterion has none)"))
    rows += [
        Row("load W", "load_N"),
        Row("horizontal force", "horizontal_load_N"),
        Row("load scale b E h^3/(12 a^2)", "load_scale_N"),
        Row("solved in", "solve_seconds"),
    ]
    out = Output(
        payload,
        f"Contact on a {describe_surface(surface)} ({solver_name(sol)}), K = {args.K:g}",
        rows,
    )
    if args.plot is not None:
        from ...plots.base import save_figure
        from ...plots.contact import contact_figure

        fig = contact_figure(sol, surface, exaggeration=args.exaggeration)
        save_figure(fig, args.plot, "--plot")
        out.notes.append(f"wrote {args.plot}")
    return out


def _solver(method: str) -> str:
    return {"exact": "semi-analytic", "discrete": "discrete", "report": "report"}[method]
