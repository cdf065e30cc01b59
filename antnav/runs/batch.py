"""Lockstep batches: B runs of one world family and system stepped together (MODEL §9).

Each iteration, every Simulation senses into row b of preallocated (B, 67) arrays,
one batched brain steps all rows, and each Simulation acts on its own δ. The runs may differ
in their brain constants, world config and a family's geometry (a *packed* batch: each
robot on its own model where the geometry differs, each run's constants an element of the
brain's arrays). The brain and the world step every row exactly as they would step that run
alone, so a run's result does not depend on the batch it was in.

What steers is the batch's controller (issue 34, :mod:`antnav.controllers`): the Brain for
Systems 0-2, else the controller a RunSpec names, built by its factory for the batch's
seeds (one params set per batch).
"""

from __future__ import annotations

import dataclasses
import time
import traceback
from collections.abc import Callable, Sequence

import numpy as np

from antnav.runs.observers import BrainStateObserver, ControllerStateObserver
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
    observers: Sequence = (),
    progress: Callable[[int], None] | None = None,
    threads: int = 1,
    brain_state: bool = True,
    *,
    observer=None,
    world_spec=None,
) -> list[RunResult]:
    """Step the runs ``specs`` in lockstep and return one RunResult per spec, in order.

    One iteration (MODEL §9): every Simulation senses (events of the world, MODEL R7), the
    controller steps all rows (the brain for Systems 0-2), its events (a monotony event,
    MODEL P §6; a controller's own) become Events at the pose sensed that iteration, every
    Simulation acts.

    observers: followers of the batch (:mod:`antnav.runs.observers`: begin, iteration,
        end), in order after the state summary's; ``observer``: one more (the recorder).
    progress: called with the number of iterations done, about PROGRESS_CALLS times.
    threads: dynamic drive: step the batch's physics on this many threads (results do not
        depend on it; the kinematic drive ignores it).
    world_spec: the specs' world already loaded (they share one world and its params), so
        it is not loaded again (``antnav run`` checked it); None loads it here.
    brain_state: keep the state summary (the brain's, :mod:`antnav.runs.brain_state`, or a
        controller's ``state()`` samples; off only for the bench that measures its cost).
    A run whose Simulation raises, or whose controller gives it a NaN or inf δ, ends there
    with ``error`` set (its events and poses up to the failure are kept); the other runs go
    on. A brain or controller exception, or a δ of the wrong shape, ends the whole batch
    (:class:`antnav.runs.controllers.ControllerFailed` naming the controller and seeds).
    """
    check_batch(specs)
    started = time.perf_counter()
    batch = _Batch.build(specs, threads, world_spec)
    iterations = specs[0].iterations
    followers = []
    if brain_state and batch.brain is not None:
        followers.append(BrainStateObserver(iterations))
    elif brain_state and hasattr(batch.controller, "state"):
        followers.append(ControllerStateObserver(iterations))
    followers.extend(observers)
    if observer is not None:
        followers.append(observer)
    for follower in followers:
        follower.begin(list(specs), batch.world_specs[0], batch.controller)
    steps = _iterate(batch, iterations, followers, progress)
    results = _results(specs, batch, steps, time.perf_counter() - started)
    for follower in followers:
        follower.end(results)
    return results


@dataclasses.dataclass
class _Batch:
    """The parts of one lockstep batch, one entry per run where runs may differ."""

    world_specs: list  # antnav.world WorldSpec per run (its family's geometry)
    world_configs: list  # WorldConfig per run
    brain_configs: list  # BrainConfig per run (None per run of a controller)
    sims: list  # Simulation per run
    brain: object  # the one Brain of all runs (None for a controller's batch)
    world: object  # the WorldBatch of the sims
    controller: object = None  # what steps: the brain, or the controller of the specs
    specs: tuple = ()

    @classmethod
    def build(cls, specs: Sequence[RunSpec], threads: int, world_spec=None) -> _Batch:
        """Each run's world geometry, world config, brain constants and Simulation; runs
        that share them share the objects (and so the compiled model)."""
        from antnav.brain import Brain
        from antnav.world import Simulation, WorldBatch, load_world

        shared: dict[tuple, object] = {}
        if world_spec is not None:
            first = specs[0]
            if any((s.world, s.world_params) != (first.world, first.world_params) for s in specs):
                raise ValueError("run_batch world_spec: the specs name more than one world")
            shared[("world", first.world, repr(first.world_params))] = world_spec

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
            once(("config", repr(spec.world_config)), lambda s=spec: s.world_values)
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
        if specs[0].controller is not None:
            from antnav.runs.controllers import build

            controller = build(specs)
            world = WorldBatch(sims, threads=threads)
            configs = [None] * len(specs)
            return cls(world_specs, world_configs, configs, sims, None, world, controller, specs)
        brain_configs = [
            once(("brain", spec.system, repr(spec.overrides)), lambda s=spec: s.brain_config)
            for spec in specs
        ]
        brain = Brain(brain_configs, [spec.seed for spec in specs])
        world = WorldBatch(sims, threads=threads)
        return cls(world_specs, world_configs, brain_configs, sims, brain, world, brain, specs)


