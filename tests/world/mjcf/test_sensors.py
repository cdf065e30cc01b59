"""The robot MJCF's rangefinders and touch sensors read what the fast path computes (R3, R5)."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

import antnav
from antnav.world.assembly import assemble, build_model, compile_model, index_model
from antnav.world.config import WorldConfig
from antnav.world.drive import place_robot
from antnav.world.mjcf.sensors import TOUCH_POSITIONS, MjcfSensors, compute_sensors
from antnav.world.scale import metres
from antnav.world.sensors import Sensors, contact_position

POSES = 400
"""Random poses per world and drive in the test (bench/check_mjcf_sensors.py compares 3000)."""
DEEPEST_M = 5e-4
"""Poses pressing a wall deeper than this (m) are left out: no drive reaches them."""


def _task_model(world, drive, **overrides):
    env = antnav.make_env(world, drive=drive, iterations=1, **overrides)
    env.reset()
    return env, env.physics.model.ptr, env.physics.data.ptr


def test_rangefinders_sit_on_the_rim_at_the_bearings_pointing_outward():
    _, model, data = _task_model("empty", "kinematic")
    place_robot(model, data, index_model(model, "empty"), 0.0, 0.0, 0.0)
    mujoco.mj_kinematics(model, data)
    for i in range(67):
        theta = math.radians(-90.0 + i * 180.0 / 66.0)
        site = model.sensor_objid[model.sensor(f"robot/range_{i}").id]
        assert model.sensor(f"robot/range_{i}").type == mujoco.mjtSensor.mjSENS_RANGEFINDER
        np.testing.assert_allclose(
            data.site_xpos[site], [0.1 * math.cos(theta), 0.1 * math.sin(theta), 0.05], atol=1e-12
        )
        z_axis = data.site_xmat[site].reshape(3, 3)[:, 2]
        np.testing.assert_allclose(z_axis, [math.cos(theta), math.sin(theta), 0.0], atol=1e-12)
    assert len(TOUCH_POSITIONS) == 69 and model.nsensor == 67 + 69


def test_sensor_range_is_the_rangefinders_cutoff_in_the_compiled_model(make_world):
    # A wall whose face is 0.8 m ahead of the centre: 7 u from the rim.
    path = make_world(
        '<geom name="wall" class="repulsive" size="0.05 0.5 0.1" pos="0.85 0 0.1"/>'
        '<body name="target" mocap="true" pos="-0.5 0.5 0.05">'
        '<geom class="attractive"/></body>'
    ).path
    for sensor_range, proximity in ((8.0, 1.0 - 7.0 / 8.0), (6.0, 0.0)):
        env, model, data = _task_model(path, "kinematic", sensor_range=sensor_range)
        ahead = model.sensor("robot/range_33")
        assert model.sensor_cutoff[ahead.id] == pytest.approx(metres(sensor_range), abs=1e-15)
        assert env.reset().observation["proximity"][33] == pytest.approx(proximity, abs=1e-12)
    assert data.sensordata[ahead.id] == pytest.approx(0.6)  # clamped to R = 6 u: out of range


def _strip_sensors(root) -> None:
    for element in list(root.find_all("sensor")):
        element.remove()
    for site in list(root.find_all("site")):
        if site.name.startswith(("rim_", "touch_")):
            site.remove()


@pytest.mark.parametrize("drive", ["kinematic", "dynamic"])
def test_the_sensors_leave_the_physics_unchanged(drive):
    spec = antnav.world.load_world("risky")
    models = []
    for strip in (False, True):
        arena, robot = assemble(spec.source, drive)
        if strip:
            _strip_sensors(robot.mjcf_model)
        models.append(compile_model(arena, spec.source))
    with_sensors, without = models
    assert with_sensors.nsensor == 136 and without.nsensor == 0
    for field in ("body_mass", "body_inertia", "body_ipos", "geom_size", "geom_pos", "dof_damping"):
        assert np.array_equal(getattr(with_sensors, field), getattr(without, field)), field
    trajectories = []
    for model in models:
        data = mujoco.MjData(model)
        data.ctrl[:] = [12.0, 9.0]
        for _ in range(300):
            mujoco.mj_step(model, data)
        trajectories.append(data.qpos.copy())
    assert np.array_equal(*trajectories)


def _near_surface(rng, model, data, index, x, y, heading):
    """Move a pose so its rim ends at −DEEPEST_M … 3 mm from what a random ray hits."""
    place_robot(model, data, index, x, y, heading)
    mujoco.mj_kinematics(model, data)
    angle = rng.uniform(-math.pi, math.pi)
    direction = np.array([math.cos(angle), math.sin(angle), 0.0])
    geom = np.zeros(1, np.int32)
    groups = np.array([1, 1, 0, 0, 0, 0], np.uint8)
    centre = np.array([x, y, 0.05])
    hit = mujoco.mj_ray(model, data, centre, direction, groups, 1, index.chassis_body, geom)
    if hit < 0:
        return x, y
    travel = hit - index.radius_m - rng.uniform(-0.8 * DEEPEST_M, 0.003)
    return x + travel * direction[0], y + travel * direction[1]


def _presses_a_wall(data, index) -> bool:
    """The disc is deeper than DEEPEST_M in a repulsive object (after mj_collision)."""
    for contact in data.contact:
        g1, g2 = contact.geom
        if index.chassis_geom in (g1, g2):
            other = g2 if g1 == index.chassis_geom else g1
            if index.geom_class[other] == 1 and contact.dist < -DEEPEST_M:
                return True
    return False


def _force_positions(model, data, index, x, y, heading) -> np.ndarray:
    """MODEL R5 by hand: positions nearest the bearings of the disc's contacts that push."""
    flags = np.zeros(67)
    force = np.zeros(6)
    for k in range(data.ncon):
        contact = data.contact[k]
        if contact.efc_address < 0 or index.chassis_geom not in contact.geom:
            continue
        mujoco.mj_contactForce(model, data, k, force)
        if force[0] > 0:
            bearing = math.atan2(contact.pos[1] - y, contact.pos[0] - x) - heading
            flags[contact_position(bearing)] = 1.0
    return flags


