"""The reward-free dm-control Task behaves as a dm_env.Environment and as the fast path."""

from __future__ import annotations

import math

import dm_env
import numpy as np
import pytest
from absl.testing import absltest
from dm_control import composer
from dm_env import test_utils

import antnav
from antnav.world import Simulation, WorldConfig, load_world


class KinematicEnvironmentTest(test_utils.EnvironmentTestMixin, absltest.TestCase):
    """dm_env's own conformance checks (reset, step, specs, episode end)."""

    def make_object_under_test(self):
        return antnav.make_env("empty", iterations=15, seed=0)

    def make_action_sequence(self):
        rng = np.random.default_rng(0)
        for _ in range(40):  # crosses two episode ends
            yield rng.uniform(-15, 15, size=(1,))


class DynamicEnvironmentTest(KinematicEnvironmentTest):
    def make_object_under_test(self):
        return antnav.make_env("risky", drive="dynamic", iterations=15, seed=0)


def test_make_env_returns_a_composer_environment_with_the_world_entities():
    env = antnav.make_env("rich", iterations=5)
    assert isinstance(env, composer.Environment)
    task = env.task
    assert isinstance(task.robot, composer.Entity)
    assert isinstance(task.root_entity, composer.Arena)
    spec = env.action_spec()
    assert spec.shape == (1,) and spec.minimum[0] == -15.0 and spec.maximum[0] == 15.0
    obs_spec = env.observation_spec()
    shapes = {key: value.shape for key, value in obs_spec.items()}
    assert shapes == {
        "proximity": (67,),
        "colour": (67,),
        "contact_repulsive": (67,),
        "contact_attractive": (67,),
        "pose": (3,),
        "collisions": (),
        "captures": (),
    }


def test_reward_zero_discount_one_and_episode_of_n_iterations():
    env = antnav.make_env("empty", iterations=12)
    step = env.reset()
    steps = 0
    while not step.last():
        step = env.step([5.0])
        steps += 1
        assert step.reward == 0.0 and step.discount == 1.0
    assert steps == 12 and env.task.sim.iteration == 12
    assert env.step([0.0]).step_type is dm_env.StepType.FIRST  # the next episode starts over
    np.testing.assert_allclose(env.task.sim.pose, [0.0, 0.0, math.pi / 2])


@pytest.mark.parametrize("drive", ["kinematic", "dynamic"])
def test_task_and_fast_path_give_the_same_trajectory(shipped_worlds, drive):
    """Same commands, same trajectory, events, colours and contacts, bit for bit (MODEL R10);
    the Task's proximities are its rangefinders' (cast from the rim, the fast path's from the
    centre), equal to rounding."""
    n = 150
    commands = np.random.default_rng(7).uniform(-20, 20, n)  # some beyond ±15: clipped
    env = antnav.make_env("risky", drive=drive, iterations=n, start=2)
    step = env.reset()
    poses, observations, events = [step.observation["pose"].copy()], [step.observation], []
    events += env.task.events
    for delta in commands:
        step = env.step([delta])
        poses.append(step.observation["pose"].copy())
        observations.append(step.observation)
        events += env.task.events
    assert step.last()

    sim = Simulation(shipped_worlds["risky"], drive=drive, start=2)
    fast_poses, fast_events = [], []
    for k in range(n + 1):
        obs = sim.sense()
        fast_poses.append(sim.pose)
        fast_events += sim.events
        for key in obs:
            if key == "proximity":
                np.testing.assert_allclose(observations[k][key], obs[key], rtol=0, atol=1e-12)
            else:
                assert np.array_equal(obs[key], observations[k][key]), key
        if k < n:
            sim.act(commands[k])
    assert np.array_equal(np.array(poses), np.array(fast_poses))
    assert events == fast_events
    assert env.task.episode_events == events


def test_events_are_counted_in_the_observation_and_listed_on_the_task():
    env = antnav.make_env("empty", iterations=200)  # start 0 heads straight at the north wall
    env.reset()
    counted = 0.0
    listed = []
    for _ in range(200):
        step = env.step([0.0])
        counted += step.observation["collisions"] + step.observation["captures"]
        listed += env.task.events
    assert counted == len(listed) == 1
    assert listed[0].kind == "collision" and listed[0].object == "wall_north"


