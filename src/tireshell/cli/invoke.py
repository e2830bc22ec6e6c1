"""One command run in this process, as the console script runs it, for ``main`` and the studies.

:func:`run_command` parses a command line, applies a ``--tire`` file, runs the command and
returns its :class:`~tireshell.cli.output.Output`; input that is refused raises
:class:`CommandRefusedError` with the very line ``tireshell`` prints on standard error (the option,
the value as typed and its SI value, the valid range).  :func:`command_payload` gives the JSON
object of ``--json`` as a dict, which is what a study records for each case.
"""

from __future__ import annotations

import argparse
import json
import warnings
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from types import ModuleType
from typing import Any

from ..common.errors import ParameterError
from ..io.files import all_or_nothing
from .contact_options import CommandError
from .options import Parser, UsageError, as_option, in_user_units
from .output import Output, render
from .parser import build_parser
from .tire_options import apply_tire_file, resolve_derived

__all__ = [
    "CommandRefusedError",
    "ParsedCommand",
    "command_payload",
    "join_negative_values",
    "parse_command",
    "run_command",
]


class CommandRefusedError(Exception):
    """The input of a command was refused; ``str()`` is the one line ``tireshell`` prints."""


def join_negative_values(argv: Sequence[str]) -> list[str]:
    """Turn ``--deflection -1in`` into ``--deflection=-1in``.

    argparse would take a value that starts with a minus sign for an option, and report a
    missing argument instead of the bad value.

    Parameters
    ----------
    argv : sequence of str
        Arguments after the program name.

    Returns
    -------
    list of str
        The same arguments, a negative number joined to the option before it.

    Examples
    --------
    >>> join_negative_values(["patch", "--deflection", "-1in"])
    ['patch', '--deflection=-1in']
    """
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


@dataclass
class ParsedCommand:
    """A command line parsed: its options (derived defaults computed) and its module."""

    tokens: Sequence[str]
    args: argparse.Namespace
    module: ModuleType
    options: dict[str, str]
    from_file: dict[str, tuple[str, str]] = field(default_factory=dict)

    @contextmanager
    def refusals(self) -> Iterator[None]:
        """Turn the library's errors into :class:`CommandRefusedError`, naming the options.

        Yields
        ------
        None
            The block runs inside.
        """
        prefix = f"tireshell {self.args.command}: error:"
        try:
            yield
        except ParameterError as exc:
            named = as_option(exc, self.options, getattr(self.module, "ALIASES", {}))
            shown = in_user_units(named, self.args, self.tokens, self.from_file)
            raise CommandRefusedError(" ".join(f"{prefix} {shown}".split())) from None
        except CommandError as exc:
            raise CommandRefusedError(" ".join(f"{prefix} {exc}".split())) from None
        except MemoryError:
            raise CommandRefusedError(
                f"{prefix} out of memory: ask for fewer --nodes or --points"
            ) from None


def parse_command(
    tokens: Sequence[str], parsers: tuple[Parser, dict[str, Parser]] | None = None
) -> ParsedCommand:
    """Parse one command line, apply its ``--tire`` file and compute its derived defaults.

    Parameters
    ----------
    tokens : sequence of str
        The arguments after the program name, the command first (negative values joined,
        :func:`join_negative_values`).
    parsers : (Parser, dict of str to Parser), optional
        What :func:`~tireshell.cli.parser.build_parser` returns, built here if not given.  A
        ``--tire`` file changes its command's defaults, so parsers are not reused after one.

    Returns
    -------
    ParsedCommand
        The options and the command's module.

    Raises
    ------
    CommandRefusedError
        If the input is refused, with the one-line message.  A usage error raises it only from
        parsers made with ``build_parser(raise_usage_errors=True)``; others exit as argparse
        does.
    """
    parser, subparsers = build_parser() if parsers is None else parsers
    command = tokens[0] if tokens else ""
    try:  # a --tire file's values become the defaults of the command's options
        supplied = apply_tire_file(tokens, subparsers)
    except ParameterError as exc:
        raise CommandRefusedError(f"tireshell {command}: error: {exc}") from None
    try:
        args, extra = parser.parse_known_args(tokens)
        if extra:  # named by the command's parser, as its other usage errors are
            subparsers[args.command].error(f"unrecognized arguments: {' '.join(extra)}")
    except UsageError as exc:
        raise CommandRefusedError(str(exc)) from None
    chosen = subparsers[args.command]
    parsed = ParsedCommand(tokens, args, chosen.module, chosen.options)  # type: ignore[attr-defined]
    with parsed.refusals():
        resolve_derived(args, supplied, parsed.options, parsed.from_file)
    return parsed


def run_command(
    tokens: Sequence[str], parsers: tuple[Parser, dict[str, Parser]] | None = None
) -> tuple[argparse.Namespace, Output, str]:
    """Parse and run one command line; its files are written only if it succeeds.

    Parameters
    ----------
    tokens : sequence of str
        The arguments after the program name, the command first.
    parsers : (Parser, dict of str to Parser), optional
        As for :func:`parse_command`.

    Returns
    -------
    args : argparse.Namespace
        The parsed options.
    output : Output
        The command's result.
    text : str
        What the command prints (its JSON with ``--json``, else its text).

    Raises
    ------
    CommandRefusedError
        If the input is refused (a bad value, file or option; a problem the solver cannot
        answer), with the one-line message.
    KeyboardInterrupt
        When interrupted; nothing was written.
    """
    parsed = parse_command(tokens, parsers)
    with parsed.refusals(), warnings.catch_warnings(), all_or_nothing():
        # overflow in extreme inputs shows as a non-finite result, which render() refuses
        warnings.simplefilter("ignore", RuntimeWarning)
        output = parsed.module.run(parsed.args)
        text = render(output, parsed.args.json)
    return parsed.args, output, text


def command_payload(
    tokens: Sequence[str], parsers: tuple[Parser, dict[str, Parser]] | None = None
) -> dict[str, Any]:
    """The JSON object a command prints with ``--json``, as a dict (SI numbers).

    Parameters
    ----------
    tokens : sequence of str
        The arguments after the program name, the command first; ``--json`` is added.
    parsers : (Parser, dict of str to Parser), optional
        As for :func:`run_command`.

    Returns
    -------
    dict
        The command's JSON object, parsed back (numbers as the command line prints them).

    Raises
    ------
    CommandRefusedError
        If the input is refused, with the one-line message.

    Examples
    --------
    >>> out = command_payload(["patch", "--radius", "14.43in", "--deflection", "1in",
    ...                        "--K", "336"])
    >>> round(out["patch_length_m"], 5)
    0.2032
    """
    tokens = list(tokens) if "--json" in tokens else [*tokens, "--json"]
    return dict(json.loads(run_command(tokens, parsers)[2]))
