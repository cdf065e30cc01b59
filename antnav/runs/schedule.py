"""Running a whole suite: plan batches, skip finished runs, write each run as it ends.

Layout of a suite's output directory::

    suite.json  suite.toml            the validated suite and the file it came from (an
                                      overlay resolved: antnav.runs.overlay)
    <world>/world.json                the world's drawing, for figures
    <world>/<system>/run_NNN/         summary.json, events.csv, trajectory.npz (run.rrd)
    failures.txt                      when runs failed: which, and why
    sessions.jsonl                    one line per `antnav suite` session: wall and CPU
                                      time, counts; rewritten after every batch, so a
                                      killed session keeps what it did

A run is done when its summary.json is there (written last, atomically), so an
interrupted suite (Ctrl-C, kill -9) loses only the batches that were running, and
``resume`` runs exactly the runs that are not done. Runs another suite's folder already
holds (the same key: antnav.runs.reuse) can be copied from it instead of computed.
"""

from __future__ import annotations

import contextlib
import json
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from tqdm import tqdm

from antnav.errors import AntnavError
from antnav.runs import backends
from antnav.runs.drawing import world_drawing
from antnav.runs.layout import FAILURES, SUITE_JSON, SUITE_TOML, WORLD_JSON
from antnav.runs.outdir import folder_lock, stored_state
from antnav.runs.overlay import resolved_text
from antnav.runs.results import atomic_write_text, is_done, remove_stale_temporaries, write_run
from antnav.runs.reuse import check_donors, reuse_runs
from antnav.runs.sessions import (
    INTERRUPTED,
    RUNNING,
    check_sessions_file,
    cpu_seconds,
    log_session,
    session_name,
)
from antnav.runs.spec import RunResult
from antnav.runs.suite import PlannedRun, Suite, SuiteError, plan_batches


class SuiteStateError(AntnavError, RuntimeError):
    """The output directory holds another suite's results, or results without --resume."""


@dataclass
class SuiteOutcome:
    """What a suite run did."""

    out_dir: Path
    planned: int
    skipped: int  # already done (resume)
    finished: int
    reused: int = 0  # copied from another suite's folder (--reuse)
    reuse_refused: list = field(default_factory=list)  # reuse.Refused: donor runs not copied
    failures: dict[str, str] = field(default_factory=dict)  # run relpath -> error
    wall_seconds: float = 0.0
    robot_iterations: int = 0
    worker_seconds: float = 0.0  # the wall time of the batches computed here, summed (s)
    cpu_seconds: float = 0.0  # this process and its reaped workers (s)
    stopped_by: str = RUNNING  # "done", "failures" (some runs failed) or INTERRUPTED

    @property
    def ok(self) -> bool:
        return not self.failures

    def run_counts(self) -> dict[str, int]:
        """The runs and robot-iterations as a session's line names them."""
        return {
            "runs_finished": self.finished,
            "runs_skipped": self.skipped,
            "runs_reused": self.reused,
            "runs_failed": len(self.failures),
            "robot_iterations": self.robot_iterations,
        }


#: Keys of a suite that do not change its runs: where its file sits, what it says of itself,
#: and the paper's claims and values it is set beside. ``--resume`` ignores them and the
#: folder then keeps the suite file's (a corrected paper value needs no run again).
NOT_RUN_KEYS = ("source", "description", "claims", "reference", "reference_source")


def _comparable(meta: dict) -> dict:
    return {k: v for k, v in meta.items() if k not in NOT_RUN_KEYS}


