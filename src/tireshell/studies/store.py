"""Where a study's results go: a Zarr store written chunk by chunk, or memory.

The Zarr store holds the result as xarray reads it (``xarray.open_zarr``): the coordinates, a
``status`` variable and one variable per numeric result, each chunked as the study's tasks are.
Its ``progress/done`` array records, per chunk, that all of the chunk's variables were written
(``1 +`` its failed cases); it is written last, so a chunk cut short by an interruption or a
killed process is not marked and runs again on ``--resume``.  A result that a chunk gives first
becomes a new variable, NaN where earlier chunks gave none.  The study's description is kept in
the attributes and a resumed store must hold the same study.

A netCDF file (``.nc``) is written from a finished Zarr store kept beside it while the study
runs (``OUTPUT.partial.zarr``), to a temporary file renamed at the end.
"""

from __future__ import annotations

import json
import os
import shutil
import warnings
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np

from ..common.errors import ParameterError
from .design import Chunking, Design
from .results import ChunkResult

__all__ = [
    "STUDY_ATTRIBUTE",
    "MemoryStore",
    "Store",
    "ZarrStore",
    "holds_study",
    "open_study",
    "partial_store",
    "write_netcdf",
]

#: The attribute of the result that holds the study's description (JSON).
STUDY_ATTRIBUTE = "tireshell_study"
_PROGRESS = "progress"
#: Done marks per chunk of their array (one file each: a study of 10^6 chunks reads 977).
_MARKS_PER_CHUNK = 1024
_DONE = "done"


@contextmanager
def _quiet() -> Iterator[None]:
    """Silence Zarr's notes on its formats (text arrays, metadata) that are no use to a user."""
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", module=r"zarr\.")
        warnings.filterwarnings("ignore", message=r".*(Zarr|zarr|Consolidated).*")
        yield


def _text(values: np.ndarray) -> np.ndarray:
    """Text as NumPy's variable-length strings, as Zarr stores and reads them back."""
    values = np.asarray(values)
    return values.astype(np.dtypes.StringDType()) if values.dtype.kind in "OUT" else values


def _version() -> str:
    """The installed tireshell's version (the package's root imports every layer)."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("tireshell")
    except PackageNotFoundError:  # pragma: no cover - run from a source tree not installed
        return "unknown"


def holds_study(held: str, description: Mapping[str, Any]) -> bool:
    """Whether a result's ``tireshell_study`` attribute (JSON) describes this study.

    Parameters
    ----------
    held : str
        The attribute's text.
    description : mapping
        The study as given.

    Returns
    -------
    bool
        True if they are the same study.

    Examples
    --------
    >>> holds_study('{"command": "patch"}', {"command": "patch"})
    True
    """
    try:
        return bool(json.loads(held) == json.loads(json.dumps(dict(description), sort_keys=True)))
    except ValueError:
        return False


class Store:
    """Where a study's results go: what :class:`MemoryStore` and :class:`ZarrStore` share.

    Parameters
    ----------
    design : Design
        The cases.
    chunking : Chunking
        Its blocks.
    description : mapping
        The study as given (kept in the attributes).
    """

    def __init__(self, design: Design, chunking: Chunking, description: Mapping[str, Any]):
        self.design = design
        self.chunking = chunking
        self.description = dict(description)

    def done(self) -> dict[int, int]:
        """The chunks written in full before, with their failed cases.

        Returns
        -------
        dict of int to int
            Chunk -> the number of its failed cases.
        """
        raise NotImplementedError

    def write(self, index: int, result: ChunkResult) -> None:
        """Write the results of chunk ``index``, then mark it done.

        Parameters
        ----------
        index : int
            The chunk.
        result : ChunkResult
            Its results.
        """
        raise NotImplementedError

    def consolidate(self) -> None:
        """Make what was written readable at once; called when a run ends, finished or not."""

    def dataset(self) -> Any:
        """The result.

        Returns
        -------
        xarray.Dataset
            Coordinates, ``status`` and one variable per result, each with its ``units``.
        """
        raise NotImplementedError

    def _place(self, index: int) -> tuple[tuple[slice, ...], tuple[int, ...]]:
        """Chunk ``index``'s region of the result and its shape."""
        return self.chunking.region(index), self.chunking.block_shape(index)

    def _attributes(self) -> dict[str, Any]:
        return {
            STUDY_ATTRIBUTE: json.dumps(self.description, sort_keys=True),
            "command": str(self.description.get("command", "")),
            "tireshell_version": _version(),
        }


