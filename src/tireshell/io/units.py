"""Units at the boundary: parse user quantities into SI floats with pint.

The computing core takes SI floats; this module is the thin layer that turns ``"14.4in"``,
``"165kPa"`` or ``"24psi"`` into metres or pascals, and names the parameter when the text or its
unit is wrong.  A bare number is taken as SI.  pint is imported on first use only.

Examples
--------
>>> to_si("14.4in", "length", "radius")
0.36576
>>> to_si("3", "pressure", "pressure")
3.0
"""

from __future__ import annotations

import math
import re
import sys
from functools import cache
from typing import Any

from ..common.errors import ParameterError

__all__ = [
    "KINDS",
    "MAX_POWER",
    "MAX_TEXT",
    "from_si",
    "parse_quantity",
    "registry",
    "si_factor",
    "to_si",
]

#: The dimension of the angle units (pint counts angles as dimensionless, so that a ratio such
#: as ``--K`` would take ``3deg``; here an angle is of its own kind).
_ANGLE = "[angle]"
#: Angle units [rad per unit].
_ANGLE_UNITS = {"deg": math.pi / 180.0, "rad": 1.0}

#: Physical kinds accepted by the CLI and the data files, with an example unit each.
KINDS: dict[str, tuple[str, str]] = {
    "length": ("[length]", "14.4in, 366mm or 0.366m"),
    "pressure": ("[mass] / [length] / [time] ** 2", "24psi, 165kPa or 1.65e5Pa"),
    "force": ("[length] * [mass] / [time] ** 2", "1200lbf, 5.3kN or 5300N"),
    "stiffness": ("[mass] / [time] ** 2", "1500lbf/in or 260kN/m"),
    "dimensionless": ("", "336, 0.06 or 6%"),
    "density": ("[mass] / [length] ** 3", "1100kg/m**3 or 1.1g/cm**3"),
    "speed": ("[length] / [time]", "40km/h, 25mph or 11m/s"),
    "damping": ("[mass] / [length] / [time]", "2e3Pa*s or 2kPa*s"),
    "layer_stiffness": ("[mass] / [length] ** 2 / [time] ** 2", "500MPa/m or 1800psi/in"),
    "frequency": ("1 / [time]", "80Hz, 1.2kHz or 80"),
    "angle": (_ANGLE, "90deg, 1.5rad or 1.5"),
    "mass": ("[mass]", "40kg or 88lb"),
    "time": ("[time]", "0.5s or 20ms"),
    "line_damping": ("[mass] / [time]", "1500N*s/m or 8.6lbf*s/in"),
}


@cache
def registry() -> Any:
    """The shared pint registry (created on first use).

    Returns
    -------
    pint.UnitRegistry
        The registry, with the short pretty format by default.
    """
    import pint

    ureg: Any = pint.UnitRegistry()
    ureg.formatter.default_format = "~P"
    return ureg


def _check_kind(kind: str) -> str:
    if kind not in KINDS:
        raise ParameterError("kind", kind, f"one of {sorted(KINDS)}")
    return KINDS[kind][0]


def to_si(text: str | float, kind: str, name: str) -> float:
    """SI value of a quantity given as text with a unit (``"14.4in"``) or a bare SI number.

    The text must follow the grammar of :func:`parse_quantity`: one decimal number, then
    optionally one unit; nothing is evaluated.

    Parameters
    ----------
    text : str or float
        The quantity.  A number without a unit is SI.
    kind : str
        One of :data:`KINDS` (``"length"``, ``"pressure"``, ...).
    name : str
        Parameter name, for the error message.

    Returns
    -------
    float
        The value in SI units of ``kind``: [m], [Pa], [N], [N/m] or [-].

    Raises
    ------
    ParameterError
        Text outside the grammar, an unknown unit, a unit of another kind, or a value that is
        not finite (or would not be once converted).

    Examples
    --------
    >>> round(to_si("1500lbf/in", "stiffness", "k"))
    262690
    >>> to_si("14,43in", "length", "--radius")
    Traceback (most recent call last):
    ...
    tireshell.common.errors.ParameterError: --radius = '14,43in' is invalid: must be one decimal ...
    """
    _check_kind(kind)
    if isinstance(text, bool) or not isinstance(text, int | float | str):
        raise ParameterError(name, text, f"a number or a quantity text such as {KINDS[kind][1]}")
    if isinstance(text, str):
        magnitude, unit = parse_quantity(text, kind, name)
        value = magnitude * (1.0 if unit is None else si_factor(unit, kind, name, text))
        if value == 0.0 and magnitude != 0.0:
            raise ParameterError(name, text, f"a {kind} that is 0 or not too small for a float")
    else:
        value = float(text)
    if not math.isfinite(value):
        raise ParameterError(name, text, f"a finite {kind} such as {KINDS[kind][1]}")
    return value


