"""tireshell's own tire file (TOML): :func:`read_tire`, :func:`write_tire`.

The layout (every key optional; an unknown key or table is refused, except inside ``[fit]``)::

    name = "passenger car"
    size = "205/55R16 91V"
    inflation_pressure = "220kPa"
    [band]
    radius = "316mm"          # width, thickness [length]; modulus [pressure]; density
    [foundation]
    modulus = "600kPa"        # pressure_slope [-]; tangential_modulus [pressure]; damping
    [tread]
    stiffness = "200MPa/m"    # or compliance = 1e-6 [-]
    [groups]
    K = 336                   # S [-]; load_scale [force]
    [fit]                     # free-form provenance of an identification, kept as it is

A quantity is a text with a unit in the grammar of :func:`tireshell.io.units.parse_quantity`
(``"14.4in"``, ``"24psi"``) or a bare number in SI units.  :func:`write_tire` writes bare SI
numbers (Python's shortest round-trip form, so that a file written and read back gives the
same floats exactly) under a comment block naming the SI unit of each key.
"""

from __future__ import annotations

import os
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..band.tire import Tire
from ..common.errors import ParameterError
from .files import write_atomic
from .tables import read_text_file
from .units import KINDS, to_si

__all__ = ["LAYOUT", "TireFile", "load_tire_file", "read_tire", "write_tire"]

#: Field of :class:`~tireshell.band.tire.Tire` -> (table, key, kind of quantity, SI unit);
#: table ``""`` is the top level.
LAYOUT: dict[str, tuple[str, str, str, str]] = {
    "inflation_pressure": ("", "inflation_pressure", "pressure", "Pa"),
    "radius": ("band", "radius", "length", "m"),
    "width": ("band", "width", "length", "m"),
    "thickness": ("band", "thickness", "length", "m"),
    "modulus": ("band", "modulus", "pressure", "Pa"),
    "density": ("band", "density", "density", "kg/m^3"),
    "foundation_modulus": ("foundation", "modulus", "pressure", "Pa"),
    "foundation_pressure_slope": ("foundation", "pressure_slope", "dimensionless", "-"),
    "tangential_foundation_modulus": ("foundation", "tangential_modulus", "pressure", "Pa"),
    "damping": ("foundation", "damping", "damping", "Pa s"),
    "tread_stiffness": ("tread", "stiffness", "layer_stiffness", "Pa/m"),
    "tread_compliance": ("tread", "compliance", "dimensionless", "-"),
    "K": ("groups", "K", "dimensionless", "-"),
    "S": ("groups", "S", "dimensionless", "-"),
    "load_scale": ("groups", "load_scale", "force", "N"),
}
#: Text fields at the top level.
_TEXTS = ("name", "size")
_TABLES = ("band", "foundation", "tread", "groups", "fit")
#: Fields whose default is 0 (not written when 0).
_ZERO_DEFAULTS = ("foundation_pressure_slope", "tangential_foundation_modulus", "damping")


@dataclass(frozen=True)
class TireFile:
    """A tire file as read: the tire, and where in the file each field came from.

    Parameters
    ----------
    path : str
        The file.
    tire : Tire
        The tire it describes.
    entries : dict of str to (str, str)
        Field of the tire given in the file -> (its place, ``"[band] radius"``, and the value
        as written, ``"316mm"``).
    """

    path: str
    tire: Tire
    entries: dict[str, tuple[str, str]]


def _place(table: str, key: str) -> str:
    return f"[{table}] {key}" if table else key


def load_tire_file(path: str | os.PathLike[str]) -> TireFile:
    """Read a tire file, keeping where each value came from (for error messages).

    Parameters
    ----------
    path : path-like
        The TOML file.

    Returns
    -------
    TireFile
        The tire and the place and text of each value given.

    Raises
    ------
    ParameterError
        Naming the file (``data file``) when it cannot be read, the line of a TOML syntax
        error, or the file and ``[table] key`` of a value that is unknown, of the wrong type
        or unit, or out of range (with the form a valid value takes).
    """
    name = str(path)
    text = read_text_file(path)
    try:
        document = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise _syntax_error(name, text, exc) from None
    except ValueError as exc:  # an integer too long for Python to read (over 4300 digits)
        raise ParameterError(name, "a value", f"TOML that Python can read ({exc})") from None
    values: dict[str, Any] = {}
    entries: dict[str, tuple[str, str]] = {}
    _check_keys(name, "", document, {*_TEXTS, "inflation_pressure", *_TABLES})
    for table in _TABLES[:-1]:
        section = document.get(table, {})
        if not isinstance(section, dict):
            raise ParameterError(f"{name} {table}", section, f"a table [{table}]")
        keys = {key for t, key, _, _ in LAYOUT.values() if t == table}
        _check_keys(name, table, section, keys)
    for field_name, (table, key, kind, _) in LAYOUT.items():
        section = document.get(table, {}) if table else document
        if key in section:
            raw = section[key]
            place = _place(table, key)
            values[field_name] = _quantity(raw, kind, f"{name} {place}")
            entries[field_name] = (place, raw if isinstance(raw, str) else repr(raw))
    for key in _TEXTS:
        if key in document:
            if not isinstance(document[key], str):
                raise ParameterError(f"{name} {key}", document[key], 'a quoted text ("...")')
            values[key] = document[key]
    fit = document.get("fit", {})
    if not isinstance(fit, dict):
        raise ParameterError(f"{name} fit", fit, "a table [fit]")
    try:
        tire = Tire(fit=fit, **values)
    except ParameterError as exc:
        raise exc.renamed(f"{name} {_place_of(exc.name)}") from None
    return TireFile(name, tire, entries)


