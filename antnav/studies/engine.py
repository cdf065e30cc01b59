"""The study engine: Optuna ask/tell over fidelity stages, every trial a set of suites.

The first stage searches: trials are asked ``parallel`` at a time (a *wave*), all their
runs go to the backend together (both workers stay busy), packed into shared lockstep
batches whatever their values (:func:`antnav.runs.suite.plan_batches`, issue 23), and they
are told in number order when the wave ends. The wave size is part of the study: it shapes
the sampler's sequence. Each later stage runs the ``top`` best trials of the stage before at its
own size (confirmation), as trials of its own Optuna study in the same storage.

Determinism: a trial's sampler is seeded from (study seed, trial number) and sees exactly
the trials of earlier waves (finished) and the earlier trials of its own wave (running, TPE's
constant liar), so the same study file and seed give the same trials whether the study ran
in one session or was killed (kill -9) and resumed: a trial left running by a kill is
evaluated again with its stored values, and its runs that were already saved are read back
from the run cache (:mod:`antnav.studies.run_cache`). The pruning bound of a wave uses only
trials of earlier waves.

Pruning: the objective is a sum of terms ≥ 0, so after each suite the partial sum bounds
the trial's objective from below; a first-stage trial whose partial sum exceeds
``prune_factor`` × the best objective of earlier waves is pruned (its remaining suites do
not run).
"""

from __future__ import annotations

import contextlib
import json
import math
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from antnav.runs import backends
from antnav.runs.outdir import (
    LOCK_FILE,
    FolderLocked,
    OutputDirError,
    check_folder_kind,
    folder_lock,
)
from antnav.runs.provenance import provenance
from antnav.runs.results import atomic_write_text, remove_stale_temporaries
from antnav.runs.suite import Suite
from antnav.studies import toml_text
from antnav.studies.journal import JournalError, check_journal
from antnav.studies.objective import TrialResults
from antnav.studies.pool import StudyWorkers
from antnav.studies.run_cache import RunCache, run_key
from antnav.studies.study_file import Study
from antnav.studies.trial_suites import Stage, build_suite

JOURNAL = "journal.log"  # Optuna's journal file (JournalStorage)
STUDY_JSON = "study.json"  # the validated study file's data, compared on --resume
SENSITIVITY_JSON = "sensitivity.json"  # a sensitivity study's state (antnav.studies.sensitivity)
STUDY_TOML = "study.toml"  # the file it came from
SESSIONS = "sessions.jsonl"  # one line per session: wall time, trials, runs computed/reused
TRIALS_DIR = "trials"  # trials/<stage>/<NNNN>/<suite>/: each suite in the usual layout


class StudyStateError(RuntimeError):
    """The study folder holds another study, or a study without --resume."""


@dataclass
class StudyOutcome:
    """What a session of a study did."""

    out_dir: Path
    trials_done: int  # finished first-stage trials (complete, pruned or failed), all sessions
    trials_budget: int
    finished_here: int = 0
    confirmed_here: int = 0
    runs_computed: int = 0
    runs_reused: int = 0
    runs_failed: int = 0
    robot_iterations: int = 0
    cpu_seconds: float = 0.0  # CPU time of this process and its reaped workers (s)
    worker_seconds: float = 0.0  # wall time of the batches computed, summed (s)
    wall_seconds: float = 0.0
    stopped_by: str = "trials"  # "trials" | "hours"
    best: dict | None = None  # {"stage", "number", "value", "params"}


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

    @property
    def value(self) -> float:
        """The objective (the sum of the terms); NaN when a run failed."""
        return math.nan if self.error is not None else float(sum(self.terms.values()))


def stage_study_name(study: Study, stage_index: int) -> str:
    """The Optuna study name of a stage: the study's name, then name.stage for later ones."""
    if stage_index == 0:
        return study.name
    return f"{study.name}.{study.stages[stage_index].name}"


