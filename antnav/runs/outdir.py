"""The output folder a user chose: checked before any work, and locked while a suite runs.

Every result goes under the folder given with ``--out`` (MODEL §10). It is checked before
anything is computed (an existing file, an unwritable place, an empty name are refused, so
a run is never computed only to fail at writing it), and a suite holds an exclusive lock on
it, so two sessions never compute the same missing runs into one folder at once.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

from antnav.errors import AntnavError

#: The lock file a running suite holds in its output folder (fcntl.flock, released when the
#: process ends, however it ends).
LOCK_FILE = ".antnav.lock"


class OutputDirError(AntnavError, ValueError):
    """The output folder cannot be used; ``path`` names it (or the part at fault)."""

    def __init__(self, path: str, message: str):
        self.path = path
        super().__init__(message)


def check_out_dir(text: str | os.PathLike, flag: str = "--out") -> Path:
    """The folder ``text`` names, created and shown writable, or :class:`OutputDirError`.

    Refused: an empty name (it would be the current folder), an existing non-folder, a
    place where the folder cannot be created or written. Nothing is left behind when the
    check fails: folders it created are removed again.
    """
    text = os.fspath(text)
    if not text.strip():
        raise OutputDirError(text, f"{flag} {text!r}: an empty folder name; give a folder")
    path = Path(text)
    if path.exists() and not path.is_dir():
        raise OutputDirError(text, f"{flag} {text}: is an existing file, not a folder")
    created = []
    for parent in reversed((path, *path.parents)):
        if not parent.exists():
            created.append(parent)
    try:
        path.mkdir(parents=True, exist_ok=True)
        # As root, os.access says yes everywhere; only a real write shows it works.
        fd, probe = tempfile.mkstemp(prefix=".antnav-probe-", dir=path)
        os.close(fd)
        os.unlink(probe)
    except OSError as error:
        for folder in reversed(created):
            with contextlib.suppress(OSError):
                folder.rmdir()
        reason = error.strerror or str(error)
        where = error.filename or text
        raise OutputDirError(
            text, f"{flag} {text}: cannot create or write the folder ({where}: {reason})"
        ) from None
    return path


class FolderLocked(AntnavError, RuntimeError):
    """Another process holds the output folder's lock; ``path`` names the folder."""

    def __init__(self, path: Path, message: str):
        self.path = path
        super().__init__(message)


@contextlib.contextmanager
def folder_lock(out_dir: Path) -> Iterator[None]:
    """Hold the exclusive lock of ``out_dir`` (created if missing), or raise FolderLocked.

    The lock is an ``fcntl.flock`` on ``out_dir/.antnav.lock``: the kernel drops it when the
    holder dies, so a killed suite never leaves a stale lock. The holder's pid is written in
    the file, for the message of the one refused.
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / LOCK_FILE
    fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as error:
            if error.errno not in (errno.EWOULDBLOCK, errno.EACCES):
                raise
            holder = os.pread(fd, 32, 0).decode("ascii", "replace").strip() or "?"
            raise FolderLocked(
                out_dir,
                f"{out_dir}: another antnav suite (pid {holder}) is running in this folder; "
                "wait for it to end, or choose another --out",
            ) from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        yield
    finally:
        os.close(fd)
