"""Fig. 8 of the report: the critical inflation pressure that keeps the band in tension.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Section VI, Fig. 8;
   Eqs. (14), (24) and (25).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..band import geometry
from ..report import reference, stresses
from .base import BLUE, VERMILLION, YELLOW, grid_with, legend, mark_point, new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["FIG8_BAND", "FIG8_MAX_DEFLECTION_RATIO", "figure8"]

#: Upper end of the deflection-parameter axis of Fig. 8, ``H/a`` [-].
FIG8_MAX_DEFLECTION_RATIO = 0.4
#: Band of the critical pressure parameter quoted in Section VI, below Eq. (25) [-].
FIG8_BAND = (0.5, 1.2)


def figure8() -> Figure:
    """Fig. 8: critical pressure parameter ``p_i a^2/(E h^2)`` vs. deflection ``H/a``.

    Draws Eq. (25), ``(2/cos^2(theta0) - 1)/2`` with ``H/a = 1 - cos(theta0)`` (Eq. 14), the
    least inflation pressure that keeps the whole running band in tension.  The band 0.5-1.2
    that Section VI quotes "for most values of deflection" is shaded, with the deflection where
    the curve leaves it (:func:`~tireshell.report.stresses.deflection_ratio_for_parameter` of
    1.2) and the Section VI worked example (parameter 1) marked.

    Returns
    -------
    matplotlib.figure.Figure
        One Axes; its lines carry the gids ``"critical_pressure"``, ``"band_limit"`` (the
        point where the curve reaches 1.2), ``"band_limit_line"`` and ``"example"``; the shaded
        band has the gid ``"band"``.

    Raises
    ------
    ImportError
        If matplotlib is not installed.

    References
    ----------
    .. [1] "An Analog for the Static Loading of a Pneumatic Tire", Section VI, Fig. 8;
       Eqs. (14), (24) and (25).

    Examples
    --------
    >>> fig = figure8()
    >>> fig.axes[0].get_ylabel()
    'Critical pressure parameter $p_i a^2/(E h^2)$ [-]'
    """
    lo, hi = FIG8_BAND
    r_hi = float(stresses.deflection_ratio_for_parameter(hi))
    r_ex = float(stresses.deflection_ratio_for_parameter(reference.STRESS_EXAMPLE_PARAMETER))
    r = grid_with(0.0, FIG8_MAX_DEFLECTION_RATIO, 401, r_hi, r_ex)
    theta0 = np.asarray(geometry.theta0_from_deflection(1.0, r))
    parameter = np.asarray(stresses.max_critical_pressure_parameter(theta0))

    fig, ax = new_figure("Fig. 8  Critical pressure to keep the running band in tension")
    ax.axhspan(
        lo,
        hi,
        color=YELLOW,
        alpha=0.18,
        linewidth=0,
        label=f"Range {lo:g}–{hi:g} quoted in Section VI",
        gid="band",
    )
    ax.plot(
        r,
        parameter,
        color=BLUE,
        linewidth=2.0,
        label=r"Eq. (25): $\frac{1}{2}\left(\frac{2}{\cos^2\theta_0} - 1\right)$",
        gid="critical_pressure",
    )
    ax.plot(
        [r_hi, r_hi],
        [0.0, hi],
        color=VERMILLION,
        linestyle=":",
        linewidth=1.4,
        gid="band_limit_line",
    )
    mark_point(ax, r_hi, hi, label=f"Reaches {hi:g} at $H/a$ = {r_hi:.3f}", gid="band_limit")
    mark_point(
        ax,
        r_ex,
        reference.STRESS_EXAMPLE_PARAMETER,
        label=(
            f"Section VI example: parameter {reference.STRESS_EXAMPLE_PARAMETER:g}"
            f" at $H/a$ = {r_ex:.3f}"
        ),
        gid="example",
        marker="s",
        markersize=6,
        markerfacecolor="white",
        markeredgecolor=BLUE,
        markeredgewidth=1.4,
    )
    ax.annotate(
        f"$H/a$ = {r_hi:.3f}",
        xy=(r_hi, 0.0),
        xytext=(4, 6),
        textcoords="offset points",
        ha="left",
        va="bottom",
        fontsize=8,
        color=VERMILLION,
    )
    ax.set_xlim(0.0, FIG8_MAX_DEFLECTION_RATIO)
    ax.set_ylim(0.0, None)
    ax.set_xlabel(r"Deflection parameter $H/a = 1 - \cos\theta_0$ [-]")
    ax.set_ylabel("Critical pressure parameter $p_i a^2/(E h^2)$ [-]")
    legend(ax, loc="upper left")
    return fig
