"""A run's files on disk: summary.json, events.csv, trajectory.npz.

Every file is written atomically (:mod:`antnav.atomic`, re-exported here: a temporary
file in the same directory, then ``os.replace``), and ``summary.json`` is written last: a
run directory with a readable summary is a finished run, whatever killed the process that
wrote it. Beside the data files, the run's extras are written by the modules that own
them: brain_state.npz with the run, endings.json when it is first read (how it ends:
antnav.runs.endings.cache).
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from antnav import __version__
from antnav.atomic import atomic_write_bytes, atomic_write_text
from antnav.atomic import remove_stale_temporaries as remove_stale_temporaries
from antnav.runs.brain_state import BRAIN_STATE, write_brain_state
from antnav.runs.observers import CONTROLLER_STATE, write_controller_state
from antnav.runs.provenance import provenance
from antnav.runs.spec import RunResult
from antnav.world.vocabulary import COUNT_KEYS, COUNTS

SUMMARY = "summary.json"
EVENTS = "events.csv"
TRAJECTORY = "trajectory.npz"
ERROR = "error.txt"
EVENT_COLUMNS = ("iteration", "kind", "x", "y", "object")

#: Keys every summary.json holds (what the report reads).
SUMMARY_KEYS = (
    "world",
    "system",
    "drive",
    "seed",
    "start",
    "iterations",
    *COUNTS,
    "wall_seconds",
    "config",
)


def events_csv(events) -> str:
    """The events as CSV text: iteration, kind, x u, y u, object (empty for monotony events)."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(EVENT_COLUMNS)
    for event in events:
        # repr() of a Python float round-trips exactly: same seed, same bytes.
        x, y = repr(float(event.x)), repr(float(event.y))
        writer.writerow((int(event.iteration), event.kind, x, y, event.object))
    return buffer.getvalue()


def summary_dict(result: RunResult, extra: dict | None = None) -> dict:
    """The summary.json content of a run: its spec, counts, wall time and full config."""
    spec = result.spec
    summary = {
        **spec.to_dict(),
        **{key: int(result.counts[key]) for key in COUNTS},
        "wall_seconds": float(result.wall_seconds),
        "batch_size": int(result.batch_size),
        "robot_iterations_per_second": float(result.robot_iterations_per_second),
        "config": result.config,
        "antnav_version": __version__,
        # where it was computed (never in the run cache key, COMPAT rule 2)
        "provenance": provenance(),
    }
    own = {k: int(v) for k, v in result.counts.items() if k not in COUNTS}
    if own:  # a controller's own events (issue 34); optional, so older folders still read
        summary["counts"] = own
    world = (result.config or {}).get("world")
    if world and "noise_seed" in world:
        from antnav.world.conditions import run_noise_seed

        # The seed the run's noise drew from (MODEL R10, R26): the one Simulation(seed=) used.
        summary["noise_seed_used"] = run_noise_seed(world["noise_seed"], spec.seed)
    summary.update(extra or {})
    return summary


