"""MF-Tyre / MF-Swift property files (``.tir``): read into SI, write back.

A ``.tir`` file (MF 5.2, 6.1, 6.2, PAC2002, the MF-Tyre 5.x files of Chrono) is a list of
``[SECTION]`` headers, each followed either by ``KEY = value`` lines or by a table (rows of
numbers, optionally under a ``{col col}`` header, as ``[SHAPE]``, ``[DEFLECTION_LOAD_CURVE]``
and ``[BOTTOMING_CURVE]``).  ``$`` and ``!`` start a comment (a whole line, or the rest of one,
outside quotes); a value is a number in any float syntax (``5.6519e+005``, ``-0.0000e+000``,
Fortran's ``1.5D3``) or a string in single or double quotes.

Reading applies ``[UNITS]`` (``LENGTH``, ``FORCE``, ``ANGLE``, ``MASS``, ``TIME`` and
``PRESSURE``; without ``PRESSURE``, force per length squared) to every parameter whose
dimension is known (:data:`DIMENSIONS`; every Magic Formula coefficient is dimensionless), so
:attr:`TirFile.sections` and :attr:`TirFile.tables` hold SI.  Unknown sections and keys are
kept, with the order, the comments and the layout of every line.

Writing (:func:`write_tir`) puts the values back **in the file's own units** (those of its
``[UNITS]`` section, as it now stands), so that a parameter whose dimension tireshell does not
know is written exactly as it was read; a line whose value has not changed is written as it
was read, byte for byte (CRLF line ends kept), so an unchanged file is written unchanged.
Changed values are written in the shortest form that reads back to the same float.  Keys
added to a section are appended at its end, new sections at the end of the file; keys removed
from :attr:`TirFile.sections` are left out.  To write a file in SI, set its ``[UNITS]`` values
to ``'meter'``, ``'newton'``, ``'radian'``, ``'kg'``, ``'second'`` and ``'pascal'`` first.

A malformed file (a line without ``=``, an unknown kind of line, a section header of another
syntax, a value that is not a number where one is required, a key or section given twice, an
unknown unit, an empty or binary file) is refused with a
:class:`~tireshell.common.errors.ParameterError` naming the file and the line.

References
----------
.. [1] MSC Software, *Adams Tire*: "Tire property file format" (the ``[UNITS]`` block and the
   ``.tir`` syntax); TNO/Siemens, *MF-Tyre/MF-Swift 6.2 Help* (the parameters).
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..common.errors import ParameterError
from .files import write_atomic
from .tables import read_text_file

__all__ = [
    "BASE_DIMENSIONS",
    "DIMENSIONS",
    "UNIT_FACTORS",
    "Table",
    "TirFile",
    "find_tir",
    "read_tir",
    "shipped_files",
    "write_tir",
]

#: The base dimensions of ``[UNITS]``, in the order of the exponents in :data:`DIMENSIONS`.
BASE_DIMENSIONS = ("LENGTH", "FORCE", "ANGLE", "MASS", "TIME", "PRESSURE")

#: Unit names of ``[UNITS]`` (lower case) -> SI factor, per base dimension.
UNIT_FACTORS: dict[str, dict[str, float]] = {
    "LENGTH": {
        **dict.fromkeys(("meter", "meters", "metre", "metres", "m"), 1.0),
        **dict.fromkeys(("millimeter", "millimeters", "millimetre", "mm"), 1e-3),
        **dict.fromkeys(("centimeter", "centimeters", "centimetre", "cm"), 1e-2),
        **dict.fromkeys(("kilometer", "kilometers", "kilometre", "km"), 1e3),
        **dict.fromkeys(("inch", "inches", "in"), 0.0254),
        **dict.fromkeys(("foot", "feet", "ft"), 0.3048),
        **dict.fromkeys(("mile", "miles"), 1609.344),
    },
    "FORCE": {
        **dict.fromkeys(("newton", "newtons", "n"), 1.0),
        **dict.fromkeys(("kilo_newton", "kilonewton", "kilonewtons", "kn"), 1e3),
        **dict.fromkeys(("millinewton", "mn"), 1e-3),
        **dict.fromkeys(("pound_force", "pounds_force", "lbf"), 4.4482216152605),
        **dict.fromkeys(("kpound_force", "kip", "kips"), 4448.2216152605),
        **dict.fromkeys(("ounce_force", "ozf"), 0.27801385095378125),
        **dict.fromkeys(("kilogram_force", "kgf"), 9.80665),
        "dyne": 1e-5,
    },
    "ANGLE": {
        **dict.fromkeys(("radian", "radians", "rad"), 1.0),
        **dict.fromkeys(("degree", "degrees", "deg"), math.pi / 180.0),
    },
    "MASS": {
        **dict.fromkeys(("kg", "kilogram", "kilograms"), 1.0),
        **dict.fromkeys(("gram", "grams", "g"), 1e-3),
        **dict.fromkeys(("tonne", "tonnes", "megagram"), 1e3),
        **dict.fromkeys(("pound_mass", "pounds_mass", "lbm"), 0.45359237),
        "kpound_mass": 453.59237,
        "ounce_mass": 0.028349523125,
        "slug": 14.593902937206364,
    },
    "TIME": {
        **dict.fromkeys(("second", "seconds", "sec", "s"), 1.0),
        **dict.fromkeys(("millisecond", "milliseconds", "ms"), 1e-3),
        **dict.fromkeys(("minute", "minutes", "min"), 60.0),
        **dict.fromkeys(("hour", "hours", "h"), 3600.0),
    },
    "PRESSURE": {
        **dict.fromkeys(("pascal", "pascals", "pa", "n/m^2", "n/m**2"), 1.0),
        **dict.fromkeys(("kilopascal", "kpascal", "kpa"), 1e3),
        **dict.fromkeys(("megapascal", "mpascal", "mpa", "n/mm^2", "n/mm**2"), 1e6),
        "bar": 1e5,
        "psi": 6894.757293168361,
        "ksi": 6894757.293168361,
    },
}

_L, _F, _A, _M, _T, _P = ((1, 0, 0, 0, 0, 0), (0, 1, 0, 0, 0, 0), (0, 0, 1, 0, 0, 0),
                          (0, 0, 0, 1, 0, 0), (0, 0, 0, 0, 1, 0), (0, 0, 0, 0, 0, 1))  # fmt: skip


def _dim(*parts: tuple[tuple[int, ...], int]) -> tuple[int, ...]:
    """The exponents of a product of base dimensions raised to powers."""
    return tuple(sum(base[i] * power for base, power in parts) for i in range(6))


_NONE = (0, 0, 0, 0, 0, 0)

#: Parameter -> exponents of :data:`BASE_DIMENSIONS`.  A parameter not listed is dimensionless
#: if it is in a Magic Formula coefficient section (:data:`_COEFFICIENT_SECTIONS`), else its
#: dimension is unknown and it is kept as written (see :attr:`TirFile.unconverted`).
DIMENSIONS: dict[str, tuple[int, ...]] = {
    **dict.fromkeys(
        """UNLOADED_RADIUS WIDTH RIM_RADIUS RIM_WIDTH BOTTOM_OFFST ROAD_INCREMENT ELLIPS_MAX_STEP
        MAXIMUM_COMPRESSION BOTTOMING_RADIUS""".split(),
        _L,
    ),
    **dict.fromkeys("FNOMIN FZMIN FZMAX".split(), _F),
    **dict.fromkeys(
        "VERTICAL_STIFFNESS BOTTOM_STIFF LONGITUDINAL_STIFFNESS LATERAL_STIFFNESS".split(),
        _dim((_F, 1), (_L, -1)),
    ),
    "YAW_STIFFNESS": _dim((_F, 1), (_L, 1), (_A, -1)),
    "VERTICAL_DAMPING": _dim((_F, 1), (_T, 1), (_L, -1)),
    **dict.fromkeys("NOMPRES INFLPRES PRESMIN PRESMAX IP IP_NOM".split(), _P),
    **dict.fromkeys("MASS MASS1 BELT_MASS MBELT".split(), _M),
    **dict.fromkeys("IXX IYY BELT_IXX BELT_IYY BELT_IZZ".split(), _dim((_M, 1), (_L, 2))),
    "GRAVITY": _dim((_L, 1), (_T, -2)),
    **dict.fromkeys("LONGVL VXLOW".split(), _dim((_L, 1), (_T, -1))),
    **dict.fromkeys("FREQ_LONG FREQ_LAT FREQ_YAW FREQ_WINDUP".split(), _dim((_T, -1))),
    **dict.fromkeys("HMAX_LOCAL TIME_SWITCH_INTEG DAMP_RESIDUAL DAMP_VLOW".split(), _T),
    **dict.fromkeys("ALPMIN ALPMAX CAMMIN CAMMAX".split(), _A),
    **dict.fromkeys(
        """FILE_VERSION FITTYP USE_MODE USER_SUB_ID N_TIRE_STATES ROAD_DIRECTION ASPECT_RATIO
        KPUMIN KPUMAX BREFF DREFF FREFF Q_RE0 Q_V1 Q_V2 Q_FZ1 Q_FZ2 Q_FZ3 Q_FCX Q_FCY Q_FCY2
        Q_CAM Q_CAM1 Q_CAM2 Q_CAM3 Q_FYS1 Q_FYS2 Q_FYS3 PFZ1 Q_RA1 Q_RA2 Q_RB1 Q_RB2 Q_A1 Q_A2
        Q_BVX Q_BVT PCFX1 PCFX2 PCFX3 PCFY1 PCFY2 PCFY3 PCMZ1 DAMP_LONG DAMP_LAT DAMP_YAW
        DAMP_WINDUP MC_CONTOUR_A MC_CONTOUR_B ELLIPS_SHIFT ELLIPS_LENGTH ELLIPS_HEIGHT
        ELLIPS_ORDER ELLIPS_NWIDTH ELLIPS_NLENGTH ENV_C1 ENV_C2""".split(),
        _NONE,
    ),
}

#: Sections whose keys are Magic Formula coefficients: numbers, dimensionless.
_COEFFICIENT_SECTIONS = frozenset(
    """SCALING_COEFFICIENTS LONGITUDINAL_COEFFICIENTS OVERTURNING_COEFFICIENTS
    LATERAL_COEFFICIENTS ROLLING_COEFFICIENTS ALIGNING_COEFFICIENTS TURNSLIP_COEFFICIENTS
    CONTACT_PATCH STRUCTURAL VERTICAL""".split()
)

#: Table column -> exponents, in the load-deflection tables (``{pen fz}``).
_COLUMN_DIMENSIONS = {"PEN": _L, "DEFLECTION": _L, "FZ": _F, "LOAD": _F}

_SECTION = re.compile(r"^\[([A-Za-z_][A-Za-z0-9_]*)\]$")
_KEY = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_TABLE_HEADER = re.compile(r"^\{([^{}]*)\}$")
#: A number: Python float syntax, or Fortran's D exponent; no nan, no inf.
_NUMBER = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eEdD][+-]?\d+)?$")

FloatArray = NDArray[np.float64]


@dataclass
class Table:
    """A table section: column names (``()`` when the file names none) and rows, in SI.

    Attributes
    ----------
    columns : tuple of str
        The names of the ``{...}`` header, or empty.
    rows : ndarray
        Shape (rows, columns), SI units (deflection [m], load [N]; others as written).
    """

    columns: tuple[str, ...]
    rows: FloatArray

    def column(self, name: str) -> FloatArray:
        """One column by name (case-insensitive), in SI.

        Parameters
        ----------
        name : str
            The column name of the header (``"pen"``, ``"fz"``).

        Returns
        -------
        ndarray
            The column's values.

        Raises
        ------
        ParameterError
            If the table has no column of that name.
        """
        names = [c.upper() for c in self.columns]
        if name.upper() not in names:
            raise ParameterError("table column", name, f"one of {list(self.columns)}")
        return self.rows[:, names.index(name.upper())]


@dataclass
class _Line:
    """One line as read: what it is, and where its value sits for an unchanged rewrite."""

    text: str
    kind: str  # "other" (blank or comment), "section", "entry", "header", "row"
    section: str | None = None
    key: str | None = None
    span: tuple[int, int] = (0, 0)


@dataclass
class TirFile:
    """A property file: its sections and tables in SI, and its lines as read.

    Attributes
    ----------
    name : str
        The file (named in errors).
    sections : dict
        Section -> key -> value: a float in SI, or a string.  ``[UNITS]`` is here too, as read.
    tables : dict
        Table section -> :class:`Table` (SI).
    unconverted : list of tuple
        ``(section, key)`` of the numbers whose dimension tireshell does not know, left as
        written; empty when the file's units are SI.
    """

    name: str
    sections: dict[str, dict[str, Any]] = field(default_factory=dict)
    tables: dict[str, Table] = field(default_factory=dict)
    unconverted: list[tuple[str, str]] = field(default_factory=list)
    _lines: list[_Line] = field(default_factory=list, repr=False)
    _read: dict[tuple[str, str], Any] = field(default_factory=dict, repr=False)
    _read_tables: dict[str, Table] = field(default_factory=dict, repr=False)
    _units_read: dict[str, str] = field(default_factory=dict, repr=False)
    _newline: str = field(default="\n", repr=False)

    @property
    def units(self) -> dict[str, str]:
        """The ``[UNITS]`` section as it stands (base dimension -> unit name).

        Returns
        -------
        dict
            ``{"LENGTH": "meter", ...}``; empty when the file has no ``[UNITS]``.
        """
        return {k: str(v) for k, v in self.sections.get("UNITS", {}).items()}

    def value(self, key: str, default: Any = None) -> Any:
        """A parameter from whichever section holds it (MF keys are unique across sections).

        Parameters
        ----------
        key : str
            The parameter (``"FNOMIN"``).
        default : object
            Returned when no section holds it.

        Returns
        -------
        object
            Its value (SI float or string), or ``default``.
        """
        for entries in self.sections.values():
            if key in entries:
                return entries[key]
        return default

    def factor(self, section: str, key: str) -> float | None:
        """The SI factor of a parameter in this file's units (None: dimension unknown).

        Parameters
        ----------
        section, key : str
            Where the parameter is.

        Returns
        -------
        float or None
            SI value / written value; None if tireshell does not know the dimension.
        """
        dims = _dimensions(section, key)
        return None if dims is None else _unit_factor(self.units, dims, self.name)


def read_tir(path: str | os.PathLike[str]) -> TirFile:
    """Read a ``.tir`` property file into SI.

    Parameters
    ----------
    path : path-like
        The file (UTF-8 or ASCII text; any line ends).

    Returns
    -------
    TirFile
        Its sections and tables in SI, with the lines kept for :func:`write_tir`.

    Raises
    ------
    ParameterError
        Naming the file and the line, if the file is unreadable, empty, binary or malformed.

    Examples
    --------
    >>> tir = read_tir(shipped_files()["mf61"])
    >>> tir.sections["VERTICAL"]["VERTICAL_STIFFNESS"]
    322913.0
    >>> tir.tables == {}
    True
    """
    name = str(path)
    text = read_text_file(path)
    tir = TirFile(name, _newline="\r\n" if "\r\n" in text else "\n")
    raw = _parse(text.splitlines(), tir)
    if not tir.sections and not tir.tables:
        raise ParameterError(name, "no [SECTION]", "a property file with at least one section")
    _convert(tir, raw)
    return tir


def write_tir(tir: TirFile, path: str | os.PathLike[str], name: str = "output") -> Path:
    """Write ``tir`` as a complete ``.tir`` file, atomically, in its own ``[UNITS]``.

    Parameters
    ----------
    tir : TirFile
        The file (values in SI).
    path : path-like
        Target; its folder must exist.  Inside
        :func:`~tireshell.io.files.all_or_nothing` it appears at the end of the block.
    name : str
        The parameter (or option) named in errors.

    Returns
    -------
    pathlib.Path
        The file written.

    Raises
    ------
    ParameterError
        If a value cannot be written (not finite, or of unknown unit) or the file cannot be.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> tir = read_tir(shipped_files()["fed_60psi"])
    >>> out = write_tir(tir, pathlib.Path(tempfile.mkdtemp()) / "copy.tir")
    >>> out.read_bytes() == shipped_files()["fed_60psi"].read_bytes()
    True
    """
    target = Path(path)
    text = tir._newline.join(_render(tir)) + tir._newline
    write_atomic(target, text.encode(), name)
    return target


# ----------------------------------------------------------------------------------- reading


@dataclass
class _Raw:
    """A value as written, before units: the token, whether quoted, its line."""

    token: str
    quoted: bool
    line: int


def _parse(lines: list[str], tir: TirFile) -> dict[tuple[str, str], _Raw]:
    """Fill ``tir`` with the lines, tables (as written) and keyed sections; return raw values."""
    raw: dict[tuple[str, str], _Raw] = {}
    seen: dict[str, int] = {}
    section: str | None = None
    rows: dict[str, list[list[str]]] = {}
    for number, text in enumerate(lines, start=1):
        content, where = _strip_comment(text).strip(), f"line {number}"
        if not content:
            tir._lines.append(_Line(text, "other"))
        elif content.startswith("["):
            section = _section_header(content, tir.name, where, seen, number)
            tir.sections[section] = {}
            tir._lines.append(_Line(text, "section", section))
        elif section is None:
            raise ParameterError(tir.name, content, "a [SECTION] header first", where)
        elif "=" in content:
            key, value, span = _entry(text, content, tir.name, where)
            if section in rows:
                raise ParameterError(
                    tir.name, content, f"a table row, as above in [{section}]", where
                )
            if (section, key) in raw:
                first = raw[(section, key)].line
                raise ParameterError(
                    tir.name, key, f"given once in [{section}] (also line {first})", where
                )
            raw[(section, key)] = _Raw(value, value[:1] in "'\"", number)
            tir.sections[section][key] = None
            tir._lines.append(_Line(text, "entry", section, key, span))
        else:
            _table_line(content, section, tir, rows, where)
            tir._lines.append(_Line(text, "header" if content.startswith("{") else "row", section))
    for table, body in rows.items():
        del tir.sections[table]
        tir.tables[table] = _table(table, body)
    return raw


def _strip_comment(text: str) -> str:
    """The line up to a ``$`` or ``!`` that is not inside quotes."""
    quote = ""
    for i, char in enumerate(text):
        if quote:
            quote = "" if char == quote else quote
        elif char in "'\"":
            quote = char
        elif char in "$!":
            return text[:i]
    return text


def _section_header(content: str, name: str, where: str, seen: dict[str, int], line: int) -> str:
    match = _SECTION.match(content)
    if not match:
        raise ParameterError(name, content, "a section header [NAME] (letters, digits, _)", where)
    section = match.group(1).upper()
    if section in seen:
        raise ParameterError(name, f"[{section}]", f"given once (also line {seen[section]})", where)
    seen[section] = line
    return section


def _entry(text: str, content: str, name: str, where: str) -> tuple[str, str, tuple[int, int]]:
    """Key, value token and the token's span in ``text`` of a ``KEY = value`` line."""
    key, _, value = (part.strip() for part in content.partition("="))
    if not _KEY.match(key):
        raise ParameterError(name, key, "a parameter name (letters, digits, _) before '='", where)
    if not value:
        raise ParameterError(name, content, "a value after '='", where)
    quoted = value[:1] in "'\"" and len(value) >= 2 and value[-1] == value[0]
    if value[:1] in "'\"" and not quoted:
        raise ParameterError(name, value, "a string closed by the same quote", where)
    if not quoted and not _NUMBER.match(value):
        raise ParameterError(name, value, "a number, or a string in quotes", where)
    start = text.index("=") + text[text.index("=") :].index(value)
    return key.upper(), value, (start, start + len(value))


