"""The lockstep WorldBatch and the kinematic senses that skip mj_collision (MODEL §9, R5, R6)."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from antnav.world import Simulation, WorldBatch, WorldConfig
from antnav.world.simulation import OBSERVATION_KEYS

V_M = 0.028  # one move, m (0.28 u)


def commands(batch: int, n: int, seed: int) -> np.ndarray:
    """Random turns in [−20°, 20°] (some clipped), with runs of straight moves into walls."""
    rng = np.random.default_rng(seed)
    deltas = rng.uniform(-20.0, 20.0, (n, batch))
    deltas[rng.random((n, batch)) < 0.6] = 0.0
    return deltas


def alone(spec, drive, starts, deltas, config=None):
    """Each robot stepped on its own Simulation: observations (n, 4, B, 67), poses, events."""
    n, batch = deltas.shape
    obs = np.zeros((n, 4, batch, 67))
    poses = np.zeros((n, batch, 3))
    events = [[] for _ in range(batch)]
    for b in range(batch):
        sim = Simulation(spec, drive=drive, start=starts[b], config=config)
        for k in range(n):
            seen = sim.sense()
            obs[k, :, b] = [seen[key] for key in OBSERVATION_KEYS]
            poses[k, b] = sim.pose
            events[b] += sim.events
            sim.act(deltas[k, b])
    return obs, poses, events


def together(spec, drive, starts, deltas, config=None, threads=1):
    n, batch = deltas.shape
    sims = [Simulation(spec, drive=drive, start=s, config=config) for s in starts]
    world = WorldBatch(sims, threads=threads)
    obs = np.zeros((n, 4, batch, 67))
    poses = np.zeros((n, batch, 3))
    events = [[] for _ in range(batch)]
    for k in range(n):
        rows = world.sense()
        obs[k] = [rows[key] for key in OBSERVATION_KEYS]
        poses[k] = world.poses()
        for b, sim in enumerate(sims):
            events[b] += sim.events
        world.act(deltas[k].tolist())
    return obs, poses, events, sims


@pytest.mark.parametrize("world", ["empty", "risky", "rich"])
def test_a_kinematic_batch_senses_what_each_robot_senses_alone(shipped_worlds, world):
    spec = shipped_worlds[world]
    starts = [0, 1, 2, 0, 1]
    deltas = commands(len(starts), 600, seed=4)
    obs_a, poses_a, events_a = alone(spec, "kinematic", starts, deltas)
    obs_b, poses_b, events_b, _ = together(spec, "kinematic", starts, deltas)
    assert np.array_equal(obs_a, obs_b)
    assert np.array_equal(poses_a, poses_b)
    assert events_a == events_b
    kinds = {e.kind for run in events_b for e in run}
    assert "collision" in kinds  # the runs do touch walls
    assert obs_b[:, 2].any() and obs_b[:, 0].any()


def test_noisy_sensors_in_a_batch_draw_what_they_draw_alone(shipped_worlds):
    spec = shipped_worlds["risky"]
    config = WorldConfig(proximity_noise=0.05, noise_seed=3)
    deltas = commands(3, 200, seed=1)
    obs_a, _, _ = alone(spec, "kinematic", [0, 1, 2], deltas, config)
    obs_b, _, _, _ = together(spec, "kinematic", [0, 1, 2], deltas, config)
    assert np.array_equal(obs_a, obs_b)
    clean, _, _ = alone(spec, "kinematic", [0, 1, 2], deltas)
    assert not np.array_equal(obs_a[:, 0], clean[:, 0])  # the noise is on


@pytest.mark.parametrize("threads", [1, 2])
def test_dynamic_batch_on_threads_equals_each_robot_alone(shipped_worlds, threads):
    spec = shipped_worlds["rich"]
    starts = [0, 1, 2]
    deltas = commands(len(starts), 80, seed=2)
    obs_a, poses_a, events_a = alone(spec, "dynamic", starts, deltas)
    obs_b, poses_b, events_b, sims = together(spec, "dynamic", starts, deltas, threads=threads)
    assert np.array_equal(obs_a, obs_b)
    assert np.array_equal(poses_a, poses_b)
    assert events_a == events_b
    assert all(sim.iteration == 80 for sim in sims)
    assert np.abs(poses_b[-1] - poses_b[0]).max() > 0.5  # they did drive


def test_rows_of_robots_left_out_read_zero(shipped_worlds):
    spec = shipped_worlds["risky"]
    sims = [Simulation(spec, start=s) for s in (0, 1, 2)]
    world = WorldBatch(sims)
    world.observation[...] = 7.0
    rows = world.sense(alive=[0, 2])
    for key in OBSERVATION_KEYS:
        assert np.all(rows[key][1] == 0.0)
        assert np.array_equal(rows[key][2], Simulation(spec, start=2).sense()[key])
    assert rows["proximity"][2].any()


def test_a_failing_robot_is_reported_and_reads_zero(shipped_worlds, monkeypatch):
    spec = shipped_worlds["risky"]
    sims = [Simulation(spec, start=s) for s in (2, 1)]
    world = WorldBatch(sims)

    def broken():
        raise RuntimeError("sensor fault")

    monkeypatch.setattr(sims[1], "sense_world", broken)
    failed = []
    rows = world.sense(on_error=failed.append)
    assert failed == [1]
    assert np.all(rows["proximity"][1] == 0.0) and rows["proximity"][0].any()
    with pytest.raises(RuntimeError, match="sensor fault"):
        world.sense()


@pytest.mark.parametrize(("drive", "n"), [("kinematic", 300), ("dynamic", 40)])
def test_robots_on_models_of_their_own_sense_what_they_sense_alone(shipped_worlds, drive, n):
    """E.g. worlds drawn per run: one colour table per row, each robot's own physics."""
    worlds = [shipped_worlds[name] for name in ("risky", "rich", "empty")]
    deltas = commands(3, n, seed=6)
    sims = [Simulation(spec, drive=drive, start=b) for b, spec in enumerate(worlds)]
    world = WorldBatch(sims, threads=2)
    seen = np.zeros((n, 4, 3, 67))
    for k in range(n):
        rows = world.sense()
        seen[k] = [rows[key] for key in OBSERVATION_KEYS]
        world.act(deltas[k].tolist())
    for b, spec in enumerate(worlds):
        obs, _, _ = alone(spec, drive, [b], deltas[:, b : b + 1])
        assert np.array_equal(seen[:, :, b : b + 1], obs)
    assert seen[:, 1].any()  # colours seen
    assert drive == "dynamic" or seen[:, 2].any()  # walls touched


