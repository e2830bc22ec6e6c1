"""Options and helpers of the contact commands (``contact``, ``load-deflection``, ``calibrate``)."""

from __future__ import annotations

import argparse
from collections.abc import Iterator
from contextlib import contextmanager

from ..band.groups import tension_group, tread_compliance
from ..band.parameters import load_scale, pressure_scale
from ..common.checks import check_positive
from ..common.errors import ParameterError
from ..contact.solution import ContactSolverError
from .options import (
    GroupSource,
    Parser,
    add_band_options,
    add_K,
    add_radius,
    add_surface_options,
    count,
    layer_stiffness,
    length,
    number,
    option_name,
    pressure,
    profile_errors,
)

__all__ = [
    "INFLATION",
    "TREAD",
    "CommandError",
    "add_contact_options",
    "add_inflation_options",
    "add_tread_options",
    "check_plot_targets",
    "load_scale_from",
    "pressure_scale_from",
    "solver_errors",
    "solver_failed",
    "tension_group_from",
    "tread_compliance_from",
]


class CommandError(Exception):
    """A command cannot answer at the settings given (exit status 2, as for bad input)."""


def solver_failed(exc: ContactSolverError) -> CommandError:
    """The one-line error for a contact solver that failed.

    Parameters
    ----------
    exc : ContactSolverError
        The solver's error; its message is joined onto one line.

    Returns
    -------
    CommandError
        The error to raise (exit status 2), saying which options to change.
    """
    why = " ".join(str(exc).split())
    return CommandError(f"contact solver failed ({why}); try another --nodes or --method")


@contextmanager
def solver_errors(profile: str | None = None) -> Iterator[None]:
    """Turn a contact solver's failure inside the block into the one-line :class:`CommandError`.

    Parameters
    ----------
    profile : str, optional
        The ``--profile`` file, named in errors about the profile raised inside the block
        (:func:`~tireshell.cli.options.profile_errors`); default None leaves them unchanged.

    Yields
    ------
    None
        The block runs inside.

    Raises
    ------
    CommandError
        If the block raises :class:`~tireshell.contact.solution.ContactSolverError`
        (:func:`solver_failed`).
    """
    try:
        with profile_errors(profile):
            yield
    except ContactSolverError as exc:
        raise solver_failed(exc) from None


def add_contact_options(p: Parser, with_deflection: bool) -> None:
    """Options shared by ``contact`` and ``load-deflection``.

    Adds ``--radius``, ``--K``, the surface options, ``--method``, ``--nodes`` and the band
    options (lengths in metres, pressures in pascals unless a unit is given).

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    with_deflection : bool
        If True, also add the required ``--deflection`` (``contact``; ``load-deflection`` takes
        its deflections otherwise).
    """
    add_radius(p)
    if with_deflection:
        p.add_argument(
            "--deflection",
            required=True,
            type=length("--deflection"),
            help="deflection H of the tire at the axle, from the unloaded band",
        )
    add_K(p)
    add_surface_options(p)
    p.add_argument(
        "--method",
        choices=("exact", "report", "discrete"),
        default="exact",
        help="exact: semi-analytic on flat road and drum, discretised otherwise (default)",
    )
    p.add_argument(
        "--nodes", type=count("--nodes"), help="grid of the discretised solution (default 4096)"
    )
    add_band_options(p)


