"""The study evaluator: these runs at these values -> these metrics, with the run cache.

A study (a calibration, :mod:`antnav.studies.calibration`, or a sensitivity study,
:mod:`antnav.studies.sensitivity`) hands the evaluator sets of parameter values; each set
becomes the suites of a trial (:mod:`antnav.studies.trial_suites`), whose runs go to the
backend all together (both workers stay busy), are kept in the run cache
(:mod:`antnav.studies.run_cache`, never computed twice) and are linked into the trial's
folder in the usual suite layout; the trial's objective terms and cell means are then read
from them (:mod:`antnav.studies.objective`). The drivers decide which values to evaluate
(Optuna's sampler, a SALib design) and what to keep of the results.
"""

from __future__ import annotations

import contextlib
import json
import math
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from antnav import toml_text
from antnav.errors import AntnavError
from antnav.runs import backends
from antnav.runs.outdir import (
    LOCK_FILE,
    FolderLocked,
    OutputDirError,
    check_folder_kind,
    folder_lock,
    stored_state,
)
from antnav.runs.results import atomic_write_text, remove_stale_temporaries
from antnav.runs.sessions import check_sessions_file, cpu_seconds, log_session, session_name
from antnav.runs.suite import Suite
from antnav.studies.noise import NoiseSettings
from antnav.studies.objective import Objective, TrialResults
from antnav.studies.plan import StudyPlan
from antnav.studies.pool import StudyWorkers
from antnav.studies.run_cache import RunCache, run_key
from antnav.studies.trial_suites import build_suite

STUDY_TOML = "study.toml"  # the study file, copied into its folder
TRIALS_DIR = "trials"  # trials/<stage>/<NNNN>/<suite>/: each suite in the usual layout


class StudyStateError(AntnavError, RuntimeError):
    """The study folder holds another study, or a study without --resume."""


@dataclass
class TrialEvaluation:
    """One trial (a set of parameter values) evaluated in one stage: its suites, where its
    results are, its objective terms (label -> value) and cell means, or why it stopped."""

    number: int
    values: dict[str, Any]
    trial_dir: Path
    suites: dict[str, Suite]
    data: dict[str, dict]
    trial: Any = None  # the Optuna Trial (first stage), else None
    from_trial: int | None = None
    terms: dict[str, float] = field(default_factory=dict)
    means: dict[str, float] = field(default_factory=dict)
    pruned: bool = False
    error: str | None = None
    noise: dict | None = None  # the objective's bootstrap sd and interval (studies.noise)

    @property
    def value(self) -> float:
        """The objective (the sum of the terms); NaN when a run failed."""
        return math.nan if self.error is not None else float(sum(self.terms.values()))


def prepare_folder(
    out_dir: Path,
    state_path: Path,
    state: dict,
    study_file: Path,
    resume: bool,
    kind: str = "study",
    changed: str = "its file changed beyond search.trials, description and held_out",
    require_empty: bool = False,
) -> None:
    """Create a study folder holding ``state`` (JSON) and a copy of the study file, or, when
    resuming, check that ``state_path`` holds this very ``state``. StudyStateError otherwise
    (``kind`` and ``changed`` word its message); ``require_empty``: a folder with other files
    and no state is refused too. A folder of another antnav kind (a suite's, another kind
    of study's: :data:`antnav.runs.outdir.FOLDER_KINDS`) is refused, before any write."""
    stored = stored_state(out_dir, state_path, resume, StudyStateError, f"a {kind}", "continue")
    if stored is not None:
        if stored != state:
            raise StudyStateError(
                f"{out_dir}: holds a different {kind} ({changed}); resume needs the same study file"
            )
        remove_stale_temporaries(out_dir)  # of a session killed mid-write (we hold the lock)
    elif require_empty and out_dir.exists() and any(p.name != LOCK_FILE for p in out_dir.iterdir()):
        raise StudyStateError(f"{out_dir}: not empty and not a {kind} folder")
    out_dir.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out_dir / STUDY_TOML, study_file.read_text())
    atomic_write_text(state_path, json.dumps(state, indent=2, sort_keys=True) + "\n")


@contextlib.contextmanager
def study_lock(out_dir: Path, what: str, marker: str):
    """Hold ``out_dir``'s lock (:func:`antnav.runs.outdir.folder_lock`, as a suite does), or
    raise StudyStateError naming the process holding it. A folder that is another antnav
    kind (``marker``: the file marking this study's kind) is refused before the lock file is
    made in it."""
    try:
        check_folder_kind(out_dir, marker)
    except OutputDirError as error:
        raise StudyStateError(str(error)) from None
    try:
        lock = folder_lock(Path(out_dir), what)
        lock.__enter__()
    except FolderLocked as error:
        raise StudyStateError(str(error)) from None
    try:
        yield
    finally:
        lock.__exit__(None, None, None)


