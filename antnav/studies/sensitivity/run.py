"""``antnav sensitivity``: global sensitivity of the claims to the paper's constants.

The paper says its constants "can vary over a wide range without degrading the system
performance" (MODEL §10) and shows nothing. A sensitivity study varies the constants
(:mod:`~antnav.studies.sensitivity.space`) over a SALib design
(:mod:`~antnav.studies.sensitivity.design`), evaluates every sample's suites on the study
evaluator (:class:`~antnav.studies.evaluator.Evaluator`: the same suites, run cache,
backends), reads its metrics (:mod:`~antnav.studies.sensitivity.metrics`), and writes the
indices and claim verdicts (:mod:`~antnav.studies.sensitivity.analysis`,
:mod:`~antnav.studies.sensitivity.outputs`).

Resume: samples are evaluated ``chunk`` at a time; each sample's values, metrics or error
go to ``samples/sample/NNNN/sample.json``, written atomically once its chunk is done, and
every run is in the run cache as soon as its batch ends. After a kill (even -9), ``--resume``
reads back the samples already written and the runs already cached, and evaluates the rest:
nothing is lost, and the analysis is that of an uninterrupted study.

A sample that fails (its values make a config invalid, a run fails, a metric cannot be
read) is recorded with its error, reported in sensitivity.md and left out of the analysis
together with its whole group (a Morris trajectory, a Sobol block), never silently.

The base point (``[base_point]``: every constant at its base, on several seed sets) is
evaluated before the design, into ``samples/base/NNNN/sample.json`` (replicate NNNN), so
even a study stopped early has its noise floor. A CPU ceiling (``cpu_hours``) closes the
local workers after every chunk, so getrusage counts their CPU time exactly, and starts no
chunk once the time of every session plus the last chunk's would pass it.
"""

from __future__ import annotations

import json
import math
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

from antnav.runs import backends
from antnav.runs.results import atomic_write_text
from antnav.runs.sessions import (
    INTERRUPTED,
    RUNNING,
    cpu_seconds,
    read_sessions,
    session_cpu_seconds,
)
from antnav.runs.suite import SuiteError, suite_from_data
from antnav.studies.evaluator import (
    Evaluator,
    Session,
    SessionCounts,
    StudyStateError,
    prepare_folder,
    study_lock,
)
from antnav.studies.objective import TrialResults
from antnav.studies.sensitivity.design import Design, make_design
from antnav.studies.sensitivity.study import SensitivityStudy

STATE_JSON = "sensitivity.json"  # what must not change for --resume
STUDY_TOML = "study.toml"
SAMPLES = "samples"
SAMPLE_JSON = "sample.json"


@dataclass
class SensitivityOutcome(SessionCounts):
    """What a session of a sensitivity study did (its runs and times: :class:`SessionCounts`),
    and every sample's record."""

    out_dir: Path
    design: Design
    records: dict[int, dict] = field(default_factory=dict)  # row -> sample.json
    base_records: dict[int, dict] = field(default_factory=dict)  # replicate -> sample.json
    evaluated_here: int = 0
    # "design" (every sample evaluated) | "hours" | "cpu_hours" | "samples" | "interrupted"
    stopped_by: str = "design"

    @property
    def failed(self) -> set[int]:
        return {r for r, rec in self.records.items() if rec.get("error") is not None}


def sample_dir(out_dir: Path, row: int) -> Path:
    return Path(out_dir) / SAMPLES / "sample" / f"{row:04d}"


def base_dir(out_dir: Path, replicate: int) -> Path:
    """The folder of the base point's replicate ``replicate`` (its seed set)."""
    return Path(out_dir) / SAMPLES / "base" / f"{replicate:04d}"


def report_problem(out_dir: Path) -> str | None:
    """Why ``--report`` cannot write a report from ``out_dir`` (it holds no sensitivity
    study), or None. A folder of another antnav kind is named as such."""
    from antnav.runs.outdir import OutputDirError, check_folder_kind

    try:
        check_folder_kind(out_dir, STATE_JSON)
    except OutputDirError as error:
        return str(error)
    if not (Path(out_dir) / STATE_JSON).is_file():
        return (
            f"--out {out_dir}: holds no sensitivity study ({STATE_JSON}); --report writes the "
            "report of a study's saved samples (run the study first, or give its folder)"
        )
    return None


