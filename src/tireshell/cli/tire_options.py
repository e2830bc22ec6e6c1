"""``--tire FILE``: a tire file's values as the defaults of a command's options.

Every command with band options takes ``--tire FILE`` (:mod:`tireshell.io.tirefile`).  The
command line is scanned for it before parsing; the file's values become the defaults of the
options the command has, so that an option given on the command line overrides the file, and a
required option the file gives is no longer required.  The map, by the command's options:

- ``[band]`` radius, width, thickness, modulus, density, ``[foundation]`` tangential_modulus
  and damping set the option of the same name (``--tangential-foundation-modulus``);
- ``inflation_pressure`` sets ``--pressure``; on a command with ``--tension-group``, a
  ``[groups] S`` sets it instead when the file lacks the thickness and modulus that turn the
  pressure into ``S``.  ``[tread]`` stiffness or compliance likewise: the stiffness when the
  file gives the thickness and modulus, else the compliance;
- a required ``--K`` (``contact``, ``patch``, ...) is the file's foundation over its band,
  ``K = 12 (k/E)(a/h)^3`` (Eq. 17) with the radius, thickness and modulus as the command line
  sets them (so that ``--radius`` given overrides the file's in ``K`` too), or the file's
  ``[groups] K`` when it gives no band; ``--foundation-modulus`` is then set only when the
  file gives no thickness and modulus (those commands take ``k`` instead of them).  Where
  ``--K`` and ``--foundation-modulus`` are alternatives (``modes``, ``rolling``,
  ``response``), the file's ``k`` sets ``--foundation-modulus``, else its ``K`` sets ``--K``.
  An optional ``--K`` that a command fits when it is left out (``calibrate-load``) is not set
  from the file: the file never fixes what a command fits;
- of the alternatives {``--K``, ``--foundation-modulus``}, {``--pressure``,
  ``--tension-group``, ``--fit-tension-group``} and {``--tread-stiffness``,
  ``--tread-compliance``, ``--fit-tension-group``}, an option given on the command line leaves
  the whole group to the command line: the file sets none of it;
- ``calibrate`` takes ``--width`` only with ``--fit-tension-group``; the file sets it only
  then.

``[groups] load_scale`` and ``[foundation] pressure_slope`` have no option; they are for the
library (:class:`~tireshell.band.tire.Tire`).  An error about a value that came from the file
names it: ``--radius (from tire.toml [band] radius) = ...``
(:func:`~tireshell.cli.options.in_user_units`).
"""

from __future__ import annotations

import argparse
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from ..band.groups import foundation_ratio
from ..common.errors import ParameterError
from ..io.tirefile import TireFile, load_tire_file
from .options import Parser

__all__ = [
    "GROUPS",
    "TIRE_DEST",
    "FromFile",
    "add_tire_option",
    "apply_tire_file",
    "resolve_derived",
]

#: Destination of ``--tire``.
TIRE_DEST = "tire"
#: Tire field -> destination of the option of the same meaning.
_DIRECT = {
    "radius": "radius",
    "width": "width",
    "thickness": "thickness",
    "modulus": "modulus",
    "density": "density",
    "tangential_foundation_modulus": "tangential_foundation_modulus",
    "damping": "damping",
}
#: Destinations a tire file can set (a command with one of them takes ``--tire``).
_SETTABLE = {
    *_DIRECT.values(),
    "K",
    "foundation_modulus",
    "pressure",
    "tension_group",
    "tread_stiffness",
    "tread_compliance",
}
#: Alternatives: an option of a group given on the command line leaves the group to it.
GROUPS: tuple[frozenset[str], ...] = (
    frozenset({"K", "foundation_modulus"}),
    frozenset({"pressure", "tension_group", "fit_tension_group"}),
    frozenset({"tread_stiffness", "tread_compliance", "fit_tension_group"}),
)
#: (command, destination) -> the flag without which the command refuses the option.
_ONLY_WITH = {("calibrate", "width"): "fit_tension_group"}


@dataclass
class FromFile:
    """A default set from the tire file.

    Parameters
    ----------
    value : object
        The SI value, or a :class:`_Derived` computed after parsing.
    text : str
        The value as the file gives it (``"316mm"``), for error messages.
    source : str
        Where it came from (``"from tire.toml [band] radius"``).
    """

    value: Any
    text: str
    source: str


@dataclass(frozen=True)
class _Derived:
    """A default computed from the parsed options (``K`` from the band as the user sets it)."""

    compute: Callable[[argparse.Namespace], float]