def _table_line(
    content: str, section: str, tir: TirFile, rows: dict[str, list[list[str]]], where: str
) -> None:
    """Record one table line (a ``{...}`` header or a row of numbers) of ``section``."""
    if tir.sections[section]:
        raise ParameterError(tir.name, content, "a KEY = value line (no '=' found)", where)
    body = rows.setdefault(section, [])
    header = _TABLE_HEADER.match(content)
    if header:
        if body:
            raise ParameterError(tir.name, content, "a table header before the rows", where)
        body.append(["{", *header.group(1).split()])
        return
    cells = content.split()
    for cell in cells:
        if not _NUMBER.match(cell):
            raise ParameterError(
                tir.name, cell, "a KEY = value line, or a table row of numbers", where
            )
    width = len(body[0]) - 1 if body and body[0][0] == "{" else (len(body[-1]) - 1 if body else 0)
    if width and len(cells) != width:
        raise ParameterError(tir.name, f"{len(cells)} numbers", f"{width}, as above", where)
    body.append([where, *cells])


def _table(section: str, body: list[list[str]]) -> Table:
    columns: tuple[str, ...] = ()
    if body and body[0][0] == "{":
        columns, body = tuple(body[0][1:]), body[1:]
    values = [[_number(c) for c in row[1:]] for row in body]
    width = len(columns) or (len(values[0]) if values else 0)
    return Table(columns, np.array(values, dtype=float).reshape(len(values), width))


