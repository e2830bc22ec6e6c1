"""The contact figure: (a) pressure and line loads, (b) the deformed band against the surface.

matplotlib is imported only when a figure is drawn (:mod:`tireshell.plots.base`).

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (12)-(16), Fig. 3.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from ..contact.solution import ContactSolution
from ..contact.surfaces import Cleat, Cleats, Drum, DrumCleat, FlatRoad, Profile, Step, Surface
from .band import plot_band
from .base import MM, new_canvas
from .pressure import plot_pressure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["contact_figure", "describe_surface", "solver_name"]


def describe_surface(surface: Surface) -> str:
    """A short description of a surface for titles and summaries.

    Parameters
    ----------
    surface : Surface
        The surface (lengths [m]).

    Returns
    -------
    str
        Its kind and dimensions, lengths in millimetres.

    Examples
    --------
    >>> describe_surface(Drum(0.85))
    'drum of radius 850 mm'
    >>> describe_surface(Cleat(0.01, 0.02, 0.05, "round"))
    'round cleat 10 mm high, 20 mm wide at x = 50 mm'
    >>> describe_surface(Step(-0.01, 0.2, ramp=0.05))
    'step 10 mm down at x = 200 mm, ramp 50 mm'
    >>> describe_surface(Cleats.across([0.0, 0.3], 0.01, 0.02))
    'row of 2 rect cleats 10 mm high, 20 mm wide at x = 0, 300 mm'
    >>> describe_surface(DrumCleat(0.85, 0.01, 0.02, math.radians(5.0)))
    'drum of radius 850 mm with a rect cleat 10 mm high, 20 mm wide at 5 deg'
    """
    if isinstance(surface, FlatRoad):
        return "flat road"
    if isinstance(surface, Drum):
        return f"drum of radius {surface.radius * MM:.4g} mm"
    if isinstance(surface, Cleat):
        return f"{_section(surface)} at x = {surface.position * MM:.4g} mm"
    if isinstance(surface, Cleats):
        where = ", ".join(f"{c.position * MM:.4g}" for c in surface.cleats)
        kinds = {_section(c) for c in surface.cleats}
        many = kinds.pop().replace(" cleat ", " cleats ", 1) if len(kinds) == 1 else "cleats"
        return f"row of {len(surface.cleats)} {many} at x = {where} mm"
    if isinstance(surface, Step):
        way = "up" if surface.height >= 0.0 else "down"
        ramp = f", ramp {surface.ramp * MM:.4g} mm" if surface.ramp > 0.0 else ""
        at = f"at x = {surface.position * MM:.4g} mm"
        return f"step {abs(surface.height) * MM:.4g} mm {way} {at}{ramp}"
    if isinstance(surface, DrumCleat):
        return (
            f"drum of radius {surface.drum_radius * MM:.4g} mm with a {_section(surface)} "
            f"at {math.degrees(surface.angle):.4g} deg"
        )
    if isinstance(surface, Profile):
        return (
            f"road profile, {surface.x.size} points, "
            f"x = {surface.x[0] * MM:.4g} to {surface.x[-1] * MM:.4g} mm"
        )
    return type(surface).__name__


def _section(cleat: Cleat | DrumCleat) -> str:
    """``"rect cleat 10 mm high, 20 mm wide"``."""
    return f"{cleat.shape} cleat {cleat.height * MM:.4g} mm high, {cleat.width * MM:.4g} mm wide"


def _capital(text: str) -> str:
    return text[:1].upper() + text[1:]


def solver_name(solution: ContactSolution) -> str:
    """How the solution was found, for titles and summaries.

    Parameters
    ----------
    solution : ContactSolution
        The contact solution.

    Returns
    -------
    str
        The solver described in words (its ``method`` itself when unknown).
    """
    return {
        "exact": "exact, semi-analytic",
        "discrete": f"exact, discretised on {solution.nodes} nodes",
        "report": "report criterion, Eq. (16) generalised",
    }.get(solution.method, solution.method)


def contact_figure(
    solution: ContactSolution,
    surface: Surface,
    *,
    exaggeration: float = 1.0,
    title: str | None = None,
) -> Figure:
    """Two panels: (a) pressure and line loads, (b) deformed band against the surface.

    Parameters
    ----------
    solution : ContactSolution
        From :func:`tireshell.contact.solve_contact`.
    surface : Surface
        The surface it was solved on.
    exaggeration : float
        Magnification ``E`` of radial departures from the undeformed circle in panel (b).
    title : str, optional
        Figure title; default names the surface, the solver and the problem.

    Returns
    -------
    matplotlib.figure.Figure
        The figure, on its own Agg canvas (lengths shown in millimetres).

    Raises
    ------
    ImportError
        If matplotlib is not installed.

    Examples
    --------
    >>> from tireshell.contact.solve import solve_contact
    >>> fig = contact_figure(solve_contact(0.3665, 0.0254, 336.0), FlatRoad())
    >>> [ax.get_title(loc="left")[:3] for ax in fig.axes[:2]]
    ['(a)', '(b)']
    """
    fig = new_canvas((7.0, 7.6))
    top, bottom = fig.subplots(2, 1, height_ratios=[1.0, 1.15])
    plot_pressure(top, solution, surface)
    plot_band(bottom, solution, surface, exaggeration)
    if title is None:
        title = (
            f"Contact on a {describe_surface(surface)}\n{_capital(solver_name(solution))}: "
            f"$a$ = {solution.radius * MM:.4g} mm, $H$ = {solution.deflection * MM:.4g} mm, "
            f"$K$ = {solution.K:g}; regime {solution.regime}"
        )
    fig.suptitle(title, fontsize=10)
    return fig
