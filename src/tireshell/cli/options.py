"""Options shared by the commands, and how the library's parameter names map to them.

Quantities take units (``14.4in``, ``366mm``, ``24psi``, ``165kPa``); a bare number is SI.  An
error from the library names its parameter (``deflection``); the command line names the option
that set it (``--deflection``), found from the parser's own actions, so the two never drift.
"""

from __future__ import annotations

import argparse
import re
from collections.abc import Callable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from typing import Any, NoReturn

from ..common.errors import ParameterError
from ..contact.surfaces import Cleat, Cleats, Drum, DrumCleat, FlatRoad, Profile, Step, Surface
from ..io.profiles import read_profile

__all__ = [
    "SURFACES",
    "GroupSource",
    "Parser",
    "UsageError",
    "add_K",
    "add_band_options",
    "add_radius",
    "add_surface_options",
    "angle",
    "as_option",
    "count",
    "damping",
    "density",
    "force",
    "frequency",
    "given_options",
    "group_errors",
    "in_user_units",
    "layer_stiffness",
    "length",
    "lengths",
    "number",
    "option_name",
    "option_unit",
    "pressure",
    "profile_errors",
    "speed",
    "surface_from",
    "surface_options_left_out",
]

SURFACES = ("flat", "drum", "cleat", "profile", "step", "cleats", "drum-cleat")
#: The options of each surface that no other takes: one given names the surface.
_SURFACE_OPTIONS = {
    "drum": ("drum_radius",),
    "cleat": ("cleat_height", "cleat_width", "cleat_position", "cleat_shape"),
    "profile": ("profile",),
    "step": ("step_height", "step_position", "step_ramp"),
    "cleats": ("cleat_positions",),
    "drum-cleat": ("cleat_angle",),
}
#: The options a surface takes from another: the cleat's cross-section, the drum's radius.
_SHARED_OPTIONS = {
    "cleats": ("cleat_height", "cleat_width", "cleat_shape"),
    "drum-cleat": ("drum_radius", "cleat_height", "cleat_width", "cleat_shape"),
}


class UsageError(Exception):
    """A usage error of a :class:`Parser` made to raise them; ``str()`` is the one line."""


class Parser(argparse.ArgumentParser):
    """argparse with a one-line error message (no usage block) and status 2.

    It records the option that sets each destination (:attr:`options`), so that errors from the
    library can name the option.  With ``raise_usage_errors`` a usage error raises
    :class:`UsageError` instead of exiting (a study runs many command lines in one process).
    """

    def __init__(self, *args: Any, raise_usage_errors: bool = False, **kwargs: Any) -> None:
        self.options: dict[str, str] = {}
        self.raise_usage_errors = raise_usage_errors
        super().__init__(*args, **kwargs)

    def add_argument(self, *args: Any, **kwargs: Any) -> argparse.Action:  # type: ignore[override]
        return self._recorded(super().add_argument(*args, **_with_unit_hint(kwargs)))

    def add_mutually_exclusive_group(self, **kwargs: Any) -> Any:
        group = super().add_mutually_exclusive_group(**kwargs)
        add = group.add_argument

        def recorded(*args: Any, **kw: Any) -> argparse.Action:
            return self._recorded(add(*args, **_with_unit_hint(kw)))

        group.add_argument = recorded  # type: ignore[method-assign]
        return group

    def _recorded(self, action: argparse.Action) -> argparse.Action:
        if action.option_strings:
            self.options[action.dest] = action.option_strings[-1]
        return action

    def error(self, message: str) -> NoReturn:
        # "argument --nodes: --nodes = 'x' is invalid ..." names the option once
        message = re.sub(r"^argument (\S+): (?=\1 = )", "", message)
        line = f"{self.prog}: error: {' '.join(message.split())}"
        if self.raise_usage_errors:
            raise UsageError(line)
        self.exit(2, f"{line}\n")


def _with_unit_hint(kwargs: dict[str, Any]) -> dict[str, Any]:
    """The help of a quantity option ends with the units it takes, e.g. ``[14.4in, 366mm; m]``."""
    kind = _KINDS_OF_CONVERTERS.get(kwargs.get("type"))  # type: ignore[arg-type]
    if kind is None or kwargs.get("help") in (None, argparse.SUPPRESS):
        return kwargs
    from ..io.units import KINDS

    unit = _SI_UNITS.get(kind)
    tail = f"; a bare number is in {unit}" if unit else ""
    example = KINDS[kind][1].replace("%", "%%")  # argparse formats help with %
    return {**kwargs, "help": f"{kwargs['help']} [{example}{tail}]"}


