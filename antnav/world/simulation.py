"""The fast path: one robot in one world on raw MuJoCo (MjModel, MjData), no dm-control.

One iteration (MODEL §9): ``obs = sim.sense()`` (sense + events), ``delta = brain.step(obs)``,
``sim.act(delta)``. The dm-control Task (antnav.world.task) drives the same class, bound to
its physics, so both give the same trajectory for the same commands.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import mujoco
import numpy as np

from antnav.world.assembly import ModelIndex, build_model, candidate_gap, index_model
from antnav.world.conditions import for_simulation, run_noise_seed
from antnav.world.config import WorldConfig
from antnav.world.drive import (
    DynamicDrive,
    KinematicDrive,
    clip_turn,
    place_robot,
    robot_pose,
    set_pose,
)
from antnav.world.events import Event, EventBook
from antnav.world.scale import UNITS_PER_METRE, metres
from antnav.world.sensors import Sensors
from antnav.world.vocabulary import DRIVES
from antnav.world.worlds import WorldSpec


class Simulation:
    """One robot in one world (MODEL §1, §9): sense, events, act.

    Args:
        spec: the world (:func:`antnav.world.load_world`).
        drive: ``"kinematic"`` (default, the paper's robot) or ``"dynamic"`` (MODEL R6).
        start: index into ``spec.starts`` (MODEL R9).
        config: world parameters (:class:`WorldConfig`); defaults are the spec's.
        seed: the run's seed; with it the noise of the conditions is the run's own
            (``conditions.run_noise_seed``, MODEL R10, R26); without it ``noise_seed``.

    Determinism (MODEL R10): no randomness but the optional sensor noise, which has its own
    seed; the same commands give the same trajectory bit for bit.
    """

    def __init__(
        self,
        spec: WorldSpec,
        drive: str = "kinematic",
        start: int = 0,
        config: WorldConfig | None = None,
        seed: int | None = None,
    ):
        _check_drive(drive)
        config = config or WorldConfig()
        model, index = build_model(spec.source, drive, config)
        data = mujoco.MjData(model)
        self._bind(spec, model, data, index, drive, start, config, integrate=True, seed=seed)

    @classmethod
    def bound_to(
        cls,
        spec: WorldSpec,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        drive: str = "kinematic",
        start: int = 0,
        config: WorldConfig | None = None,
    ) -> Simulation:
        """A Simulation on an existing model and data (the Task's physics), reset to ``start``.

        The model must come from antnav.world.assembly for this world and drive. In the dynamic
        drive, ``act`` then only sets the wheel commands: the owner of the physics steps it.
        """
        _check_drive(drive)
        config = config or WorldConfig()
        self = cls.__new__(cls)
        self._bind(
            spec, model, data, index_model(model, spec.source), drive, start, config, False, None
        )
        return self

    def _bind(self, spec, model, data, index: ModelIndex, drive, start, config, integrate, seed):
        if not isinstance(start, (int, np.integer)) or not 0 <= start < len(spec.starts):
            raise ValueError(
                f"start must be an index into the {len(spec.starts)} start poses of world "
                f"{spec.name!r} ({spec.source}), got {start!r}"
            )
        self.spec = spec
        self.model = model
        self.data = data
        self.index = index
        self.drive = drive
        self.start = int(start)
        self.config = config
        self._integrate = integrate
        # --- physics conditions hook 1/4 (MODEL R26): the run's noise seed and conditions ---
        self.noise_seed = run_noise_seed(config.noise_seed, seed)
        self._conditions = for_simulation(config, index, drive, self.noise_seed)
        # --- end hook 1/4 ---
        noise = None
        if config.proximity_noise > 0:
            noise = (config.proximity_noise, np.random.default_rng(self.noise_seed))
        self.sensors = Sensors(index, config.sensor_range, config.contact_margin, noise)
        self._book = EventBook(
            data,
            index,
            config.single_target_return,
            config.target_return,
            config.target_return_after,
        )
        self._max_turn = config.max_turn_deg
        if drive == "kinematic":
            self._kinematic = KinematicDrive(
                model, data, index, config.speed, config.stop_short, candidate_gap(config)
            )
            self._dynamic = None
        else:
            self._kinematic = None
            self._dynamic = DynamicDrive(model, data, index, config.speed, config.substeps)
        x_u, y_u, heading_deg = spec.starts[self.start]
        self._x = metres(x_u)
        self._y = metres(y_u)
        self._heading = math.remainder(math.radians(heading_deg), 2.0 * math.pi)
        place_robot(model, data, index, self._x, self._y, self._heading)
        mujoco.mj_kinematics(model, data)
        self._sensor_z = float(data.site_xpos[index.sensor_site, 2])
        """Height of the rays in m: fixed for the kinematic robot, which stays level."""
        self.iteration = 0
        self.events: list[Event] = []
        self._sensed = False

    # -- one iteration ------------------------------------------------------------------

    def sense(self, out: Mapping[str, np.ndarray] | None = None) -> dict[str, np.ndarray]:
        """Sense at the current pose, then find this iteration's events (MODEL §9 steps 1–2).

        Returns the four (67,) float64 arrays ``proximity``, ``colour``, ``contact_repulsive``
        and ``contact_attractive`` (MODEL R3–R5), new at every call, or written into ``out`` (a
        mapping with those keys, e.g. rows of batch arrays) and returned as ``out``. Events go
        to ``self.events``; a captured target is consumed after it is sensed.
        """
        model, data, index, sensors = self.model, self.data, self.index, self.sensors
        if self._kinematic is not None:
            # the kinematic robot is always at rest: only its pose changes
            set_pose(data.qpos, index.qpos_adr, self._x, self._y, self._heading)
        if self._book.consumed >= 0:
            self._book.before_sensing(self.iteration)
        mujoco.mj_kinematics(model, data)
        mujoco.mj_collision(model, data)
        if self._kinematic is not None:
            x, y, heading = self._x, self._y, self._heading
            z = self._sensor_z
        else:
            x, y, heading = robot_pose(data, index)
            z = data.site_xpos[index.sensor_site, 2]
        sensors.cast(model, data, x, y, z, heading)
        sensors.touch(data, x, y, heading)
        # --- physics conditions hook 2/4 (MODEL R26): misreadings, dead position ---
        if self._conditions is not None:
            self._conditions.sensed(sensors)
        # --- end hook 2/4 ---
        if sensors.repulsive_object >= 0 or sensors.touched_targets:
            self.events = self._book.update(
                self.iteration,
                x * UNITS_PER_METRE,
                y * UNITS_PER_METRE,
                sensors.repulsive_object,
                sensors.touched_targets,
            )
        else:
            self._book.in_repulsive_contact = False
            self.events = []
        self._sensed = True
        if out is None:
            # the sensors make new arrays at every sense: handing them out is safe
            return {
                "proximity": sensors.proximity,
                "colour": sensors.colour,
                "contact_repulsive": sensors.contact_repulsive,
                "contact_attractive": sensors.contact_attractive,
            }
        out["proximity"][...] = sensors.proximity
        out["colour"][...] = sensors.colour
        out["contact_repulsive"][...] = sensors.contact_repulsive
        out["contact_attractive"][...] = sensors.contact_attractive
        return out

    def act(self, delta_deg: float) -> None:
        """Turn by δ degrees (left positive), then move (MODEL §9 step 4, R6).

        δ outside [−15°, 15°] is clipped; NaN or ±inf raise ValueError. Kinematic: the heading
        turns by δ, then the robot moves v, stopping ``stop_short`` u before a repulsive object
        it would overlap. Dynamic: δ and v become wheel speeds and MuJoCo integrates.
        """
        delta = clip_turn(delta_deg, self._max_turn)
        # --- physics conditions hook 3/4 (MODEL R26): kinematic wheel-speed noise ---
        if self._conditions is not None:
            delta = self._conditions.turn(delta)
        # --- end hook 3/4 ---
        if self._kinematic is not None:
            if not self._sensed:
                # The list of nearby objects must be the current pose's.
                place_robot(self.model, self.data, self.index, self._x, self._y, self._heading)
                mujoco.mj_kinematics(self.model, self.data)
                mujoco.mj_collision(self.model, self.data)
                self.sensors.touch(self.data, self._x, self._y, self._heading)
            self._heading = math.remainder(self._heading + math.radians(delta), 2.0 * math.pi)
            self._x, self._y = self._kinematic.move(
                self._x, self._y, self._heading, self.sensors.near_repulsive
            )
        else:
            self._dynamic.command(delta)
            # --- physics conditions hook 4/4 (MODEL R26): dynamic wheel-speed noise ---
            if self._conditions is not None:
                self._conditions.wheels(self.data)
            # --- end hook 4/4 ---
            if self._integrate:
                self._dynamic.integrate()
        self.iteration += 1
        self._sensed = False

    # -- state ----------------------------------------------------------------------------

    @property
    def pose(self) -> np.ndarray:
        """(3,) copy: x u, y u, heading rad (counter-clockwise from +x, in [−π, π])."""
        if self._kinematic is not None:
            x, y, heading = self._x, self._y, self._heading
        else:
            x, y, heading = robot_pose(self.data, self.index)
        return np.array([x * UNITS_PER_METRE, y * UNITS_PER_METRE, heading])

    @property
    def distances(self) -> np.ndarray:
        """(67,) ray distances from the rim in u at the last sense; inf: nothing within R."""
        return self.sensors.distances_u()

    @property
    def target_active(self) -> np.ndarray:
        """(n_targets,) bool copy, spec order: False while a target is consumed (MODEL R8)."""
        return self._book.active.copy()

    @property
    def target_names(self) -> list[str]:
        """Target names in spec order (MODEL R8)."""
        return list(self.index.target_names)

    def warnings(self) -> dict[str, int]:
        """MuJoCo warnings raised so far, by name (empty when none)."""
        return {
            mujoco.mjtWarning(i).name: int(w.number)
            for i, w in enumerate(self.data.warning)
            if w.number
        }


def _check_drive(drive: str) -> None:
    if drive not in DRIVES:
        raise ValueError(f"drive must be one of {', '.join(DRIVES)}, got {drive!r}")
