"""sessions.jsonl: one line per session of a suite or a study (backend, wall time, counts).

Speed is measured, and a resumed suite's or study's time is the sum of its sessions. One
writer and one reader for every folder that keeps the file (a suite's, a calibration's, a
sensitivity study's).
"""

from __future__ import annotations

import json
import sys
from datetime import datetime
from pathlib import Path
from typing import Protocol

from antnav.atomic import atomic_write_bytes
from antnav.errors import AntnavError
from antnav.runs.layout import SESSIONS
from antnav.runs.provenance import provenance

__all__ = [
    "INTERRUPTED",
    "RUNNING",
    "SESSIONS",
    "SessionsFileError",
    "Timed",
    "append_session",
    "check_sessions_file",
    "cpu_seconds",
    "cut_off",
    "log_session",
    "read_sessions",
    "session_cpu_seconds",
    "session_name",
]

#: ``stopped_by`` of a progress line: the session is running (or was killed after it).
RUNNING = "running"
#: ``stopped_by`` of a session that Ctrl-C, SIGTERM or an error stopped.
INTERRUPTED = "interrupted"


class SessionsFileError(AntnavError, ValueError):
    """sessions.jsonl is not a file (a folder in its place): ``path`` names it."""


def check_sessions_file(out_dir: Path) -> None:
    """:class:`SessionsFileError` when ``out_dir``/sessions.jsonl exists but is not a
    regular file, so that a suite or a study refuses before its first batch rather than
    failing to write its first progress line after it."""
    path = Path(out_dir) / SESSIONS
    if path.exists() and not path.is_file():
        raise SessionsFileError(
            f"{path}: is not a file (a folder?); it is where each session's line is kept: "
            "move it away or remove it",
            path=path,
        )


def _raw_lines(path: Path) -> list[bytes]:
    """The lines of sessions.jsonl as bytes ([] without the file): a line that is not
    UTF-8 text (a disk fault, an editor) is kept as it is by the writer, skipped by the
    reader."""
    check_sessions_file(path.parent)
    return path.read_bytes().splitlines() if path.exists() else []


def session_name() -> str:
    """A new session's name: its local start time to the microsecond (20261222T130504.123456).
    Unique per folder: a session replaces only its own progress line, and a session resumed
    within the second a killed one started must not replace the killed one's."""
    return datetime.now().strftime("%Y%m%dT%H%M%S.%f")


class Timed(Protocol):
    """A session's times so far, in s: its wall time, the CPU time of this process and its
    reaped workers, and the worker time (the batches' wall time summed)."""

    wall_seconds: float
    cpu_seconds: float
    worker_seconds: float


def log_session(
    out_dir: Path,
    session: str,
    timed: Timed,
    *,
    backend: str,
    workers: int,
    stopped_by: str,
    **counts: int,
) -> None:
    """Write session ``session``'s line (:func:`append_session`): its backend and workers,
    its times (``timed``'s, s); the driver's own ``counts`` (runs, trials, samples,
    robot-iterations); ``stopped_by`` (:data:`RUNNING` for a progress line) and the
    provenance."""
    record = {
        "session": session,
        "backend": backend,
        "workers": workers,
        "wall_seconds": round(timed.wall_seconds, 3),
        **counts,
        "cpu_seconds": round(timed.cpu_seconds, 3),
        "worker_seconds": round(timed.worker_seconds, 3),
        "stopped_by": stopped_by,
        "provenance": provenance(),
    }
    append_session(out_dir, record)


def append_session(out_dir: Path, record: dict) -> None:
    """Add ``record`` as the last line of ``out_dir``/sessions.jsonl, or replace the last
    line when that is the same session's progress (``record["session"]``, ``"stopped_by":
    "running"``): a long session writes its line as it goes, so a kill -9 leaves its last
    progress rather than no line; a finished session's line is never replaced. The file is
    rewritten atomically, so a kill leaves either the old file or the new one; a cut last
    line left by an older writer stays on a line of its own (and is skipped when read)."""
    path = Path(out_dir) / SESSIONS
    lines = _raw_lines(path)
    if lines and _is_progress_of(lines[-1], record["session"]):
        lines.pop()
    new = (json.dumps(record) + "\n").encode()
    atomic_write_bytes(path, b"".join(line + b"\n" for line in lines) + new)


def _is_progress_of(line: bytes, session: str) -> bool:
    try:
        last = json.loads(line.decode())
    except ValueError:  # UnicodeDecodeError is one
        return False
    return (
        isinstance(last, dict)
        and last.get("stopped_by") == RUNNING
        and last.get("session") == session
    )


def cpu_seconds() -> float:
    """CPU time (user + system, s) of this process and of the children it has reaped: the
    local workers of a suite or a study, once their pool is closed (a local pool's
    workers are reaped when it closes; Ray's are not this process's children)."""
    import resource

    own = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def session_cpu_seconds(record: dict) -> float:
    """The CPU time (s) a session's line accounts for. A session cut off by a kill left its
    last progress line (``stopped_by`` "running"), whose getrusage time misses the pool's
    live workers: its finished batches' summed wall time (``worker_seconds``, one core
    each) is then the better estimate, and the larger of the two is taken. It leaves out
    the batches that were running at the kill, and on a busy machine a batch's wall time
    exceeds its CPU time: an estimate, not a bound either way."""
    cpu = float(record.get("cpu_seconds", 0.0))
    if record.get("stopped_by") == RUNNING:
        return max(cpu, float(record.get("worker_seconds", 0.0)))
    return cpu


def cut_off(sessions: list[dict]) -> int:
    """How many of ``sessions`` were cut off by a kill (their line is a progress line)."""
    return sum(s.get("stopped_by") == RUNNING for s in sessions)


def read_sessions(out_dir: Path) -> list[dict]:
    """Every session's record in ``out_dir``/sessions.jsonl, oldest first ([] without the
    file). A line that is not a JSON object (cut by a kill) is skipped: the file is
    informative only, never the state a resume depends on. Lines that are not UTF-8 text
    are skipped too, with a warning on stderr naming the file and the lines (a reader of
    the times should know some are left out). A folder in the file's place is a
    :class:`SessionsFileError` naming it."""
    path = Path(out_dir) / SESSIONS
    sessions, undecodable = [], []
    for number, line in enumerate(_raw_lines(path), start=1):
        try:
            record = json.loads(line.decode())
        except UnicodeDecodeError:
            undecodable.append(number)
            continue
        except ValueError:
            continue
        if isinstance(record, dict):
            sessions.append(record)
    if undecodable:
        shown = ", ".join(map(str, undecodable[:10])) + (", ..." if len(undecodable) > 10 else "")
        print(
            f"antnav: warning: {path}: line(s) {shown} are not UTF-8 text, skipped (the "
            "sessions' times leave them out)",
            file=sys.stderr,
        )
    return sessions
