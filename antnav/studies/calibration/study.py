"""Study files (``tasks/studies/*.toml``): what a study searches, runs and fits, validated once.

Every problem is one :class:`StudyError` naming the file and the key, before anything runs
or is written. Keys::

    name = "table1_fit"              # optional, default: the file's stem
    description = "..."
    seed = 1                         # the sampler's seed (TPE, fixed by default)
    held_out = ["Table I System 2", "Table II"]   # what the fit does not see (study.md)

    [search]
    trials = 60                      # trials of the first stage (--trials overrides)
    parallel = 2                     # trials asked together (keeps the workers busy)
    sampler = "tpe"                  # or "random"
    startup_trials = 10              # TPE's random start
    prune_factor = 3.0               # optional: prune a trial whose partial objective
                                     # exceeds this x the best finished one
    batch_size = 16                  # runs per lockstep batch

    [parameters.eta_r]               # one table per searched value (antnav.studies.space)
    target = "overrides"             # overrides | world_config | world_params | controllers
    systems = ["system1"]            # optional (overrides, controllers)
    low = 0.2
    high = 2.0
    log = true                       # optional; type = "int" for integers;
                                     # choices = [...] for a categorical value

    [suites.table1]                  # a trial's suites: suite-file keys but runs and
    world = "empty"                  # iterations (set by the stages)
    systems = ["system1"]

    [stages.screen]                  # the first stage runs every trial
    runs = 6
    iterations = 20000
    [stages.screen.suites.cycles]    # optional, per suite: runs, iterations, seed
    runs = 10
    [stages.confirm]                 # later stages run the `top` best of the one before
    runs = 30
    iterations = 150000
    top = 3

    [stages.rung2]                   # multi-fidelity: with max_top, the cut moves down
    runs = 32                        # the ranking while the next trial is within the
    iterations = 150000              # noise (antnav.studies.noise), up to max_top
    top = 8
    max_top = 12

    [noise]                          # bootstrap of each trial's seed-paired runs
    draws = 200                      # (0: off, else 2..100000); sd and interval: study.md
    level = 0.9
    seed = 1

    [[objective.cells]]              # antnav.studies.objective
    suite = "table1"
    system = "system1"
    metric = "collisions"
    paper = 72
    paper_iterations = 150000
    [[objective.claims]]
    name = "..."                     # a registered claim term, with its options
    suite = "cycles"
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

from antnav.path_names import check_path_name
from antnav.runs.suite import SuiteError
from antnav.studies.files import (
    StudyError,
    read_top_table,
    study_name,
    suite_templates,
    typed_table,
)
from antnav.studies.noise import MAX_DRAWS, NoiseSettings
from antnav.studies.objective import Objective, parse_objective
from antnav.studies.plan import StudyPlan
from antnav.studies.space import parse_parameter
from antnav.studies.trial_suites import Stage, applies, build_suite, suite_data

SAMPLERS = ("tpe", "random")
DEFAULT_SEED = 1
DEFAULT_BATCH_SIZE = 16  # runs per lockstep batch ([search] batch_size)

_TOP_KEYS = {
    "name": str,
    "description": str,
    "seed": int,
    "held_out": list,
    "search": dict,
    "parameters": dict,
    "suites": dict,
    "stages": dict,
    "objective": dict,
    "noise": dict,
}
_REQUIRED = ("parameters", "suites", "stages", "objective")
_SEARCH_KEYS = {
    "trials": int,
    "parallel": int,
    "sampler": str,
    "startup_trials": int,
    "prune_factor": (int, float),
    "batch_size": int,
}
_STAGE_KEYS = {
    "runs": int,
    "iterations": int,
    "top": int,
    "max_top": int,
    "seed": int,
    "suites": dict,
}
_NOISE_KEYS = {"draws": int, "level": (int, float), "seed": int}
_STAGE_SUITE_KEYS = {"runs": int, "iterations": int, "seed": int}


@dataclass(frozen=True)
class Search:
    """How the first stage searches (``[search]``; its ``batch_size`` is the plan's)."""

    trials: int = 20
    parallel: int = 2
    sampler: str = "tpe"
    startup_trials: int = 10
    prune_factor: float | None = None


@dataclass(frozen=True)
class Study(StudyPlan):
    """A validated calibration study file (see the module docstring for the keys): its
    plan (:class:`~antnav.studies.plan.StudyPlan`: suites, stages, parameters, batch size)
    with a search, an objective, what the fit holds out, and its noise."""

    search: Search
    objective: Objective
    held_out: tuple[str, ...]
    noise: NoiseSettings = field(default_factory=NoiseSettings)

    def comparable(self) -> dict:
        """What must not change for a study to be resumed (not the budget, nor the words)."""
        data = {k: v for k, v in self.data.items() if k not in ("description", "held_out")}
        search = {k: v for k, v in data.get("search", {}).items() if k != "trials"}
        return {**data, "search": search}


def load_study(path: Path | str, check: bool = True) -> Study:
    """Read and validate a study file; raises :class:`StudyError` (file and key named).

    check: also validate, as suites, a trial at each end of every parameter's range in every
    suite (worlds loaded, brains built), so that a value the model rejects fails here.
    """
    path = Path(path)

    def fail(key, problem):
        raise StudyError(path, key, problem)

    data = read_top_table(path, fail, _TOP_KEYS, _REQUIRED)
    seed = data.get("seed", DEFAULT_SEED)
    if seed < 0:
        fail("seed", f"must be >= 0, got {seed}")
    held_out = data.get("held_out", [])
    if not all(isinstance(h, str) for h in held_out):
        fail("held_out", "expected a list of strings")

    search = _search(path, data.get("search", {}))

    suites = suite_templates(data["suites"], fail, "stages, trials")

    if not data["parameters"]:
        fail("parameters", "names no parameter")
    parameters = tuple(
        parse_parameter(label, table, fail) for label, table in data["parameters"].items()
    )
    for parameter in parameters:
        if not any(applies(parameter, t, path) for t in suites.values()):
            fail(f"parameters.{parameter.label}", "sets no value in any suite of the study")
    seen = {}
    for parameter in parameters:
        key = (parameter.target, parameter.key, parameter.systems, parameter.worlds)
        if key in seen:
            fail(f"parameters.{parameter.label}", f"sets what parameters.{seen[key]} sets")
        seen[key] = parameter.label

    stages = _stages(path, data["stages"], suites)
    objective = parse_objective(data["objective"], suites, fail)
    noise = _noise(path, data.get("noise", {}))

    study = Study(
        path=path,
        name=study_name(path, data, fail),
        description=data.get("description", ""),
        seed=seed,
        search=search,
        parameters=parameters,
        suites=suites,
        stages=stages,
        batch_size=data.get("search", {}).get("batch_size", DEFAULT_BATCH_SIZE),
        objective=objective,
        held_out=tuple(held_out),
        data=data,
        noise=noise,
    )
    _probe(study, check)
    return study


def _search(path, table: dict) -> Search:
    typed_table(path, "search", table, _SEARCH_KEYS)
    if table.get("batch_size", DEFAULT_BATCH_SIZE) <= 0:
        raise StudyError(path, "search.batch_size", f"must be > 0, got {table['batch_size']}")
    search = Search(**{k: v for k, v in table.items() if k != "batch_size"})
    for key in ("trials", "parallel"):
        if getattr(search, key) <= 0:
            raise StudyError(path, f"search.{key}", f"must be > 0, got {getattr(search, key)}")
    if search.startup_trials < 0:
        raise StudyError(path, "search.startup_trials", "must be >= 0")
    if search.sampler not in SAMPLERS:
        problem = f"unknown sampler {search.sampler!r}; one of {SAMPLERS}"
        raise StudyError(path, "search.sampler", problem)
    factor = search.prune_factor
    if factor is not None and not (math.isfinite(factor) and factor >= 1):
        raise StudyError(path, "search.prune_factor", f"must be a number >= 1, got {factor!r}")
    return search


def _noise(path, table: dict) -> NoiseSettings:
    typed_table(path, "noise", table, _NOISE_KEYS)
    settings = NoiseSettings(**table)
    if settings.draws < 0 or settings.draws == 1 or settings.draws > MAX_DRAWS:
        raise StudyError(
            path,
            "noise.draws",
            f"must be 0 (off) or 2..{MAX_DRAWS} (bootstrap resamples per trial), "
            f"got {settings.draws}",
        )
    if not 0 < settings.level < 1:
        raise StudyError(path, "noise.level", f"must be in (0, 1), got {settings.level!r}")
    if settings.seed < 0:
        raise StudyError(path, "noise.seed", f"must be >= 0, got {settings.seed}")
    return NoiseSettings(settings.draws, float(settings.level), settings.seed)


def _stages(path, table: dict, suites: dict) -> tuple[Stage, ...]:
    def fail(key, problem):
        raise StudyError(path, key, problem)

    stages = []
    if not table:
        raise StudyError(path, "stages", "names no stage")
    for j, (name, entry) in enumerate(table.items()):
        where = f"stages.{name}"
        # its trials are written into the folder trials/NAME/
        check_path_name(fail, where, name, "the stage's name")
        if not isinstance(entry, dict):
            raise StudyError(path, where, f"expected a table, got {entry!r}")
        typed_table(path, where, entry, _STAGE_KEYS)
        for key in ("runs", "iterations"):
            if key not in entry:
                raise StudyError(path, f"{where}.{key}", "missing (required)")
            if entry[key] <= 0:
                raise StudyError(path, f"{where}.{key}", f"must be > 0, got {entry[key]}")
        if j == 0 and "top" in entry:
            raise StudyError(path, f"{where}.top", "the first stage runs every trial; no top")
        if j > 0 and entry.get("top", 0) <= 0:
            raise StudyError(path, f"{where}.top", "a later stage needs top > 0 (best trials)")
        if entry.get("seed", 0) < 0:
            raise StudyError(path, f"{where}.seed", "must be >= 0")
        if "max_top" in entry and ("top" not in entry or entry["max_top"] < entry["top"]):
            raise StudyError(path, f"{where}.max_top", "needs top, and must be >= top")
        own = {}
        for suite, sizes in entry.get("suites", {}).items():
            if suite not in suites:
                raise StudyError(path, f"{where}.suites.{suite}", "not a suite of the study")
            if not isinstance(sizes, dict):
                raise StudyError(path, f"{where}.suites.{suite}", "expected a table")
            typed_table(path, f"{where}.suites.{suite}", sizes, _STAGE_SUITE_KEYS)
            for key, value in sizes.items():
                if value < (0 if key == "seed" else 1):
                    raise StudyError(path, f"{where}.suites.{suite}.{key}", "out of range")
            own[suite] = dict(sizes)
        stages.append(
            Stage(
                name=name,
                runs=entry["runs"],
                iterations=entry["iterations"],
                top=entry.get("top"),
                max_top=entry.get("max_top"),
                seed=entry.get("seed"),
                suites=own,
            )
        )
    return tuple(stages)


def _probe(study: Study, check: bool) -> None:
    """Validate the suites of trials at the ends of every range, as suite files are.

    A suite error is named as the study's key: the parameter whose value it came from when
    the other ends pass, else the suite template's key.
    """
    base = {p.label: p.probe_values()[0] for p in study.parameters}
    for stage in study.stages:
        _check_suites(study, stage, base, None, check)
    for parameter in study.parameters:
        for value in parameter.probe_values()[1:]:
            values = {**base, parameter.label: value}
            _check_suites(study, study.stages[0], values, parameter, check)


def _controller_parameter(study: Study, stage: Stage, name: str, values: dict, probed, check):
    """The controller parameter a controller's refusal (its dry step) came from: the one
    probed, else the first when the suite builds without the controllers' params; None
    when the suite fails without them too (its own [controllers] table is at fault)."""
    own = [p for p in study.parameters if p.target == "controllers"]
    if not own:
        return None
    if probed is not None and probed.target == "controllers":
        return probed
    rest = tuple(p for p in study.parameters if p.target != "controllers")
    data = suite_data(name, study.suites[name], stage, rest, values, study.path)
    try:
        build_suite(data, study.path, check=check)
    except SuiteError:
        return None
    return own[0]


def _check_suites(study: Study, stage: Stage, values: dict, parameter, check: bool) -> None:
    for name, data in study.suite_data(stage, values).items():
        try:
            build_suite(data, study.path, check=check)
        except SuiteError as error:
            key = error.key
            head, last = key.split(".")[0], key.rsplit(".", 1)[-1]
            own = next(
                (
                    p
                    for p in study.parameters
                    if head == p.target and (last == p.key or key == p.target)
                ),
                None,
            )
            if own is None and head in ("controllers", "systems"):
                own = _controller_parameter(study, stage, name, values, parameter, check)
            if own is not None:
                value = values[own.label]
                raise StudyError(
                    study.path,
                    f"parameters.{own.label}",
                    f"value {value!r} rejected in suite {name!r}: {key}: {error.problem}",
                ) from None
            if key in ("runs", "iterations", "seed"):
                raise StudyError(
                    study.path, f"stages.{stage.name}", f"suite {name!r}: {key}: {error.problem}"
                ) from None
            raise StudyError(study.path, f"suites.{name}.{key}", error.problem) from None
