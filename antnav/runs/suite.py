"""Experiment suites: a TOML file naming worlds, systems, runs and the paper's values.

A suite file (``tasks/*.toml``) is data, validated once, before anything runs
(MODEL §10). Every problem is one :class:`SuiteError` naming the file and the key.

Keys (all at the top level unless said)::

    name = "table1"              # optional, default: the file's stem
    description = "..."          # optional
    world = "empty"              # a world name or MJCF path (relative to the suite file),
                                 # or a list of them
    systems = ["system1", "system2"]
    runs = 30                    # runs per system (and world)
    iterations = 150000          # iterations per run
    drive = "kinematic"          # optional (MODEL R6)
    starts = [0, 1, 2]           # optional: run i starts at starts[i mod len]; default the
                                 # world's three poses in turn (MODEL R9)
    seed = 1                     # optional base seed: run i has seed seed + i (MODEL R10)
    seeds = [...]                # or an explicit list, one per run
    batch_size = 16              # optional: runs stepped in lockstep per batch
    record = [0]                 # optional: run indices (per system) recorded to run.rrd
    claims = ["C3", "C2"]        # optional: the paper's claims this suite measures
                                 # (antnav.runs.paper_claims), in every world; or a table
                                 # per world: claims = { empty = ["C3"], risky = ["C4"] }.
                                 # Without it the report infers them (docs/CLAIMS.md).

    [overrides.system2]          # brain config overrides, per system (MODEL intro)
    phi_tilde = 0.007

    [world_config]               # world config overrides, every run (WorldConfig fields):
    sensor_range = 8.0           # R, u (MODEL R3; any world)
    target_return = "capture"    # consumed target returns: "capture" | "iterations" | "first"
    target_return_after = 500    # N of "iterations" / "first", 0..20000 (MODEL R8, R25)

    [world_params]               # a family world's geometry (MODEL R25; empty and risky
    arena_side = 60.0            # only; rich and MJCF files take none). With several worlds
    target_side = 1.0            # give one table per world: [world_params.risky] ...
    # empty:  arena_side (u, 30..100, default 40), target_side (u, 0.5..4, default 2),
    #         targets (centres as fractions of arena_side, default [[-0.25, 0.25],
    #         [0.25, -0.25]]; 1 to 8 of them)
    # risky:  arena_side, target_side as above, corridor_width (u, 4.1..10, default 6),
    #         gap_beside_block (u, 2.5..6, default 3.5), corner_angle (degrees, 30..90,
    #         default 60)

    [reference]                  # the paper's values, shown beside ours in the report
    source = "Antonelo et al. 2006, Table I"
    [reference.system1]          # (or [reference.<world>.<system>] with several worlds)
    runs = 30
    collisions = 72
    captures = 47
    monotonies = 5
"""

from __future__ import annotations

import codecs
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from antnav.runs.layout import run_relpath
from antnav.runs.paper_claims import CLAIM_IDS, CLAIMS
from antnav.runs.spec import DRIVES, SYSTEMS, RunSpec
from antnav.world.vocabulary import COUNT_KEYS, is_world_path, start_problem

DEFAULT_BATCH_SIZE = 16
DEFAULT_SEED = 1
DEFAULT_NEURONS = 12  # BrainConfig.n_neurons, l (MODEL P)

_TOP_KEYS = {
    "name": str,
    "description": str,
    "world": (str, list),
    "systems": list,
    "runs": int,
    "iterations": int,
    "drive": str,
    "starts": list,
    "seed": int,
    "seeds": list,
    "batch_size": int,
    "record": list,
    "claims": (list, dict),
    "overrides": dict,
    "world_config": dict,
    "world_params": dict,
    "reference": dict,
}
_REQUIRED = ("world", "systems", "runs", "iterations")
_REFERENCE_METRICS = tuple(COUNT_KEYS.values())
_REFERENCE_KEYS = {"runs": int, "note": str, **dict.fromkeys(_REFERENCE_METRICS, (int, float))}


