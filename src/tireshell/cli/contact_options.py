"""Options and helpers of the contact commands (``contact``, ``load-deflection``)."""

from __future__ import annotations

import argparse
from collections.abc import Iterator
from contextlib import contextmanager

from ..band.parameters import load_scale
from ..common.errors import ParameterError
from ..contact.solution import ContactSolverError
from .options import (
    Parser,
    add_band_options,
    add_K,
    add_radius,
    add_surface_options,
    count,
    length,
    option_name,
    profile_errors,
)

__all__ = [
    "CommandError",
    "add_contact_options",
    "check_plot_targets",
    "load_scale_from",
    "solver_errors",
    "solver_failed",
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
        is given.

    Raises
    ------
    ParameterError
        If the band options given are not enough for a force, or are out of range.
    """
    dims = (args.width, args.thickness, args.modulus, args.foundation_modulus)
    if all(v is None for v in dims):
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