class MemoryStore(Store):
    """A study's result kept in memory (a study without an output file); made as a
    :class:`Store` is."""

    def __init__(self, design: Design, chunking: Chunking, description: Mapping[str, Any]):
        super().__init__(design, chunking, description)
        self.status = np.full(design.shape, "", dtype=object)
        self.values: dict[str, np.ndarray] = {}
        self.units: dict[str, str] = {}
        self.failed = 0

    def done(self) -> dict[int, int]:  # a memory store is never resumed
        return {}

    def write(self, index: int, result: ChunkResult) -> None:
        region, block = self._place(index)
        for name, values in result.values.items():
            if name not in self.values:
                self.values[name] = np.full(self.design.shape, np.nan)
                self.units[name] = result.units.get(name, "1")
            self.values[name][region] = values.reshape(block)
        self.status[region] = result.status.reshape(block)

    def dataset(self) -> Any:
        """The result as an ``xarray.Dataset``.

        Returns
        -------
        xarray.Dataset
            Coordinates, ``status`` and one variable per result, each with its ``units``.
        """
        import xarray as xr

        dims = self.design.dims
        data = {"status": (dims, _text(self.status), {"description": _STATUS_TEXT})}
        for name, values in self.values.items():
            data[name] = (dims, values, {"units": self.units[name]})
        coords = {n: (d, _text(v), _units(u)) for n, d, v, u in self.design.coordinates()}
        return xr.Dataset(data, coords=coords, attrs=self._attributes())


_STATUS_TEXT = "ok, or the one-line error of the case (its numbers are NaN); empty: not run"


def _units(unit: str) -> dict[str, str]:
    return {"units": unit} if unit else {}


