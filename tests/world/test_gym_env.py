"""The Gymnasium environment: Gymnasium's checker, the registered id, the same trajectory."""

from __future__ import annotations

import inspect
import warnings

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import antnav
from antnav.world.gym_env import ENV_ID, NavigationEnv
from antnav.world.task import make_env

# Advice the checker gives to every env of this shape: δ in degrees is the paper's action
# and x, y are unbounded on purpose (see NavigationEnv's docstring).
ADVICE = ("symmetric and normalized space", "infinity")


@pytest.mark.slow
@pytest.mark.parametrize("drive", ["kinematic", "dynamic"])
def test_passes_gymnasiums_env_checker(drive):
    # Through the registry, so the checker also tries the render modes (it needs a spec).
    env = gymnasium.make(ENV_ID, world="risky", drive=drive, iterations=30)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped)  # render check included
    other = [str(w.message) for w in caught if not any(a in str(w.message) for a in ADVICE)]
    assert other == []


def test_has_the_options_of_make_env():
    gym_params = list(inspect.signature(antnav.make_gym_env).parameters)
    dm_params = list(inspect.signature(make_env).parameters)
    assert gym_params == [*dm_params[:-1], "render_mode", dm_params[-1]]  # and Gymnasium's
    env = antnav.make_gym_env("empty", iterations=2, sensor_range=30.0, start=1)
    assert env.task.config.sensor_range == 30.0
    with pytest.raises(ValueError, match="sensor_rnage"):
        antnav.make_gym_env("empty", sensor_rnage=3.0)


@pytest.mark.slow
def test_same_trajectory_as_the_dm_control_environment_bit_for_bit():
    actions = np.random.default_rng(7).uniform(-20, 20, size=(120, 1))  # some get clipped
    gym_env = antnav.make_gym_env("risky", drive="dynamic", iterations=120, start=2)
    dm_env = make_env("risky", drive="dynamic", iterations=120, start=2)
    observation, _ = gym_env.reset(seed=3)
    timestep = dm_env.reset()
    for action in actions:
        for key, value in timestep.observation.items():
            assert np.array_equal(observation[key], value), key
        observation, *_ = gym_env.step(action)
        timestep = dm_env.step(action)


def test_observations_stay_in_their_space_and_count_the_events():
    env = antnav.make_gym_env("rich", iterations=400)
    env.action_space.seed(0)
    observation, info = env.reset(seed=0)
    n_targets = len(env.task.spec.target_names)
    assert env.observation_space["captures"].high == n_targets == 4
    kinds = []
    for _ in range(400):
        assert env.observation_space.contains(observation)
        observation, reward, terminated, truncated, info = env.step(env.action_space.sample())
        step_kinds = [e.kind for e in info["events"]]
        assert observation["collisions"] == step_kinds.count("collision")
        assert observation["captures"] == step_kinds.count("capture")
        kinds += step_kinds
        assert reward == 0.0 and not terminated
    assert truncated and info["iteration"] == 400
    assert "collision" in kinds  # random turning in a cluttered world hits something


def test_registered_id_makes_the_wrapped_env_with_its_options():
    assert ENV_ID == "antnav/Navigation-v0" and ENV_ID in gymnasium.registry
    env = gymnasium.make(ENV_ID, world="empty", iterations=4, start=1)
    assert isinstance(env.unwrapped, NavigationEnv)
    observation, _ = env.reset(seed=0)
    np.testing.assert_allclose(observation["pose"][:2], [-12.0, -12.0])  # start 1, MODEL R9
    truncated = [env.step(np.array([0.0]))[3] for _ in range(4)]
    assert truncated == [False, False, False, True]


def test_the_module_import_form_registers_the_id():
    env = gymnasium.make(f"antnav.world.gym_env:{ENV_ID}", iterations=2)
    assert env.spec.id == ENV_ID


def test_without_gymnasium_the_error_names_the_extra():
    import subprocess
    import sys

    # the attribute exists (help(antnav) lists it); calling it names the extra
    code = "import sys; sys.modules['gymnasium'] = None; import antnav; antnav.make_gym_env()"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode != 0
    assert "pip install 'antnav[gym]'" in out.stderr


def test_rgb_array_render_shows_the_robot_where_it_is():
    env = antnav.make_gym_env("empty", iterations=5, render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (400, 800, 3) and frame.dtype == np.uint8
    r, g, b = (int(v) for v in frame[200, 200])  # start 0: (0, 0), the world's centre
    assert g > r + 40 and g > b + 40  # the robot's green disc
    env.close()
    assert antnav.make_gym_env("empty", iterations=5).render() is None
    with pytest.raises(ValueError, match="render_mode"):
        antnav.make_gym_env("empty", render_mode="human")


def test_a_family_worlds_parameters_reach_the_gym_env():
    env = antnav.make_gym_env("empty", iterations=5, world_params={"arena_side": 60.0})
    env.reset(seed=0)
    assert env.task.spec.params.arena_side == 60.0
    assert env.task.spec.bounds[1] >= 30.0  # the east wall's inner face is at L / 2 = 30 u


def _poses(env, seed=None, n=40):
    observation, _ = env.reset(seed=seed)
    poses = []
    for _ in range(n):
        poses.append(observation["pose"])
        observation, *_ = env.step(np.array([3.0]))
    return np.array(poses)


def test_reset_seed_seeds_the_episodes_noise_and_an_unseeded_reset_draws_on():
    env = antnav.make_gym_env("risky", iterations=50, wheel_noise=0.1, proximity_noise=0.05)
    one, two, drawn, drawn_next, one_again = (_poses(env, seed) for seed in (1, 2, None, None, 1))
    assert np.array_equal(one, one_again)
    assert not np.array_equal(one, two)
    assert not np.array_equal(drawn, drawn_next) and not np.array_equal(two, drawn)
    # reset(seed=s) then reset(): make_env(seed=s)'s first two episodes
    dm = make_env("risky", iterations=50, seed=2, wheel_noise=0.1, proximity_noise=0.05)
    for expected in (two, drawn):
        step, poses = dm.reset(), []
        for _ in range(40):
            poses.append(step.observation["pose"].copy())
            step = dm.step([3.0])
        assert np.array_equal(np.array(poses), expected)
    # any seed Gymnasium takes, a huge one too
    assert _poses(env, 2**70).shape == (40, 3)


@pytest.mark.parametrize("params", ["arena_side=60", ["arena_side", 60]])
def test_world_params_not_a_mapping_is_named(params):
    """A string (as on the command line) or a list: an error naming ``world_params``, not
    dict()'s "dictionary update sequence element #0"."""
    with pytest.raises(ValueError, match=r"^world_params: must be a mapping .* not (str|list)"):
        antnav.make_gym_env(world="empty", world_params=params)
    with pytest.raises(ValueError, match=r"^world_params: must be a mapping"):
        gymnasium.make(ENV_ID, world="empty", world_params=params)