#: Converter made by :func:`_quantity` -> the kind of quantity it reads.
_KINDS_OF_CONVERTERS: dict[Callable[[str], Any], str] = {}


def _quantity(kind: str, name: str) -> Callable[[str], float]:
    _KINDS[name] = kind

    def convert(text: str) -> float:
        from ..io.units import to_si

        try:
            return to_si(text, kind, name)
        except ParameterError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None

    convert.__name__ = kind  # argparse names the type in some messages
    _KINDS_OF_CONVERTERS[convert] = kind
    return convert


def length(name: str) -> Callable[[str], float]:
    """Option type: a length (``14.4in``, ``366mm``; bare numbers in metres).

    Parameters
    ----------
    name : str
        Option name (``"--radius"``), used in the error message.

    Returns
    -------
    callable
        Converter from the option's text to the length [m]; raises
        ``argparse.ArgumentTypeError`` for bad text.
    """
    return _quantity("length", name)


def lengths(name: str) -> Callable[[str], list[float]]:
    """Option type: comma-separated lengths (``5mm,10mm,0.75in``; bare numbers in metres).

    Parameters
    ----------
    name : str
        Option name (``"--cleat-positions"``), used in the error message.

    Returns
    -------
    callable
        Converter from the option's text to the list of lengths [m] (empty items skipped, so
        possibly empty); raises ``argparse.ArgumentTypeError`` for a bad item.

    Examples
    --------
    >>> lengths("--cleat-positions")("0.2,50cm")
    [0.2, 0.5]
    """
    item = length(name)

    def convert(text: str) -> list[float]:
        return [item(part) for part in text.split(",") if part.strip()]

    convert.__name__ = "lengths"
    _KINDS_OF_CONVERTERS[convert] = "length"
    return convert


def pressure(name: str) -> Callable[[str], float]:
    """Option type: a pressure or modulus (``24psi``, ``165kPa``; bare numbers in pascals).

    Parameters
    ----------
    name : str
        Option name (``"--modulus"``), used in the error message.

    Returns
    -------
    callable
        Converter from the option's text to the pressure [Pa]; raises
        ``argparse.ArgumentTypeError`` for bad text.
    """
    return _quantity("pressure", name)


def force(name: str) -> Callable[[str], float]:
    """Option type: a force (``50lbf``, ``0.2kN``; bare numbers in newtons).

    Parameters
    ----------
    name : str
        Option name (``"--load-scatter"``), used in the error message.

    Returns
    -------
    callable
        Converter from the option's text to the force [N]; raises
        ``argparse.ArgumentTypeError`` for bad text.
    """
    return _quantity("force", name)


def number(name: str) -> Callable[[str], float]:
    """Option type: a dimensionless number.

    Parameters
    ----------
    name : str
        Option name (``"--K"``), used in the error message.

    Returns
    -------
    callable
        Converter from the option's text to the number [-]; raises
        ``argparse.ArgumentTypeError`` for bad text.
    """
    return _quantity("dimensionless", name)


def density(name: str) -> Callable[[str], float]:
    """Option type: a density (``1100kg/m**3``; bare numbers in kg/m^3).

    Parameters
    ----------
    name : str
        Option name (``"--density"``), used in the error message.

    Returns
    -------
    callable
        Converter from the option's text to the density [kg/m^3]; raises
        ``argparse.ArgumentTypeError`` for bad text.
    """
    return _quantity("density", name)


def speed(name: str) -> Callable[[str], float]:
    """Option type: a speed (``40km/h``, ``11m/s``; bare numbers in m/s).

    Parameters
    ----------
    name : str
        Option name (``"--speed"``), used in the error message.

    Returns
    -------
    callable
        Converter from the option's text to the speed [m/s]; raises
        ``argparse.ArgumentTypeError`` for bad text.
    """
    return _quantity("speed", name)


def damping(name: str) -> Callable[[str], float]:
    """Option type: a damping coefficient, pressure per unit rate (``2e3Pa*s``; bare: Pa s).

    Parameters
    ----------
    name : str
        Option name (``"--damping"``), used in the error message.

    Returns
    -------
    callable
        Converter from the option's text to the damping [Pa s]; raises
        ``argparse.ArgumentTypeError`` for bad text.
    """
    return _quantity("damping", name)


