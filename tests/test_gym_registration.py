"""``gymnasium.make("antnav/Navigation-v0")`` after ``import antnav`` (issue 22, item 15).

Each check runs in a fresh interpreter, so nothing this test process imported counts.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _python(code: str, *flags: str) -> str:
    done = subprocess.run(
        [sys.executable, *flags, "-c", code],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=ROOT,
    )
    assert done.returncode == 0, done.stderr
    return done.stdout.strip()


@pytest.mark.slow
def test_import_antnav_then_gymnasium_make_by_id():
    code = """
import sys
import antnav
heavy = sorted(m for m in sys.modules if m.split(".")[0] in ("gymnasium", "numpy", "mujoco"))
assert heavy == [], heavy  # registering imported nothing
import gymnasium
spec = gymnasium.spec("antnav/Navigation-v0")
assert "mujoco" not in sys.modules  # a string entry point: the world loads on make
env = gymnasium.make("antnav/Navigation-v0", world="risky", iterations=5, max_episode_steps=5)
observation, info = env.reset(seed=0)
steps = 0
while True:
    steps += 1
    *_, terminated, truncated, info = env.step(env.action_space.sample())
    if terminated or truncated:
        break
print(spec.max_episode_steps, env.spec.max_episode_steps, observation["proximity"].shape, steps)
"""
    assert _python(code) == "1000 5 (67,) 5"


def test_gymnasium_imported_first_is_registered_at_import_antnav():
    code = """
import gymnasium
assert "antnav/Navigation-v0" not in gymnasium.registry
import antnav
print(gymnasium.spec("antnav/Navigation-v0").max_episode_steps)
"""
    assert _python(code) == "1000"


def test_the_registered_length_is_the_environments_default():
    import inspect

    from antnav.gym_registration import MAX_EPISODE_STEPS
    from antnav.world.gym_env import NavigationEnv

    default = inspect.signature(NavigationEnv).parameters["iterations"].default
    assert MAX_EPISODE_STEPS == default


def test_without_gymnasium_import_antnav_still_works():
    # -S: no site-packages, so no gymnasium (nor numpy); antnav from the checkout
    code = f"""
import sys
sys.path.insert(0, {str(ROOT)!r})
import importlib.util
assert importlib.util.find_spec("gymnasium") is None
import antnav
print(antnav.__version__, any("Register" in type(f).__name__ for f in sys.meta_path))
"""
    out = _python(code, "-S")
    assert out.endswith(" False")