def add_tire_option(p: Parser) -> None:
    """Add ``--tire FILE`` to a command that has an option a tire file sets.

    A command that declares its own ``--tire`` keeps it (and gets no defaults from it).

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    if TIRE_DEST in p.options or not _SETTABLE & set(p.options):
        return
    p.add_argument(
        "--tire",
        metavar="FILE",
        help="tire file (TOML, see examples/passenger.toml) whose values are the defaults of "
        "this command's options; options given here override it",
    )
    p.takes_tire_file = True  # type: ignore[attr-defined]


def apply_tire_file(tokens: Sequence[str], subparsers: Mapping[str, Parser]) -> dict[str, FromFile]:
    """Read the ``--tire`` file of a command line and set its values as the defaults.

    Parameters
    ----------
    tokens : sequence of str
        The arguments after the program name (the command first).
    subparsers : mapping of str to Parser
        Command name -> its subparser; the command's is modified in place (defaults set,
        required options the file gives made optional).

    Returns
    -------
    dict of str to FromFile
        Destination -> the default set from the file (empty without ``--tire``).

    Raises
    ------
    ParameterError
        Naming ``--tire``, the file and the place in it, when the file is bad.
    """
    if not tokens or tokens[0] not in subparsers:
        return {}
    command, p = tokens[0], subparsers[tokens[0]]
    if not getattr(p, "takes_tire_file", False):
        return {}
    given, path = _given(p, tokens[1:])
    if path is None:
        return {}
    try:
        file = load_tire_file(path)
    except ParameterError as exc:
        raise exc.renamed("--tire" if exc.name == "data file" else f"--tire {exc.name}") from None
    required = {a.dest: a.required for a in p._actions if a.dest in p.options}
    supplied = _defaults(file, command, required, given)
    p.set_defaults(**{dest: v.value for dest, v in supplied.items()})
    for action in p._actions:
        if action.dest in supplied:
            action.required = False
    return supplied


def resolve_derived(
    args: argparse.Namespace,
    supplied: Mapping[str, FromFile],
    options: Mapping[str, str],
    shown: dict[str, tuple[str, str]],
) -> None:
    """Compute the defaults derived from the parsed options, and name the file's values.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options, modified in place (a derived default replaced by its value).
    supplied : mapping of str to FromFile
        What :func:`apply_tire_file` set.
    options : mapping of str to str
        Destination -> option (:attr:`~tireshell.cli.options.Parser.options`).
    shown : dict of str to (str, str)
        Filled in place, first, so that an error in a derivation names the file's values:
        option -> (its text in the file, its source), for every option whose value is the
        file's (for :func:`~tireshell.cli.options.in_user_units`).

    Raises
    ------
    ParameterError
        If a derived value cannot be computed from the options (a ``--thickness`` given that
        is not below the radius), naming the parameter.
    """
    args.tire_file_options = frozenset(supplied)  # what the file set: a model may not use it
    derived = {d: v for d, v in supplied.items() if isinstance(getattr(args, d, None), _Derived)}
    for dest, default in supplied.items():  # what is given is never supplied: all are the file's
        if dest not in derived:
            shown[options[dest]] = (default.text, default.source)
    for dest, default in derived.items():
        value = getattr(args, dest).compute(args)
        setattr(args, dest, value)
        shown[options[dest]] = (repr(value), default.source)


def _given(p: Parser, tokens: Sequence[str]) -> tuple[set[str], str | None]:
    """The destinations of the options on the command line, and the ``--tire`` file."""
    actions = p._option_string_actions
    given: set[str] = set()
    path: str | None = None
    for i, token in enumerate(tokens):
        if not token.startswith("--"):
            continue
        option, eq, text = token.partition("=")
        matches = [s for s in actions if s == option] or [
            s for s in actions if s.startswith(option)
        ]
        if len(matches) != 1:
            continue  # unknown or ambiguous: argparse says so
        action = actions[matches[0]]
        given.add(action.dest)
        if action.dest == TIRE_DEST:
            following = tokens[i + 1] if i + 1 < len(tokens) else "--"
            path = text if eq else (None if following.startswith("--") else following)
    return given, path


def _defaults(
    file: TireFile, command: str, required: Mapping[str, bool], given: set[str]
) -> dict[str, FromFile]:
    """The defaults the file sets on a command with options ``required`` (dest -> required)."""
    entries, tire = file.entries, file.tire
    out: dict[str, FromFile] = {}

    def put(dest: str, field: str) -> None:
        if dest in required and field in entries:
            place, text = entries[field]
            out[dest] = FromFile(getattr(tire, field), text, f"from {file.path} {place}")

    for field, dest in _DIRECT.items():
        put(dest, field)
    band = "thickness" in entries and "modulus" in entries
    if required.get("K"):
        if band and "radius" in entries and "foundation_modulus" in entries:
            out["K"] = FromFile(
                _Derived(_foundation_ratio(file)),
                "",
                f"from {file.path}: K = 12 (k/E)(a/h)^3 with its [foundation] modulus",
            )
        else:
            put("K", "K")
        if not band:
            put("foundation_modulus", "foundation_modulus")
    elif "foundation_modulus" in required:
        put("foundation_modulus", "foundation_modulus")
        if "foundation_modulus" not in out:
            put("K", "K")
    inflated_by_pressure = "inflation_pressure" in entries and band
    if "tension_group" in required and "S" in entries and not inflated_by_pressure:
        put("tension_group", "S")
    else:
        put("pressure", "inflation_pressure")
    if "tread_compliance" in entries and not ("tread_stiffness" in entries and band):
        put("tread_compliance", "tread_compliance")
    else:
        put("tread_stiffness", "tread_stiffness")
    for group in GROUPS:
        if group & given:
            for dest in group:
                out.pop(dest, None)
    for (name, dest), flag in _ONLY_WITH.items():
        if name == command and flag not in given:
            out.pop(dest, None)
    for dest in given:
        out.pop(dest, None)
    return out


def _foundation_ratio(file: TireFile) -> Callable[[argparse.Namespace], float]:
    """``K`` of the file's foundation over the band as the parsed options set it."""
    tire = file.tire

    def compute(args: argparse.Namespace) -> float:
        def band(name: str) -> float:
            value = getattr(args, name, None)
            return float(getattr(tire, name) if value is None else value)

        k = float(tire.foundation_modulus)  # type: ignore[arg-type]
        return float(foundation_ratio(band("radius"), band("thickness"), band("modulus"), k))

    return compute