def layer_stiffness(name: str) -> Callable[[str], float]:
    """Option type: a layer stiffness, pressure per unit compression (``500MPa/m``; bare: Pa/m).

    Parameters
    ----------
    name : str
        Option name (``"--tread-stiffness"``), used in the error message.

    Returns
    -------
    callable
        Converter from the option's text to the stiffness [Pa/m]; raises
        ``argparse.ArgumentTypeError`` for bad text.
    """
    return _quantity("layer_stiffness", name)


def frequency(name: str) -> Callable[[str], float]:
    """Option type: a frequency (``80Hz``, ``1.2kHz``; bare numbers in hertz).

    Parameters
    ----------
    name : str
        Option name (``"--f-max"``), used in the error message.

    Returns
    -------
    callable
        Converter from the option's text to the frequency [Hz]; raises
        ``argparse.ArgumentTypeError`` for bad text.
    """
    return _quantity("frequency", name)


def angle(name: str) -> Callable[[str], float]:
    """Option type: an angle (``90deg``, ``1.5rad``; bare numbers in radians).

    Parameters
    ----------
    name : str
        Option name (``"--angle"``), used in the error message.

    Returns
    -------
    callable
        Converter from the option's text to the angle [rad]; raises
        ``argparse.ArgumentTypeError`` for bad text.
    """
    return _quantity("angle", name)


def count(name: str) -> Callable[[str], int]:
    """Option type: a whole number written in ASCII digits (``4096``), nothing else.

    Python's ``int`` would also take ``４０９６``, ``4_096`` and `` 4096 ``; a count typed by a
    user is plain digits with an optional sign, at most 9 of them.

    Parameters
    ----------
    name : str
        Option name (``"--nodes"``), used in the error message.

    Returns
    -------
    callable
        Converter from the option's text to the integer; raises
        ``argparse.ArgumentTypeError`` for bad text.

    Examples
    --------
    >>> count("--nodes")("4096")
    4096
    """

    def convert(text: str) -> int:
        if _COUNT.fullmatch(text) is None:
            error = ParameterError(name, text, "a whole number in digits 0-9, such as 4096")
            raise argparse.ArgumentTypeError(str(error))
        return int(text)

    convert.__name__ = "count"
    return convert


_COUNT = re.compile(r"[+-]?[0-9]{1,9}", re.ASCII)


def add_radius(p: argparse.ArgumentParser, required: bool = True) -> None:
    """``--radius``, required by every command that has a band (unless it has another source).

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    required : bool
        Whether the option must be given (``fit --tir`` takes the file's).
    """
    p.add_argument(
        "--radius",
        required=required,
        type=length("--radius"),
        help="running-band radius a (unloaded)",
    )


def add_K(p: argparse.ArgumentParser, required: bool = True, help: str | None = None) -> None:
    """``--K``, the foundation ratio.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    required : bool
        Whether the option must be given.
    help : str, optional
        Its help text (default: the definition, Eq. 17).
    """
    p.add_argument(
        "--K", required=required, type=number("--K"), help=help or "kbar/alpha^2, Eq. (17)"
    )


def add_band_options(p: argparse.ArgumentParser) -> None:
    """``--width``, ``--thickness``, ``--modulus``, ``--foundation-modulus``: forces in newtons.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's subparser, modified in place.
    """
    p.add_argument("--width", type=length("--width"), help="band width b, for forces")
    p.add_argument("--thickness", type=length("--thickness"), help="band thickness h")
    p.add_argument("--modulus", type=pressure("--modulus"), help="Young's modulus E of the band")
    p.add_argument(
        "--foundation-modulus",
        type=pressure("--foundation-modulus"),
        help="foundation modulus k [pressure per unit w/a], instead of --thickness/--modulus",
    )


