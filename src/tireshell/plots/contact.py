"""Plots of the exact contact solution: pressure, deformed band, load and patch length.

* :func:`contact_figure`: two panels, (a) the contact pressure with the concentrated line loads
  drawn as arrows of their own magnitude (right-hand axis), not as spikes of the distributed
  curve, and (b) the deformed band against the surface in the road plane, with the undeformed
  circle;
* :func:`load_deflection_figure`: load and vertical stiffness against deflection;
* :func:`patch_length_figure`: patch length against deflection, exact solution against the
  report's criterion (Eq. 16 generalised) and the geometric intersection;
* :func:`save_figure`: PNG, SVG or PDF from the file extension, written atomically.

matplotlib is imported only when a figure is drawn, and pyplot never (the figures live on their
own Agg canvas, as in :mod:`tireshell.figures`).

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (12)-(16), Fig. 3.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import figures as _fig
from ._validation import ParameterError, check_positive
from .contact import ContactSolution, intersection_half_angle
from .surfaces import Cleat, Drum, FlatRoad, Profile, Surface, surface_point

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from .loaddeflection import LoadDeflectionCurve

__all__ = [
    "PLOT_FORMATS",
    "check_plot_path",
    "contact_figure",
    "describe_surface",
    "intersection_length",
    "load_deflection_figure",
    "patch_length_figure",
    "plot_band",
    "plot_pressure",
    "save_figure",
]

FloatArray = NDArray[np.float64]

#: File formats :func:`save_figure` writes, chosen by the file extension.
PLOT_FORMATS = ("png", "svg", "pdf")

_MM = 1000.0  # plotted lengths are in millimetres
_BLUE, _VERMILLION, _GREY = _fig._BLUE, _fig._VERMILLION, _fig._GREY
_GREEN, _YELLOW = _fig._GREEN, _fig._YELLOW
_SKY = "#56B4E9"
_ROAD_FILL = "0.88"
_REGIME_SHADE = {"point": (_YELLOW, "point contact"), "multiple": (_GREEN, "several zones")}


# ----------------------------------------------------------------------------- helpers


def describe_surface(surface: Surface) -> str:
    """A short description of a surface for titles and summaries.

    Examples
    --------
    >>> describe_surface(Drum(0.85))
    'drum of radius 850 mm'
    >>> describe_surface(Cleat(0.01, 0.02, 0.05, "round"))
    'round cleat 10 mm high, 20 mm wide at x = 50 mm'
    """
    if isinstance(surface, FlatRoad):
        return "flat road"
    if isinstance(surface, Drum):
        return f"drum of radius {surface.radius * _MM:.4g} mm"
    if isinstance(surface, Cleat):
        return (
            f"{surface.shape} cleat {surface.height * _MM:.4g} mm high, "
            f"{surface.width * _MM:.4g} mm wide at x = {surface.position * _MM:.4g} mm"
        )
    if isinstance(surface, Profile):
        return (
            f"road profile, {surface.x.size} points, "
            f"x = {surface.x[0] * _MM:.4g} to {surface.x[-1] * _MM:.4g} mm"
        )
    return type(surface).__name__


def intersection_length(surface: Surface, radius: float, deflection: float) -> float:
    """Road length [m] inside the undeformed circle: the geometric intersection (Fig. 3).

    On the flat road the chord ``2 sqrt(H (2a - H))``; on other surfaces the total length, along
    the road, of the parts where the undeformed band would penetrate (``g > 0``).

    Examples
    --------
    >>> a, h = 0.35, 0.02
    >>> bool(np.isclose(intersection_length(FlatRoad(), a, h), 2 * np.sqrt(h * (2 * a - h))))
    True
    """
    from scipy.optimize import brentq

    a = float(check_positive("radius", radius))
    h = float(deflection)
    surface.gap(0.0, a, h)  # validates the setting and the surface
    if surface.symmetric_smooth:
        beta = intersection_half_angle(surface, a, h)
        x, _ = surface_point(surface, np.array([-beta, beta]), a, h)
        return float(x[1] - x[0])

    def gap(t: float) -> float:
        value = float(surface._gap(np.array(t), a, h))
        return value if math.isfinite(value) else -1.0

    theta = np.linspace(-0.5 * np.pi, 0.5 * np.pi, 4097)[1:-1]
    inside = surface._gap(theta, a, h) > 0.0
    edges = np.flatnonzero(np.diff(inside.astype(np.int8)))
    # alternately entering and leaving (the ends of the scan close a run still open there)
    crossings = [float(brentq(gap, theta[i], theta[i + 1], xtol=1e-13)) for i in edges]
    if inside[0]:
        crossings.insert(0, float(theta[0]))
    if inside[-1]:
        crossings.append(float(theta[-1]))
    if not crossings:
        return 0.0
    ends = np.array(crossings)
    x, _ = surface_point(surface, ends, a, h)
    return float(np.sum(x[1::2] - x[0::2]))


def check_plot_path(path: str | os.PathLike[str], name: str = "plot") -> tuple[Path, str]:
    """The target and its format (from the extension), checked before any work is done.

    Examples
    --------
    >>> check_plot_path("band.SVG")[1]
    'svg'
    """
    target = Path(path)
    fmt = target.suffix.lower().lstrip(".")
    if fmt not in PLOT_FORMATS:
        raise ParameterError(
            name, str(path), "a file name ending in " + ", ".join(f".{f}" for f in PLOT_FORMATS)
        )
    folder = target.parent if str(target.parent) else Path(".")
    if not folder.is_dir():
        raise ParameterError(name, str(path), "in an existing folder")
    return target, fmt


def save_figure(fig: Figure, path: str | os.PathLike[str], name: str = "plot") -> Path:
    """Write ``fig`` to ``path`` in the format of its extension (PNG, SVG or PDF), atomically.

    The figure is rendered to a temporary file next to ``path`` and renamed over it, so a
    failure leaves either the previous file or none (as :func:`tireshell.figures`).
    """
    target, fmt = check_plot_path(path, name)
    _fig._save_atomically(fig, target, fmt)
    return target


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


def _capital(text: str) -> str:
    return text[:1].upper() + text[1:]


def _solver_name(solution: ContactSolution) -> str:
    return {
        "exact": "exact, semi-analytic",
        "discrete": f"exact, discretised on {solution.nodes} nodes",
        "report": "report criterion, Eq. (16) generalised",
    }.get(solution.method, solution.method)


# ----------------------------------------------------------------------------- panel (a)


def plot_pressure(ax: Axes, solution: ContactSolution, surface: Surface) -> Axes | None:
    """Draw the contact pressure on ``ax`` against the road position ``x`` [mm].

    The distributed pressure ``q = pbar/alpha^2`` [-] is a filled curve; each concentrated line
    load is an arrow whose height is its magnitude ``P`` [-], labelled with it.  With both, the
    line loads have a right-hand axis of their own (``q`` is per radian, ``P`` is not), which is
    returned; otherwise None.
    """
    a, h = solution.radius, solution.deflection
    _fig._style_axes(ax, "(a) Contact pressure")
    segments = _zone_segments(solution.pressure_theta, solution.pressure)
    loads = solution.line_loads
    q_max = 0.0
    for i, (t, q) in enumerate(segments):
        x, _ = surface_point(surface, t, a, h)
        xs = np.concatenate(([x[0]], x, [x[-1]])) * _MM
        qs = np.concatenate(([0.0], q, [0.0]))
        ax.fill_between(xs, 0.0, qs, color=_SKY, alpha=0.35, linewidth=0, gid="pressure_fill")
        ax.plot(
            xs,
            qs,
            color=_BLUE,
            linewidth=1.8,
            label=r"Distributed pressure $q = \bar p/\alpha^2$" + (" (left axis)" if loads else "")
            if i == 0
            else None,
            gid="pressure",
        )
        q_max = max(q_max, float(np.max(q)))
    xl = (
        surface_point(surface, np.array([p.theta for p in loads]), a, h)[0] * _MM
        if loads
        else np.zeros(0)
    )
    span = [v * _MM for zone in solution.zones_road for v in zone] + xl.tolist()
    if span:
        lo, hi = min(span), max(span)
        margin = max(0.25 * (hi - lo), 0.03 * a * _MM)
        ax.set_xlim(lo - margin, hi + margin)
    else:
        ax.set_xlim(-0.1 * a * _MM, 0.1 * a * _MM)
    ax.set_xlabel("Road position $x$ [mm]")
    ax.axhline(0.0, color="0.3", linewidth=0.8)
    headroom = 1.6
    target = ax
    if segments:
        ax.set_ylim(0.0, headroom * q_max if q_max > 0 else 1.0)
        ax.set_ylabel(r"Pressure $q = \bar p/\alpha^2$ [-]", color=_BLUE if loads else "black")
        if loads:
            ax.tick_params(which="both", right=False)
            target = ax.twinx()
            target.set_ylabel("Line load $P$ [-]", color=_VERMILLION)
            target.tick_params(axis="y", colors=_VERMILLION, direction="in", labelsize=9)
            target.spines["right"].set_color(_VERMILLION)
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
                    "color": _VERMILLION,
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
                color=_VERMILLION,
                gid="line_load_label",
            )
        handles.append(Line2D([], [], color=_VERMILLION, linewidth=2.0, marker="^"))
        labels.append("Line loads $P$" + (" (right axis)" if target is not ax else ""))
    summary = _load_summary(solution)
    if handles:
        ax.legend(
            handles,
            labels,
            loc="upper center",
            fontsize=8,
            frameon=True,
            framealpha=0.95,
            edgecolor="0.8",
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
            color=_GREY,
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


# ----------------------------------------------------------------------------- panel (b)


def _exaggerate(
    x: FloatArray, y: FloatArray, a: float, h: float, factor: float
) -> tuple[FloatArray, FloatArray]:
    """Scale the radial departure of road-plane points from the undeformed circle."""
    if factor == 1.0:
        return x, y
    ya = y - (a - h)  # axle frame
    s = np.hypot(x, ya)
    r = a - factor * (a - s)
    with np.errstate(invalid="ignore", divide="ignore"):
        scale = np.where(s > 0, r / s, 0.0)
    return x * scale, ya * scale + (a - h)


def _surface_polyline(surface: Surface, lo: float, hi: float, a: float, h: float) -> FloatArray:
    """The surface as road-plane points ``(x, y)`` [m] over ``lo <= x <= hi``, corners kept."""
    if type(surface).elevation is Surface.elevation and not isinstance(surface, FlatRoad):
        # no elevation of its own (e.g. the drum): sample it along the rays from the axle
        t_lo, t_hi = math.atan2(lo, a - h), math.atan2(hi, a - h)
        theta = np.linspace(1.2 * t_lo, 1.2 * t_hi, 2001)
        x, y = surface_point(surface, theta, a, h)
        ok = np.isfinite(x) & (x >= lo) & (x <= hi)
        return np.stack([x[ok], y[ok]])
    x = np.linspace(lo, hi, 2001)
    if isinstance(surface, Profile):
        x = np.union1d(x, surface.x[(surface.x > lo) & (surface.x < hi)])
    if isinstance(surface, Cleat) and surface.shape == "rect":
        half = 0.5 * surface.width
        walls = np.array([surface.position - half, surface.position + half])
        walls = walls[(walls > lo) & (walls < hi)]
        x = np.sort(np.concatenate([x, walls, walls]))
        y = surface.elevation(x)
        # the repeated wall points take the road and the top height in turn (vertical walls)
        for w in walls:
            (i, j) = np.flatnonzero(x == w)[:2]
            inside_first = w < surface.position
            y[i], y[j] = (0.0, surface.height) if inside_first else (surface.height, 0.0)
        return np.stack([x, y])
    return np.stack([x, surface.elevation(x)])


def plot_band(
    ax: Axes, solution: ContactSolution, surface: Surface, exaggeration: float = 1.0
) -> None:
    """Draw the deformed band against the surface in the road plane, ``x`` and ``y`` in mm.

    The band is drawn at radius ``a (1 - E zeta)``, and the surface, whose gap is
    ``g = 1 - s/a``, at ``a (1 - E g)`` along each ray, with ``E`` = ``exaggeration``: radial
    departures from the undeformed circle (drawn too) are magnified alike, so the band still lies
    on the surface where it touches it and never crosses it.  ``E = 1`` is the true geometry
    (the vertical axis is stretched by the aspect of the panel).  Contact zones are marked on the
    surface, line loads by triangles.
    """
    factor = float(check_positive("exaggeration", exaggeration))
    a, h = solution.radius, solution.deflection
    title = "(b) Deformed band against the surface"
    if factor != 1.0:
        title += f" (radial departures × {factor:g})"
    _fig._style_axes(ax, title)
    lo, hi = _band_window(solution, surface)

    # undeformed circle and band, restricted to the lower half and the window
    t = np.linspace(-0.5 * np.pi, 0.5 * np.pi, 4001)
    cx, cy = a * np.sin(t), (a - h) - a * np.cos(t)
    keep = (cx >= lo) & (cx <= hi)
    order = np.argsort(solution.theta)
    bt, bz = solution.theta[order], solution.zeta[order]
    lower = np.abs(bt) < 0.5 * np.pi
    bt, bz = bt[lower], bz[lower]
    r = a * (1.0 - factor * bz)
    r = np.where(r > 0.0, r, np.nan)  # |zeta| > 1: far outside the linear theory
    bx, by = r * np.sin(bt), (a - h) - r * np.cos(bt)
    band_keep = (bx >= lo) & (bx <= hi)

    sx, sy = _surface_polyline(surface, lo, hi, a, h)
    sx, sy = _exaggerate(sx, sy, a, h, factor)
    frame = np.concatenate([sy, cy[keep]])
    f_lo, f_hi = float(np.min(frame)), float(np.max(frame))
    # the band widens the frame, but a wild band (a criterion far off) may not hide the rest
    reach = f_hi - f_lo if f_hi > f_lo else a
    band_y = np.clip(by[band_keep], f_lo - reach, f_hi + reach)
    y_values = np.concatenate([frame, band_y[np.isfinite(band_y)]])
    y_lo, y_hi = float(np.min(y_values)), float(np.max(y_values))
    pad = 0.08 * (y_hi - y_lo if y_hi > y_lo else a)
    bottom = y_lo - pad

    ax.fill(
        np.concatenate([sx, [sx[-1], sx[0]]]) * _MM,
        np.concatenate([sy, [bottom, bottom]]) * _MM,
        color=_ROAD_FILL,
        linewidth=0,
        gid="surface_fill",
    )
    ax.plot(sx * _MM, sy * _MM, color="0.15", linewidth=1.4, label="Surface", gid="surface")
    ax.plot(
        cx[keep] * _MM,
        cy[keep] * _MM,
        color=_GREY,
        linestyle="--",
        linewidth=1.2,
        label="Undeformed band",
        gid="undeformed",
    )
    label = "Deformed band" + (rf", $\zeta \times$ {factor:g}" if factor != 1.0 else "")
    if solution.method == "report":
        label += " (ring under the criterion's pressure)"
    ax.plot(
        bx[band_keep] * _MM,
        by[band_keep] * _MM,
        color=_BLUE,
        linewidth=2.0,
        label=label,
        gid="band",
    )
    # contact zones: the part of the band held on the surface
    for i, (start, end) in enumerate(solution.zones):
        if end > start:
            tz = np.linspace(start, end, 200)
            zx, zy = surface_point(surface, tz, a, h)
            zx, zy = _exaggerate(zx, zy, a, h, factor)
            ax.plot(
                zx * _MM,
                zy * _MM,
                color=_VERMILLION,
                linewidth=4.0,
                solid_capstyle="butt",
                alpha=0.85,
                label="Contact zone" if i == 0 else None,
                gid="contact_zone",
            )
    if solution.line_loads:
        lt = np.array([p.theta for p in solution.line_loads])
        lx, ly = surface_point(surface, lt, a, h)
        lx, ly = _exaggerate(lx, ly, a, h, factor)
        ax.plot(
            lx * _MM,
            ly * _MM,
            linestyle="none",
            marker="^",
            markersize=8,
            markerfacecolor=_VERMILLION,
            markeredgecolor="black",
            markeredgewidth=0.7,
            label="Line loads",
            zorder=5,
            gid="line_load_points",
        )
    ax.set_xlim(lo * _MM, hi * _MM)
    ax.set_ylim(bottom * _MM, (y_hi + 4.0 * pad) * _MM)  # headroom for the legend
    wild = float(np.max(np.abs(bz))) if bz.size else 0.0
    if wild > 0.5:
        ax.text(
            0.99,
            0.03,
            rf"band off scale: $|\zeta|$ up to {wild:.3g}, far outside the linear theory",
            transform=ax.transAxes,
            ha="right",
            va="bottom",
            fontsize=8,
            color=_VERMILLION,
            bbox={"facecolor": "white", "edgecolor": "none", "alpha": 0.85, "pad": 1.5},
            gid="off_scale",
        )
    ax.set_xlabel("Road position $x$ [mm]")
    ax.set_ylabel("Height above level road $y$ [mm]")
    ax.legend(
        loc="upper center", fontsize=8, frameon=True, framealpha=0.95, edgecolor="0.8", ncols=3
    )


def _band_window(solution: ContactSolution, surface: Surface) -> tuple[float, float]:
    """Road range [m] of panel (b): the geometric intersection and the zones, with a margin."""
    a, h = solution.radius, solution.deflection
    t = np.linspace(-0.5 * np.pi, 0.5 * np.pi, 4097)[1:-1]
    g = surface._gap(t, a, h)
    xs = list(a * np.sin(t[g > 0.0]))
    xs += [v for zone in solution.zones_road for v in zone]
    if not xs:
        return -0.3 * a, 0.3 * a
    lo, hi = min(xs), max(xs)
    centre, half = 0.5 * (lo + hi), max(0.5 * (hi - lo), 0.1 * a)
    return centre - 1.4 * half, centre + 1.4 * half


# ----------------------------------------------------------------------------- figures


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

    Examples
    --------
    >>> from tireshell.contact import solve_contact
    >>> fig = contact_figure(solve_contact(FlatRoad(), 0.3665, 0.0254, 336.0), FlatRoad())
    >>> [ax.get_title(loc="left")[:3] for ax in fig.axes[:2]]
    ['(a)', '(b)']
    """
    fig = _fig._new_canvas((7.0, 7.6))
    top, bottom = fig.subplots(2, 1, height_ratios=[1.0, 1.15])
    plot_pressure(top, solution, surface)
    plot_band(bottom, solution, surface, exaggeration)
    if title is None:
        title = (
            f"Contact on a {describe_surface(surface)}\n{_capital(_solver_name(solution))}: "
            f"$a$ = {solution.radius * _MM:.4g} mm, $H$ = {solution.deflection * _MM:.4g} mm, "
            f"$K$ = {solution.K:g}; regime {solution.regime}"
        )
    fig.suptitle(title, fontsize=10)
    return fig


