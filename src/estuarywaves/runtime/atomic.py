"""Outputs that are whole or absent: staged folders and checked file targets.

A command that writes a set of files writes them into a temporary sibling of
its output folder (``.NAME.partial-XXXX``) and moves the set into place only
when every file is written (:func:`staged_folder`).  An interrupted or failed
run removes the temporary folder and leaves the previous output as it was.
The staging folder is created before any computation starts, which is also
the check that the output location is writable.

Single-file targets (``--save``, ``--csv``, ``--netcdf``) are checked before
computing by :func:`check_file_target` and written atomically by
:func:`atomic_write_bytes`.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import tempfile
import threading
from collections.abc import Callable, Iterator
from pathlib import Path

from estuarywaves.runtime.errors import OutputError

__all__ = [
    "StagedFolder",
    "staged_folder",
    "check_file_target",
    "atomic_write_bytes",
    "write_via_temporary",
]


def _nearest_existing(path: Path) -> Path:
    p = path
    while not p.exists() and p != p.parent:
        p = p.parent
    return p


def _check_parent(path: Path, what: str) -> None:
    anchor = _nearest_existing(path.parent)
    if not anchor.is_dir():
        raise OutputError(f"{what} {path}: {anchor} is a file, expected a folder")
    if not os.access(anchor, os.W_OK | os.X_OK):
        raise OutputError(f"{what} {path}: the folder {anchor} is not writable")


def check_file_target(path: str | os.PathLike[str], option: str) -> Path:
    """Check, before computing, that ``path`` can be written as a file.

    Raises
    ------
    OutputError
        ``path`` is a folder, or its folder is a file or not writable; the
        message names ``option``.
    """
    path = Path(path)
    if path.is_dir():
        raise OutputError(f"{option} {path}: is a folder, expected a file name")
    if path.exists() and not os.access(path, os.W_OK):
        raise OutputError(f"{option} {path}: the file exists and is not writable")
    _check_parent(path, option)
    return path


class StagedFolder:
    """The temporary folder of :func:`staged_folder`.

    Attributes
    ----------
    target : Path
        The final output folder.
    path : Path
        The temporary folder the files are written to.
    """

    def __init__(self, target: Path, path: Path) -> None:
        self.target = target
        self.path = path

    def final(self, written: Path) -> Path:
        """Where a file written in :attr:`path` ends up."""
        return self.target / Path(written).relative_to(self.path)


@contextlib.contextmanager
def _sigint_deferred() -> Iterator[None]:
    """Hold SIGINT back (main thread only) while a few renames run."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def _swap(staging: Path, target: Path) -> None:
    with _sigint_deferred():
        old = None
        if target.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{target.name}.previous-", dir=target.parent))
            os.rmdir(old)
            os.replace(target, old)
        try:
            os.replace(staging, target)
        except BaseException:
            if old is not None:
                os.replace(old, target)
            raise
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


@contextlib.contextmanager
def staged_folder(
    target: str | os.PathLike[str], option: str = "output folder"
) -> Iterator[StagedFolder]:
    """Write a set of files into a temporary sibling of ``target``, then move it into place.

    Parameters
    ----------
    target : path
        The output folder; created with its parents if needed.
    option : str
        How the folder is named in messages (e.g. ``"--output"``).

    Yields
    ------
    StagedFolder
        Write into ``.path``; on normal exit the folder replaces ``target``
        as a whole (the previous content is removed); on any exception,
        ``KeyboardInterrupt`` included, the temporary folder is removed and
        ``target`` is untouched.

    Raises
    ------
    OutputError
        ``target`` is an existing file, or its parent is not writable.
    """
    target = Path(target)
    if target.exists() and not target.is_dir():
        raise OutputError(f"{option} {target}: is a file, expected a folder")
    _check_parent(target, option)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        staging = Path(tempfile.mkdtemp(prefix=f".{target.name}.partial-", dir=target.parent))
    except OSError as exc:
        raise OutputError(f"{option} {target}: cannot be created ({exc.strerror})") from None
    try:
        os.chmod(staging, 0o777 & ~_umask())
        yield StagedFolder(target, staging)
        _swap(staging, target)
    finally:
        if staging.exists():
            shutil.rmtree(staging, ignore_errors=True)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _temporary_beside(path: Path) -> tuple[int, str]:
    """A new temporary file in ``path``'s folder (created if needed)."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        return tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    except OSError as exc:
        raise OutputError(f"{path}: cannot be written ({exc.strerror or exc})") from None


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically: a temporary file in the same folder, then rename.

    An interrupted run leaves either the previous file or the new one, never a
    partial file.  The folder is created if needed.
    """
    path = Path(path)
    fd, tmp = _temporary_beside(path)
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise
    return path


def write_via_temporary(path: Path, write: Callable[[Path], object]) -> Path:
    """Call ``write(tmp)`` on a temporary file next to ``path``, then rename it to ``path``.

    For writers that need a file name (e.g. :meth:`xarray.Dataset.to_netcdf`);
    the temporary file is removed if ``write`` fails or is interrupted.
    """
    path = Path(path)
    fd, tmp = _temporary_beside(path)
    os.close(fd)
    try:
        write(Path(tmp))
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise
    return path