def prepare_out_dir(suite: Suite, out_dir: Path, resume: bool) -> None:
    """Create the output directory, or check it holds this very suite when resuming.

    Raises SuiteStateError when it holds results and ``resume`` is False, or when it
    holds a different suite's results (the runs would not be comparable).
    """
    meta_path = out_dir / SUITE_JSON
    meta = json.loads(json.dumps(suite.to_dict()))  # as it reads back from JSON
    stored = stored_state(
        out_dir, meta_path, resume, SuiteStateError, "a suite's results", go_on="finish"
    )
    if stored is not None:
        if _comparable(stored) == _comparable(meta):
            remove_stale_temporaries(out_dir)  # of a driver killed mid-write
        if _comparable(stored) != _comparable(meta):
            differ = sorted(
                k
                for k in set(_comparable(stored)) | set(_comparable(meta))
                if stored.get(k) != meta.get(k)
            )
            raise SuiteStateError(
                f"{out_dir}: holds results of a different suite (differs in "
                f"{', '.join(differ)}); resume needs the same suite file"
            )
    out_dir.mkdir(parents=True, exist_ok=True)
    from antnav.world import load_world

    for world, label in zip(suite.worlds, suite.world_labels, strict=True):
        built = load_world(world, suite.world_params.get(label))  # the geometry the runs use
        drawing = json.dumps(world_drawing(built), indent=1) + "\n"
        atomic_write_text(out_dir / label / WORLD_JSON, drawing)
    # an overlay resolved: the folder holds the suite it ran, never an ``extends``
    atomic_write_text(out_dir / SUITE_TOML, resolved_text(suite.path, SuiteError))
    atomic_write_text(meta_path, json.dumps(meta, indent=2) + "\n")


def run_suite(
    suite: Suite,
    out_dir: Path,
    workers: int | None = None,
    backend: str = "local",
    address: str | None = None,
    resume: bool = False,
    show_progress: bool | None = None,
    locked: bool = False,
    reuse: Sequence[Path] = (),
) -> SuiteOutcome:
    """Run every run of ``suite`` that is not done yet, writing each as its batch ends.

    workers: processes (local) or CPUs of a local Ray instance; default the cores here.
    show_progress: a tqdm bar on stderr (runs done, time left); None shows it on a TTY.
    locked: the caller already holds ``out_dir``'s lock (:func:`antnav.runs.outdir.folder_lock`);
    else it is taken here, and a folder another suite is running in raises FolderLocked.
    A failing run is recorded in failures.txt with its error; the others go on.
    reuse: other suites' output folders; a run not done here that one of them holds (the
    same run key) is copied from it rather than computed (antnav.runs.reuse).
    """
    backends.check_backend(backend)
    out_dir = Path(out_dir)
    workers = workers or backends.default_workers()
    lock = contextlib.nullcontext() if locked else folder_lock(out_dir)
    with lock:
        return _run_suite(
            suite, out_dir, workers, backend, address, resume, show_progress, check_donors(reuse)
        )


