"""Sensor geometry against hand-computed facts (MODEL P §1, R3–R5)."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from antnav.world import BEARINGS_DEG, N_SENSORS, Simulation, WorldConfig
from antnav.world.sensors import colour_code, contact_position

R = 8.0  # sensor range, u (MODEL R3)
BLUE = 0.2 + 0.8 * (2.0 / 3.0)
YELLOW = 0.2 + 0.8 * (1.0 / 6.0)
# A wall whose face is the plane x = 5 u, 30 u long: centre x = 5.5 u, half thickness 0.5 u.
WALL_X5 = '<geom name="wall" class="repulsive" pos="0.55 0 0.05" size="0.05 1.5 0.05"/>'
FAR_TARGET = (
    '<body name="target" mocap="true" pos="-1.5 1.5 0.05"><geom class="attractive"/></body>'
)
FAR_WALL = '<geom name="wall_far" class="repulsive" pos="-1.55 0 0.05" size="0.05 1.5 0.05"/>'


def test_bearings_span_the_front_half_evenly():
    assert N_SENSORS == 67
    assert BEARINGS_DEG[0] == -90.0 and BEARINGS_DEG[-1] == 90.0 and BEARINGS_DEG[33] == 0.0
    assert np.allclose(np.diff(BEARINGS_DEG), 180.0 / 66.0)


def test_colour_codes_of_blue_yellow_red_green():
    assert colour_code((0, 0, 1, 1)) == pytest.approx(0.7333333333)
    assert colour_code((1, 1, 0, 1)) == pytest.approx(0.3333333333)
    assert colour_code((1, 0, 0, 1)) == pytest.approx(0.2)
    assert colour_code((0, 1, 0, 1)) == pytest.approx(0.2 + 0.8 / 3.0)


def test_wall_ahead_gives_the_plane_distance_at_each_bearing(make_world):
    """Facing a plane 5 u ahead, the ray at bearing θ meets it 5/cos θ from the centre."""
    sim = Simulation(make_world(WALL_X5 + FAR_TARGET), start=0)  # at (0, 0) heading +x
    obs = sim.sense()
    theta = np.radians(BEARINGS_DEG)
    expected = np.zeros(N_SENSORS)
    front = np.cos(theta) > 1e-9
    d = 5.0 / np.cos(theta[front]) - 1.0  # from the rim, r = 1 u
    expected[front] = np.maximum(0.0, 1.0 - d / R)
    assert obs["proximity"][33] == pytest.approx(0.5)  # 4 u from the rim: 1 − 4/8
    np.testing.assert_allclose(obs["proximity"], expected, atol=1e-9)
    seen = expected > 0
    assert seen.sum() == 2 * 20 + 1  # |θ| < acos(5/9) = 56.25°: positions 13 … 53
    np.testing.assert_allclose(obs["colour"][seen], BLUE)
    assert np.all(obs["colour"][~seen] == 0.0)
    np.testing.assert_allclose(sim.distances[seen], d[seen[front]], atol=1e-9)
    assert np.all(np.isinf(sim.distances[~seen]))
    assert not obs["contact_repulsive"].any() and not obs["contact_attractive"].any()


def test_wall_on_the_right_is_seen_at_negative_bearings(make_world):
    """Heading +y, the plane x = 5 u is to the right: bearings are positive to the left."""
    sim = Simulation(make_world(WALL_X5 + FAR_TARGET), start=1)  # heading 90°
    proximity = sim.sense()["proximity"]
    theta = np.radians(BEARINGS_DEG)
    expected = np.zeros(N_SENSORS)
    right = -np.sin(theta) > 1e-9  # the ray's x component, world angle 90° + θ
    expected[right] = np.maximum(0.0, 1.0 - (5.0 / -np.sin(theta[right]) - 1.0) / R)
    assert proximity[0] == pytest.approx(0.5)
    np.testing.assert_allclose(proximity, expected, atol=1e-9)
    assert not proximity[33:].any()


def test_yellow_target_ahead_gives_the_yellow_code(make_world):
    """A 2 × 2 u target centred 4 u ahead: its face x = 3 u, |y| ≤ 1 u, seen for |θ| ≤ 18.4°."""
    body = (
        FAR_WALL
        + '<body name="target" mocap="true" pos="0.4 0 0.05"><geom class="attractive"/></body>'
    )
    sim = Simulation(make_world(body), start=0)
    obs = sim.sense()
    seen = np.abs(BEARINGS_DEG) <= math.degrees(math.atan(1.0 / 3.0))
    assert np.flatnonzero(seen).tolist() == list(range(27, 40))
    np.testing.assert_allclose(obs["colour"][seen], YELLOW)
    assert np.all(obs["colour"][~seen] == 0.0)
    d = 3.0 / np.cos(np.radians(BEARINGS_DEG[seen])) - 1.0
    np.testing.assert_allclose(obs["proximity"][seen], 1.0 - d / R, atol=1e-9)


@pytest.mark.parametrize("drive", ["kinematic", "dynamic"])
def test_no_ray_hits_the_robot_itself(shipped_worlds, drive):
    """Rays are cast from inside the disc, through the wheels: only the geom mask hides them."""
    sim = Simulation(shipped_worlds["empty"], drive=drive, start=0)
    obs = sim.sense()
    robot_geoms = {g for g in range(sim.model.ngeom) if sim.model.geom(g).name.startswith("robot/")}
    assert not robot_geoms & set(sim.sensors.geom_id.tolist())
    assert not obs["proximity"].any()  # nothing within 8 u of the start pose
    # the same rays without the geom-group mask do hit the robot's wheels
    geom_id = np.zeros(N_SENSORS, dtype=np.int32)
    dist = np.zeros(N_SENSORS)
    x, y, heading = sim.pose
    angles = np.radians(BEARINGS_DEG) + heading
    vec = np.column_stack([np.cos(angles), np.sin(angles), np.zeros(N_SENSORS)])
    point = np.array([x / 10, y / 10, sim.data.site_xpos[sim.index.sensor_site][2]])
    mujoco.mj_multiRay(
        sim.model, sim.data, point, vec.reshape(-1), None, 1, sim.index.chassis_body,
        geom_id, dist, None, N_SENSORS, 1.0,
    )  # fmt: skip
    hit = {sim.model.geom(g).name for g in geom_id if g >= 0}
    assert {"robot/left_wheel", "robot/right_wheel"} <= hit


def test_contact_position_is_the_nearest_bearing():
    assert contact_position(0.0) == 33
    assert contact_position(math.radians(-30.0)) == 22  # θ_22 = −90 + 22·180/66 = −30
    assert contact_position(math.radians(91.0)) == 66  # behind ±90° goes to the ends
    assert contact_position(math.radians(-170.0)) == 0
    assert contact_position(math.radians(190.0)) == 0  # 190° is −170°
    assert contact_position(math.radians(1.3)) == 33 and contact_position(math.radians(1.4)) == 34


def test_sensor_noise_is_off_by_default_and_has_its_own_seed(make_world):
    spec = make_world(WALL_X5 + FAR_TARGET)
    clean = Simulation(spec).sense()["proximity"]
    noisy = [
        Simulation(spec, config=WorldConfig(proximity_noise=0.05, noise_seed=s)).sense()
        for s in (1, 1, 2)
    ]
    p = [o["proximity"] for o in noisy]
    assert np.array_equal(p[0], p[1]) and not np.array_equal(p[0], p[2])
    seen = clean > 0
    assert not np.array_equal(p[0][seen], clean[seen])
    assert np.all(p[0][~seen] == 0.0)  # nothing seen stays nothing
    assert np.all((p[0] >= 0.0) & (p[0] <= 1.0))
    assert np.abs(p[0] - clean).max() < 0.05 * 5
