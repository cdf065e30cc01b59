"""Sensitivity study files (``tasks/studies/sensitivity_*.toml``), validated once.

Every problem is one :class:`~antnav.studies.files.StudyError` naming the file and the
key, before anything runs or is written. Keys::

    name = "sensitivity_p"           # optional, default: the file's stem
    description = "..."
    seed = 1                         # the design's seed (SALib)
    base = "defaults"                # or a calibration's best.toml (path beside this file):
                                     # the constants' base values, its other values fixed
    batch_size = 16                  # runs per lockstep batch
    chunk = 8                        # samples evaluated together (and saved) at a time
    cpu_hours = 2.5                  # optional ceiling: no new chunk once the CPU time of
                                     # every session (getrusage; a live pool's batches by
                                     # their summed wall time) plus the last chunk's would
                                     # pass it (may change on --resume)

    [method]
    name = "morris"                  # Morris elementary effects (default), "sobol", or
                                     # "oat" (one at a time: a sweep per constant)
    trajectories = 10                # Morris: r trajectories of k + 1 samples
    levels = 4                       # Morris: grid levels p (even); oat: levels per sweep
    samples = 64                     # Sobol: N base samples (N × (k + 2) evaluations)

    [constants]
    set = "P"                        # every P constant of MODEL §8 (sensitivity_space), or
                                     # "none": only the [constants.<field>] tables
    factors = [0.5, 2.0]             # range = base × factors, clipped to the field's bounds
    log = true                       # scale of the default ranges
    exclude = ["n_neurons"]          # leave these out
    systems = ["system2"]            # optional: the systems the constants apply to (default
                                     # every system); the others' runs keep one run key,
                                     # computed once for the whole design
    only = ["phi", "theta"]          # keep only these (e.g. a second stage)
    top_of = "../../logs/sens_p"     # or: the `top` most influential of a finished study
    top = 5
    [constants.lambda_max]           # any BrainConfig number field: its own range
    low = 4600.0
    high = 16000.0
    log = true

    [suites.table1]                  # a sample's suites: suite-file keys but runs and
    world = "empty"                  # iterations (set by [size]), name, seeds, record
    systems = ["system1", "system2"]

    [size]                           # every sample's runs
    runs = 3
    iterations = 80000
    seed = 1001                      # common random numbers: run i has seed + i everywhere
    [size.suites.cycles]             # optional, per suite: runs, iterations, seed
    runs = 10
    iterations = 3000

    [metrics.t1_collisions_s1_minus_s2]   # antnav.studies.sensitivity.metrics
    kind = "difference"
    suite = "table1"
    systems = ["system1", "system2"]
    metric = "collisions"
    paper_iterations = 150000

    [claims.table1_direction]        # a claim verdict per sample: a rule on one metric
    metric = "t1_collisions_s1_minus_s2"
    holds = "< 0"

    [base_point]                     # optional: the noise floor, the base values (every
    replicates = 4                   # constant at its base) on this many seed sets (>= 2):
    seed_stride = 1000               # replicate k's runs have seeds + k × seed_stride, in
                                     # every suite (replicate 0: the design's own seeds)
"""

from __future__ import annotations

import json
import math
import tomllib
from dataclasses import dataclass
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
from antnav.studies.plan import StudyPlan
from antnav.studies.sensitivity.metrics import ClaimRule, Metric, parse_claim, parse_metric
from antnav.studies.sensitivity.space import RANKING_JSON, base_values, constants_table
from antnav.studies.space import Parameter
from antnav.studies.trial_suites import Stage, build_suite
from antnav.toml_file import is_type

__all__ = ["RANKING_JSON", "SensitivityStudy", "load_sensitivity", "planned_iterations"]

METHODS = ("morris", "sobol", "oat")

