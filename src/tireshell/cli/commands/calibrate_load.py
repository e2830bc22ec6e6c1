"""``tireshell calibrate-load``: the load scale (and K) from measured load and deflection."""

from __future__ import annotations

import argparse
from typing import Any

from ...common.checks import check_positive
from ...common.errors import ParameterError
from ...contact.calibration import fit_load_scale
from ...io.tables import read_table_lines
from ..options import Parser, add_K, add_radius, length
from ..output import Output, Row, format_value
from .calibrate import at_line

__all__ = ["ALIASES", "HELP", "configure", "run"]

HELP = "Fit the load scale b E h^3/(12 a^2) (and K) to measured load against deflection"
ALIASES = {"deflections": "--data", "loads": "--data"}
#: Library argument -> (column of the data file, SI unit), for :func:`.calibrate.at_line`.
_COLUMNS = {"deflections": ("deflection", "m"), "loads": ("load", "N")}


def configure(p: Parser) -> None:
    """Add the options of ``tireshell calibrate-load``: ``--radius``, ``--data``, ``--K``.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    add_radius(p)
    p.add_argument(
        "--data", required=True, help="CSV with columns 'deflection [unit]' and 'load [unit]'"
    )
    add_K(p, required=False, help="foundation ratio; fitted when omitted")
    p.add_argument("--width", type=length("--width"), help="band width b: also report E h^3 and k")


def run(args: argparse.Namespace) -> Output:
    """The load scale ``b E h^3/(12 a^2)`` (and ``K`` unless given) fitted to ``--data``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options: ``radius`` [m], ``data`` (CSV of deflection and load), ``K`` [-]
        or None to fit it, and ``width`` [m] or None.

    Returns
    -------
    Output
        The fit: ``K`` [-], ``load_scale_N`` [N], their standard errors, ``rms_residual_N``
        [N], and with ``--width`` also ``E_h3_Nm`` [N m] and ``foundation_modulus_Pa`` [Pa].

    Raises
    ------
    ParameterError
        If the data file or an input is bad.
    """
    if args.width is not None:
        check_positive("width", args.width)
    cols, lines = read_table_lines(args.data, {"deflection": "length", "load": "force"})
    try:
        fit = fit_load_scale(args.radius, cols["deflection"], cols["load"], K=args.K)
    except ParameterError as exc:
        raise at_line(exc, args.data, _COLUMNS, lines) from None
    payload: dict[str, Any] = {
        "radius_m": args.radius,
        "n_points": int(cols["load"].size),
        **fit.to_dict(),
    }
    rows: list[Row | str] = [
        Row("K" + (" (given)" if args.K is not None else " (fitted)"), "K"),
        Row("standard error of K", "K_stderr"),
        Row("load scale b E h^3/(12 a^2)", "load_scale_N"),
        Row("its standard error", "load_scale_stderr_N"),
        Row("rms load residual", "rms_residual_N"),
    ]
    if args.width is not None:
        payload["E_h3_Nm"] = fit.modulus_thickness_cubed(args.radius, args.width)
        payload["foundation_modulus_Pa"] = fit.foundation_modulus(args.radius, args.width)
        rows += [Row("E h^3 [N m]", "E_h3_Nm"), Row("k (Eq. 17)", "foundation_modulus_Pa")]
    return Output(
        payload,
        lambda: (
            f"Load scale from {payload['n_points']} loads (exact contact), "
            f"radius {format_value('radius_m', args.radius)}"
        ),
        rows,
    )
