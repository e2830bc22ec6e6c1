"""The cases of a chunk run as tireshell commands in this process (on a worker, or here).

Each case is the command line the study gives it, run by
:func:`~tireshell.cli.invoke.command_payload`: the same parsing, checks and numbers as the
console script, no subprocess.  Its numeric results are flattened into named scalars
(:func:`scalar_results`); a refused case records the one line ``tireshell`` would print.

A command whose module has ``arrays(args)`` (``patch``, ``stress``, ``modes``) runs the whole
chunk in one vectorised call, its options given as arrays; the cases that call cannot answer
(one refused input refuses the call; a result that is not finite) run one by one, so that a
chunk's results and errors are those of the single command lines.
"""

from __future__ import annotations

import copy
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ...common.errors import ParameterError
from ...studies.results import OK, ChunkResult
from ..invoke import CommandRefusedError, command_payload, parse_command
from ..options import SURFACES, surface_options_left_out
from ..output import unit_of_key
from ..parser import COMMANDS, build_parser
from ..progress import no_bars

__all__ = ["VOLATILE", "CommandKernel", "scalar_results", "value_text", "vector_cost"]

#: Results that differ from run to run (wall time): not kept, so a study repeats exactly.
VOLATILE = frozenset({"solve_seconds"})
#: The most items of a list in a command's output kept as results (``modes_0_frequency_Hz``).
_MAX_LIST = 64

#: Below this many cases a refused vectorised call is not split again: they run one by one.
_FEWEST_IN_A_CALL = 8

_PARSERS: Any = None


def _parsers(tokens: Sequence[str]) -> Any:
    """Parsers that raise usage errors; fresh after a ``--tire`` file (it sets defaults)."""
    global _PARSERS
    if any(t == "--tire" or t.startswith("--tire=") for t in tokens):
        return build_parser(raise_usage_errors=True)
    if _PARSERS is None:
        _PARSERS = build_parser(raise_usage_errors=True)
    return _PARSERS