def parse_quantity(text: str, kind: str, name: str) -> tuple[float, str | None]:
    """Split quantity text into its number and its unit, by the strict grammar.

    The grammar: optional sign, ASCII decimal digits with an optional point and exponent
    (``-1.5e-3``), then optionally spaces and a unit (:func:`si_factor`), and nothing else.
    Arithmetic, names other than units, Unicode digits, infinities, NaN, decimal commas and
    inner spaces are refused, and the text is at most :data:`MAX_TEXT` characters, so that no
    input can make the parser compute.

    Parameters
    ----------
    text : str
        The quantity (``"14.4in"``, ``"366 mm"``, ``"3e4psi"``, ``"336"``).
    kind : str
        One of :data:`KINDS`, for the example in the error message.
    name : str
        Parameter name, for the error message.

    Returns
    -------
    magnitude : float
        The number [in the unit given].
    unit : str or None
        The unit text, None when there is none.

    Raises
    ------
    ParameterError
        If the text is not one number and an optional unit, or the number is not finite.

    Examples
    --------
    >>> parse_quantity("366 mm", "length", "x")
    (366.0, 'mm')
    >>> parse_quantity("-2.5e-3", "length", "x")
    (-0.0025, None)
    """
    valid = f"one decimal number and an optional unit, such as {KINDS[kind][1]}"
    match = _QUANTITY.fullmatch(text.strip()) if len(text) <= MAX_TEXT else None
    if match is None:
        raise ParameterError(name, text, valid)
    number = match.group("number")
    magnitude = float(number)
    mantissa = number.lower().split("e")[0]
    if not math.isfinite(magnitude) or (magnitude == 0.0 and mantissa.strip("+-0.")):
        raise ParameterError(
            name, text, f"a number of magnitude at most {_FLOAT_MAX:.3g} that does not round to 0"
        )
    return magnitude, match.group("unit")


def from_si(value: float, unit: str) -> float:
    """Convert an SI value to ``unit`` of the same kind.

    Parameters
    ----------
    value : float
        The value in SI units ([m], [Pa], [N], ...).
    unit : str
        Target unit (``"in"``, ``"mm"``, ``"psi"``, ``"lbf"``, ...).

    Returns
    -------
    float
        ``value`` in ``unit``.

    Raises
    ------
    ParameterError
        If ``unit`` is unknown.

    Examples
    --------
    >>> round(from_si(0.0254, "in"), 12)
    1.0
    """
    return value / si_factor(unit, None, "unit")


def si_factor(unit: str, kind: str | None, name: str, text: str | None = None) -> float:
    """SI value of one ``unit`` (``"in"`` -> 0.0254), checking it is of ``kind`` if given.

    A unit is registry unit names (with their prefixes and plurals: ``in``, ``mm``, ``psi``,
    ``lbf``, ``kPa``, ``km``, ``h``) joined by ``*`` and ``/``, each with an optional small
    integer power (``**2`` or ``^2``, at most :data:`MAX_POWER` in size): ``lbf/in``, ``km/h``,
    ``Pa*s``, ``N/m**2``, ``1/m``.  ``%`` is a per cent.  An empty unit, ``-`` or ``1`` means
    dimensionless.  Nothing else is accepted, and nothing is evaluated.

    Parameters
    ----------
    unit : str
        The unit (``"in"``, ``"kPa"``, ``""`` for dimensionless).
    kind : str or None
        One of :data:`KINDS` that ``unit`` must be of; None accepts any unit.
    name : str
        Parameter name, for the error message.
    text : str, optional
        The whole text the unit came from, shown in the error message (default ``unit``).

    Returns
    -------
    float
        The SI value of one ``unit`` ([m], [Pa], [N], [N/m] or [-] per unit).

    Raises
    ------
    ParameterError
        If ``unit`` is not of the grammar, names no known unit, or is not of ``kind``.

    Examples
    --------
    >>> si_factor("mm", "length", "x")
    0.001
    >>> round(si_factor("lbf/in**2", "pressure", "x"), 6)  # the psi
    6894.757293
    """
    shown = unit if text is None else text
    example = KINDS[kind][1] if kind else "in, mm, psi or kPa"
    dimensionality = _check_kind(kind) if kind is not None else None
    stripped = unit.strip()
    if stripped in ("", "-", "1"):
        stripped = "%0"  # dimensionless: a factor of one
    factor, dims = _unit_factor(stripped, name, shown, f"a known unit, such as {example}")
    if dimensionality is not None and dims != _dimensions(dimensionality):
        raise ParameterError(name, shown, f"a unit of {kind}, such as {example}")
    return factor