def load_deflection_figure(
    curve: LoadDeflectionCurve,
    *,
    load_scale: float | None = None,
    surface: Surface | None = None,
) -> Figure:
    """Load and vertical stiffness against deflection (two panels sharing the deflection axis).

    With ``load_scale = b E h^3/(12 a^2)`` [N] the load is in newtons and the stiffness in N/mm
    (the dimensionless ``F`` on a right-hand axis); otherwise both are dimensionless.  Deflection
    ranges where the contact is a point, or several zones, are shaded.

    Examples
    --------
    >>> from tireshell.loaddeflection import load_deflection
    >>> fig = load_deflection_figure(load_deflection([0.0, 0.01, 0.02], 0.35, 336.0))
    >>> fig.axes[0].get_ylabel()
    'Load parameter $F$ [-]'
    """
    fig = _fig._new_canvas((6.4, 6.4))
    top, bottom = fig.subplots(2, 1, sharex=True, height_ratios=[1.4, 1.0])
    h = curve.deflection * _MM
    where = describe_surface(surface or FlatRoad())
    _fig._style_axes(
        top,
        f"Load against deflection, {where} ($a$ = {curve.radius * _MM:.4g} mm, $K$ = {curve.K:g})",
    )
    _fig._style_axes(bottom, "Vertical stiffness")
    if load_scale is not None:
        scale = float(check_positive("load_scale", load_scale))
        load = curve.load(scale)
        stiffness = curve.stiffness(scale) / _MM  # N/mm
        top.set_ylabel("Vertical load $W$ [N]")
        bottom.set_ylabel("Stiffness $dW/dH$ [N/mm]")
        top.tick_params(which="both", right=False)
        sec = top.secondary_yaxis("right", functions=(lambda w: w / scale, lambda f: f * scale))
        sec.set_ylabel("Load parameter $F$ [-]")
        sec.tick_params(direction="in", labelsize=9)
    else:
        load = curve.load_parameter
        stiffness = curve.stiffness_parameter / _MM
        top.set_ylabel("Load parameter $F$ [-]")
        bottom.set_ylabel("$dF/dH$ [1/mm]")
    marker = "o" if h.size <= 60 else None
    top.plot(
        h,
        load,
        color=_BLUE,
        linewidth=2.0,
        marker=marker,
        markersize=3.5,
        gid="load",
        label="Contact solution",
    )
    bottom.plot(
        h, stiffness, color=_BLUE, linewidth=1.8, marker=marker, markersize=3.0, gid="stiffness"
    )
    shaded = _shade_regimes(top, curve)
    _shade_regimes(bottom, curve, label=False)
    top.set_ylim(0.0, None)
    bottom.set_xlabel("Deflection $H$ [mm]")
    bottom.set_xlim(h[0], h[-1]) if h.size > 1 else None
    if shaded:
        _fig._legend(top, loc="upper left")
    return fig