def _prepare(study: SensitivityStudy, out_dir: Path, resume: bool) -> None:
    state = {"name": study.name, "study": study.comparable}
    prepare_folder(
        out_dir,
        out_dir / STATE_JSON,
        state,
        study.path,
        resume,
        kind="sensitivity study",
        changed="its file or base changed",
        require_empty=True,
    )


def _read_records(out_dir: Path, study: SensitivityStudy, design: Design) -> dict[int, dict]:
    """The samples already evaluated (their sample.json), checked against the design."""
    records = {}
    for row in range(len(design.units)):
        path = sample_dir(out_dir, row) / SAMPLE_JSON
        if not path.exists():
            continue
        record = json.loads(path.read_text())
        if record.get("values") != json.loads(json.dumps(study.values(design.units[row]))):
            raise StudyStateError(f"{path}: holds other values than the design's sample {row}")
        records[row] = record
    return records


def _read_base(out_dir: Path, study: SensitivityStudy) -> dict[int, dict]:
    """The base point's replicates already evaluated, checked against the base values."""
    records = {}
    for k in range(study.replicates):
        path = base_dir(out_dir, k) / SAMPLE_JSON
        if path.exists():
            record = json.loads(path.read_text())
            if record.get("values") != json.loads(json.dumps(study.base())):
                raise StudyStateError(f"{path}: holds other values than the base point's")
            records[k] = record
    return records


def _spent_before(out_dir: Path, session: str) -> float:
    """CPU seconds of every earlier session of the study (sessions.jsonl)."""
    history = read_sessions(out_dir)
    return sum(session_cpu_seconds(r) for r in history if r.get("session") != session)


def _invalid(study: SensitivityStudy, values: dict) -> str | None:
    """Why a sample's values make a suite invalid (a BrainConfig bound), or None."""
    for name, data in study.suite_data(study.stage, values).items():
        try:
            suite_from_data(data, study.path, check_worlds=False, check_brain=True)
        except SuiteError as error:
            return f"invalid config in suite {name!r}: {error.key}: {error.problem}"
    return None


def _metrics(study: SensitivityStudy, work) -> dict[str, float]:
    results = TrialResults({n: (work.suites[n], work.trial_dir / n) for n in work.suites})
    return {name: metric.value(results) for name, metric in study.metrics.items()}


def _measured(study: SensitivityStudy, work) -> dict:
    """``metrics`` and ``error`` of an evaluated sample: its run error, else its metrics
    (a metric that cannot be read is the sample's error)."""
    error, metrics = work.error, {}
    if error is None:
        try:
            metrics = _metrics(study, work)
        except (ValueError, KeyError, OSError) as problem:
            error = f"metric: {problem}"
    return {"metrics": metrics, "error": error}


def run_sensitivity(
    study: SensitivityStudy,
    out_dir: Path,
    resume: bool = False,
    backend: str = "local",
    workers: int | None = None,
    address: str | None = None,
    show_progress: bool | None = None,
    write_outputs: bool = True,
    max_samples: int | None = None,
    hours: float | None = None,
) -> SensitivityOutcome:
    """Run (or continue) ``study`` in ``out_dir`` and write its outputs.

    max_samples: evaluate at most this many new samples in this session (0: none, only
    write the outputs of the samples saved); the study can be resumed.
    hours: start no new chunk of samples after this much wall time (h); the outputs then
    analyse the whole groups evaluated so far, and ``resume`` continues the study. The
    folder is locked while the study runs: a second session there is refused."""
    if hours is not None and not (math.isfinite(hours) and hours > 0):
        raise ValueError(f"hours: must be > 0, got {hours!r}")
    backends.check_backend(backend)
    if max_samples == 0 and report_problem(out_dir) is not None:
        raise StudyStateError(report_problem(out_dir))
    with study_lock(out_dir, "sensitivity study", STATE_JSON):
        out_dir = Path(out_dir)
        _prepare(study, out_dir, resume)
        # show_progress False: the samples' progress bar is this module's, not the engine's
        engine = Evaluator(study, out_dir, backend, workers, address, False)
        return _sample(study, out_dir, engine, show_progress, write_outputs, max_samples, hours)


