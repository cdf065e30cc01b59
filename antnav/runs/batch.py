"""Lockstep batches: B runs of one world family and system stepped together (MODEL §9).

Each iteration, every Simulation senses into row b of preallocated (B, 67) arrays,
one batched brain steps all rows, and each Simulation acts on its own δ. The runs may differ
in their brain constants, world config and a family's geometry (a *packed* batch: each
robot on its own model where the geometry differs, each run's constants an element of the
brain's arrays). The brain and the world step every row exactly as they would step that run
alone, so a run's result does not depend on the batch it was in.
"""

from __future__ import annotations

import dataclasses
import time
import traceback
from collections.abc import Callable, Sequence

import numpy as np

from antnav.runs.brain_state import BrainStateLog
from antnav.runs.spec import RunResult, RunSpec, count_events
from antnav.world.vocabulary import OBSERVATION_KEYS

#: How many times per batch ``progress`` is called (at most, plus once at the end).
PROGRESS_CALLS = 200


def check_batch(specs: Sequence[RunSpec]) -> None:
    """Raise ValueError unless ``specs`` can share a lockstep batch (RunSpec.lockstep_key)."""
    if not specs:
        raise ValueError("run_batch: no run specs given")
    key = specs[0].lockstep_key()
    for b, spec in enumerate(specs):
        if spec.lockstep_key() != key:
            raise ValueError(
                f"run_batch: spec {b} differs from spec 0 in world, system, drive, iterations "
                "or a batch-wide brain reading (switches, R21-R24, n_neurons, round(delta_max)) "
                f"({spec} vs {specs[0]}); a batch shares all of them"
            )


def run_batch(
    specs: Sequence[RunSpec],
    observer=None,
    progress: Callable[[int], None] | None = None,
    threads: int = 1,
    brain_state: bool = True,
) -> list[RunResult]:
    """Step the runs ``specs`` in lockstep and return one RunResult per spec, in order.

    One iteration (MODEL §9): every Simulation senses (events of the world, MODEL R7), the
    brain steps all rows, a monotony event (MODEL P §6) becomes an Event at the pose sensed
    that iteration, every Simulation acts.

    observer: the recording hook (docs/ARCHITECTURE.md): begin(specs, world_spec, brain),
        iteration(n, sims, obs, deltas, brain, events), end(results).
    progress: called with the number of iterations done, about PROGRESS_CALLS times.
    threads: dynamic drive: step the batch's physics on this many threads (results do not
        depend on it; the kinematic drive ignores it).
    brain_state: keep the brain's state summary (:mod:`antnav.runs.brain_state`; off only
        for the bench that measures its cost).
    A run whose Simulation raises ends there with ``error`` set (its events and poses up to
    the failure are kept); the other runs go on. A brain failure ends the whole batch.
    """
    check_batch(specs)
    started = time.perf_counter()
    batch = _Batch.build(specs, threads)
    iterations = specs[0].iterations
    state_log = BrainStateLog(batch.brain, iterations) if brain_state else None
    if observer is not None:
        observer.begin(list(specs), batch.world_specs[0], batch.brain)
    steps = _iterate(batch, iterations, observer, progress, state_log)
    results = _results(specs, batch, steps, time.perf_counter() - started, state_log)
    if observer is not None:
        observer.end(results)
    return results


@dataclasses.dataclass
class _Batch:
    """The parts of one lockstep batch, one entry per run where runs may differ."""

    world_specs: list  # antnav.world WorldSpec per run (its family's geometry)
    world_configs: list  # WorldConfig per run
    brain_configs: list  # BrainConfig per run
    sims: list  # Simulation per run
    brain: object  # the one Brain of all runs
    world: object  # the WorldBatch of the sims

    @classmethod
    def build(cls, specs: Sequence[RunSpec], threads: int) -> _Batch:
        """Each run's world geometry, world config, brain constants and Simulation; runs
        that share them share the objects (and so the compiled model)."""
        from antnav.brain import Brain, preset
        from antnav.world import Simulation, WorldBatch, WorldConfig, load_world

        shared: dict[tuple, object] = {}

        def once(key: tuple, make):
            if key not in shared:
                shared[key] = make()
            return shared[key]

        world_specs = [
            once(
                ("world", spec.world, repr(spec.world_params)),
                lambda s=spec: load_world(s.world, s.world_params),
            )
            for spec in specs
        ]
        world_configs = [
            once(
                ("config", repr(spec.world_config)),
                lambda s=spec: WorldConfig.from_dict(s.world_config),
            )
            for spec in specs
        ]
        for spec, world_spec in zip(specs, world_specs, strict=True):
            if spec.start >= len(world_spec.starts):
                raise ValueError(
                    f"RunSpec.start: world {world_spec.name!r} has {len(world_spec.starts)} "
                    f"start poses, got {spec.start}"
                )
        sims = [
            # physics conditions hook (MODEL R26): seed= gives each run its own noise
            Simulation(ws, drive=spec.drive, start=spec.start, config=wc, seed=spec.seed)
            for spec, ws, wc in zip(specs, world_specs, world_configs, strict=True)
        ]
        brain_configs = [
            once(
                ("brain", spec.system, repr(spec.overrides)),
                lambda s=spec: preset(s.system, **s.overrides),
            )
            for spec in specs
        ]
        brain = Brain(brain_configs, [spec.seed for spec in specs])
        world = WorldBatch(sims, threads=threads)
        return cls(world_specs, world_configs, brain_configs, sims, brain, world)