class SuiteError(ValueError):
    """A suite file is invalid; the message names the file and the key."""

    def __init__(self, path: Path | str, key: str, problem: str):
        self.path = Path(path)
        self.key = key
        self.problem = problem
        super().__init__(f"{path}: {key}: {problem}")


@dataclass(frozen=True)
class PlannedRun:
    """One run of a suite: its spec, where its files go, and whether it is recorded."""

    spec: RunSpec
    world_label: str
    index: int  # the run's index within its (world, system)
    relpath: str  # run directory relative to the suite's output directory
    record: bool = False


@dataclass(frozen=True)
class Suite:
    """A validated suite file (see the module docstring for the keys)."""

    path: Path
    name: str
    description: str
    worlds: tuple[str, ...]  # as RunSpec.world (names, or resolved paths)
    world_labels: tuple[str, ...]  # names used in directories and tables
    systems: tuple[str, ...]
    runs: int
    iterations: int
    drive: str
    starts: tuple[int, ...] | None
    seeds: tuple[int, ...]
    batch_size: int
    record: tuple[int, ...]
    overrides: dict = field(default_factory=dict)  # system -> {key: value}
    world_config: dict = field(default_factory=dict)  # WorldConfig overrides, every run
    world_params: dict = field(default_factory=dict)  # world label -> family params (R25)
    reference: dict = field(default_factory=dict)  # world label -> system -> {metric: value}
    reference_source: str = ""
    world_start_counts: tuple[int, ...] = ()
    claims: dict | None = None  # world label -> claim ids (None: not given, inferred)

    def to_dict(self) -> dict[str, Any]:
        """Plain dict of the validated suite (written as suite.json beside its results;
        ``claims`` only when the suite file names them)."""
        data = {
            "name": self.name,
            "description": self.description,
            "source": str(self.path),
            "worlds": list(self.worlds),
            "world_labels": list(self.world_labels),
            "systems": list(self.systems),
            "runs": self.runs,
            "iterations": self.iterations,
            "drive": self.drive,
            "starts": None if self.starts is None else list(self.starts),
            "seeds": list(self.seeds),
            "record": list(self.record),
            "overrides": self.overrides,
            "world_config": self.world_config,
            # only when given, so a suite folder from before world families still resumes
            **({"world_params": self.world_params} if self.world_params else {}),
            "reference": self.reference,
            "reference_source": self.reference_source,
        }
        if self.claims is not None:
            data["claims"] = {label: list(ids) for label, ids in self.claims.items()}
        return data

    def planned_runs(self) -> list[PlannedRun]:
        """Every run of the suite, world by world, system by system, in run order.

        Run i of every system starts at pose i mod 3 (or ``starts[i mod len]``) and has seed
        ``seeds[i]``, so run i of two systems is a seed-paired comparison (MODEL R9, R10).
        """
        planned = []
        for world, label, n_starts in zip(
            self.worlds, self.world_labels, self.world_start_counts, strict=True
        ):
            for system in self.systems:
                for i in range(self.runs):
                    # MODEL R9: run i starts at pose i mod 3 (or the listed starts in turn).
                    start = self.starts[i % len(self.starts)] if self.starts else i % n_starts
                    spec = RunSpec(
                        world=world,
                        system=system,
                        drive=self.drive,
                        seed=self.seeds[i],
                        start=start,
                        iterations=self.iterations,
                        overrides=self.overrides.get(system, {}),
                        world_config=self.world_config,
                        world_params=self.world_params.get(label, {}),
                    )
                    planned.append(
                        PlannedRun(
                            spec=spec,
                            world_label=label,
                            index=i,
                            relpath=run_relpath(label, system, i),
                            record=i in self.record,
                        )
                    )
        return planned