def scalar_results(payload: Mapping[str, Any]) -> dict[str, tuple[Any, str]]:
    """The numbers of a command's JSON output, flattened, with their units.

    Nested objects join their keys with ``_``; list items are numbered (the first
    :data:`_MAX_LIST`); text, flags, ``null`` and :data:`VOLATILE` keys are left out.  A
    vectorised payload (``arrays``) gives arrays over the cases where the JSON has numbers.

    Parameters
    ----------
    payload : mapping
        A command's JSON object, or its vectorised payload.

    Returns
    -------
    dict of str to (float or ndarray, str)
        Result name -> its value and SI unit (from the key's suffix).

    Examples
    --------
    >>> scalar_results({"load_N": 2.0, "zones_rad": [0.1, 0.2], "ok": True, "m": "x"})
    {'load_N': (2.0, 'N'), 'zones_rad_0': (0.1, 'rad'), 'zones_rad_1': (0.2, 'rad')}
    """
    out: dict[str, tuple[Any, str]] = {}

    def visit(name: str, value: Any, unit: str) -> None:
        if name in VOLATILE or value is None or isinstance(value, str):
            return
        if isinstance(value, Mapping):
            for key, item in value.items():
                visit(f"{name}_{key}", item, unit_of_key(str(key)))
        elif isinstance(value, list):
            for i, item in enumerate(value[:_MAX_LIST]):
                visit(f"{name}_{i}", item, unit)
        elif isinstance(value, int | float | np.number | np.ndarray):
            if np.asarray(value).dtype.kind in "fiu":  # not a flag
                out[name] = (float(value) if np.ndim(value) == 0 else value, unit)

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
    inputs : tuple of (str, str)
        The fixed part of each command line: each option's destination and its token.
    options : dict of str to str
        Input name -> its option, for every input that varies.
    flags : frozenset of str
        The inputs that are flags (given when true).
    coordinates : frozenset of str
        Names of the study's coordinates: a result of the same name (an input echoed) is not
        kept, the coordinate holds it.
    typed : dict of str to dict
        Input name -> its values' texts as typed (``"24psi"``): the option reads them back to
        the same values, and an error shows them; other values go as SI numbers.  For input
        files, the path as the study's folder sees it.
    """

    command: str
    inputs: tuple[tuple[str, str], ...]
    options: dict[str, str]
    flags: frozenset[str]
    coordinates: frozenset[str] = frozenset()
    typed: dict[str, dict[Any, str]] = field(default_factory=dict)
    vectorise: bool = False

    def tokens(self, case: Mapping[str, Any]) -> list[str]:
        """The command line of one case.

        A case on a surface (``--surface``) is given only that surface's options: a study
        over surfaces can name the options of each.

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
        >>> k = CommandKernel("patch", (("K", "--K=336"),), {"deflection": "--deflection"},
        ...                   frozenset())
        >>> k.tokens({"deflection": 0.0254})
        ['patch', '--K=336', '--deflection=0.0254']
        """
        fixed = dict(self.inputs)
        surface = case.get("surface", fixed.get("surface", "=").partition("=")[2])
        left_out = surface_options_left_out(surface) if surface in SURFACES else frozenset()
        tokens = [self.command, *(t for dest, t in self.inputs if dest not in left_out)]
        for name, value in case.items():
            if name in left_out:
                continue
            if name in self.flags:
                tokens += [self.options[name]] if bool(value) else []
                continue
            typed = self.typed.get(name, {})
            key = str(value) if isinstance(value, str) else float(value)
            text = typed.get(key, value_text(value)) if typed else value_text(value)
            tokens.append(f"{self.options[name]}={text}")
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
        with no_bars():  # the study shows its own
            if self.vectorise:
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
        self._record(result, i, scalar_results(payload))

    def _vectorised(self, cases: dict[str, np.ndarray], result: ChunkResult) -> np.ndarray:
        """Run the chunk in vectorised calls; the cases they cannot answer, to run one by one."""
        everything = np.arange(len(result.status))
        first = self.tokens({name: values[0] for name, values in cases.items()})
        try:
            parsed = parse_command(first, _parsers(first))
        except CommandRefusedError:
            return everything
        return self._in_halves(parsed, cases, everything, result)

    def _in_halves(
        self, parsed: Any, cases: dict[str, np.ndarray], which: np.ndarray, result: ChunkResult
    ) -> np.ndarray:
        """One call for the cases ``which``; if one of them is refused (which refuses the
        call), each half again, down to a few cases, which are left to run one by one."""
        args = copy.copy(parsed.args)
        for name, values in cases.items():
            setattr(args, name, values[which])  # an input's name is its option's destination
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)
                payload = COMMANDS[self.command].arrays(args)
        except NotImplementedError:
            return which
        except (ParameterError, ValueError, ArithmeticError, MemoryError):
            if len(which) <= _FEWEST_IN_A_CALL:
                return which
            half = len(which) // 2
            return np.concatenate(
                [
                    self._in_halves(parsed, cases, part, result)
                    for part in (which[:half], which[half:])
                ]
            )
        columns = {
            name: (np.broadcast_to(np.asarray(value, dtype=float), which.shape), unit)
            for name, (value, unit) in scalar_results(payload).items()
        }
        finite = np.all([np.isfinite(c) for c, _ in columns.values()], axis=0)
        self._record(
            result, which[finite], {n: (c[finite], unit) for n, (c, unit) in columns.items()}
        )
        return which[~finite]


def vector_cost(
    command: str, kernel: CommandKernel, first_case: Mapping[str, Any], varied: Mapping[str, Any]
) -> int | None:
    """Numbers a vectorised call holds per case, or None where the chunk runs case by case.

    A chunk runs in vectorised calls when the command has ``arrays(args)``, every input that
    varies is a number (a flag, a count or a choice changes the command's path), and no tire
    file is given (its values are computed from the first case's options, once).  The command's
    ``vector_cost(args)`` (``modes``: the orders) sizes the chunks; None from it: case by case.

    Parameters
    ----------
    command : str
        The command.
    kernel : CommandKernel
        The study's kernel (its fixed inputs).
    first_case : mapping
        The first case's inputs.
    varied : mapping of str to numpy.ndarray
        Each varying input's values (their kind).

    Returns
    -------
    int or None
        Numbers per case, or None.
    """
    module = COMMANDS[command]
    if not hasattr(module, "arrays") or any(d == "tire" for d, _ in kernel.inputs):
        return None
    if "tire" in varied or any(
        n in kernel.flags or np.asarray(v).dtype.kind != "f" for n, v in varied.items()
    ):
        return None
    if not hasattr(module, "vector_cost"):
        return 1
    tokens = kernel.tokens(first_case)
    try:
        parsed = parse_command(tokens, _parsers(tokens))
    except CommandRefusedError:
        return None
    cost = module.vector_cost(parsed.args)
    return None if cost is None else max(int(cost), 1)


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