def load_scale_from(args: argparse.Namespace) -> float | None:
    """``b E h^3/(12 a^2)`` [N] from the band options; None when none is given.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options: ``radius`` [m], ``K`` [-] and the band options ``width``,
        ``thickness`` [m], ``modulus``, ``foundation_modulus`` [Pa] (each possibly None).

    Returns
    -------
    float or None
        Load scale [N] that turns a load parameter into a force, or None when no band option
        is given (or only ``--thickness`` and ``--modulus``, with ``--pressure`` or
        ``--tread-stiffness``).

    Raises
    ------
    ParameterError
        If the band options given are not enough for a force, or are out of range.
    """
    dims = (args.width, args.thickness, args.modulus, args.foundation_modulus)
    if all(v is None for v in dims):
        return None
    for_groups = (getattr(args, name, None) is not None for name in ("pressure", "tread_stiffness"))
    if any(for_groups) and args.width is None and args.foundation_modulus is None:
        # --thickness and --modulus given for S = 12 p_i a^3/(E h^3) or c = E h^3/(12 a^4 k_tr)
        return None
    try:
        return load_scale(
            args.radius,
            args.width,
            thickness=args.thickness,
            modulus=args.modulus,
            foundation_modulus=args.foundation_modulus,
            K=args.K,
        )
    except ParameterError as exc:
        if exc.name == "foundation_modulus" and exc.value is not None:
            raise ParameterError(
                "--foundation-modulus",
                exc.value,
                "given instead of --thickness/--modulus, not with them",
            ) from None
        if exc.value is None:  # a missing option: say which ones go together
            raise ParameterError(
                option_name(exc.name),
                None,
                "given: forces need --width with --thickness and --modulus, or --width with "
                "--foundation-modulus",
            ) from None
        raise


def pressure_scale_from(args: argparse.Namespace) -> float | None:
    """Pascals per unit dimensionless pressure ``q`` from the band options; None without them.

    ``E h^3/(12 a^3)`` from ``--thickness`` and ``--modulus``, or ``k/K`` from
    ``--foundation-modulus`` (:func:`~tireshell.band.groups.pressure_scale`); no width is
    needed.  Call it after :func:`load_scale_from`, which refuses incomplete band options.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options: ``radius`` [m], ``K`` [-], ``thickness`` [m], ``modulus`` and
        ``foundation_modulus`` [Pa] (each possibly None).

    Returns
    -------
    float or None
        The pressure scale [Pa], or None when neither pair is given.
    """
    if args.thickness is not None and args.modulus is not None:
        return pressure_scale(args.radius, thickness=args.thickness, modulus=args.modulus)
    if args.foundation_modulus is not None and args.thickness is None and args.modulus is None:
        return pressure_scale(args.radius, foundation_modulus=args.foundation_modulus, K=args.K)
    return None


def check_plot_targets(*targets: tuple[str, str | None]) -> None:
    """Check ``--plot``-style options before any work (extension, folder, matplotlib).

    Parameters
    ----------
    *targets : tuple of (str, str or None)
        Pairs of an option name (``"--plot"``) and the figure path it gave (None when the
        option is not given, which is not checked).

    Raises
    ------
    ParameterError
        If a path has an unsupported extension or no existing folder, or matplotlib is
        missing while a figure is asked for.
    """
    from ..plots.base import check_plot_path, require_matplotlib

    wanted = [(name, path) for name, path in targets if path is not None]
    for name, path in wanted:
        check_plot_path(path, name)
    if wanted:
        try:
            require_matplotlib()
        except ImportError as exc:
            raise ParameterError(
                wanted[0][0], wanted[0][1], f"matplotlib installed ({exc})"
            ) from None


def add_inflation_options(p: Parser, with_dimensions: bool = False) -> None:
    """``--tension-group S`` or ``--pressure p_i``: the inflated band (default uninflated).

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    with_dimensions : bool
        If True, also add ``--thickness`` and ``--modulus`` (commands without the band
        options), which ``--pressure`` needs.
    """
    p.add_argument(
        "--tension-group",
        type=number("--tension-group"),
        help="tension group S = 12 p_i a^3/(E h^3) of the inflated band (default 0, the "
        "report's model; negative for an external pressure)",
    )
    p.add_argument(
        "--pressure",
        type=pressure("--pressure"),
        help="inflation pressure p_i, for S = 12 p_i a^3/(E h^3) (needs --thickness and "
        "--modulus); instead of --tension-group",
    )
    if with_dimensions:
        p.add_argument("--thickness", type=length("--thickness"), help="band thickness h")
        p.add_argument("--modulus", type=pressure("--modulus"), help="Young's modulus E")


