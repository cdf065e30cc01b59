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

    [overrides.system2]          # brain config overrides, per system (MODEL intro)
    phi_tilde = 0.007

    [world_config]               # world config overrides, every run (WorldConfig fields)
    sensor_range = 8.0

    [reference]                  # the paper's values, shown beside ours in the report
    source = "Antonelo et al. 2006, Table I"
    [reference.system1]          # (or [reference.<world>.<system>] with several worlds)
    runs = 30
    collisions = 72
    captures = 47
    monotonies = 5
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from antnav.runs.layout import run_relpath
from antnav.runs.spec import DRIVES, SYSTEMS, RunSpec

DEFAULT_BATCH_SIZE = 16
DEFAULT_SEED = 1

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
    "overrides": dict,
    "world_config": dict,
    "reference": dict,
}
_REQUIRED = ("world", "systems", "runs", "iterations")
_REFERENCE_METRICS = ("collisions", "captures", "monotonies")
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
    reference: dict = field(default_factory=dict)  # world label -> system -> {metric: value}
    reference_source: str = ""
    world_start_counts: tuple[int, ...] = ()

    def to_dict(self) -> dict[str, Any]:
        """Plain dict of the validated suite (written as suite.json beside its results)."""
        return {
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
            "reference": self.reference,
            "reference_source": self.reference_source,
        }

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
    if value.endswith(".xml") or "/" in value:
        world = Path(value)
        if not world.is_absolute():
            world = (path.parent / world).resolve()
        return str(world), world.stem
    return value, value


def _check_world(path: Path, key: str, world: str) -> int:
    """Load the world to check it exists; returns its number of start poses."""
    from antnav.world import load_world

    try:
        spec = load_world(world)
    except Exception as error:  # any failure to load is the suite's problem, named
        raise SuiteError(path, key, f"unknown or invalid world {world!r}: {error}") from None
    return len(spec.starts)


def check_overrides(system: str, overrides: dict[str, Any]) -> str | None:
    """None when ``overrides`` are valid brain config for ``system``; else the offending key
    and problem as "key: problem"."""
    import dataclasses

    from antnav.brain import BrainConfig, preset

    known = {f.name for f in dataclasses.fields(BrainConfig)}
    for key in overrides:
        if key not in known:
            return f"{key}: unknown brain config key (known: {', '.join(sorted(known))})"
    try:
        preset(system, **overrides)
    except Exception as error:  # the brain's own validation names the value
        bad = next((k for k in overrides if k in str(error)), None)
        return f"{bad or 'overrides'}: {error}"
    return None


def check_world_config(values: dict[str, Any]) -> str | None:
    """None when ``values`` are valid world config overrides; else "key: problem"."""
    import dataclasses

    from antnav.world import WorldConfig

    known = {f.name for f in dataclasses.fields(WorldConfig)}
    for key in values:
        if key not in known:
            return f"{key}: unknown world config key (known: {', '.join(sorted(known))})"
    try:
        WorldConfig.from_dict(values)
    except Exception as error:  # the world's own validation names the value
        bad = next((k for k in values if k in str(error)), None)
        return f"{bad or 'world_config'}: {error}"
    return None


def load_suite(path: Path | str, check_worlds: bool = True, check_brain: bool = True) -> Suite:
    """Read and validate a suite file; raises :class:`SuiteError` (file and key named).

    check_worlds / check_brain: load each world and build a brain of each system with its
    overrides, so that an unknown world or bad override fails here, before anything runs.
    """
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except OSError as error:
        raise SuiteError(path, "(file)", f"cannot read: {error.strerror or error}") from None
    except tomllib.TOMLDecodeError as error:
        raise SuiteError(path, "(syntax)", f"not valid TOML: {error}") from None
    return suite_from_data(data, path, check_worlds=check_worlds, check_brain=check_brain)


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
        start_counts.append(_check_world(path, key, world) if check_worlds else 3)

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
                if start >= count:
                    problem = f"world {label!r} has {count} start poses, got {start}"
                    raise SuiteError(path, f"starts[{j}]", problem)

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
            problem = check_overrides(system, table)
            if problem is not None:
                raise SuiteError(
                    path,
                    f"overrides.{system}.{problem.split(':', 1)[0]}",
                    problem.split(":", 1)[1].strip(),
                )
        overrides[system] = dict(table)

    world_config = dict(data.get("world_config", {}))
    if check_brain and world_config:
        problem = check_world_config(world_config)
        if problem is not None:
            key, detail = problem.split(":", 1)
            raise SuiteError(path, f"world_config.{key}", detail.strip())

    reference, source = _reference(path, data.get("reference", {}), labels, systems)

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
        reference=reference,
        reference_source=source,
        world_start_counts=tuple(start_counts),
    )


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
    """Split runs into lockstep batches: same world, system, drive, iterations and overrides.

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
            groups.setdefault((run.world_label, *run.spec.batch_key()), []).append(run)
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
