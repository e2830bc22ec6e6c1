"""Run the chunks of a study: in this process, or as tasks of a Dask distributed cluster.

Each chunk is one task: the kernel gets the inputs of the chunk's cases and returns their
results, which this process writes to the store as they come (one writer, so the store needs no
locks and a remote cluster needs no shared disk).  At most a few tasks per worker are in flight,
which bounds the memory; the chunks done before are skipped.  A task that fails (its worker
killed more often than Dask retries it) stops the study: the chunks written so far stay, and
``--resume`` continues from them.
"""

from __future__ import annotations

import math
import time
import uuid
from collections.abc import Callable, Generator
from dataclasses import dataclass
from typing import Any

from .design import Chunking, Design
from .results import ChunkResult, Kernel
from .store import Store

__all__ = ["Progress", "StudyRun", "run_study"]

#: Tasks in flight per worker thread.
_IN_FLIGHT_PER_THREAD = 2

#: ``progress(cases_done, cases_total)``.
Progress = Callable[[int, int], None]


@dataclass(frozen=True)
class StudyRun:
    """What a run did.

    Attributes
    ----------
    cases : int
        The study's cases.
    failed : int
        Cases that failed (their status is the error), including those of a run resumed.
    resumed : int
        Cases found done before this run.
    seconds : float
        Wall time of this run [s].
    """

    cases: int
    failed: int
    resumed: int
    seconds: float


def run_study(
    design: Design,
    chunking: Chunking,
    kernel: Kernel,
    store: Store,
    client: Any = None,
    progress: Progress | None = None,
) -> StudyRun:
    """Run every chunk not yet done and write its results.

    Parameters
    ----------
    design : Design
        The cases.
    chunking : Chunking
        Its blocks: one task each.
    kernel : Kernel
        Runs a chunk's cases (picklable, to go to a cluster).
    store : Store
        Where the results go; its chunks done are skipped.
    client : distributed.Client, optional
        A Dask client to run the tasks on; None runs them here, one after the other.
    progress : callable, optional
        ``progress(cases_done, cases_total)``, called after each chunk.

    Returns
    -------
    StudyRun
        The cases, failures and time.
    """
    start = time.perf_counter()
    done = store.done()
    todo = [i for i in range(chunking.count) if i not in done]
    failed = sum(done.values())
    count = design.size
    finished = count - sum(_size(chunking, i) for i in todo)
    resumed = finished
    if progress is not None:
        progress(finished, count)
    if client is None:
        results = _here(design, chunking, kernel, todo)
    else:
        results = _on_cluster(design, chunking, kernel, todo, client)
    try:
        for index, result in results:
            store.write(index, result)
            failed += result.failed
            finished += _size(chunking, index)
            if progress is not None:
                progress(finished, count)
    finally:  # the tasks in flight are cancelled now, while the cluster is there
        results.close()
    return StudyRun(count, failed, resumed, time.perf_counter() - start)


def _size(chunking: Chunking, index: int) -> int:
    return math.prod(chunking.block_shape(index))


def _here(
    design: Design, chunking: Chunking, kernel: Kernel, todo: list[int]
) -> Generator[tuple[int, ChunkResult], None, None]:
    for index in todo:
        yield index, kernel(design.cases(chunking.region(index)))


def _on_cluster(
    design: Design, chunking: Chunking, kernel: Kernel, todo: list[int], client: Any
) -> Generator[tuple[int, ChunkResult], None, None]:
    """The chunks' results as the cluster finishes them, a few tasks per worker in flight."""
    from distributed import as_completed

    threads = max(sum(client.nthreads().values()), 1)
    limit = _IN_FLIGHT_PER_THREAD * threads
    run = uuid.uuid4().hex[:8]  # task names unique to this run
    waiting = iter(todo)
    chunk_of: dict[Any, int] = {}
    finished = as_completed()

    def submit() -> None:
        index = next(waiting, None)
        if index is None:
            return
        cases = design.cases(chunking.region(index))
        future = client.submit(kernel, cases, key=f"tireshell-{run}-chunk-{index}", pure=False)
        chunk_of[future] = index
        finished.add(future)

    try:
        for _ in range(limit):
            submit()
        for future in finished:
            index = chunk_of.pop(future)
            result = future.result()  # a task's own error (its worker killed too often)
            future.release()
            submit()
            yield index, result
    finally:
        if chunk_of:
            try:
                client.cancel(list(chunk_of))
            except Exception:  # the cluster is going: its tasks go with it
                pass