def test_nan_action_is_an_error():
    env = antnav.make_env("empty", iterations=5)
    env.reset()
    with pytest.raises(ValueError, match="finite"):
        env.step([math.nan])


def test_make_env_passes_world_overrides_and_rejects_unknown_ones():
    env = antnav.make_env("empty", iterations=5, sensor_range=30.0)
    assert env.task.config.sensor_range == 30.0
    step = env.reset()
    assert step.observation["proximity"][33] == pytest.approx(1 - 19 / 30)  # north wall, 19 u
    with pytest.raises(ValueError, match="unknown key"):
        antnav.make_env("empty", sensor_rnage=3.0)


def test_make_env_builds_a_family_world_from_its_parameters():
    env = antnav.make_env("empty", iterations=5, sensor_range=30.0, world_params={"arena_side": 60})
    assert env.task.spec.params.arena_side == 60.0
    step = env.reset()
    # start 0 heads north from the centre: the wall's inner face is at L/2 = 30 u, the rim 1 u out
    assert step.observation["proximity"][33] == pytest.approx(1 - 29 / 30)
    with pytest.raises(ValueError, match="corner_angle: unknown parameter"):
        antnav.make_env("empty", world_params={"corner_angle": 45})


if __name__ == "__main__":
    absltest.main()


# -- the episode's seed seeds the noise (MODEL R10, R26) ------------------------------------

NOISY = {"proximity_noise": 0.05, "wheel_noise": 0.1}


def _episode(env, n=40):
    """Poses and proximities of ``n`` steps of one episode turning 3° left each."""
    step, poses, proximity = env.reset(), [], []
    for _ in range(n):
        poses.append(step.observation["pose"].copy())
        proximity.append(step.observation["proximity"].copy())
        step = env.step([3.0])
    return np.array(poses), np.array(proximity)


@pytest.mark.slow
@pytest.mark.parametrize("drive", ["kinematic", "dynamic"])
def test_the_episodes_seed_seeds_its_noise(drive):
    def run(seed, **world):
        return _episode(antnav.make_env("risky", drive, 50, seed=seed, **NOISY, **world))

    one, one_again, two = run(1), run(1), run(2)
    assert all(np.array_equal(a, b) for a, b in zip(one, one_again, strict=True))
    assert not np.array_equal(one[0], two[0]) and not np.array_equal(one[1], two[1])
    # noise_seed picks another realisation for the same episode seed
    assert not np.array_equal(one[0], run(1, noise_seed=5)[0])
    # without noise, the seed changes nothing
    clean = [_episode(antnav.make_env("risky", drive, 50, seed=s))[0] for s in (1, 2)]
    assert np.array_equal(*clean)


def test_an_episode_of_seed_s_has_the_noise_of_a_suite_run_of_seed_s():
    """A suite's run of seed s (run_batch: ``Simulation(..., seed=s)``) and make_env(seed=s)
    draw the same noise: the same trajectory for the same commands."""
    env = antnav.make_env("risky", iterations=50, seed=7, **NOISY)
    task_poses, _ = _episode(env)
    assert env.task.episode_seed == 7
    sim = Simulation(load_world("risky"), config=WorldConfig(**NOISY), seed=7)
    fast = []
    for _ in range(40):
        sim.sense()
        fast.append(sim.pose)
        sim.act(3.0)
    assert np.array_equal(task_poses, np.array(fast))


def test_unseeded_episodes_draw_on_and_replay_with_the_environments_seed():
    def three(seed):
        env = antnav.make_env("risky", iterations=50, seed=seed, **NOISY)
        return [_episode(env)[0] for _ in range(3)]

    first = three(4)
    assert not np.array_equal(first[0], first[1]) and not np.array_equal(first[1], first[2])
    assert all(np.array_equal(a, b) for a, b in zip(first, three(4), strict=True))
