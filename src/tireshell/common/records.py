"""Plain data for JSON: results turn themselves into dicts of SI numbers with these helpers.

Keys carry their unit as a suffix (``patch_length_m``, ``load_N``, ``pressure_Pa``); numbers
are Python floats, never NumPy scalars, and a negative zero is written as zero.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

__all__ = ["first_non_finite", "plain"]


def plain(value: Any) -> Any:
    """``value`` with NumPy numbers and arrays turned into Python ones, ``-0.0`` into ``0.0``.

    Mappings become dicts with string keys; arrays, lists and tuples become lists; anything
    else that is not a number is returned unchanged.

    Parameters
    ----------
    value : object
        A number, array, string or a nested mapping or sequence of them (SI units).

    Returns
    -------
    object
        The same data built from Python ``dict``, ``list``, ``str``, ``bool``, ``int`` and
        ``float`` (units unchanged).

    Examples
    --------
    >>> plain({"x_m": np.float64(-0.0), "v": np.array([1.0, 2.0]), "ok": np.bool_(True)})
    {'x_m': 0.0, 'v': [1.0, 2.0], 'ok': True}
    >>> plain(np.array(2.5))  # a 0-d array is a number
    2.5
    """
    if isinstance(value, Mapping):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, np.ndarray):
        return plain(value.item()) if value.ndim == 0 else [plain(v) for v in value.tolist()]
    if isinstance(value, str):
        return value
    if isinstance(value, Sequence):
        return [plain(v) for v in value]
    if isinstance(value, bool | np.bool_):
        return bool(value)
    if isinstance(value, int | np.integer):
        return int(value)
    if isinstance(value, float | np.floating):
        return float(value) + 0.0  # "+ 0.0" turns -0.0 into 0.0
    return value


def first_non_finite(value: Any, key: str = "") -> str | None:
    """Key of the first NaN or infinite number in a nested payload (None if all are finite).

    Parameters
    ----------
    value : object
        A nested payload of mappings, lists, tuples and numbers.
    key : str
        Key reported for a non-finite ``value`` that is not inside a mapping.

    Returns
    -------
    str or None
        The key of the innermost mapping entry holding the first NaN or infinite float, or
        None if all are finite.

    Examples
    --------
    >>> first_non_finite({"a": 1.0, "b": [2.0, float("nan")]})
    'b'
    """
    if isinstance(value, float) and not math.isfinite(value):
        return key
    if isinstance(value, Mapping):
        found = (first_non_finite(v, str(k)) for k, v in value.items())
    elif isinstance(value, list | tuple):
        found = (first_non_finite(v, key) for v in value)
    else:
        return None
    return next((f for f in found if f is not None), None)