def _run_suite(
    suite, out_dir, workers, backend, address, resume, show_progress, donors
) -> SuiteOutcome:
    check_sessions_file(out_dir)  # before anything is run or written, not after a batch
    prepare_out_dir(suite, out_dir, resume)
    planned = suite.planned_runs()
    pending = [run for run in planned if not is_done(out_dir / run.relpath)]
    outcome = SuiteOutcome(out_dir, len(planned), len(planned) - len(pending), 0)
    reused = reuse_runs(pending, out_dir, donors, suite.name)
    copied = {run.relpath for run in reused.copied}
    outcome.reused, outcome.reuse_refused = len(copied), reused.refused
    pending = [run for run in pending if run.relpath not in copied]
    batches = plan_batches(pending, suite.batch_size, workers)
    session = session_name()
    tasks = []
    for k, batch in enumerate(batches):
        record = batch[0].record
        tasks.append(
            backends.BatchTask(
                batch_id=k,
                specs=tuple(run.spec for run in batch),
                record_path=str(out_dir / batch[0].relpath / "run.rrd") if record else None,
                recording_name=f"antnav {suite.name} {batch[0].relpath}",
            )
        )
    by_id = dict(enumerate(batches))
    done_iterations = dict.fromkeys(by_id, 0)
    started = time.perf_counter()
    cpu_started = cpu_seconds()
    bar = tqdm(
        total=len(planned),
        initial=outcome.skipped + outcome.reused,
        unit="run",
        desc=suite.name,
        disable=(not sys.stderr.isatty()) if show_progress is None else not show_progress,
        bar_format="{desc}: {percentage:3.0f}%|{bar}| {n:.1f}/{total} runs [{elapsed}<{remaining}]",
        file=sys.stderr,
    )

    def on_progress(batch_id: int, iterations: int) -> None:
        done_iterations[batch_id] = iterations
        bar.n = (
            outcome.skipped
            + outcome.reused
            + sum(len(by_id[b]) * n / suite.iterations for b, n in done_iterations.items())
        )
        bar.refresh()

    if backend == "local":
        stream = backends.run_local(tasks, workers, on_progress)
    else:
        stream = backends.run_ray(tasks, workers, on_progress, address=address)

    def log(stopped_by: str) -> None:
        outcome.stopped_by = stopped_by
        outcome.wall_seconds = time.perf_counter() - started
        outcome.cpu_seconds = cpu_seconds() - cpu_started
        _log_session(out_dir, session, backend, workers, outcome)

    stopped_by = INTERRUPTED
    try:
        for batch_outcome in stream:
            runs = by_id[batch_outcome.batch_id]
            _write_batch(
                suite, out_dir, runs, batch_outcome, f"{session}-{batch_outcome.batch_id}", outcome
            )
            on_progress(batch_outcome.batch_id, suite.iterations)
            # A progress line per batch: a session killed by SIGKILL, or by the end of a
            # machine's time, still leaves what it computed and for how long.
            log(RUNNING)
        stopped_by = "failures" if outcome.failures else "done"
    finally:
        bar.close()
        _write_failures(out_dir, outcome.failures)
        log(stopped_by)
    return outcome


def _log_session(out_dir: Path, session: str, backend: str, workers: int, outcome) -> None:
    """This session's line in sessions.jsonl: wall time, counts, the batches' summed wall
    time (``worker_seconds``: CPU-seconds of the workers, one core each) and the CPU time of
    this process and the workers reaped so far (a local pool's, once it is closed: the
    final line). Speed is measured, and a resumed suite's time is the sum of its sessions;
    ``stopped_by`` "running" marks a progress line, which the next one replaces."""
    log_session(
        out_dir,
        session,
        outcome,
        backend=backend,
        workers=workers,
        stopped_by=outcome.stopped_by,
        **outcome.run_counts(),
    )


def _write_batch(
    suite: Suite,
    out_dir: Path,
    runs: list[PlannedRun],
    batch: backends.BatchOutcome,
    batch_id: str,
    outcome: SuiteOutcome,
) -> None:
    if batch.results is None:
        for run in runs:
            outcome.failures[run.relpath] = batch.error or "unknown error"
        return
    outcome.worker_seconds += batch.results[0].wall_seconds  # one batch, one clock
    for run, result in zip(runs, batch.results, strict=True):
        _write_one(suite, out_dir, run, result, batch_id, outcome)


def _write_one(suite, out_dir, run: PlannedRun, result: RunResult, batch_id, outcome) -> None:
    extra = {"suite": suite.name, "run_index": run.index, "batch_id": batch_id}
    write_run(out_dir / run.relpath, result, extra)
    if result.error is not None:
        outcome.failures[run.relpath] = result.error
    else:
        outcome.finished += 1
        outcome.robot_iterations += result.spec.iterations


def _write_failures(out_dir: Path, failures: dict[str, str]) -> None:
    path = out_dir / FAILURES
    if not failures:
        path.unlink(missing_ok=True)
        return
    text = "".join(
        f"{relpath}\n    " + error.replace("\n", "\n    ") + "\n"
        for relpath, error in sorted(failures.items())
    )
    atomic_write_text(path, text)