def _number(token: str) -> float:
    return float(token.replace("d", "e").replace("D", "e"))


def _convert(tir: TirFile, raw: dict[tuple[str, str], _Raw]) -> None:
    """Values to SI with the file's ``[UNITS]`` (read first, wherever it stands)."""
    for (section, key), value in raw.items():
        if section == "UNITS":
            tir.sections[section][key] = tir._read[(section, key)] = _string(value)
    units = tir._units_read = tir.units
    _check_units(units, tir.name, raw)
    for (section, key), value in raw.items():
        if section != "UNITS":
            tir.sections[section][key] = _si_value(tir, section, key, value)
            tir._read[(section, key)] = tir.sections[section][key]
    for section, table in tir.tables.items():
        table.rows = table.rows * _column_factors(units, table, tir.name)
        tir._read_tables[section] = Table(table.columns, table.rows.copy())


def _string(value: _Raw) -> str:
    return value.token[1:-1] if value.quoted else value.token


def _check_units(units: dict[str, str], name: str, raw: dict[tuple[str, str], _Raw]) -> None:
    for base, unit in units.items():
        if base in UNIT_FACTORS and unit.lower() not in UNIT_FACTORS[base]:
            line = raw[("UNITS", base)].line
            valid = f"a {base.lower()} unit: {', '.join(sorted(UNIT_FACTORS[base])[:12])}, ..."
            raise ParameterError(name, unit, valid, f"line {line}")


