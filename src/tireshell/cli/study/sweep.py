"""Run a study: the store, the cluster and the run, for ``tireshell sweep`` and the API.

``workers = 1`` runs the chunks in this process; more start a Dask ``LocalCluster`` of that
many single-threaded worker processes; ``scheduler`` connects to a running Dask distributed
scheduler instead.  The result is the same in each (the chunks do not depend on the workers).
"""

from __future__ import annotations

import logging
import numbers
import os
import re
import shutil
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ...common.errors import ParameterError
from ...studies.design import Chunking, Design, chunk_shape
from ...studies.runner import Progress, StudyRun, run_study
from ...studies.store import (
    STUDY_ATTRIBUTE,
    MemoryStore,
    ZarrStore,
    holds_study,
    partial_store,
    write_netcdf,
)
from .file import Study, load_study

__all__ = ["StudyInterrupted", "SweepResult", "chunk_target", "run_sweep", "sweep"]

#: Cases per chunk of a vectorised command (one call each).
VECTORISED_CHUNK = 1 << 16
#: The most cases per chunk of a command run case by case, and the chunks it aims at.
CASE_CHUNK = 256
_CHUNKS_WANTED = 64


class StudyInterrupted(KeyboardInterrupt):
    """Ctrl-C during a study; ``str()`` tells what was kept."""


@dataclass(frozen=True)
class SweepResult:
    """A study's result and what the run did.

    Attributes
    ----------
    dataset : xarray.Dataset
        The result.
    run : StudyRun
        Cases, failures, time.
    output : pathlib.Path or None
        Where it is stored.
    workers : int
        Worker threads that ran it (1: this process).
    chunks : int
        Tasks of the study.
    """

    dataset: Any
    run: StudyRun
    output: Path | None
    workers: int
    chunks: int