def add_surface_options(p: argparse.ArgumentParser) -> None:
    """The surface: ``--surface`` and the options of each kind.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's subparser, modified in place.
    """
    p.add_argument(
        "--surface",
        choices=SURFACES,
        help="default: the one whose options are given, else flat (a drum-cleat needs "
        "--cleat-angle or --surface, cleats --cleat-positions)",
    )
    p.add_argument("--drum-radius", type=length("--drum-radius"), help="test wheel under the tire")
    p.add_argument(
        "--cleat-height", type=length("--cleat-height"), help="bar across the road or the drum"
    )
    p.add_argument(
        "--cleat-width",
        type=length("--cleat-width"),
        help="its width (on a drum, the arc it covers, less than half the drum)",
    )
    p.add_argument(
        "--cleat-position",
        type=length("--cleat-position"),
        help="centre of the cleat ahead of the axle (default 0)",
    )
    p.add_argument("--cleat-shape", choices=("rect", "round"), help="default rect")
    p.add_argument(
        "--cleat-positions",
        type=lengths("--cleat-positions"),
        help="--surface cleats: centres of the cleats ahead of the axle, comma-separated, "
        "e.g. 0.2,0.5,0.8 (each --cleat-height by --cleat-width; they must not overlap)",
    )
    p.add_argument(
        "--cleat-angle",
        type=angle("--cleat-angle"),
        help="--surface drum-cleat: the cleat's centre on the drum, the angle from the drum's "
        "top at its centre, positive ahead (the arc --drum-radius x angle ahead; default 0)",
    )
    p.add_argument(
        "--step-height",
        type=length("--step-height"),
        help="--surface step: the road beyond the step is this much higher (negative: lower)",
    )
    p.add_argument(
        "--step-position",
        type=length("--step-position"),
        help="the step (the middle of its ramp) ahead of the axle (default 0)",
    )
    p.add_argument(
        "--step-ramp",
        type=length("--step-ramp"),
        help="horizontal length of a straight ramp instead of a vertical wall (default 0)",
    )
    p.add_argument("--profile", help="CSV with columns 'x [unit]' and 'elevation [unit]'")


#: How a dimensionless group the library names is set: the option that gives it directly, the
#: destination of the option that sets it from dimensions, and the group's formula.
GroupSource = tuple[str, str, str]


@contextmanager
def group_errors(args: argparse.Namespace, groups: Mapping[str, GroupSource]) -> Iterator[None]:
    """Name the option that set a group in the errors about the group raised inside the block.

    An error about a group of ``groups`` (``S``, ``K``, ``tread_compliance``, ...) is one about
    the option that set it from dimensions (``--pressure``: its value, and the group's
    formula, value and range), or about the option that gave it directly.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options.
    groups : mapping of str to (str, str, str)
        Library name -> (direct option, destination of the dimensional option, formula).

    Yields
    ------
    None
        The block runs inside.

    Raises
    ------
    ParameterError
        An error about a group raised in the block, named by its option.
    """
    try:
        yield
    except ParameterError as exc:
        if exc.name not in groups:
            raise
        direct, dest, formula = groups[exc.name]
        value = getattr(args, dest, None)
        if value is None:
            raise exc.renamed(direct) from None
        here = f" (here {exc.value:.6g})" if isinstance(exc.value, int | float) else ""
        raise ParameterError(
            option_name(dest), value, f"such that {formula}{here} is {exc.valid}", exc.where
        ) from None


def option_name(dest: str) -> str:
    """The option spelt from a destination or library parameter name.

    Parameters
    ----------
    dest : str
        The destination (``"cleat_height"``).

    Returns
    -------
    str
        The option (``"--cleat-height"``).

    Examples
    --------
    >>> option_name("foundation_modulus")
    '--foundation-modulus'
    """
    return "--" + dest.replace("_", "-")


def _surface_kind(args: argparse.Namespace) -> str:
    """The surface asked for: ``--surface``, or the one whose options are given (else flat)."""
    given = {
        kind: [o for o in opts if getattr(args, o) is not None]
        for kind, opts in _SURFACE_OPTIONS.items()
    }
    kinds = [k for k, opts in given.items() if opts]
    if args.surface is not None:
        kind = str(args.surface)
    elif any(k in _SHARED_OPTIONS for k in kinds):  # one that also takes another's options
        kind = next(k for k in kinds if k in _SHARED_OPTIONS)
    elif len(kinds) > 1:
        dest = given[kinds[1]][0]
        raise ParameterError(
            option_name(dest),
            getattr(args, dest),
            f"not mixed with {option_name(given[kinds[0]][0])} (options of another surface)",
        )
    else:
        return kinds[0] if kinds else "flat"
    takes = _surface_takes(kind)
    for dest in (o for k in kinds for o in given[k]):
        if dest in takes:
            continue
        if args.surface is None:
            valid = f"not mixed with {option_name(given[kind][0])} (options of another surface)"
        else:
            users = " or ".join(k for k in SURFACES if dest in _surface_takes(k))
            valid = f"used only with --surface {users}, not --surface {kind}"
        raise ParameterError(option_name(dest), getattr(args, dest), valid)
    return kind


