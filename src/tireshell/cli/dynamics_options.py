"""Options and helpers of the dynamics commands (``modes``, ``response``, ``rolling``): the
dimensional band."""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from ..common.errors import ParameterError
from ..dynamics.modes import band_groups
from ..dynamics.speed import StandingWave, check_groups
from .options import (
    GroupSource,
    Parser,
    add_K,
    add_radius,
    damping,
    density,
    group_errors,
    length,
    pressure,
)

__all__ = [
    "BAND_ALIASES",
    "BAND_GROUPS",
    "add_dynamic_band_options",
    "check_speed",
    "dynamic_band",
]

#: Library parameter names of the band that are not an option's destination.
BAND_ALIASES = {"tangential_modulus": "--tangential-foundation-modulus"}


def add_dynamic_band_options(p: Parser, tangential: bool = True) -> None:
    """The band, its foundation, inflation and damping, all dimensional (``--K`` instead of k).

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


def dynamic_band(args: argparse.Namespace) -> dict[str, Any]:
    """The band options as the keyword arguments of the dynamics functions, checked together.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options of :func:`add_dynamic_band_options` and ``--model`` (a command
        without them is the report model without a tangential foundation).

    Returns
    -------
    dict
        ``radius``, ``thickness``, ``modulus``, ``density`` (SI), ``foundation_modulus`` or
        ``K`` (the other None), ``pressure`` and ``tangential_modulus``.

    Raises
    ------
    ParameterError
        If both or neither of ``--K`` and ``--foundation-modulus`` are given, the report
        model is given a tangential foundation, or a group of the band is out of range
        (:func:`~tireshell.dynamics.speed.check_groups`), named by the option that set it.
    """
    if (args.foundation_modulus is None) == (args.K is None):
        raise ParameterError("--K", args.K, "given, or --foundation-modulus instead (exactly one)")
    tangential = getattr(args, "tangential_foundation_modulus", 0.0)
    report = getattr(args, "model", "report") == "report"
    if report and "tangential_foundation_modulus" in getattr(args, "tire_file_options", ()):
        tangential = 0.0  # a tire file describes the tire: the report model has no k_t to use
    if report and np.any(np.asarray(tangential) != 0.0):
        raise ParameterError(
            "--tangential-foundation-modulus",
            tangential,
            "0 for the report model (radial inertia only; use --model inextensible)",
        )
    band = {
        "radius": args.radius,
        "thickness": args.thickness,
        "modulus": args.modulus,
        "density": args.density,
        "foundation_modulus": args.foundation_modulus,
        "K": args.K,
        "pressure": args.pressure,
        "tangential_modulus": tangential,
    }
    with group_errors(
        args, BAND_GROUPS
    ):  # the groups in range before any work (the wave scan needs it)
        _, K, S, K_t = band_groups(**{k: v for k, v in band.items() if k != "density"})
        check_groups(K, S, K_t)
    return band


#: The groups of the band and the options that set them (:func:`~.options.group_errors`).
BAND_GROUPS: dict[str, GroupSource] = {
    "S": ("--pressure", "pressure", "S = 12 p_i a^3/(E h^3)"),
    "K": (
        "--K",
        "foundation_modulus",
        "K = 12 (k/E) (a/h)^3 (with --thickness, --modulus, --radius)",
    ),
    "K_t": (
        "--tangential-foundation-modulus",
        "tangential_foundation_modulus",
        "K_t = 12 (k_t/E) (a/h)^3 (with --thickness, --modulus, --radius)",
    ),
}


def check_speed(speed: float, wave: StandingWave) -> None:
    """Refuse a ``--speed`` below 0 or at or above the standing-wave speed, naming it.

    Parameters
    ----------
    speed : float
        ``--speed`` [m/s].
    wave : StandingWave
        The band's least standing wave (:func:`~tireshell.dynamics.speed.critical_speed`).

    Raises
    ------
    ParameterError
        Naming ``--speed``, the critical speed and its order.
    """
    if not speed >= 0.0:
        raise ParameterError("--speed", speed, ">= 0 m/s")
    critical = float(wave.speed)
    if speed >= critical:
        raise ParameterError(
            "--speed",
            speed,
            f"below the standing-wave speed {critical:.6g} m/s (order n = {int(wave.order)}), "
            "where the steady solution does not exist",
        )