_TOP_KEYS = {
    "name": str,
    "description": str,
    "seed": int,
    "base": str,
    "batch_size": int,
    "chunk": int,
    "method": dict,
    "constants": dict,
    "suites": dict,
    "size": dict,
    "metrics": dict,
    "claims": dict,
    "cpu_hours": (int, float),
    "base_point": dict,
}
_REQUIRED = ("suites", "size", "metrics")
_METHOD_KEYS = {"name": str, "trajectories": int, "levels": int, "samples": int}
_SIZE_KEYS = {"runs": int, "iterations": int, "seed": int, "suites": dict}
_SIZE_SUITE_KEYS = {"runs": int, "iterations": int, "seed": int}
_BASE_POINT_KEYS = {"replicates": int, "seed_stride": int}


@dataclass(frozen=True)
class Method:
    """The design and analysis: Morris (r trajectories, p levels), Sobol (N samples), or one
    at a time (p levels per constant's sweep)."""

    name: str = "morris"
    trajectories: int = 10
    levels: int = 4
    samples: int = 64


@dataclass(frozen=True)
class SensitivityStudy(StudyPlan):
    """A validated sensitivity study file (see the module docstring): its plan
    (:class:`~antnav.studies.plan.StudyPlan`: one stage, the ``[size]``; the constants as
    its parameters) with a method, metrics and claim verdicts."""

    method: Method
    metrics: dict[str, Metric]
    claims: dict[str, ClaimRule]
    base_source: str  # "defaults" or the best.toml's path as the study file gives it
    chunk: int
    comparable: dict  # what must not change for --resume
    cpu_hours: float | None = None  # the ceiling (None: the design decides)
    replicates: int = 0  # the base point's seed sets (0: no base point)

    @property
    def constants(self) -> tuple[Parameter, ...]:
        """The BrainConfig fields it varies: its parameters, each with its base value."""
        return self.parameters

    @property
    def stage(self) -> Stage:
        """The design's samples' size (stage 0; stages 1.. are the base point's replicates)."""
        return self.stages[0]

    def base(self) -> dict:
        """constant -> its base value (the base point; an int's rounded)."""
        return {c.label: c.value(math.nan) for c in self.constants}

    def values(self, units) -> dict:
        """constant -> value of one design row (unit coordinates in [0, 1])."""
        return {c.label: c.value(u) for c, u in zip(self.constants, units, strict=True)}


def load_sensitivity(path: Path | str, check: bool = True) -> SensitivityStudy:
    """Read and validate a sensitivity study file; raises StudyError (file and key named).

    check: also build the suites at the centre of the space (worlds loaded) and the brains
    at each end of every range, so a value the model rejects fails here."""
    path = Path(path)

    def fail(key, problem):
        raise StudyError(path, key, problem)

    data = read_top_table(path, fail, _TOP_KEYS, _REQUIRED)
    seed = data.get("seed", 1)
    if seed < 0:
        fail("seed", f"must be >= 0, got {seed}")
    for key in ("batch_size", "chunk"):
        if data.get(key, 1) <= 0:
            fail(key, f"must be > 0, got {data[key]}")

    cpu_hours = data.get("cpu_hours")
    if cpu_hours is not None and not (math.isfinite(cpu_hours) and cpu_hours > 0):
        fail("cpu_hours", f"must be a number > 0, got {cpu_hours!r}")
    method = _method(data.get("method", {}), fail)
    base_source, best = _base(path, data.get("base", "defaults"), fail)

    suites = {
        name: _with_base(template, best)
        for name, template in suite_templates(data["suites"], fail, "[size]").items()
    }

    bases = base_values(_best_overrides(best))
    constants = constants_table(path, data.get("constants", {}), bases, suites, fail)
    stage = _size(path, data["size"], suites, fail)
    replicates = _replicates(path, data.get("base_point"), stage, suites, fail)

    metrics = {}
    if not data["metrics"]:
        fail("metrics", "names no metric")
    for name, table in data["metrics"].items():
        # each metric has its figure, figures/NAME.png
        check_path_name(fail, f"metrics.{name}", name, "the metric's name")
        metrics[name] = parse_metric(name, table, suites, fail)
    claims = {
        name: parse_claim(name, table, metrics, fail)
        for name, table in data.get("claims", {}).items()
    }

    name = study_name(path, data, fail)
    comparable = {
        "file": {k: v for k, v in data.items() if k not in ("description", "chunk", "cpu_hours")},
        "base": best,
        # as a sensitivity.json written before constants were study parameters holds them
        "constants": [_as_stored(c) for c in constants],
    }
    study = SensitivityStudy(
        path=path,
        name=name,
        description=data.get("description", ""),
        seed=seed,
        suites=suites,
        stages=(stage, *replicates),
        parameters=constants,
        batch_size=data.get("batch_size", 16),
        method=method,
        metrics=metrics,
        claims=claims,
        base_source=base_source,
        chunk=data.get("chunk", 8),
        data=data,
        comparable=json.loads(json.dumps(comparable, default=str)),
        cpu_hours=None if cpu_hours is None else float(cpu_hours),
        replicates=len(replicates),
    )
    _probe(study, check)
    return study


