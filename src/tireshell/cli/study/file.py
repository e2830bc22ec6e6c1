"""The study file (TOML, or a dict of the same shape) read into a study that can run.

A study names a command and its options as they are written on the command line::

    command = "contact"            # a tireshell command that has --json
    output = "study.zarr"          # .zarr (streamed, resumable) or .nc

    [inputs]                       # fixed options
    radius = "14.43in"

    [grid]                         # each entry a dimension, in this order
    deflection = { linspace = ["0.5in", "2in", 7] }
    surface = { values = ["flat", "cleat"] }
    K = { logspace = [2, 4, 5] }   # 10^2 .. 10^4; overrides an input of the same name

    [sample]                       # optional: a `sample` dimension of n random draws
    n = 1000
    seed = 1
    method = "lhs"                 # or "random"
    thickness = { uniform = ["0.28in", "0.32in"] }
    modulus = { normal = ["3e4psi", "1e3psi"] }

Every value is read by the option's own parser, so a unit that does not fit it, a choice it does
not offer or an option the command does not have is refused here, naming the key, before any
case runs.  Grid values in SI are passed to the cases as bare SI numbers (the text of the float,
which reads back to the same float).
"""

from __future__ import annotations

import argparse
import copy
import math
import os
import tomllib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from ...common.errors import ParameterError
from ...studies.design import (
    DISTRIBUTIONS,
    SAMPLE_DIM,
    SAMPLING_METHODS,
    Axis,
    Design,
    Draw,
    Sample,
)
from ..contact_options import CommandError
from ..options import UsageError, option_unit
from ..parser import COMMANDS, build_parser
from ..tire_options import apply_tire_file
from .kernel import CommandKernel, value_text, vector_cost

__all__ = [
    "MAX_STUDY_FILE",
    "MAX_VALUES",
    "NOT_SWEPT",
    "PATH_OPTIONS",
    "Study",
    "absolute",
    "load_study",
]

#: Commands a study cannot run: itself, the plot of a study, and those with no numbers to sweep.
NOT_SWEPT = ("sweep", "plot", "reproduce", "figures")
#: Options that write a command's files: a study writes its own output instead.
_FILE_OUTPUTS = ("out", "plot", "shapes_plot", "speed_plot", "patch_plot")
#: The most values of one grid entry or draws of a sample.
MAX_VALUES = 10_000_000
#: The largest study file [bytes].
MAX_STUDY_FILE = 1 << 20
_TOP_KEYS = ("command", "output", "inputs", "grid", "sample")
_SPACINGS = ("values", "linspace", "logspace", "geomspace")
_OUTPUT_SUFFIXES = (".zarr", ".nc")
#: Options that name an input file: a relative path is made absolute for the cases.
PATH_OPTIONS = ("--tire", "--profile", "--data", "--loads", "--axle-motion")
#: The longest ``values`` list whose texts as typed go to the cases (a longer one: SI numbers).
_MAX_TYPED = 1000


