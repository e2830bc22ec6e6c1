"""A prescribed axle motion from a CSV file: columns ``time [unit]`` and ``height [unit]``."""

from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..common.errors import ParameterError
from .tables import read_table_lines

__all__ = ["AxleMotion", "read_axle_motion"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class AxleMotion:
    """The axle's height in time, up from where it starts; linear between the rows.

    Attributes
    ----------
    time : ndarray
        Times [s], increasing, from 0.
    height : ndarray
        The axle's height above its start [m] at those times; held after the last.
    source : str
        Where it was read from.
    """

    time: FloatArray
    height: FloatArray
    source: str = ""

    def deflection(self, start: float) -> Callable[[float], float]:
        """The tire's deflection in time, ``H(t) = start - height(t)`` [m].

        Parameters
        ----------
        start : float
            The deflection with the axle at height 0 [m].

        Returns
        -------
        callable
            ``H(t)`` for ``t`` [s].

        Examples
        --------
        >>> motion = AxleMotion(np.array([0.0, 1.0]), np.array([0.0, 0.01]))
        >>> round(motion.deflection(0.025)(0.5), 6)
        0.02
        """
        time, height = self.time, self.height
        return lambda t: float(start - np.interp(t, time, height))

    def info(self) -> dict[str, Any]:
        """What a report says of it.

        Returns
        -------
        dict
            ``file``, ``rows``, ``duration_s`` and the height range [m].
        """
        return {
            "file": self.source,
            "rows": int(self.time.size),
            "duration_s": float(self.time[-1]),
            "min_height_m": float(self.height.min()),
            "max_height_m": float(self.height.max()),
        }


def read_axle_motion(path: str | os.PathLike[str]) -> AxleMotion:
    """An :class:`AxleMotion` from a CSV with units in its header.

    Parameters
    ----------
    path : path-like
        CSV with columns ``time [unit]`` (from 0, increasing) and ``height [unit]`` (the
        axle up from its start).

    Returns
    -------
    AxleMotion

    Raises
    ------
    ParameterError
        For a missing file or column, a bad unit or cell (named with its line), fewer than
        two rows, or times that do not start at 0 or do not increase.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "axle.csv"
    >>> _ = p.write_text("time [ms],height [mm]\\n0,0\\n10,5\\n")
    >>> read_axle_motion(p).info()["max_height_m"]
    0.005
    """
    columns, lines = read_table_lines(path, {"time": "time", "height": "length"})
    time, height = columns["time"], columns["height"]
    name = "--axle-motion"
    if time.size < 2:
        raise ParameterError(name, str(path), "a table of at least two rows")
    if time[0] != 0.0:
        raise ParameterError(name, str(path), f"times from 0 (line {lines[0]} has {time[0]:g} s)")
    falling = np.flatnonzero(np.diff(time) <= 0.0)
    if falling.size:
        line = lines[falling[0] + 1]
        raise ParameterError(name, str(path), f"increasing times (line {line} does not)")
    return AxleMotion(time, height, str(path))
