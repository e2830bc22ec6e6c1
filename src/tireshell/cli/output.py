"""What a command prints: one SI JSON object, or the same numbers as text in engineering units.

A command returns an :class:`Output`: the payload (SI numbers, each key suffixed by its unit, as
the results' ``to_dict`` give them), a title and the rows to show as text.  The formatter picks
the display from the key's suffix: lengths in inches and millimetres, pressures in pascals and
psi, forces in newtons and pounds-force, so that no command writes a unit conversion of its own.
A title that shows a formatted value is given as a function, called only when the text is shown,
so that ``--json`` does not format it (formatting loads pint).
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

from ..common.errors import ParameterError
from ..common.records import first_non_finite, plain
from ..io.units import from_si

__all__ = ["Output", "Row", "Text", "format_value", "render", "unit_of_key"]


@dataclass(frozen=True)
class Row:
    """One line of the text: a label and the payload key whose value it shows."""

    label: str
    key: str


@dataclass(frozen=True)
class Text:
    """One line of the text: a label and text already written."""

    label: str
    text: str


@dataclass
class Output:
    """A command's result: SI payload, title, rows of the text and free lines after them.

    The title is text, or a function of no arguments that gives it, called only by
    :meth:`text`.
    """

    payload: dict[str, Any]
    title: str | Callable[[], str]
    rows: Sequence[Row | Text | str] = ()
    notes: list[str] = field(default_factory=list)

    def text(self) -> str:
        """The human summary.

        Returns
        -------
        str
            The title (called first if it is a function), then one line per row (a
            :class:`Row` whose key is missing from the payload or None is skipped) with values
            in engineering units (:func:`format_value`), then the notes; lines joined by
            newlines.
        """
        labelled = [r for r in self.rows if not isinstance(r, str)]
        width = max((len(r.label) for r in labelled), default=0)
        lines = [self.title() if callable(self.title) else self.title]
        for row in self.rows:
            if isinstance(row, Row):
                value = self.payload.get(row.key)
                if value is not None:
                    lines.append(f"  {row.label:<{width}}  {format_value(row.key, value)}")
            elif isinstance(row, Text):
                lines.append(f"  {row.label:<{width}}  {row.text}")
            else:
                lines.append(f"  {row}")
        return "\n".join(lines + self.notes)


def format_value(key: str, value: Any) -> str:
    """A payload value for people, in the units its key's suffix names.

    Parameters
    ----------
    key : str
        Payload key; its suffix names the SI unit of ``value`` (``_m``, ``_Pa``, ``_N_per_m``,
        ``_N``, ``_N_m`` (a stiffness), ``_m_s``, ``_W``, ``_rad``, ``_seconds``, ``_kg``, and
        ``_km_h`` for a speed in km/h), no suffix for a dimensionless number.
    value : object
        The value in SI units; anything but a real number is shown with ``str``.

    Returns
    -------
    str
        The value as text: lengths in inches and millimetres, pressures in pascals and psi,
        forces in newtons and pounds-force, speeds in m/s, km/h and mph, powers in watts and
        horsepower, times in milliseconds, masses in kilograms and pounds, speed ratings in
        km/h and mph.

    Examples
    --------
    >>> format_value("patch_length_m", 0.2032)
    '8.0000 in (203.20 mm)'
    >>> format_value("critical_pressure_Pa", 689475.7293168361)
    '689476 Pa (100 psi)'
    """
    if isinstance(value, bool) or not isinstance(value, int | float):
        return str(value)
    number = float(value)
    if key.endswith(("_N_m", "_N_per_m")):  # a stiffness (before "_m", a length)
        return f"{number:.6g} N/m ({from_si(number, 'lbf/in'):.5g} lbf/in)"
    if key.endswith("_m"):
        return f"{from_si(number, 'in'):.4f} in ({from_si(number, 'mm'):.2f} mm)"
    if key.endswith("_Pa"):
        return f"{number:.6g} Pa ({from_si(number, 'psi'):.4g} psi)"
    if key.endswith("_N"):
        return f"{number:.6g} N ({from_si(number, 'lbf'):.5g} lbf)"
    if key.endswith("_m_s"):
        kmh, mph = from_si(number, "km/h"), from_si(number, "mph")
        return f"{number:.5g} m/s ({kmh:.5g} km/h, {mph:.4g} mph)"
    if key.endswith("_W"):
        return f"{number:.5g} W ({from_si(number, 'hp'):.4g} hp)"
    if key.endswith("_rad"):
        return f"{number:.6f} rad"
    if key.endswith("_seconds"):
        return f"{number * 1000.0:.2f} ms"
    if key.endswith("_kg"):
        return f"{number:.6g} kg ({from_si(number, 'lb'):.5g} lb)"
    if key.endswith("_km_h"):  # a speed rating, given in km/h by its standard
        return f"{number:.5g} km/h ({from_si(number / 3.6, 'mph'):.4g} mph)"
    return f"{number:.6g}"


#: Key suffix -> the SI unit it names (longest suffixes first, so ``_N_m`` is not ``_m``).
_SUFFIX_UNITS = (
    ("_N_m_per_rad", "N m/rad"),
    ("_N_per_m", "N/m"),
    ("_N_m", "N/m"),
    ("_m_s", "m/s"),
    ("_km_h", "km/h"),
    ("_seconds", "s"),
    ("_Hz", "Hz"),
    ("_Pa", "Pa"),
    ("_kg", "kg"),
    ("_rad", "rad"),
    ("_N", "N"),
    ("_W", "W"),
    ("_J", "J"),
    ("_m", "m"),
    ("_s", "s"),
)


def unit_of_key(key: str) -> str:
    """The SI unit a payload key's suffix names; ``"1"`` for a number without one.

    Parameters
    ----------
    key : str
        A key of a command's JSON output (``"patch_length_m"``).

    Returns
    -------
    str
        Its unit, as UDUNITS writes it (``"m"``, ``"N/m"``, ``"1"``).

    Examples
    --------
    >>> unit_of_key("patch_length_m"), unit_of_key("stiffness_N_m"), unit_of_key("K")
    ('m', 'N/m', '1')
    """
    return next((unit for suffix, unit in _SUFFIX_UNITS if key.endswith(suffix)), "1")


def render(output: Output, as_json: bool) -> str:
    """The text to print for ``output``: JSON or text; a non-finite number is refused.

    Parameters
    ----------
    output : Output
        The command's result (SI payload and its text rows).
    as_json : bool
        If True, the payload as one JSON object (SI units); else the text.

    Returns
    -------
    str
        What the command prints.

    Raises
    ------
    ParameterError
        If the payload holds a NaN or infinite number.
    """
    payload = plain(output.payload)
    bad = first_non_finite(payload)
    if bad is not None:
        raise ParameterError(
            "input", "out of range", f"values giving a finite result (the result '{bad}' is not)"
        )
    return json.dumps(payload, indent=2) if as_json else output.text()