@dataclass(frozen=True)
class Study:
    """A study ready to run.

    Attributes
    ----------
    command : str
        The tireshell command of every case.
    inputs : tuple of (str, str)
        The fixed part of each case's command line: each option's destination and token.
    design : Design
        The cases: grid axes and draws.
    flags : frozenset of str
        The inputs that vary that are flags (given or not).
    output : pathlib.Path or None
        The ``.zarr`` store or ``.nc`` file; None keeps the result in memory.
    description : dict
        The study as given, without its output (a resumed store must hold the same).
    typed : dict of str to dict
        For a grid entry of numbers given as ``values``: each value -> its text as typed
        (``"24psi"``), given to the cases so that an error shows it; for a grid of input files,
        each path -> the path as this folder sees it.
    label : str
        How errors name the study (its file's name).
    """

    command: str
    inputs: tuple[tuple[str, str], ...]
    design: Design
    flags: frozenset[str]
    output: Path | None
    description: dict[str, Any]
    typed: dict[str, dict[Any, str]] = field(default_factory=dict)
    label: str = "study"

    def kernel(self) -> CommandKernel:
        """The kernel that runs this study's cases.

        Returns
        -------
        CommandKernel
            The command, the fixed inputs and the options of the inputs that vary; vectorised
            where :attr:`vector_cost` is not None.
        """
        kernel = self._case_kernel()
        return replace(kernel, vectorise=self.vector_cost is not None)

    @cached_property
    def vector_cost(self) -> int | None:
        """Numbers a vectorised call holds per case (:func:`~.kernel.vector_cost`), or None."""
        varied = {a.name: a.values for a in self.design.axes}
        if self.design.sample is not None:
            varied |= {d.name: np.zeros(1) for d in self.design.sample.draws}
        return vector_cost(self.command, self._case_kernel(), self.first_case(), varied)

    def first_case(self) -> dict[str, Any]:
        """The first case's inputs.

        Returns
        -------
        dict
            Input name -> its value in the first case.
        """
        first = self.design.cases(tuple(slice(0, 1) for _ in self.design.shape))
        return {name: values[0] for name, values in first.items()}

    def _case_kernel(self) -> CommandKernel:
        coordinates = frozenset(name for name, *_ in self.design.coordinates())
        return CommandKernel(
            self.command, self.inputs, self.design.options, self.flags, coordinates, self.typed
        )


def absolute(path: str) -> str:
    """A path as the working directory sees it (``~`` not expanded, as the shell did not).

    Parameters
    ----------
    path : str
        A path, relative or absolute.

    Returns
    -------
    str
        The absolute path (unchanged if empty or already absolute).

    Examples
    --------
    >>> absolute("/data/tire.toml")
    '/data/tire.toml'
    """
    return path if not path or os.path.isabs(path) else os.path.abspath(path)


def load_study(source: str | Path | Mapping[str, Any], label: str | None = None) -> Study:
    """Read and check a study.

    Parameters
    ----------
    source : str, pathlib.Path or mapping
        The study file (TOML), or a dict of the same shape.
    label : str, optional
        How errors name the study (default: the file's name, or ``study``).

    Returns
    -------
    Study
        The study, every value checked by its option's parser.

    Raises
    ------
    ParameterError
        Naming the key (``study.toml [grid] deflection``), the value and what it must be.
    CommandError
        If the cases' command line is refused as a whole (a required option missing).
    """
    if isinstance(source, Mapping):
        raw, name = copy.deepcopy(dict(source)), label or "study"
    else:
        raw, name = _read(Path(source)), label or Path(source).name
    return _Reader(name, raw).study()


def _read(path: Path) -> dict[str, Any]:
    try:
        if not path.is_file() or path.stat().st_size > MAX_STUDY_FILE:
            raise ParameterError(
                "study", str(path), f"a TOML file of at most {MAX_STUDY_FILE} bytes"
            )
        return tomllib.loads(path.read_bytes().decode("utf-8-sig"))
    except OSError as exc:
        raise ParameterError(
            "study", str(path), f"a file that can be read ({exc.strerror})"
        ) from None
    except UnicodeDecodeError:
        raise ParameterError("study", str(path), "UTF-8 text") from None
    except tomllib.TOMLDecodeError as exc:
        raise ParameterError("study", str(path), f"valid TOML ({exc})") from None


