"""World parameters: every value the paper gives (P) or the spec reconstructs (R) is a default.

A suite file may override any field; :meth:`WorldConfig.from_dict` validates the overrides once,
at the edge, and names the offending key.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from typing import Any

from antnav.world.conditions import check_condition
from antnav.world.errors import WorldConfigError
from antnav.world.events import MAX_RETURN_AFTER, RETURN_RULES
from antnav.world.scale import SECONDS_PER_ITERATION

ROBOT_RADIUS_U = 1.0
"""r, the robot disc's radius in u (MODEL R2; models/robot.xml has 0.1 m at MODEL R1's scale)."""

MAX_SPEED_U = 2.0 * ROBOT_RADIUS_U
"""Largest kinematic move v in u per iteration: the robot's diameter 2r (MODEL R6).

The kinematic drive checks only the disc at the end of a move (and lists every object within
v + 2·contact_margin of the start). For v <= 2r the segment the centre travels lies inside the
union of the start and end discs, so if the centre's path crossed an object, the end disc would
overlap it (the start disc does not): no move can pass through a wall, however thin. For
v > 2r the middle of the path is covered by neither disc and a wall thinner than v − 2r can be
jumped, so such speeds are refused. What the end check can miss for v <= 2r is a corner
grazing the sides of the swept path, at most r − √(r² − v²/4) deep (0.0098 u at v = 0.28 u).
"""


def _check_type(name: str, kind, value) -> None:
    """Refuse a value of the wrong type (a bool is not a number, a string is not a float)."""
    if kind in ("str", str):
        if not isinstance(value, str):
            raise WorldConfigError(name, f"world config: {name} must be a string, got {value!r}")
    elif kind in ("int", int):
        if isinstance(value, bool) or not isinstance(value, int):
            raise WorldConfigError(name, f"world config: {name} must be an integer, got {value!r}")
    elif isinstance(value, bool) or not isinstance(value, int | float):
        raise WorldConfigError(name, f"world config: {name} must be a real number, got {value!r}")


def _positive(name: str, value) -> None:
    if not (math.isfinite(value) and value > 0):
        raise WorldConfigError(
            name, f"world config: {name} must be a positive number, got {value!r}"
        )


@dataclasses.dataclass(frozen=True)
class WorldConfig:
    """Parameters of the world layer.

    ============================  =========  ===========================================  =====
    field                         default    meaning                                      tag
    ============================  =========  ===========================================  =====
    ``speed``                     0.28       v, u per iteration                           P
    ``max_turn_deg``              15         |δ| limit, degrees per iteration             P
    ``sensor_range``              8.0        R, ray range from the rim, u                 R3
    ``contact_margin``            0.02       contact when distance ≤ this, u              R5
    ``stop_short``                0.01       a blocked kinematic move stops this short, u R6
    ``physics_timestep``          0.005      dynamic drive: MuJoCo step, s                R6
    ``single_target_return``      500        lone target returns after, iterations        R8
    ``target_return``             capture    when a consumed target returns               R25
    ``target_return_after``       500        N of the "iterations" / "first" rules        R25
    ``proximity_noise``           0.0        σ of Gaussian noise on proximities           R10
    ``noise_seed``                0          seed of the run's noise, with its seed       R10
    ``colour_misread``            0.0        P(a seen colour code is another class's)     R26
    ``wheel_friction``            1.0        μ of the wheels (dynamic)                    R26
    ``robot_mass``                0.4        chassis mass, kg (dynamic)                   R26
    ``wheel_noise``               0.0        σ of each wheel speed's relative error       R26
    ``dead_sensor``               −1         a position reading 0 (−1: none)              R26
    ============================  =========  ===========================================  =====
    """

    speed: float = 0.28
    """v: distance moved per iteration, in u (MODEL P §1); at most MAX_SPEED_U = 2r (MODEL R6)."""
    max_turn_deg: float = 15.0
    """δ is clipped to [−max_turn_deg, +max_turn_deg] degrees (MODEL P §1)."""
    sensor_range: float = 8.0
    """R: range of the distance and colour rays, measured from the rim, in u (MODEL R3, R4)."""
    contact_margin: float = 0.02
    """A contact is a robot-object distance ≤ this many u (MODEL R5)."""
    stop_short: float = 0.01
    """A kinematic move that would overlap a repulsive object stops this many u short of it;
    must be inside ``contact_margin`` so the next iteration senses the contact (MODEL R6)."""
    physics_timestep: float = 0.005
    """MuJoCo time step of the dynamic drive in s; an iteration is SECONDS_PER_ITERATION / this
    many physics steps (MODEL R6)."""
    single_target_return: int = 500
    """With a single target, a consumed target comes back after this many iterations (MODEL R8)."""
    target_return: str = "capture"
    """When a consumed target returns (MODEL R8, R25): "capture" (when another target is
    captured; a lone one after ``single_target_return``), "iterations" (after
    ``target_return_after`` iterations) or "first" (whichever of the two comes first)."""
    target_return_after: int = 500
    """N, iterations, of the "iterations" and "first" rules; 0 … 20 000 (MODEL R25)."""
    proximity_noise: float = 0.0
    """σ of zero-mean Gaussian noise added to the proximities of rays that hit something, then
    clipped to [0, 1]; 0 turns noise off (MODEL R10)."""
    noise_seed: int = 0
    """Seed of the sensor and actuation noise. A suite's run draws from
    ``conditions.run_noise_seed(noise_seed, run seed)`` (recorded in its summary.json), so
    runs get independent noise; a Simulation made without a seed uses it as is (MODEL R10)."""
    colour_misread: float = 0.0
    """Probability, 0 … 1, that a ray seeing an object reports another class's colour code
    instead (MODEL R26)."""
    wheel_friction: float = 1.0
    """μ, sliding friction of the wheels on the floor, 0.05 … 3; dynamic drive (MODEL R26)."""
    robot_mass: float = 0.4
    """Chassis mass in kg, 0.1 … 4, inertia scaled with it; dynamic drive (MODEL R26)."""
    wheel_noise: float = 0.0
    """σ, 0 … 0.5, of the relative error ε of each wheel's speed per iteration, ω(1 + ε);
    kinematic drive: the turn error those wheel speeds cause (MODEL R26)."""
    dead_sensor: int = -1
    """A sensor position 0 … 66 whose proximity, colour and contact read 0; −1 none (MODEL R26)."""

    def __post_init__(self) -> None:
        for fld in dataclasses.fields(self):
            _check_type(fld.name, fld.type, getattr(self, fld.name))
        for name in ("speed", "max_turn_deg", "sensor_range", "contact_margin", "stop_short"):
            _positive(name, getattr(self, name))
        _positive("physics_timestep", self.physics_timestep)
        if self.speed > MAX_SPEED_U:
            raise WorldConfigError(
                "speed",
                f"world config: speed ({self.speed} u per iteration) must be at most the "
                f"robot's diameter {MAX_SPEED_U} u: in a longer move per iteration the robot "
                "could pass through a wall between two checks for overlap (MODEL R6)",
            )
        if self.stop_short >= self.contact_margin:
            raise WorldConfigError(
                "stop_short",
                f"world config: stop_short ({self.stop_short} u) must be smaller than "
                f"contact_margin ({self.contact_margin} u), or a blocked move is never sensed",
            )
        ratio = SECONDS_PER_ITERATION / self.physics_timestep
        if abs(ratio - round(ratio)) > 1e-9:
            raise WorldConfigError(
                "physics_timestep",
                f"world config: physics_timestep ({self.physics_timestep} s) must divide the "
                f"iteration ({SECONDS_PER_ITERATION} s) into a whole number of steps",
            )
        if self.single_target_return < 1:
            raise WorldConfigError(
                "single_target_return",
                "world config: single_target_return must be a positive integer, "
                f"got {self.single_target_return!r}",
            )
        if self.target_return not in RETURN_RULES:
            raise WorldConfigError(
                "target_return",
                f"world config: target_return must be one of {', '.join(RETURN_RULES)}, "
                f"got {self.target_return!r}",
            )
        after = self.target_return_after
        whole = isinstance(after, int) and not isinstance(after, bool)
        if not whole or not 0 <= after <= MAX_RETURN_AFTER:
            raise WorldConfigError(
                "target_return_after",
                f"world config: target_return_after must be an integer in 0..{MAX_RETURN_AFTER} "
                f"(iterations), got {after!r}",
            )
        if not (math.isfinite(self.proximity_noise) and self.proximity_noise >= 0):
            raise WorldConfigError(
                "proximity_noise",
                f"world config: proximity_noise must be ≥ 0, got {self.proximity_noise!r}",
            )
        if not 0 <= self.noise_seed < 2**63:
            # numpy's generators take seeds >= 0 only; refused here, not at the first sense.
            raise WorldConfigError(
                "noise_seed",
                f"world config: noise_seed must be an integer in [0, 2**63), "
                f"got {self.noise_seed!r}",
            )
        for name in ("colour_misread", "wheel_friction", "robot_mass", "wheel_noise"):
            check_condition(name, getattr(self, name))
        check_condition("dead_sensor", self.dead_sensor)

    @property
    def substeps(self) -> int:
        """Physics steps per iteration in the dynamic drive (MODEL R6)."""
        return round(SECONDS_PER_ITERATION / self.physics_timestep)

    @classmethod
    def from_dict(cls, values: Mapping[str, Any] | None) -> WorldConfig:
        """Build from a plain mapping (a suite file's table); unknown keys are an error."""
        values = dict(values or {})
        known = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(values) - known)
        if unknown:
            raise WorldConfigError(
                unknown[0],
                f"world config: unknown key(s) {', '.join(map(repr, unknown))}; "
                f"known keys: {', '.join(sorted(known))}",
            )
        return cls(**values)

    def to_dict(self) -> dict[str, Any]:
        """Plain dict of every field (for results and logs)."""
        return dataclasses.asdict(self)
