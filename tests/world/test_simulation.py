"""The fast path over long random runs: healthy physics, invariants, determinism (MODEL R10)."""

from __future__ import annotations

import numpy as np
import pytest

from antnav.world import Simulation, WorldConfig

ITERATIONS = 2000


def random_run(spec, drive, seed=0, start=1):
    """2000 iterations of uniform random commands in [−20°, 20°] (some get clipped)."""
    sim = Simulation(spec, drive=drive, start=start)
    commands = np.random.default_rng(seed).uniform(-20.0, 20.0, ITERATIONS)
    poses, events, nearest = [], [], []
    for delta in commands:
        sim.sense()
        poses.append(sim.pose)
        events += sim.events
        nearest.append(nearest_repulsive_distance(sim))
        sim.act(delta)
    return sim, np.array(poses), events, np.array(nearest)


def nearest_repulsive_distance(sim) -> float:
    """Smallest listed disc-to-repulsive-object distance at the last sense, in u (inf: none)."""
    data, index = sim.data, sim.index
    best = np.inf
    for k in range(data.ncon):
        g1, g2 = data.contact.geom[k]
        other = g2 if g1 == index.chassis_geom else g1
        if index.geom_class[other] == 1:
            best = min(best, data.contact.dist[k] * 10.0)
    return best


@pytest.mark.parametrize("drive", ["kinematic", "dynamic"])
@pytest.mark.parametrize("world", ["empty", "risky", "rich"])
def test_2000_random_iterations_raise_no_mujoco_warning(shipped_worlds, world, drive):
    spec = shipped_worlds[world]
    sim, poses, events, nearest = random_run(spec, drive)
    assert sim.warnings() == {}
    assert sim.iteration == ITERATIONS
    assert np.all(np.isfinite(poses))
    # no tunnelling: the centre stays at least r − 0.05 u inside the 40 × 40 u walls
    assert np.abs(poses[:, :2]).max() < 20.0 - 1.0 + 0.05
    if drive == "kinematic":
        # never overlapping a repulsive object; a move cut short ends 0.01 u from the object
        # that stopped it (another may be nearer, in a corner, but never overlapping)
        assert nearest.min() >= -1e-7
        steps = np.hypot(*np.diff(poses[:, :2], axis=0).T)
        assert steps.max() <= 0.28 + 1e-12
        cut = np.flatnonzero((steps > 1e-9) & (steps < 0.28 - 1e-9)) + 1
        assert len(cut) > 0
        assert np.all(nearest[cut] <= 0.01 + 1e-6)
        assert np.mean(np.abs(nearest[cut] - 0.01) < 1e-6) > 0.9
    kinds = {e.kind for e in events}
    assert "collision" in kinds
    assert all(e.iteration < ITERATIONS for e in events)


@pytest.mark.slow
@pytest.mark.parametrize("drive", ["kinematic", "dynamic"])
def test_same_commands_same_trajectory_bit_for_bit(shipped_worlds, drive):
    spec = shipped_worlds["rich"]
    runs = [random_run(spec, drive, seed=3, start=0) for _ in range(2)]
    (sim_a, poses_a, events_a, _), (sim_b, poses_b, events_b, _) = runs
    assert np.array_equal(poses_a, poses_b)
    assert events_a == events_b
    assert np.array_equal(sim_a.data.qpos, sim_b.data.qpos)


def test_sense_fills_given_arrays_in_place(shipped_worlds):
    sim = Simulation(shipped_worlds["risky"], start=0)
    keys = ("proximity", "colour", "contact_repulsive", "contact_attractive")
    batch = {key: np.full((2, 67), -1.0) for key in keys}
    rows = {key: value[1] for key, value in batch.items()}
    assert sim.sense(out=rows) is rows
    fresh = Simulation(shipped_worlds["risky"], start=0).sense()
    for key, value in fresh.items():
        assert np.array_equal(batch[key][1], value)
        assert np.all(batch[key][0] == -1.0)


def test_observations_and_pose_are_copies(shipped_worlds):
    sim = Simulation(shipped_worlds["empty"], start=2)
    obs = sim.sense()
    pose = sim.pose
    pose[0] = 99.0
    obs["proximity"][:] = 7.0
    sim.act(0.0)
    assert sim.pose[0] != 99.0
    assert not np.any(sim.sense()["proximity"] == 7.0)


def test_bad_start_index_and_drive(shipped_worlds):
    spec = shipped_worlds["empty"]
    with pytest.raises(ValueError, match=r"start must be an index into the 3 start poses .*empty"):
        Simulation(spec, start=3)
    with pytest.raises(ValueError, match="drive must be one of kinematic, dynamic"):
        Simulation(spec, drive="hover")


@pytest.mark.parametrize(
    ("values", "problem"),
    [
        ({"speed": -0.28}, "speed must be a positive number"),
        ({"stop_short": 0.05}, "stop_short .* must be smaller than contact_margin"),
        ({"physics_timestep": 0.003}, "whole number of steps"),
        ({"single_target_return": 0}, "single_target_return must be a positive integer"),
        ({"proximity_noise": float("nan")}, "proximity_noise must be ≥ 0"),
        ({"sensor_rnage": 8}, "unknown key.*'sensor_rnage'"),
    ],
)
def test_bad_world_config_names_the_key(values, problem):
    with pytest.raises(ValueError, match=problem):
        WorldConfig.from_dict(values)


def test_world_config_round_trips_and_counts_substeps():
    config = WorldConfig.from_dict({"physics_timestep": 0.002})
    assert config.substeps == 50
    assert WorldConfig.from_dict(config.to_dict()) == config
    assert WorldConfig().substeps == 20


def test_simulations_share_the_compiled_model_but_not_their_state(shipped_worlds):
    """Two runs stepped in alternation give exactly what each gives alone."""
    spec = shipped_worlds["risky"]
    commands = np.random.default_rng(5).uniform(-15, 15, (2, 300))
    alone = []
    for k in range(2):
        sim = Simulation(spec, start=k)
        for delta in commands[k]:
            sim.sense()
            sim.act(delta)
        alone.append(sim.pose)
    pair = [Simulation(spec, start=k) for k in range(2)]
    assert pair[0].model is pair[1].model and pair[0].data is not pair[1].data
    for n in range(300):
        for k in range(2):
            pair[k].sense()
            pair[k].act(commands[k, n])
    for k in range(2):
        assert np.array_equal(pair[k].pose, alone[k])