def _si_value(tir: TirFile, section: str, key: str, value: _Raw) -> Any:
    dims = _dimensions(section, key)
    if value.quoted:
        if dims is not None:
            raise ParameterError(tir.name, value.token, f"a number for {key}", f"line {value.line}")
        return _string(value)
    number = _number(value.token)
    if dims is None:
        if any(_unit_factor(tir.units, d, tir.name) != 1.0 for d in (_L, _F, _A, _M, _T, _P)):
            tir.unconverted.append((section, key))
        return number
    return number * _unit_factor(tir.units, dims, tir.name)


def _dimensions(section: str, key: str) -> tuple[int, ...] | None:
    if section == "UNITS":  # unit names, not quantities
        return None
    if key in DIMENSIONS:
        return DIMENSIONS[key]
    return _NONE if section in _COEFFICIENT_SECTIONS else None


def _unit_factor(units: dict[str, str], dims: tuple[int, ...], name: str) -> float:
    """SI factor of a quantity of dimension ``dims`` written in ``units``."""
    factor = 1.0
    for base, power in zip(BASE_DIMENSIONS, dims, strict=True):
        if power:
            factor *= _base_factor(units, base, name) ** power
    return factor


def _base_factor(units: dict[str, str], base: str, name: str) -> float:
    if base == "PRESSURE" and "PRESSURE" not in units:  # force per area of the file's units
        return _base_factor(units, "FORCE", name) / _base_factor(units, "LENGTH", name) ** 2
    unit = units.get(base)
    if unit is None:
        return 1.0
    try:
        return UNIT_FACTORS[base][unit.lower()]
    except KeyError:
        raise ParameterError(name, unit, f"a known {base.lower()} unit", "[UNITS]") from None


