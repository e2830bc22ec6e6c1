"""The ``tireshell`` argument parser, assembled from the command modules."""

from __future__ import annotations

from collections.abc import Mapping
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


def build_parser(
    raise_usage_errors: bool = False, commands: Mapping[str, ModuleType] | None = None
) -> tuple[Parser, dict[str, Parser]]:
    """The parser and each command's subparser (whose ``options`` name the options).

    Parameters
    ----------
    raise_usage_errors : bool
        If True, a usage error raises :class:`~tireshell.cli.options.UsageError` instead of
        exiting with status 2.
    commands : mapping of str to module, optional
        Command name -> its module; default :data:`COMMANDS` (the console script adds the
        study commands, which run these).

    Returns
    -------
    parser : Parser
        The ``tireshell`` parser, one subcommand per command.
    subparsers : dict of str to Parser
        Command name -> its subparser.
    """
    from .. import __version__

    parser = Parser(
        raise_usage_errors=raise_usage_errors,
        prog="tireshell",
        description="Pneumatic tire mechanics from the cylindrical-shell analog. Quantities take "
        "units (14.4in, 366mm, 24psi, 165kPa); a bare number is SI.",
    )
    parser.add_argument("--version", action="version", version=f"tireshell {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
    subparsers: dict[str, Parser] = {}
    for name, module in (COMMANDS if commands is None else commands).items():
        p = sub.add_parser(
            name,
            help=module.HELP,
            description=module.HELP,
            raise_usage_errors=raise_usage_errors,
        )
        p.add_argument("--json", action="store_true", help="print one JSON object (SI units)")
        module.configure(p)
        add_tire_option(p)
        p.module = module  # type: ignore[attr-defined]
        subparsers[name] = p
    return parser, subparsers
