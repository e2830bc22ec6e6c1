"""Options of the commands on the dimensional band (``modes``, ``rolling``): the ring itself."""

from __future__ import annotations

import argparse
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

from ..common.errors import ParameterError
from .options import Parser, add_K, add_radius, damping, density, length, pressure, speed

__all__ = ["add_ring_options", "pressure_errors", "ring_from"]


def add_ring_options(p: Parser, *, tangential: bool = True) -> None:
    """The band (``--radius``, ``--thickness``, ``--width``, ``--modulus``, ``--density``), its
    foundation (``--foundation-modulus`` or ``--K``, ``--damping``), ``--pressure`` and
    ``--speed``.

    Parameters
    ----------
    p : Parser
        The command's subparser, modified in place.
    tangential : bool
        If True, also ``--tangential-foundation-modulus`` (the inextensible model).
    """
    add_radius(p)
    p.add_argument("--thickness", required=True, type=length("--thickness"), help="thickness h")
    p.add_argument("--width", required=True, type=length("--width"), help="band width b")
    p.add_argument("--modulus", required=True, type=pressure("--modulus"), help="Young's E")
    p.add_argument("--density", required=True, type=density("--density"), help="band density")
    p.add_argument(
        "--foundation-modulus",
        type=pressure("--foundation-modulus"),
        help="radial foundation modulus k [pressure per unit w/a]; or --K",
    )
    add_K(p, required=False, help="kbar/alpha^2, Eq. (17), instead of --foundation-modulus")
    if tangential:
        p.add_argument(
            "--tangential-foundation-modulus",
            type=pressure("--tangential-foundation-modulus"),
            default=0.0,
            help="tangential foundation modulus k_t (inextensible model)",
        )
    p.add_argument("--pressure", type=pressure("--pressure"), default=0.0, help="inflation p_i")
    p.add_argument("--damping", type=damping("--damping"), default=0.0, help="foundation c")
    p.add_argument("--speed", type=speed("--speed"), help="rolling speed V, against V_crit")


def ring_from(args: argparse.Namespace) -> dict[str, Any]:
    """The band's keyword arguments for :func:`tireshell.dynamics.modes.band_groups` and kin.

    Parameters
    ----------
    args : argparse.Namespace
        The options of :func:`add_ring_options` (SI units).

    Returns
    -------
    dict
        ``radius``, ``thickness``, ``modulus``, ``density``, ``foundation_modulus``, ``K``,
        ``pressure``, ``tangential_modulus``.

    Raises
    ------
    ParameterError
        If both or neither of ``--K`` and ``--foundation-modulus`` are given.
    """
    if (args.foundation_modulus is None) == (args.K is None):
        raise ParameterError("--K", args.K, "given, or --foundation-modulus instead (exactly one)")
    return {
        "radius": args.radius,
        "thickness": args.thickness,
        "modulus": args.modulus,
        "density": args.density,
        "foundation_modulus": args.foundation_modulus,
        "K": args.K,
        "pressure": args.pressure,
        "tangential_modulus": getattr(args, "tangential_foundation_modulus", 0.0),
    }


@contextmanager
def pressure_errors(args: argparse.Namespace) -> Iterator[None]:
    """An error about the tension group ``S`` is one about ``--pressure``, which set it.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options (``pressure`` [Pa]).

    Yields
    ------
    None
        The block runs inside.

    Raises
    ------
    ParameterError
        An error about ``S`` raised in the block, as one about ``--pressure``.
    """
    try:
        yield
    except ParameterError as exc:
        if exc.name != "S" or args.pressure is None:
            raise
        raise ParameterError(
            "--pressure",
            args.pressure,
            f"such that S = 12 p_i a^3/(E h^3) (here {float(exc.value):.6g}) is {exc.valid}",
        ) from None
