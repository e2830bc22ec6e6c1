"""Files written whole or not at all, and a command's outputs written all together or not at all.

Every file is written to a temporary file in the target's folder and renamed over the target, so
a reader never sees half a file.  Inside :func:`all_or_nothing` (the command line runs each
command in one) the renames wait for the end of the block: a command that fails, or is
interrupted, after writing some of its outputs leaves none of them, and the folders it created
are removed again.  :func:`check_target` tests an output path before any work is done.
"""

from __future__ import annotations

import contextvars
import os
import secrets
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import BinaryIO

from ..common.errors import ParameterError

__all__ = [
    "all_or_nothing",
    "check_target",
    "make_folder",
    "write_atomic",
    "write_atomic_with",
]


@dataclass
class _Pending:
    """Outputs staged by an :func:`all_or_nothing` block: temporary file -> target."""

    renames: list[tuple[Path, Path]] = field(default_factory=list)
    folders: list[Path] = field(default_factory=list)

    def commit(self) -> None:
        for _, target in self.renames:  # the one failure a rename can be seen to meet
            if target.is_dir():
                raise ParameterError("output", str(target), "a file name (this is a folder)")
        for tmp, target in self.renames:
            _replace(tmp, target)
        self.renames.clear()

    def discard(self) -> None:
        for tmp, _ in self.renames:
            tmp.unlink(missing_ok=True)
        for folder in reversed(self.folders):
            try:
                folder.rmdir()  # only if still empty
            except OSError:
                pass


_PENDING: contextvars.ContextVar[_Pending | None] = contextvars.ContextVar(
    "tireshell_pending_outputs", default=None
)


@contextmanager
def all_or_nothing() -> Iterator[None]:
    """Run a block whose files (:func:`write_atomic_with`) all appear at its end, or none do.

    Files written inside the block go to temporary files; they are renamed onto their targets
    when the block ends normally, and removed (with the folders :func:`make_folder` created) when
    it raises, including ``KeyboardInterrupt``.

    Yields
    ------
    None
        The block runs inside.

    Examples
    --------
    >>> import tempfile
    >>> folder = Path(tempfile.mkdtemp())
    >>> try:
    ...     with all_or_nothing():
    ...         write_atomic(folder / "a.csv", b"1")
    ...         raise RuntimeError("the second output failed")
    ... except RuntimeError:
    ...     pass
    >>> sorted(folder.iterdir())
    []
    """
    pending = _Pending()
    token = _PENDING.set(pending)
    try:
        yield
        pending.commit()
    except BaseException:
        pending.discard()
        raise
    finally:
        _PENDING.reset(token)


def make_folder(folder: Path, name: str = "output folder") -> Path:
    """Create ``folder`` (and its parents) if missing; inside :func:`all_or_nothing`, the folders
    created are removed again if the block fails.

    Parameters
    ----------
    folder : pathlib.Path
        The folder.
    name : str
        Parameter (or option) named in errors.

    Returns
    -------
    pathlib.Path
        The folder.

    Raises
    ------
    ParameterError
        If ``folder`` is a file or cannot be created.
    """
    try:
        missing = [p for p in (folder, *folder.parents) if not p.exists()]
        if folder.exists() and not folder.is_dir():
            raise ParameterError(name, str(folder), "a folder (this is a file)")
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ParameterError(
            name, str(folder), f"a folder that can be made ({_why(exc)})"
        ) from None
    pending = _PENDING.get()
    if pending is not None:
        pending.folders.extend(reversed(missing))
    return folder