def surface_options_left_out(kind: str) -> frozenset[str]:
    """The destinations of the surface options that surface ``kind`` does not take.

    A study over surfaces gives each case only its own surface's options.

    Parameters
    ----------
    kind : str
        One of :data:`SURFACES`.

    Returns
    -------
    frozenset of str
        The other surfaces' options (``drum_radius`` for ``"flat"``).

    Examples
    --------
    >>> sorted(surface_options_left_out("drum"))[:3]
    ['cleat_angle', 'cleat_height', 'cleat_position']
    """
    every = {d for dests in (*_SURFACE_OPTIONS.values(), *_SHARED_OPTIONS.values()) for d in dests}
    return frozenset(every - set(_surface_takes(kind)))


def _surface_takes(kind: str) -> tuple[str, ...]:
    """The destinations of the options of surface ``kind``."""
    return _SURFACE_OPTIONS.get(kind, ()) + _SHARED_OPTIONS.get(kind, ())


def _need(args: argparse.Namespace, kind: str, *dests: str) -> None:
    """Refuse a missing option that surface ``kind`` needs."""
    for dest in dests:
        if getattr(args, dest) is None:
            raise ParameterError(option_name(dest), None, f"given with --surface {kind}")


def surface_from(args: argparse.Namespace) -> tuple[Surface, dict[str, Any]]:
    """The surface from the options and its JSON description.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options: ``surface`` and the options of each kind (``drum_radius``,
        ``cleat_height``, ``cleat_width``, ``cleat_position`` [m], ``cleat_shape``,
        ``cleat_positions`` (a list [m]), ``cleat_angle`` [rad], ``step_height``,
        ``step_position``, ``step_ramp`` [m], ``profile``).

    Returns
    -------
    surface : Surface
        The road surface (lengths [m]).
    info : dict
        Its description for the JSON payload: ``"type"`` and its dimensions (keys suffixed
        ``_m`` [m], ``_rad`` [rad]), or the profile's file and number of points.

    Raises
    ------
    ParameterError
        If options of two surfaces are mixed, or an option the surface needs is missing.
    """
    kind = _surface_kind(args)
    info: dict[str, Any] = {"type": kind}
    if kind == "flat":
        return FlatRoad(), info
    if kind == "drum":
        _need(args, kind, "drum_radius")
        info["drum_radius_m"] = args.drum_radius
        return Drum(args.drum_radius), info
    if kind == "step":
        _need(args, kind, "step_height")
        position = 0.0 if args.step_position is None else args.step_position
        ramp = 0.0 if args.step_ramp is None else args.step_ramp
        info.update(step_height_m=args.step_height, step_position_m=position, step_ramp_m=ramp)
        return Step(args.step_height, position, ramp), info
    if kind in ("cleat", "cleats", "drum-cleat"):
        return _cleat_surface(args, kind, info)
    if args.profile is None:
        raise ParameterError("--profile", None, "a CSV file given with --surface profile")
    with profile_errors(args.profile):
        surface: Profile = read_profile(args.profile)
    info.update(profile=str(args.profile), profile_points=int(surface.x.size))
    return surface, info


def _cleat_surface(
    args: argparse.Namespace, kind: str, info: dict[str, Any]
) -> tuple[Surface, dict[str, Any]]:
    """A cleat on the road, a row of them, or a cleat on a drum, and its description."""
    carrier = {"cleats": ("cleat_positions",), "drum-cleat": ("drum_radius",)}
    _need(args, kind, *carrier.get(kind, ()), "cleat_height", "cleat_width")
    shape = "rect" if args.cleat_shape is None else args.cleat_shape
    section = {"cleat_height_m": args.cleat_height, "cleat_width_m": args.cleat_width}
    if kind == "cleats":
        if not args.cleat_positions:  # only commas
            raise ParameterError("--cleat-positions", "", "a comma-separated list such as 0.2,0.5")
        info.update(cleat_positions_m=list(args.cleat_positions), **section, cleat_shape=shape)
        cleats = Cleats.across(args.cleat_positions, args.cleat_height, args.cleat_width, shape)
        return cleats, info
    if kind == "drum-cleat":
        angle = 0.0 if args.cleat_angle is None else args.cleat_angle
        info.update(
            drum_radius_m=args.drum_radius, **section, cleat_angle_rad=angle, cleat_shape=shape
        )
        surface = DrumCleat(args.drum_radius, args.cleat_height, args.cleat_width, angle, shape)
        return surface, info
    position = 0.0 if args.cleat_position is None else args.cleat_position
    info.update(**section, cleat_position_m=position, cleat_shape=shape)
    return Cleat(args.cleat_height, args.cleat_width, position, shape), info


