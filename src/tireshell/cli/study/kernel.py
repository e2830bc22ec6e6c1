"""The cases of a chunk run as tireshell commands in this process (on a worker, or here).

Each case is the command line the study gives it, run by
:func:`~tireshell.cli.invoke.command_payload`: the same parsing, checks and numbers as the
console script, no subprocess.  Its numeric results are flattened into named scalars
(:func:`scalar_results`); a refused case records the one line ``tireshell`` would print.

A command whose module has ``arrays(args)`` (``patch``, ``stress``) runs the whole chunk in one
vectorised call, its options given as arrays; the cases that call cannot answer (one refused
input refuses the call; a result that is not finite) run one by one, so that a chunk's results
and errors are those of the single command lines.
"""

from __future__ import annotations

import argparse
import copy
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ...common.errors import ParameterError
from ...studies.results import OK, ChunkResult
from ..invoke import CommandRefusedError, command_payload, parse_command
from ..output import unit_of_key
from ..parser import COMMANDS, build_parser

__all__ = ["VOLATILE", "CommandKernel", "scalar_results", "value_text"]

#: Results that differ from run to run (wall time): not kept, so a study repeats exactly.
VOLATILE = frozenset({"solve_seconds"})
#: The most items of a list in a command's output kept as results (``modes_0_frequency_Hz``).
_MAX_LIST = 64

_PARSERS: Any = None


def _parsers(tokens: Sequence[str]) -> Any:
    """Parsers that raise usage errors; fresh after a ``--tire`` file (it sets defaults)."""
    global _PARSERS
    if any(t == "--tire" or t.startswith("--tire=") for t in tokens):
        return build_parser(raise_usage_errors=True)
    if _PARSERS is None:
        _PARSERS = build_parser(raise_usage_errors=True)
    return _PARSERS


def scalar_results(payload: Mapping[str, Any]) -> dict[str, tuple[float, str]]:
    """The numbers of a command's JSON output, flattened, with their units.

    Nested objects join their keys with ``_``; list items are numbered (the first
    :data:`_MAX_LIST`); text, flags, ``null`` and :data:`VOLATILE` keys are left out.

    Parameters
    ----------
    payload : mapping
        A command's JSON object.

    Returns
    -------
    dict of str to (float, str)
        Result name -> its value and SI unit (from the key's suffix).

    Examples
    --------
    >>> scalar_results({"load_N": 2.0, "zones_rad": [0.1, 0.2], "ok": True, "m": "x"})
    {'load_N': (2.0, 'N'), 'zones_rad_0': (0.1, 'rad'), 'zones_rad_1': (0.2, 'rad')}
    """
    out: dict[str, tuple[float, str]] = {}

    def visit(name: str, value: Any, unit: str) -> None:
        if name in VOLATILE or isinstance(value, bool) or value is None:
            return
        if isinstance(value, int | float):
            out[name] = (float(value), unit)
        elif isinstance(value, Mapping):
            for key, item in value.items():
                visit(f"{name}_{key}", item, unit_of_key(str(key)))
        elif isinstance(value, list):
            for i, item in enumerate(value[:_MAX_LIST]):
                visit(f"{name}_{i}", item, unit)

    for key, value in payload.items():
        visit(str(key), value, unit_of_key(str(key)))
    return out


