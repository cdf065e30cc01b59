"""sessions.jsonl: one line per session of a suite or a study (backend, wall time, counts).

Speed is measured, and a resumed suite's or study's time is the sum of its sessions. One
writer and one reader for every folder that keeps the file (a suite's, a calibration's, a
sensitivity study's).
"""

from __future__ import annotations

import json
from pathlib import Path

from antnav.runs.layout import SESSIONS
from antnav.runs.results import atomic_write_text

__all__ = ["SESSIONS", "append_session", "read_sessions", "write_session"]


def append_session(out_dir: Path, record: dict) -> None:
    """Add ``record`` as the last line of ``out_dir``/sessions.jsonl. The file is rewritten
    atomically, so a kill leaves either the old file or the new one; a cut last line left by
    an older writer stays on a line of its own (and is skipped when read)."""
    path = Path(out_dir) / SESSIONS
    previous = path.read_text() if path.exists() else ""
    if previous and not previous.endswith("\n"):
        previous += "\n"
    atomic_write_text(path, previous + json.dumps(record) + "\n")


def write_session(out_dir: Path, record: dict) -> None:
    """Write ``record`` as its session's line: it replaces the last line when that line is
    the same session's progress (``record["session"]``, ``"stopped_by": "running"``), else it
    is appended. A long session writes its line as it goes, so a kill -9 leaves its last
    progress rather than no line at all; a finished session's line is never replaced."""
    path = Path(out_dir) / SESSIONS
    lines = path.read_text().splitlines() if path.exists() else []
    if lines:
        try:
            last = json.loads(lines[-1])
        except ValueError:
            last = None
        running = isinstance(last, dict) and last.get("stopped_by") == "running"
        if running and last.get("session") == record["session"]:
            lines.pop()
    atomic_write_text(path, "".join(f"{line}\n" for line in lines) + json.dumps(record) + "\n")


def read_sessions(out_dir: Path) -> list[dict]:
    """Every session's record in ``out_dir``/sessions.jsonl, oldest first ([] without the
    file). A line that is not a JSON object (cut by a kill) is skipped: the file is
    informative only, never the state a resume depends on."""
    path = Path(out_dir) / SESSIONS
    if not path.exists():
        return []
    sessions = []
    for line in path.read_text().splitlines():
        try:
            record = json.loads(line)
        except ValueError:
            continue
        if isinstance(record, dict):
            sessions.append(record)
    return sessions
