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
import json
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

from antnav.errors import AntnavError

#: The lock file a running suite holds in its output folder (fcntl.flock, released when the
#: process ends, however it ends).
LOCK_FILE = ".antnav.lock"


#: The file that marks each kind of folder an antnav command writes, and what to call it.
#: A command refuses a folder marked as another kind before it writes anything there.
FOLDER_KINDS = {
    "summary.json": "a run's results (antnav run or demo)",
    "suite.json": "a suite's results (antnav suite)",
    "study.json": "a calibration study (antnav calibrate)",
    "sensitivity.json": "a sensitivity study (antnav sensitivity)",
}


class OutputDirError(AntnavError, ValueError):
    """The output folder cannot be used; ``path`` names it (or the part at fault)."""

    def __init__(self, path: str, message: str):
        self.path = path
        super().__init__(message)


def name_too_long(path: str | os.PathLike) -> str | None:
    """Why the file system would refuse ``path`` as too long ("File name too long"), or
    None: a name longer than NAME_MAX bytes, or the whole path longer than PATH_MAX, as the
    nearest existing folder above it says (255 and 4096 on Linux)."""
    text = os.fspath(path)
    anchor = Path(os.path.abspath(text))
    while not _exists(anchor):
        anchor = anchor.parent
    try:
        name_max = os.pathconf(anchor, "PC_NAME_MAX")
        path_max = os.pathconf(anchor, "PC_PATH_MAX")
    except (OSError, ValueError):
        name_max, path_max = 255, 4096
    for part in Path(text).parts:
        size = len(os.fsencode(part))
        if size > name_max:
            return f"a name of {size} bytes (the limit here is {name_max}): {part[:40]}..."
    size = len(os.fsencode(os.path.abspath(text)))
    if size >= path_max:
        return f"a path of {size} bytes (the limit here is {path_max - 1})"
    return None


def _exists(path: Path) -> bool:
    try:
        return path.exists()
    except OSError:  # too long itself
        return False


def folder_kind(path: str | os.PathLike) -> str | None:
    """The marker file (a key of :data:`FOLDER_KINDS`) that ``path`` holds, or None."""
    for marker in FOLDER_KINDS:
        if (Path(path) / marker).is_file():
            return marker
    return None


def check_folder_kind(path: str | os.PathLike, marker: str, flag: str = "--out") -> None:
    """:class:`OutputDirError` when folder ``path`` holds another kind of antnav folder than
    the one ``marker`` (a key of :data:`FOLDER_KINDS`) marks; nothing is written."""
    found = folder_kind(path)
    if found is not None and found != marker:
        raise OutputDirError(
            os.fspath(path),
            f"{flag} {path}: holds {FOLDER_KINDS[found]} ({found}), not "
            f"{FOLDER_KINDS[marker]}; choose another --out",
        )


def stored_state(
    out_dir: Path, state_path: Path, resume: bool, error: type[AntnavError], held: str, go_on: str
) -> dict | None:
    """The state (JSON) a suite's or a study's folder holds in ``state_path``, read before
    anything is written there: None in a folder that holds none yet. ``error`` (naming the
    folder or the file) for a folder of another kind (:func:`check_folder_kind`), one that
    holds ``held`` (e.g. "a suite's results") when ``resume`` is False (the message asks
    for --resume to ``go_on`` with it), or an unreadable state file (not a JSON object)."""
    try:
        check_folder_kind(out_dir, state_path.name)
    except OutputDirError as problem:
        raise error(str(problem)) from None
    if not state_path.exists():
        return None
    if not resume:
        raise error(
            f"{out_dir}: already holds {held}; pass --resume to {go_on} it, or choose another --out"
        )
    try:
        stored = json.loads(state_path.read_text())
    except ValueError as problem:
        raise error(f"{state_path}: unreadable: {problem}") from None
    if not isinstance(stored, dict):
        raise error(f"{state_path}: unreadable: not a JSON object")
    return stored


def check_out_dir(text: str | os.PathLike, flag: str = "--out", marker: str | None = None) -> Path:
    """The folder ``text`` names, created and shown writable, or :class:`OutputDirError`.

    Refused: an empty name (it would be the current folder), an existing non-folder, a
    place where the folder cannot be created or written, and (given ``marker``, the file
    that marks the caller's kind of folder, see :data:`FOLDER_KINDS`) a folder of another
    kind. Nothing is left behind when the check fails: folders it created are removed again.
    """
    text = os.fspath(text)
    if not text.strip():
        raise OutputDirError(text, f"{flag} {text!r}: an empty folder name; give a folder")
    too_long = name_too_long(text)
    if too_long is not None:
        raise OutputDirError(text, f"{flag} {shown_path(text)}: too long, {too_long}")
    path = Path(text)
    if path.exists() and not path.is_dir():
        raise OutputDirError(text, f"{flag} {text}: is an existing file, not a folder")
    if marker is not None:
        check_folder_kind(path, marker, flag)
    created = []
    for parent in reversed((path, *path.parents)):
        if not parent.exists():
            created.append(parent)
    try:
        path.mkdir(parents=True, exist_ok=True)
        probe_write(path)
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


def probe_write(folder: Path, suffix: str = "") -> None:
    """Create and remove a file in ``folder`` (named ``.antnav-probe-*suffix``); OSError
    when that cannot be done. As root, os.access says yes everywhere (even in /proc): only a
    real write shows that a folder takes files."""
    fd, probe = tempfile.mkstemp(prefix=".antnav-probe-", suffix=suffix, dir=folder)
    os.close(fd)
    os.unlink(probe)


def shown_path(text: str, limit: int = 120) -> str:
    """``text`` for a message: a path of thousands of characters is cut in the middle."""
    return text if len(text) <= limit else f"{text[: limit // 2]}...{text[-limit // 2 :]}"


class FolderLocked(AntnavError, RuntimeError):
    """Another process holds the output folder's lock; ``path`` names the folder."""

    def __init__(self, path: Path, message: str):
        self.path = path
        super().__init__(message)


@contextlib.contextmanager
def folder_lock(out_dir: Path, what: str = "suite") -> Iterator[None]:
    """Hold the exclusive lock of ``out_dir`` (created if missing), or raise FolderLocked
    (``what`` holds it: a suite, a study; the same lock file for all, so that no two
    commands ever write one folder at once).

    The lock is an ``fcntl.flock`` on ``out_dir/.antnav.lock``: the kernel drops it when the
    holder dies, so a killed suite never leaves a stale lock. The holder's pid and ``what``
    are written in the file, for the message of the one refused.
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
            held = os.pread(fd, 64, 0).decode("ascii", "replace").split()
            holder = held[0] if held else "?"
            kind = " ".join(held[1:]) or "command"
            raise FolderLocked(
                out_dir,
                f"{out_dir}: another antnav {kind} (pid {holder}) is running in this folder; "
                "wait for it to end, or choose another --out",
            ) from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()} {what}\n".encode(), 0)
        yield
    finally:
        os.close(fd)
