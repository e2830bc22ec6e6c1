"""A transient run: the axle forces in time and the spectrum of the vertical one."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from ..dynamics.transient import force_spectrum
from .base import BLUE, GREY, legend, new_canvas, style_axes

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["transient_figure"]


def transient_figure(run: Any, scale: float, modes: Sequence[float] = ()) -> Figure:
    """Vertical and horizontal axle force against time, and the vertical force's spectrum.

    Parameters
    ----------
    run : TransientRun
        The run (:func:`tireshell.dynamics.transient.run_transient`).
    scale : float
        Load scale ``b E h^3/(12 a^2)`` [N].
    modes : sequence of float
        Natural frequencies of the band [Hz], marked on the spectrum.

    Returns
    -------
    matplotlib.figure.Figure
        Two panels: forces [N] against time [ms]; the Hann-windowed amplitude spectrum of the
        vertical force (mean removed) [N] against frequency [Hz].

    Examples
    --------
    >>> from tireshell.contact.surfaces import FlatRoad
    >>> from tireshell.dynamics.transient import TransientBand, run_transient
    >>> run = run_transient(TransientBand(0.3, 336.0, omega0=30.0), FlatRoad(), 0.02,
    ...                     0.01, 1e-3, 2048)
    >>> transient_figure(run, 100.0, [80.0]).axes[1].get_xlabel()
    'frequency [Hz]'
    """
    fig = new_canvas()
    forces = fig.add_subplot(1, 2, 1)
    style_axes(forces, "Axle forces")
    t_ms = run.time * 1e3
    forces.plot(t_ms, run.vertical * scale, color=BLUE, label="vertical F_z")
    forces.plot(t_ms, run.horizontal * scale, color=GREY, label="horizontal F_x (forward +)")
    forces.set_xlabel("time [ms]")
    forces.set_ylabel("force [N]")
    legend(forces)
    spectrum = fig.add_subplot(1, 2, 2)
    style_axes(spectrum, "Spectrum of F_z")
    f = run.vertical * scale
    if f.size >= 8:
        freqs, amplitude = force_spectrum(run.time, f)
        spectrum.plot(freqs[1:], amplitude[1:], color=BLUE)
        top = float(freqs[-1])
        for i, mode in enumerate(m for m in modes if m <= top):
            spectrum.axvline(
                mode, color=GREY, linestyle=":", label="band modes" if i == 0 else None
            )
        spectrum.set_xlim(0.0, min(top, 4.0 * max(modes, default=top)))
    spectrum.set_xlabel("frequency [Hz]")
    spectrum.set_ylabel("amplitude [N]")
    legend(spectrum)
    return fig