def _column_factors(units: dict[str, str], table: Table, name: str) -> FloatArray:
    dims = [_COLUMN_DIMENSIONS.get(c.upper(), _NONE) for c in table.columns]
    return np.array([_unit_factor(units, d, name) for d in dims] or [1.0] * table.rows.shape[1])


# ----------------------------------------------------------------------------------- writing


def _render(tir: TirFile) -> list[str]:
    """The lines of the file for ``tir`` as it now stands."""
    out: list[str] = []
    written: set[tuple[str, str]] = set()
    for index, line in enumerate(tir._lines):
        if line.kind in ("header", "row"):
            if _table_changed(tir, line.section):
                if _first_table_line(tir, index):
                    out.extend(_table_lines(tir, str(line.section)))
                continue
        elif line.kind == "entry":
            key = (str(line.section), str(line.key))
            if key[1] in tir.sections.get(key[0], {}):
                written.add(key)
                out.append(_entry_line(tir, line, key))
            if _last_entry(tir, index):
                out.extend(_new_entries(tir, key[0], written))
            continue
        elif line.kind == "section" and line.section not in tir.sections | tir.tables:
            continue
        out.append(line.text)
        if line.kind == "section" and not _has_entries(tir, index):
            out.extend(_new_entries(tir, str(line.section), written))
    return out + _new_sections(tir, written)


