"""A study's result drawn: a result against an input, as lines, a heat map or a scatter.

The dataset is a study's (:func:`tireshell.sweep`): dimensions named for the inputs, data
variables for the results, each with its ``units``.  One line per value of ``hue``; with two
inputs varying and no ``hue``, a heat map with contours; against a drawn input (a coordinate of
the ``sample`` dimension), a scatter.  The other inputs must be fixed, by their one value or by
``at``.  Failed cases (NaN) leave gaps.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from ..common.errors import ParameterError
from .base import BLUE, GREEN, GREY, SKY, VERMILLION, YELLOW, legend, new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["select_at", "study_figure"]

_COLOURS = (BLUE, VERMILLION, GREEN, YELLOW, SKY, GREY)
_MAX_LINES = 24


def _label(dataset: Any, name: str) -> str:
    units = dataset[name].attrs.get("units", "")
    return f"{name} [{units}]" if units and units != "1" else name


def select_at(dataset: Any, at: Mapping[str, str]) -> Any:
    """The dataset at the given values of some inputs (the nearest value of a number).

    Parameters
    ----------
    dataset : xarray.Dataset
        A study's result.
    at : mapping of str to str
        Dimension -> its value: a bare SI number for a numeric coordinate, else the text.

    Returns
    -------
    xarray.Dataset
        The dataset without those dimensions.

    Raises
    ------
    ParameterError
        Naming ``at`` for a dimension the study does not have or a value it does not hold.
    """
    for name, text in at.items():
        if name not in dataset.dims:
            raise ParameterError(
                "at", name, f"a dimension of the study ({', '.join(map(str, dataset.dims))})"
            )
        coordinate = dataset[name]
        if coordinate.dtype.kind in "fiu":
            try:
                value = float(text)
            except ValueError:
                value = math.nan
            if not math.isfinite(value):
                raise ParameterError("at", f"{name}={text}", "a bare number (SI) for this input")
            dataset = dataset.sel({name: value}, method="nearest")
        else:
            held = [str(v) for v in coordinate.values]
            if text not in held:
                raise ParameterError("at", f"{name}={text}", f"one of {', '.join(held)}")
            dataset = dataset.isel({name: held.index(text)})
    return dataset


def study_figure(
    dataset: Any, x: str, y: str, hue: str | None = None, at: Mapping[str, str] | None = None
) -> tuple[Figure, str]:
    """Draw the result ``y`` of a study against its input ``x``.

    Parameters
    ----------
    dataset : xarray.Dataset
        A study's result.
    x : str
        An input: a dimension, or a drawn input (a coordinate of ``sample``).
    y : str
        A result (a data variable).
    hue : str, optional
        A dimension drawn as one line (or colour) per value.
    at : mapping of str to str, optional
        Values of the other inputs (:func:`select_at`).

    Returns
    -------
    figure : matplotlib.figure.Figure
        The figure.
    kind : str
        ``"lines"``, ``"heatmap"`` or ``"scatter"``.

    Raises
    ------
    ParameterError
        Naming ``x``, ``y``, ``hue`` or ``at`` when they do not fit the dataset.
    """
    results = [str(v) for v in dataset.data_vars if v != "status"]
    if y not in results:
        raise ParameterError("y", y, f"a result of the study ({', '.join(sorted(results))})")
    if x not in dataset.coords or dataset[x].ndim != 1:
        inputs = [str(c) for c in dataset.coords if dataset[c].ndim == 1]
        raise ParameterError("x", x, f"an input of the study ({', '.join(inputs)})")
    x_dim = str(dataset[x].dims[0])
    if hue is not None and (hue not in dataset.dims or hue == x_dim):
        others = [str(d) for d in dataset.dims if d != x_dim]
        raise ParameterError("hue", hue, f"another dimension of the study ({', '.join(others)})")
    for name in at or {}:
        if name in (x_dim, hue):
            raise ParameterError("at", name, "an input not on the plot (not --x's or --hue's)")
    data = select_at(dataset[[y]], dict(at or {}))
    data.attrs["at"] = ", ".join(f"{k} = {v}" for k, v in (at or {}).items())
    free = [str(d) for d in data[y].dims if d not in (x_dim, hue) and data.sizes[d] > 1]
    data = data.squeeze([d for d in data[y].dims if d not in (x_dim, hue) and data.sizes[d] == 1])
    if x_dim != x:
        if free:
            raise _too_many(free)
        return _lines(dataset, data, x, y, hue, dots=True), "scatter"
    if hue is None and len(free) == 1:
        return _heatmap(dataset, data, x, free[0], y), "heatmap"
    if free:
        raise _too_many(free)
    return _lines(dataset, data, x, y, hue), "lines"


def _too_many(free: list[str]) -> ParameterError:
    return ParameterError(
        "at",
        f"{', '.join(free)} varying",
        "a value for each input not on the plot (--at NAME=VALUE), or one of them as --hue",
    )


def _title(dataset: Any, data: Any, y: str) -> str:
    command = dataset.attrs.get("command", "")
    title = f"{y} of the {command} study" if command else y
    return f"{title} ({data.attrs['at']})" if data.attrs.get("at") else title


def _text(value: Any, units: str) -> str:
    if isinstance(value, float | np.floating):
        return f"{float(value):.4g}" + ("" if units in ("", "1") else f" {units}")
    return str(value)


def _lines(dataset: Any, data: Any, x: str, y: str, hue: str | None, dots: bool = False) -> Figure:
    """``y`` against ``x``, one line (or, with ``dots``, one colour of dots) per ``hue``."""
    fig, ax = new_figure(_title(dataset, data, y))
    values = data[y].transpose(dataset[x].dims[0], *([hue] if hue else []))
    xs = np.asarray(dataset[x].values, dtype=float) if dots else _positions(ax, dataset[x])
    levels = [None] if hue is None else list(dataset[hue].values[:_MAX_LINES])
    units = "" if hue is None else dataset[hue].attrs.get("units", "")
    for j, level in enumerate(levels):
        ys = values.values if hue is None else values.isel({hue: j}).values
        style: dict[str, Any] = {"color": _COLOURS[j % len(_COLOURS)]}
        if hue is not None:
            style["label"] = f"{hue} = {_text(level, units)}"
        if dots:
            ax.scatter(xs, ys, s=6, alpha=0.6, **style)
        else:
            dashes = ("-", "--", ":", "-.")[(j // len(_COLOURS)) % 4]
            ax.plot(xs, ys, linestyle=dashes, marker="o", markersize=3, **style)
    if hue is not None:
        legend(ax, fontsize=7.5)
    ax.set_xlabel(_label(dataset, x))
    ax.set_ylabel(_label(dataset, y))
    return fig


def _geometric(values: np.ndarray) -> bool:
    """Whether positive values are spaced by a constant ratio (a logspace), over a decade."""
    if len(values) < 3 or np.any(values <= 0):
        return False
    ratios = values[1:] / values[:-1]
    return bool(np.allclose(ratios, ratios[0], rtol=1e-9) and values.max() >= 10 * values.min())


def _positions(ax: Any, coordinate: Any, axis: str = "x") -> np.ndarray:
    """Numbers on the axis: a numeric coordinate's values, or the places of its labels."""
    if coordinate.dtype.kind in "fiu":
        values = np.asarray(coordinate.values, dtype=float)
        if _geometric(values):
            (ax.set_xscale if axis == "x" else ax.set_yscale)("log")
        return values
    labels = [str(v) for v in coordinate.values]
    (ax.set_xticks if axis == "x" else ax.set_yticks)(range(len(labels)), labels)
    return np.arange(len(labels), dtype=float)


def _heatmap(dataset: Any, data: Any, x: str, other: str, y: str) -> Figure:
    fig, ax = new_figure(_title(dataset, data, y))
    values = np.asarray(data[y].transpose(other, x).values, dtype=float)
    xs = _positions(ax, dataset[x])
    ys = _positions(ax, dataset[other], "y")
    mesh = ax.pcolormesh(xs, ys, np.ma.masked_invalid(values), shading="nearest", cmap="viridis")
    fig.colorbar(mesh, ax=ax, label=_label(dataset, y))
    if (
        min(values.shape) >= 3
        and np.isfinite(values).sum() >= 9
        and np.nanmax(values) > np.nanmin(values)
    ):
        lines = ax.contour(
            xs, ys, np.ma.masked_invalid(values), levels=8, colors="white", linewidths=0.6
        )
        ax.clabel(lines, fontsize=6.5, fmt="%.3g")
    ax.set_xlabel(_label(dataset, x))
    ax.set_ylabel(_label(dataset, other))
    return fig