def write_run(run_dir: Path, result: RunResult, extra: dict | None = None) -> Path:
    """Write a finished run's files into ``run_dir``; summary.json goes last.

    A failed run (``result.error``) gets error.txt instead of a summary, so it is not done.
    extra: more summary fields (a suite adds run_index, suite).
    """
    run_dir = Path(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    if result.error is not None:
        (run_dir / SUMMARY).unlink(missing_ok=True)
        atomic_write_text(run_dir / ERROR, result.error)
        return run_dir
    try:
        atomic_write_text(run_dir / EVENTS, events_csv(result.events))
        buffer = io.BytesIO()
        np.savez_compressed(buffer, poses=np.asarray(result.poses, dtype=np.float64))
        atomic_write_bytes(run_dir / TRAJECTORY, buffer.getvalue())
        (run_dir / ERROR).unlink(missing_ok=True)
        write_extras(run_dir, result)
        text = json.dumps(summary_dict(result, extra), indent=2, sort_keys=True) + "\n"
        atomic_write_text(run_dir / SUMMARY, text)
    except OSError:
        # A write failed (a full disk): no half of this run stays behind to be taken for
        # results, and a resume computes it again.
        _remove_run_files(run_dir)
        raise
    return run_dir


#: The files :func:`write_run` writes (the extras' too), removed when one of its writes fails.
_RUN_FILES = (SUMMARY, EVENTS, TRAJECTORY, BRAIN_STATE, CONTROLLER_STATE)


def _remove_run_files(run_dir: Path) -> None:
    for name in _RUN_FILES:
        with contextlib.suppress(OSError):  # the first error is the one to report
            (run_dir / name).unlink(missing_ok=True)


def write_extras(run_dir: Path, result: RunResult) -> None:
    """The diagnostics beside a run's summary: brain_state.npz (the brain's state summary,
    when the run kept one), not part of the run cache key; written before summary.json,
    like the data files. (How the run ends is judged when it is read:
    antnav.runs.endings.)"""
    if result.brain_state is not None:
        write_brain_state(run_dir, result.brain_state)
    if result.controller_state is not None:
        write_controller_state(run_dir, result.controller_state)


def is_done(run_dir: Path) -> bool:
    """True when ``run_dir`` holds a finished run (a readable summary and its data files)."""
    run_dir = Path(run_dir)
    try:
        summary = json.loads((run_dir / SUMMARY).read_text())
    except (OSError, ValueError):
        return False
    if not isinstance(summary, dict) or any(key not in summary for key in SUMMARY_KEYS):
        return False
    return (run_dir / EVENTS).is_file() and (run_dir / TRAJECTORY).is_file()


@dataclass(frozen=True)
class EventTable:
    """A run's events read back from events.csv, column by column."""

    iteration: np.ndarray  # int64
    kind: np.ndarray  # str
    x: np.ndarray  # float64, u
    y: np.ndarray  # float64, u
    object: np.ndarray  # str

    def of_kind(self, kind: str) -> np.ndarray:
        """Boolean mask of the events of one kind."""
        return self.kind == kind

    def __len__(self) -> int:
        return len(self.iteration)


def read_events(path: Path) -> EventTable:
    """Read events.csv; a malformed file raises ValueError naming the file and the line."""
    path = Path(path)
    rows = []
    with path.open(newline="") as handle:
        reader = csv.reader(handle)
        header = next(reader, None)
        if tuple(header or ()) != EVENT_COLUMNS:
            raise ValueError(f"{path}: header must be {','.join(EVENT_COLUMNS)}, got {header}")
        for line, row in enumerate(reader, start=2):
            # the world's kinds and the brain's, or a controller's own (an identifier)
            if len(row) != len(EVENT_COLUMNS) or not (
                row[1] in COUNT_KEYS or row[1].isidentifier()
            ):
                raise ValueError(f"{path}:{line}: bad event row {row}")
            try:
                rows.append((int(row[0]), row[1], float(row[2]), float(row[3]), row[4]))
            except ValueError as error:
                raise ValueError(f"{path}:{line}: bad event row {row}: {error}") from None
    columns = list(zip(*rows, strict=True)) if rows else [(), (), (), (), ()]
    return EventTable(
        iteration=np.array(columns[0], dtype=np.int64),
        kind=np.array(columns[1], dtype=str),
        x=np.array(columns[2], dtype=np.float64),
        y=np.array(columns[3], dtype=np.float64),
        object=np.array(columns[4], dtype=str),
    )


def read_summary(run_dir: Path) -> dict:
    """Read a run's summary.json (ValueError naming the file when unreadable)."""
    path = Path(run_dir) / SUMMARY
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError) as error:
        raise ValueError(f"{path}: cannot read the run summary: {error}") from None


def read_poses(run_dir: Path) -> np.ndarray:
    """Read a run's poses (iterations + 1, 3): x u, y u, heading rad."""
    with np.load(Path(run_dir) / TRAJECTORY, allow_pickle=False) as data:
        return data["poses"]


def csv_value(value) -> str:
    """A CSV cell of a results table: full precision (repr) for floats, empty for nan and
    None."""
    if value is None:
        return ""
    if isinstance(value, float):
        # float(): a numpy float's repr is "np.float64(0.5)" under numpy 2, not a number
        return "" if math.isnan(value) else repr(float(value))
    return str(value)


def csv_text(header, rows) -> str:
    """The CSV text (``\n`` line ends) of ``header`` and ``rows`` (iterables of cells,
    written by :func:`csv_value`): one rule for every table antnav writes."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(header)
    for row in rows:
        writer.writerow([csv_value(v) for v in row])
    return buffer.getvalue()
