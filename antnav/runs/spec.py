"""What one run is (its specification) and what it produced (its result)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from antnav.brain.config import SYSTEMS
from antnav.world.vocabulary import COUNT_KEYS, COUNTS, DRIVES

__all__ = ["DRIVES", "SYSTEMS", "RunResult", "RunSpec"]

#: What a run counts, in the paper's words (MODEL §10): collisions (R7), captures (R7),
#: monotony events (MODEL P §6).


@dataclass(frozen=True)
class RunSpec:
    """One run of the paper's experiments (MODEL §10, R9, R10).

    world: a world name ("empty", "risky", "rich") or a path to an MJCF world file.
    system: "system0" | "system1" | "system2" (MODEL §8).
    drive: "kinematic" | "dynamic" (MODEL R6).
    seed: the run's only randomness, the initial weights (MODEL R10).
    start: index into the world's start poses (MODEL R9: run i starts at pose i mod 3).
    iterations: number of iterations (one iteration = 0.1 s simulated, MODEL R1).
    overrides: brain config overrides (any R value is a default, MODEL intro).
    world_config: world config overrides (antnav.world.WorldConfig fields: R3, R5, R6, R8,
        R10, R25 values); runs of one batch may differ in them.
    world_params: a family world's parameter overrides (MODEL R25: ``empty`` and ``risky``,
        antnav.world.families), which may differ within a batch; empty for other worlds.
    """

    world: str
    system: str
    drive: str
    seed: int
    start: int
    iterations: int
    overrides: dict = field(default_factory=dict)
    world_config: dict = field(default_factory=dict)
    world_params: dict = field(default_factory=dict)

    def __post_init__(self):
        if self.system not in SYSTEMS:
            raise ValueError(f"RunSpec.system: unknown system {self.system!r}; one of {SYSTEMS}")
        if self.drive not in DRIVES:
            raise ValueError(f"RunSpec.drive: unknown drive {self.drive!r}; one of {DRIVES}")
        for name in ("seed", "start", "iterations"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int | np.integer):
                raise ValueError(f"RunSpec.{name}: expected an integer, got {value!r}")
        if self.iterations <= 0:
            raise ValueError(f"RunSpec.iterations: must be > 0, got {self.iterations}")
        if self.start < 0:
            raise ValueError(f"RunSpec.start: must be >= 0, got {self.start}")
        if self.seed < 0:
            raise ValueError(f"RunSpec.seed: must be >= 0, got {self.seed}")
        # A sorted private copy: the caller's dict can change without changing the spec.
        object.__setattr__(self, "overrides", dict(sorted(dict(self.overrides).items())))
        object.__setattr__(self, "world_config", dict(sorted(dict(self.world_config).items())))
        object.__setattr__(self, "world_params", dict(sorted(dict(self.world_params).items())))

    def __hash__(self):
        return hash(
            (
                self.world,
                self.system,
                self.drive,
                self.seed,
                self.start,
                self.iterations,
                *((k, repr(v)) for k, v in self.overrides.items()),
                "world",
                *((k, repr(v)) for k, v in self.world_config.items()),
                "geometry",
                *((k, repr(v)) for k, v in self.world_params.items()),
            )
        )

    def batch_key(self) -> tuple:
        """Every value of the run but its seed and start: runs equal in it are "equals"."""
        overrides = tuple((k, repr(v)) for k, v in self.overrides.items())
        world = tuple((k, repr(v)) for k, v in self.world_config.items())
        geometry = tuple((k, repr(v)) for k, v in self.world_params.items())
        return (self.world, self.system, self.drive, self.iterations, overrides, world, geometry)

    def lockstep_key(self) -> tuple:
        """What runs must share to be stepped in one lockstep batch (issue 23): the world (a
        family, or one world file), system, drive, iterations and the brain's batch-wide
        readings (:func:`antnav.brain.constants.lockstep_key`). Constants, world config and
        a family's geometry may differ from run to run of a batch."""
        from antnav.brain.config import preset
        from antnav.brain.constants import lockstep_key

        brain = lockstep_key(preset(self.system, **self.overrides))
        return (self.world, self.system, self.drive, self.iterations, brain)

    def to_dict(self) -> dict[str, Any]:
        """Plain dict (JSON-ready)."""
        return {
            "world": self.world,
            "system": self.system,
            "drive": self.drive,
            "seed": int(self.seed),
            "start": int(self.start),
            "iterations": int(self.iterations),
            "overrides": dict(self.overrides),
            "world_config": dict(self.world_config),
            "world_params": dict(self.world_params),
        }


@dataclass
class RunResult:
    """What a run produced.

    events: list of antnav.world.Event in iteration order (collision, capture, monotony).
    poses: (iterations + 1, 3) float64: x u, y u, heading rad; row n is the pose sensed at
        iteration n, the last row the pose after the last act.
    counts: {"collisions", "captures", "monotonies"}: the number of events of each kind.
    wall_seconds: wall time of the batch that stepped this run (s).
    config: the full config used: {"brain": BrainConfig.to_dict(), "world":
        WorldConfig.to_dict(), "world_params": every parameter of a family world (MODEL R25),
        None for a world file}.
    batch_size: how many runs that batch stepped in lockstep.
    error: None, or the error that ended the run (events and poses up to it are kept).
    """

    spec: RunSpec
    events: list
    poses: np.ndarray
    counts: dict
    wall_seconds: float
    config: dict
    batch_size: int = 1
    error: str | None = None
    brain_state: dict | None = None
    """The brain's state summary (antnav.runs.brain_state), when the batch kept one."""

    @property
    def ok(self) -> bool:
        return self.error is None

    @property
    def robot_iterations_per_second(self) -> float:
        """Iterations per second of wall time, over the whole batch (iterations · B / wall)."""
        if self.wall_seconds <= 0:
            return math.inf
        return self.spec.iterations * self.batch_size / self.wall_seconds


def count_events(events) -> dict[str, int]:
    """Counts per kind (MODEL R7, P §6) of a list of events."""
    counts = dict.fromkeys(COUNTS, 0)
    for event in events:
        counts[COUNT_KEYS[event.kind]] += 1
    return counts