def _as_stored(c: Parameter) -> dict:
    """A constant as sensitivity.json stores it for ``--resume`` (its keys unchanged)."""
    keys = ("low", "high", "base", "log", "kind", "clipped")
    return {"name": c.label, **{k: getattr(c, k) for k in keys}}


def _method(table: dict, fail) -> Method:
    for key, value in table.items():
        if key not in _METHOD_KEYS:
            fail(f"method.{key}", f"unknown key (known: {', '.join(sorted(_METHOD_KEYS))})")
        if not is_type(value, _METHOD_KEYS[key]):
            fail(f"method.{key}", f"wrong type: {value!r}")
    method = Method(**table)
    if method.name not in METHODS:
        fail("method.name", f"unknown method {method.name!r}; one of {', '.join(METHODS)}")
    if method.trajectories < 2:
        fail(
            "method.trajectories",
            f"must be >= 2 (SALib's confidence intervals), got {method.trajectories}",
        )
    if method.name == "oat" and method.levels < 2:
        fail("method.levels", f"must be >= 2 (the two ends of each range), got {method.levels}")
    if method.name != "oat" and (method.levels < 2 or method.levels % 2):
        fail("method.levels", f"must be an even number >= 2 (Morris), got {method.levels}")
    if method.samples < 2:
        fail("method.samples", f"must be >= 2, got {method.samples}")
    if method.name == "sobol" and method.samples & (method.samples - 1):
        fail("method.samples", f"Sobol's sequence needs a power of 2, got {method.samples}")
    return method


def _base(path: Path, base: str, fail) -> tuple[str, dict]:
    """("defaults", {}) or (the best.toml's path, its tables)."""
    if base == "defaults":
        return base, {}
    best_path = (path.parent / base).resolve()
    try:
        best = tomllib.loads(best_path.read_text())
    except OSError as error:
        fail("base", f"{base!r}: cannot read: {error.strerror or error} (or use 'defaults')")
    except tomllib.TOMLDecodeError as error:
        fail("base", f"{base!r}: not valid TOML: {error}")
    for key, value in best.items():
        if key not in ("overrides", "world_config", "world_params") or not isinstance(value, dict):
            fail(
                "base",
                f"{base!r}: unexpected table {key!r} (a best.toml has overrides, "
                "world_config, world_params)",
            )
    # As written in the study file (relative to it): the resolved path names one machine's
    # checkout, and the report is committed.
    return f"{base} (relative to the study file)", best


def _best_overrides(best: dict) -> dict:
    """field -> value of the best.toml's overrides (the first system naming a field)."""
    merged: dict = {}
    for table in best.get("overrides", {}).values():
        for key, value in table.items():
            merged.setdefault(key, value)
    return merged


def _with_base(template: dict, best: dict) -> dict:
    """The suite template with the best.toml's values fixed (the constants override them)."""
    for system, table in best.get("overrides", {}).items():
        if system in template.get("systems", []):
            own = template.setdefault("overrides", {}).setdefault(system, {})
            for key, value in table.items():
                own.setdefault(key, value)
    for key in ("world_config", "world_params"):
        for field_name, value in best.get(key, {}).items():
            template.setdefault(key, {}).setdefault(field_name, value)
    return template


