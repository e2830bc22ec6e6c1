"""Validation: the held-out errors of each model on each case, as bars."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from .base import legend, new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["validation_figure"]


def validation_figure(results: Sequence[dict[str, Any]], kind: str) -> Figure:
    """Held-out relative errors [%] of ``kind`` (``loads`` or ``footprints``), per case and model.

    Parameters
    ----------
    results : sequence of dict
        The records of :func:`tireshell.io.validation.validate_case`.
    kind : {"loads", "footprints"}
        Which error.

    Returns
    -------
    matplotlib.figure.Figure
        Grouped bars: one group per case, one bar per model (a failed fit has none).

    Examples
    --------
    >>> r = [{"case": "a", "model": "report", "loads_relative_error": 0.05}]
    >>> validation_figure(r, "loads").axes[0].get_ylabel()
    'held-out rms error of the loads [%]'
    """
    fig, ax = new_figure(f"Validation: {kind} predicted for data left out of the fit")
    cases = list(dict.fromkeys(r["case"] for r in results))
    models = list(dict.fromkeys(r["model"] for r in results))
    width = 0.8 / max(len(models), 1)
    for j, model in enumerate(models):
        values = [
            100.0 * next(
                (r.get(f"{kind}_relative_error", np.nan) for r in results
                 if r["case"] == case and r["model"] == model), np.nan,
            )
            for case in cases
        ]  # fmt: skip
        ax.bar(np.arange(len(cases)) + j * width, values, width, label=model)
    ax.set_xticks(np.arange(len(cases)) + 0.4 - width / 2)
    ax.set_xticklabels([c.split(":")[0] for c in cases], rotation=20, ha="right")
    ax.set_ylabel(f"held-out rms error of the {kind} [%]")
    legend(ax)
    return fig
