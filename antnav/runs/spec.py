"""What one run is (its specification) and what it produced (its result)."""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from antnav.brain.config import SYSTEMS
from antnav.controllers import braitenberg
from antnav.world.vocabulary import COUNT_KEYS, COUNTS, DRIVES

__all__ = ["BUILTIN_CONTROLLERS", "DRIVES", "SYSTEMS", "ControllerRef", "RunResult", "RunSpec"]

#: Controllers shipped with antnav beside the paper's systems (issue 34): name -> factory.
#: Systems 0-2 are controllers too, but keyed as before (no controller slot in their key).
#: A built-in has no source digest (the antnav version covers it); its module's REVISION is
#: in the key instead (ControllerRef.key_dict), so a revised vehicle never reuses a cached
#: run of an earlier one within a version.
BUILTIN_CONTROLLERS = {"braitenberg": "antnav.controllers.braitenberg:vehicle"}
BUILTIN_REVISIONS = {BUILTIN_CONTROLLERS["braitenberg"]: braitenberg.REVISION}
#: ControllerRef's revision when none is given: the built-in's current one.
CURRENT = "current"


@dataclass(frozen=True)
class ControllerRef:
    """Which controller a run steps with, when it is not one of Systems 0-2 (issue 34).

    reference: ``"package.module:function"`` or ``"/absolute/path/file.py:function"`` (a
        path resolved when the suite or command line is read; never in the run key).
    params: keyword arguments of the factory (JSON values), one set per batch; a
        ``version`` param, when given, is part of the key like any other.
    digest: SHA-256 over the module files that importing the factory loads from outside
        the standard library, site-packages and antnav (antnav.runs.controllers); empty
        for antnav's own controllers, whose source the antnav version in the key covers.
    revision: a built-in's revision (BUILTIN_REVISIONS; None for a user's controller),
        the current one unless given: recorded in summary.json and suite.json, so a run
        read back keeps the revision it ran with (``--reuse`` and ``--resume`` never take
        a run of another revision; one recorded before revisions were, has None).
    """

    reference: str
    params: dict = field(default_factory=dict)
    digest: str = ""
    revision: int | str | None = CURRENT

    def __post_init__(self):
        if not isinstance(self.reference, str) or ":" not in self.reference:
            raise ValueError(
                f"controller reference {self.reference!r}: expected 'package.module:function' "
                "or 'path/to/file.py:function'"
            )
        object.__setattr__(self, "params", dict(sorted(dict(self.params).items())))
        if self.revision == CURRENT:
            object.__setattr__(self, "revision", BUILTIN_REVISIONS.get(self.reference))

    def identity(self) -> tuple:
        """What tells two controllers apart (hashable): reference, digest, revision and
        params; a batch of controller runs shares it."""
        params = tuple((k, repr(v)) for k, v in self.params.items())
        return (self.reference, self.digest, self.revision, params)

    def __hash__(self):
        return hash(self.identity())

    @property
    def is_path(self) -> bool:
        """Whether the factory lives in a file named by path (not an importable module)."""
        return self.reference.rsplit(":", 1)[0].endswith(".py")

    def key_dict(self) -> dict[str, Any]:
        """What the run key holds of the controller: the reference without its folder (a
        moved project keeps its keys; the file's content is in the digest), the params and
        the digest."""
        module, function = self.reference.rsplit(":", 1)
        factory = f"{Path(module).name}:{function}" if self.is_path else self.reference
        key = {"factory": factory, "params": dict(self.params), "digest": self.digest}
        if self.revision is not None:
            key["revision"] = self.revision
        return key

    def to_dict(self) -> dict[str, Any]:
        """Plain dict (JSON-ready): what summary.json names the controller by."""
        data = {"reference": self.reference, "params": dict(self.params), "digest": self.digest}
        if self.revision is not None:
            data["revision"] = self.revision
        return data

    @classmethod
    def from_dict(cls, data: dict) -> ControllerRef:
        """The controller a summary.json or suite.json recorded, with the revision it
        recorded (None when it recorded none), never the current one."""
        return cls(
            data["reference"], data.get("params", {}), data.get("digest", ""), data.get("revision")
        )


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
    controller: None for Systems 0-2 (the Brain); else the controller ``system`` names
        (:class:`ControllerRef`; filled in for a built-in name such as ``"braitenberg"``).
        Left out of :meth:`to_dict` and the key when None, so Systems 0-2 keep their keys.

    Typed views, built once on first use and kept out of eq, hash, to_dict and the key:
    :attr:`brain_config` (BrainConfig), :attr:`world_values` (WorldConfig) and
    :attr:`geometry` (a family world's FamilyParams, None for other worlds).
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
    controller: ControllerRef | None = None

    def __post_init__(self):
        if self.controller is None and self.system in BUILTIN_CONTROLLERS:
            object.__setattr__(self, "controller", ControllerRef(BUILTIN_CONTROLLERS[self.system]))
        if isinstance(self.controller, dict):
            object.__setattr__(self, "controller", ControllerRef.from_dict(self.controller))
        if self.controller is None and self.system not in SYSTEMS:
            known = (*SYSTEMS, *BUILTIN_CONTROLLERS)
            raise ValueError(
                f"RunSpec.system: unknown system {self.system!r}; one of {known}, or a "
                "controller's name with its controller given"
            )
        if self.controller is not None and self.system in SYSTEMS:
            raise ValueError(
                f"RunSpec.system: {self.system!r} is the Brain; it takes no controller"
            )
        if self.controller is not None and self.overrides:
            raise ValueError(
                f"RunSpec.overrides: controller {self.system!r} has no brain config; give its "
                "values as the controller's params"
            )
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
                *(() if self.controller is None else ("controller", hash(self.controller))),
            )
        )

    # -- typed views (issue 33): the dicts stay the key, these are what code reads --------

    @functools.cached_property
    def brain_config(self):
        """The run's BrainConfig (the system's preset with its overrides); None for a
        controller without a brain. Raises antnav.brain.ConfigError on a bad override."""
        if self.controller is not None:
            return None
        from antnav.brain.config import preset

        return preset(self.system, **self.overrides)

    @functools.cached_property
    def world_values(self):
        """The run's WorldConfig (its world_config overrides over the defaults)."""
        from antnav.world.config import WorldConfig

        return WorldConfig.from_dict(self.world_config)

    @functools.cached_property
    def geometry(self):
        """A family world's FamilyParams (MODEL R25) with the run's world_params; None for
        a world that is no family."""
        from antnav.world.families import FAMILIES, family_params

        if self.world not in FAMILIES:
            return None
        return family_params(self.world, self.world_params)

    def batch_key(self) -> tuple:
        """Every value of the run but its seed and start: runs equal in it are "equals"."""
        overrides = tuple((k, repr(v)) for k, v in self.overrides.items())
        world = tuple((k, repr(v)) for k, v in self.world_config.items())
        geometry = tuple((k, repr(v)) for k, v in self.world_params.items())
        key = (self.world, self.system, self.drive, self.iterations, overrides, world, geometry)
        return key if self.controller is None else (*key, self.controller.identity())

    def lockstep_key(self) -> tuple:
        """What runs must share to be stepped in one lockstep batch (issue 23): the world (a
        family, or one world file), system, drive, iterations and the brain's batch-wide
        readings (:func:`antnav.brain.constants.lockstep_key`). Constants, world config and
        a family's geometry may differ from run to run of a batch. A controller's batch
        shares one reference, params set and source digest (issue 34)."""
        if self.controller is not None:
            key = self.controller.identity()
            return (self.world, self.system, self.drive, self.iterations, key)
        from antnav.brain.constants import lockstep_key

        brain = lockstep_key(self.brain_config)
        return (self.world, self.system, self.drive, self.iterations, brain)

    def to_dict(self) -> dict[str, Any]:
        """Plain dict (JSON-ready); ``controller`` only for a run that has one."""
        data = {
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
        if self.controller is not None:
            data["controller"] = self.controller.to_dict()
        return data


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
    controller_state: dict | None = None
    """A controller's ``state()`` samples (antnav.runs.observers), when it has them."""

    @property
    def ok(self) -> bool:
        return self.error is None

    @property
    def robot_iterations_per_second(self) -> float:
        """Iterations per second of wall time, over the whole batch (iterations · B / wall)."""
        if self.wall_seconds <= 0:
            return math.inf
        return self.spec.iterations * self.batch_size / self.wall_seconds


def count_events(events, extra_kinds=()) -> dict[str, int]:
    """Counts per kind (MODEL R7, P §6) of a list of events; a controller's own event kinds
    (``extra_kinds``, and any kind met that the world does not know) count under their own
    name (summary.json's ``counts.<name>``, issue 34)."""
    counts = dict.fromkeys(COUNTS, 0)
    counts.update(dict.fromkeys(extra_kinds, 0))
    for event in events:
        key = COUNT_KEYS.get(event.kind, event.kind)
        counts[key] = counts.get(key, 0) + 1
    return counts
