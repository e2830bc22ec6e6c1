"""The ``tireshell`` argument parser, assembled from the command modules."""

from __future__ import annotations

from types import ModuleType

from .commands import (
    calibrate,
    calibrate_load,
    contact,
    export_tir,
    figures,
    fit,
    load_deflection,
    modes,
    patch,
    reproduce,
    response,
    rolling,
    size,
    stress,
    tir,
    transient,
    validate,
)
from .options import Parser
from .tire_options import add_tire_option

__all__ = ["COMMANDS", "build_parser"]

#: Command name -> its module (``configure``, ``run``, ``HELP``, optional ``ALIASES``).
COMMANDS: dict[str, ModuleType] = {
    "patch": patch,
    "calibrate": calibrate,
    "calibrate-load": calibrate_load,
    "stress": stress,
    "contact": contact,
    "load-deflection": load_deflection,
    "export-tir": export_tir,
    "modes": modes,
    "rolling": rolling,
    "transient": transient,
    "response": response,
    "fit": fit,
    "figures": figures,
    "reproduce": reproduce,
    "size": size,
    "tir": tir,
    "validate": validate,
}


def build_parser() -> tuple[Parser, dict[str, Parser]]:
    """The parser and each command's subparser (whose ``options`` name the options).

    Returns
    -------
    parser : Parser
        The ``tireshell`` parser, one subcommand per entry of :data:`COMMANDS`.
    subparsers : dict of str to Parser
        Command name -> its subparser.
    """
    from .. import __version__

    parser = Parser(
        prog="tireshell",
        description="Pneumatic tire mechanics from the cylindrical-shell analog. Quantities take "
        "units (14.4in, 366mm, 24psi, 165kPa); a bare number is SI.",
    )
    parser.add_argument("--version", action="version", version=f"tireshell {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
    subparsers: dict[str, Parser] = {}
    for name, module in COMMANDS.items():
        p = sub.add_parser(name, help=module.HELP, description=module.HELP)
        p.add_argument("--json", action="store_true", help="print one JSON object (SI units)")
        module.configure(p)
        add_tire_option(p)
        subparsers[name] = p
    return parser, subparsers
