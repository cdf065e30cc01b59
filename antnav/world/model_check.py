"""The model test of a world, in the style of MuJoCo Menagerie's ``test/model_test.py`` (R9).

Menagerie compiles each model, steps it with random controls and fails on any MuJoCo warning
or NaN. :func:`check_world` does that for a world with the robot, in both drives, through the
fast path that runs use: every start pose leaves the robot out of the walls, and
``iterations`` iterations of random commands δ raise no MuJoCo warning and keep the pose and
the readings finite. The shipped worlds pass it (tests/world/test_model_check.py); ``antnav
scene`` and ``antnav run --world PATH`` run it on a user's world before using it.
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
"""Iterations of random commands per drive (Menagerie steps its models 1000 times too)."""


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

    For each drive: at every start pose the disc overlaps no repulsive object; then from start
    0, ``iterations`` random commands δ ∈ [−15°, 15°] (seeded) give no MuJoCo warning, a
    finite pose and finite readings.
    """
    if not isinstance(config, WorldConfig):
        config = WorldConfig.from_dict(dict(config or {}))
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