@dataclasses.dataclass
class _Steps:
    """What the iterations left per run: poses (B, N + 1, 3) (NaN after a failure), events
    and the error text (None when the run finished)."""

    poses: np.ndarray
    events: list[list]
    errors: list[str | None]


def _iterate(batch: _Batch, iterations: int, observers, progress) -> _Steps:
    """The ``iterations`` iterations of MODEL §9 for every run still alive."""
    sims, world, controller = batch.sims, batch.world, batch.controller
    step = _stepper(batch)
    B, N = len(sims), iterations
    obs = world.rows  # (B, 67) per key, rewritten by every sense
    poses = np.full((B, N + 1, 3), np.nan)
    events: list[list] = [[] for _ in range(B)]
    errors: list[str | None] = [None] * B
    alive = list(range(B))
    every = max(1, N // PROGRESS_CALLS)
    no_events = ((),) * B  # what an observer gets at an iteration without events: immutable

    def fail(b: int, stage: str, text: str | None = None) -> None:
        text = text if text is not None else traceback.format_exc(limit=4).strip()
        errors[b] = f"iteration {n} ({stage}): " + text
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
        deltas, fired, failed = step(n, alive, fail)
        if failed:  # a controller's NaN or inf δ ended those runs
            alive = [b for b in alive if errors[b] is None]
        new = _new_events(n, sims, alive, fired, poses)
        if new is not None:
            for b in alive:
                events[b].extend(new[b])
        for follower in observers:
            follower.iteration(n, sims, obs, deltas, controller, new or no_events)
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


def _stepper(batch: _Batch):
    """``step(n, alive, fail) -> (deltas, fired, failed)``: the controller's δ (B,), its
    events of this step (kind -> (B,) bool, or None) and whether a run failed in it. The
    Brain's path is as before (its δ and its monotony flags, unchecked); a controller's δ
    is checked (shape: the batch fails; NaN or inf: that run fails, its δ then 0) and it
    sees the observation read-only."""
    brain = batch.brain
    if brain is not None:

        def brain_step(n, alive, fail):
            return brain.step(batch.world.rows), {"monotony": brain.monotony_event}, False

        return brain_step
    from antnav.runs.controllers import ControllerFailed, batch_label, checked_delta, checked_events

    controller, specs = batch.controller, batch.specs
    B = len(specs)
    views = {}
    for key in OBSERVATION_KEYS:
        views[key] = batch.world.rows[key].view()
        views[key].flags.writeable = False
    has_events = callable(getattr(controller, "events", None))

    def controller_step(n, alive, fail):
        try:
            raw = controller.step(views)
        except Exception as error:
            raise ControllerFailed(
                f"{batch_label(specs)}: step() raised at iteration {n}: "
                f"{type(error).__name__}: {error}"
            ) from error
        deltas = checked_delta(specs, raw, B, n)
        bad = ~np.isfinite(deltas)
        failed = False
        if bad.any():
            for b in np.flatnonzero(bad):
                if b in alive:
                    failed = True
                    fail(
                        int(b),
                        "controller",
                        f"controller {specs[b].system!r} ({specs[b].controller.reference}): "
                        f"δ of the run of seed {specs[b].seed} is {deltas[b]!r} (NaN or inf)",
                    )
            deltas = np.where(bad, 0.0, deltas)
        fired = checked_events(specs, controller, B, n) if has_events else None
        return deltas, fired, failed

    return controller_step


def _new_events(n: int, sims, alive, fired, poses: np.ndarray) -> list | None:
    """Iteration n's events per run, or None when there are none: each live run's world
    events (contacts, MODEL R7), then the controller's (kind -> (B,) bool ``fired``: the
    brain's monotony event, P §6; a controller's own), at the pose sensed this iteration."""
    new: list[list] | None = None
    for b in alive:
        if sims[b].events:
            new = new or [[] for _ in sims]
            new[b].extend(sims[b].events)
    for kind, mask in (fired or {}).items():
        if not mask.any():
            continue
        from antnav.world import Event

        new = new or [[] for _ in sims]
        for b in alive:
            if mask[b]:
                x, y = float(poses[b, n, 0]), float(poses[b, n, 1])
                new[b].append(Event(iteration=n, kind=kind, x=x, y=y, object=""))
    return new


def _results(specs, batch: _Batch, steps: _Steps, wall: float) -> list[RunResult]:
    """One RunResult per spec: its events, poses, counts and the configs it ran with."""
    results = []
    for b, spec in enumerate(specs):
        params = batch.world_specs[b].params
        brain = batch.brain_configs[b]
        config = {
            "brain": None if brain is None else brain.to_dict(),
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
        )
        results.append(result)
    return results