def open_storage(out_dir: Path, storage: str | None):
    """The study's storage: the journal file in the study folder, or an Optuna RDB URL."""
    if storage is not None:
        return storage
    from optuna.storages import JournalStorage
    from optuna.storages.journal import JournalFileBackend

    return JournalStorage(JournalFileBackend(str(Path(out_dir) / JOURNAL)))


def make_sampler(study: Study, number: int):
    """The sampler of trial ``number``: seeded from (study seed, number), so a resumed study
    draws what an uninterrupted one would."""
    import optuna

    seed = int(np.random.SeedSequence([study.seed, number]).generate_state(1)[0])
    if study.search.sampler == "random":
        return optuna.samplers.RandomSampler(seed=seed)
    return optuna.samplers.TPESampler(
        seed=seed, n_startup_trials=study.search.startup_trials, constant_liar=True
    )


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
    try:
        check_folder_kind(out_dir, state_path.name)
    except OutputDirError as error:
        raise StudyStateError(str(error)) from None
    if state_path.exists():
        if not resume:
            raise StudyStateError(
                f"{out_dir}: already holds a {kind}; pass --resume to continue it, "
                "or choose another --out"
            )
        try:
            stored = json.loads(state_path.read_text())
        except ValueError as error:
            raise StudyStateError(f"{state_path}: unreadable: {error}") from None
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


def prepare_study_dir(study: Study, out_dir: Path, resume: bool) -> None:
    """Create the study folder, or check it holds this very study when resuming."""
    meta = {"name": study.name, "study": json.loads(json.dumps(study.comparable()))}
    prepare_folder(out_dir, out_dir / STUDY_JSON, meta, study.path, resume)


