"""Measured road profiles from CSV files (columns ``x [unit]`` and ``elevation [unit]``)."""

from __future__ import annotations

import os

from ..contact.surfaces import Profile
from .tables import read_table

__all__ = ["read_profile"]


def read_profile(path: str | os.PathLike[str]) -> Profile:
    """A :class:`~tireshell.contact.surfaces.Profile` from a CSV with units in its header.

    Parameters
    ----------
    path : path-like
        CSV with columns ``x [unit]`` (along the road, from below the axle, increasing) and
        ``elevation [unit]`` (above the level road).

    Returns
    -------
    Profile

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "road.csv"
    >>> _ = p.write_text("x [mm],elevation [mm]\\n-400,0\\n400,2\\n")
    >>> read_profile(p)
    Profile(2 points, x in [-0.4, 0.4] m)
    """
    cols = read_table(path, {"x": "length", "elevation": "length"})
    return Profile(cols["x"], cols["elevation"])