@contextmanager
def profile_errors(path: str | None) -> Iterator[None]:
    """Name ``--profile`` and its file in errors about the profile raised inside the block.

    Parameters
    ----------
    path : str or None
        The ``--profile`` file (None: errors pass unchanged).

    Yields
    ------
    None
        The block runs inside.
    """
    try:
        yield
    except ParameterError as exc:
        if path is None or exc.name.startswith("-"):
            raise
        if exc.name == str(path) or exc.name.startswith(f"{path}:"):
            raise exc.renamed(f"--profile {exc.name}") from None
        if exc.name.startswith("profile"):
            raise exc.renamed(f"--profile {path}: {exc.name}") from None
        raise


def as_option(
    exc: ParameterError, options: Mapping[str, str], aliases: Mapping[str, str] = {}
) -> ParameterError:
    """The same error naming the option that set the parameter.

    ``options`` maps destinations to options (:attr:`Parser.options`); ``aliases`` maps library
    names that differ from a destination (``patch_lengths`` read from ``--data``) to the option.

    Parameters
    ----------
    exc : ParameterError
        The error from the library, naming a parameter.
    options : mapping of str to str
        Destination -> option (``"deflection"`` -> ``"--deflection"``).
    aliases : mapping of str to str
        Library parameter name -> option, for names that are not a destination.

    Returns
    -------
    ParameterError
        A copy naming the option, or ``exc`` itself when it already names an option or no
        option set the parameter.
    """
    if exc.name.startswith("-"):
        return exc
    parts = [p.replace(" ", "_") for p in exc.name.split(", ")]
    if len(parts) > 1 and any(p in options for p in parts):
        # a result of several parameters (a load scale that underflows): name them all
        return exc.renamed(", ".join(options.get(p, p) for p in parts))
    name = exc.name.split(" ", 1)[0]
    if name in aliases:
        return exc.renamed(aliases[name] + exc.name[len(name) :])
    if exc.name.replace(" ", "_") in options:
        return exc.renamed(options[exc.name.replace(" ", "_")])
    return exc


class _Shown(str):
    """Text shown as it is in an error message (not quoted as a string would be)."""

    def __repr__(self) -> str:
        return str(self)


#: SI unit of the values of each option type, named in error messages.
_SI_UNITS = {
    "length": "m",
    "pressure": "Pa",
    "force": "N",
    "stiffness": "N/m",
    "density": "kg/m^3",
    "speed": "m/s",
    "damping": "Pa s",
    "layer_stiffness": "Pa/m",
    "frequency": "Hz",
    "angle": "rad",
    "mass": "kg",
    "time": "s",
    "line_damping": "N s/m",
}


def option_unit(action: argparse.Action) -> str | None:
    """The SI unit of an option's values: ``"1"`` for a number, None if it takes no quantity.

    Parameters
    ----------
    action : argparse.Action
        The option, as the parser holds it.

    Returns
    -------
    str or None
        The unit its bare numbers are in (``"m"`` for ``--radius``).

    Examples
    --------
    >>> p = Parser()
    >>> option_unit(p.add_argument("--radius", type=length("--radius")))
    'm'
    >>> option_unit(p.add_argument("--K", type=number("--K"))), option_unit(p.add_argument("--m"))
    ('1', None)
    """
    kind = _KINDS_OF_CONVERTERS.get(action.type)  # type: ignore[arg-type]
    if kind is None:
        return None
    return "1" if kind == "dimensionless" else _SI_UNITS.get(kind, "1")


