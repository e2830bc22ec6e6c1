"""The shared base of every figure: canvas, house style, palette, file formats and saving.

matplotlib is optional (``pip install "tireshell[plot]"``) and is imported only when a figure is
drawn.  Figures are built on :class:`matplotlib.figure.Figure` with the Agg canvas, without
pyplot, so that nothing global (backend, rcParams, open-figure registry) changes; files are
written atomically (a temporary file, then a rename) with the creation dates dropped, so that
re-running gives identical files.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
from numpy.typing import NDArray

from ..common.errors import ParameterError
from ..io.files import check_target, write_atomic_with

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = [
    "BLUE",
    "GREEN",
    "GREY",
    "MM",
    "PLOT_FORMATS",
    "POINT_STYLE",
    "SKY",
    "VERMILLION",
    "YELLOW",
    "check_plot_path",
    "grid_with",
    "legend",
    "mark_point",
    "new_canvas",
    "new_figure",
    "require_matplotlib",
    "save_figure",
    "style_axes",
]

MISSING_MATPLOTLIB = 'plots need matplotlib: pip install "tireshell[plot]"'

#: File formats :func:`save_figure` writes, chosen by the file extension.
PLOT_FORMATS = ("png", "svg", "pdf")

FIGSIZE = (6.4, 4.6)  # [in]
DPI = 200
MM = 1000.0  # plotted lengths are in millimetres

# Colour-blind-safe palette (Okabe-Ito).
BLUE = "#0072B2"
VERMILLION = "#D55E00"
GREY = "#555555"
GREEN = "#009E73"
YELLOW = "#E69F00"
SKY = "#56B4E9"

#: Metadata that drops creation dates, so that re-running gives identical files.
_REPRODUCIBLE_METADATA: dict[str, dict[str, Any]] = {
    "svg": {"Date": None},
    "pdf": {"CreationDate": None},
}


def require_matplotlib() -> None:
    """Import matplotlib or raise an ImportError that says how to install it."""
    try:
        import matplotlib
        import matplotlib.backends.backend_agg
        import matplotlib.figure  # noqa: F401
    except ImportError as exc:
        raise ImportError(MISSING_MATPLOTLIB) from exc


def new_canvas(figsize: tuple[float, float] = FIGSIZE) -> Figure:
    """An empty Figure on its own Agg canvas (no pyplot, no global state).

    Parameters
    ----------
    figsize : (float, float)
        Width and height [in].

    Returns
    -------
    matplotlib.figure.Figure
        The empty figure, constrained layout, at the house resolution.

    Raises
    ------
    ImportError
        If matplotlib is not installed.
    """
    require_matplotlib()
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, dpi=DPI, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def new_figure(title: str) -> tuple[Figure, Axes]:
    """A Figure on an Agg canvas with one styled Axes.

    Parameters
    ----------
    title : str
        Title of the Axes.

    Returns
    -------
    fig : matplotlib.figure.Figure
        The figure, of the default size.
    ax : matplotlib.axes.Axes
        Its one Axes, in the house style.

    Raises
    ------
    ImportError
        If matplotlib is not installed.
    """
    fig = new_canvas()
    ax = fig.add_subplot()
    style_axes(ax, title)
    return fig, ax


def style_axes(ax: Axes, title: str) -> None:
    """The house style: left title, major and minor grid, inward ticks on all four sides.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The Axes to style, modified in place.
    title : str
        Its title, set at the left.
    """
    ax.set_title(title, fontsize=11, loc="left")
    ax.grid(True, which="major", color="0.85", linewidth=0.7)
    ax.grid(True, which="minor", color="0.93", linewidth=0.5)
    ax.minorticks_on()
    ax.set_axisbelow(True)
    ax.tick_params(which="both", direction="in", top=True, right=True)
    ax.tick_params(labelsize=9)
    for side in ("top", "right"):
        ax.spines[side].set_color("0.4")


#: The house legend's settings (:func:`legend`).
_LEGEND_STYLE: dict[str, Any] = {
    "fontsize": 8.5,
    "frameon": True,
    "framealpha": 0.95,
    "edgecolor": "0.8",
}


def legend(
    ax: Axes,
    loc: Literal["upper left", "upper center", "lower right"] = "upper left",
    **overrides: Any,
) -> None:
    """The house legend.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The Axes whose labelled artists the legend shows.
    loc : {"upper left", "upper center", "lower right"}
        Legend position.
    **overrides
        Keyword arguments of :meth:`matplotlib.axes.Axes.legend` that replace or add to the
        house settings (``fontsize``, ``ncols``, ``title``, ``handles`` and ``labels``, ...).
    """
    ax.legend(loc=loc, **{**_LEGEND_STYLE, **overrides})


POINT_STYLE: dict[str, Any] = {
    "marker": "o",
    "markersize": 7,
    "markerfacecolor": VERMILLION,
    "markeredgecolor": "black",
    "markeredgewidth": 0.8,
    "zorder": 5,
}


def grid_with(
    lo: float, hi: float, n: int, *extra: float, dense_above: float | None = None
) -> NDArray[np.float64]:
    """Uniform grid on ``[lo, hi]`` that contains the ``extra`` points exactly.

    With ``dense_above``, points crowd geometrically just above that value, where a curve with a
    square-root onset (the Eq. (16) patch near its threshold) needs them.

    Parameters
    ----------
    lo, hi : float
        The interval.
    n : int
        Points of the uniform part.
    *extra : float
        Points to include exactly.
    dense_above : float, optional
        Where to crowd points.

    Returns
    -------
    ndarray
        The sorted grid.

    Examples
    --------
    >>> grid_with(0.0, 1.0, 3, 0.3).tolist()
    [0.0, 0.3, 0.5, 1.0]
    """
    parts = [np.linspace(lo, hi, n), np.asarray(extra, dtype=float)]
    if dense_above is not None and lo <= dense_above < hi:
        span = hi - dense_above
        parts.append(dense_above + span * np.geomspace(1e-6, 1.0, n // 2))
        parts.append(np.array([dense_above]))
    x = np.unique(np.concatenate(parts))
    return x[(x >= lo) & (x <= hi)]


def mark_point(ax: Axes, x: float, y: float, label: str, gid: str, **style: Any) -> None:
    """One marked point (calibration points, worked examples).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    x, y : float
        The point.
    label : str
        Its legend entry.
    gid : str
        Its id in SVG output.
    **style
        Marker style overriding the house style.
    """
    ax.plot([x], [y], linestyle="none", **{**POINT_STYLE, **style}, label=label, gid=gid)


def check_plot_path(path: str | os.PathLike[str], name: str = "plot") -> tuple[Path, str]:
    """The target and its format (from the extension), checked before any work is done.

    Parameters
    ----------
    path : path-like
        The file to write.
    name : str
        The parameter (or option) named in errors.

    Returns
    -------
    (pathlib.Path, str)
        The target and its format.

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
    return check_target(target, name), fmt


def save_figure(fig: Figure, path: str | os.PathLike[str], name: str = "plot") -> Path:
    """Write ``fig`` to ``path`` in the format of its extension (PNG, SVG or PDF), atomically.

    The figure is rendered to a temporary file next to ``path`` and renamed over it, so a
    failure leaves either the previous file or none.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    path : path-like
        Target file, ``.png``, ``.svg`` or ``.pdf``.
    name : str
        The parameter (or option) named in errors.

    Returns
    -------
    pathlib.Path
        The file written.
    """
    target, fmt = check_plot_path(path, name)
    save_as(fig, target, fmt, name)
    return target


def save_as(fig: Figure, path: Path, fmt: str, name: str = "plot") -> None:
    """Render ``fig`` to ``path`` in the matplotlib format ``fmt``, atomically and repeatably."""
    from matplotlib import rc_context

    def render(handle: Any) -> None:
        # a fixed SVG id salt (set only for this call) makes the ids, hence the file, repeatable
        with rc_context({"svg.hashsalt": "tireshell"}):
            fig.savefig(handle, format=fmt, metadata=_REPRODUCIBLE_METADATA.get(fmt))

    write_atomic_with(path, render, name)