def _entry_line(tir: TirFile, line: _Line, key: tuple[str, str]) -> str:
    value = tir.sections[key[0]][key[1]]
    if key in tir._read and _same(tir._read[key], value) and not _rescaled(tir, *key):
        return line.text
    start, end = line.span
    return line.text[:start] + _token(tir, key, value) + line.text[end:]


def _rescaled(tir: TirFile, section: str, key: str) -> bool:
    """Whether the ``[UNITS]`` now set write this parameter in other units than it was read."""
    dims = _dimensions(section, key)
    if dims is None or tir.units == tir._units_read:
        return False
    return _unit_factor(tir.units, dims, tir.name) != _unit_factor(tir._units_read, dims, tir.name)


def _same(a: Any, b: Any) -> bool:
    return type(a) is type(b) and a == b


def _token(tir: TirFile, key: tuple[str, str], value: Any) -> str:
    """A value as written in the file's units: quoted string or shortest round-trip number."""
    if isinstance(value, str):
        return f"'{value}'"
    number = float(value)
    if not math.isfinite(number):
        raise ParameterError(f"{key[0]}.{key[1]}", number, "a finite number")
    factor = tir.factor(*key)
    written = number / (1.0 if factor is None else factor)
    if written.is_integer() and abs(written) < 1e15:
        return str(int(written))
    return repr(written)