def _type_name(expected) -> str:
    types = expected if isinstance(expected, tuple) else (expected,)
    names = {str: "a string", int: "an integer", float: "a number", list: "a list", dict: "a table"}
    return " or ".join(names[t] for t in types)


def _is_type(value, expected) -> bool:
    types = expected if isinstance(expected, tuple) else (expected,)
    if isinstance(value, bool):
        return bool in types
    return isinstance(value, types)


def _int_list(path, key, values, minimum=None) -> tuple[int, ...]:
    for j, value in enumerate(values):
        if isinstance(value, bool) or not isinstance(value, int):
            raise SuiteError(path, f"{key}[{j}]", f"expected an integer, got {value!r}")
        if minimum is not None and value < minimum:
            raise SuiteError(path, f"{key}[{j}]", f"must be >= {minimum}, got {value}")
    return tuple(values)


def resolve_world(path: Path, value: str) -> tuple[str, str]:
    """(RunSpec.world, label) of a suite's world entry: a name, or a path beside the file."""
    if is_world_path(value):
        world = Path(value)
        if not world.is_absolute():
            world = (path.parent / world).resolve()
        return str(world), world.stem
    return value, value


def _check_world(path: Path, key: str, world: str, params=None, params_key="") -> int:
    """Load the world (with its family parameters) to check it; returns its start poses."""
    from antnav.world import load_world
    from antnav.world.errors import WorldParamError

    try:
        spec = load_world(world, params)
    except WorldParamError as error:
        raise SuiteError(path, f"{params_key}.{error.key}", error.problem) from None
    except Exception as error:  # any failure to load is the suite's problem, named
        raise SuiteError(path, key, f"unknown or invalid world {world!r}: {error}") from None
    return len(spec.starts)


def _check_params(path: Path, world: str, params: dict, params_key: str) -> None:
    """Validate family parameters without building the world (``check_worlds=False``)."""
    from antnav.world.errors import WorldParamError
    from antnav.world.families import FAMILIES, family_params, no_params_error

    try:
        if world in FAMILIES:
            family_params(world, params)
        elif params:
            raise no_params_error(world, params)
    except WorldParamError as error:
        raise SuiteError(path, f"{params_key}.{error.key}", error.problem) from None


def _world_params(path: Path, table: dict, labels: list[str]) -> tuple[dict, dict]:
    """The ``[world_params]`` table as (label -> params, label -> key prefix for errors).

    One world: its keys directly (or a ``[world_params.<world>]`` table); several worlds:
    one table per world (MODEL R25).
    """
    per_world = {k: v for k, v in table.items() if k in labels and isinstance(v, dict)}
    flat = {k: v for k, v in table.items() if k not in per_world}
    if per_world and flat:
        key = sorted(flat)[0]
        raise SuiteError(
            path, f"world_params.{key}", "give either parameters or [world_params.<world>] tables"
        )
    if flat:
        if len(labels) > 1:
            raise SuiteError(
                path,
                f"world_params.{sorted(flat)[0]}",
                f"with several worlds ({', '.join(labels)}), give [world_params.<world>]",
            )
        return {labels[0]: flat}, {labels[0]: "world_params"}
    return (
        {label: dict(values) for label, values in per_world.items()},
        {label: f"world_params.{label}" for label in per_world},
    )


def validate_overrides(system: str, overrides: dict[str, Any]) -> None:
    """Raise :class:`antnav.brain.ConfigError` (its ``key`` the offending field) unless
    ``overrides`` are valid brain config for ``system``."""
    import dataclasses

    from antnav.brain import BrainConfig, ConfigError, preset

    known = {f.name for f in dataclasses.fields(BrainConfig)}
    for key in overrides:
        if key not in known:
            raise ConfigError(
                f"unknown brain config key (known: {', '.join(sorted(known))})", key=key
            )
    try:
        preset(system, **overrides)
    except ConfigError as error:
        if error.key is None:
            raise ConfigError(str(error), key="overrides") from None
        raise


