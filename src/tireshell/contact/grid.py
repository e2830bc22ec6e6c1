"""The periodic grid of the discretised solvers and runs of nodes on it."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..common.errors import ParameterError

__all__ = ["COARSEST", "DEFAULT_NODES", "MAX_NODES", "check_nodes", "grid", "runs", "wrapped"]

FloatArray = NDArray[np.float64]

DEFAULT_NODES = 4096
#: Largest grid: beyond it the rounding of the gap, amplified by the fourth difference,
#: exceeds the distributed pressure inside a patch.
MAX_NODES = 65536
#: Coarsest grid of the coarse-to-fine solution (solved densely by NNLS).
COARSEST = 256


def check_nodes(nodes: object) -> int:
    """Validate a grid size: from 64 to :data:`MAX_NODES`, halving to an even ``m <= 256``.

    The coarse-to-fine solution halves the grid down to :data:`COARSEST` nodes or fewer, so
    halving the size while it exceeds 256 must end on an even number: the sizes ``m 2^k`` with
    ``k >= 1`` and ``m <= 128``.

    Parameters
    ----------
    nodes : int
        Number of grid points.

    Returns
    -------
    int
        ``nodes``.

    Examples
    --------
    >>> check_nodes(4096)
    4096
    """
    valid = f"an integer m 2^k with k >= 1 and m <= 128, from 64 to {MAX_NODES} (e.g. 4096)"
    if isinstance(nodes, bool) or not isinstance(nodes, int | np.integer):
        raise ParameterError("nodes", nodes, valid)
    if not 64 <= nodes <= MAX_NODES:
        raise ParameterError("nodes", nodes, valid)
    m = int(nodes)
    while m > COARSEST and m % 2 == 0:
        m //= 2
    if m > COARSEST or m % 2:
        raise ParameterError("nodes", nodes, valid)
    return int(nodes)


def grid(nodes: int) -> FloatArray:
    """Uniform periodic grid ``theta_j = 2 pi j/N`` mapped to ``(-pi, pi]`` (node 0 at 0) [rad].

    Parameters
    ----------
    nodes : int
        Number of points ``N``.

    Returns
    -------
    ndarray
        The angles [rad].

    Examples
    --------
    >>> grid(4).tolist()
    [0.0, 1.5707963267948966, 3.141592653589793, -1.5707963267948966]
    """
    j = np.arange(nodes)
    # signed node numbers, so that theta_(N-j) = -theta_j exactly: a problem symmetric about
    # theta = 0 gives the solver exactly symmetric data
    signed = np.where(2 * j > nodes, j - nodes, j)
    return 2.0 * np.pi * signed / nodes


def runs(mask: NDArray[np.bool_]) -> list[NDArray[np.intp]]:
    """Index runs where ``mask`` is true on a periodic grid (a run may wrap round).

    Parameters
    ----------
    mask : ndarray of bool
        One flag a node.

    Returns
    -------
    list of ndarray
        The indices of each run, in grid order from its first node.

    Examples
    --------
    >>> [r.tolist() for r in runs(np.array([True, False, True, True]))]
    [[2, 3, 0]]
    """
    n = mask.size
    if not mask.any():
        return []
    if mask.all():
        return [np.arange(n)]
    first_gap = int(np.flatnonzero(~mask)[0])
    order = (np.arange(n) + first_gap) % n  # start the scan on a gap, so no run wraps
    m = mask[order]
    edges = np.flatnonzero(np.diff(np.concatenate(([0], m.astype(np.int8), [0]))))
    return [order[s:e] for s, e in zip(edges[::2], edges[1::2], strict=True)]


def wrapped(angle: FloatArray | float) -> FloatArray:
    """Angles mapped to ``(-pi, pi]`` [rad].

    Parameters
    ----------
    angle : array_like
        Angles [rad].

    Returns
    -------
    ndarray
        The same directions in ``(-pi, pi]`` [rad].

    Examples
    --------
    >>> round(float(wrapped(1.5 * np.pi)), 12)
    -1.570796326795
    """
    return np.angle(np.exp(1j * np.asarray(angle, dtype=float)))
