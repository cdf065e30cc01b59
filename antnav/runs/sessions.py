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

__all__ = ["SESSIONS", "append_session", "read_sessions"]


def append_session(out_dir: Path, record: dict) -> None:
    """Add ``record`` as the last line of ``out_dir``/sessions.jsonl, or replace the last
    line when that is the same session's progress (``record["session"]``, ``"stopped_by":
    "running"``): a long session writes its line as it goes, so a kill -9 leaves its last
    progress rather than no line; a finished session's line is never replaced. The file is
    rewritten atomically, so a kill leaves either the old file or the new one; a cut last
    line left by an older writer stays on a line of its own (and is skipped when read)."""
    path = Path(out_dir) / SESSIONS
    lines = path.read_text().splitlines() if path.exists() else []
    if lines and _is_progress_of(lines[-1], record["session"]):
        lines.pop()
    atomic_write_text(path, "".join(f"{line}\n" for line in lines) + json.dumps(record) + "\n")


def _is_progress_of(line: str, session: str) -> bool:
    try:
        last = json.loads(line)
    except ValueError:
        return False
    return (
        isinstance(last, dict)
        and last.get("stopped_by") == "running"
        and last.get("session") == session
    )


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
