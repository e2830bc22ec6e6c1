"""CSV tables whose header names each column's unit in brackets.

Every CSV that tireshell reads or writes follows one convention: the header row names the
columns with their unit in brackets, ``deflection [in],patch_length [in]``; ``[-]`` or no
bracket means dimensionless.  Reading converts every column to SI; writing converts from SI and
is atomic (:func:`tireshell.io.files.write_atomic`), so a file is complete or absent.
"""

from __future__ import annotations

import csv
import io
import math
import os
import re
import stat
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..common.errors import ParameterError
from .files import write_atomic
from .units import si_factor

__all__ = [
    "MAX_FILE_BYTES",
    "parse_header",
    "read_table",
    "read_table_lines",
    "read_text_file",
    "table_columns",
    "write_table",
]

FloatArray = NDArray[np.float64]

_HEADER = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_ ]*?)\s*(?:\[([^\]]*)\])?\s*$")


def parse_header(cell: str, where: str) -> tuple[str, str]:
    """Split ``"patch_length [in]"`` into ``("patch_length", "in")``.

    Parameters
    ----------
    cell : str
        A header cell: a column name with an optional unit in brackets.
    where : str
        The file, named in the error message.

    Returns
    -------
    name : str
        The column name.
    unit : str
        The unit inside the brackets, ``""`` when there are none.

    Raises
    ------
    ParameterError
        If the cell is not a column name with an optional ``[unit]``.

    Examples
    --------
    >>> parse_header("deflection [in]", "data.csv")
    ('deflection', 'in')
    >>> parse_header("K", "data.csv")
    ('K', '')
    """
    match = _HEADER.match(cell)
    if not match:
        raise ParameterError(f"{where}: header", cell, "a column name with an optional [unit]")
    return match.group(1).strip(), (match.group(2) or "").strip()


def read_table(path: str | os.PathLike[str], kinds: Mapping[str, str]) -> dict[str, FloatArray]:
    """Read the columns named in ``kinds`` from a CSV with units in its header, in SI.

    Parameters
    ----------
    path : path-like
        The CSV file.
    kinds : mapping
        Required column name -> physical kind (see :data:`tireshell.units.KINDS`).  A
        dimensional column must state its unit.  Other columns are ignored.

    Returns
    -------
    dict
        Column name -> float array in SI.

    Raises
    ------
    ParameterError
        Missing file or column, missing or wrong unit, a non-numeric or non-finite cell,
        ragged rows or an empty table; the message names the file, line and column.
    """
    return read_table_lines(path, kinds)[0]


def read_table_lines(
    path: str | os.PathLike[str], kinds: Mapping[str, str]
) -> tuple[dict[str, FloatArray], NDArray[np.int_]]:
    """:func:`read_table`, with the line of the file that each data row stands on.

    Blank lines are skipped, so a row's line is not its index plus two; errors found later
    about one row (a fit refusing a pair) name the line from here.

    Parameters
    ----------
    path : path-like
        The CSV file.
    kinds : mapping
        Required column name -> physical kind, as for :func:`read_table`.

    Returns
    -------
    columns : dict
        Column name -> float array in SI.
    lines : ndarray of int
        The line number (from 1) of each data row.

    Raises
    ------
    ParameterError
        As :func:`read_table`.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "a.csv"
    >>> _ = p.write_text(chr(10).join(["x [mm]", "1", "", "2"]))
    >>> read_table_lines(p, {"x": "length"})[1]
    array([2, 4])
    """
    name = str(path)
    text = read_text_file(path)
    numbered = [
        (line, row)
        for line, row in enumerate(csv.reader(io.StringIO(text)), start=1)
        if any(c.strip() for c in row)
    ]
    rows = [row for _, row in numbered]
    if len(rows) < 2:
        raise ParameterError(name, f"{len(rows)} row(s)", "a header row and at least one data row")
    header = [parse_header(cell, name) for cell in rows[0]]
    columns = {col: (i, unit) for i, (col, unit) in enumerate(header)}
    lines = np.array([line for line, _ in numbered[1:]], dtype=int)
    out: dict[str, FloatArray] = {}
    for col, kind in kinds.items():
        if col not in columns:
            raise ParameterError(
                name,
                [c for c, _ in header],
                f"columns that include '{col}' (header like '{col} [in]')",
                where="header",
            )
        index, unit = columns[col]
        if kind != "dimensionless" and not unit:
            raise ParameterError(
                name, "no unit", f"a unit in brackets, e.g. '{col} [in]'", f"column '{col}'"
            )
        factor = si_factor(unit, kind, f"{name}: unit of column '{col}'")
        out[col] = factor * _column(rows, lines, index, col, name)
    return out, lines


