"""The model test of a world, in the style of MuJoCo Menagerie's ``test/model_test.py`` (R9).

Menagerie compiles each ``scene*.xml``, steps it for 1 s of simulated time with pseudorandom
controls over the actuators' ranges and fails on any MuJoCo warning. :func:`check_world` does
that for a world with the robot, in both drives, through the fast path that runs use: no
visual geom on the sensor plane, every start pose leaves the robot out of the walls, and
``iterations`` iterations of random commands δ raise no MuJoCo warning and keep the pose and
the readings finite. :func:`check_model` is Menagerie's test of a compiled scene. The shipped
worlds and scenes pass them (tests/world/test_model_check.py, test_scene_file.py); ``antnav
scene`` and ``antnav run --world PATH`` run :func:`check_world` on a user's world first.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import mujoco
import numpy as np

from antnav.world.config import WorldConfig
from antnav.world.errors import WorldError
from antnav.world.simulation import Simulation
from antnav.world.vocabulary import DRIVES
from antnav.world.worlds import WorldSpec

CHECK_ITERATIONS = 1000
"""Iterations of random commands per drive (100 s of simulated time; Menagerie steps each
model for 1 s with pseudorandom controls over their ranges)."""


def check_model(model: mujoco.MjModel, data: mujoco.MjData, steps: int, seed: int = 0) -> None:
    """Step a compiled model ``steps`` times with random controls in their ranges (Menagerie).

    Raises WorldError naming the first MuJoCo warning or non-finite state. For an MJCF scene
    (antnav.world.scene_file) as a MuJoCo user would simulate it.
    """
    rng = np.random.default_rng(seed)
    low, high = model.actuator_ctrlrange.T
    for step in range(steps):
        data.ctrl[:] = rng.uniform(low, high)
        mujoco.mj_step(model, data)
        _raise_on_warning(data, f"step {step}")
        if not (np.all(np.isfinite(data.qpos)) and np.all(np.isfinite(data.sensordata))):
            raise WorldError(f"step {step}: the state or the sensors are not finite (NaN)")


def check_world(
    spec: WorldSpec,
    config: WorldConfig | Mapping[str, Any] | None = None,
    iterations: int = CHECK_ITERATIONS,
    seed: int = 0,
) -> None:
    """Raise :class:`WorldError` naming the world, drive and iteration if it fails (R9).

    ``config``: the world config, or its overrides as a mapping (``--world-set``).

    No visual geom (of no object class, not the floor) crosses the sensor plane, where
    MuJoCo's rangefinders would see it. For each drive: at every start pose the disc overlaps
    no repulsive object; then from start
    0, ``iterations`` random commands δ ∈ [−15°, 15°] (seeded) give no MuJoCo warning, a
    finite pose and finite readings.
    """
    if not isinstance(config, WorldConfig):
        config = WorldConfig.from_dict(dict(config or {}))
    decoration = _visual_geom_on_the_sensor_plane(Simulation(spec, config=config))
    if decoration is not None:
        raise WorldError(
            f"world {spec.name!r} ({spec.source}): visual geom {decoration!r} crosses the "
            "robot's sensor plane: the MJCF's rangefinders would see it and antnav's rays "
            "would not (MODEL R3); move it off the plane or make it an object"
        )
    for drive in DRIVES:
        where = f"world {spec.name!r} ({spec.source}), {drive} drive"
        for start in range(len(spec.starts)):
            sim = Simulation(spec, drive=drive, start=start, config=config)
            mujoco.mj_kinematics(sim.model, sim.data)
            mujoco.mj_collision(sim.model, sim.data)
            wall = _wall_overlapping(sim)
            if wall is not None:
                raise WorldError(f"{where}: start pose {start} puts the robot inside {wall!r}")
        sim = Simulation(spec, drive=drive, start=0, config=config)
        rng = np.random.default_rng(seed)
        limit = config.max_turn_deg
        for iteration in range(iterations + 1):
            obs = sim.sense()
            _raise_on_warning(sim.data, f"{where}, iteration {iteration}")
            readings = np.concatenate([obs[key] for key in obs])
            if not (np.all(np.isfinite(sim.pose)) and np.all(np.isfinite(readings))):
                raise WorldError(f"{where}, iteration {iteration}: pose or readings are NaN")
            if iteration < iterations:
                sim.act(float(rng.uniform(-limit, limit)))


def _visual_geom_on_the_sensor_plane(sim: Simulation) -> str | None:
    """Name of a world geom of no class (not the floor) whose height spans the rays', or None.

    The fast path's rays see geom groups 0 and 1 only (the objects); a rangefinder sees every
    geom but its own body's, so such a geom would make the two disagree.
    """
    model, data, index = sim.model, sim.data, sim.index
    mujoco.mj_kinematics(model, data)
    z = float(data.site_xpos[index.sensor_site, 2])
    robot_body = model.body_rootid[index.chassis_body]
    for g in range(model.ngeom):
        if index.geom_class[g] or model.body_rootid[model.geom_bodyid[g]] == robot_body:
            continue
        if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_PLANE:
            continue
        rotation = data.geom_xmat[g].reshape(3, 3)
        centre = data.geom_xpos[g] + rotation @ model.geom_aabb[g, :3]
        half = np.abs(rotation) @ model.geom_aabb[g, 3:]
        if centre[2] - half[2] <= z <= centre[2] + half[2]:
            return index.geom_names[g]
    return None


def _wall_overlapping(sim: Simulation) -> str | None:
    """Name of a repulsive geom the disc penetrates (distance < 0), else None."""
    index = sim.index
    for contact in sim.data.contact[: sim.data.ncon]:
        g1, g2 = contact.geom
        if index.chassis_geom in (g1, g2):
            other = g2 if g1 == index.chassis_geom else g1
            if index.geom_class[other] == 1 and contact.dist < 0.0:
                return index.geom_names[other]
    return None


def _raise_on_warning(data: mujoco.MjData, where: str) -> None:
    for i, warning in enumerate(data.warning):
        if warning.number:
            name = mujoco.mjtWarning(i).name
            raise WorldError(f"{where}: MuJoCo warning {name} (at index {warning.lastinfo})")
