"""``tireshell calibrate``: K from measured deflection and patch length (Eq. 16 or exact).

With ``--fit-tension-group --loads FILE`` the tension group ``S`` and the load scale are fitted
with ``K`` to the footprints and the loads
(:func:`~tireshell.contact.tension_fit.fit_K_and_tension`).
"""

from __future__ import annotations

import argparse
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ...common.errors import ParameterError
from ...contact.calibration import calibrate_K_exact, fit_K_exact
from ...contact.tension_fit import fit_K_and_tension
from ...io.tables import read_table_lines
from ...report.calibration import calibrate_K, fit_K
from ..contact_options import (
    INFLATION,
    TREAD,
    add_inflation_options,
    add_tread_options,
    tension_group_from,
    tread_compliance_from,
)
from ..options import Parser, add_radius, force, group_errors, length
from ..output import Output, Row, format_value

__all__ = ["ALIASES", "HELP", "at_line", "configure", "run"]

HELP = "Calibrate K from measured deflection and patch length"
#: Library names read from the data file.
ALIASES = {
    "deflections": "--data",
    "patch_lengths": "--data",
    "load_deflections": "--loads",
    "loads": "--loads",
    "patch_scatter": "--patch-scatter",
    "load_scatter": "--load-scatter",
}


#: Library argument -> (column of the data file, SI unit of the values the library sees).
_COLUMNS = {"deflections": ("deflection", "m"), "patch_lengths": ("patch_length", "m")}
#: The same for the ``--loads`` file.
_LOAD_COLUMNS = {"load_deflections": ("deflection", "m"), "loads": ("load", "N")}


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
        help="report: the Eq. (16) criterion (default); exact: the exact contact solution "
        "(the default with --fit-tension-group)",
    )
    add_inflation_options(p, with_dimensions=True)
    add_tread_options(p)
    p.add_argument(
        "--fit-tension-group",
        action="store_true",
        help="fit the tension group S and the load scale with K, to --data and --loads "
        "(exact contact; instead of --tension-group/--pressure)",
    )
    p.add_argument(
        "--loads",
        help="with --fit-tension-group: CSV with columns 'deflection [unit]' and "
        "'load [unit]', at the inflation of the footprints",
    )
    p.add_argument(
        "--patch-scatter",
        type=length("--patch-scatter"),
        help="with --fit-tension-group: known standard deviation of a patch length "
        "(default estimated from the fit)",
    )
    p.add_argument(
        "--load-scatter",
        type=force("--load-scatter"),
        help="with --fit-tension-group: known standard deviation of a load (default estimated)",
    )
    p.add_argument(
        "--width",
        type=length("--width"),
        help="with --fit-tension-group: band width b, to report E h^3, k and the inflation "
        "pressure the fit implies",
    )


def run(args: argparse.Namespace) -> Output:
    """K from one footprint (``--deflection``, ``--patch-length``) or a fit to ``--data``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options: ``radius``, ``deflection``, ``patch_length`` [m], ``data`` (a CSV
        path or None), ``method`` (``"report"``, ``"exact"`` or None for the default) and
        ``tension_group`` [-] or ``pressure``, ``thickness``, ``modulus`` (the inflated band,
        S given), ``tread_compliance`` or ``tread_stiffness`` [Pa/m] (a tread layer, ``c``
        given; with ``--method exact`` only); or ``fit_tension_group`` with ``loads`` (a CSV
        path), ``patch_scatter`` [m], ``load_scatter`` [N] and ``width`` [m] (each possibly
        None) for the joint fit.

    Returns
    -------
    Output
        ``K`` [-] with the inputs [m], or for ``--data`` the fit (``K``, ``K_stderr`` [-],
        ``rms_residual_m`` [m], ``n_points``); with ``--fit-tension-group`` the joint fit
        (:meth:`~tireshell.contact.tension_fit.TensionFit.to_dict`; with ``--width`` also
        ``E_h3_Nm``, ``foundation_modulus_Pa`` and ``inflation_pressure_Pa``).

    Raises
    ------
    ParameterError
        If ``--data`` is mixed with a single footprint, one of the pair is missing, or an
        input is out of range.
    """
    if args.fit_tension_group:
        return _run_joint(args)
    for option in ("loads", "patch_scatter", "load_scatter", "width"):
        if getattr(args, option) is not None:
            name = "--" + option.replace("_", "-")
            raise ParameterError(name, getattr(args, option), "used only with --fit-tension-group")
    args.method = args.method or "report"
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
            with group_errors(args, INFLATION), group_errors(args, TREAD):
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
    with group_errors(args, INFLATION), group_errors(args, TREAD):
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


