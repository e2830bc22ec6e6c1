"""``tireshell patch``: patch end and length on a flat road by the report's Eq. (16)."""

from __future__ import annotations

import argparse
from typing import Any

from ...common.checks import check_deflection, check_positive
from ...common.records import plain
from ...report.criterion import report_patch_end
from ..options import Parser, add_K, add_radius, length
from ..output import Output, Row, format_value

__all__ = ["HELP", "arrays", "configure", "run"]

HELP = "Patch end and length on a flat road by the report's Eq. (16)"


def configure(p: Parser) -> None:
    """Add the options of ``tireshell patch``: ``--radius``, ``--deflection``, ``--K``.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    add_radius(p)
    p.add_argument(
        "--deflection",
        required=True,
        type=length("--deflection"),
        help="deflection H of the tire at the axle",
    )
    add_K(p)


def arrays(args: argparse.Namespace) -> dict[str, Any]:
    """The payload of :func:`run` element-wise, for options given as arrays (a study's grid).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options; ``radius``, ``deflection`` [m] and ``K`` [-] may be arrays that
        broadcast against each other.

    Returns
    -------
    dict
        The keys of :func:`run`, each a float or an array.

    Raises
    ------
    ParameterError
        If an input is out of range (any element).
    """
    a = check_positive("radius", args.radius)
    h = check_deflection("deflection", args.deflection, a)
    end = report_patch_end(h / a, args.K)
    payload = end.fields(a)
    payload["deflection_m"] = h  # as given, not recomputed from the ratio
    return payload


def run(args: argparse.Namespace) -> Output:
    """The Eq. (16) patch end and length for ``--radius``, ``--deflection`` and ``--K``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options: ``radius``, ``deflection`` [m] and ``K`` [-].

    Returns
    -------
    Output
        ``theta0_rad`` and ``half_angle_rad`` [rad], ``patch_length_m``,
        ``geometric_length_m``, ``min_deflection_m`` and ``deflection_m`` [m].

    Raises
    ------
    ParameterError
        If an input is out of range.
    """
    payload = plain(arrays(args))
    out = Output(
        payload,
        lambda: (
            f"Eq. (16) patch end, K = {args.K:g}, radius "
            + format_value("radius_m", payload["radius_m"])
        ),
        [
            Row("deflection", "deflection_m"),
            Row("theta0 (Eq. 14)", "theta0_rad"),
            Row("patch half-angle", "half_angle_rad"),
            Row("patch length", "patch_length_m"),
            Row("geometric chord", "geometric_length_m"),
            Row("threshold 7a/(K+8)", "min_deflection_m"),
        ],
    )
    if not payload["has_patch"]:
        out.notes.append(
            "  no patch: the deflection is at or below the threshold, where Eq. (16) has "
            "no root (the band touches the road at a point)"
        )
    return out
