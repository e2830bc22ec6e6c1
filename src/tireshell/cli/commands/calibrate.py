"""``tireshell calibrate``: K from measured deflection and patch length (Eq. 16 or exact)."""

from __future__ import annotations

import argparse
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ...common.errors import ParameterError
from ...contact.calibration import calibrate_K_exact, fit_K_exact
from ...io.tables import read_table_lines
from ...report.calibration import calibrate_K, fit_K
from ..contact_options import (
    add_inflation_options,
    add_tread_options,
    inflation_errors,
    tension_group_from,
    tread_compliance_from,
    tread_errors,
)
from ..options import Parser, add_radius, length
from ..output import Output, Row, format_value

__all__ = ["ALIASES", "HELP", "at_line", "configure", "run"]

HELP = "Calibrate K from measured deflection and patch length"
#: Library names read from the data file.
ALIASES = {"deflections": "--data", "patch_lengths": "--data"}


#: Library argument -> (column of the data file, SI unit of the values the library sees).
_COLUMNS = {"deflections": ("deflection", "m"), "patch_lengths": ("patch_length", "m")}


def at_line(
    exc: ParameterError,
    path: str,
    columns: Mapping[str, tuple[str, str]],
    lines: Sequence[int] | NDArray[np.int_],
) -> ParameterError:
    """An error of a fit to the columns of a data file, naming the file and the line.

    The library names a bad pair by its element ``i`` of an argument read from a column;
    data row ``i`` stands on line ``lines[i]`` of the file
    (:func:`~tireshell.io.tables.read_table_lines`).

    Parameters
    ----------
    exc : ParameterError
        The error from the fit.
    path : str
        The data file.
    columns : mapping
        Library argument -> (column name, SI unit of its values).
    lines : sequence of int
        The line of each data row.

    Returns
    -------
    ParameterError
        Naming the file, ``line N, column 'name'`` and the value with its unit, or ``exc``
        unchanged when it is not about one element of a column.
    """
    if exc.name not in columns or not exc.where.startswith("element "):
        return exc
    column, unit = columns[exc.name]
    line = int(lines[int(exc.where.split()[1])])
    value = f"{exc.value:.6g} {unit}" if isinstance(exc.value, float) else exc.value
    return ParameterError(path, value, f"{exc.valid} [{unit}]", f"line {line}, column '{column}'")


def configure(p: Parser) -> None:
    """Add the options of ``tireshell calibrate``: ``--radius``, a footprint or ``--data``.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    add_radius(p)
    p.add_argument("--deflection", type=length("--deflection"), help="measured deflection H")
    p.add_argument("--patch-length", type=length("--patch-length"), help="measured patch length")
    p.add_argument("--data", help="CSV with columns 'deflection [unit]' and 'patch_length [unit]'")
    p.add_argument(
        "--method",
        choices=("report", "exact"),
        default="report",
        help="report: the Eq. (16) criterion (default); exact: the exact contact solution",
    )
    add_inflation_options(p, with_dimensions=True)
    add_tread_options(p)


def run(args: argparse.Namespace) -> Output:
    """K from one footprint (``--deflection``, ``--patch-length``) or a fit to ``--data``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options: ``radius``, ``deflection``, ``patch_length`` [m], ``data`` (a CSV
        path or None), ``method`` (``"report"`` or ``"exact"``) and ``tension_group`` [-] or
        ``pressure``, ``thickness``, ``modulus`` (the inflated band, S given), and
        ``tread_compliance`` or ``tread_stiffness`` [Pa/m] (a tread layer, ``c`` given; with
        ``--method exact`` only).

    Returns
    -------
    Output
        ``K`` [-] with the inputs [m], or for ``--data`` the fit (``K``, ``K_stderr`` [-],
        ``rms_residual_m`` [m], ``n_points``).

    Raises
    ------
    ParameterError
        If ``--data`` is mixed with a single footprint, one of the pair is missing, or an
        input is out of range.
    """
    exact = args.method == "exact"
    tension = tension_group_from(args)
    tread = tread_compliance_from(args)
    if tread != 0.0 and not exact:
        option = "--tread-stiffness" if args.tread_stiffness is not None else "--tread-compliance"
        raise ParameterError(
            option,
            args.tread_stiffness if args.tread_stiffness is not None else tread,
            "given with --method exact only (the report's criterion, Eq. 16, is the bare band's)",
        )
    layer: dict[str, Any] = {"tread_compliance": tread} if tread else {}  # Eq. 16 has none
    label = ("exact contact" if exact else "Eq. 16") + (f", S = {tension:g}" if tension else "")
    label += f", c = {tread:g}" if tread else ""
    if args.data is not None:
        if args.deflection is not None or args.patch_length is not None:
            raise ParameterError("--data", args.data, "used without --deflection/--patch-length")
        cols, lines = read_table_lines(
            args.data, {"deflection": "length", "patch_length": "length"}
        )
        fitter = fit_K_exact if exact else fit_K
        try:
            with inflation_errors(args, tension), tread_errors(args, tread):
                fit = fitter(
                    args.radius, cols["deflection"], cols["patch_length"], S=tension, **layer
                )
        except ParameterError as exc:
            raise at_line(exc, args.data, _COLUMNS, lines) from None
        payload = {"method": args.method, "radius_m": args.radius, **fit.to_dict()}
        return Output(
            payload,
            lambda: (
                f"Least-squares K from {fit.n_points} footprints ({label}), "
                f"radius {format_value('radius_m', args.radius)}"
            ),
            [
                Row("K", "K"),
                Row("standard error of K", "K_stderr"),
                Row("rms patch-length residual", "rms_residual_m"),
            ],
        )
    if args.deflection is None or args.patch_length is None:
        raise ParameterError(
            "--deflection/--patch-length", None, "both given, or --data FILE.csv instead"
        )
    single = calibrate_K_exact if exact else calibrate_K
    with inflation_errors(args, tension), tread_errors(args, tread):
        K = float(single(args.radius, args.deflection, args.patch_length, S=tension, **layer))
    payload = {
        "method": args.method,
        "radius_m": args.radius,
        "deflection_m": args.deflection,
        "patch_length_m": args.patch_length,
        "K": K,
        "tension_group_S": tension,
        "tread_compliance_c": tread,
    }
    return Output(
        payload,
        lambda: (
            f"K reproducing one footprint ({label}), radius {format_value('radius_m', args.radius)}"
        ),
        [Row("deflection", "deflection_m"), Row("patch length", "patch_length_m"), Row("K", "K")],
    )