def validate_world_config(values: dict[str, Any]) -> None:
    """Raise :class:`antnav.world.config.WorldConfigError` (its ``key`` the offending field)
    unless ``values`` are valid world config overrides."""
    import dataclasses

    from antnav.world import WorldConfig
    from antnav.world.config import WorldConfigError

    known = {f.name for f in dataclasses.fields(WorldConfig)}
    for key in values:
        if key not in known:
            raise WorldConfigError(
                key, f"unknown world config key (known: {', '.join(sorted(known))})"
            )
    WorldConfig.from_dict(values)


def _problem(check, *args) -> str | None:
    try:
        check(*args)
    except ValueError as error:
        return f"{getattr(error, 'key', None) or 'config'}: {error}"
    return None


def check_overrides(system: str, overrides: dict[str, Any]) -> str | None:
    """Compatibility: :func:`validate_overrides` as None or "key: problem"."""
    return _problem(validate_overrides, system, overrides)


def check_world_config(values: dict[str, Any]) -> str | None:
    """Compatibility: :func:`validate_world_config` as None or "key: problem"."""
    return _problem(validate_world_config, values)


def _check_name(path: Path, name: str) -> None:
    """The name becomes the default output directory logs/NAME: one plain path component."""
    if (
        not name
        or name in (".", "..")
        or name.startswith(".")
        or any(c in name for c in "/\\")
        or not name.isprintable()
    ):
        raise SuiteError(
            path,
            "name",
            f"must be a plain folder name (no '/', '\\', leading '.' or control characters), "
            f"got {name!r}",
        )


def _check_memory(path, runs, iterations, n_worlds, neurons: dict, batch: int) -> None:
    """SuiteError naming the size at fault when the suite cannot fit in memory here."""
    from antnav.runs import budget

    planned = runs * n_worlds * len(neurons)
    for system, n_neurons in neurons.items():
        if isinstance(n_neurons, bool) or not isinstance(n_neurons, int):
            continue  # the brain's validation names it
        needed = budget.suite_bytes(planned, batch, 1, iterations, n_neurons)
        # Blame the size that contributes most.
        parts = {
            "runs": planned * budget.PLANNED_RUN_BYTES,
            "iterations": batch * 2 * (iterations + 1) * budget.POSE_BYTES,
            f"overrides.{system}.n_neurons": budget.run_bytes(0, n_neurons) * batch,
        }
        key = max(parts, key=parts.get)
        what = f"runs = {runs}, iterations = {iterations}" + (
            f", n_neurons = {n_neurons}" if n_neurons != DEFAULT_NEURONS else ""
        )
        try:
            budget.check_fits(key, needed, f"the suite ({what})")
        except budget.TooBig as error:
            raise SuiteError(path, key, str(error)) from None


def load_suite(path: Path | str, check_worlds: bool = True, check_brain: bool = True) -> Suite:
    """Read and validate a suite file; raises :class:`SuiteError` (file and key named).

    check_worlds / check_brain: load each world and build a brain of each system with its
    overrides, so that an unknown world or bad override fails here, before anything runs.
    """
    path = Path(path)
    try:
        raw = path.read_bytes()
        if raw.startswith(codecs.BOM_UTF8):
            raise SuiteError(path, "(file)", BOM_PROBLEM)
        data = tomllib.loads(raw.decode("utf-8"))
    except OSError as error:
        raise SuiteError(path, "(file)", f"cannot read: {error.strerror or error}") from None
    except UnicodeDecodeError as error:
        raise SuiteError(
            path, "(file)", f"not a UTF-8 text file (byte {error.start}: {error.reason})"
        ) from None
    except tomllib.TOMLDecodeError as error:
        raise SuiteError(path, "(syntax)", f"not valid TOML: {error}") from None
    return suite_from_data(data, path, check_worlds=check_worlds, check_brain=check_brain)


