"""Entry point of the ``tireshell`` console script.

Exit status 0 on success, 2 for bad input (one line naming the option or file), 1 when a
solver fails or a file cannot be written.
"""

from __future__ import annotations

import sys
import warnings
from collections.abc import Sequence

from ..common.errors import ParameterError
from .contact_options import CommandError
from .options import as_option
from .output import emit
from .parser import COMMANDS, build_parser

__all__ = ["main"]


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
    """Run the command line; returns the exit status.

    Parameters
    ----------
    argv : sequence of str, optional
        Arguments after the program name; default ``sys.argv[1:]``.

    Returns
    -------
    int
        Exit status: 0 on success, 2 for bad input, 1 when a solver fails or a file cannot be
        written.  (A usage error found by the parser exits with status 2 via ``SystemExit``.)
    """
    parser, subparsers = build_parser()
    args = parser.parse_args(_join_negative_values(sys.argv[1:] if argv is None else argv))
    module = COMMANDS[args.command]
    try:
        with warnings.catch_warnings():
            # overflow in extreme inputs shows as a non-finite result, which emit() reports
            warnings.simplefilter("ignore", RuntimeWarning)
            emit(module.run(args), args.json)
    except ParameterError as exc:
        named = as_option(exc, subparsers[args.command].options, getattr(module, "ALIASES", {}))
        print(f"tireshell {args.command}: error: {named}", file=sys.stderr)
        return 2
    except (OSError, CommandError) as exc:
        print(f"tireshell {args.command}: error: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