def tension_group_from(args: argparse.Namespace) -> float:
    """The tension group ``S`` [-] from ``--tension-group``, or from ``--pressure``.

    ``S = T a^2/(E I) = 12 p_i a^3/(E h^3)`` with the hoop tension ``T = p_i b a`` and
    ``I = b h^3/12`` (:class:`~tireshell.band.operator.BandOperator`).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options: ``tension_group`` [-], ``pressure`` [Pa], ``radius``,
        ``thickness`` [m] and ``modulus`` [Pa] (each possibly None).

    Returns
    -------
    float
        ``S`` [-]; 0 when neither option is given.

    Raises
    ------
    ParameterError
        If both options are given, the pressure is negative, or ``--pressure`` lacks
        ``--thickness`` or ``--modulus``.
    """
    given, p_i = args.tension_group, args.pressure
    if p_i is None:
        return 0.0 if given is None else float(given)
    if given is not None:
        raise ParameterError("--pressure", p_i, "given instead of --tension-group, not with it")
    if not p_i >= 0.0:
        raise ParameterError(
            "--pressure", p_i, ">= 0 (an external pressure is a negative --tension-group)"
        )
    for option, value in (("--thickness", args.thickness), ("--modulus", args.modulus)):
        if value is None:
            raise ParameterError(option, None, "given with --pressure: S = 12 p_i a^3/(E h^3)")
        check_positive(option, value)
    if p_i == 0.0:
        return 0.0
    return float(tension_group(args.radius, args.thickness, args.modulus, p_i))


def add_tread_options(p: Parser) -> None:
    """``--tread-stiffness k_tr`` or ``--tread-compliance c``: a tread layer (default none).

    ``--tread-stiffness`` needs ``--thickness`` and ``--modulus`` (the band options, or those
    of :func:`add_inflation_options` with ``with_dimensions``).

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    """
    p.add_argument(
        "--tread-stiffness",
        type=layer_stiffness("--tread-stiffness"),
        help="stiffness k_tr of a Winkler tread layer between band and road, pressure per "
        "unit compression, for c = E h^3/(12 a^4 k_tr) (needs --thickness and --modulus); "
        "instead of --tread-compliance",
    )
    p.add_argument(
        "--tread-compliance",
        type=number("--tread-compliance"),
        help="tread compliance group c = E h^3/(12 a^4 k_tr) (default 0: no tread layer, the "
        "report's model)",
    )


def tread_compliance_from(args: argparse.Namespace) -> float:
    """The tread compliance group ``c`` [-] from ``--tread-compliance``, or ``--tread-stiffness``.

    ``c = E h^3/(12 a^4 k_tr)`` (:func:`~tireshell.band.groups.tread_compliance`).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options: ``tread_compliance`` [-], ``tread_stiffness`` [Pa/m], ``radius``,
        ``thickness`` [m] and ``modulus`` [Pa] (each possibly None).

    Returns
    -------
    float
        ``c`` [-]; 0 when neither option is given.

    Raises
    ------
    ParameterError
        If both options are given, the stiffness is not positive, or ``--tread-stiffness``
        lacks ``--thickness`` or ``--modulus``.
    """
    given, k_tr = args.tread_compliance, args.tread_stiffness
    if k_tr is None:
        return 0.0 if given is None else float(given)
    if given is not None:
        raise ParameterError(
            "--tread-stiffness", k_tr, "given instead of --tread-compliance, not with it"
        )
    check_positive("--tread-stiffness", k_tr)
    for option, value in (("--thickness", args.thickness), ("--modulus", args.modulus)):
        if value is None:
            raise ParameterError(
                option, None, "given with --tread-stiffness: c = E h^3/(12 a^4 k_tr)"
            )
        check_positive(option, value)
    return float(tread_compliance(args.radius, args.thickness, args.modulus, k_tr))


#: The inflated band's group and the options that set it (:func:`~.options.group_errors`).
INFLATION: dict[str, GroupSource] = {
    "S": ("--tension-group", "pressure", "S = 12 p_i a^3/(E h^3)"),
}
#: The tread layer's group and the options that set it (:func:`~.options.group_errors`).
TREAD: dict[str, GroupSource] = {
    "tread_compliance": ("--tread-compliance", "tread_stiffness", "c = E h^3/(12 a^4 k_tr)"),
}
