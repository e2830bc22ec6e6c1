"""What the workers of the study's own local Dask cluster need (imported with Dask only)."""

from __future__ import annotations

import logging
import signal
import threading
from typing import Any

from distributed import WorkerPlugin

__all__ = ["IgnoreInterrupt"]


class IgnoreInterrupt(WorkerPlugin):  # type: ignore[misc]
    """The worker's process ignores SIGINT and logs only errors.

    Ctrl-C reaches the whole process group on a terminal: the study's own process stops the
    study (and its cluster), and each worker would otherwise stop with a traceback of its own,
    and log the tasks cancelled.
    """

    def setup(self, worker: Any) -> None:
        """Ignore SIGINT in the worker's process (its main thread runs the worker); log errors.

        Parameters
        ----------
        worker : distributed.Worker
            The worker starting.
        """
        logging.getLogger("distributed").setLevel(logging.ERROR)
        if threading.current_thread() is threading.main_thread():
            signal.signal(signal.SIGINT, signal.SIG_IGN)
