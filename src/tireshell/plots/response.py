"""Bode plot of the band's transfer functions: magnitude and phase against frequency."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from ..common.errors import ParameterError
from .base import BLUE, GREY, new_canvas, style_axes

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["bode_figure"]


def bode_figure(
    frequency: ArrayLike,
    transfers: Mapping[str, tuple[str, ArrayLike]],
    natural: Sequence[float] = (),
    title: str = "Frequency response",
) -> Figure:
    """Magnitude (log-log) and phase of each transfer function, natural frequencies marked.

    Parameters
    ----------
    frequency : array_like
        Frequencies [Hz], positive and increasing.
    transfers : mapping of str to (str, array_like)
        Name -> (unit, complex values at ``frequency``); one column of panels each.
    natural : sequence of float
        Natural frequencies to mark with vertical lines [Hz].
    title : str
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        Magnitude panels above, phase panels [deg] below.

    Examples
    --------
    >>> f = np.geomspace(1.0, 100.0, 50)
    >>> h = 1.0 / (1.0 - (f / 30.0) ** 2 + 0.1j * f / 30.0)
    >>> fig = bode_figure(f, {"hub_force": ("N/N", h)}, natural=[30.0])
    >>> fig.axes[0].get_ylabel(), fig.axes[1].get_ylabel()
    ('|hub_force| [N/N]', 'phase [deg]')
    """
    f = np.asarray(frequency, dtype=float)
    if not transfers:
        raise ParameterError("transfers", "{}", "at least one transfer function")
    columns = len(transfers)
    fig = new_canvas((3.6 * columns + 0.6, 5.4))
    fig.suptitle(title, fontsize=11, x=0.02, ha="left")
    axes = fig.subplots(2, columns, sharex=True, squeeze=False)
    for j, (name, (unit, values)) in enumerate(transfers.items()):
        h = np.asarray(values, dtype=complex)
        top, bottom = axes[0, j], axes[1, j]
        style_axes(top, name.replace("_", " "))
        style_axes(bottom, "")
        top.loglog(f, np.abs(h), color=BLUE, linewidth=1.4, gid=f"magnitude-{name}")
        bottom.semilogx(f, np.degrees(np.angle(h)), color=BLUE, linewidth=1.4, gid=f"phase-{name}")
        for fn in natural:
            for ax in (top, bottom):
                ax.axvline(fn, color=GREY, linewidth=0.6, linestyle=":")
        top.set_ylabel(f"|{name}| [{unit}]")
        bottom.set_ylabel("phase [deg]")
        bottom.set_ylim(-185.0, 185.0)
        bottom.set_yticks([-180, -90, 0, 90, 180])
        bottom.set_xlabel("frequency [Hz]")
    return fig
