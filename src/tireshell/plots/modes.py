"""Natural frequency against the mode order, for the vibration models of the band."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from .base import legend, new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["frequency_figure"]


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
