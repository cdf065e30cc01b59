"""The lockstep WorldBatch and the kinematic senses that skip mj_collision (MODEL §9, R5, R6)."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

import antnav
from antnav.world import Simulation, WorldBatch, WorldConfig
from antnav.world.simulation import OBSERVATION_KEYS

V_M = 0.028  # one move, m (0.28 u)


def commands(batch: int, n: int, seed: int) -> np.ndarray:
    """Random turns in [−20°, 20°] (some clipped), with runs of straight moves into walls."""
    rng = np.random.default_rng(seed)
    deltas = rng.uniform(-20.0, 20.0, (n, batch))
    deltas[rng.random((n, batch)) < 0.6] = 0.0
    return deltas


def alone(spec, drive, starts, deltas, config=None, seeds=None):
    """Each robot stepped on its own Simulation: observations (n, 4, B, 67), poses, events."""
    n, batch = deltas.shape
    seeds = seeds or [None] * batch
    obs = np.zeros((n, 4, batch, 67))
    poses = np.zeros((n, batch, 3))
    events = [[] for _ in range(batch)]
    for b in range(batch):
        sim = Simulation(spec, drive=drive, start=starts[b], config=config, seed=seeds[b])
        for k in range(n):
            seen = sim.sense()
            obs[k, :, b] = [seen[key] for key in OBSERVATION_KEYS]
            poses[k, b] = sim.pose
            events[b] += sim.events
            sim.act(deltas[k, b])
    return obs, poses, events


def together(spec, drive, starts, deltas, config=None, threads=1, seeds=None):
    n, batch = deltas.shape
    seeds = seeds or [None] * batch
    sims = [
        Simulation(spec, drive=drive, start=s, config=config, seed=seed)
        for s, seed in zip(starts, seeds, strict=True)
    ]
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


EVERY_CONDITION = {
    "proximity_noise": 0.1,
    "colour_misread": 0.3,
    "dead_sensor": 33,  # dead ahead: the position that touches most walls
    "wheel_noise": 0.15,
    "wheel_friction": 0.5,  # the model conditions act in the dynamic drive only
    "robot_mass": 0.8,
}


@pytest.mark.parametrize(
    ("drive", "n", "threads"), [("kinematic", 600, 1), ("dynamic", 80, 1), ("dynamic", 80, 2)]
)
def test_under_every_condition_a_batch_gives_each_robot_what_it_gets_alone(
    shipped_worlds, drive, n, threads
):
    """Noise, misreadings, a dead sensor and wheel noise (MODEL R10, R26), each run seeded by
    its own seed as in run_batch: in a WorldBatch every robot gets its lone run bit for bit."""
    spec = shipped_worlds["risky"]
    config = WorldConfig(**EVERY_CONDITION)
    starts, seeds = [0, 1, 2, 0], [11, 12, 13, 14]
    deltas = commands(len(starts), n, seed=3)
    obs_a, poses_a, events_a = alone(spec, drive, starts, deltas, config, seeds)
    obs_b, poses_b, events_b, _ = together(spec, drive, starts, deltas, config, threads, seeds)
    assert np.array_equal(obs_a, obs_b)
    assert np.array_equal(poses_a, poses_b)
    assert events_a == events_b
    # the conditions did act: the dead position reads 0, the rest differs from a clean batch
    assert np.all(obs_b[..., 33] == 0.0) and obs_b[:, 0].any()
    clean, clean_poses, _, _ = together(spec, drive, starts, deltas, seeds=seeds)
    for key in range(3):  # proximity (noise), colour (misreadings), contacts (dead position)
        assert not np.array_equal(clean[:, key], obs_b[:, key])
    assert not np.array_equal(clean_poses, poses_b)  # wheel noise
    # runs of one start differ only by their seeds' noise
    assert not np.array_equal(obs_b[:, :, 0], obs_b[:, :, 3])
    if drive == "kinematic":
        # a dead contact sensor still lets the world count the collisions (MODEL R26)
        assert any(e.kind == "collision" for run in events_b for e in run)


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


@pytest.mark.slow
@pytest.mark.parametrize(
    ("family", "drive", "n"), [("risky", "kinematic", 400), ("empty", "dynamic", 40)]
)
def test_strangers_sense_and_move_in_one_batch_as_they_do_alone(family, drive, n):
    """Robots of one family with their own sensor range, target-return rule and geometry
    (arena side, target size, the risky world's corridor) in one batch (issue 23)."""
    from antnav.world import load_world

    geometry = [
        {"arena_side": 40.0},
        {"arena_side": 30.0, "target_side": 2.5},
        {"arena_side": 52.0, "target_side": 1.5},
    ]
    if family == "risky":
        geometry[1].update(corridor_width=7.5, gap_beside_block=3.0, corner_angle=45.0)
        geometry[2].update(corridor_width=5.0, corner_angle=80.0)
    configs = [
        WorldConfig(),
        WorldConfig(sensor_range=5.0, target_return="iterations", target_return_after=40),
        WorldConfig(sensor_range=12.5, single_target_return=60),
    ]
    specs = [load_world(family, g) for g in geometry]
    deltas = commands(3, n, seed=11)
    sims = [
        Simulation(spec, drive=drive, start=b, config=config)
        for b, (spec, config) in enumerate(zip(specs, configs, strict=True))
    ]
    world = WorldBatch(sims, threads=2)
    seen = np.zeros((n, 4, 3, 67))
    poses = np.zeros((n, 3, 3))
    events = [[] for _ in range(3)]
    for k in range(n):
        rows = world.sense()
        seen[k] = [rows[key] for key in OBSERVATION_KEYS]
        poses[k] = [sim.pose for sim in sims]
        for b, sim in enumerate(sims):
            events[b] += sim.events
        world.act(deltas[k].tolist())
    for b, (spec, config) in enumerate(zip(specs, configs, strict=True)):
        obs, pose_b, events_b = alone(spec, drive, [b], deltas[:, b : b + 1], config=config)
        assert np.array_equal(seen[:, :, b : b + 1], obs), b
        assert np.array_equal(poses[:, b : b + 1], pose_b), b
        assert events[b] == events_b[0], b
    if drive == "kinematic":  # every robot saw walls, and some touched or captured
        assert seen[:, 0].any(axis=(0, 2)).all()
        assert sum(len(e) for e in events) > 0


def test_a_batch_needs_one_drive_and_whole_threads(shipped_worlds):
    empty = shipped_worlds["empty"]
    # Sensor ranges may differ (issue 23): no error.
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


@pytest.mark.parametrize(
    ("world", "margin_u"), [("empty", 0.02), ("risky", 0.02), ("rich", 0.02), ("risky", 0.5)]
)
def test_a_sense_skips_mj_collision_only_with_nothing_within_a_move(
    shipped_worlds, world, margin_u
):
    """Whenever a sense did not call mj_collision, no geom was within v of the disc, nor
    within the contact margin when that is the larger (0.5 u = 0.05 m > v)."""
    config = WorldConfig(contact_margin=margin_u)
    sim = Simulation(shipped_worlds[world], start=1, config=config)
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
    # no contact (beyond the margin) and nothing the next move (0.028 m) could reach
    assert min(skipped_nearest) >= max(V_M, margin_u / 10)


BOX = (
    "".join(  # a 16 × 16 u room (metres in the file) with one target 3 u east of the start
        f'<geom name="wall_{k}" class="repulsive" pos="{x} {y} 0.05" size="{sx} {sy} 0.05"/>'
        for k, (x, y, sx, sy) in enumerate(
            [
                (0.9, 0, 0.05, 0.95),
                (-0.9, 0, 0.05, 0.95),
                (0, 0.9, 0.95, 0.05),
                (0, -0.9, 0.95, 0.05),
            ]
        )
    )
    + '<body name="target" mocap="true" pos="0.3 0 0.05"><geom class="attractive"/></body>'
)


RETURN_SEED = 17
"""An episode seed whose noise brings the target back in sight of the rays at least twice
under every return rule (seeds 0 to 16 bring it back, but in sight once only)."""


@pytest.mark.slow
@pytest.mark.parametrize("rule", ["capture", "iterations", "first"])
def test_a_target_coming_back_by_any_rule_is_sensed_as_without_the_skip(make_world, rule):
    """Every target return rule (MODEL R8, R25) forces a full sense, under every condition:
    the fast Simulation, which skips mj_collision, senses what the Task (which never skips)
    senses, bit for bit (the Task's proximities, its rangefinders', to 1e-12)."""
    spec = make_world(BOX)
    values = {k: v for k, v in EVERY_CONDITION.items() if k not in ("wheel_friction", "robot_mass")}
    config = WorldConfig(
        target_return=rule, target_return_after=30, single_target_return=30, **values
    )
    n = 400
    deltas = np.zeros(n)
    deltas[20:] = 15.0  # through the target, then circles 1 to 3 u from it
    env = antnav.make_env(spec, iterations=n, config=config, seed=RETURN_SEED)
    step = env.reset()
    task_obs, task_events = [], []
    for delta in deltas:
        task_obs.append([step.observation[key] for key in OBSERVATION_KEYS])
        task_events += env.task.events
        step = env.step([delta])
    sim = Simulation(spec, config=config, seed=RETURN_SEED)  # the episode's noise
    original = mujoco.mj_kinematics
    calls, placed, returned, seen_back, fast_obs, fast_events = [], [], [], [], [], []
    try:
        mujoco.mj_kinematics = lambda m, d: (calls.append(1), original(m, d))
        for k, delta in enumerate(deltas):
            before, was_active = len(calls), bool(sim.target_active[0])
            seen = sim.sense()
            if len(calls) > before:
                placed.append(k)
            if sim.target_active[0] and not was_active:
                returned.append(k)
                hits = sim.sensors.geom_id[sim.sensors.geom_id >= 0]
                seen_back.append(bool((sim.index.geom_target[hits] >= 0).any()))
            fast_obs.append([seen[key] for key in OBSERVATION_KEYS])
            fast_events += sim.events
            sim.act(delta)
    finally:
        mujoco.mj_kinematics = original
    fast_obs, task_obs = np.array(fast_obs), np.array(task_obs)
    np.testing.assert_allclose(fast_obs[:, 0], task_obs[:, 0], rtol=0, atol=1e-12)
    assert np.array_equal(fast_obs[:, 1:], task_obs[:, 1:])
    assert fast_events == task_events
    # the target came back several times in sight of the rays, each time after senses that
    # skipped the MuJoCo calls, and the sense of its return placed the world afresh
    assert len(returned) >= 3 and sum(seen_back) >= 2
    assert all(k in placed for k in returned)
    assert sum(k - 1 not in placed for k in returned) >= 2
    assert sum(e.kind == "capture" for e in fast_events) >= 3
