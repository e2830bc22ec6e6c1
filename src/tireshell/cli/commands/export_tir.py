"""``tireshell export-tir``: the MF-Tyre/MF-Swift parameters of a tire file's band, as a .tir."""

from __future__ import annotations

import argparse
from typing import Any

from ...common.errors import ParameterError
from ...io.files import check_target
from ...io.tir import find_tir, read_tir, write_tir
from ...io.tir_band import tire_to_tir
from ...io.tir_model import nominal_quantities
from ...io.tirefile import read_tire
from ..options import Parser, force
from ..output import Output, Row, Text

__all__ = ["HELP", "configure", "run"]

HELP = "Write a tire file's band as MF-Tyre/MF-Swift parameters (.tir), or merge them into one"


def configure(p: Parser) -> None:
    """Add the options of ``tireshell export-tir``.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    p.add_argument("--tire", dest="source", required=True, help="the tire file (.toml)")
    p.add_argument("--out", required=True, help="the property file to write (.tir)")
    p.add_argument(
        "--merge-into",
        help="an existing .tir (or a shipped one by name) whose other sections are kept",
    )
    p.add_argument(
        "--nominal-load",
        type=force("--nominal-load"),
        help="FNOMIN (default the --merge-into file's, or the nominal load of a fitted tire file)",
    )


def run(args: argparse.Namespace) -> Output:
    """Write the ``[DIMENSION]``, ``[VERTICAL]``, ``[CONTACT_PATCH]`` (and, with the band's
    dimensions and density, ``[INERTIA]`` and ``[STRUCTURAL]``) parameters.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options.

    Returns
    -------
    Output
        ``out``, the ``sections`` written (SI) and ``check``: the MF formulas evaluated with
        the parameters written, at ``FNOMIN`` (stiffness, deflection, contact length).

    Raises
    ------
    ParameterError
        For a bad file name, a tire file without radius or load scale, or no nominal load.
    """
    if not str(args.out).lower().endswith(".tir"):
        raise ParameterError("--out", args.out, "a file name ending in .tir")
    check_target(args.out, "--out")
    tire = read_tire(args.source)
    base = None if args.merge_into is None else read_tir(find_tir(args.merge_into))
    load = args.nominal_load
    if load is None and base is not None and isinstance(base.value("FNOMIN"), float):
        load = float(base.value("FNOMIN"))
    if load is None and isinstance(tire.fit.get("nominal_load_N"), int | float):
        load = float(tire.fit["nominal_load_N"])  # the load the fit reported the band at
    if load is None:
        raise ParameterError(
            "--nominal-load",
            None,
            "given (or a --merge-into file with FNOMIN, or a tire file from tireshell fit)",
        )
    tir = tire_to_tir(tire, load, base)
    write_tir(tir, args.out, "--out")
    check = nominal_quantities(tir)  # the file is in place once the command has succeeded
    written = {s: dict(tir.sections[s]) for s in _WRITTEN if s in tir.sections}
    payload: dict[str, Any] = {
        "out": str(args.out),
        "sections": written,
        "check": {k: v for k, v in check.items() if not isinstance(v, list | dict)},
    }
    return Output(payload, f"Wrote {args.out} from {args.source}", _rows(payload))


_WRITTEN = ("DIMENSION", "VERTICAL", "CONTACT_PATCH", "INERTIA", "STRUCTURAL")


def _rows(payload: dict[str, Any]) -> list[Row | Text | str]:
    rows: list[Row | Text | str] = []
    for section, entries in payload["sections"].items():
        text = ", ".join(f"{k} = {v:.6g}" for k, v in entries.items() if isinstance(v, float))
        rows.append(Text(f"[{section}]", text))
    check = payload["check"]
    labels = {
        "vertical_stiffness_N_m": "stiffness at FNOMIN",
        "deflection_at_nominal_load_m": "deflection at FNOMIN",
        "contact_length_at_nominal_load_m": "contact length 2a",
    }
    for key, label in labels.items():
        if check.get(key) is not None:
            payload[f"check_{key}"] = check[key]
            rows.append(Row(f"MF with these: {label}", f"check_{key}"))
    return rows