class _Reader:
    """Reads one study, naming its keys in errors as ``NAME [table] key``."""

    def __init__(self, name: str, raw: dict[str, Any]):
        self.name = name
        self.raw = raw
        self.command = ""
        self.actions: dict[str, argparse.Action] = {}
        self.typed: dict[str, dict[Any, str]] = {}

    def fail(self, where: str, value: Any, valid: str) -> ParameterError:
        return ParameterError(f"{self.name} {where}".strip(), value, valid)

    def study(self) -> Study:
        for key in self.raw:
            if key not in _TOP_KEYS:
                raise self.fail(key, self.raw[key], f"absent: the keys are {', '.join(_TOP_KEYS)}")
        self.command = self._command()
        subparser = build_parser(raise_usage_errors=True)[1][self.command]
        self.actions = {a.dest: a for a in subparser._actions if a.option_strings}
        grid = self._table("grid")
        sample_table = self._table("sample")
        if not grid and not sample_table:
            raise self.fail("[grid]", grid, "at least one entry (or a [sample])")
        if any(k.replace("-", "_") == SAMPLE_DIM for k in grid):
            raise self.fail("[grid] sample", SAMPLE_DIM, "absent: `sample` is the draws' dimension")
        for table, entries in (("[inputs]", self._table("inputs")), ("[grid]", grid)):
            self._distinct(table, entries)
        axes = tuple(self._axis(key, spec) for key, spec in grid.items())
        sample = self._sample(sample_table) if sample_table else None
        varied = {a.name for a in axes} | {d.name for d in (sample.draws if sample else ())}
        inputs: list[tuple[str, str]] = []
        for key, value in self._table("inputs").items():
            action = self._action("[inputs]", key)
            if action.dest not in varied:  # a grid entry or a draw overrides the input
                inputs += [(action.dest, t) for t in self._input_tokens(key, action, value)]
        design = self._design(axes, sample)
        flags = frozenset(a.name for a in axes if self._is_flag(self.actions[a.name]))
        study = Study(
            self.command,
            tuple(inputs),
            design,
            flags,
            self._output(),
            self._description(),
            self.typed,
            self.name,
        )
        self._check_command_line(study)
        return study

    def _distinct(self, table: str, entries: Mapping[Any, Any]) -> None:
        """Refuse a key that is not text, or two keys of one option (``max-order``,
        ``max_order``)."""
        seen: dict[str, str] = {}
        for key in entries:
            if not isinstance(key, str):
                raise self.fail(table, key, "keys that are option names (text)")
            dest = key.replace("-", "_")
            if dest in seen:
                raise self.fail(f"{table} {key}", key, f"given once (also as {seen[dest]!r})")
            seen[dest] = key

    def _command(self) -> str:
        command = self.raw.get("command")
        allowed = [c for c in COMMANDS if c not in NOT_SWEPT]
        if not isinstance(command, str) or command not in allowed:
            raise self.fail("command", command, f"one of {', '.join(allowed)}")
        return command

    def _table(self, key: str) -> dict[str, Any]:
        table = self.raw.get(key, {})
        if not isinstance(table, Mapping):
            raise self.fail(key, table, f"a table of options ([{key}])")
        return dict(table)

    def _output(self) -> Path | None:
        output = self.raw.get("output")
        if output is None:
            return None
        if (
            not isinstance(output, str)
            or Path(output).suffix not in _OUTPUT_SUFFIXES
            or "\0" in output
        ):
            raise self.fail("output", output, "a path ending in .zarr (resumable) or .nc")
        return Path(output)

    def _description(self) -> dict[str, Any]:
        return {k: v for k, v in self.raw.items() if k != "output"}

    def _action(self, table: str, key: str) -> argparse.Action:
        dest = key.replace("-", "_")
        action = self.actions.get(dest)
        if action is None or dest in ("json", "help"):
            names = sorted(
                a.option_strings[-1].lstrip("-")
                for d, a in self.actions.items()
                if d not in ("help", "json")
            )
            raise self.fail(
                f"{table} {key}", key, f"an option of {self.command} ({', '.join(names)})"
            )
        if dest in _FILE_OUTPUTS:
            raise self.fail(
                f"{table} {key}", key, "absent: a study writes its results to its output"
            )
        return action

    @staticmethod
    def _is_flag(action: argparse.Action) -> bool:
        return isinstance(action, argparse._StoreTrueAction)

    def _parse(self, where: str, action: argparse.Action, value: Any) -> Any:
        """The value as the option reads it (SI float, int or text), checked."""
        if self._is_flag(action):
            if not isinstance(value, bool):
                raise self.fail(where, value, "true or false (a flag)")
            return value
        if isinstance(value, bool) or not isinstance(value, str | int | float):
            raise self.fail(where, value, f"text or a number for {action.option_strings[-1]}")
        text = value_text(value)
        if action.choices is not None and text not in action.choices:
            raise self.fail(where, value, f"one of {', '.join(map(str, action.choices))}")
        if action.type is None:
            return text
        try:
            parsed = action.type(text)  # type: ignore[operator]
        except (argparse.ArgumentTypeError, ValueError, TypeError) as exc:
            raise self.fail(where, value, str(exc).split("must be ", 1)[-1]) from None
        return parsed if isinstance(parsed, int | float) else text

    def _number(self, where: str, action: argparse.Action, value: Any) -> float:
        """A value as one number (an option that takes a list of them takes no spacing)."""
        parsed = self._parse(where, action, value)
        if isinstance(parsed, bool) or not isinstance(parsed, int | float):
            raise self.fail(where, value, "values = [...]: the option takes a list, not a number")
        return float(parsed)

    def _input_tokens(self, key: str, action: argparse.Action, value: Any) -> list[str]:
        if isinstance(value, list) and isinstance(action, argparse._AppendAction):
            return [t for v in value for t in self._input_tokens(key, action, v)]
        parsed = self._parse(f"[inputs] {key}", action, value)
        option = action.option_strings[-1]
        if self._is_flag(action):
            return [option] if parsed else []
        if option in PATH_OPTIONS:  # as the study's own folder sees it: workers run elsewhere
            return [f"{option}={absolute(value_text(value))}"]
        return [f"{option}={value_text(value)}"]

    def _axis(self, key: str, spec: Any) -> Axis:
        where = f"[grid] {key}"
        action = self._action("[grid]", key)
        given = [s for s in _SPACINGS if isinstance(spec, Mapping) and s in spec]
        if not isinstance(spec, Mapping) or len(given) != 1 or len(spec) != 1:
            raise self.fail(where, spec, "a table of one of " + ", ".join(_SPACINGS))
        kind, entry = given[0], spec[given[0]]
        if kind == "values":
            values = self._values(f"{where} values", action, entry)
            if values.dtype.kind == "f" and len(entry) <= _MAX_TYPED:
                self.typed[action.dest] = {
                    float(v): str(t) for v, t in zip(values, entry, strict=True)
                }
            elif action.option_strings[-1] in PATH_OPTIONS:  # files as this folder sees them
                self.typed[action.dest] = {str(v): absolute(str(v)) for v in values}
        else:
            values = self._spaced(f"{where} {kind}", action, kind, entry)
        unit = option_unit(action) if values.dtype.kind in "fiu" else None
        return Axis(action.dest, action.option_strings[-1], values, unit or "")

    def _values(self, where: str, action: argparse.Action, entry: Any) -> np.ndarray:
        if not isinstance(entry, list) or not entry:
            raise self.fail(where, entry, "a non-empty list")
        if len(entry) > MAX_VALUES:
            raise self.fail(where, f"{len(entry)} values", f"<= {MAX_VALUES}")
        parsed = [self._parse(where, action, v) for v in entry]
        if len(set(map(repr, parsed))) != len(parsed):
            raise self.fail(where, entry, "distinct values (a coordinate's)")
        if all(isinstance(v, bool) for v in parsed):
            return np.array(parsed, dtype=bool)
        if all(isinstance(v, int) and not isinstance(v, bool) for v in parsed):
            return np.array(parsed, dtype=np.int64)
        if all(isinstance(v, int | float) and not isinstance(v, bool) for v in parsed):
            return np.array(parsed, dtype=float)
        return np.array([value_text(v) for v in entry], dtype=object)

    def _spaced(self, where: str, action: argparse.Action, kind: str, entry: Any) -> np.ndarray:
        if option_unit(action) is None:
            raise self.fail(where, entry, "values = [...]: the option takes no quantity")
        if not isinstance(entry, list) or len(entry) != 3:
            raise self.fail(where, entry, "[start, stop, number of values]")
        start, stop, count = entry
        if isinstance(count, bool) or not isinstance(count, int) or not 1 <= count <= MAX_VALUES:
            raise self.fail(f"{where} (number)", count, f"a whole number in 1 .. {MAX_VALUES}")
        if kind == "logspace":  # numpy's: exponents of ten, bare numbers
            ends = [self._exponent(where, e) for e in (start, stop)]
            values = np.logspace(ends[0], ends[1], count)
        else:
            ends = [self._number(where, action, e) for e in (start, stop)]
            if kind == "geomspace" and min(ends) <= 0:
                raise self.fail(where, entry, "two positive ends for a geometric spacing")
            spacing = np.linspace if kind == "linspace" else np.geomspace
            values = spacing(ends[0], ends[1], count)
        if count > 1 and ends[0] == ends[1]:
            raise self.fail(where, entry, "two different ends (a coordinate's values differ)")
        if not np.all(np.isfinite(values)):
            raise self.fail(where, entry, "ends whose values are finite")
        return np.asarray(values, dtype=float)

    def _exponent(self, where: str, value: Any) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.fail(where, value, "exponents of ten as bare numbers (10^start .. 10^stop)")
        if not -300 <= value <= 300:
            raise self.fail(where, value, "an exponent in -300 .. 300")
        return float(value)

    def _sample(self, table: dict[str, Any]) -> Sample:
        n, seed = table.pop("n", None), table.pop("seed", 0)
        method = table.pop("method", "lhs")
        if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= MAX_VALUES:
            raise self.fail("[sample] n", n, f"a whole number in 1 .. {MAX_VALUES}")
        if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2**63:
            raise self.fail("[sample] seed", seed, "a whole number >= 0")
        if method not in SAMPLING_METHODS:
            raise self.fail("[sample] method", method, f"one of {', '.join(SAMPLING_METHODS)}")
        if not table:
            raise self.fail("[sample]", "no inputs", "at least one input to draw")
        return Sample(n, seed, method, tuple(self._draw(k, spec) for k, spec in table.items()))

    def _draw(self, key: str, spec: Any) -> Draw:
        where = f"[sample] {key}"
        action = self._action("[sample]", key)
        if action.dest in {k.replace("-", "_") for k in self._table("grid")}:
            raise self.fail(where, key, "drawn or on the grid, not both")
        unit = option_unit(action)
        given = [d for d in DISTRIBUTIONS if isinstance(spec, Mapping) and d in spec]
        if not isinstance(spec, Mapping) or len(given) != 1 or len(spec) != 1:
            raise self.fail(where, spec, "a table of one of " + ", ".join(DISTRIBUTIONS))
        if unit is None:
            raise self.fail(where, spec, "an option that takes a quantity (a number to draw)")
        kind, entry = given[0], spec[given[0]]
        if not isinstance(entry, list) or len(entry) != 2:
            raise self.fail(f"{where} {kind}", entry, f"[{DISTRIBUTIONS[kind]}]")
        p, q = (self._number(f"{where} {kind}", action, v) for v in entry)
        if kind == "uniform" and not (p < q and math.isfinite(q - p)):
            raise self.fail(f"{where} {kind}", entry, "a lower bound below the upper, finite apart")
        if kind == "normal" and not q > 0:
            raise self.fail(f"{where} {kind}", entry, "a standard deviation > 0")
        return Draw(action.dest, action.option_strings[-1], kind, (p, q), unit)

    def _design(self, axes: Sequence[Axis], sample: Sample | None) -> Design:
        try:  # the design checks its size before it draws the sample
            return Design(tuple(axes), sample)
        except ParameterError as exc:
            raise exc.renamed(f"{self.name} [grid]") from None

    def _check_command_line(self, study: Study) -> None:
        """Parse the first case's command line: a required option missing is refused here."""
        tokens = study._case_kernel().tokens(study.first_case())
        parser, subparsers = build_parser(raise_usage_errors=True)
        try:
            apply_tire_file(tokens, subparsers)
            parser.parse_known_args(tokens)
        except ParameterError as exc:
            raise self.fail("[inputs] tire", str(exc), "a tire file that can be read") from None
        except UsageError as exc:
            raise CommandError(f"{self.name}: the cases' command line is refused ({exc})") from None
