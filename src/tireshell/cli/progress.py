"""A progress bar on the terminal for the commands that can run for more than a few seconds.

The library reports progress through a plain callback of the fraction done; this module turns it
into a tqdm bar on standard error.  The bar shows only on a terminal (tqdm's ``disable=None``), so
piped output, ``--json`` readers and the tests see nothing of it, and it is removed when done.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from contextvars import ContextVar

__all__ = ["no_bars", "progress_bar"]

#: Steps of the bar: the fraction done is shown in per mille.
_STEPS = 1000
#: Whether bars are shown at all: a study's cases run inside its own bar.
_SHOWN: ContextVar[bool] = ContextVar("tireshell_bars_shown", default=True)


@contextmanager
def no_bars() -> Iterator[None]:
    """A block in which :func:`progress_bar` shows nothing (the cases of a study).

    Yields
    ------
    None
        The block runs inside.
    """
    token = _SHOWN.set(False)
    try:
        yield
    finally:
        _SHOWN.reset(token)


@contextmanager
def progress_bar(description: str) -> Iterator[Callable[[float], None]]:
    """A callback of the fraction done (0 to 1) that moves a bar on a terminal.

    Parameters
    ----------
    description : str
        The label before the bar (``"load-deflection"``).

    Yields
    ------
    callable
        ``update(fraction)``; fractions below the last one given are ignored.

    Examples
    --------
    >>> with progress_bar("demo") as update:
    ...     update(0.5)
    ...     update(1.0)
    """
    from tqdm import tqdm

    bar = tqdm(
        total=_STEPS,
        desc=description,
        file=sys.stderr,
        disable=None if _SHOWN.get() else True,  # only on a terminal
        leave=False,
        bar_format="{desc}: {percentage:3.0f}%|{bar}| {elapsed}<{remaining}",
    )

    def update(fraction: float) -> None:
        target = round(min(max(fraction, 0.0), 1.0) * _STEPS)
        if target > bar.n:
            bar.update(target - bar.n)

    try:
        yield update
    finally:
        bar.close()
