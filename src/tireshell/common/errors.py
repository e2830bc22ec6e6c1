"""The one error type for bad input.

Every check in tireshell raises :class:`ParameterError`, naming the parameter, the offending
value and the valid range, so that bad input never surfaces as a NumPy warning, a NaN or a wrong
number.  The command line maps the parameter to the option that set it (:meth:`renamed`).
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["ParameterError"]


class ParameterError(ValueError):
    """A parameter is outside its valid range; the message names it, its value and the range.

    Parameters
    ----------
    name : str
        The parameter, as the function that checked it calls it (``"deflection"``).
    value : object
        The value given (arrays are described by their shape).
    valid : str
        What the value must be (``"> 0"``, ``"in [0, 1)"``).
    where : str, optional
        Where in the parameter the bad value sits (``"element 3"``, ``"line 7"``).

    Examples
    --------
    >>> str(ParameterError("radius", -1.0, "> 0"))
    'radius = -1.0 is invalid: must be > 0'
    >>> str(ParameterError("radius", -1.0, "> 0").renamed("--radius"))
    '--radius = -1.0 is invalid: must be > 0'
    """

    def __init__(self, name: str, value: Any, valid: str, where: str = "") -> None:
        self.name = name
        self.value = value
        self.valid = valid
        self.where = where
        label = f"{name} ({where})" if where else name
        super().__init__(f"{label} = {describe(value)} is invalid: must be {valid}")

    def renamed(self, name: str) -> ParameterError:
        """The same error for a parameter called ``name`` (e.g. the command-line option).

        Parameters
        ----------
        name : str
            The new name of the parameter (``"--radius"``).

        Returns
        -------
        ParameterError
            A new error with this name and the same value, valid range and location.
        """
        return ParameterError(name, self.value, self.valid, self.where)


def describe(value: Any) -> str:
    """Short text for a value in an error message: a scalar's repr, an array's shape.

    Examples
    --------
    >>> describe(np.zeros((2, 3)))
    'array of shape (2, 3)'
    """
    if isinstance(value, str):
        return repr(value)
    try:
        arr = np.asarray(value)
    except Exception:
        return repr(value)
    if arr.ndim == 0:
        return repr(arr.item())
    return f"array of shape {arr.shape}"