class Evaluator:
    """Evaluates value sets of one study in one study folder: their suites' runs, through
    the run cache and the study's workers (see the module docstring).

    study: the study's plan (:class:`~antnav.studies.plan.StudyPlan`: a calibration or a
    sensitivity study); backend, workers, address: where runs go (:mod:`antnav.runs.
    backends`); show_progress: the progress bar (default: on a terminal); objective, noise:
    a calibration's, scoring each trial (None: no terms, as for a sensitivity study).
    """

    def __init__(
        self,
        study: StudyPlan,
        out_dir: Path,
        backend: str = "local",
        workers: int | None = None,
        address: str | None = None,
        show_progress: bool | None = None,
        objective: Objective | None = None,
        noise: NoiseSettings | None = None,
    ):
        self.study = study
        self.objective = objective
        self.noise = noise
        self.out_dir = Path(out_dir)
        self.backend = backend
        self.workers = workers or backends.default_workers()
        self.address = address
        self.show_progress = show_progress
        self.cache = RunCache(self.out_dir)
        self.pool = StudyWorkers(backend, self.workers, address)
        self._bar = None
        self._bar_base = 0.0
        self._bar_desc = ""
        self._deadline = None

    # --- one trial's suites ----------------------------------------------------------------

    def evaluate(
        self,
        points: list[dict],
        stage_index: int | list[int] = 0,
        folder: str = "samples",
        numbers: list[int] | None = None,
    ) -> list[TrialEvaluation]:
        """Evaluate value sets (parameter label -> value) outside any Optuna study, all
        together over the workers, with the run cache; no pruning. Results go to
        ``folder/<stage>/NNNN/`` in the study folder (NNNN: the point's entry of ``numbers``,
        default its index in ``points``). ``stage_index``: the stage of every point, or one
        per point (a sensitivity study's base point: one seed set per stage). For engines
        that choose their own points (the sensitivity study, which evaluates its design a
        chunk at a time)."""
        numbers = list(range(len(points))) if numbers is None else list(numbers)
        if len(numbers) != len(points):
            raise ValueError(f"numbers: {len(numbers)} given for {len(points)} points")
        stages = [stage_index] * len(points) if isinstance(stage_index, int) else stage_index
        if len(stages) != len(points):
            raise ValueError(f"stage_index: {len(stages)} given for {len(points)} points")
        works = [
            self._work(s, k, p, folder) for s, k, p in zip(stages, numbers, points, strict=True)
        ]
        self._evaluate(works, stages[0] if stages else 0, None)
        return works

    def _work(
        self, stage_index: int, number: int, values: dict, folder: str = TRIALS_DIR
    ) -> TrialEvaluation:
        stage = self.study.stages[stage_index]
        trial_dir = self.out_dir / folder / stage.name / f"{number:04d}"
        data = self.study.suite_data(stage, values)
        suites = {name: build_suite(d, self.study.path, check=False) for name, d in data.items()}
        return TrialEvaluation(number, dict(values), trial_dir, suites, data)

    def _write_suite_dir(self, work: TrialEvaluation, name: str) -> Path:
        """The suite's folder in the usual layout (suite.toml, suite.json, world.json)."""
        from antnav.runs.drawing import world_drawing
        from antnav.runs.layout import SUITE_JSON, SUITE_TOML, WORLD_JSON
        from antnav.world import load_world

        suite = work.suites[name]
        out = work.trial_dir / name
        header = f"Suite {name!r} of trial {work.number} of study {self.study.name!r}."
        atomic_write_text(out / SUITE_TOML, toml_text.dumps(work.data[name], header))
        atomic_write_text(out / SUITE_JSON, json.dumps(suite.to_dict(), indent=2) + "\n")
        # A family world (MODEL R25) is drawn with the trial's own geometry.
        params = getattr(suite, "world_params", {})
        for world, label in zip(suite.worlds, suite.world_labels, strict=True):
            built = load_world(world, params[label]) if params.get(label) else load_world(world)
            drawing = json.dumps(world_drawing(built), indent=1) + "\n"
            atomic_write_text(out / label / WORLD_JSON, drawing)
        return out

    def _evaluate(
        self, works: list[TrialEvaluation], stage_index: int, bound: float | None
    ) -> None:
        """Run the works' suites one suite at a time (all works together), scoring after each
        and pruning (first stage) the works whose partial objective exceeds ``bound``."""
        names = list(self.study.suites)
        live = list(works)
        for j, name in enumerate(names):
            if not live:
                return
            specs = [run.spec for w in live for run in w.suites[name].planned_runs()]
            count = len(live)

            def progress(done, total, j=j, count=count):
                self._advance(count * (j + done / max(total, 1)) / len(names))

            failures = self.cache.ensure(
                specs, self.study.batch_size, self.pool, on_progress=progress
            )
            for work in live:
                out = self._write_suite_dir(work, name)
                for run in work.suites[name].planned_runs():
                    key = run_key(run.spec)
                    if key in failures:
                        work.error = f"{name}/{run.relpath}: {failures[key]}"
                    else:
                        self.cache.link(key, out / run.relpath)
                if work.error is not None:
                    atomic_write_text(work.trial_dir / "error.txt", work.error + "\n")
                    continue
                done = set(names[: j + 1])
                results = TrialResults(
                    {n: (work.suites[n], work.trial_dir / n) for n in names[: j + 1]}
                )
                if self.objective is not None:  # a calibration's; a sensitivity study reads
                    # its own metrics from the trial's folder
                    work.terms = self.objective.terms(results, done)
                    work.means.update(
                        {c.label: c.mean(results) for c in self.objective.cells if c.suite in done}
                    )
                    if j == len(names) - 1:
                        work.noise = self._noise(results, stage_index, work.number)
                if work.trial is not None:
                    work.trial.report(work.value, j)
                if bound is not None and j < len(names) - 1 and work.value > bound:
                    work.pruned = True
            live = [w for w in live if w.error is None and not w.pruned]

    def _noise(self, results: TrialResults, stage_index: int, number: int) -> dict | None:
        """The trial's objective noise, when the study asks for it (``[noise]``)."""
        from antnav.studies.noise import trial_noise

        if self.noise is None:
            return None
        return trial_noise(self.noise, self.objective, results, stage_index, number)

    # --- progress --------------------------------------------------------------------------

    def _advance(self, trials: float) -> None:
        if self._bar is not None:
            # Never backwards (a pruned trial leaves the wave's later suites).
            self._bar.n = max(self._bar.n, min(self._bar.total, self._bar_base + trials))
            self._bar.refresh()

    def _open_bar(self, total: int, initial: int, desc: str):
        from tqdm import tqdm

        show = sys.stderr.isatty() if self.show_progress is None else self.show_progress
        self._bar = tqdm(
            total=total,
            initial=initial,
            desc=desc,
            unit="trial",
            disable=not show,
            file=sys.stderr,
            bar_format="{desc}: {n:.1f}/{total} trials |{bar}| [{elapsed}<{remaining}]",
        )
        self._bar_desc = desc
        self._bar_base = float(initial)