def _run_joint(args: argparse.Namespace) -> Output:
    """``K``, ``S`` and the load scale fitted to ``--data`` and ``--loads`` together."""
    if args.method == "report":
        raise ParameterError(
            "--method",
            "report",
            "exact with --fit-tension-group (the loads need the exact contact solution)",
        )
    args.method = "exact"
    for option, value in (("--tension-group", args.tension_group), ("--pressure", args.pressure)):
        if value is not None:
            raise ParameterError(option, value, "left out with --fit-tension-group (S is fitted)")
    layer = (
        ("--tread-stiffness", args.tread_stiffness),
        ("--tread-compliance", args.tread_compliance),
    )
    for option, value in layer:
        if value is not None:
            raise ParameterError(
                option,
                value,
                "left out with --fit-tension-group (the joint fit is of the bare band)",
            )
    for option, value in (("--data", args.data), ("--loads", args.loads)):
        if value is None:
            raise ParameterError(option, None, "given with --fit-tension-group")
    if args.deflection is not None or args.patch_length is not None:
        raise ParameterError("--data", args.data, "used without --deflection/--patch-length")
    cols, lines = read_table_lines(args.data, {"deflection": "length", "patch_length": "length"})
    load_cols, load_lines = read_table_lines(args.loads, {"deflection": "length", "load": "force"})
    try:
        fit = fit_K_and_tension(
            args.radius,
            cols["deflection"],
            cols["patch_length"],
            load_cols["deflection"],
            load_cols["load"],
            patch_scatter=args.patch_scatter,
            load_scatter=args.load_scatter,
        )
    except ParameterError as exc:
        if exc.name == "footprints and loads":  # the two files together
            raise exc.renamed("--data/--loads") from None
        named = at_line(exc, args.data, _COLUMNS, lines)
        raise at_line(named, args.loads, _LOAD_COLUMNS, load_lines) from None
    payload = {"method": "exact", "radius_m": args.radius, **fit.to_dict()}
    rows: list[Row | str] = [
        Row("K", "K"),
        Row("standard error of K", "K_stderr"),
        Row("tension group S", "tension_group_S"),
        Row("standard error of S", "tension_group_S_stderr"),
        Row("load scale b E h^3/(12 a^2)", "load_scale_N"),
        Row("its standard error", "load_scale_stderr_N"),
        Row("correlation of K and S", "correlation_K_S"),
        Row("rms patch-length residual", "rms_patch_residual_m"),
        Row("rms load residual", "rms_residual_N"),
    ]
    if args.width is not None:
        payload["E_h3_Nm"] = fit.modulus_thickness_cubed(args.radius, args.width)
        payload["foundation_modulus_Pa"] = fit.foundation_modulus(args.radius, args.width)
        payload["inflation_pressure_Pa"] = fit.inflation_pressure(args.radius, args.width)
        rows += [
            Row("E h^3 [N m]", "E_h3_Nm"),
            Row("k (Eq. 17)", "foundation_modulus_Pa"),
            Row("inflation pressure S E h^3/(12 a^3)", "inflation_pressure_Pa"),
        ]
    out = Output(
        payload,
        lambda: (
            f"K, S and the load scale from {fit.n_footprints} footprints and {fit.n_loads} "
            f"loads (exact contact), radius {format_value('radius_m', args.radius)}"
        ),
        rows,
    )
    if fit.warning:
        out.notes.append(f"warning: {fit.warning}")
    return out