@dataclass(frozen=True)
class CommandKernel:
    """Runs a chunk's cases as command lines: ``command``, the fixed inputs, then each input.

    Attributes
    ----------
    command : str
        The tireshell command.
    inputs : tuple of str
        The fixed part of each command line.
    options : dict of str to str
        Input name -> its option, for every input that varies.
    flags : frozenset of str
        The inputs that are flags (given when true).
    coordinates : frozenset of str
        Names of the study's coordinates: a result of the same name (an input echoed) is not
        kept, the coordinate holds it.
    """

    command: str
    inputs: tuple[str, ...]
    options: dict[str, str]
    flags: frozenset[str]
    coordinates: frozenset[str] = frozenset()

    def tokens(self, case: Mapping[str, Any]) -> list[str]:
        """The command line of one case.

        Parameters
        ----------
        case : mapping of str to object
            Input name -> its value.

        Returns
        -------
        list of str
            The command, the fixed inputs, then each varying input.

        Examples
        --------
        >>> k = CommandKernel("patch", ("--K=336",), {"deflection": "--deflection"}, frozenset())
        >>> k.tokens({"deflection": 0.0254})
        ['patch', '--K=336', '--deflection=0.0254']
        """
        tokens = [self.command, *self.inputs]
        for name, value in case.items():
            if name in self.flags:
                tokens += [self.options[name]] if bool(value) else []
            else:
                tokens.append(f"{self.options[name]}={value_text(value)}")
        return tokens

    def __call__(self, cases: dict[str, np.ndarray]) -> ChunkResult:
        """Run the cases.

        Parameters
        ----------
        cases : dict of str to numpy.ndarray
            Input name -> its value in each case.

        Returns
        -------
        ChunkResult
            Each case's status and results.
        """
        count = len(next(iter(cases.values()))) if cases else 1
        result = ChunkResult(np.full(count, "", dtype=object))
        todo = np.arange(count)
        if hasattr(COMMANDS[self.command], "arrays"):
            todo = self._vectorised(cases, result)
        for i in todo:
            self._one(int(i), {name: values[i] for name, values in cases.items()}, result)
        return result

    def _record(self, result: ChunkResult, i: Any, found: dict[str, tuple[Any, str]]) -> None:
        count = len(result.status)
        for name, (value, unit) in found.items():
            if name in self.coordinates:
                continue
            if name not in result.values:
                result.values[name] = np.full(count, np.nan)
                result.units[name] = unit
            result.values[name][i] = value
        result.status[i] = OK

    def _one(self, i: int, case: Mapping[str, Any], result: ChunkResult) -> None:
        tokens = self.tokens(case)
        try:
            payload = command_payload(tokens, _parsers(tokens))
        except CommandRefusedError as exc:
            result.status[i] = str(exc)
            return
        except Exception as exc:  # a bug in tireshell: recorded, the study goes on
            result.status[i] = (
                f"tireshell {self.command}: internal error ({type(exc).__name__}: {exc})"
            )
            return
        self._record(result, i, dict(scalar_results(payload).items()))

    def _vectorised(self, cases: dict[str, np.ndarray], result: ChunkResult) -> np.ndarray:
        """Run the chunk in one call; the cases it cannot answer, to run one by one."""
        count = len(result.status)
        everything = np.arange(count)
        first = self.tokens({name: values[0] for name, values in cases.items()})
        try:
            parsed = parse_command(first, _parsers(first))
        except CommandRefusedError:
            return everything
        args = copy.copy(parsed.args)
        for name, values in cases.items():
            if name in self.flags or values.dtype.kind not in "fiu":
                return everything  # a flag or a choice changes the command's path
            setattr(args, _dest(parsed.args, self.options[name]), values.astype(float))
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)
                payload = COMMANDS[self.command].arrays(args)
        except (ParameterError, ValueError, ArithmeticError):
            return everything
        columns = {
            key: np.broadcast_to(np.asarray(value, dtype=float), (count,))
            for key, value in payload.items()
            if isinstance(value, float | int | np.ndarray) and not _is_flag(value)
        }
        finite = np.all([np.isfinite(c) for c in columns.values()], axis=0)
        good = np.flatnonzero(finite)
        self._record(result, good, {key: (c[good], unit_of_key(key)) for key, c in columns.items()})
        return np.flatnonzero(~finite)


def value_text(value: Any) -> str:
    """A value as the command line takes it: a float by its shortest exact text.

    Parameters
    ----------
    value : object
        A float (SI), an integer or text.

    Returns
    -------
    str
        The text; a float reads back to the same float.

    Examples
    --------
    >>> value_text(np.float64(0.1) * 3), value_text(np.int64(4096)), value_text("flat")
    ('0.30000000000000004', '4096', 'flat')
    """
    if isinstance(value, float | np.floating):
        return repr(float(value))
    if isinstance(value, int | np.integer):
        return str(int(value))
    return str(value)


def _dest(args: argparse.Namespace, option: str) -> str:
    dest = option.lstrip("-").replace("-", "_")
    if not hasattr(args, dest):  # pragma: no cover - every option's dest is its name
        raise KeyError(option)
    return dest


def _is_flag(value: Any) -> bool:
    return isinstance(value, bool | np.bool_) or np.asarray(value).dtype == bool
