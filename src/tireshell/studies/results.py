"""What one chunk of a study gives: each case's status and its numeric results.

A kernel (the function that runs the cases of a chunk) returns a :class:`ChunkResult`; the
stores (:mod:`tireshell.studies.store`) write it and the runner counts its failures.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

__all__ = ["OK", "ChunkResult", "Kernel"]

#: The status of a case that ran; any other status is the case's one-line error.
OK = "ok"


@dataclass
class ChunkResult:
    """The results of the cases of one chunk, flattened in C order.

    Attributes
    ----------
    status : numpy.ndarray of object
        ``"ok"`` or the case's one-line error, per case.
    values : dict of str to numpy.ndarray
        Result name -> its value per case (float; NaN where the case failed or gave none).
    units : dict of str to str
        Result name -> its SI unit (``"1"`` for a number).
    """

    status: np.ndarray
    values: dict[str, np.ndarray] = field(default_factory=dict)
    units: dict[str, str] = field(default_factory=dict)

    @property
    def failed(self) -> int:
        """Number of cases that did not run."""
        return int(np.count_nonzero(self.status != OK))


class Kernel(Protocol):
    """Runs the cases of a chunk: input name -> its value per case, to their results."""

    def __call__(self, cases: dict[str, np.ndarray]) -> ChunkResult: ...