def check_target(path: str | os.PathLike[str], name: str = "output") -> Path:
    """Check, before any work, that a file can be written at ``path``.

    The folder must exist and take a new file (tested by creating and removing an empty
    temporary file there), the name must fit the file system, and ``path`` must not be a folder.

    Parameters
    ----------
    path : path-like
        The file to be written.
    name : str
        The parameter (or option) named in errors.

    Returns
    -------
    pathlib.Path
        The target.

    Raises
    ------
    ParameterError
        Naming ``name`` and the path, saying what is wrong.

    Examples
    --------
    >>> check_target("/proc/x.csv", "--out")
    Traceback (most recent call last):
    ...
    tireshell.common.errors.ParameterError: --out = '/proc/x.csv' is invalid: must be in a ...
    """
    target = Path(path)
    folder = target.parent
    limit = _name_max(folder)
    if any(len(os.fsencode(part)) > limit for part in target.parts):
        raise ParameterError(name, str(path), f"names of at most {limit} bytes")
    try:
        if not target.name or target.is_dir():
            raise ParameterError(name, str(path), "a file name (this is a folder)")
        if not folder.is_dir():
            raise ParameterError(name, str(path), "in an existing folder")
    except OSError as exc:
        raise ParameterError(name, str(path), f"a path that can be used ({_why(exc)})") from None
    try:
        tmp, fd = _open_temporary(folder)
    except OSError as exc:
        raise ParameterError(
            name, str(path), f"in a folder where files can be written ({_why(exc)})"
        ) from None
    os.close(fd)
    tmp.unlink(missing_ok=True)
    return target


def write_atomic_with(
    target: Path, write: Callable[[BinaryIO], object], name: str = "output"
) -> None:
    """Call ``write`` on a temporary file next to ``target``, then rename it over ``target``.

    The temporary file is opened with mode 0o666 (less the umask), like an ordinary new file, so
    the final file gets the usual permissions; on any failure (or an interrupt) it is removed and
    ``target`` is left as it was.  Inside :func:`all_or_nothing` the rename waits for the end of
    the block.

    Parameters
    ----------
    target : pathlib.Path
        The file to write; its folder must exist.
    write : callable
        Writes the content to the binary handle it is given.
    name : str
        Parameter (or option) named in errors.

    Raises
    ------
    ParameterError
        Naming ``name`` and ``target`` if the file cannot be written.

    Examples
    --------
    >>> import tempfile
    >>> folder = Path(tempfile.mkdtemp())
    >>> write_atomic_with(folder / "a.txt", lambda f: f.write(b"hello"))
    >>> (folder / "a.txt").read_bytes()
    b'hello'
    """
    target = Path(target)
    folder = target.parent  # "." for a bare file name
    if not folder.is_dir():
        raise ParameterError(name, str(target), "in an existing folder")
    if target.is_dir():
        raise ParameterError(name, str(target), "a file name (this is a folder)")
    try:
        tmp, fd = _open_temporary(folder)
    except OSError as exc:
        raise ParameterError(name, str(target), f"a writable place ({_why(exc)})") from None
    try:
        with os.fdopen(fd, "wb") as handle:
            write(handle)
        pending = _PENDING.get()
        if pending is None:
            _replace(tmp, target, name)
        else:
            pending.renames.append((tmp, target))
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise ParameterError(name, str(target), f"a writable place ({_why(exc)})") from None
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_atomic(target: Path, payload: bytes, name: str = "output") -> None:
    """Write ``payload`` to ``target`` atomically (see :func:`write_atomic_with`).

    Parameters
    ----------
    target : pathlib.Path
        The file to write.
    payload : bytes
        Its content.
    name : str
        Parameter (or option) named in errors.
    """
    write_atomic_with(target, lambda handle: handle.write(payload), name)


def _open_temporary(folder: Path) -> tuple[Path, int]:
    """A new hidden file of fixed short name in ``folder`` (so any target name that fits the
    file system also fits its temporary file), opened for writing."""
    while True:
        tmp = folder / f".tireshell-{secrets.token_hex(6)}.tmp"
        try:
            return tmp, os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
        except FileExistsError:
            continue


def _replace(tmp: Path, target: Path, name: str = "output") -> None:
    try:
        os.replace(tmp, target)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise ParameterError(name, str(target), f"a writable place ({_why(exc)})") from None


def _name_max(folder: Path) -> int:
    try:
        return int(os.pathconf(folder, "PC_NAME_MAX"))
    except (OSError, ValueError):
        return 255


def _why(exc: OSError) -> str:
    return exc.strerror or type(exc).__name__
