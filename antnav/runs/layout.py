"""Names of the files in a suite's output directory (one place, read by writer and reader)."""

from __future__ import annotations

from pathlib import Path

SUITE_JSON = "suite.json"  # the validated suite
SUITE_TOML = "suite.toml"  # the file it came from
WORLD_JSON = "world.json"  # <world>/world.json: the world's drawing, for figures
FAILURES = "failures.txt"  # runs that failed in the last session, with their errors
SESSIONS = "sessions.jsonl"  # one line per session: backend, workers, wall time, counts


def run_dir_of(out_dir: Path, label: str, system: str, index: int) -> Path:
    """Where run ``index`` of ``system`` in world ``label`` keeps its files."""
    return Path(out_dir) / label / system / f"run_{index:03d}"


def run_relpath(label: str, system: str, index: int) -> str:
    """:func:`run_dir_of` relative to the suite's output directory."""
    return f"{label}/{system}/run_{index:03d}"
