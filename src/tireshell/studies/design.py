"""The design of a study: a grid of inputs, random draws, and its split into chunks.

A :class:`Design` is plain data: each grid :class:`Axis` is a dimension of the result (its
values in SI, or text for a choice), and an optional :class:`Sample` adds a ``sample``
dimension of ``n`` draws of the :class:`Draw` inputs (uniform or normal, by Latin hypercube or
plain random sampling).  :class:`Chunking` splits the result into blocks of neighbouring cases:
each block is one task of the study and one chunk of every stored array, so that no two tasks
ever write to the same chunk.

References
----------
.. [1] M. D. McKay, R. J. Beckman, W. J. Conover, "A comparison of three methods for selecting
   values of input variables in the analysis of output from a computer code",
   Technometrics 21 (1979) 239-245 (Latin hypercube sampling).
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..common.errors import ParameterError

__all__ = [
    "DISTRIBUTIONS",
    "MAX_CASES",
    "SAMPLE_DIM",
    "SAMPLING_METHODS",
    "Axis",
    "Chunking",
    "Design",
    "Draw",
    "Sample",
    "chunk_shape",
]

#: The largest study, in cases (grid points times draws).
MAX_CASES = 100_000_000
#: The name of the dimension of the random draws.
SAMPLE_DIM = "sample"
#: Distributions of a draw -> the meaning of its two parameters.
DISTRIBUTIONS = {"uniform": "lower and upper bounds", "normal": "mean and standard deviation"}
#: How the draws are placed: Latin hypercube (stratified) or independent random numbers.
SAMPLING_METHODS = ("lhs", "random")


@dataclass(frozen=True)
class Axis:
    """A dimension of the grid: one input and its values.

    Attributes
    ----------
    name : str
        The coordinate's name (the option without ``--``, ``-`` as ``_``).
    option : str
        The command-line option it sets (``"--deflection"``).
    values : numpy.ndarray
        The values: floats in SI, integers, booleans (a flag given or not) or text.
    units : str
        The SI unit of the values (``"m"``), ``"1"`` for a number, ``""`` for text.
    """

    name: str
    option: str
    values: np.ndarray
    units: str


@dataclass(frozen=True)
class Draw:
    """A random input: one value per member of the sample.

    Attributes
    ----------
    name, option, units : str
        As for :class:`Axis`.
    distribution : str
        A key of :data:`DISTRIBUTIONS`.
    parameters : (float, float)
        Its parameters in SI: the bounds (uniform) or the mean and standard deviation (normal).
    """

    name: str
    option: str
    distribution: str
    parameters: tuple[float, float]
    units: str


@dataclass(frozen=True)
class Sample:
    """``n`` random draws of some inputs, reproducible from ``seed``.

    Attributes
    ----------
    n : int
        Number of draws.
    seed : int
        Seed of NumPy's default generator.
    method : str
        ``"lhs"`` (Latin hypercube [1]_, one draw in each of ``n`` equal-probability strata of
        every input) or ``"random"``.
    draws : tuple of Draw
        The inputs drawn.
    """

    n: int
    seed: int
    method: str
    draws: tuple[Draw, ...]

    def values(self) -> dict[str, np.ndarray]:
        """The draws of every input, in SI.

        Returns
        -------
        dict of str to numpy.ndarray
            Draw name -> its ``n`` values.

        Examples
        --------
        >>> d = Draw("thickness", "--thickness", "uniform", (0.007, 0.008), "m")
        >>> x = Sample(4, 1, "lhs", (d,)).values()["thickness"]
        >>> sorted(int((v - 0.007) / 0.00025) for v in x)  # one in each quarter
        [0, 1, 2, 3]
        """
        from scipy.special import ndtri
        from scipy.stats import qmc

        rng = np.random.default_rng(self.seed)
        d = len(self.draws)
        if self.method == "lhs":
            u = qmc.LatinHypercube(d=d, rng=rng).random(self.n)
        else:
            u = rng.random((self.n, d))
        out: dict[str, np.ndarray] = {}
        for j, draw in enumerate(self.draws):
            p, q = draw.parameters
            if draw.distribution == "uniform":
                out[draw.name] = p + u[:, j] * (q - p)
            else:
                out[draw.name] = p + q * ndtri(u[:, j])
        return out


def chunk_shape(shape: Sequence[int], target: int) -> tuple[int, ...]:
    """A chunk of about ``target`` cases that spans the trailing dimensions whole.

    Parameters
    ----------
    shape : sequence of int
        The result's shape.
    target : int
        The wanted number of cases per chunk (>= 1).

    Returns
    -------
    tuple of int
        The chunk's shape: trailing dimensions whole while they fit, then a part of the next,
        then 1.

    Examples
    --------
    >>> chunk_shape((7, 2, 5), 4)
    (1, 1, 4)
    >>> chunk_shape((7, 2, 5), 23)
    (2, 2, 5)
    """
    chunks = [1] * len(shape)
    room = max(int(target), 1)
    for d in reversed(range(len(shape))):
        chunks[d] = max(1, min(int(shape[d]), room))
        if chunks[d] < shape[d]:
            break
        room //= max(int(shape[d]), 1)
    return tuple(chunks)


@dataclass(frozen=True)
class Chunking:
    """The blocks of a result of ``shape`` in chunks of ``chunks``.

    Attributes
    ----------
    shape, chunks : tuple of int
        The result's and a block's shape (the last block of a dimension may be shorter).
    """

    shape: tuple[int, ...]
    chunks: tuple[int, ...]

    @property
    def blocks(self) -> tuple[int, ...]:
        """Number of blocks along each dimension."""
        return tuple(-(-s // c) for s, c in zip(self.shape, self.chunks, strict=True))

    @property
    def count(self) -> int:
        """Number of blocks."""
        return math.prod(self.blocks)

    def region(self, index: int) -> tuple[slice, ...]:
        """The cases of block ``index`` (blocks in C order).

        Parameters
        ----------
        index : int
            The block, 0 to ``count - 1``.

        Returns
        -------
        tuple of slice
            One slice per dimension.

        Examples
        --------
        >>> Chunking((3, 5), (1, 4)).region(1)
        (slice(0, 1, None), slice(4, 5, None))
        """
        where = np.unravel_index(index, self.blocks)
        return tuple(
            slice(int(b) * c, min((int(b) + 1) * c, s))
            for b, c, s in zip(where, self.chunks, self.shape, strict=True)
        )

    def block_shape(self, index: int) -> tuple[int, ...]:
        """The shape of block ``index`` (a last block of a dimension may be shorter).

        Parameters
        ----------
        index : int
            The block, 0 to ``count - 1``.

        Returns
        -------
        tuple of int
            Its length along each dimension.

        Examples
        --------
        >>> Chunking((3, 5), (1, 4)).block_shape(1)
        (1, 1)
        """
        return tuple(s.stop - s.start for s in self.region(index))


@dataclass(frozen=True)
class Design:
    """The cases of a study: the grid's axes (in order), then the sample's draws.

    Attributes
    ----------
    axes : tuple of Axis
        The grid's dimensions, outermost first.
    sample : Sample or None
        The random draws, a last dimension ``sample``.
    """

    axes: tuple[Axis, ...]
    sample: Sample | None = None
    _draws: dict[str, np.ndarray] = field(default_factory=dict, compare=False, repr=False)

    def __post_init__(self) -> None:
        size = math.prod(self.shape)
        if size > MAX_CASES:
            raise ParameterError(
                "grid", f"{' x '.join(map(str, self.shape))} = {size} cases", f"<= {MAX_CASES}"
            )
        if self.sample is not None:
            self._draws.update(self.sample.values())

    @property
    def dims(self) -> tuple[str, ...]:
        """The names of the dimensions."""
        names = tuple(a.name for a in self.axes)
        return names if self.sample is None else (*names, SAMPLE_DIM)

    @property
    def shape(self) -> tuple[int, ...]:
        """The number of values along each dimension."""
        sizes = tuple(len(a.values) for a in self.axes)
        return sizes if self.sample is None else (*sizes, self.sample.n)

    @property
    def size(self) -> int:
        """The number of cases."""
        return math.prod(self.shape)

    @property
    def options(self) -> dict[str, str]:
        """Input name -> its option, for every input that varies."""
        inputs: list[Axis | Draw] = [*self.axes]
        if self.sample is not None:
            inputs += self.sample.draws
        return {i.name: i.option for i in inputs}

    def coordinates(self) -> Iterator[tuple[str, tuple[str, ...], np.ndarray, str]]:
        """The coordinates of the result: name, dimensions, values and unit.

        Yields
        ------
        (str, tuple of str, numpy.ndarray, str)
            Each axis on its own dimension; then the draw numbers ``sample`` and each drawn
            input on the ``sample`` dimension.
        """
        for axis in self.axes:
            yield axis.name, (axis.name,), axis.values, axis.units
        if self.sample is not None:
            yield SAMPLE_DIM, (SAMPLE_DIM,), np.arange(self.sample.n), ""
            for draw in self.sample.draws:
                yield draw.name, (SAMPLE_DIM,), self._draws[draw.name], draw.units

    def cases(self, region: tuple[slice, ...]) -> dict[str, np.ndarray]:
        """The inputs of the cases in ``region``, flattened in C order.

        Parameters
        ----------
        region : tuple of slice
            One slice per dimension (a block of :class:`Chunking`).

        Returns
        -------
        dict of str to numpy.ndarray
            Input name -> its value in each case of the block.

        Examples
        --------
        >>> x = Axis("K", "--K", np.array([1.0, 2.0]), "1")
        >>> s = Axis("surface", "--surface", np.array(["flat", "drum"]), "")
        >>> Design((x, s)).cases((slice(0, 2), slice(1, 2)))["K"].tolist()
        [1.0, 2.0]
        """
        grids = np.meshgrid(*(np.arange(r.start, r.stop) for r in region), indexing="ij")
        out: dict[str, Any] = {
            a.name: a.values[g.ravel()] for a, g in zip(self.axes, grids, strict=False)
        }
        if self.sample is not None:
            members = grids[-1].ravel()
            for draw in self.sample.draws:
                out[draw.name] = self._draws[draw.name][members]
        return out
