"""Files written whole or not at all: a temporary file in the target's folder, then a rename."""

from __future__ import annotations

import os
import secrets
from collections.abc import Callable
from pathlib import Path
from typing import BinaryIO

from ..common.errors import ParameterError

__all__ = ["write_atomic", "write_atomic_with"]


def write_atomic_with(target: Path, write: Callable[[BinaryIO], object]) -> None:
    """Call ``write`` on a temporary file next to ``target``, then rename it over ``target``.

    The temporary file is opened with mode 0o666 (less the umask), like an ordinary new file, so
    the final file gets the usual permissions; on any failure (or an interrupt) it is removed and
    ``target`` is left as it was.

    Parameters
    ----------
    target : pathlib.Path
        The file to write; its folder must exist.
    write : callable
        Writes the content to the binary handle it is given.

    Examples
    --------
    >>> import tempfile
    >>> folder = Path(tempfile.mkdtemp())
    >>> write_atomic_with(folder / "a.txt", lambda f: f.write(b"hello"))
    >>> (folder / "a.txt").read_bytes()
    b'hello'
    """
    folder = target.parent  # "." for a bare file name
    if not folder.is_dir():
        raise ParameterError("output", str(target), "in an existing folder")
    while True:
        tmp = folder / f".{target.name}.{secrets.token_hex(6)}.tmp"
        try:
            fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
        except FileExistsError:
            continue
        break
    try:
        with os.fdopen(fd, "wb") as handle:
            write(handle)
        os.replace(tmp, target)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_atomic(target: Path, payload: bytes) -> None:
    """Write ``payload`` to ``target`` atomically (see :func:`write_atomic_with`).

    Parameters
    ----------
    target : pathlib.Path
        The file to write.
    payload : bytes
        Its content.
    """
    write_atomic_with(target, lambda handle: handle.write(payload))
