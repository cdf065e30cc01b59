"""Experiment suites: a TOML file naming worlds, systems, runs and the paper's values.

A suite file (``tasks/*.toml``) is data, validated once, before anything runs
(MODEL §10). Every problem is one :class:`SuiteError` naming the file and the key.

Keys (all at the top level unless said)::

    extends = "table1"           # optional: a suite this file's keys go over (a shipped
                                 # name or a .toml path; tables merge, arrays replace, the
                                 # name and description are not inherited:
                                 # antnav.runs.overlay)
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
                                 # (antnav.paper), in every world; or a table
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
    # empty:  arena_side, target_side, targets (centres as fractions of arena_side)
    # risky:  arena_side, target_side, corridor_width, gap_beside_block, corner_angle,
    #         target_places; each one's range and default: antnav.world.families
    #         (EmptyParams, RiskyParams: their ``ranges``, shown in their docstrings)

    [controllers.mine]           # a controller of one's own (issue 34), then listed in
    factory = "mine.py:make"     # systems = ["system2", "mine"]: "package.module:function"
    params = { gain = 2.0 }      # or "path/file.py:function" (relative to the suite file),
                                 # or a built-in's name ("braitenberg"); params optional;
                                 # [controllers.braitenberg] may give params only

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
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from antnav.runs.checks import (
    DEFAULT_NEURONS,
    check_memory,
    check_name,
    check_params,
    check_world_label,
    int_list,
    model_test,
    suite_world_and_label,
    validate_overrides,
    validate_world_config,
    world_params,
    world_start_count,
)
from antnav.runs.controllers import dry_steps, suite_controllers
from antnav.runs.layout import run_relpath
from antnav.runs.overlay import resolved_data
from antnav.runs.paper_keys import claims_table, reference_table
from antnav.runs.spec import BUILTIN_CONTROLLERS, DRIVES, SYSTEMS, ControllerRef, RunSpec
from antnav.toml_file import FileError, check_table
from antnav.world.vocabulary import start_problem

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
    "claims": (list, dict),
    "overrides": dict,
    "world_config": dict,
    "world_params": dict,
    "reference": dict,
    "controllers": dict,
}
_REQUIRED = ("world", "systems", "runs", "iterations")


class SuiteError(FileError):
    """A suite file is invalid; the message names the file and the key."""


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
    controllers: dict = field(default_factory=dict)  # system name -> ControllerRef (issue 34)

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
        if self.controllers:  # only when given: suite folders from before still resume
            data["controllers"] = {k: c.to_dict() for k, c in self.controllers.items()}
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
                        controller=self.controllers.get(system),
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


def load_suite(path: Path | str, check_worlds: bool = True, check_brain: bool = True) -> Suite:
    """Read and validate a suite file; raises :class:`SuiteError` (file and key named).

    check_worlds / check_brain: load each world and build a brain of each system with its
    overrides, so that an unknown world or bad override fails here, before anything runs.
    A file that ``extends`` another suite is resolved first (:mod:`antnav.runs.overlay`).
    """
    path = Path(path)
    data = resolved_data(path, SuiteError)
    return suite_from_data(data, path, check_worlds=check_worlds, check_brain=check_brain)


def suite_from_data(
    data: dict, path: Path | str, check_worlds: bool = True, check_brain: bool = True
) -> Suite:
    """Validate a suite given as data (a suite file's parsed TOML); raises :class:`SuiteError`.

    path: where the data comes from (named in errors; relative world paths resolve beside
    it). A study's trials are suites made as data (:mod:`antnav.studies.trial_suites`).
    The keys are checked in the order of the module docstring, each by one step below.
    """
    path = Path(path)

    def fail(key, problem):
        raise SuiteError(path, key, problem) from None

    check_table(data, _TOP_KEYS, fail, required=_REQUIRED)
    for key in ("runs", "iterations"):
        if data[key] <= 0:
            fail(key, f"must be > 0, got {data[key]}")
    runs, iterations = data["runs"], data["iterations"]
    # Before anything is built from them (a seed per run): sizes no machine can hold.
    check_memory(fail, runs, iterations, 1, {"": DEFAULT_NEURONS}, 1)
    # the name, or the file's stem without one, names the default folder logs/NAME
    check_name(fail, data.get("name", path.stem))
    worlds, labels, params, start_counts = _worlds(data, path, fail, check_worlds)
    controllers = suite_controllers(data, path, fail)
    systems = _systems(data, fail, controllers)
    drive = data.get("drive", "kinematic")
    if drive not in DRIVES:
        fail("drive", f"unknown drive {drive!r}; one of {DRIVES}")
    starts = _starts(data, fail, labels, start_counts)
    seeds = _seeds(data, fail, runs)
    batch_size = data.get("batch_size", DEFAULT_BATCH_SIZE)
    if batch_size <= 0:
        fail("batch_size", f"must be > 0, got {batch_size}")
    record = int_list(fail, "record", data.get("record", []), minimum=0)
    for j, index in enumerate(record):
        if index >= runs:
            fail(f"record[{j}]", f"run index {index} >= runs = {runs}")
    for system in data.get("overrides", {}):
        if system in systems and system not in SYSTEMS:
            fail(f"overrides.{system}", "a controller has no brain config: give its params")
    overrides = _overrides(data, fail, systems, check_brain)
    controllers = {
        system: controllers.get(system) or ControllerRef(BUILTIN_CONTROLLERS[system])
        for system in systems
        if system not in SYSTEMS
    }
    if check_brain:
        dry_steps(fail, controllers, worlds[0], drive, seeds, iterations)
    world_config = dict(data.get("world_config", {}))
    if check_brain and world_config:
        try:
            validate_world_config(world_config)
        except ValueError as error:
            fail(f"world_config.{error.key}", str(error))
    if check_worlds:
        for j, world in enumerate(worlds):
            model_test(
                fail,
                "world" if isinstance(data["world"], str) else f"world[{j}]",
                world,
                world_config,
            )
    reference, source = reference_table(fail, data.get("reference", {}), labels, systems)
    claims = claims_table(fail, data["claims"], labels, systems) if "claims" in data else None
    neurons = {
        system: overrides.get(system, {}).get("n_neurons", DEFAULT_NEURONS) for system in systems
    }
    check_memory(fail, runs, iterations, len(worlds), neurons, min(batch_size, runs))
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
        world_params=params,
        reference=reference,
        reference_source=source,
        world_start_counts=tuple(start_counts),
        claims=claims,
        controllers=controllers,
    )


def _worlds(data: dict, path: Path, fail, check_worlds: bool):
    """``world`` and ``world_params``: (worlds as RunSpec.world, labels, label -> family
    parameters, start poses per world); each world loaded when ``check_worlds``."""
    entries = data["world"] if isinstance(data["world"], list) else [data["world"]]
    if not entries:
        fail("world", "names no world")

    def key_of(j):
        return "world" if isinstance(data["world"], str) else f"world[{j}]"

    worlds, labels, start_counts = [], [], []
    for j, entry in enumerate(entries):
        if not isinstance(entry, str):
            fail(key_of(j), f"expected a string, got {entry!r}")
        world, label = suite_world_and_label(path, entry)
        check_world_label(fail, key_of(j), world, label)
        if label in labels:
            fail(key_of(j), f"world {label!r} listed twice")
        worlds.append(world)
        labels.append(label)
    params, params_keys = world_params(fail, data.get("world_params", {}), labels)
    for j, (world, label) in enumerate(zip(worlds, labels, strict=True)):
        these, params_key = params.get(label, {}), params_keys.get(label, "")
        if check_worlds:
            start_counts.append(world_start_count(fail, key_of(j), world, these, params_key))
        else:
            start_counts.append(3)
            check_params(fail, world, these, params_key)
    return worlds, labels, params, start_counts


def _systems(data: dict, fail, controllers: dict) -> list[str]:
    systems = data["systems"]
    if not systems:
        fail("systems", "names no system")
    known = (*SYSTEMS, *BUILTIN_CONTROLLERS, *controllers)
    for j, system in enumerate(systems):
        if system not in known:
            fail(
                f"systems[{j}]",
                f"unknown system {system!r}; one of {known} (a controller of one's own is "
                "named by a [controllers.NAME] table)",
            )
    for name in controllers:
        if name not in systems:
            fail(f"controllers.{name}", f"not one of this suite's systems {systems}")
    if len(set(systems)) != len(systems):
        fail("systems", f"a system is listed twice: {systems}")
    return systems


def _starts(data: dict, fail, labels, start_counts) -> tuple[int, ...] | None:
    """``starts``: start pose indices every world has, or None (each run its own)."""
    if "starts" not in data:
        return None
    starts = int_list(fail, "starts", data["starts"], minimum=0)
    if not starts:
        fail("starts", "is empty")
    for j, start in enumerate(starts):
        for label, count in zip(labels, start_counts, strict=True):
            problem = start_problem(start, count)
            if problem:
                fail(f"starts[{j}]", f"world {label!r} {problem}")
    return starts


def _seeds(data: dict, fail, runs: int) -> tuple[int, ...]:
    """``seeds`` (one per run) or ``seed`` (the first of ``runs`` consecutive ones)."""
    if "seed" in data and "seeds" in data:
        fail("seeds", "give either seed (a base) or seeds (a list), not both")
    if "seeds" in data:
        seeds = int_list(fail, "seeds", data["seeds"], minimum=0)
        if len(seeds) != runs:
            fail("seeds", f"lists {len(seeds)} seeds for runs = {runs}")
        if len(set(seeds)) != len(seeds):
            fail("seeds", "a seed is listed twice")
        return seeds
    base = data.get("seed", DEFAULT_SEED)
    if base < 0:
        fail("seed", f"must be >= 0, got {base}")
    return tuple(base + i for i in range(runs))


def _overrides(data: dict, fail, systems, check_brain: bool) -> dict[str, dict]:
    """``[overrides.<system>]``: each system's brain config values (checked when
    ``check_brain``)."""
    overrides = {}
    for system, table in data.get("overrides", {}).items():
        if system not in systems:
            fail(f"overrides.{system}", f"not one of this suite's systems {systems}")
        if not isinstance(table, dict):
            fail(f"overrides.{system}", f"expected a table, got {table!r}")
        if check_brain:
            try:
                validate_overrides(system, table)
            except ValueError as error:
                fail(f"overrides.{system}.{error.key}", str(error))
        overrides[system] = dict(table)
    return overrides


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
