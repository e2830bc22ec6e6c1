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
from functools import cache
from typing import Any

from ..common.errors import ParameterError

__all__ = ["KINDS", "from_si", "registry", "si_factor", "to_si"]

#: Physical kinds accepted by the CLI and the data files, with an example unit each.
KINDS: dict[str, tuple[str, str]] = {
    "length": ("[length]", "14.4in, 366mm or 0.366m"),
    "pressure": ("[mass] / [length] / [time] ** 2", "24psi, 165kPa or 1.65e5Pa"),
    "force": ("[length] * [mass] / [time] ** 2", "1200lbf, 5.3kN or 5300N"),
    "stiffness": ("[mass] / [time] ** 2", "1500lbf/in or 260kN/m"),
    "dimensionless": ("", "336, 0.06 or 6%"),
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
        Unknown unit, malformed number, wrong kind of unit, or a non-finite value.
    """
    dimensionality = _check_kind(kind)
    example = KINDS[kind][1]
    if isinstance(text, int | float):
        value = float(text)
    else:
        value = _parse(str(text).strip(), dimensionality, name, example)
    if not math.isfinite(value):
        raise ParameterError(name, text, f"a finite {kind} such as {example}")
    return value


def _parse(text: str, dimensionality: str, name: str, example: str) -> float:
    try:
        return float(text)
    except ValueError:
        pass
    ureg = registry()
    # a dimensionless number needs no unit; the others need one of the right kind
    wanted = "a number" if not dimensionality else "a number with a known unit"
    quantity = _quantity(lambda: ureg.Quantity(text), name, text, f"{wanted}, such as {example}")
    if not isinstance(quantity, ureg.Quantity):
        return float(quantity)
    if not _has_dimensionality(quantity, dimensionality):
        raise ParameterError(name, text, f"a quantity with units like {example}")
    return float(quantity.to_base_units().magnitude)


def _quantity(make: Any, name: str, text: str, valid: str) -> Any:
    import pint

    try:
        return make()
    except (pint.errors.PintError, ValueError, SyntaxError, TypeError, AttributeError):
        raise ParameterError(name, text, valid) from None


def _has_dimensionality(quantity: Any, dimensionality: str) -> bool:
    return (
        bool(quantity.dimensionless) if not dimensionality else bool(quantity.check(dimensionality))
    )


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


def si_factor(unit: str, kind: str | None, name: str) -> float:
    """SI value of one ``unit`` (``"in"`` -> 0.0254), checking it is of ``kind`` if given.

    An empty unit, ``-`` or ``1`` means dimensionless.

    Parameters
    ----------
    unit : str
        The unit (``"in"``, ``"kPa"``, ``""`` for dimensionless).
    kind : str or None
        One of :data:`KINDS` that ``unit`` must be of; None accepts any unit.
    name : str
        Parameter name, for the error message.

    Returns
    -------
    float
        The SI value of one ``unit`` ([m], [Pa], [N], [N/m] or [-] per unit).

    Raises
    ------
    ParameterError
        If ``unit`` is unknown or not of ``kind``.

    Examples
    --------
    >>> si_factor("mm", "length", "x")
    0.001
    """
    ureg = registry()
    text = unit.strip()
    if text in ("", "-", "1"):
        text = "dimensionless"
    dimensionality = _check_kind(kind) if kind is not None else None
    example = KINDS[kind][1] if kind else "in, mm, psi or kPa"
    valid = f"a known unit, such as {example}"
    quantity = _quantity(lambda: ureg.Quantity(1.0, ureg.Unit(text)), name, unit, valid)
    if dimensionality is not None and not _has_dimensionality(quantity, dimensionality):
        raise ParameterError(name, unit, f"a unit of {kind}, such as {example}")
    return float(quantity.to_base_units().magnitude)