def _last_entry(tir: TirFile, index: int) -> bool:
    """Whether line ``index`` is the last entry line of its section."""
    section = tir._lines[index].section
    for line in tir._lines[index + 1 :]:
        if line.kind == "section":
            return True
        if line.kind == "entry" and line.section == section:
            return False
    return True


def _has_entries(tir: TirFile, index: int) -> bool:
    section = tir._lines[index].section
    return any(line.kind == "entry" and line.section == section for line in tir._lines)


def _new_entries(tir: TirFile, section: str, written: set[tuple[str, str]]) -> list[str]:
    """Lines for the keys of ``section`` that the file did not have."""
    lines = []
    for key, value in tir.sections.get(section, {}).items():
        if (section, key) not in written and not _in_lines(tir, section, key):
            written.add((section, key))
            lines.append(f"{key:<25} = {_token(tir, (section, key), value)}")
    return lines


def _in_lines(tir: TirFile, section: str, key: str) -> bool:
    return any(line.section == section and line.key == key for line in tir._lines)


def _new_sections(tir: TirFile, written: set[tuple[str, str]]) -> list[str]:
    known = {line.section for line in tir._lines if line.kind == "section"}
    lines: list[str] = []
    for section in tir.sections:
        if section not in known:
            lines.append(f"[{section}]")
            lines.extend(_new_entries(tir, section, written))
    for section in tir.tables:
        if section not in known:
            lines.append(f"[{section}]")
            lines.extend(_table_lines(tir, section))
    return lines