def given_options(tokens: Sequence[str]) -> dict[str, str | None]:
    """The options in a command line and the text given for each (``""`` for a flag).

    Parameters
    ----------
    tokens : sequence of str
        The arguments after the program name (``["contact", "--radius=14in", "--K", "3"]``).

    Returns
    -------
    dict of str to str or None
        Option -> the text of its (last) value, None for a flag.

    Examples
    --------
    >>> given_options(["contact", "--radius=14in", "--K", "336", "--json", "--data="])
    {'--radius': '14in', '--K': '336', '--json': None, '--data': ''}
    """
    given: dict[str, str | None] = {}
    for i, token in enumerate(tokens):
        if not token.startswith("--"):
            continue
        option, eq, text = token.partition("=")
        value: str | None = text
        if not eq:
            following = tokens[i + 1] if i + 1 < len(tokens) else None
            value = None if following is None or following.startswith("--") else following
        given[option] = value
    return given


def in_user_units(
    exc: ParameterError,
    args: argparse.Namespace,
    tokens: Sequence[str],
    from_file: Mapping[str, tuple[str, str]] | None = None,
) -> ParameterError:
    """The error as the user should read it: the option, the text typed and its SI value.

    An error about an option's value shows the text given (``30in``) with the SI value the
    library checked (``0.762 m``), and names the SI unit of the valid range; an error about a
    file (``data file``, ``output``) names the option that gave it; a result that is not
    finite names the options given.

    Parameters
    ----------
    exc : ParameterError
        The error, already naming the option where one set the parameter (:func:`as_option`).
    args : argparse.Namespace
        The parsed options.
    tokens : sequence of str
        The command line, for the text the user typed.
    from_file : mapping of str to (str, str), optional
        Options whose value came from a file (``--tire``) -> (the text there, where it came
        from: ``"from tire.toml [band] radius"``); an error about one names its source.

    Returns
    -------
    ParameterError
        The error to print.
    """
    from_file = from_file or {}
    typed = given_options(tokens)
    named = _in_user_units(exc, args, {**{o: t for o, (t, _) in from_file.items()}, **typed})
    if named.name in from_file and named.name not in typed:
        return named.renamed(f"{named.name} ({from_file[named.name][1]})")
    return named


def _in_user_units(
    exc: ParameterError, args: argparse.Namespace, given: Mapping[str, str | None]
) -> ParameterError:
    """:func:`in_user_units` with the text given for each option (typed, or from a file)."""
    if exc.name in ("data file", "output"):
        for option, given_text in given.items():
            if given_text is not None and given_text == str(exc.value):
                return exc.renamed(option)
    if exc.name == "input":
        files = ("--out", "--plot", "--patch-plot", "--data", "--loads", "--profile")
        numbers = [o for o, t in given.items() if t and o not in files]
        return exc.renamed("/".join(numbers) or "input")
    text = given.get(exc.name) or ""
    dest = exc.name.lstrip("-").replace("-", "_")
    parsed = getattr(args, dest, None)
    if not text or not isinstance(parsed, float) or parsed != exc.value:
        return exc
    unit = _SI_UNITS.get(_option_kind(exc.name))
    if unit is None:  # a number: show it as typed
        return ParameterError(exc.name, _Shown(text), exc.valid, exc.where)
    bare = not any(c.isalpha() for c in text.lower().replace("e", ""))  # a number: SI already
    shown = _Shown(text if bare else f"{text} ({parsed:.6g} {unit})")
    # a range on a group the option sets ("such that S = ... is ...") is not in the option's unit
    derived = exc.valid.startswith("such that")
    numeric = any(c.isdigit() for c in exc.valid) and f" {unit}" not in exc.valid and not derived
    valid = f"{exc.valid} [{unit}]" if numeric else exc.valid
    return ParameterError(exc.name, shown, valid, exc.where)


#: Option -> the kind of quantity its converter reads, filled as the converters are made.
_KINDS: dict[str, str] = {}


def _option_kind(option: str) -> str:
    return _KINDS.get(option, "")


def quantity(kind: str, name: str) -> Callable[[str], float]:
    """Option type: a quantity of any kind of :data:`~tireshell.io.units.KINDS` (SI result).

    Parameters
    ----------
    kind : str
        The kind (``"mass"``, ``"stiffness"``, ...).
    name : str
        Option name, used in the error message.

    Returns
    -------
    callable
        Converter from the option's text to the value in SI units; raises
        ``argparse.ArgumentTypeError`` for bad text.

    Examples
    --------
    >>> quantity("mass", "--unsprung-mass")("88lb") > 39.9
    True
    """
    return _quantity(kind, name)