#: Longest quantity text accepted [characters].
MAX_TEXT = 64
#: Largest power of a unit name accepted (``in**3``).
MAX_POWER = 4
_FLOAT_MAX = sys.float_info.max
_NAME = r"(?:[A-Za-zµΩ][A-Za-z_µΩ]*|%)"
_POWER = r"(?:(?:\*\*|\^)[+-]?[0-9])"
_UNIT = rf"(?:{_NAME}{_POWER}?|1(?=/))(?:[*/]{_NAME}{_POWER}?)*"  # 1/m: a reciprocal
_NUMBER = r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?"
_QUANTITY = re.compile(rf"(?P<number>{_NUMBER})(?: *(?P<unit>{_UNIT}))?", re.ASCII)
_UNIT_TEXT = re.compile(_UNIT, re.ASCII)
_FACTOR = re.compile(rf"(?P<op>^|[*/])(?P<name>{_NAME})(?:(?:\*\*|\^)(?P<power>[+-]?[0-9]))?")


def _unit_factor(unit: str, name: str, shown: str, valid: str) -> tuple[float, dict[str, float]]:
    """SI factor and dimensions of a unit of the grammar of :func:`si_factor`."""
    if unit == "%0":
        return 1.0, {}
    if _UNIT_TEXT.fullmatch(unit) is None:
        raise ParameterError(name, shown, valid)
    factor, dims = 1.0, dict[str, float]()
    for match in _FACTOR.finditer(unit):
        power = (-1 if match.group("op") == "/" else 1) * int(match.group("power") or 1)
        if not 0 < abs(power) <= MAX_POWER:
            raise ParameterError(name, shown, f"unit powers from 1 to {MAX_POWER}")
        one, one_dims = _unit_name(match.group("name"), name, shown, valid)
        factor *= one**power
        for dim, exponent in one_dims.items():
            dims[dim] = dims.get(dim, 0.0) + power * exponent
    return factor, {d: e for d, e in dims.items() if e != 0}


@cache
def _unit_name_cached(unit: str) -> tuple[float, tuple[tuple[str, float], ...]] | None:
    if unit in _ANGLE_UNITS:
        return _ANGLE_UNITS[unit], ((_ANGLE, 1.0),)
    ureg = registry()
    if unit == "%":
        unit = "percent"
    if unit not in ureg:
        return None
    units = ureg.parse_units(unit)
    base = ureg.Quantity(1.0, units).to_base_units()
    if ureg.Quantity(2.0, units).to_base_units().magnitude != 2.0 * base.magnitude:
        return None  # an offset unit (degC) is no factor
    if base.dimensionless and unit != "percent":
        return None  # constants (pi, dozen) are arithmetic, not units
    return float(base.magnitude), tuple(sorted(dict(base.dimensionality).items()))


def _unit_name(unit: str, name: str, shown: str, valid: str) -> tuple[float, dict[str, float]]:
    found = _unit_name_cached(unit)
    if found is None:
        raise ParameterError(name, shown, valid)
    return found[0], dict(found[1])


@cache
def _dimensions(dimensionality: str) -> dict[str, float]:
    if not dimensionality:
        return {}
    if dimensionality == _ANGLE:
        return {_ANGLE: 1.0}
    return dict(registry().get_dimensionality(dimensionality))
