"""Panel (a) of the contact figure: the distributed pressure and the line loads.

The distributed pressure ``q = pbar/alpha^2`` [-] is a filled curve against the road position;
each concentrated line load is an arrow whose height is its magnitude ``P`` [-], on a right-hand
axis of its own (``q`` is per radian, ``P`` is not), not a spike of the distributed curve.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..contact.solution import ContactSolution
from ..contact.surfaces import Surface
from .base import BLUE, GREY, MM, SKY, VERMILLION, legend, style_axes

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = ["plot_pressure"]

FloatArray = NDArray[np.float64]


def _zone_segments(theta: FloatArray, values: FloatArray) -> list[tuple[FloatArray, FloatArray]]:
    """Split the sampled distributed pressure into its contact zones (gaps in ``theta``)."""
    if theta.size == 0:
        return []
    order = np.argsort(theta)
    t, v = theta[order], values[order]
    if t.size < 3:
        return [(t, v)]
    step = np.diff(t)
    typical = float(np.median(step[step > 0])) if np.any(step > 0) else 0.0
    cuts = np.flatnonzero(step > 1.5 * typical) + 1
    return list(zip(np.split(t, cuts), np.split(v, cuts), strict=True))


def _magnitude_text(value: float) -> str:
    return f"{value:.4g}"


def plot_pressure(ax: Axes, solution: ContactSolution, surface: Surface) -> Axes | None:
    """Draw the contact pressure on ``ax`` against the road position ``x`` [mm].

    The distributed pressure ``q = pbar/alpha^2`` [-] is a filled curve; each concentrated line
    load is an arrow whose height is its magnitude ``P`` [-], labelled with it.  With both, the
    line loads have a right-hand axis of their own (``q`` is per radian, ``P`` is not), which is
    returned; otherwise None.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The Axes to draw on, styled and labelled in place.
    solution : ContactSolution
        The contact solution (pressure ``q`` [-] and line loads ``P`` [-]).
    surface : Surface
        The surface it was solved on, which places each angle on the road (positions [m]).

    Returns
    -------
    matplotlib.axes.Axes or None
        The right-hand axis of the line loads when there are both a distributed pressure and
        line loads, else None.
    """
    a = solution.radius
    problem = solution.problem
    if surface != problem.surface:  # drawn against another surface than the one solved on
        problem = replace(problem, surface=surface)
    style_axes(ax, "(a) Contact pressure")
    segments = _zone_segments(solution.pressure_theta, solution.pressure)
    loads = solution.line_loads
    q_max = 0.0
    for i, (t, q) in enumerate(segments):
        x = problem.road_position(t)
        xs = np.concatenate(([x[0]], x, [x[-1]])) * MM
        qs = np.concatenate(([0.0], q, [0.0]))
        ax.fill_between(xs, 0.0, qs, color=SKY, alpha=0.35, linewidth=0, gid="pressure_fill")
        ax.plot(
            xs,
            qs,
            color=BLUE,
            linewidth=1.8,
            label=r"Distributed pressure $q = \bar p/\alpha^2$" + (" (left axis)" if loads else "")
            if i == 0
            else None,
            gid="pressure",
        )
        q_max = max(q_max, float(np.max(q)))
    xl = problem.road_position(np.array([p.theta for p in loads])) * MM if loads else np.zeros(0)
    span = [v * MM for zone in solution.zones_road for v in zone] + xl.tolist()
    if span:
        lo, hi = min(span), max(span)
        margin = max(0.25 * (hi - lo), 0.03 * a * MM)
        ax.set_xlim(lo - margin, hi + margin)
    else:
        ax.set_xlim(-0.1 * a * MM, 0.1 * a * MM)
    ax.set_xlabel("Road position $x$ [mm]")
    ax.axhline(0.0, color="0.3", linewidth=0.8)
    headroom = 1.6
    target = ax
    if segments:
        ax.set_ylim(0.0, headroom * q_max if q_max > 0 else 1.0)
        ax.set_ylabel(r"Pressure $q = \bar p/\alpha^2$ [-]", color=BLUE if loads else "black")
        if loads:
            ax.tick_params(which="both", right=False)
            target = ax.twinx()
            target.set_ylabel("Line load $P$ [-]", color=VERMILLION)
            target.tick_params(axis="y", colors=VERMILLION, direction="in", labelsize=9)
            target.spines["right"].set_color(VERMILLION)
    elif loads:
        ax.set_ylabel("Line load $P$ [-]")
    else:
        ax.set_ylim(0.0, 1.0)
        ax.set_ylabel(r"Pressure $q = \bar p/\alpha^2$ [-]")
    handles, labels = ax.get_legend_handles_labels()
    if loads:
        from matplotlib.lines import Line2D

        p_max = max(p.magnitude for p in loads)
        target.set_ylim(0.0, headroom * p_max if p_max > 0 else 1.0)
        for x, load in zip(xl, loads, strict=True):
            target.annotate(
                "",
                xy=(x, load.magnitude),
                xytext=(x, 0.0),
                arrowprops={
                    "arrowstyle": "-|>",
                    "color": VERMILLION,
                    "linewidth": 2.0,
                    "mutation_scale": 14,
                    "shrinkA": 0,
                    "shrinkB": 0,
                },
                gid="line_load",
            )
            target.annotate(
                f"$P$ = {_magnitude_text(load.magnitude)}",
                xy=(x, load.magnitude),
                xytext=(0, 4),
                textcoords="offset points",
                ha="center",
                va="bottom",
                fontsize=8,
                color=VERMILLION,
                gid="line_load_label",
            )
        handles.append(Line2D([], [], color=VERMILLION, linewidth=2.0, marker="^"))
        labels.append("Line loads $P$" + (" (right axis)" if target is not ax else ""))
    summary = _load_summary(solution)
    if handles:
        legend(
            ax,
            loc="upper center",
            handles=handles,
            labels=labels,
            fontsize=8,
            title=summary,
            title_fontsize=8,
            ncols=2 if len(handles) > 1 else 1,
        )
    else:
        ax.text(
            0.5,
            0.5,
            "No contact" if solution.regime == "none" else summary,
            transform=ax.transAxes,
            ha="center",
            va="center",
            fontsize=10,
            color=GREY,
        )
    return target if target is not ax else None


def _load_summary(solution: ContactSolution) -> str:
    text = f"Vertical load $F$ = {solution.load_parameter:.4g}"
    if solution.line_loads and solution.pressure.size:
        text += f" ({solution.load_parameter - _vertical(solution):.4g} distributed)"
    elif solution.method == "report":
        text += " (report criterion: no line loads)"
    if abs(solution.horizontal_load_parameter) > 1e-9 * max(solution.load_parameter, 1.0):
        text += f", horizontal {solution.horizontal_load_parameter:.4g}"
    return text


def _vertical(solution: ContactSolution) -> float:
    return float(sum(p.magnitude * math.cos(p.theta) for p in solution.line_loads))