@dataclasses.dataclass
class _Steps:
    """What the iterations left per run: poses (B, N + 1, 3) (NaN after a failure), events
    and the error text (None when the run finished)."""

    poses: np.ndarray
    events: list[list]
    errors: list[str | None]


def _iterate(batch: _Batch, iterations: int, observer, progress, state_log) -> _Steps:
    """The ``iterations`` iterations of MODEL §9 for every run still alive."""
    sims, brain, world = batch.sims, batch.brain, batch.world
    B, N = len(sims), iterations
    obs = world.rows  # (B, 67) per key, rewritten by every sense
    poses = np.full((B, N + 1, 3), np.nan)
    events: list[list] = [[] for _ in range(B)]
    errors: list[str | None] = [None] * B
    alive = list(range(B))
    every = max(1, N // PROGRESS_CALLS)
    no_events = ((),) * B  # what an observer gets at an iteration without events: immutable
    sample_every = state_log.every if state_log is not None else 0

    def fail(b: int, stage: str) -> None:
        errors[b] = f"iteration {n} ({stage}): " + traceback.format_exc(limit=4).strip()
        for key in OBSERVATION_KEYS:
            obs[key][b] = 0.0  # a dead run feeds the brain nothing; its δ is ignored

    def sense_failed(b: int) -> None:
        fail(b, "sense")

    def act_failed(b: int) -> None:
        fail(b, "act")

    for n in range(N):
        world.sense(alive, sense_failed)
        if len(alive) < B or None in errors:
            alive = [b for b in alive if errors[b] is None]
            for b in alive:
                poses[b, n] = sims[b].pose_u()
        else:
            poses[:, n] = world.poses()
        deltas = brain.step(obs)
        if sample_every and n % sample_every == 0:
            state_log.sample(n, deltas)
        new = _new_events(n, sims, alive, brain.monotony_event, poses)
        if new is not None:
            for b in alive:
                events[b].extend(new[b])
        if observer is not None:
            observer.iteration(n, sims, obs, deltas, brain, new or no_events)
        world.act(deltas.tolist(), alive, act_failed)
        if None in errors:
            alive = [b for b in alive if errors[b] is None]
        if progress is not None and (n + 1) % every == 0:
            progress(n + 1)
    for b in alive:
        poses[b, N] = sims[b].pose
    if progress is not None and N % every != 0:
        progress(N)
    return _Steps(poses, events, errors)


def _new_events(n: int, sims, alive, fired: np.ndarray, poses: np.ndarray) -> list | None:
    """Iteration n's events per run, or None when there are none: each live run's world
    events (contacts, MODEL R7), then a monotony event (P §6) where the brain ``fired``
    (B,) bool, at the pose sensed this iteration."""
    new: list[list] | None = None
    for b in alive:
        if sims[b].events:
            new = new or [[] for _ in sims]
            new[b].extend(sims[b].events)
    if fired.any():
        from antnav.world import Event

        new = new or [[] for _ in sims]
        for b in alive:
            if fired[b]:
                x, y = float(poses[b, n, 0]), float(poses[b, n, 1])
                new[b].append(Event(iteration=n, kind="monotony", x=x, y=y, object=""))
    return new


def _results(specs, batch: _Batch, steps: _Steps, wall: float, state_log) -> list[RunResult]:
    """One RunResult per spec: its events, poses, counts and the configs it ran with."""
    results = []
    for b, spec in enumerate(specs):
        params = batch.world_specs[b].params
        config = {
            "brain": batch.brain_configs[b].to_dict(),
            "world": batch.world_configs[b].to_dict(),
            "world_params": None if params is None else params.to_dict(),
        }
        result = RunResult(
            spec=spec,
            events=steps.events[b],
            poses=steps.poses[b],
            counts=count_events(steps.events[b]),
            wall_seconds=wall,
            config=config,
            batch_size=len(specs),
            error=steps.errors[b],
            brain_state=None if state_log is None else state_log.of_run(b),
        )
        results.append(result)
    return results
