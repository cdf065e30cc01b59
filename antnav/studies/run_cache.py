"""A content-addressed store of runs: a run already computed is read back, never recomputed.

A run's key is :func:`antnav.runs.identity.run_key` (its spec, the configuration it resolves
to, the antnav version, a world file's content). Two trials that ask for the same run share
it; a resumed study finds every run that was written before a
kill. Each entry is a run directory in the usual layout (summary.json written last,
:mod:`antnav.runs.results`), at ``runs/<key[:2]>/<key>/`` in the study folder.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path

from antnav.runs import backends
from antnav.runs.identity import run_key
from antnav.runs.results import is_done, read_summary, write_run
from antnav.runs.spec import RunSpec
from antnav.runs.suite import PlannedRun, plan_batches
from antnav.studies.pool import StudyWorkers

CACHE_DIR = "runs"


@dataclass
class CacheCounts:
    """Runs of this session: computed here, or read back from the cache."""

    computed: int = 0
    reused: int = 0
    failed: int = 0
    robot_iterations: int = 0  # iterations of the runs computed here
    worker_seconds: float = 0.0  # wall time of the batches computed here, summed (s)


class RunCache:
    """The runs of a study folder, by key."""

    def __init__(self, root: Path):
        self.root = Path(root) / CACHE_DIR
        self.counts = CacheCounts()

    def path(self, key: str) -> Path:
        """Where run ``key`` is kept."""
        return self.root / key[:2] / key

    def has(self, key: str) -> bool:
        """Whether run ``key`` is finished and saved."""
        return is_done(self.path(key))

    def ensure(
        self,
        specs: Iterable[RunSpec],
        batch_size: int,
        pool: StudyWorkers,
        on_progress: Callable[[int, int], None] | None = None,
    ) -> dict[str, str]:
        """Make sure every spec's run is in the cache: compute the missing ones (each once,
        in lockstep batches over the study's workers ``pool``, runs of different trials or
        samples packed together), read back the others.

        Returns key -> error for the runs that failed (they are not cached, so a later call
        tries them again). on_progress(robot_iterations_done, robot_iterations_total).
        """
        wanted: dict[str, RunSpec] = {}
        for spec in specs:
            wanted.setdefault(run_key(spec), spec)
        missing = {key: spec for key, spec in wanted.items() if not self.has(key)}
        self.counts.reused += len(wanted) - len(missing)
        if not missing:
            return {}
        planned = [
            PlannedRun(spec=spec, world_label=spec.world, index=0, relpath=key)
            for key, spec in missing.items()
        ]
        batches = plan_batches(planned, batch_size, pool.workers)
        tasks = [
            backends.BatchTask(batch_id=k, specs=tuple(run.spec for run in batch))
            for k, batch in enumerate(batches)
        ]
        total = sum(run.spec.iterations for run in planned)
        done = dict.fromkeys(range(len(batches)), 0)

        def progress(batch_id: int, iterations: int) -> None:
            if batch_id not in done:  # a late message of an earlier call's batch
                return
            done[batch_id] = iterations * len(batches[batch_id])
            if on_progress is not None:
                on_progress(sum(done.values()), total)

        failures = {}
        for outcome in pool.run(tasks, progress):
            batch = batches[outcome.batch_id]
            if outcome.results is None:
                for run in batch:
                    failures[run.relpath] = outcome.error or "unknown error"
                continue
            for run, result in zip(batch, outcome.results, strict=True):
                if result.error is not None:
                    failures[run.relpath] = result.error
                    continue
                write_run(self.path(run.relpath), result, {"cache_key": run.relpath})
                self.counts.computed += 1
                self.counts.robot_iterations += result.spec.iterations
            if outcome.results:
                self.counts.worker_seconds += outcome.results[0].wall_seconds
        self.counts.failed += len(failures)
        return failures

    def link(self, key: str, run_dir: Path) -> None:
        """Make ``run_dir`` (a suite layout's run_NNN) show cached run ``key``: a relative
        symbolic link, so the study folder can be moved or committed whole."""
        run_dir = Path(run_dir)
        run_dir.parent.mkdir(parents=True, exist_ok=True)
        target = os.path.relpath(self.path(key), run_dir.parent)
        if run_dir.is_symlink() and os.readlink(run_dir) == target:
            return
        if run_dir.is_symlink() or run_dir.exists():
            run_dir.unlink()
        tmp = run_dir.with_name(f".{run_dir.name}.{os.getpid()}.link")
        tmp.unlink(missing_ok=True)
        os.symlink(target, tmp)
        os.replace(tmp, run_dir)  # atomic: a reader sees the old link or the new one

    def worker_seconds(self) -> float:
        """Worker time of every cached run (s): each run's share of its batch's wall time
        (its CPU time on an idle machine; more when the cores are shared)."""
        total = 0.0
        for summary_path in self.root.glob("*/*/summary.json"):
            summary = read_summary(summary_path.parent)
            total += summary["wall_seconds"] / max(1, summary.get("batch_size", 1))
        return total

    def robot_iterations(self) -> int:
        """Iterations of every cached run."""
        return sum(read_summary(p.parent)["iterations"] for p in self.root.glob("*/*/summary.json"))
