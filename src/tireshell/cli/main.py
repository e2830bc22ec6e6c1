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
from collections.abc import Sequence

from .invoke import CommandRefusedError, join_negative_values, run_command
from .parser import COMMANDS, build_parser
from .study import STUDY_COMMANDS

__all__ = ["EXIT_INTERNAL", "EXIT_INTERRUPTED", "EXIT_OK", "EXIT_REFUSED", "main"]

#: Exit status of a command that ran.
EXIT_OK = 0
#: Exit status of refused input (a bad value or file, an unanswerable problem).
EXIT_REFUSED = 2
#: Exit status after Ctrl-C (128 + SIGINT, as shells report it).
EXIT_INTERRUPTED = 130
#: Exit status of a bug in tireshell (EX_SOFTWARE of sysexits.h); never meant to be seen.
EXIT_INTERNAL = 70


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
    tokens = join_negative_values(sys.argv[1:] if argv is None else argv)
    parsers = build_parser(commands={**COMMANDS, **STUDY_COMMANDS})
    if not tokens:
        return _print(parsers[0].format_help())
    try:
        text = run_command(tokens, parsers)[2]
    except CommandRefusedError as exc:
        return _fail(str(exc))
    except KeyboardInterrupt as exc:  # a study keeps its finished chunks and says so
        kept = str(exc) or "nothing was written"
        print(f"\ntireshell {tokens[0]}: interrupted; {kept}", file=sys.stderr)
        return EXIT_INTERRUPTED
    except Exception as exc:
        return _internal(tokens[0], exc)
    return _print(text)


def _internal(command: str, exc: Exception) -> int:
    """A bug: one line, not a traceback, unless asked for."""
    if os.environ.get("TIRESHELL_TRACEBACK"):
        raise exc
    kept = "nothing was written"
    if command == "sweep":  # a study keeps its finished chunks
        kept = "the chunks finished are kept in its output"
    print(
        f"tireshell {command}: internal error ({type(exc).__name__}: {exc}); {kept}. Please "
        "report it with the command line (TIRESHELL_TRACEBACK=1 shows the traceback)",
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