def _shade_regimes(ax: Axes, curve: LoadDeflectionCurve, label: bool = True) -> bool:
    """Shade runs of point or multiple-zone contact; True if anything was shaded."""
    h = curve.deflection * _MM
    if h.size < 2:
        return False
    mids = np.concatenate(([h[0]], 0.5 * (h[1:] + h[:-1]), [h[-1]]))
    seen: set[str] = set()
    i = 0
    while i < h.size:
        regime = curve.regime[i]
        j = i
        while j + 1 < h.size and curve.regime[j + 1] == regime:
            j += 1
        if regime in _REGIME_SHADE:
            colour, text = _REGIME_SHADE[regime]
            ax.axvspan(
                mids[i],
                mids[j + 1],
                color=colour,
                alpha=0.15,
                linewidth=0,
                label=text if label and regime not in seen else None,
                gid=f"regime_{regime}",
            )
            seen.add(regime)
        i = j + 1
    return bool(seen)


def patch_length_figure(
    deflections: ArrayLike,
    radius: float,
    K: float,
    surface: Surface | None = None,
    *,
    nodes: int | None = None,
    exact: LoadDeflectionCurve | None = None,
) -> Figure:
    """Patch length against deflection: exact contact, report criterion, geometric intersection.

    The exact curve is the semi-analytic solution on the flat road and the drum, the discretised
    one elsewhere (``nodes``); pass ``exact`` to reuse a curve already computed at the same
    deflections.  The report criterion is Eq. (16) on the flat road, its generalisation
    (conformity where the holding pressure is positive) elsewhere.

    Examples
    --------
    >>> fig = patch_length_figure([0.005, 0.01, 0.02], 0.35, 336.0)
    >>> sorted(line.get_gid() for line in fig.axes[0].get_lines())
    ['exact', 'geometric', 'report']
    """
    from .loaddeflection import load_deflection

    road = surface or FlatRoad()
    h = np.atleast_1d(np.asarray(deflections, dtype=float))
    if exact is None:
        exact = load_deflection(h, radius, K, road, method="exact", nodes=nodes)
    elif exact.deflection.shape != h.shape or not np.allclose(exact.deflection, h):
        raise ParameterError("exact", "another set of deflections", "computed at deflections")
    report = load_deflection(h, radius, K, road, method="report", nodes=nodes)
    chord = np.array([intersection_length(road, radius, float(x)) for x in h])

    fig, ax = _fig._new_figure(
        f"Patch length, {describe_surface(road)} ($a$ = {float(radius) * _MM:.4g} mm, "
        f"$K$ = {float(K):g})"
    )
    x = h * _MM
    ax.plot(
        x,
        chord * _MM,
        color=_GREY,
        linestyle="--",
        linewidth=1.6,
        label="Geometric intersection of the undeformed band",
        gid="geometric",
    )
    ax.plot(
        x,
        report.patch_length * _MM,
        color=_VERMILLION,
        linewidth=1.8,
        linestyle="-.",
        label="Report criterion, Eq. (16)" + ("" if road == FlatRoad() else " generalised"),
        gid="report",
    )
    ax.plot(
        x,
        exact.patch_length * _MM,
        color=_BLUE,
        linewidth=2.2,
        label="Exact contact (with edge line loads)",
        gid="exact",
    )
    _shade_regimes(ax, exact)
    ax.set_xlim(x[0], x[-1]) if x.size > 1 else None
    ax.set_ylim(0.0, None)
    ax.set_xlabel("Deflection $H$ [mm]")
    ax.set_ylabel("Contact patch length [mm]")
    _fig._legend(ax, loc="upper left")
    return fig