def read_tire(path: str | os.PathLike[str]) -> Tire:
    """Read a tire file (the layout of this module's docstring).

    Parameters
    ----------
    path : path-like
        The TOML file.

    Returns
    -------
    Tire
        The tire, every quantity in SI units.

    Raises
    ------
    ParameterError
        As :func:`load_tire_file`: naming the file, and the line or the ``[table] key``.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "tire.toml"
    >>> _ = path.write_text('inflation_pressure = "24psi"\\n[band]\\nradius = "14.4in"\\n')
    >>> tire = read_tire(path)
    >>> round(tire.radius, 5), round(tire.inflation_pressure)
    (0.36576, 165474)
    """
    return load_tire_file(path).tire


def write_tire(tire: Tire, path: str | os.PathLike[str]) -> None:
    """Write a tire file: bare SI numbers under a comment block naming their units.

    Reading the file back (:func:`read_tire`) gives the same tire: every float is written in
    its shortest round-trip form.  The file is written whole or not at all
    (:func:`~tireshell.io.files.write_atomic`).

    Parameters
    ----------
    tire : Tire
        The tire.
    path : path-like
        The file to write (``.toml``).

    Raises
    ------
    ParameterError
        If the ``fit`` table holds a value TOML cannot represent, or the file cannot be
        written.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "tire.toml"
    >>> tire = Tire(name="8.00-14", radius=0.36576, K=336.0)
    >>> write_tire(tire, path)
    >>> read_tire(path) == tire
    True
    """
    write_atomic(Path(path), _dumps(tire).encode("utf-8"), str(path))


def _dumps(tire: Tire) -> str:
    """The text of the tire file of ``tire``."""
    import tomli_w

    document: dict[str, Any] = {k: getattr(tire, k) for k in _TEXTS if getattr(tire, k) is not None}
    for field_name, (table, key, _, _) in LAYOUT.items():
        value = getattr(tire, field_name)
        if value is None or (field_name in _ZERO_DEFAULTS and value == 0.0):
            continue
        (document.setdefault(table, {}) if table else document)[key] = float(value)
    if tire.fit:
        document["fit"] = tire.fit
    try:
        body = tomli_w.dumps(document)
    except (TypeError, ValueError) as exc:
        raise ParameterError(
            "fit",
            "a value",
            f"TOML values only: texts, numbers, booleans, dates, lists, tables ({exc})",
        ) from None
    return _header() + body


def _header() -> str:
    """The comment block naming the SI unit of every key."""
    lines = [
        "# tireshell tire file. Numbers are in SI units (a value may also be written as a",
        '# quantity text with a unit, such as "316mm" or "24psi"):',
    ]
    for table, key, _, unit in LAYOUT.values():
        lines.append(f"#   {_place(table, key)} [{unit}]")
    return "\n".join(lines) + "\n\n"


def _place_of(field_name: str) -> str:
    """The place in the file of a field of :class:`Tire` (its name, if not a quantity)."""
    if field_name in LAYOUT:
        table, key, _, _ = LAYOUT[field_name]
        return _place(table, key)
    return field_name


def _check_keys(path: str, table: str, section: dict[str, Any], known: set[str]) -> None:
    for key in section:
        if key not in known:
            where = f"[{table}]" if table else "the top level"
            raise ParameterError(
                f"{path} {_place(table, key)}",
                section[key],
                f"a key of {where}: {', '.join(sorted(known))}",
            )


def _quantity(raw: Any, kind: str, name: str) -> float:
    """An SI value from a TOML value: a number (SI) or a quantity text."""
    if isinstance(raw, bool) or not isinstance(raw, int | float | str):
        raise ParameterError(
            name,
            raw,
            f'a number in SI units or a quantity text such as "{KINDS[kind][1].split(",")[0]}"',
        )
    if isinstance(raw, int) and abs(raw) > 2**1000:  # no float holds it
        raise ParameterError(name, f"an integer of {len(str(abs(raw)))} digits", "a finite float")
    return to_si(raw, kind, name)


_AT = re.compile(r"\(at (?:line (\d+), column \d+|end of document)\)$")


def _syntax_error(path: str, text: str, exc: tomllib.TOMLDecodeError) -> ParameterError:
    """The TOML syntax error as a :class:`ParameterError` naming the file and the line."""
    message = str(exc)
    match = _AT.search(message)
    why = _AT.sub("", message).strip()
    lines = text.splitlines()
    line = int(match.group(1)) if match and match.group(1) else max(len(lines), 1)
    shown = lines[line - 1].strip() if 0 < line <= len(lines) else ""
    return ParameterError(path, shown[:60], f"TOML ({why})", f"line {line}")
