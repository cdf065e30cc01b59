"""What a backend runs: one lockstep batch as plain data (its RunSpecs), run in a worker.

A worker builds its own worlds (composer environments cannot be pickled) and brain, and
sends back RunResults; a run's numbers depend only on its spec, never on the backend.
"""

from __future__ import annotations

import traceback
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from antnav.runs.batch import run_batch
from antnav.runs.spec import RunResult, RunSpec

#: How many times a batch whose worker died is run again on a fresh worker (both backends).
RETRIES = 1
#: How often the driver looks for finished batches and progress, s.
POLL_SECONDS = 0.25


@dataclass(frozen=True)
class BatchTask:
    """One lockstep batch to run: its specs and, for a batch of one, a recording path."""

    batch_id: int
    specs: tuple[RunSpec, ...]
    record_path: str | None = None
    recording_name: str = "antnav"


@dataclass
class BatchOutcome:
    """What came back: one result per spec, or the error that stopped the whole batch."""

    batch_id: int
    results: list[RunResult] | None
    error: str | None = None


def execute_batch(task: BatchTask, progress: Callable[[int], None] | None = None) -> BatchOutcome:
    """Run one batch (in a worker); any exception becomes the outcome's error, with traceback."""
    try:
        observer = None
        if task.record_path is not None:
            from antnav.recording import Recorder

            observer = Recorder(
                path=Path(task.record_path), run_index=0, recording_name=task.recording_name
            )
            observer.check()
        results = run_batch(list(task.specs), observer=observer, progress=progress)
        return BatchOutcome(task.batch_id, results)
    except Exception:
        return BatchOutcome(task.batch_id, None, traceback.format_exc(limit=6).strip())
