"""``tireshell stress``: running-band stresses and the critical inflation pressure."""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from ...band.geometry import theta0_from_deflection
from ...band.groups import check_thin
from ...common.records import plain
from ...report.stresses import (
    critical_pressure,
    inflation_stress,
    max_critical_pressure_parameter,
    outer_fibre_bending_stress,
    tension_margin,
)
from ..options import Parser, add_radius, length, pressure
from ..output import Output, Row, format_value

__all__ = ["HELP", "arrays", "configure", "run"]

HELP = "Running-band stresses and critical inflation pressure, Eqs. (18)-(25)"


def configure(p: Parser) -> None:
    """Add the options of ``tireshell stress``: the band, ``--deflection`` and ``--pressure``.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    add_radius(p)
    p.add_argument(
        "--thickness", required=True, type=length("--thickness"), help="running-band thickness h"
    )
    p.add_argument(
        "--modulus",
        required=True,
        type=pressure("--modulus"),
        help="Young's modulus E of the running band",
    )
    p.add_argument(
        "--deflection",
        required=True,
        type=length("--deflection"),
        help="deflection H of the tire at the axle",
    )
    p.add_argument("--pressure", type=pressure("--pressure"), help="inflation pressure (gauge)")


def arrays(args: argparse.Namespace) -> dict[str, Any]:
    """The payload of :func:`run` element-wise, for options given as arrays (a study's grid).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options (SI); each of ``radius``, ``thickness``, ``modulus``,
        ``deflection`` and ``pressure`` (or None) may be an array, broadcast together.

    Returns
    -------
    dict
        The keys of :func:`run`, each a float or an array.

    Raises
    ------
    ParameterError
        If an input is out of range (any element).
    """
    t0 = theta0_from_deflection(args.radius, args.deflection)  # checks both
    a = np.asarray(args.radius, dtype=float)
    check_thin(a, np.asarray(args.thickness))
    dims = (a, args.thickness, args.modulus)
    payload: dict[str, Any] = {
        "radius_m": a,
        "thickness_m": args.thickness,
        "modulus_Pa": args.modulus,
        "deflection_m": args.deflection,
        "theta0_rad": t0,
        "critical_pressure_parameter": max_critical_pressure_parameter(t0),
        "critical_pressure_Pa": critical_pressure(*dims, t0),
        "max_compressive_bending_stress_Pa": outer_fibre_bending_stress(*dims, t0, t0),
    }
    if args.pressure is not None:
        margin = tension_margin(*dims, args.pressure, t0)
        payload["pressure_Pa"] = args.pressure
        payload["inflation_stress_Pa"] = inflation_stress(a, args.thickness, args.pressure)
        payload["tension_margin_Pa"] = margin
        payload["in_tension"] = np.asarray(margin) >= 0.0
    return payload


def run(args: argparse.Namespace) -> Output:
    """Running-band stresses and the critical inflation pressure for the options given.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options: ``radius``, ``thickness``, ``deflection`` [m], ``modulus`` [Pa]
        and ``pressure`` [Pa] or None.

    Returns
    -------
    Output
        ``theta0_rad`` [rad], ``critical_pressure_parameter`` [-], ``critical_pressure_Pa``
        and ``max_compressive_bending_stress_Pa`` [Pa]; with ``--pressure`` also
        ``inflation_stress_Pa`` and ``tension_margin_Pa`` [Pa] and ``in_tension``.

    Raises
    ------
    ParameterError
        If an input is out of range.
    """
    payload = plain(arrays(args))
    rows: list[Row | str] = [
        Row("critical pressure parameter p a^2/(E h^2) (Eq. 25)", "critical_pressure_parameter"),
        Row("critical inflation pressure", "critical_pressure_Pa"),
        Row(
            "outer-fibre bending stress at the patch end (Eq. 22)",
            "max_compressive_bending_stress_Pa",
        ),
    ]
    if args.pressure is not None:
        rows += [
            Row("inflation stress (Eq. 18)", "inflation_stress_Pa"),
            Row("tension margin (Eq. 23)", "tension_margin_Pa"),
            "band in tension" if payload["in_tension"] else "outer fibre in COMPRESSION",
        ]
    return Output(
        payload,
        lambda: (
            "Running-band stresses (Eqs. 18-25) at deflection "
            + format_value("deflection_m", args.deflection)
        ),
        rows,
    )