class ZarrStore(Store):
    """A study's result in a Zarr store, written chunk by chunk and resumable.

    Use :meth:`create` or :meth:`reopen`.
    """

    def __init__(
        self, path: Path, design: Design, chunking: Chunking, description: Mapping[str, Any]
    ):
        super().__init__(design, chunking, description)
        self.path = Path(path)
        self._group: Any = None
        self._handles: dict[str, Any] | None = None

    @classmethod
    def create(
        cls, path: Path, design: Design, chunking: Chunking, description: Mapping[str, Any]
    ) -> ZarrStore:
        """A new, empty store at ``path`` (which must not exist).

        Parameters
        ----------
        path : pathlib.Path
            The store (a folder ending in ``.zarr``).
        design : Design
            The cases.
        chunking : Chunking
            Its blocks: the chunks of every array.
        description : mapping
            The study as given; a resumed store must hold the same.

        Returns
        -------
        ZarrStore
            The store, its ``status`` empty and no chunk done.

        Raises
        ------
        ParameterError
            Naming ``output`` if the store cannot be written there.
        """
        store = cls(path, design, chunking, description)
        coords = {n: (d, _text(v), _units(u)) for n, d, v, u in design.coordinates()}
        try:
            store._lay_out(coords)
        except (OSError, ValueError) as exc:
            shutil.rmtree(path, ignore_errors=True)
            reason = getattr(exc, "strerror", None) or str(exc)
            raise ParameterError(
                "output", str(path), f"a store that can be written ({reason})"
            ) from None
        return store

    def _lay_out(self, coords: dict[str, Any]) -> None:
        """Write the coordinates, the empty ``status`` and the done marks."""
        import xarray as xr
        import zarr

        path, design, chunking = self.path, self.design, self.chunking
        with _quiet():
            xr.Dataset(coords=coords, attrs=self._attributes()).to_zarr(
                path, mode="w-", consolidated=False
            )
            group = zarr.open_group(path, mode="r+", use_consolidated=False)
            group.create_array(
                "status",
                shape=design.shape,
                chunks=chunking.chunks,
                dtype=str,
                fill_value="",
                dimension_names=design.dims,
                attributes={"description": _STATUS_TEXT},
            )
            group.create_group(_PROGRESS).create_array(  # a mark rewrites its chunk, atomically
                _DONE,
                shape=(chunking.count,),
                chunks=(min(chunking.count, _MARKS_PER_CHUNK),),
                dtype="int64",
                fill_value=0,
            )

    @classmethod
    def reopen(
        cls, path: Path, design: Design, chunking: Chunking, description: Mapping[str, Any]
    ) -> ZarrStore:
        """The store of an interrupted run of the same study, to resume.

        Parameters
        ----------
        path, design, chunking, description
            As for :meth:`create`.

        Returns
        -------
        ZarrStore
            The store, with the chunks done so far.

        Raises
        ------
        ParameterError
            Naming ``output`` if ``path`` is not a store of tireshell or holds another study.
        """
        import zarr

        store = cls(path, design, chunking, description)
        try:
            with _quiet():
                group = zarr.open_group(path, mode="r+", use_consolidated=False)
                held = str(group.attrs[STUDY_ATTRIBUTE])
                group[f"{_PROGRESS}/{_DONE}"]
        except Exception:
            raise ParameterError(
                "output", str(path), "a store written by tireshell sweep, to resume"
            ) from None
        if not holds_study(held, description):
            raise ParameterError(
                "output",
                str(path),
                "a store of the same study to resume (this one holds another: remove it, or "
                "name another output)",
            )
        if str(group.attrs.get("tireshell_version", "")) != _version():
            raise ParameterError(
                "output",
                str(path),
                f"a store written by this tireshell ({_version()}), not "
                f"{group.attrs.get('tireshell_version', 'another')}: remove it, or run that one",
            )
        if not _same_coordinates(group, design):
            raise ParameterError(
                "output",
                str(path),
                "a store of the same cases (its coordinates differ: the draws of another SciPy?)",
            )
        if tuple(getattr(group["status"], "chunks", ())) != tuple(chunking.chunks):
            raise ParameterError(
                "output",
                str(path),
                "a store chunked as this version of tireshell chunks the study (remove it)",
            )
        store._group = group
        return store

    @property
    def group(self) -> Any:
        """The open Zarr group."""
        if self._group is None:
            import zarr

            with _quiet():
                self._group = zarr.open_group(self.path, mode="r+", use_consolidated=False)
        return self._group

    def done(self) -> dict[int, int]:
        with _quiet():
            marks = np.asarray(self.group[f"{_PROGRESS}/{_DONE}"][:])
        return {int(i): int(marks[i]) - 1 for i in np.flatnonzero(marks > 0)}

    def write(self, index: int, result: ChunkResult) -> None:
        region, block = self._place(index)
        arrays = self._arrays()
        with _quiet():
            for name, values in result.values.items():
                if name not in arrays:
                    arrays[name] = self.group.create_array(
                        name,
                        shape=self.design.shape,
                        chunks=self.chunking.chunks,
                        dtype="float64",
                        fill_value=np.nan,
                        dimension_names=self.design.dims,
                        attributes={"units": result.units.get(name, "1")},
                    )
                arrays[name][region] = values.reshape(block)
            arrays["status"][region] = result.status.reshape(block)
            arrays[_DONE][index] = 1 + result.failed

    def _arrays(self) -> dict[str, Any]:
        """The store's arrays by name (the done marks as ``done``), opened once."""
        if self._handles is None:
            with _quiet():
                group = self.group
                self._handles = {str(n): a for n, a in group.arrays()}
                self._handles[_DONE] = group[f"{_PROGRESS}/{_DONE}"]
        return self._handles

    def consolidate(self) -> None:
        """Gather the metadata of every array in one place, so that readers open it at once.

        Called when a run ends, finished or not: the variables a run created are then listed.
        """
        import zarr

        with _quiet():
            zarr.consolidate_metadata(self.path)

    def dataset(self) -> Any:
        """The result as an ``xarray.Dataset`` read lazily from the store.

        Returns
        -------
        xarray.Dataset
            Coordinates, ``status`` and one variable per result (Dask arrays).
        """
        import xarray as xr

        with _quiet():
            return xr.open_zarr(self.path)


