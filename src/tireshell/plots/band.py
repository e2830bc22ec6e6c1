"""Panel (b) of the contact figure: the deformed band against the surface in the road plane."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..common.checks import check_positive
from ..contact.solution import ContactSolution
from ..contact.surfaces import Cleat, FlatRoad, Profile, Surface, surface_point
from .base import BLUE, GREY, MM, VERMILLION, legend, style_axes

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = ["plot_band"]

FloatArray = NDArray[np.float64]

_ROAD_FILL = "0.88"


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
        x, y = surface_point(surface, a, h, theta)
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

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The Axes to draw on, styled and labelled in place.
    solution : ContactSolution
        The contact solution (radius and deflection [m], ``zeta`` [-]).
    surface : Surface
        The surface it was solved on.
    exaggeration : float
        Magnification ``E`` of radial departures from the undeformed circle [-], > 0.

    Raises
    ------
    ParameterError
        If ``exaggeration`` is not positive.
    """
    factor = float(check_positive("exaggeration", exaggeration))
    a, h = solution.radius, solution.deflection
    title = "(b) Deformed band against the surface"
    if factor != 1.0:
        title += f" (radial departures × {factor:g})"
    style_axes(ax, title)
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
        np.concatenate([sx, [sx[-1], sx[0]]]) * MM,
        np.concatenate([sy, [bottom, bottom]]) * MM,
        color=_ROAD_FILL,
        linewidth=0,
        gid="surface_fill",
    )
    ax.plot(sx * MM, sy * MM, color="0.15", linewidth=1.4, label="Surface", gid="surface")
    ax.plot(
        cx[keep] * MM,
        cy[keep] * MM,
        color=GREY,
        linestyle="--",
        linewidth=1.2,
        label="Undeformed band",
        gid="undeformed",
    )
    label = "Deformed band" + (rf", $\zeta \times$ {factor:g}" if factor != 1.0 else "")
    if solution.method == "report":
        label += " (ring under the criterion's pressure)"
    ax.plot(
        bx[band_keep] * MM,
        by[band_keep] * MM,
        color=BLUE,
        linewidth=2.0,
        label=label,
        gid="band",
    )
    # contact zones: the part of the band held on the surface
    for i, (start, end) in enumerate(solution.zones):
        if end > start:
            tz = np.linspace(start, end, 200)
            zx, zy = surface_point(surface, a, h, tz)
            zx, zy = _exaggerate(zx, zy, a, h, factor)
            ax.plot(
                zx * MM,
                zy * MM,
                color=VERMILLION,
                linewidth=4.0,
                solid_capstyle="butt",
                alpha=0.85,
                label="Contact zone" if i == 0 else None,
                gid="contact_zone",
            )
    if solution.line_loads:
        lt = np.array([p.theta for p in solution.line_loads])
        lx, ly = surface_point(surface, a, h, lt)
        lx, ly = _exaggerate(lx, ly, a, h, factor)
        ax.plot(
            lx * MM,
            ly * MM,
            linestyle="none",
            marker="^",
            markersize=8,
            markerfacecolor=VERMILLION,
            markeredgecolor="black",
            markeredgewidth=0.7,
            label="Line loads",
            zorder=5,
            gid="line_load_points",
        )
    ax.set_xlim(lo * MM, hi * MM)
    ax.set_ylim(bottom * MM, (y_hi + 4.0 * pad) * MM)  # headroom for the legend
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
            color=VERMILLION,
            bbox={"facecolor": "white", "edgecolor": "none", "alpha": 0.85, "pad": 1.5},
            gid="off_scale",
        )
    ax.set_xlabel("Road position $x$ [mm]")
    ax.set_ylabel("Height above level road $y$ [mm]")
    legend(ax, loc="upper center", fontsize=8, ncols=3)


def _band_window(solution: ContactSolution, surface: Surface) -> tuple[float, float]:
    """Road range [m] of panel (b): the geometric intersection and the zones, with a margin."""
    a, h = solution.radius, solution.deflection
    t = np.linspace(-0.5 * np.pi, 0.5 * np.pi, 4097)[1:-1]
    g = surface.gap_values(a, h, t)
    xs = list(a * np.sin(t[g > 0.0]))
    xs += [v for zone in solution.zones_road for v in zone]
    if not xs:
        return -0.3 * a, 0.3 * a
    lo, hi = min(xs), max(xs)
    centre, half = 0.5 * (lo + hi), max(0.5 * (hi - lo), 0.1 * a)
    return centre - 1.4 * half, centre + 1.4 * half
