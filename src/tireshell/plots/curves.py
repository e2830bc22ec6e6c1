"""Curves against deflection: load and vertical stiffness, patch length (exact, criterion,
geometric)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..common.checks import check_positive
from ..common.errors import ParameterError
from ..contact.intersection import intersection_length
from ..contact.loaddeflection import LoadDeflectionCurve, load_deflection
from ..contact.surfaces import FlatRoad, Surface
from .base import (
    BLUE,
    GREEN,
    GREY,
    MM,
    VERMILLION,
    YELLOW,
    legend,
    new_canvas,
    new_figure,
    style_axes,
)
from .contact import describe_surface

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = ["load_deflection_figure", "patch_length_figure"]

_REGIME_SHADE = {"point": (YELLOW, "point contact"), "multiple": (GREEN, "several zones")}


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

    Parameters
    ----------
    curve : LoadDeflectionCurve
        From :func:`tireshell.contact.loaddeflection.load_deflection` (deflections [m]).
    load_scale : float, optional
        ``b E h^3/(12 a^2)`` [N], > 0; default None plots the dimensionless load.
    surface : Surface, optional
        The surface the curve was computed on, named in the title; default the flat road.

    Returns
    -------
    matplotlib.figure.Figure
        The two-panel figure (deflection in millimetres).

    Raises
    ------
    ParameterError
        If ``load_scale`` is not positive.
    ImportError
        If matplotlib is not installed.

    Examples
    --------
    >>> from tireshell.contact.loaddeflection import load_deflection
    >>> fig = load_deflection_figure(load_deflection(0.35, [0.0, 0.01, 0.02], 336.0))
    >>> fig.axes[0].get_ylabel()
    'Load parameter $F$ [-]'
    """
    fig = new_canvas((6.4, 6.4))
    top, bottom = fig.subplots(2, 1, sharex=True, height_ratios=[1.4, 1.0])
    h = curve.deflection * MM
    where = describe_surface(surface or FlatRoad())
    style_axes(
        top,
        f"Load against deflection, {where} ($a$ = {curve.radius * MM:.4g} mm, $K$ = {curve.K:g})",
    )
    style_axes(bottom, "Vertical stiffness")
    if load_scale is not None:
        scale = float(check_positive("load_scale", load_scale))
        load = curve.load(scale)
        stiffness = curve.stiffness(scale) / MM  # N/mm
        top.set_ylabel("Vertical load $W$ [N]")
        bottom.set_ylabel("Stiffness $dW/dH$ [N/mm]")
        top.tick_params(which="both", right=False)
        sec = top.secondary_yaxis("right", functions=(lambda w: w / scale, lambda f: f * scale))
        sec.set_ylabel("Load parameter $F$ [-]")
        sec.tick_params(direction="in", labelsize=9)
    else:
        load = curve.load_parameter
        stiffness = curve.stiffness_parameter / MM
        top.set_ylabel("Load parameter $F$ [-]")
        bottom.set_ylabel("$dF/dH$ [1/mm]")
    marker = "o" if h.size <= 60 else None
    top.plot(
        h,
        load,
        color=BLUE,
        linewidth=2.0,
        marker=marker,
        markersize=3.5,
        gid="load",
        label="Contact solution",
    )
    bottom.plot(
        h, stiffness, color=BLUE, linewidth=1.8, marker=marker, markersize=3.0, gid="stiffness"
    )
    shaded = _shade_regimes(top, curve)
    _shade_regimes(bottom, curve, label=False)
    top.set_ylim(0.0, None)
    bottom.set_xlabel("Deflection $H$ [mm]")
    bottom.set_xlim(h[0], h[-1]) if h.size > 1 else None
    if shaded:
        legend(top, loc="upper left")
    return fig


def _shade_regimes(ax: Axes, curve: LoadDeflectionCurve, label: bool = True) -> bool:
    """Shade runs of point or multiple-zone contact; True if anything was shaded."""
    h = curve.deflection * MM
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


def _check_deflections(name: str, curve: LoadDeflectionCurve, h: NDArray[np.float64]) -> None:
    """Check that ``curve`` (the argument ``name``) was computed at the deflections ``h``."""
    if curve.deflection.shape != h.shape or not np.allclose(curve.deflection, h):
        raise ParameterError(name, "another set of deflections", "computed at deflections")


