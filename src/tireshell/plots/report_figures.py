"""Figures 5, 7 and 8 of the report, redrawn from the model.

The report's figures are lost (only their captions survive in the transcription), and so are the
measurements of Figs. 5 and 7: what is drawn here is what the model predicts, with the one
calibration point of each tire that the text does give.

matplotlib is optional (``pip install "tireshell[plot]"``) and is imported only when a figure is
drawn.  The figures are built on :class:`matplotlib.figure.Figure` with the Agg canvas, without
pyplot, so that nothing global (backend, rcParams, open-figure registry) changes.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Sections IV-VI, Figs. 5, 7 and 8,
   Eqs. (14), (16) and (25).
.. [2] Smiley, R. F. and Horne, W. B., NACA TN 4110 (1958).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..band import geometry
from ..common.errors import ParameterError
from ..io.files import make_folder
from ..report import calibration, criterion, reference
from .base import (
    BLUE,
    GREEN,
    GREY,
    grid_with,
    legend,
    mark_point,
    new_figure,
    require_matplotlib,
    save_as,
)
from .stress_figure import figure8

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure
    from numpy.typing import NDArray

__all__ = [
    "REPORT_FIGURES",
    "figure5",
    "figure7",
    "figure8",  # re-exported from tireshell.plots.stress_figure
    "write_report_figures",
]

#: File stem of each report figure written by :func:`write_report_figures`.
REPORT_FIGURES: dict[str, str] = {
    "figure5": "fig5_patch_length",
    "figure7": "fig7_footprint_length",
    "figure8": "fig8_critical_pressure",
}

#: Upper end of the deflection axis of Fig. 5 [in].
FIG5_MAX_DEFLECTION_IN = 2.0
#: Upper end of the deflection-parameter axis of Fig. 7, ``H/D`` [-].
FIG7_MAX_DEFLECTION_PARAMETER = 0.3


def _patch_curves(
    ax: Axes,
    x: NDArray[np.float64],
    chord: NDArray[np.float64],
    length: NDArray[np.float64],
    labels: dict[str, str],
    calibration_point: tuple[float, float],
    threshold: float,
) -> None:
    """The common content of Figs. 5 and 7: chord, Eq. (16) curve, calibration, threshold."""
    ax.plot(
        x,
        chord,
        color=GREY,
        linestyle="--",
        linewidth=1.6,
        label=labels["geometric"],
        gid="geometric",
    )
    ax.plot(x, length, color=BLUE, linewidth=2.0, label=labels["calculation"], gid="calculation")
    mark_point(ax, *calibration_point, label=labels["calibration"], gid="calibration")
    ax.axvline(
        threshold,
        color=GREEN,
        linestyle=":",
        linewidth=1.6,
        label=labels["threshold"],
        gid="threshold",
    )


def figure5(radius: float | None = None, K: float = reference.AUTO_K) -> Figure:
    """Fig. 5: contact patch length vs. vertical deflection of the 8:00-14 tire.

    Draws the Eq. (16) "calculation" curve for the foundation ratio ``K``, the geometric
    intersection ``2 sqrt(H (2a - H))`` of the undeformed circle with the road (Eq. 14), the
    calibration point of Section V (1.0 in deflection, 8.0 in patch) and the Eq. (16) threshold
    deflection ``7a/(K + 8)`` below which the criterion gives no patch.  The report's
    measurements (15, 24 and 30 psi) are not in the text and are not drawn.

    Parameters
    ----------
    radius : float, optional
        Band radius ``a`` [m], above 2 in (0.0508 m).  Default
        :func:`tireshell.reference.auto_radius`, the radius (about 14.43 in) with which the
        calibration pair gives the report's ``K = 336``; the report does not state its radius.
    K : float
        Foundation ratio ``kbar/alpha^2`` (Eq. 17) [-].  Default 336 (Section V).

    Returns
    -------
    matplotlib.figure.Figure
        One Axes; its lines carry the gids ``"calculation"``, ``"geometric"``,
        ``"calibration"`` and ``"threshold"``, with data in inches.

    Raises
    ------
    ImportError
        If matplotlib is not installed.
    tireshell.ParameterError
        If ``radius`` or ``K`` is out of range.

    References
    ----------
    .. [1] "An Analog for the Static Loading of a Pneumatic Tire", Section V, Fig. 5;
       Eqs. (14), (16) and (17).

    Examples
    --------
    >>> fig = figure5()
    >>> sorted(line.get_gid() for line in fig.axes[0].get_lines())
    ['calculation', 'calibration', 'geometric', 'threshold']
    """
    a = reference.auto_radius() if radius is None else radius
    inch = reference.INCH
    k = float(criterion.check_K(K))
    h_min = float(criterion.min_deflection(a, k))
    h_cal = reference.AUTO_DEFLECTION
    h_max = FIG5_MAX_DEFLECTION_IN * inch
    h = grid_with(0.0, h_max, 401, h_cal, dense_above=h_min)
    length = np.asarray(criterion.report_patch_length(a, h, k))
    chord = np.asarray(geometry.geometric_length(a, h))

    fig, ax = new_figure(
        f"Fig. 5  Contact patch length, 8:00-14 tire  ($a$ = {a / inch:.2f} in, $K$ = {k:g})"
    )
    _patch_curves(
        ax,
        h / inch,
        chord / inch,
        length / inch,
        {
            "geometric": r"Geometric intersection $2\sqrt{H(2a-H)}$",
            "calculation": rf"Calculation, Eq. (16), $K = \bar{{k}}/\alpha^2$ = {k:g}",
            "calibration": "Calibration point (1.0 in, 8.0 in), Section V",
            "threshold": rf"Eq. (16) threshold $7a/(K+8)$ = {h_min / inch:.3f} in",
        },
        (h_cal / inch, reference.AUTO_PATCH_LENGTH / inch),
        h_min / inch,
    )
    ax.annotate(
        "Eq. (16): no patch (point contact)",
        xy=(h_min / inch, 0.97),
        xycoords=("data", "axes fraction"),
        xytext=(-4, 0),
        textcoords="offset points",
        rotation=90,
        ha="right",
        va="top",
        fontsize=7.5,
        color=GREEN,
    )
    ax.set_xlim(0.0, FIG5_MAX_DEFLECTION_IN)
    ax.set_ylim(0.0, None)
    ax.set_xlabel("Vertical tire deflection $H$ [in]")
    ax.set_ylabel("Contact patch length $L$ [in]")
    legend(ax, loc="lower right")
    return fig


def figure7(K: float = reference.AIRCRAFT_K) -> Figure:
    """Fig. 7: footprint-length parameter ``L/D`` vs. vertical-deflection parameter ``H/D``.

    The axes of Smiley and Horne (``D = 2a`` the tire diameter), for the aircraft tire of
    Section V: the Eq. (16) curve from
    :func:`tireshell.calibration.footprint_length_parameter`, the geometric intersection
    ``L/D = 2 sqrt(d (1 - d))`` with ``d = H/D`` (the chord ``2 sqrt(H (2a - H))`` over ``2a``),
    the calibration deflection ``H/D = 0.06`` at which the report fixed ``K = 284``, and the
    Eq. (16) threshold ``H/D = 3.5/(K + 8)``.  Smiley and Horne's data are not in the text and are
    not drawn; the calibration marker therefore sits on the curve.

    Eq. (16) itself makes ``L/D`` peak near ``H/D = 0.22`` (about 0.58 for ``K = 284``) and fall
    beyond it, well outside the small-deflection range of the linear theory.

    Parameters
    ----------
    K : float
        Foundation ratio ``kbar/alpha^2`` (Eq. 17) [-].  Default 284 (Section V).

    Returns
    -------
    matplotlib.figure.Figure
        One Axes; its lines carry the gids ``"calculation"``, ``"geometric"``,
        ``"calibration"`` and ``"threshold"``, with dimensionless data.

    Raises
    ------
    ImportError
        If matplotlib is not installed.
    tireshell.ParameterError
        If ``K`` is out of range.

    References
    ----------
    .. [1] "An Analog for the Static Loading of a Pneumatic Tire", Section V, Fig. 7;
       Eqs. (14) and (16).
    .. [2] Smiley, R. F. and Horne, W. B., NACA TN 4110 (1958).

    Examples
    --------
    >>> fig = figure7()
    >>> fig.axes[0].get_xlabel()
    'Vertical-deflection parameter $H/D$ [-]'
    """
    k = float(criterion.check_K(K))
    d_cal = reference.AIRCRAFT_DEFLECTION_PARAMETER
    d_min = 0.5 * float(criterion.min_deflection_ratio(k))
    d = grid_with(0.0, FIG7_MAX_DEFLECTION_PARAMETER, 401, d_cal, dense_above=d_min)
    length = np.asarray(calibration.footprint_length_parameter(d, k))
    # chord 2 sqrt(H (2a - H)) over D = 2a, with d = H/(2a): 2 sqrt(d (1 - d))
    chord = np.asarray(geometry.geometric_length(0.5, d))
    l_cal = float(calibration.footprint_length_parameter(d_cal, k))

    fig, ax = new_figure(f"Fig. 7  Footprint length, aircraft tire  ($K$ = {k:g})")
    _patch_curves(
        ax,
        d,
        chord,
        length,
        {
            "geometric": r"Geometric intersection $2\sqrt{(H/D)(1-H/D)}$",
            "calculation": rf"Calculation, Eq. (16), $K = \bar{{k}}/\alpha^2$ = {k:g}",
            "calibration": f"Calibration deflection $H/D$ = {d_cal:g} ($L/D$ = {l_cal:.3f})",
            "threshold": rf"Eq. (16) threshold $H/D = 3.5/(K+8)$ = {d_min:.4f}",
        },
        (d_cal, l_cal),
        d_min,
    )
    ax.set_xlim(0.0, FIG7_MAX_DEFLECTION_PARAMETER)
    ax.set_ylim(0.0, None)
    ax.set_xlabel("Vertical-deflection parameter $H/D$ [-]")
    ax.set_ylabel("Footprint-length parameter $L/D$ [-]")
    legend(ax, loc="lower right")
    return fig


def _normalise_formats(formats: Sequence[str]) -> list[str]:
    if isinstance(formats, str):
        formats = (formats,)
    out: list[str] = []
    for f in formats:
        name = str(f).lower().lstrip(".")
        if name not in out:
            out.append(name)
    if not out:
        raise ParameterError("formats", tuple(formats), "a non-empty sequence of file formats")
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    supported = FigureCanvasAgg.get_supported_filetypes()
    for name in out:
        if name not in supported:
            raise ParameterError("formats", name, f"one of {sorted(supported)}")
    return out


def write_report_figures(
    out_dir: str | os.PathLike[str],
    formats: Sequence[str] = ("png", "svg"),
    name: str = "out_dir",
    progress: Callable[[float], None] | None = None,
) -> list[Path]:
    """Write Figs. 5, 7 and 8 of the report in each format.

    The files are ``out_dir/fig5_patch_length.<fmt>``, ``fig7_footprint_length.<fmt>`` and
    ``fig8_critical_pressure.<fmt>`` (see :data:`REPORT_FIGURES`).  ``out_dir`` is created if
    needed.  Each file is rendered to a temporary file in ``out_dir`` and renamed over the target
    (:func:`os.replace`), so a failure leaves no partial file: a target is either absent, its
    previous version, or complete.

    Parameters
    ----------
    out_dir : str or os.PathLike
        Output directory.
    formats : sequence of str
        matplotlib file formats (extensions), e.g. ``("png", "svg", "pdf")``.
    name : str
        The parameter (or option) named in errors.
    progress : callable, optional
        Called with the fraction of the figures done after each one.

    Returns
    -------
    list of pathlib.Path
        The files written, figure by figure, each in the order of ``formats``.

    Raises
    ------
    ImportError
        If matplotlib is not installed.
    tireshell.ParameterError
        If ``formats`` is empty or names a format matplotlib cannot write (nothing is written),
        or the folder or a file cannot be written.

    References
    ----------
    .. [1] "An Analog for the Static Loading of a Pneumatic Tire", Figs. 5, 7 and 8;
       Eqs. (16) and (25).

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     [p.name for p in write_report_figures(tmp, formats=["svg"])]
    ['fig5_patch_length.svg', 'fig7_footprint_length.svg', 'fig8_critical_pressure.svg']
    """
    require_matplotlib()
    fmts = _normalise_formats(formats)
    out = make_folder(Path(out_dir), name)
    makers: dict[str, Callable[[], Figure]] = {
        "figure5": figure5,
        "figure7": figure7,
        "figure8": figure8,
    }
    written: list[Path] = []
    for done, (key, stem) in enumerate(REPORT_FIGURES.items(), start=1):
        fig = makers[key]()
        for fmt in fmts:
            path = out / f"{stem}.{fmt}"
            save_as(fig, path, fmt, name)
            written.append(path)
        if progress is not None:
            progress(done / len(REPORT_FIGURES))
    return written
