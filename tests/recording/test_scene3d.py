"""The 3D scene: shapes read from the model, the robot's body pose over time, the blueprint."""

from __future__ import annotations

import math

import numpy as np
import pytest
import rerun.blueprint as rrb

from antnav.recording import Recorder, palette
from antnav.recording import entities as ent
from antnav.recording.blueprint import default_blueprint
from antnav.recording.readback import read_recording
from antnav.recording.scene3d import world_shapes
from antnav.runs import RunSpec, run_batch
from antnav.world import Simulation, load_world


def by_name(shapes):
    return {s.name: s for s in shapes}


def test_the_empty_worlds_shapes_are_its_mjcf():
    world, targets, robot = (by_name(s) for s in world_shapes(Simulation(load_world("empty"))))
    # antnav/models/worlds/empty.xml: four walls, a floor plane, two 0.2 m square targets
    north = world["wall_north"]
    assert north.kind == "box" and north.rgb == palette.REPULSIVE
    np.testing.assert_allclose(north.size, [2.1, 0.05, 0.05])
    np.testing.assert_allclose(north.pos, [0.0, 2.05, 0.05])
    assert world["floor"].kind == "box" and world["floor"].pos[2] == 0.0
    assert set(world) == {"floor", "wall_north", "wall_south", "wall_east", "wall_west"}
    np.testing.assert_allclose(targets["target_0"].pos, [-1.0, 1.0, 0.05])
    np.testing.assert_allclose(targets["target_1"].size, [0.1, 0.1, 0.05])
    # antnav/models/robot.xml, in the chassis frame: the disc, the caster, two wheels
    disc = robot["robot/disc"]
    assert disc.kind == "cylinder" and disc.rgb == palette.ROBOT
    np.testing.assert_allclose(disc.size[:2], [0.1, 0.02])
    np.testing.assert_allclose(disc.pos, [0.0, 0.0, 0.05], atol=1e-12)
    np.testing.assert_allclose(robot["robot/left_wheel"].pos, [0.0, 0.075, 0.03], atol=1e-12)
    np.testing.assert_allclose(robot["robot/caster"].pos, [-0.07, 0.0, 0.01], atol=1e-12)


def test_rotated_and_round_obstacles_of_the_rich_world():
    world, _, _ = (by_name(s) for s in world_shapes(Simulation(load_world("rich"))))
    bar = world["obstacle_bar"]  # euler="0 0 20": a 20° turn about z
    half = math.radians(10.0)
    np.testing.assert_allclose(np.abs(bar.quat), [math.cos(half), 0, 0, math.sin(half)], atol=1e-9)
    assert world["obstacle_drum"].kind == "cylinder"
    assert world["obstacle_egg"].kind == "ellipsoid"
    assert world["obstacle_pillar"].kind == "capsule"


def test_the_default_blueprint_has_a_3d_view_of_the_scene():
    blueprint = default_blueprint((-21.0, 21.0, -21.0, 21.0))
    found = []

    def walk(node):
        if isinstance(node, rrb.Spatial3DView):
            found.append(node)
        for child in getattr(node, "contents", None) or []:
            if not isinstance(child, str):
                walk(child)

    for part in blueprint.root_container, *getattr(blueprint, "panels", ()):
        walk(part)
    assert len(found) == 1 and found[0].name == "World in 3D"


@pytest.fixture(scope="module")
def dynamic_recording(tmp_path_factory):
    path = tmp_path_factory.mktemp("scene3d") / "run.rrd"
    spec = RunSpec("rich", "system2", "dynamic", 1, 0, 300, {})
    (result,) = run_batch([spec], observer=Recorder(path=path, every=3))
    return read_recording(path), result


def test_the_recording_holds_every_geom_in_3d(dynamic_recording):
    back, _ = dynamic_recording
    geoms = [e for e in back if e.startswith(ent.GEOMS3D + "/")]
    assert len(geoms) == 13  # floor, 4 walls, 8 obstacles of rich.xml
    assert "Boxes3D:half_sizes" in back[ent.shape_entity(ent.GEOMS3D, "wall_north")].static
    assert "Capsules3D:lengths" in back[ent.shape_entity(ent.GEOMS3D, "obstacle_pillar")].static
    robot = [e for e in back if e.startswith(ent.ROBOT3D + "/")]
    assert len(robot) == 4  # disc, caster, two wheels
    assert len(back[ent.TARGETS3D].static["Boxes3D:centers"]) == 4