@pytest.mark.parametrize("drive", ["kinematic", "dynamic"])
@pytest.mark.parametrize("world", ["empty", "risky", "rich"])
def test_mjcf_sensors_and_the_fast_path_agree_over_random_poses(world, drive):
    """Same 67 distances (to 1e-9 u) and the same contact positions, pose by pose."""
    found = compare_over_random_poses(world, drive, POSES)
    print(
        f"{world} {drive}: {found['compared']} poses, largest |Δd| {found['worst']:.3g} u; "
        f"{found['touching']} in contact, {found['with_force']} pushing, "
        f"{found['covered']} with a covered rim point"
    )
    assert found["worst"] <= 1e-9, found
    # The poses must reach what the comparison is about: contacts, pushes, covered rim points.
    assert found["touching"] >= 50 and found["with_force"] >= 10 and found["covered"] >= 10, found


def compare_over_random_poses(world: str, drive: str, poses: int, seed: int = 24) -> dict:
    """The MJCF's sensors against the fast path's at ``poses`` random poses (every other one
    moved to touch what a random ray hits), asserting pose by pose that the same rays see
    something and the touch flags are those of the pushing contacts. Returns the largest
    distance difference (``worst``, u) and how many poses were ``compared``, ``touching``
    (a contact within the margin), ``with_force`` (a push) and ``covered`` (a rim point
    inside a wall)."""
    config = WorldConfig()
    env, model, data = _task_model(world, drive)
    spec = env.task.spec
    index = index_model(model, spec.source)
    mjcf = MjcfSensors.of(model)
    fast_model, fast_index = build_model(spec.source, drive, config)
    fast_data = mujoco.MjData(fast_model)
    fast = Sensors(fast_index, config.sensor_range, config.contact_margin)
    fast.attach(fast_model, fast_data)

    rng = np.random.default_rng(seed)
    xmin, xmax, ymin, ymax = (metres(b) for b in spec.bounds)
    worst, compared, with_force, covered, touching = 0.0, 0, 0, 0, 0
    while compared < poses:
        x, y = rng.uniform(xmin, xmax), rng.uniform(ymin, ymax)
        heading = rng.uniform(-math.pi, math.pi)
        if compared % 2:
            x, y = _near_surface(rng, model, data, index, x, y, heading)
        place_robot(fast_model, fast_data, fast_index, x, y, heading)
        mujoco.mj_kinematics(fast_model, fast_data)
        mujoco.mj_collision(fast_model, fast_data)
        if _presses_a_wall(fast_data, fast_index):
            continue
        compared += 1
        fast.point_rays(heading)
        fast.clear_contacts()
        fast.cast(x, y, fast_data.site_xpos[fast_index.sensor_site, 2])
        fast.touch(fast_data, x, y, heading)

        place_robot(model, data, index, x, y, heading)
        data.qvel[:] = 0.0
        mujoco.mj_kinematics(model, data)
        compute_sensors(model, data, forces=False)
        expected, got = fast.distances_u(), mjcf.distances_u(data, fast.hit_m, index.radius_m)
        assert np.array_equal(np.isinf(expected), np.isinf(got)), (x, y, heading)
        seen = np.isfinite(expected)
        if seen.any():
            worst = max(worst, float(np.abs(expected[seen] - got[seen]).max()))
        covered += bool(((fast.hit_m >= 0) & (fast.hit_m < index.radius_m)).any())

        compute_sensors(model, data, forces=True)
        touch = mjcf.touch_flags(data)
        assert np.array_equal(touch, _force_positions(model, data, index, x, y, heading))
        assert np.all(touch <= fast.contact_repulsive)  # a push is a contact within the margin
        with_force += bool(touch.any())
        touching += bool(fast.contact_repulsive.any())
    return {
        "worst": worst,
        "compared": compared,
        "touching": touching,
        "with_force": with_force,
        "covered": covered,
    }