def _size(path: Path, table: dict, suites: dict, fail) -> Stage:
    typed_table(path, "size", table, _SIZE_KEYS)
    for key in ("runs", "iterations"):
        if key not in table:
            fail(f"size.{key}", "missing (required)")
        if table[key] <= 0:
            fail(f"size.{key}", f"must be > 0, got {table[key]}")
    if table.get("seed", 0) < 0:
        fail("size.seed", "must be >= 0")
    own = {}
    for suite, sizes in table.get("suites", {}).items():
        if suite not in suites:
            fail(f"size.suites.{suite}", "not a suite of the study")
        if not isinstance(sizes, dict):
            fail(f"size.suites.{suite}", "expected a table")
        typed_table(path, f"size.suites.{suite}", sizes, _SIZE_SUITE_KEYS)
        for key, value in sizes.items():
            if value < (0 if key == "seed" else 1):
                fail(f"size.suites.{suite}.{key}", "out of range")
        own[suite] = dict(sizes)
    return Stage("sample", table["runs"], table["iterations"], seed=table.get("seed"), suites=own)


def _replicates(
    path: Path, table: dict | None, stage: Stage, suites: dict, fail
) -> tuple[Stage, ...]:
    """The base point's replicate stages (``[base_point]``): replicate k is the design's
    size with every suite's seed moved by k × seed_stride (k = 0: the design's seeds)."""
    if table is None:
        return ()
    typed_table(path, "base_point", table, _BASE_POINT_KEYS)
    replicates = table.get("replicates")
    if replicates is None or replicates < 2:
        fail("base_point.replicates", f"must be an integer >= 2, got {replicates!r}")
    stride = table.get("seed_stride")
    if stride is None or stride <= 0:
        fail("base_point.seed_stride", f"must be an integer > 0, got {stride!r}")
    longest = max(stage.size(name)[0] for name in suites)
    if stride < longest:
        # replicate k's seeds would overlap replicate k + 1's: not independent seed sets
        fail("base_point.seed_stride", f"must be >= the most runs of a suite ({longest})")
    out = []
    for k in range(replicates):
        own = {}
        for name, template in suites.items():
            runs, iterations, seed = stage.size(name)
            seed = template.get("seed", 1) if seed is None else seed
            own[name] = {"runs": runs, "iterations": iterations, "seed": seed + k * stride}
        # one folder, samples/base/NNNN (replicate k: number k), as the design's samples/sample
        out.append(Stage("base", stage.runs, stage.iterations, suites=own))
    return tuple(out)


def _probe(study: SensitivityStudy, check: bool) -> None:
    """Build every suite at the centre of the space (worlds too, when ``check``), then the
    brains with each constant at each end of its range, the others at the centre."""
    centre = {c.label: c.centre() for c in study.constants}
    trials = [(None, centre, check)]
    for varied in study.constants:
        for value in (varied.low, varied.high):
            end = varied.value(0.0 if value == varied.low else 1.0)
            trials.append((varied, {**centre, varied.label: end}, False))
    for varied, values, worlds in trials:
        for name, data in study.suite_data(study.stage, values).items():
            try:
                if worlds:
                    build_suite(data, study.path, check=True)
                else:
                    from antnav.runs.suite import suite_from_data

                    suite_from_data(data, study.path, check_worlds=False, check_brain=check)
            except SuiteError as error:
                if varied is not None:
                    raise StudyError(
                        study.path,
                        f"constants.{varied.label}",
                        f"value {values[varied.label]!r} rejected in suite {name!r}: "
                        f"{error.key}: {error.problem}",
                    ) from None
                if error.key in ("runs", "iterations", "seed"):
                    raise StudyError(
                        study.path, "size", f"suite {name!r}: {error.key}: {error.problem}"
                    ) from None
                raise StudyError(study.path, f"suites.{name}.{error.key}", error.problem) from None


def planned_iterations(study: SensitivityStudy) -> int:
    """Robot-iterations of one sample: Σ over suites of worlds × systems × runs × iterations."""
    total = 0
    for name, template in study.suites.items():
        runs, iterations, _seed = study.stage.size(name)
        worlds = template.get("world", [])
        count = len(worlds) if isinstance(worlds, list) else 1
        total += count * len(template.get("systems", [])) * runs * iterations
    return total