#: A TOML file that begins with a byte-order mark (some Windows editors write one).
BOM_PROBLEM = (
    "starts with a UTF-8 byte-order mark (BOM, bytes EF BB BF), which TOML does not allow; "
    "save the file as UTF-8 without BOM"
)


def suite_from_data(
    data: dict, path: Path | str, check_worlds: bool = True, check_brain: bool = True
) -> Suite:
    """Validate a suite given as data (a suite file's parsed TOML); raises :class:`SuiteError`.

    path: where the data comes from (named in errors; relative world paths resolve beside
    it). A study's trials are suites made as data (:mod:`antnav.studies.trial_suites`).
    """
    path = Path(path)
    for key, value in data.items():
        if key not in _TOP_KEYS:
            raise SuiteError(path, key, f"unknown key (known: {', '.join(sorted(_TOP_KEYS))})")
        if not _is_type(value, _TOP_KEYS[key]):
            raise SuiteError(path, key, f"expected {_type_name(_TOP_KEYS[key])}, got {value!r}")
    for key in _REQUIRED:
        if key not in data:
            raise SuiteError(path, key, "missing (required)")

    for key in ("runs", "iterations"):
        if data[key] <= 0:
            raise SuiteError(path, key, f"must be > 0, got {data[key]}")
    runs, iterations = data["runs"], data["iterations"]
    # Before anything is built from them (a seed per run): sizes no machine can hold.
    _check_memory(path, runs, iterations, 1, {"": 12}, 1)
    if "name" in data:
        _check_name(path, data["name"])

    world_entries = data["world"] if isinstance(data["world"], list) else [data["world"]]
    if not world_entries:
        raise SuiteError(path, "world", "names no world")
    worlds, labels, start_counts = [], [], []
    for j, entry in enumerate(world_entries):
        key = "world" if isinstance(data["world"], str) else f"world[{j}]"
        if not isinstance(entry, str):
            raise SuiteError(path, key, f"expected a string, got {entry!r}")
        world, label = resolve_world(path, entry)
        if label in labels:
            raise SuiteError(path, key, f"world {label!r} listed twice")
        worlds.append(world)
        labels.append(label)
    world_params, params_keys = _world_params(path, data.get("world_params", {}), labels)
    for j, (world, label) in enumerate(zip(worlds, labels, strict=True)):
        key = "world" if isinstance(data["world"], str) else f"world[{j}]"
        params, params_key = world_params.get(label, {}), params_keys.get(label, "")
        if check_worlds:
            start_counts.append(_check_world(path, key, world, params, params_key))
        else:
            start_counts.append(3)
            _check_params(path, world, params, params_key)

    systems = data["systems"]
    if not systems:
        raise SuiteError(path, "systems", "names no system")
    for j, system in enumerate(systems):
        if system not in SYSTEMS:
            raise SuiteError(path, f"systems[{j}]", f"unknown system {system!r}; one of {SYSTEMS}")
    if len(set(systems)) != len(systems):
        raise SuiteError(path, "systems", f"a system is listed twice: {systems}")

    drive = data.get("drive", "kinematic")
    if drive not in DRIVES:
        raise SuiteError(path, "drive", f"unknown drive {drive!r}; one of {DRIVES}")

    starts = None
    if "starts" in data:
        starts = _int_list(path, "starts", data["starts"], minimum=0)
        if not starts:
            raise SuiteError(path, "starts", "is empty")
        for j, start in enumerate(starts):
            for label, count in zip(labels, start_counts, strict=True):
                problem = start_problem(start, count)
                if problem:
                    raise SuiteError(path, f"starts[{j}]", f"world {label!r} {problem}")

    if "seed" in data and "seeds" in data:
        raise SuiteError(path, "seeds", "give either seed (a base) or seeds (a list), not both")
    if "seeds" in data:
        seeds = _int_list(path, "seeds", data["seeds"], minimum=0)
        if len(seeds) != runs:
            raise SuiteError(path, "seeds", f"lists {len(seeds)} seeds for runs = {runs}")
        if len(set(seeds)) != len(seeds):
            raise SuiteError(path, "seeds", "a seed is listed twice")
    else:
        base = data.get("seed", DEFAULT_SEED)
        if base < 0:
            raise SuiteError(path, "seed", f"must be >= 0, got {base}")
        seeds = tuple(base + i for i in range(runs))

    batch_size = data.get("batch_size", DEFAULT_BATCH_SIZE)
    if batch_size <= 0:
        raise SuiteError(path, "batch_size", f"must be > 0, got {batch_size}")

    record = _int_list(path, "record", data.get("record", []), minimum=0)
    for j, index in enumerate(record):
        if index >= runs:
            raise SuiteError(path, f"record[{j}]", f"run index {index} >= runs = {runs}")

    overrides = {}
    for system, table in data.get("overrides", {}).items():
        if system not in systems:
            raise SuiteError(
                path, f"overrides.{system}", f"not one of this suite's systems {systems}"
            )
        if not isinstance(table, dict):
            raise SuiteError(path, f"overrides.{system}", f"expected a table, got {table!r}")
        if check_brain:
            try:
                validate_overrides(system, table)
            except ValueError as error:
                raise SuiteError(path, f"overrides.{system}.{error.key}", str(error)) from None
        overrides[system] = dict(table)

    world_config = dict(data.get("world_config", {}))
    if check_brain and world_config:
        try:
            validate_world_config(world_config)
        except ValueError as error:
            raise SuiteError(path, f"world_config.{error.key}", str(error)) from None

    reference, source = _reference(path, data.get("reference", {}), labels, systems)
    claims = _claims(path, data["claims"], labels, systems) if "claims" in data else None
    neurons = {
        system: overrides.get(system, {}).get("n_neurons", DEFAULT_NEURONS) for system in systems
    }
    _check_memory(path, runs, iterations, len(worlds), neurons, min(batch_size, runs))

    return Suite(
        path=path,
        name=data.get("name", path.stem),
        description=data.get("description", ""),
        worlds=tuple(worlds),
        world_labels=tuple(labels),
        systems=tuple(systems),
        runs=runs,
        iterations=iterations,
        drive=drive,
        starts=starts,
        seeds=seeds,
        batch_size=batch_size,
        record=record,
        overrides=overrides,
        world_config=world_config,
        world_params=world_params,
        reference=reference,
        reference_source=source,
        world_start_counts=tuple(start_counts),
        claims=claims,
    )