class Engine:
    """Runs one study in one study folder (see the module docstring)."""

    def __init__(
        self,
        study: Study,
        out_dir: Path,
        storage: str | None = None,
        backend: str = "local",
        workers: int | None = None,
        address: str | None = None,
        show_progress: bool | None = None,
    ):
        import optuna

        optuna.logging.set_verbosity(optuna.logging.WARNING)
        self.study = study
        self.out_dir = Path(out_dir)
        self.backend = backend
        self.workers = workers or backends.default_workers()
        self.address = address
        self.show_progress = show_progress
        self.cache = RunCache(self.out_dir)
        self.pool = StudyWorkers(backend, self.workers, address)
        self._storage_url = storage
        self._storage = None
        self._bar = None
        self._bar_base = 0.0
        self._bar_desc = ""
        self._deadline = None

    @property
    def storage(self):
        """The Optuna storage, opened on first use (the journal needs the study folder)."""
        if self._storage is None:
            self._storage = open_storage(self.out_dir, self._storage_url)
        return self._storage

    def optuna_study(self, stage_index: int):
        """The Optuna study of a stage (created on first use)."""
        import optuna

        return optuna.create_study(
            storage=self.storage,
            study_name=stage_study_name(self.study, stage_index),
            direction="minimize",
            load_if_exists=True,
        )

    # --- one trial's suites ----------------------------------------------------------------

    def evaluate(
        self,
        points: list[dict],
        stage_index: int = 0,
        folder: str = "samples",
        numbers: list[int] | None = None,
    ) -> list[TrialEvaluation]:
        """Evaluate value sets (parameter label -> value) outside any Optuna study, all
        together over the workers, with the run cache; no pruning. Results go to
        ``folder/<stage>/NNNN/`` in the study folder (NNNN: the point's entry of ``numbers``,
        default its index in ``points``). For engines that choose their own points (the
        sensitivity study of issue 10, which evaluates its design a chunk at a time)."""
        numbers = list(range(len(points))) if numbers is None else list(numbers)
        if len(numbers) != len(points):
            raise ValueError(f"numbers: {len(numbers)} given for {len(points)} points")
        works = [
            self._work(stage_index, k, p, folder) for k, p in zip(numbers, points, strict=True)
        ]
        self._evaluate(works, stage_index, None)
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
                specs, self.study.search.batch_size, self.pool, on_progress=progress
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
                work.terms = self.study.objective.terms(results, done)
                work.means.update(
                    {
                        c.label: c.mean(results)
                        for c in self.study.objective.cells
                        if c.suite in done
                    }
                )
                if work.trial is not None:
                    work.trial.report(work.value, j)
                if bound is not None and j < len(names) - 1 and work.value > bound:
                    work.pruned = True
            live = [w for w in live if w.error is None and not w.pruned]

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

    # --- the stages ------------------------------------------------------------------------

    def search(self, budget: int, deadline: float | None, outcome: StudyOutcome) -> None:
        """The first stage: waves of asked trials until ``budget`` trials or the deadline."""
        from optuna.trial import Trial, TrialState

        self._deadline = deadline
        ostudy = self.optuna_study(0)
        parallel = self.study.search.parallel
        finished_states = (TrialState.COMPLETE, TrialState.PRUNED, TrialState.FAIL)
        trials = ostudy.get_trials(deepcopy=False)
        done = sum(t.state in finished_states for t in trials)
        self._open_bar(budget, min(done, budget), self.study.name)
        wave_seconds = None
        try:
            while True:
                trials = ostudy.get_trials(deepcopy=False)
                running = [t for t in trials if t.state == TrialState.RUNNING]
                done = sum(t.state in finished_states for t in trials)
                self._bar_base = float(done)
                self._postfix(ostudy)
                if not running and len(trials) >= budget:
                    outcome.stopped_by = "trials"
                    break
                now = time.monotonic()
                if deadline is not None and (
                    now >= deadline or (wave_seconds and now + wave_seconds > deadline)
                ):
                    outcome.stopped_by = "hours"
                    break
                first = min(t.number for t in running) if running else len(trials)
                wave_start = first - first % parallel
                wave_end = max(min(wave_start + parallel, budget), first + len(running))
                started = time.monotonic()
                # A trial left running by a kill is evaluated again with its stored values
                # (Optuna's Trial wraps a stored trial by its id).
                handles = [(t.number, Trial(ostudy, t._trial_id)) for t in running]
                for number in range(len(trials), wave_end):
                    ostudy.sampler = make_sampler(self.study, number)
                    trial = ostudy.ask()
                    handles.append((trial.number, trial))
                works = []
                for number, trial in sorted(handles, key=lambda h: h[0]):
                    ostudy.sampler = make_sampler(self.study, number)
                    values = {p.label: p.suggest(trial) for p in self.study.parameters}
                    work = self._work(0, number, values)
                    work.trial = trial
                    works.append(work)
                bound = self._bound(ostudy, wave_start)
                self._evaluate(works, 0, bound)
                for work in works:
                    self._tell(ostudy, work)
                    outcome.finished_here += 1
                wave_seconds = time.monotonic() - started
        finally:
            self._bar.close()
            self._bar = None
        trials = ostudy.get_trials(deepcopy=False)
        outcome.trials_done = sum(t.state in finished_states for t in trials)

    def _bound(self, ostudy, wave_start: int) -> float | None:
        from optuna.trial import TrialState

        factor = self.study.search.prune_factor
        if factor is None:
            return None
        values = [
            t.value
            for t in ostudy.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
            if t.number < wave_start
        ]
        return factor * min(values) if values else None

    def _postfix(self, ostudy) -> None:
        from optuna.trial import TrialState

        complete = ostudy.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
        if self._bar is None:
            return
        desc = self._bar_desc
        if complete:
            best = min(complete, key=lambda t: (t.value, t.number))
            desc += f" (best {best.value:.4g}, trial {best.number})"
        if self._deadline is not None:
            left = max(0.0, self._deadline - time.monotonic()) / 3600.0
            desc += f" [--hours: {left:.2f} h left]"
        self._bar.set_description_str(desc)

    def _tell(self, ostudy, work: TrialEvaluation) -> None:
        from optuna.trial import TrialState

        trial = work.trial
        trial.set_user_attr("terms", work.terms)
        trial.set_user_attr("means", work.means)
        if work.error is not None:
            trial.set_user_attr("error", work.error[-2000:])
            ostudy.tell(trial, state=TrialState.FAIL)
        elif work.pruned:
            ostudy.tell(trial, state=TrialState.PRUNED)
        else:
            ostudy.tell(trial, work.value)

    def confirm(self, stage_index: int, outcome: StudyOutcome) -> None:
        """A later stage: the ``top`` best trials of the stage before, at this stage's size."""
        import optuna
        from optuna.trial import TrialState

        stage: Stage = self.study.stages[stage_index]
        previous = self.optuna_study(stage_index - 1)
        ostudy = self.optuna_study(stage_index)
        complete = previous.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
        ranked = sorted(complete, key=lambda t: (t.value, t.number))[: stage.top]
        have = {t.user_attrs.get("from_trial") for t in ostudy.get_trials(deepcopy=False)}
        pending = [t for t in ranked if self._origin(t) not in have]
        if not pending:
            return
        works = []
        for t in pending:
            origin = self._origin(t)
            work = self._work(stage_index, origin, dict(t.params))
            work.from_trial = origin
            works.append(work)
        self._open_bar(len(works), 0, f"{self.study.name} {stage.name}")
        try:
            self._evaluate(works, stage_index, None)
        finally:
            self._bar.close()
            self._bar = None
        distributions = {p.label: p.distribution() for p in self.study.parameters}
        for work in works:
            attrs = {"from_trial": work.from_trial, "terms": work.terms, "means": work.means}
            if work.error is not None:
                attrs["error"] = work.error[-2000:]
            frozen = optuna.trial.create_trial(
                params=work.values,
                distributions=distributions,
                value=None if work.error else work.value,
                state=TrialState.FAIL if work.error else TrialState.COMPLETE,
                user_attrs=attrs,
            )
            ostudy.add_trial(frozen)
            outcome.confirmed_here += 1

    @staticmethod
    def _origin(trial) -> int:
        """The first-stage number of a trial (itself, or the one it confirms)."""
        return int(trial.user_attrs.get("from_trial", trial.number))

    def best(self) -> dict | None:
        """The best trial of the last stage that has one: stage, number, value, params."""
        from optuna.trial import TrialState

        for index in reversed(range(len(self.study.stages))):
            complete = self.optuna_study(index).get_trials(
                deepcopy=False, states=(TrialState.COMPLETE,)
            )
            if complete:
                best = min(complete, key=lambda t: (t.value, self._origin(t)))
                return {
                    "stage": self.study.stages[index].name,
                    "number": self._origin(best),
                    "value": best.value,
                    "params": dict(best.params),
                }
        return None