def _table_changed(tir: TirFile, section: str | None) -> bool:
    old, new = tir._read_tables.get(str(section)), tir.tables.get(str(section))
    if old is None or new is None:
        return True
    if old.columns != new.columns or old.rows.shape != new.rows.shape:
        return True
    now = _column_factors(tir.units, new, tir.name)
    before = _column_factors(tir._units_read, old, tir.name)
    return not (np.array_equal(old.rows, new.rows) and np.array_equal(now, before))


def _first_table_line(tir: TirFile, index: int) -> bool:
    before = tir._lines[index - 1] if index else None
    return (
        before is None
        or before.kind not in ("header", "row")
        or before.section != tir._lines[index].section
    )


def _table_lines(tir: TirFile, section: str) -> list[str]:
    table = tir.tables.get(section)
    if table is None:
        return []
    factors = _column_factors(tir.units, table, tir.name)
    lines = [f"{{{' '.join(table.columns)}}}"] if table.columns else []
    for row in np.atleast_2d(table.rows):
        lines.append(" ".join(repr(float(v / f)) for v, f in zip(row, factors, strict=True)))
    return lines


# ------------------------------------------------------------------------------ shipped data

#: Short name -> file name of the property files shipped in ``tireshell/data/tir``.
_SHIPPED = {
    "fed_40psi": "335_65R22_5_G275MSA_40psi.tir",
    "fed_60psi": "335_65R22_5_G275MSA_60psi.tir",
    "fed_70psi": "335_65R22_5_G275MSA_70psi.tir",
    "fed_95psi": "335_65R22_5_G275MSA_95psi.tir",
    "mf61": "MagicFormula61_Paramerters.tir",
    "mf62": "MagicFormula62_Paramerters.tir",
}


def shipped_files() -> dict[str, Path]:
    """The property files shipped with tireshell (sources and licences: ``data/tir/SOURCES.md``).

    Returns
    -------
    dict
        Short name -> path: ``fed_40psi``, ``fed_60psi``, ``fed_70psi``, ``fed_95psi`` (the
        FED Goodyear 335/65R22.5 of Project Chrono, MF-Tyre 5.0 / PAC2002, with measured
        load-deflection tables) and ``mf61``, ``mf62`` (mfeval's MF 6.1 and 6.2 examples).

    Examples
    --------
    >>> sorted(shipped_files())
    ['fed_40psi', 'fed_60psi', 'fed_70psi', 'fed_95psi', 'mf61', 'mf62']
    """
    folder = Path(str(resources.files("tireshell") / "data" / "tir"))
    return {short: folder / file for short, file in _SHIPPED.items()}


def find_tir(name: str) -> Path:
    """A property file by path, or a shipped one by short name or file name.

    Parameters
    ----------
    name : str
        A path to a ``.tir`` file, or a name of :func:`shipped_files` (``fed_60psi``), or a
        shipped file's name with or without ``.tir``.

    Returns
    -------
    pathlib.Path
        The file.

    Raises
    ------
    ParameterError
        If no file of that path exists and no shipped file has that name.

    Examples
    --------
    >>> find_tir("mf62").name
    'MagicFormula62_Paramerters.tir'
    """
    path = Path(name)
    if path.exists():
        return path
    shipped = shipped_files()
    by_file = {p.name.lower(): p for p in shipped.values()} | {
        p.stem.lower(): p for p in shipped.values()
    }
    found = shipped.get(name.lower()) or by_file.get(name.lower())
    if found is None:
        raise ParameterError("tir file", name, f"an existing file or one of {sorted(shipped)}")
    return found
