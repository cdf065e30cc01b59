"""A run's values checked at the edge, before anything runs: its world and the world's
geometry, the brain's overrides, the world values, its size in memory.

One place for a suite file's keys (:mod:`antnav.runs.suite`) and ``antnav run``'s flags
(:mod:`antnav.cli.run`). A check that names a key takes ``fail(key, problem)``, which
raises the caller's error (a SuiteError naming the file, a UsageError naming the flag).
"""

from __future__ import annotations

import functools
import hashlib
import json
from pathlib import Path
from typing import Any

from antnav.errors import AntnavError
from antnav.path_names import check_path_name
from antnav.world.vocabulary import is_world_path, start_problem

#: BrainConfig.n_neurons, l (MODEL P): the size a suite is checked at before its overrides.
DEFAULT_NEURONS = 12


def int_list(fail, key: str, values, minimum: int | None = None) -> tuple[int, ...]:
    """``values`` (a list of a file's key) as integers, each >= ``minimum``."""
    for j, value in enumerate(values):
        if isinstance(value, bool) or not isinstance(value, int):
            fail(f"{key}[{j}]", f"expected an integer, got {value!r}")
        if minimum is not None and value < minimum:
            fail(f"{key}[{j}]", f"must be >= {minimum}, got {value}")
    return tuple(values)


def suite_world_and_label(path: Path, value: str) -> tuple[str, str]:
    """(RunSpec.world, label) of a suite's world entry: a name, or a path beside the file."""
    if is_world_path(value):
        world = Path(value)
        if not world.is_absolute():
            world = (path.parent / world).resolve()
        return str(world), world.stem
    return value, value


def model_test(fail, key: str, world: str, world_config: dict) -> None:
    """A user's MJCF world file through the model test (MODEL R9) at the suite's world
    config, as ``antnav run --world PATH`` does; the shipped worlds pass it already."""
    if not is_world_path(world):
        return
    problem = _model_test(
        world,
        hashlib.sha256(Path(world).read_bytes()).hexdigest(),
        json.dumps(world_config, sort_keys=True),
    )
    if problem:
        fail(key, f"world file {world} fails the model test (MODEL R9): {problem}")


@functools.lru_cache(maxsize=64)
def _model_test(world: str, content: str, config: str) -> str:
    # Keyed by content and config: a study checks its suites at every probe value.
    from antnav.world import load_world
    from antnav.world.errors import WorldError
    from antnav.world.mjcf.check import check_world

    try:
        check_world(load_world(world), json.loads(config))
    except (WorldError, ValueError) as error:  # ValueError: a world config not yet checked
        return str(error)
    return ""


def world_start_count(fail, key: str, world: str, params=None, params_key="") -> int:
    """Load the world (with its family parameters) to check it; returns its start poses."""
    from antnav.world import load_world
    from antnav.world.errors import WorldParamError

    try:
        spec = load_world(world, params)
    except WorldParamError as error:
        fail(f"{params_key}.{error.key}", error.problem)
    except Exception as error:  # any failure to load is the suite's problem, named
        fail(key, f"unknown or invalid world {world!r}: {error}")
    return len(spec.starts)


def check_params(fail, world: str, params: dict, params_key: str) -> None:
    """Validate family parameters without building the world (``check_worlds=False``)."""
    from antnav.world.errors import WorldParamError
    from antnav.world.families import FAMILIES, family_params, no_params_error

    try:
        if world in FAMILIES:
            family_params(world, params)
        elif params:
            raise no_params_error(world, params)
    except WorldParamError as error:
        fail(f"{params_key}.{error.key}", error.problem)