def _claim_list(path, key, values, systems) -> tuple[str, ...]:
    if not isinstance(values, list):
        raise SuiteError(path, key, f"expected a list of claim ids, got {values!r}")
    for j, claim in enumerate(values):
        if claim not in CLAIM_IDS:
            raise SuiteError(path, f"{key}[{j}]", f"unknown claim {claim!r}; one of {CLAIM_IDS}")
        if not CLAIMS[claim].fits(systems):
            needs = CLAIMS[claim].systems or CLAIMS[claim].any_of
            word = "all" if CLAIMS[claim].systems else "one"
            raise SuiteError(
                path, f"{key}[{j}]", f"{claim} needs {word} of the systems {list(needs)}"
            )
    if len(set(values)) != len(values):
        raise SuiteError(path, key, f"a claim is listed twice: {values}")
    return tuple(values)


def _claims(path, value, labels: list[str], systems: list[str]) -> dict[str, tuple[str, ...]]:
    """The paper's claims a suite measures (MODEL §10): world label -> claim ids."""
    if isinstance(value, list):
        ids = _claim_list(path, "claims", value, systems)
        return {label: ids for label in labels}
    claims = {label: () for label in labels}
    for label, ids in value.items():
        if label not in labels:
            raise SuiteError(path, f"claims.{label}", f"not one of this suite's worlds {labels}")
        claims[label] = _claim_list(path, f"claims.{label}", ids, systems)
    return claims