def table_columns(path: str | os.PathLike[str]) -> list[str]:
    """The column names of a CSV file's header (units apart), for choosing how to read it.

    Parameters
    ----------
    path : path-like
        The CSV file.

    Returns
    -------
    list of str
        The names, in order.

    Raises
    ------
    ParameterError
        As :func:`read_table` for a file that is not a readable table.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "a.csv"
    >>> _ = p.write_text("deflection [in],load [lbf]" + chr(10) + "1,2")
    >>> table_columns(p)
    ['deflection', 'load']
    """
    name = str(path)
    for row in csv.reader(io.StringIO(read_text_file(path))):
        if any(c.strip() for c in row):
            return [parse_header(cell, name)[0] for cell in row]
    raise ParameterError(name, "no header", "a header row and at least one data row")


#: Largest data file read [bytes]: 64 MiB, some two million rows of two columns.
MAX_FILE_BYTES = 64 * 1024**2


def read_text_file(path: str | os.PathLike[str]) -> str:
    """The text of a UTF-8 file (with or without a byte-order mark), refusing anything else.

    Only a regular file is read (not a folder, a device or a pipe, which could be endless), of
    at most :data:`MAX_FILE_BYTES`, holding text (no NUL byte) in UTF-8.

    Parameters
    ----------
    path : path-like
        The file.

    Returns
    -------
    str
        Its text.

    Raises
    ------
    ParameterError
        Naming the file, if it is missing, unreadable, not a regular file, too large, binary or
        not UTF-8.

    Examples
    --------
    >>> import codecs, tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "a.csv"
    >>> _ = p.write_bytes(codecs.BOM_UTF8 + b"x [mm],1")
    >>> read_text_file(p)
    'x [mm],1'
    >>> _ = p.write_bytes("x [mm],1".encode("utf-16"))
    >>> read_text_file(p)
    Traceback (most recent call last):
    ...
    tireshell.common.errors.ParameterError: data file = '...' is invalid: must be a text file ...
    """
    name = str(path)
    try:
        with open(path, "rb") as handle:
            kind = os.fstat(handle.fileno()).st_mode
            if not stat.S_ISREG(kind):
                what = "a folder" if stat.S_ISDIR(kind) else "a device or pipe"
                raise ParameterError("data file", name, f"a regular file (this is {what})")
            data = handle.read(MAX_FILE_BYTES + 1)
    except IsADirectoryError:
        raise ParameterError("data file", name, "a regular file (this is a folder)") from None
    except OSError as exc:
        raise ParameterError("data file", name, f"a readable file ({exc.strerror})") from None
    if len(data) > MAX_FILE_BYTES:
        raise ParameterError("data file", name, f"at most {MAX_FILE_BYTES // 1024**2} MiB")
    if b"\0" in data:
        raise ParameterError("data file", name, "a text file (it holds binary data: a NUL byte)")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise ParameterError(
            "data file", name, f"UTF-8 text (line {line} holds a byte that is not UTF-8)"
        ) from None


def _column(
    rows: Sequence[Sequence[str]], lines: NDArray[np.int_], index: int, col: str, name: str
) -> FloatArray:
    values = []
    width = len(rows[0])
    for line, row in zip(lines.tolist(), rows[1:], strict=True):
        if len(row) != width:
            raise ParameterError(
                name, f"{len(row)} cells", f"{width} cells, as in the header", f"line {line}"
            )
        try:
            value = float(row[index])
        except ValueError:
            raise ParameterError(
                name, row[index], "a number", f"line {line}, column '{col}'"
            ) from None
        if not math.isfinite(value):
            raise ParameterError(
                name, row[index], "a finite number", f"line {line}, column '{col}'"
            )
        values.append(value)
    return np.asarray(values, dtype=float)


def write_table(
    path: str | os.PathLike[str],
    columns: Mapping[str, tuple[str, ArrayLike]],
    *,
    precision: int = 10,
    name: str = "output",
) -> Path:
    """Write SI columns to a CSV in the units named, atomically.

    Parameters
    ----------
    path : path-like
        Target file; its folder must exist.
    columns : mapping
        Column name -> (unit, SI values).  Use ``""`` or ``"-"`` for dimensionless.
    precision : int
        Significant digits written.
    name : str
        The parameter (or option) named in errors.

    Returns
    -------
    pathlib.Path
        The file written.

    Raises
    ------
    ParameterError
        If the columns differ in length, a unit is unknown or the file cannot be written.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> p = write_table(folder / "t.csv", {"deflection": ("in", [0.0254])})
    >>> p.read_text().splitlines()
    ['deflection [in]', '1']
    """
    target = Path(path)
    names = list(columns)
    data = [np.atleast_1d(np.asarray(columns[n][1], dtype=float)) for n in names]
    if len({d.size for d in data}) > 1:
        raise ParameterError("columns", [d.size for d in data], "all of the same length")
    scaled = [
        d / si_factor(columns[n][0], None, f"unit of column '{n}'")
        for n, d in zip(names, data, strict=True)
    ]
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow([f"{n} [{columns[n][0] or '-'}]" for n in names])
    for row in zip(*scaled, strict=True):
        writer.writerow([f"{v:.{precision}g}" for v in row])
    write_atomic(target, buffer.getvalue().encode(), name)
    return target
