"""Input checks shared by every public function.

Each check raises :class:`~tireshell.common.errors.ParameterError` naming the parameter, the
offending value and the valid range, so that a bad input never surfaces as a NumPy warning, a NaN
or a wrong number.  Each returns the value as a float array (or a Python float for the scalar
forms), so that a function checks and converts its inputs in one line.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .errors import ParameterError

__all__ = [
    "ParameterError",
    "as_float_array",
    "broadcast_checked",
    "check_deflection",
    "check_nonnegative",
    "check_positive",
    "check_range",
    "check_representable",
    "check_scalar_positive",
    "check_single",
    "reject_first",
    "scalar_or_array",
]


def reject_first(
    name: str,
    arr: NDArray[np.float64],
    bad: NDArray[np.bool_],
    valid: str | Callable[[int], str],
) -> None:
    """Raise for the first element of ``arr`` flagged ``bad``, naming its value and index.

    Parameters
    ----------
    name : str
        Parameter name, used in the error message.
    arr : ndarray
        The checked values, any unit.
    bad : ndarray of bool
        Which elements are invalid, the shape of ``arr``.
    valid : str or callable
        What the value must be; a callable is given the flat index of the first bad element
        (for a bound that differs from element to element) and called only on failure.

    Raises
    ------
    ParameterError
        If any element is flagged ``bad``: the first, with ``"element i"`` for an array.
    """
    if np.any(bad):
        i = int(np.flatnonzero(bad.ravel())[0])
        where = "" if arr.ndim == 0 else f"element {i}"
        text = valid if isinstance(valid, str) else valid(i)
        raise ParameterError(name, float(arr.ravel()[i]), text, where)


def scalar_or_array(x: NDArray[Any]) -> Any:
    """A 0-d result as a Python scalar, anything else unchanged (results follow their inputs).

    Parameters
    ----------
    x : ndarray
        A result array, any unit.

    Returns
    -------
    scalar or ndarray
        ``x.item()`` if ``x`` is 0-d, otherwise ``x`` itself (same unit as ``x``).
    """
    return x.item() if np.ndim(x) == 0 else x


def as_float_array(name: str, value: ArrayLike) -> NDArray[np.float64]:
    """Convert to a float array, rejecting non-numeric input and NaN or infinite values.

    Parameters
    ----------
    name : str
        Parameter name, used in the error message.
    value : array_like
        The value to convert, any unit.

    Returns
    -------
    ndarray
        ``value`` as a float array (same unit as ``value``).

    Raises
    ------
    ParameterError
        If ``value`` is not numeric or has a NaN or infinite element.
    """
    try:
        if value is None:  # NumPy would read None as NaN
            raise TypeError
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ParameterError(name, value, "a real number or an array of real numbers") from None
    reject_first(name, arr, ~np.isfinite(arr), "finite (not NaN or infinite)")
    return arr


def check_positive(name: str, value: ArrayLike) -> NDArray[np.float64]:
    """Return ``value`` as a float array after checking it is finite and > 0.

    Parameters
    ----------
    name : str
        Parameter name, used in the error message.
    value : array_like
        The value to check, any unit.

    Returns
    -------
    ndarray
        ``value`` as a float array (same unit as ``value``).

    Raises
    ------
    ParameterError
        If ``value`` is not numeric or has a NaN or infinite element, or an element <= 0.
    """
    arr = as_float_array(name, value)
    reject_first(name, arr, arr <= 0, "> 0")
    return arr


def check_nonnegative(name: str, value: ArrayLike) -> NDArray[np.float64]:
    """Return ``value`` as a float array after checking it is finite and >= 0.

    Parameters
    ----------
    name : str
        Parameter name, used in the error message.
    value : array_like
        The value to check, any unit.

    Returns
    -------
    ndarray
        ``value`` as a float array (same unit as ``value``).

    Raises
    ------
    ParameterError
        If ``value`` is not numeric or has a NaN or infinite element, or an element < 0.
    """
    arr = as_float_array(name, value)
    reject_first(name, arr, arr < 0, ">= 0")
    return arr


def check_range(
    name: str,
    value: ArrayLike,
    low: float,
    high: float,
    *,
    low_open: bool = False,
    high_open: bool = False,
) -> NDArray[np.float64]:
    """Return ``value`` as a float array after checking ``low <= value <= high``.

    ``low_open`` / ``high_open`` make the corresponding bound strict.

    Parameters
    ----------
    name : str
        Parameter name, used in the error message.
    value : array_like
        The value to check, in the unit of the bounds.
    low, high : float
        Lower and upper bounds, in the unit of ``value``.
    low_open, high_open : bool
        If True, the lower (upper) bound itself is excluded.

    Returns
    -------
    ndarray
        ``value`` as a float array (same unit as ``value``).

    Raises
    ------
    ParameterError
        If ``value`` is not numeric or has a NaN or infinite element, or an element out of range.
    """
    arr = as_float_array(name, value)
    below = arr <= low if low_open else arr < low
    above = arr >= high if high_open else arr > high
    left = "(" if low_open else "["
    right = ")" if high_open else "]"
    reject_first(name, arr, below | above, f"in {left}{low:g}, {high:g}{right}")
    return arr


def check_scalar_positive(name: str, value: float) -> float:
    """Scalar version of :func:`check_positive` returning a Python float.

    Parameters
    ----------
    name : str
        Parameter name, used in the error message.
    value : float
        The value to check, any unit.

    Returns
    -------
    float
        ``value`` as a Python float (same unit as ``value``).

    Raises
    ------
    ParameterError
        If ``value`` is not a single finite number, or is <= 0.
    """
    return check_single(name, value, check_positive(name, value))


def check_single(
    name: str, value: object, arr: NDArray[np.float64], valid: str = "a single number, not an array"
) -> float:
    """The checked ``arr`` as a Python float, refusing an array (of any shape, even empty).

    Parameters
    ----------
    name : str
        Parameter name, used in the error message.
    value : object
        The value as given (for the message).
    arr : ndarray
        ``value`` as a checked float array, any unit.
    valid : str, optional
        What the value must be, for the message.

    Returns
    -------
    float
        ``arr`` as a Python float (same unit as ``value``).

    Raises
    ------
    ParameterError
        If ``arr`` is not 0-dimensional.
    """
    if arr.ndim != 0:
        raise ParameterError(name, value, valid)
    return float(arr)


def check_representable(
    what: str,
    result: NDArray[np.float64],
    inputs: Mapping[str, ArrayLike],
    underflow: NDArray[np.bool_] | None = None,
) -> NDArray[np.float64]:
    """Refuse a result of finite inputs that overflowed (or, where flagged, underflowed).

    Parameters
    ----------
    what : str
        The result, for the message (``"K = 12 (k/E)(a/h)^3"``).
    result : ndarray
        The computed result, any unit.
    inputs : mapping
        The inputs by parameter name, each broadcastable to ``result`` (any unit each); the
        error names them all and their values at the first bad element.
    underflow : ndarray of bool, optional
        Which elements lost their value to underflow (the caller knows the exact result is
        not 0); none by default.

    Returns
    -------
    ndarray
        ``result`` itself.

    Raises
    ------
    ParameterError
        If an element of ``result`` is not finite or is flagged in ``underflow``.
    """
    over = ~np.isfinite(result)
    bad = over if underflow is None else over | underflow
    if np.any(bad):
        i = int(np.flatnonzero(bad.ravel())[0])
        values = ", ".join(
            f"{float(np.broadcast_to(v, result.shape).ravel()[i]):g}" for v in inputs.values()
        )
        fin = np.finfo(float)
        how = (
            f"overflows (> {fin.max:.3g})" if over.ravel()[i] else f"underflows (< {fin.tiny:.3g})"
        )
        raise ParameterError(
            ", ".join(inputs),
            values,
            f"such that {what} is a float: it {how}",
            "" if result.ndim == 0 else f"element {i}",
        )
    return result


def check_deflection(name: str, deflection: ArrayLike, radius: ArrayLike) -> NDArray[np.float64]:
    """Check ``0 <= deflection < radius`` element-wise (broadcasting with ``radius``).

    Parameters
    ----------
    name : str
        Parameter name, used in the error message.
    deflection : array_like
        Tire deflection ``H`` [m].
    radius : array_like
        Band radius ``a`` [m], broadcast against ``deflection``.

    Returns
    -------
    ndarray
        ``deflection`` as a float array [m] (its own shape, not broadcast).

    Raises
    ------
    ParameterError
        If ``deflection`` is not finite, is negative, is not below ``radius`` or has a shape
        that does not broadcast with it.
    """
    h = check_nonnegative(name, deflection)
    a, wide = broadcast_checked(radius=radius, **{name: h})
    reject_first(name, wide, wide >= a, lambda i: f"in [0, radius) = [0, {float(a.ravel()[i]):g})")
    return h


def broadcast_checked(**arrays: ArrayLike) -> tuple[NDArray[np.float64], ...]:
    """Broadcast checked arrays against each other, naming the one whose shape does not fit.

    Parameters
    ----------
    **arrays : ndarray
        The checked inputs by parameter name, in the order of the function's signature (any
        unit each).

    Returns
    -------
    tuple of ndarray
        Writable float copies of the inputs, all of the common shape, in the order given.

    Raises
    ------
    ParameterError
        If some input's shape does not broadcast with those before it: names that input, its
        shape and the shape it must fit.

    Examples
    --------
    >>> [x.shape for x in broadcast_checked(a=np.zeros(3), b=np.float64(1.0))]
    [(3,), (3,)]
    """
    shape: tuple[int, ...] = ()
    seen: list[str] = []
    for name, arr in arrays.items():
        try:
            shape = np.broadcast_shapes(shape, np.shape(arr))
        except ValueError:
            raise ParameterError(
                name,
                f"shape {np.shape(arr)}",
                f"a shape that broadcasts with {', '.join(seen)} (shape {shape})",
            ) from None
        seen.append(name)
    return tuple(np.array(np.broadcast_to(arr, shape), dtype=float) for arr in arrays.values())
