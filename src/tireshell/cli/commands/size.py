"""``tireshell size``: a tire size designation read into dimensions, load and speed ratings."""

from __future__ import annotations

import argparse

from ...io.sizes import parse_size
from ..options import Parser
from ..output import Output, Row, Text

__all__ = ["HELP", "configure", "run"]

HELP = "Read a tire size designation (205/55R16 91V, 8.00-14, 31x10.50R15, H44.5x16.5-21, 49x17)"


def configure(p: Parser) -> None:
    """Add the argument of ``tireshell size``: the designation.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    p.add_argument(
        "size",
        help='the designation, quoted when it has spaces ("205/55R16 91V", "LT245/75R16 '
        '120/116S", "235/45ZR18", "8.00-14", "31x10.50R15 109Q", "H44.5x16.5-21", "49x17")',
    )


def run(args: argparse.Namespace) -> Output:
    """The dimensions and ratings of the designation ``args.size``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments: ``size``, the designation.

    Returns
    -------
    Output
        :meth:`~tireshell.io.sizes.TireSize.to_dict`: ``family``, ``section_width_m``,
        ``aspect_ratio``, ``rim_diameter_m``, ``overall_diameter_m``, ``construction``,
        ``load_index``, ``max_load_kg``, ``speed_symbol``, ``max_speed_km_h``,
        ``assumptions`` and the rest; the text lists the conventions used after the values.

    Raises
    ------
    ParameterError
        If the designation does not read, naming the part that does not.
    """
    size = parse_size(args.size)
    payload = size.to_dict()
    notes = [f"  assumed: {a}" for a in size.assumptions]
    return Output(
        payload,
        f"Tire size {' '.join(size.text.split())}: {size.family} designation, {size.construction}",
        [
            Row("section width", "section_width_m"),
            Row("aspect ratio", "aspect_ratio"),
            Row("section height", "section_height_m"),
            Row("rim diameter", "rim_diameter_m"),
            Row("overall diameter", "overall_diameter_m"),
            Row("overall radius", "overall_radius_m"),
            Row("service type", "service_type"),
            Row("load index", "load_index"),
            Row("max load", "max_load_kg"),
            Row("load index, dual", "load_index_dual"),
            Row("max load, dual", "max_load_dual_kg"),
            Row("speed symbol", "speed_symbol"),
            Row("max speed", "max_speed_km_h"),
            *([Text("markings", ", ".join(size.markings))] if size.markings else []),
        ],
        notes,
    )
