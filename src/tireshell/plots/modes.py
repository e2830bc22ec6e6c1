"""Natural frequency against the order, and the mode shapes, of the band's vibration models."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from ..common.checks import check_range
from ..common.errors import ParameterError
from ..dynamics.shapes import displacement_vector, mode_shape
from .base import BLUE, GREY, VERMILLION, legend, new_canvas, new_figure, style_axes

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = ["frequency_figure", "mode_shapes_figure"]


def frequency_figure(orders: ArrayLike, frequencies: Mapping[str, ArrayLike]) -> Figure:
    """Natural frequency [Hz] against the order ``n``, one line per model.

    Parameters
    ----------
    orders : array_like
        Mode orders ``n`` [-].
    frequencies : mapping of str to array_like
        Model name -> its frequencies [Hz] at ``orders``.

    Returns
    -------
    matplotlib.figure.Figure
        The figure.

    Examples
    --------
    >>> fig = frequency_figure([0, 1, 2], {"report": [30.0, 50.0, 87.0]})
    >>> fig.axes[0].get_xlabel()
    'mode order n'
    """
    fig, ax = new_figure("Natural frequencies of the band, axle fixed")
    n = np.asarray(orders, dtype=float)
    for model, values in frequencies.items():
        ax.plot(n, np.asarray(values, dtype=float), marker="o", label=model, gid=f"f-{model}")
    ax.set_xlabel("mode order n")
    ax.set_ylabel("frequency [Hz]")
    legend(ax)
    return fig


def mode_shapes_figure(
    orders: ArrayLike,
    model: str = "report",
    *,
    frequencies: ArrayLike | None = None,
    amplitude: float = 0.15,
) -> Figure:
    """The deformed ring of each mode, exaggerated, over the undeformed one.

    Each point ``theta`` of the unit circle moves by ``amplitude`` times the displacement of
    :func:`~tireshell.dynamics.shapes.mode_shape` (radial inward ``zeta``, tangential
    ``psi``); twelve material points are marked on both rings, so that the tangential motion
    (the rigid rotation ``n = 0`` of the inextensible band) shows.

    Parameters
    ----------
    orders : array_like
        Mode orders ``n`` to draw, one panel each (at most 12) [-].
    model : {"report", "inextensible", "rotating"}
        The inertia model whose shapes are drawn.
    frequencies : array_like, optional
        Natural frequency of each order [Hz], written in the panel titles.
    amplitude : float
        Radial amplitude drawn, relative to the radius [-], ``0 < amplitude <= 0.5``.

    Returns
    -------
    matplotlib.figure.Figure
        The figure.

    Examples
    --------
    >>> fig = mode_shapes_figure([0, 1, 2], "inextensible", frequencies=[0.0, 48.0, 61.0])
    >>> [ax.get_title(loc="left") for ax in fig.axes]
    ['n = 0, 0 Hz', 'n = 1, 48 Hz', 'n = 2, 61 Hz']
    """
    n = [int(x) for x in np.atleast_1d(np.asarray(orders))]
    if not 1 <= len(n) <= 12:
        raise ParameterError("orders", len(n), "1 to 12 orders")
    scale = float(check_range("amplitude", amplitude, 0.0, 0.5, low_open=True))
    hz = None if frequencies is None else np.atleast_1d(np.asarray(frequencies, dtype=float))
    columns = min(len(n), 3)
    rows = -(-len(n) // columns)
    fig = new_canvas((2.4 * columns + 0.4, 2.5 * rows + 0.3))
    fig.suptitle(f"Mode shapes, {model} model (exaggerated)", fontsize=11, x=0.02, ha="left")
    for i, order in enumerate(n):
        ax = fig.add_subplot(rows, columns, i + 1)
        label = f"n = {order}" if hz is None else f"n = {order}, {hz[i]:.4g} Hz"
        _draw_shape(ax, order, model, scale)
        style_axes(ax, label)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.minorticks_off()
    return fig


def _draw_shape(ax: Axes, order: int, model: str, scale: float) -> None:
    def deformed(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        ux, uy = displacement_vector(*mode_shape(order, t, model), t)
        return np.cos(t) + scale * ux, np.sin(t) + scale * uy

    theta = np.linspace(0.0, 2.0 * np.pi, 361)
    marks = np.linspace(0.0, 2.0 * np.pi, 13)[:-1]  # material points: the tangential motion
    ax.plot(np.cos(theta), np.sin(theta), color=GREY, linewidth=0.8, linestyle="--")
    ax.plot(*deformed(theta), color=BLUE, linewidth=1.6, gid=f"shape-{order}")
    ax.plot(np.cos(marks), np.sin(marks), "o", color=GREY, markersize=2.5)
    ax.plot(*deformed(marks), "o", color=VERMILLION, markersize=3.5)
    limit = 1.0 + 1.5 * scale
    ax.set_xlim(-limit, limit)
    ax.set_ylim(-limit, limit)