def _same_coordinates(group: Any, design: Design) -> bool:
    """Whether the stored coordinates are the design's, value for value."""
    for name, _, values, _ in design.coordinates():
        if name not in group:
            return False
        held = np.asarray(group[name][:])
        mine = np.asarray(values)
        if held.shape != mine.shape:
            return False
        if mine.dtype.kind in "OUT" or held.dtype.kind in "OUT":
            if [str(v) for v in held] != [str(v) for v in mine]:
                return False
        elif not np.array_equal(held, mine):
            return False
    return True


def partial_store(output: Path) -> Path:
    """The Zarr store kept while a study for a netCDF file runs.

    Parameters
    ----------
    output : pathlib.Path
        The netCDF file.

    Returns
    -------
    pathlib.Path
        ``OUTPUT.partial.zarr`` beside it.

    Examples
    --------
    >>> partial_store(Path("runs/study.nc")).as_posix()
    'runs/study.nc.partial.zarr'
    """
    return output.with_name(output.name + ".partial.zarr")


def write_netcdf(store: ZarrStore, output: Path) -> None:
    """Write a finished store as the netCDF file ``output``, then remove the store.

    The file is written to a temporary name and renamed, so it is complete or absent.

    Parameters
    ----------
    store : ZarrStore
        The finished store.
    output : pathlib.Path
        The netCDF file.
    """
    import importlib.util

    dataset = store.dataset()  # written chunk by chunk (netCDF 4), not loaded whole
    engine = next(
        (e for e in ("h5netcdf", "netCDF4") if importlib.util.find_spec(e) is not None), "scipy"
    )
    if engine == "scipy":  # netCDF 3 holds no 64-bit integers
        dataset = dataset.assign_coords(
            {n: c.astype("int32") for n, c in dataset.coords.items() if c.dtype == np.int64}
        )
    temporary = output.with_name(f".{output.name}.{os.getpid()}.tmp")
    try:
        dataset.to_netcdf(temporary, engine=engine)
        os.replace(temporary, output)
    finally:
        temporary.unlink(missing_ok=True)
    shutil.rmtree(store.path, ignore_errors=True)


def open_study(path: Path) -> Any:
    """A study's result from its ``.zarr`` store or ``.nc`` file.

    Parameters
    ----------
    path : pathlib.Path
        The store or file.

    Returns
    -------
    xarray.Dataset
        The result (read lazily).

    Raises
    ------
    ParameterError
        Naming ``study`` if the path is not a study's result.
    """
    import xarray as xr

    path = Path(path)
    try:
        with _quiet():
            if path.suffix == ".nc" and path.is_file():
                dataset = xr.open_dataset(path)
            elif path.is_dir():
                dataset = xr.open_zarr(path)
            else:
                raise FileNotFoundError(path)
    except Exception:
        raise ParameterError(
            "study", str(path), "the .zarr store or .nc file of a study (tireshell sweep)"
        ) from None
    if "status" not in dataset:
        raise ParameterError("study", str(path), "the result of tireshell sweep (it has no status)")
    return dataset