def chunk_target(study: Study) -> int:
    """Cases per chunk: many for a vectorised command, a few hundred at most otherwise.

    Parameters
    ----------
    study : Study
        The study.

    Returns
    -------
    int
        The wanted cases per chunk (the chunks depend on the study only, never on the
        workers, so that a run resumed elsewhere writes the same chunks).
    """
    cost = study.vector_cost
    if cost is not None:  # the memory of a call: about VECTORISED_CHUNK numbers per result
        return max(1, VECTORISED_CHUNK // cost)
    return max(1, min(CASE_CHUNK, -(-study.design.size // _CHUNKS_WANTED)))


def sweep(
    study: str | Path | Mapping[str, Any] | Study,
    workers: int | None = None,
    scheduler: str | None = None,
    resume: bool = False,
    progress: Progress | None = None,
) -> Any:
    """Run a study and return its result as an ``xarray.Dataset``.

    Parameters
    ----------
    study : str, pathlib.Path, mapping or Study
        The study file (TOML) or a dict of the same shape (``output`` optional: without it
        the result stays in memory).
    workers : int, optional
        Worker processes of a local Dask cluster; 1 runs here; default: the machine's cores
        (at most one per chunk).
    scheduler : str, optional
        Address of a Dask distributed scheduler (``tcp://host:8786``) to run on instead.
    resume : bool
        Continue the study in ``output`` where an interrupted run stopped.
    progress : callable, optional
        ``progress(cases_done, cases_total)`` after each chunk.

    Returns
    -------
    xarray.Dataset
        Coordinates named for the options (SI, with ``units``), ``status`` and one variable per
        numeric result of the command's JSON.

    Examples
    --------
    >>> ds = sweep({"command": "patch", "inputs": {"radius": "14.43in", "K": 336},
    ...             "grid": {"deflection": {"values": ["1in", "2in"]}}}, workers=1)
    >>> [round(float(v), 4) for v in ds.patch_length_m]
    [0.2032, 0.3033]
    """
    return run_sweep(study, workers, scheduler, resume, progress).dataset


def run_sweep(
    study: str | Path | Mapping[str, Any] | Study,
    workers: int | None = None,
    scheduler: str | None = None,
    resume: bool = False,
    progress: Progress | None = None,
) -> SweepResult:
    """Run a study; as :func:`sweep`, with what the run did.

    Parameters
    ----------
    study, workers, scheduler, resume, progress
        As for :func:`sweep`.

    Returns
    -------
    SweepResult
        The dataset, the run's counts and time, the output, the workers and the chunks.

    Raises
    ------
    ParameterError
        For a bad study (naming its key), workers, scheduler or output.
    StudyInterrupted
        On Ctrl-C: the chunks done are kept in the output.
    """
    _check_arguments(study, workers, scheduler, resume, progress)
    study = study if isinstance(study, Study) else load_study(study)
    shape = study.design.shape
    chunking = Chunking(shape, chunk_shape(shape, chunk_target(study)))
    if resume and study.output is not None and study.output.suffix == ".nc":
        if study.output.is_file() and not partial_store(study.output).exists():
            return _finished(study, chunking)  # the study was done: nothing to resume
    store = _store(study, chunking, resume)
    done = store.done()
    fresh = isinstance(store, ZarrStore) and not done
    wanted = min(int(workers or _cores()), max(chunking.count - len(done), 1))
    try:
        with (
            _started(store, fresh),
            _client(wanted if scheduler is None else None, scheduler) as client,
        ):
            threads = 1 if client is None else max(sum(client.nthreads().values()), 1)
            try:
                run = run_study(study.design, chunking, study.kernel(), store, client, progress)
            finally:
                store.consolidate()
    except KeyboardInterrupt:
        kept = getattr(store, "path", None)
        where = "nothing is kept" if kept is None else f"kept in {kept}"
        raise StudyInterrupted(
            f"the chunks finished are {where}; run again with --resume to go on"
        ) from None
    dataset = _finish(study, store)
    return SweepResult(dataset, run, study.output, threads, chunking.count)


@contextmanager
def _started(store: MemoryStore | ZarrStore, fresh: bool) -> Iterator[None]:
    """Remove a store made for this run if the run fails before its first chunk (a scheduler
    that does not answer): a failed command leaves nothing behind."""
    try:
        yield
    except ParameterError:
        if fresh and isinstance(store, ZarrStore) and not store.done():
            shutil.rmtree(store.path, ignore_errors=True)
        raise


#: A Dask scheduler's address: ``tcp://host:port`` (or another of its protocols), ``host:port``.
_ADDRESS = re.compile(r"((tcp|tls|ucx|ws|wss|inproc)://\S+|[\w.\-]+:\d{1,5})")


def _check_arguments(study: Any, workers: Any, scheduler: Any, resume: Any, progress: Any) -> None:
    """Refuse arguments of the wrong kind before any work, naming them."""
    if not isinstance(study, str | os.PathLike | Mapping | Study):
        raise ParameterError("study", study, "a study file's path or a dict of the same shape")
    if workers is not None and (
        isinstance(workers, bool) or not isinstance(workers, numbers.Integral) or workers < 1
    ):
        raise ParameterError("workers", workers, "a whole number >= 1")
    if scheduler is not None and (
        not isinstance(scheduler, str) or not _ADDRESS.fullmatch(scheduler)
    ):
        raise ParameterError("scheduler", scheduler, "a Dask scheduler's address, tcp://host:port")
    if not isinstance(resume, bool):
        raise ParameterError("resume", resume, "True or False")
    if progress is not None and not callable(progress):
        raise ParameterError("progress", progress, "a function of (cases done, cases) or None")


def _cores() -> int:
    """The cores this process may run on (its affinity, as a batch system sets it)."""
    try:
        return max(len(os.sched_getaffinity(0)), 1)
    except AttributeError:  # pragma: no cover - not on Linux
        return os.cpu_count() or 1


def _store(study: Study, chunking: Chunking, resume: bool) -> MemoryStore | ZarrStore:
    """A new store for the study's output, or the interrupted one to resume."""
    design, description = study.design, study.description
    if study.output is None:
        if resume:
            raise ParameterError("resume", True, "given with an output to resume")
        return MemoryStore(design, chunking, description)
    try:
        return _zarr_store(study.output, design, chunking, description, resume)
    except ParameterError as exc:  # named as the study file names it
        raise exc.renamed(f"{study.label} output") from None
    except OSError as exc:  # a name too long, a folder that cannot be read
        raise ParameterError(
            f"{study.label} output", str(study.output), f"a path that can be used ({exc.strerror})"
        ) from None


def _zarr_store(
    output: Path, design: Design, chunking: Chunking, description: dict[str, Any], resume: bool
) -> ZarrStore:
    path = output
    if path.suffix == ".nc":
        if path.exists():
            raise ParameterError("output", str(path), "a file that does not exist yet")
        path = partial_store(path)
    if path.exists() and resume:
        return ZarrStore.reopen(path, design, chunking, description)
    if path.exists():
        raise ParameterError(
            "output",
            str(path),
            "a path that does not exist yet (or --resume, to go on with the study in it)",
        )
    if not path.parent.is_dir():
        raise ParameterError("output", str(path), "a path in a folder that exists")
    return ZarrStore.create(path, design, chunking, description)


def _finished(study: Study, chunking: Chunking) -> SweepResult:
    """A study whose netCDF file is written: its result, nothing run."""
    import numpy as np
    import xarray as xr

    assert study.output is not None
    dataset = xr.open_dataset(study.output)
    if not holds_study(str(dataset.attrs.get(STUDY_ATTRIBUTE, "")), study.description):
        raise ParameterError(
            f"{study.label} output",
            str(study.output),
            "the file of the same study to resume (this one holds another: remove it)",
        )
    failed = int(np.count_nonzero(dataset["status"].values != "ok"))
    size = study.design.size
    return SweepResult(dataset, StudyRun(size, failed, size, 0.0), study.output, 1, chunking.count)


def _finish(study: Study, store: MemoryStore | ZarrStore) -> Any:
    if isinstance(store, MemoryStore):
        return store.dataset()
    if study.output is not None and study.output.suffix == ".nc":
        import xarray as xr

        write_netcdf(store, study.output)
        return xr.open_dataset(study.output)
    return store.dataset()


@contextmanager
def _client(workers: int | None, scheduler: str | None) -> Iterator[Any]:
    """No client (this process), a local cluster's, or a running scheduler's."""
    if scheduler is None and (workers is None or workers <= 1):
        yield None
        return
    from distributed import Client, LocalCluster

    from .workers import IgnoreInterrupt

    quiet = [logging.getLogger(n) for n in ("distributed", "tornado", "bokeh")]
    levels = [log.level for log in quiet]
    for log in quiet:
        log.setLevel(logging.ERROR)
    try:
        if scheduler is not None:
            try:
                client = Client(scheduler, timeout="10s")
            except (OSError, TimeoutError, ValueError) as exc:
                raise ParameterError(
                    "scheduler", scheduler, f"the address of a running Dask scheduler ({exc})"
                ) from None
            with client:
                yield client
        else:
            with (
                LocalCluster(
                    n_workers=workers,
                    threads_per_worker=1,
                    processes=True,
                    dashboard_address=":0",  # any free port: two studies may run at once
                ) as cluster,
                Client(cluster) as client,
            ):
                # Ctrl-C reaches the whole process group: this process stops the study, and
                # its own workers must not stop with a traceback each
                client.register_plugin(IgnoreInterrupt(), name="tireshell-ignore-sigint")
                yield client
    finally:
        for log, level in zip(quiet, levels, strict=True):
            log.setLevel(level)