def _reference_entry(path, key, table) -> dict:
    if not isinstance(table, dict):
        raise SuiteError(path, key, f"expected a table, got {table!r}")
    for name, value in table.items():
        if name not in _REFERENCE_KEYS:
            raise SuiteError(
                path, f"{key}.{name}", f"unknown key (known: {', '.join(_REFERENCE_KEYS)})"
            )
        if not _is_type(value, _REFERENCE_KEYS[name]) or (
            isinstance(value, int | float) and not math.isfinite(value)
        ):
            problem = f"expected {_type_name(_REFERENCE_KEYS[name])}, got {value!r}"
            raise SuiteError(path, f"{key}.{name}", problem)
    return dict(table)


def _reference(path, data: dict, labels: list[str], systems: list[str]) -> tuple[dict, str]:
    """The paper's values keyed world label -> system -> metric."""
    reference: dict[str, dict[str, dict]] = {label: {} for label in labels}
    source = ""
    for key, value in data.items():
        if key == "source":
            if not isinstance(value, str):
                raise SuiteError(path, "reference.source", f"expected a string, got {value!r}")
            source = value
        elif key in systems:
            entry = _reference_entry(path, f"reference.{key}", value)
            if len(labels) > 1:
                raise SuiteError(
                    path,
                    f"reference.{key}",
                    "with several worlds, give [reference.<world>.<system>]",
                )
            reference[labels[0]][key] = entry
        elif key in labels:
            if not isinstance(value, dict):
                raise SuiteError(path, f"reference.{key}", f"expected a table, got {value!r}")
            for system, table in value.items():
                if system not in systems:
                    raise SuiteError(
                        path, f"reference.{key}.{system}", "not one of this suite's systems"
                    )
                reference[key][system] = _reference_entry(path, f"reference.{key}.{system}", table)
        else:
            raise SuiteError(
                path, f"reference.{key}", "unknown key: expected source, a system or a world"
            )
    return reference, source


def plan_batches(
    planned: list[PlannedRun], batch_size: int, workers: int
) -> list[list[PlannedRun]]:
    """Split runs into lockstep batches: runs that may share one (RunSpec.lockstep_key: one
    world family, system, drive, iteration count and batch-wide brain readings) are packed
    together whatever their constants, world config and geometry (issue 23), in their order.

    Each group is cut into near-equal contiguous batches of at most ``batch_size``; groups
    are cut further while the batch count is not a multiple of ``workers`` (so no worker
    idles at the end) and a batch can still be split. A recorded run is a batch of one.
    Largest batches come first (longest-first scheduling). Results do not depend on the
    cut: the brain steps each row of a batch as it would step the run alone.
    """
    groups: dict[tuple, list[PlannedRun]] = {}
    singles = []
    for run in planned:
        if run.record:
            singles.append([run])
        else:
            groups.setdefault(run.spec.lockstep_key(), []).append(run)
    members = list(groups.values())
    cuts = [math.ceil(len(group) / batch_size) for group in members]
    workers = max(1, workers)

    def total():
        return sum(cuts) + len(singles)

    while members and total() % workers != 0:
        # Split the group whose batches are largest, if any batch holds more than one run.
        sizes = [len(group) / cut for group, cut in zip(members, cuts, strict=True)]
        j = max(range(len(members)), key=lambda k: sizes[k])
        if sizes[j] <= 1:
            break
        cuts[j] += 1

    batches = list(singles)
    for group, cut in zip(members, cuts, strict=True):
        base, extra = divmod(len(group), cut)
        begin = 0
        for c in range(cut):
            size = base + (1 if c < extra else 0)
            batches.append(group[begin : begin + size])
            begin += size
    batches.sort(key=len, reverse=True)
    return batches