def run_study(
    study: Study,
    out_dir: Path,
    resume: bool = False,
    trials: int | None = None,
    hours: float | None = None,
    storage: str | None = None,
    backend: str = "local",
    workers: int | None = None,
    address: str | None = None,
    show_progress: bool | None = None,
    write_outputs: bool = True,
) -> StudyOutcome:
    """Run (or continue) ``study`` in ``out_dir``; writes the outputs at the end.

    trials: first-stage trials in all (default the file's search.trials).
    hours: stop asking new trials after this much wall time (h); the study can be resumed.
    The later stages run once the first stage has all its trials. The folder is locked
    while the study runs (:func:`study_lock`): a second session there is refused.
    """
    backends.check_backend(backend)
    if hours is not None and not (math.isfinite(hours) and hours > 0):
        raise ValueError(f"hours: must be > 0, got {hours!r}")
    if storage is not None:
        _check_storage(storage)
    with study_lock(out_dir, "calibration study"):
        return _run_study(
            study,
            out_dir,
            resume,
            trials,
            hours,
            storage,
            backend,
            workers,
            address,
            show_progress,
            write_outputs,
        )


@contextlib.contextmanager
def study_lock(out_dir: Path, what: str):
    """Hold ``out_dir``'s lock (:func:`antnav.runs.outdir.folder_lock`, as a suite does), or
    raise StudyStateError naming the process holding it. A folder that is another antnav
    kind is refused before the lock file is made in it."""
    try:
        check_folder_kind(out_dir, SENSITIVITY_JSON if "sensitivity" in what else STUDY_JSON)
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


