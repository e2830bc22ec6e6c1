"""Entry point of the ``tireshell`` console script.

Exit status 0 on success; 2 when the input is refused (one line naming the option or file: a bad
value, a file that cannot be read or written, a problem the solver cannot answer at the settings
given); 130 when interrupted (Ctrl-C); 70 for a bug in tireshell (one line asking for a report,
never a traceback unless ``TIRESHELL_TRACEBACK`` is set).  A command's output files are
written all together at its end, or not at all (:func:`tireshell.io.files.all_or_nothing`).
"""

from __future__ import annotations

import os
import sys
import warnings
from collections.abc import Sequence

from ..common.errors import ParameterError
from ..io.files import all_or_nothing
from .contact_options import CommandError
from .options import as_option, in_user_units
from .output import render
from .parser import COMMANDS, build_parser
from .tire_options import apply_tire_file, resolve_derived

__all__ = ["EXIT_INTERNAL", "EXIT_INTERRUPTED", "EXIT_OK", "EXIT_REFUSED", "main"]

#: Exit status of a command that ran.
EXIT_OK = 0
#: Exit status of refused input (a bad value or file, an unanswerable problem).
EXIT_REFUSED = 2
#: Exit status after Ctrl-C (128 + SIGINT, as shells report it).
EXIT_INTERRUPTED = 130
#: Exit status of a bug in tireshell (EX_SOFTWARE of sysexits.h); never meant to be seen.
EXIT_INTERNAL = 70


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
        Exit status: 0 on success (or when the reader of the output closed it early, as
        ``| head`` does), 2 for refused input, 130 when interrupted, 70 for a bug.  (A usage
        error found by the parser exits with status 2 via ``SystemExit``.)
    """
    tokens = _join_negative_values(sys.argv[1:] if argv is None else argv)
    parser, subparsers = build_parser()
    if not tokens:
        return _print(parser.format_help())
    try:  # a --tire file's values become the defaults of the command's options
        supplied = apply_tire_file(tokens, subparsers)
    except ParameterError as exc:
        return _fail(f"tireshell {tokens[0]}: error: {exc}")
    except Exception as exc:  # a bug
        return _internal(tokens[0], exc)
    args, extra = parser.parse_known_args(tokens)
    if extra:  # named by the command's parser, as its other usage errors are
        subparsers[args.command].error(f"unrecognized arguments: {' '.join(extra)}")
    module = COMMANDS[args.command]
    prefix = f"tireshell {args.command}: error:"
    options = subparsers[args.command].options
    from_file: dict[str, tuple[str, str]] = {}
    try:
        resolve_derived(args, supplied, options, from_file)
        with warnings.catch_warnings(), all_or_nothing():
            # overflow in extreme inputs shows as a non-finite result, which render() refuses
            warnings.simplefilter("ignore", RuntimeWarning)
            text = render(module.run(args), args.json)
    except ParameterError as exc:
        named = as_option(exc, options, getattr(module, "ALIASES", {}))
        return _fail(f"{prefix} {in_user_units(named, args, tokens, from_file)}")
    except CommandError as exc:
        return _fail(f"{prefix} {exc}")
    except MemoryError:
        return _fail(f"{prefix} out of memory: ask for fewer --nodes or --points")
    except KeyboardInterrupt:
        print(f"\ntireshell {args.command}: interrupted; nothing was written", file=sys.stderr)
        return EXIT_INTERRUPTED
    except Exception as exc:
        return _internal(args.command, exc)
    return _print(text)


def _internal(command: str, exc: Exception) -> int:
    """A bug: one line, not a traceback, unless asked for."""
    if os.environ.get("TIRESHELL_TRACEBACK"):
        raise exc
    print(
        f"tireshell {command}: internal error ({type(exc).__name__}: {exc}); nothing "
        "was written. Please report it with the command line (TIRESHELL_TRACEBACK=1 shows "
        "the traceback)",
        file=sys.stderr,
    )
    return EXIT_INTERNAL


def _fail(message: str) -> int:
    print(" ".join(message.split()), file=sys.stderr)
    return EXIT_REFUSED


def _print(text: str) -> int:
    try:
        print(text, flush=True)
    except BrokenPipeError:
        # the reader has gone (| head): not an error; stop writing to the closed pipe quietly
        devnull = os.open(os.devnull, os.O_WRONLY)
        try:
            os.dup2(devnull, sys.stdout.fileno())
        except (OSError, ValueError):
            pass  # a stdout without a file descriptor
        os.close(devnull)
    return EXIT_OK


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
