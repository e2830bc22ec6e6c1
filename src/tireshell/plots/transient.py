"""A transient run: the axle forces in time, their spectrum, the contact pressure as a
waterfall and the band's shape near the contact at a few times."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from ..dynamics.transient import force_spectrum
from .base import BLUE, GREY, MM, SKY, VERMILLION, legend, new_canvas, style_axes

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = ["transient_figure"]

#: Band shapes drawn in the shape panel.
SHAPES = 6


def transient_figure(
    run: Any,
    scale: float,
    modes: Sequence[float] = (),
    waves: Sequence[float] = (),
    pressure_scale: float | None = None,
) -> Figure:
    """The axle forces, their spectrum, the pressure waterfall and band shapes of a run.

    Parameters
    ----------
    run : TransientRun
        The run (:func:`tireshell.dynamics.transient.run_transient`).
    scale : float
        Load scale ``b E h^3/(12 a^2)`` [N].
    modes : sequence of float
        Natural frequencies of the band at rest [Hz], marked on the spectrum.
    waves : sequence of float
        Frequencies of the ``n = 1`` waves seen from the axle [Hz] (the ones the hub feels),
        marked on the spectrum.
    pressure_scale : float, optional
        ``E h^3/(12 a^3)`` [Pa], for the pressure in kPa; default: the dimensionless ``q``.

    Returns
    -------
    matplotlib.figure.Figure
        Four panels: the axle's forces [N] (and the road's vertical one) against time [ms];
        the Hann-windowed amplitude spectrum of the axle's vertical force (trend removed)
        [N] against frequency [Hz]; the contact pressure over arc length from the patch
        centre [mm] and time [ms]; the change of the band's inward deflection since the
        start [mm] near the contact at :data:`SHAPES` times.

    Examples
    --------
    >>> from tireshell.contact.surfaces import FlatRoad
    >>> from tireshell.dynamics.transient import TransientBand, run_transient
    >>> run = run_transient(TransientBand(0.3, 336.0, omega0=30.0), FlatRoad(), 0.02,
    ...                     0.01, 1e-3, 2048)
    >>> fig = transient_figure(run, 100.0, [80.0])
    >>> [ax.get_title(loc="left") for ax in fig.axes if ax.get_title(loc="left")]
    ['Axle forces', 'Spectrum of the axle F_z', 'Contact pressure', 'Band near the contact']
    """
    fig = new_canvas((9.6, 7.2))
    _forces(fig.add_subplot(2, 2, 1), run, scale)
    _spectrum(fig.add_subplot(2, 2, 2), run, scale, modes, waves)
    reach = _contact_reach(run)
    _waterfall(fig, fig.add_subplot(2, 2, 3), run, reach, pressure_scale)
    _shapes(fig.add_subplot(2, 2, 4), run, reach)
    return fig


def _forces(ax: Axes, run: Any, scale: float) -> None:
    style_axes(ax, "Axle forces")
    t_ms = run.time * 1e3
    vertical = run.axle_vertical if run.axle_vertical.size else run.vertical
    horizontal = run.axle_horizontal if run.axle_horizontal.size else run.horizontal
    ax.plot(t_ms, run.vertical * scale, color=SKY, linewidth=0.6, label="road's F_z")
    ax.plot(t_ms, vertical * scale, color=BLUE, label="axle F_z")
    ax.plot(t_ms, horizontal * scale, color=GREY, label="axle F_x (forward +)")
    ax.set_xlabel("time [ms]")
    ax.set_ylabel("force [N]")
    legend(ax)


def _spectrum(
    ax: Axes, run: Any, scale: float, modes: Sequence[float], waves: Sequence[float]
) -> None:
    style_axes(ax, "Spectrum of the axle F_z")
    force = (run.axle_vertical if run.axle_vertical.size else run.vertical) * scale
    if force.size >= 8:
        freqs, amplitude = force_spectrum(run.time, force)
        ax.plot(freqs[1:], amplitude[1:], color=BLUE)
        top = float(freqs[-1])
        marks = ((modes, GREY, ":", "band modes at rest"), (waves, VERMILLION, "--", "n = 1 waves"))
        for values, color, style, label in marks:
            for i, f in enumerate(v for v in values if v <= top):
                ax.axvline(f, color=color, linestyle=style, label=label if i == 0 else None)
        ax.set_xlim(0.0, min(top, 4.0 * max([*modes, *waves], default=top / 4.0)))
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("amplitude [N]")
    legend(ax)


def _contact_reach(run: Any) -> tuple[int, int]:
    """The node range (centred on theta = 0) that ever carried pressure, widened by half."""
    n = run.theta.size
    loaded = np.zeros(0, dtype=int)
    if run.pressure.size:
        loaded = np.flatnonzero(np.any(run.pressure > 0.0, axis=0))
    shifted = (loaded + n // 2) % n - n // 2  # node offsets from theta = 0
    half = int(np.max(np.abs(shifted), initial=n // 64))
    half = min(int(1.5 * half) + 2, n // 2 - 1)
    return -half, half


def _window(run: Any, reach: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    n = run.theta.size
    offsets = np.arange(reach[0], reach[1] + 1)
    h = 2.0 * np.pi / n
    return offsets % n, offsets * h


def _waterfall(
    fig: Figure, ax: Axes, run: Any, reach: tuple[int, int], pressure_scale: float | None
) -> None:
    style_axes(ax, "Contact pressure")
    nodes, angle = _window(run, reach)
    radius = _radius(run)
    times = _snapshot_times(run)
    p = run.pressure[:, nodes]
    unit = "q [-]"
    if pressure_scale is not None:
        p, unit = p * pressure_scale / 1e3, "pressure [kPa]"
    if p.shape[0] >= 2:
        image = ax.pcolormesh(angle * radius * MM, times, p, shading="nearest", cmap="viridis")
        fig.colorbar(image, ax=ax, label=unit)
    ax.set_xlabel("arc from the patch centre [mm]" if radius != 1.0 else "angle [rad]")
    ax.set_ylabel("time [ms]")


def _shapes(ax: Axes, run: Any, reach: tuple[int, int]) -> None:
    style_axes(ax, "Band near the contact")  # its change: the deflection itself hides it
    nodes, angle = _window(run, reach)
    radius = _radius(run)
    count = run.zeta.shape[0]
    picks = np.unique(np.linspace(0, count - 1, min(SHAPES, count)).astype(int))
    times = _snapshot_times(run)
    for k, i in enumerate(picks):
        shade = 0.25 + 0.75 * k / max(len(picks) - 1, 1)
        ax.plot(
            angle * radius * MM, (run.zeta[i, nodes] - run.zeta[0, nodes]) * radius * MM,
            color=(0.0, 0.45 * shade, 0.7 * shade), label=f"{times[i]:.3g} ms",
        )  # fmt: skip
    ax.set_xlabel("arc from the patch centre [mm]" if radius != 1.0 else "angle [rad]")
    ax.set_ylabel("inward deflection since t = 0 [mm]")
    legend(ax)


def _radius(run: Any) -> float:
    return float(getattr(run, "radius", 1.0))


def _snapshot_times(run: Any) -> np.ndarray:
    """The times of the band's snapshots [ms]."""
    times = getattr(run, "snapshot_time", np.zeros(0))
    if len(times) != run.zeta.shape[0]:
        times = np.linspace(0.0, float(run.time[-1]), run.zeta.shape[0])
    return np.asarray(times) * 1e3