def _run_study(
    study: Study,
    out_dir: Path,
    resume: bool,
    trials: int | None,
    hours: float | None,
    storage: str | None,
    backend: str,
    workers: int | None,
    address: str | None,
    show_progress: bool | None,
    write_outputs: bool,
) -> StudyOutcome:
    """:func:`run_study` once its arguments are checked and its folder locked."""
    out_dir = Path(out_dir)
    prepare_study_dir(study, out_dir, resume)
    if storage is None:
        try:
            note = check_journal(out_dir / JOURNAL)
        except JournalError as error:
            raise StudyStateError(str(error)) from None
        if note is not None:
            print(f"antnav: {note}", file=sys.stderr)
    engine = Engine(study, out_dir, storage, backend, workers, address, show_progress)
    budget = trials if trials is not None else study.search.trials
    outcome = StudyOutcome(out_dir, 0, budget)
    started = time.monotonic()
    cpu_started = _cpu_seconds()
    deadline = None if hours is None else started + hours * 3600.0
    session = time.strftime("%Y%m%dT%H%M%S")
    try:
        with engine.pool:
            engine.search(budget, deadline, outcome)
            if outcome.stopped_by == "trials":
                for index in range(1, len(study.stages)):
                    engine.confirm(index, outcome)
    finally:
        counts = engine.cache.counts
        outcome.runs_computed = counts.computed
        outcome.runs_reused = counts.reused
        outcome.runs_failed = counts.failed
        outcome.robot_iterations = counts.robot_iterations
        outcome.worker_seconds = counts.worker_seconds
        outcome.wall_seconds = time.monotonic() - started
        outcome.cpu_seconds = _cpu_seconds() - cpu_started
        _log_session(out_dir, session, backend, engine.workers, outcome)
    outcome.best = engine.best()
    if write_outputs:
        from antnav.studies.outputs import write_outputs as write

        write(engine)
    return outcome


def _check_storage(url: str) -> None:
    """Raise StudyStateError, before anything is written, when ``url`` is no usable RDB."""
    from optuna.storages import RDBStorage

    try:
        RDBStorage(url)
    except Exception as error:  # a bad URL, a missing driver, a database that refuses
        raise StudyStateError(f"--storage {url!r}: cannot open: {error}") from None


def _cpu_seconds() -> float:
    """CPU time (user + system, s) of this process and of the children it has reaped: the
    local workers, once the study's pool is closed."""
    import resource

    own = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def _log_session(out_dir: Path, session: str, backend: str, workers: int, outcome) -> None:
    record = {
        "session": session,
        "backend": backend,
        "workers": workers,
        "wall_seconds": round(outcome.wall_seconds, 3),
        "trials_finished": outcome.finished_here,
        "trials_confirmed": outcome.confirmed_here,
        "runs_computed": outcome.runs_computed,
        "runs_reused": outcome.runs_reused,
        "runs_failed": outcome.runs_failed,
        "robot_iterations": outcome.robot_iterations,
        "cpu_seconds": round(outcome.cpu_seconds, 3),
        "worker_seconds": round(outcome.worker_seconds, 3),
        "stopped_by": outcome.stopped_by,
        "provenance": provenance(),
    }
    path = out_dir / SESSIONS
    previous = path.read_text() if path.exists() else ""
    atomic_write_text(path, previous + json.dumps(record) + "\n")