@dataclass(kw_only=True)
class SessionCounts:
    """What one session of a study computed, as :meth:`Session.settle` writes it into the
    driver's outcome: runs computed, reused from the run cache and failed, robot-iterations,
    the batches' wall time summed (s), the CPU time of this process and its reaped workers
    (s), and the session's wall time (s)."""

    runs_computed: int = 0
    runs_reused: int = 0
    runs_failed: int = 0
    robot_iterations: int = 0
    worker_seconds: float = 0.0
    cpu_seconds: float = 0.0
    wall_seconds: float = 0.0

    def run_counts(self) -> dict[str, int]:
        """The runs and robot-iterations as a session's line names them."""
        return {
            "runs_computed": self.runs_computed,
            "runs_reused": self.runs_reused,
            "runs_failed": self.runs_failed,
            "robot_iterations": self.robot_iterations,
        }


class Session:
    """One session of a study (a process from start to stop) of ``engine`` (an
    :class:`Evaluator`: its folder, run cache, backend and workers): its name, its wall and
    CPU clocks, and its line in sessions.jsonl (:meth:`log`, the one writer of both
    drivers). ``outcome``: the driver's outcome, which :meth:`settle` fills; ``counts``:
    the driver's own counts at the time of a line (trials, samples); ``clock``: the wall
    clock (s), the driver's own ``time.monotonic`` (so a test can drive it)."""

    def __init__(
        self,
        engine: Evaluator,
        outcome: SessionCounts,
        counts: Callable[[], dict[str, int]] = dict,
        clock=time.monotonic,
    ):
        check_sessions_file(engine.out_dir)  # a folder in its place: refused before any trial
        self.engine = engine
        self.outcome = outcome
        self.counts = counts
        self.clock = clock
        self.name = session_name()
        self.started = clock()
        self.cpu_started = cpu_seconds()

    def deadline(self, hours: float | None) -> float | None:
        """The monotonic time at which ``hours`` of this session are over (None: none)."""
        return None if hours is None else self.started + hours * 3600.0

    def settle(self) -> None:
        """The runs computed, reused and failed, robot-iterations and worker time from the
        run cache's counts, and this session's wall and CPU time, into the outcome."""
        counts, outcome = self.engine.cache.counts, self.outcome
        outcome.runs_computed = counts.computed
        outcome.runs_reused = counts.reused
        outcome.runs_failed = counts.failed
        outcome.robot_iterations = counts.robot_iterations
        outcome.worker_seconds = counts.worker_seconds
        outcome.wall_seconds = self.clock() - self.started
        outcome.cpu_seconds = cpu_seconds() - self.cpu_started

    def log(self, stopped_by: str) -> None:
        """Settle the outcome and write this session's line in the study folder's
        sessions.jsonl: its runs, robot-iterations and times, the driver's own counts and
        ``stopped_by`` (``RUNNING`` for a progress line, replaced by the next)."""
        self.settle()
        engine = self.engine
        log_session(
            engine.out_dir,
            self.name,
            self.outcome,
            backend=engine.backend,
            workers=engine.workers,
            stopped_by=stopped_by,
            **self.counts(),
            **self.outcome.run_counts(),
        )