def world_params(fail, table: dict, labels: list[str]) -> tuple[dict, dict]:
    """The ``[world_params]`` table as (label -> params, label -> key prefix for errors).

    One world: its keys directly (or a ``[world_params.<world>]`` table); several worlds:
    one table per world (MODEL R25).
    """
    per_world = {k: v for k, v in table.items() if k in labels and isinstance(v, dict)}
    flat = {k: v for k, v in table.items() if k not in per_world}
    if per_world and flat:
        key = sorted(flat)[0]
        fail(f"world_params.{key}", "give either parameters or [world_params.<world>] tables")
    if flat:
        if len(labels) > 1:
            fail(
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


def check_name(fail, name: str, what: str = "the suite's name") -> None:
    """The name (a file's ``name``, else its file name's stem) becomes the default output
    directory logs/NAME: one plain path component
    (:func:`antnav.path_names.check_path_name`)."""
    check_path_name(fail, "name", name, what)


def check_world_label(fail, key: str, world: str, label: str) -> None:
    """A world's label names its runs' folder OUT/LABEL/: one plain path component (a world
    file ``...xml`` has the label ``..``)."""
    what = f"world file {world}: its label" if is_world_path(world) else "the world name"
    check_path_name(fail, key, label, what)


def check_memory(fail, runs, iterations, n_worlds, neurons: dict, batch: int) -> None:
    """``fail`` naming the size at fault when the suite cannot fit in memory here."""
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
            fail(key, str(error))


class RunValueError(AntnavError, ValueError):
    """A run's value that cannot run, found by :func:`validate_run`.

    part: which of the run's values is at fault: ``"overrides"``, ``"world_config"``,
        ``"world_params"``, ``"world"``, ``"start"`` or ``"memory"`` (the caller names it
        as its flag or file key); key: the field (a config key; for memory ``"iterations"``
        or ``"n_neurons"``), or None.
    """

    def __init__(self, part: str, key: str | None, problem: str):
        super().__init__(problem)
        self.part, self.key, self.problem = part, key, problem


def validate_run(spec) -> Any:
    """Check the run ``spec`` (a RunSpec) before it runs and return its loaded WorldSpec:
    the brain's overrides and the world values (through the spec's typed views, built
    once), its size in memory, the world with its geometry (a user's world file through
    the model test, MODEL R9) and its start pose. RunValueError naming the part and key.
    ``antnav run`` and :func:`antnav.runs.suite.load_suite`'s single runs share it."""
    from antnav.brain import ConfigError
    from antnav.world import load_world
    from antnav.world.errors import WorldError, WorldParamError

    # The same checks as a suite file's overrides and world config (one rule for both).
    if spec.controller is None:
        try:
            validate_overrides(spec.system, spec.overrides)
            _ = spec.brain_config  # built once here: the run and its key read this view
        except ConfigError as error:
            raise RunValueError("overrides", error.key or "overrides", str(error)) from None
    try:
        validate_world_config(spec.world_config)
        _ = spec.world_values
    except ValueError as error:
        raise RunValueError("world_config", getattr(error, "key", None), str(error)) from None
    check_run_memory(spec)
    try:
        world_spec = load_world(spec.world, spec.world_params or None)
        if is_world_path(spec.world):  # a user's world file: the model test first (MODEL R9)
            from antnav.world.mjcf.check import check_world

            check_world(world_spec, spec.world_config)
    except WorldParamError as error:
        raise RunValueError("world_params", error.key, str(error)) from None
    except (WorldError, OSError, ValueError) as error:
        raise RunValueError("world", None, f"unknown or invalid world: {error}") from None
    problem = start_problem(spec.start, len(world_spec.starts))
    if problem:
        raise RunValueError("start", None, f"world {world_spec.name!r} {problem}")
    return world_spec


def check_run_memory(spec) -> None:
    """RunValueError (part "memory", key the size at fault: "iterations" or "n_neurons")
    when one run of ``spec``'s sizes cannot fit in memory here (a controller's own memory
    is its business: it is sized as the default brain)."""
    from antnav.runs import budget

    brain = spec.brain_config
    n_neurons = brain.n_neurons if brain is not None else DEFAULT_NEURONS
    needed = budget.batch_bytes(1, spec.iterations, n_neurons)
    # Blame the larger of the two parts: the poses (iterations) or the brain (neurons).
    poses = needed - budget.run_bytes(0, n_neurons)
    key = "iterations" if poses >= needed - poses else "n_neurons"
    what = f"a run of {spec.iterations} iterations, {n_neurons} neurons"
    try:
        budget.check_fits(key, needed, what)
    except budget.TooBig as error:
        raise RunValueError("memory", key, str(error)) from None
