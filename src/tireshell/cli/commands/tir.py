"""``tireshell tir``: read an MF-Tyre/MF-Swift property file, print it in SI with what it says
about the structure at the nominal load."""

from __future__ import annotations

import argparse
from typing import Any

from ...io.tir import TirFile, find_tir, read_tir, shipped_files
from ...io.tir_model import nominal_quantities
from ...io.units import from_si
from ..options import Parser
from ..output import Output, Row, Text

__all__ = ["HELP", "configure", "run"]

HELP = "Read a .tir property file (MF-Tyre/MF-Swift): its sections in SI and its nominal quantities"


def configure(p: Parser) -> None:
    """Add the argument of ``tireshell tir``: the file.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    p.add_argument(
        "file",
        help=f"a .tir file, or a shipped one by name: {', '.join(sorted(shipped_files()))}",
    )


def run(args: argparse.Namespace) -> Output:
    """The file's sections and tables in SI and its quantities at ``FNOMIN``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments: ``file``.

    Returns
    -------
    Output
        ``file``, ``units`` (as read), ``sections`` (SI; a table section as column lists, or
        ``rows`` when its columns have no names), ``derived`` (see
        :func:`tireshell.io.tir_model.nominal_quantities`) and ``unconverted``.

    Raises
    ------
    ParameterError
        If the file cannot be found, read or evaluated.
    """
    path = find_tir(args.file)
    tir = read_tir(path)
    derived = nominal_quantities(tir)
    payload: dict[str, Any] = {
        "file": str(path),
        "units": tir.units,
        "sections": _sections(tir),
        "derived": derived,
        "unconverted": [f"{s}.{k}" for s, k in tir.unconverted],
    }
    flat = {k: v for k, v in derived.items() if k != "notes"}
    stiffness = derived["vertical_stiffness_N_m"]
    rows: list[Row | Text] = [
        Row("nominal load FNOMIN", "nominal_load_N"),
        Text(
            "vertical stiffness at FNOMIN",
            f"{stiffness:.6g} N/m ({from_si(stiffness, 'lbf/in'):.5g} lbf/in)",
        ),
        Row("deflection at FNOMIN (MF)", "deflection_at_nominal_load_m"),
        Row("deflection at FNOMIN (table)", "curve_deflection_at_nominal_load_m"),
        Row("contact length 2a", "contact_length_at_nominal_load_m"),
        Row("contact width 2b", "contact_width_at_nominal_load_m"),
    ]
    out = Output(flat, f"{path.name}: {len(tir.sections)} sections, {len(tir.tables)} tables", rows)
    out.notes.extend(f"  note: {n}" for n in derived["notes"])
    out.payload = payload if args.json else flat
    return out


def _sections(tir: TirFile) -> dict[str, Any]:
    sections: dict[str, Any] = {name: dict(entries) for name, entries in tir.sections.items()}
    for name, table in tir.tables.items():
        if table.columns:
            sections[name] = {c: table.rows[:, i].tolist() for i, c in enumerate(table.columns)}
        else:
            sections[name] = {"rows": table.rows.tolist()}
    return sections