def _sample(
    study: SensitivityStudy,
    out_dir: Path,
    engine: Evaluator,
    show_progress: bool | None,
    write_outputs: bool,
    max_samples: int | None,
    hours: float | None,
) -> SensitivityOutcome:
    """:func:`run_sensitivity` once its folder is locked and prepared: the design's samples
    not saved yet, chunk by chunk through ``engine``, then the outputs."""
    design = make_design(study.method, [c.label for c in study.constants], study.seed)
    outcome = SensitivityOutcome(out_dir, design)
    outcome.records = _read_records(out_dir, study, design)
    todo = [r for r in range(len(design.units)) if r not in outcome.records]
    if max_samples is not None and len(todo) > max_samples:
        todo = todo[:max_samples]
        outcome.stopped_by = "samples"
    session = Session(
        engine, outcome, lambda: {"samples_evaluated": outcome.evaluated_here}, time.monotonic
    )
    deadline = session.deadline(hours)
    log = session.log
    ceiling = None if study.cpu_hours is None else study.cpu_hours * 3600.0
    before = _spent_before(out_dir, session.name) if ceiling is not None else 0.0
    last_chunk = 0.0

    def over_ceiling() -> bool:
        # this session's CPU: exact once the pool is closed after each chunk (reaped)
        return (
            ceiling is not None
            and before + cpu_seconds() - session.cpu_started + last_chunk > ceiling
        )

    from tqdm import tqdm

    show = sys.stderr.isatty() if show_progress is None else show_progress
    bar = tqdm(
        total=len(design.units),
        initial=len(outcome.records),
        desc=study.name,
        unit="sample",
        disable=not show,
        file=sys.stderr,
    )
    outcome.base_records = _read_base(out_dir, study)
    try:
        with engine.pool:
            base_todo = [k for k in range(study.replicates) if k not in outcome.base_records]
            if base_todo and max_samples != 0:
                if over_ceiling():
                    outcome.stopped_by = "cpu_hours"
                    todo = []
                else:
                    _evaluate_base(study, out_dir, engine, base_todo, outcome)
                    if ceiling is not None:
                        engine.pool.close()
                    log(RUNNING)
            for start in range(0, len(todo), study.chunk):
                if deadline is not None and time.monotonic() >= deadline:
                    outcome.stopped_by = "hours"
                    break
                if over_ceiling():
                    outcome.stopped_by = "cpu_hours"
                    break
                chunk_started = cpu_seconds()
                chunk = todo[start : start + study.chunk]
                runnable = []
                for row in chunk:
                    values = study.values(design.units[row])
                    problem = _invalid(study, values)
                    record = {"row": row, "units": design.units[row].tolist(), "values": values}
                    if problem is not None:
                        _save(out_dir, {**record, "metrics": {}, "error": problem}, outcome)
                    else:
                        runnable.append((row, values, record))
                works = engine.evaluate(
                    [v for _r, v, _rec in runnable], numbers=[r for r, _v, _rec in runnable]
                )
                for (_row, _values, record), work in zip(runnable, works, strict=True):
                    _save(out_dir, {**record, **_measured(study, work)}, outcome)
                bar.update(len(chunk))
                if ceiling is not None:
                    engine.pool.close()  # its workers reaped: getrusage now counts them
                    last_chunk = cpu_seconds() - chunk_started
                log(RUNNING)  # the line so far, replaced by the next: a kill -9 leaves its cost
    except BaseException:
        outcome.stopped_by = INTERRUPTED  # Ctrl-C, SIGTERM or an error: its line says so
        raise
    finally:
        bar.close()
        log(outcome.stopped_by)
    if write_outputs:
        from antnav.studies.sensitivity.outputs import write_outputs as write

        write(study, outcome)
    return outcome


def _evaluate_base(
    study: SensitivityStudy, out_dir: Path, engine: Evaluator, todo: list[int], outcome
) -> None:
    """Evaluate the base point's replicates ``todo`` together (replicate k: stage 1 + k, its
    own seed set) and save each one's metrics or error."""
    values = study.base()
    works = engine.evaluate(
        [values] * len(todo), stage_index=[1 + k for k in todo], numbers=list(todo)
    )
    for k, work in zip(todo, works, strict=True):
        seeds = {name: study.stages[1 + k].size(name)[2] for name in study.suites}
        record = {"replicate": k, "seeds": seeds, "values": values, **_measured(study, work)}
        path = base_dir(out_dir, k) / SAMPLE_JSON
        atomic_write_text(path, json.dumps(record, indent=1, sort_keys=True) + "\n")
        outcome.base_records[k] = record


def _save(out_dir: Path, record: dict, outcome: SensitivityOutcome) -> None:
    row = record["row"]
    path = sample_dir(out_dir, row) / SAMPLE_JSON
    atomic_write_text(path, json.dumps(record, indent=1, sort_keys=True) + "\n")
    outcome.records[row] = record
    outcome.evaluated_here += 1