def test_a_batch_needs_one_drive_one_sensor_geometry_and_whole_threads(shipped_worlds):
    empty = shipped_worlds["empty"]
    with pytest.raises(ValueError, match="another robot radius or sensor range"):
        WorldBatch([Simulation(empty), Simulation(empty, config=WorldConfig(sensor_range=6))])
    with pytest.raises(ValueError, match="drives dynamic, not kinematic"):
        WorldBatch([Simulation(empty), Simulation(empty, drive="dynamic")])
    with pytest.raises(ValueError, match="threads must be a positive integer"):
        WorldBatch([Simulation(empty)], threads=0)
    with pytest.raises(ValueError, match="no Simulations"):
        WorldBatch([])
    sim = Simulation(empty)
    WorldBatch([sim, Simulation(empty)])
    with pytest.raises(RuntimeError, match="senses in a WorldBatch"):
        sim.sense()


def nearest_listed_m(sim, collide) -> float:
    """Nearest disc contact mj_collision lists at the robot's pose, m (inf: none), computed on
    a scratch MjData, so the Simulation's own data and calls are not involved."""
    model, index = sim.model, sim.index
    scratch = mujoco.MjData(model)
    scratch.mocap_pos[:] = sim.data.mocap_pos
    a = index.qpos_adr
    x, y, heading = sim.pose
    scratch.qpos[a : a + 7] = (x / 10, y / 10, 0, np.cos(heading / 2), 0, 0, np.sin(heading / 2))
    mujoco.mj_kinematics(model, scratch)
    collide(model, scratch)
    disc = index.chassis_geom
    contacts = (scratch.contact[k] for k in range(scratch.ncon))
    return min((c.dist for c in contacts if disc in c.geom), default=np.inf)


@pytest.mark.parametrize("world", ["empty", "risky", "rich"])
def test_a_sense_skips_mj_collision_only_with_nothing_within_a_move(shipped_worlds, world):
    """Whenever a sense did not call mj_collision, no geom was within v of the disc."""
    sim = Simulation(shipped_worlds[world], start=1)
    calls = []
    original = mujoco.mj_collision
    deltas = commands(1, 1500, seed=9)[:, 0]
    skipped_nearest = []
    try:
        mujoco.mj_collision = lambda m, d: (calls.append(1), original(m, d))
        for delta in deltas:
            before = len(calls)
            sim.sense()
            if len(calls) == before:
                skipped_nearest.append(nearest_listed_m(sim, original))
                assert not sim.data.ncon and not sim.sensors.near_repulsive
            sim.act(delta)
    finally:
        mujoco.mj_collision = original
    skipped = len(skipped_nearest)
    assert 0.05 * len(deltas) < skipped < len(deltas)  # it skips, not always
    # no contact (margin 0.002 m) and nothing the next move (0.028 m) could reach
    assert min(skipped_nearest) >= V_M
