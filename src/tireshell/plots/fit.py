"""A fitted band against the data it was fitted to: loads and patch lengths against deflection,
patch lengths and stiffnesses against load."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from .base import MM, legend, new_canvas, style_axes

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["fit_figure"]

#: The static kinds drawn: kind -> (title, x label, x factor, y label, y factor).
_PANELS = {
    "loads": ("Load", "deflection [mm]", MM, "load [N]", 1.0),
    "footprints": ("Patch length", "deflection [mm]", MM, "patch length [mm]", MM),
    "footprints_by_load": ("Patch length", "load [N]", 1.0, "patch length [mm]", MM),
    "stiffnesses": ("Tangent stiffness", "load [N]", 1.0, "dW/dH [kN/m]", 1e-3),
}


def fit_figure(fit: Any, data: Any) -> Figure:
    """Measured loads and patch lengths (markers) with the fitted band's (lines), per pressure.

    Parameters
    ----------
    fit : BandFit
        The fit (:func:`tireshell.fitting.identify.fit_band`).
    data : Measurements
        The measurements it was fitted to.

    Returns
    -------
    matplotlib.figure.Figure
        One panel per static kind of data given: load [N] and patch length [mm] against the
        deflection [mm], patch length [mm] and tangent stiffness [kN/m] against the load [N].

    Examples
    --------
    >>> from tireshell.contact.solve import solve_contact
    >>> from tireshell.fitting.identify import Measurements, fit_band
    >>> H = np.array([0.01, 0.02, 0.03])
    >>> data = Measurements.of(0.35, loads=(H, [300 * solve_contact(0.35, h, 336.0).load_parameter
    ...                                         for h in H]))
    >>> fit_figure(fit_band(data, scatter={"loads": 1.0}), data).axes[0].get_ylabel()
    'load [N]'
    """
    kinds = [k for k in _PANELS if data.count(k)]
    fig = new_canvas()
    for i, kind in enumerate(kinds):
        title, x_label, x_factor, y_label, y_factor = _PANELS[kind]
        ax = fig.add_subplot(1, len(kinds), i + 1)
        style_axes(ax, title)
        x, y, p = getattr(data, kind)
        for pressure in np.unique(p):
            rows = (p == pressure) | (np.isnan(p) & np.isnan(pressure))
            label = "" if np.isnan(pressure) else f" at {pressure / 1e3:.4g} kPa"
            ax.plot(x[rows] * x_factor, y[rows] * y_factor, "o", label=f"measured{label}")
            grid = np.linspace(float(np.min(x[rows])), float(np.max(x[rows])), 40)
            curve = _curve(fit, data, kind, grid, float(pressure))
            ax.plot(grid * x_factor, curve * y_factor, "-", label=f"fitted band{label}")
        ax.set_xlabel(x_label)
        ax.set_ylabel(y_label)
        legend(ax)
    return fig


def _curve(fit: Any, data: Any, kind: str, h: Any, pressure: float) -> Any:
    """The fitted band's values of ``kind`` at the abscissae ``h`` and ``pressure``."""
    from ..fitting.identify import Measurements

    series = (h, np.zeros_like(h), np.full(h.size, pressure))
    rows = Measurements(data.radius, data.width, **{kind: series})
    return fit.predict(rows)[kind]