def patch_length_figure(
    radius: float,
    deflections: ArrayLike,
    K: float,
    surface: Surface | None = None,
    *,
    nodes: int | None = None,
    exact: LoadDeflectionCurve | None = None,
    report: LoadDeflectionCurve | None = None,
    chord: ArrayLike | None = None,
) -> Figure:
    """Patch length against deflection: exact contact, report criterion, geometric intersection.

    The exact curve is the semi-analytic solution on the flat road and the drum, the discretised
    one elsewhere (``nodes``).  The report criterion is Eq. (16) on the flat road, its
    generalisation (conformity where the holding pressure is positive) elsewhere.  Pass
    ``exact``, ``report`` or ``chord`` to reuse curves already computed at the same deflections.

    Parameters
    ----------
    radius : float
        Band radius ``a`` [m].
    deflections : array_like
        Deflections ``H`` [m], increasing, ``0 <= H < a``.
    K : float
        Foundation ratio (Eq. 17) [-].
    surface : Surface, optional
        Default the flat road.
    nodes : int, optional
        Grid of the discretised solutions, as in
        :func:`tireshell.contact.solve.solve_contact`.
    exact : LoadDeflectionCurve, optional
        Exact curve already computed at ``deflections`` (default: computed here).
    report : LoadDeflectionCurve, optional
        Report-criterion curve (``method="report"``) already computed at ``deflections`` on
        ``surface`` (default: computed here).
    chord : array_like, optional
        Geometric intersection lengths [m] already computed at ``deflections`` on ``surface``
        (:func:`~tireshell.contact.intersection.intersection_length`; default: computed here).

    Returns
    -------
    matplotlib.figure.Figure
        The figure (deflection and patch length in millimetres).

    Raises
    ------
    ParameterError
        If ``exact`` or ``report`` was computed at other deflections, ``chord`` has not one
        length per deflection, or an input is out of range.
    ImportError
        If matplotlib is not installed.

    Examples
    --------
    >>> fig = patch_length_figure(0.35, [0.005, 0.01, 0.02], 336.0)
    >>> sorted(line.get_gid() for line in fig.axes[0].get_lines())
    ['exact', 'geometric', 'report']
    """
    road = surface or FlatRoad()
    h = np.atleast_1d(np.asarray(deflections, dtype=float))
    if exact is None:
        exact = load_deflection(radius, h, K, road, method="exact", nodes=nodes)
    else:
        _check_deflections("exact", exact, h)
    if report is None:
        report = load_deflection(radius, h, K, road, method="report", nodes=nodes)
    else:
        _check_deflections("report", report, h)
    if chord is None:
        chord = np.array([intersection_length(road, radius, float(x)) for x in h])
    else:
        chord = np.asarray(chord, dtype=float)
        if chord.shape != h.shape:
            raise ParameterError("chord", chord, f"of shape {h.shape} (one length a deflection)")

    fig, ax = new_figure(
        f"Patch length, {describe_surface(road)} ($a$ = {float(radius) * MM:.4g} mm, "
        f"$K$ = {float(K):g})"
    )
    x = h * MM
    ax.plot(
        x,
        chord * MM,
        color=GREY,
        linestyle="--",
        linewidth=1.6,
        label="Geometric intersection of the undeformed band",
        gid="geometric",
    )
    ax.plot(
        x,
        report.patch_length * MM,
        color=VERMILLION,
        linewidth=1.8,
        linestyle="-.",
        label="Report criterion, Eq. (16)" + ("" if road == FlatRoad() else " generalised"),
        gid="report",
    )
    ax.plot(
        x,
        exact.patch_length * MM,
        color=BLUE,
        linewidth=2.2,
        label="Exact contact (with edge line loads)",
        gid="exact",
    )
    _shade_regimes(ax, exact)
    ax.set_xlim(x[0], x[-1]) if x.size > 1 else None
    ax.set_ylim(0.0, None)
    ax.set_xlabel("Deflection $H$ [mm]")
    ax.set_ylabel("Contact patch length [mm]")
    legend(ax, loc="upper left")
    return fig