def test_the_robot_moves_with_its_dynamic_body_pose(dynamic_recording):
    back, result = dynamic_recording
    robot = back[ent.ROBOT3D]
    assert robot.times.tolist() == list(range(0, 300, 3))
    xyz = np.array([row[0] for row in robot.columns["Transform3D:translation"]])
    xyzw = np.array([row[0] for row in robot.columns["Transform3D:quaternion"]])
    poses = result.poses[robot.times]  # x u, y u, heading rad, the same iterations
    # The body frame sits at the robot's centre: the top view's pose, in metres (float32)
    np.testing.assert_allclose(xyz[:, :2], poses[:, :2] / 10.0, atol=1e-6)
    # Upright (MODEL R6 note): a pure yaw, the heading, as a unit quaternion
    np.testing.assert_allclose(np.linalg.norm(xyzw, axis=1), 1.0, atol=1e-6)
    np.testing.assert_allclose(xyzw[:, :2], 0.0, atol=1e-6)
    yaw = 2.0 * np.arctan2(xyzw[:, 2], xyzw[:, 3])
    np.testing.assert_allclose(np.remainder(yaw - poses[:, 2] + np.pi, 2 * np.pi), np.pi, atol=1e-5)
    # MuJoCo integrated it: the body is not simply placed on the floor at z = 0 every time
    assert np.ptp(xyz[:, 2]) > 0.0


def test_targets_turn_grey_in_3d_when_consumed(dynamic_recording):
    back, result = dynamic_recording
    assert result.counts["captures"] >= 1
    rows = back[ent.TARGETS3D].columns["Boxes3D:colors"]
    grey = np.uint32(int.from_bytes(bytes([*palette.CONSUMED, 255]), "big"))
    assert any(grey in row for row in rows)


def test_the_kinematic_robot_moves_with_its_pose_though_senses_skip_placing_it(tmp_path):
    """Most kinematic senses skip mj_kinematics (nothing within reach, MODEL R6): the 3D
    scene still draws the robot where it is, at every recorded iteration."""
    path = tmp_path / "run.rrd"
    spec = RunSpec("empty", "system2", "kinematic", 1, 0, 300, {})
    (result,) = run_batch([spec], observer=Recorder(path=path, every=3, scene_3d=True))
    robot = read_recording(path)[ent.ROBOT3D]
    xyz = np.array([row[0] for row in robot.columns["Transform3D:translation"]])
    xyzw = np.array([row[0] for row in robot.columns["Transform3D:quaternion"]])
    poses = result.poses[robot.times]
    np.testing.assert_allclose(xyz[:, :2], poses[:, :2] / 10.0, atol=1e-6)
    yaw = 2.0 * np.arctan2(xyzw[:, 2], xyzw[:, 3])
    np.testing.assert_allclose(np.remainder(yaw - poses[:, 2] + np.pi, 2 * np.pi), np.pi, atol=1e-5)
    assert np.ptp(poses[:, 0]) > 5.0  # it did drive


def test_body_poses_survive_many_flushes_of_reused_buffers(tmp_path):
    # Rows are copied out of the preallocated buffers at each flush, before they are
    # refilled: with a flush every 7 samples, every sent pose must still be its own.
    path = tmp_path / "run.rrd"
    spec = RunSpec("risky", "system2", "dynamic", 2, 0, 120, {})
    (result,) = run_batch([spec], observer=Recorder(path=path, every=1, flush_every=7))
    back = read_recording(path)
    robot, top = back[ent.ROBOT3D], back[ent.ROBOT]
    assert robot.times.tolist() == list(range(120))
    xyz = np.array([row[0] for row in robot.columns["Transform3D:translation"]])
    np.testing.assert_allclose(xyz[:, :2], result.poses[:120, :2] / 10.0, atol=1e-6)
    xy = np.array([row[0] for row in top.columns["Points2D:positions"]])
    np.testing.assert_allclose(xy, result.poses[:120, :2], atol=1e-4)
    # ...and the robot moved, so a stale row would show
    assert np.ptp(xy[:, 0]) + np.ptp(xy[:, 1]) > 0.5


def test_the_placed_kinematic_body_pose_is_mujocos():
    """Under the kinematic drive the recorder derives the chassis pose from the planar pose
    (no mj_kinematics per iteration): at every iteration of a run it equals the pose MuJoCo
    places the body at (current_data: mj_kinematics at the current pose), up to rounding."""
    from antnav.recording.scene3d import chassis_offset, placed_body_poses

    class BodyPoses:
        def __init__(self):
            self.poses, self.pos, self.quat = [], [], []

        def begin(self, specs, world_spec, brain):
            pass

        def iteration(self, n, sims, obs, deltas, brain, events):
            sim = sims[0]
            data, chassis = sim.current_data(), sim.index.chassis_body
            self.poses.append(sim.pose)
            self.pos.append(data.xpos[chassis].copy())
            self.quat.append(data.xquat[chassis].copy())

        def end(self, results):
            pass

    seen = BodyPoses()
    run_batch([RunSpec("risky", "system1", "kinematic", 3, 1, 400, {})], observer=seen)
    poses, pos, quat = (np.array(v) for v in (seen.poses, seen.pos, seen.quat))
    assert np.ptp(poses[:, 2]) > 1.0  # it turned
    offset = chassis_offset(poses[7], pos[7], quat[7])
    placed_pos, placed_quat = placed_body_poses(poses, offset)
    np.testing.assert_allclose(placed_pos, pos, rtol=0, atol=1e-12)
    # q and −q are the same rotation
    sign = np.sign(np.sum(placed_quat * quat, axis=1))[:, None]
    np.testing.assert_allclose(placed_quat * sign, quat, rtol=0, atol=1e-12)
