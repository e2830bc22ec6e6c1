"""Steady rolling: the rolling pressure against the static one, and f_r and the centroid shift
against the speed."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from ..contact.solution import ContactSolution
from .base import BLUE, GREY, MM, VERMILLION, legend, new_figure
from .pressure import _zone_segments

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = ["rolling_pressure_figure", "rolling_speed_figure"]


def _draw(ax: Axes, solution: ContactSolution, label: str, color: str, style: str) -> None:
    """The distributed pressure of each zone and the line loads (stems) against ``x`` [mm]."""
    problem = solution.problem
    for i, (t, q) in enumerate(_zone_segments(solution.pressure_theta, solution.pressure)):
        x = problem.road_position(t) * MM
        ax.plot(x, q, color=color, linestyle=style, linewidth=1.8, label=label if i == 0 else None)
    for j, load in enumerate(solution.line_loads):
        at = float(problem.road_position(np.array([load.theta]))[0]) * MM
        ax.plot(
            [at, at], [0.0, load.magnitude], color=color, linestyle=style, linewidth=1.2,
            marker="^", markevery=[1], label=f"{label}: line loads P" if j == 0 else None,
        )  # fmt: skip


def rolling_pressure_figure(
    rolling: ContactSolution, at_rest: ContactSolution, speed: float
) -> Figure:
    """The pressure of the rolling band against that of the band at rest, on the road.

    Parameters
    ----------
    rolling : ContactSolution
        The steady rolling solution (:func:`tireshell.dynamics.steady.solve_rolling`).
    at_rest : ContactSolution
        The same band and deflection at rest.
    speed : float
        The rolling speed [m/s], for the legend.

    Returns
    -------
    matplotlib.figure.Figure
        Distributed pressure ``q`` [-] (curves) and line loads ``P`` [-] (stems) against the
        road position [mm].

    Examples
    --------
    >>> from tireshell.dynamics.steady import solve_rolling
    >>> rest = solve_rolling(0.3665, 0.0254, 336.0).solution
    >>> rolling = solve_rolling(0.3665, 0.0254, 336.0, M=5.0, D=20.0).solution
    >>> rolling_pressure_figure(rolling, rest, 20.0).axes[0].get_xlabel()
    'Road position $x$ [mm] (forward +)'
    """
    fig, ax = new_figure("Contact pressure, rolling against at rest")
    _draw(ax, at_rest, "at rest", GREY, "--")
    _draw(ax, rolling, f"rolling at {speed:.4g} m/s", BLUE, "-")
    centroid = rolling.load_centroid * MM
    ax.axvline(centroid, color=VERMILLION, linewidth=1.0, label="rolling: load centroid")
    ax.axhline(0.0, color="0.3", linewidth=0.8)
    ax.set_xlabel("Road position $x$ [mm] (forward +)")
    ax.set_ylabel(r"Pressure $q = \bar p/\alpha^2$, line load $P$ [-]")
    legend(ax)
    return fig


def rolling_speed_figure(
    speeds: ArrayLike, resistance: ArrayLike, shift: ArrayLike, critical: float
) -> Figure:
    """Rolling resistance coefficient and forward shift of the load centroid against speed.

    Parameters
    ----------
    speeds : array_like
        Rolling speeds [m/s].
    resistance : array_like
        ``f_r = -F_x/F_z`` at each speed [-].
    shift : array_like
        Forward shift of the vertical load's centroid [m].
    critical : float
        The standing-wave speed [m/s], marked.

    Returns
    -------
    matplotlib.figure.Figure
        ``f_r`` (left axis) and the shift [mm] (right axis) against the speed [m/s].

    Examples
    --------
    >>> fig = rolling_speed_figure([0.0, 10.0], [0.0, 0.01], [0.0, 0.002], 30.0)
    >>> fig.axes[0].get_xlabel()
    'speed $V$ [m/s]'
    """
    fig, ax = new_figure("Rolling resistance and load centroid against speed")
    v = np.asarray(speeds, dtype=float)
    ax.plot(v, np.asarray(resistance, dtype=float), color=BLUE, marker="o", label="$f_r$")
    ax.set_xlabel("speed $V$ [m/s]")
    ax.set_ylabel("rolling resistance coefficient $f_r = -F_x/F_z$ [-]", color=BLUE)
    right = ax.twinx()
    right.plot(
        v, np.asarray(shift, dtype=float) * MM, color=VERMILLION, marker="s", markersize=4,
        linestyle=":", label="centroid shift (right axis)",
    )  # fmt: skip
    right.set_ylabel("forward shift of the load centroid [mm]", color=VERMILLION)
    ax.axvline(critical, color=GREY, linestyle="--", label=f"standing-wave speed {critical:.4g}")
    handles, labels = ax.get_legend_handles_labels()
    more, more_labels = right.get_legend_handles_labels()
    legend(ax, handles=handles + more, labels=labels + more_labels)
    return fig
