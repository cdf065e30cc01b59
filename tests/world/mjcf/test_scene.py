"""The MJCF scenes: self-contained, current, loading with no warning, the Task's model (R9)."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pytest

import antnav
from antnav.world import load_world
from antnav.world.mjcf.check import check_model
from antnav.world.mjcf.scene import scene_header, scene_mjcf, write_scene
from antnav.world.mjcf.sensors import MjcfSensors

MODELS = Path(__file__).resolve().parents[3] / "models"
WORLDS = ("empty", "risky", "rich")


@pytest.mark.parametrize("world", WORLDS)
def test_the_shipped_scene_is_what_antnav_scene_writes_now(world, tmp_path):
    command = f"antnav scene --world {world} --out models/{world}.xml"
    shipped = (MODELS / f"{world}.xml").read_text()
    assert shipped.startswith(scene_header(command)), "regenerate it with: " + command
    write_scene(scene_mjcf(load_world(world)), tmp_path / "scene.xml", command)
    assert (tmp_path / "scene.xml").read_text() == shipped, "regenerate it with: " + command


@pytest.mark.parametrize("world", WORLDS)
def test_the_shipped_scene_passes_the_model_test(world):
    """Menagerie's model test: compiles, 1000 steps of random wheel commands, no warning/NaN."""
    model = mujoco.MjModel.from_xml_path(str(MODELS / f"{world}.xml"))
    data = mujoco.MjData(model)
    assert model.nsensor == 136 and model.ncam == 2 and model.nu == 2
    check_model(model, data, steps=1000, seed=0)
    assert not any(w.number for w in data.warning)


@pytest.mark.slow
@pytest.mark.parametrize("world", WORLDS)
def test_a_scene_senses_what_the_task_senses_at_each_start_pose(world, tmp_path):
    spec = load_world(world)
    seen = 0.0
    for start in range(3):
        path = tmp_path / f"start{start}.xml"
        write_scene(scene_mjcf(spec, "dynamic", start=start), path, "test")
        model = mujoco.MjModel.from_xml_path(str(path))
        data = mujoco.MjData(model)
        mujoco.mj_forward(model, data)
        no_hit_inside = np.full(67, -1.0)  # nothing overlaps the robot at a start pose
        scene = MjcfSensors.of(model).proximities(data, no_hit_inside, 0.1, out=np.zeros(67))
        env = antnav.make_env(world, drive="dynamic", iterations=1, start=start)
        np.testing.assert_allclose(scene, env.reset().observation["proximity"], atol=1e-12)
        seen = max(seen, scene.max())
    # Some start pose has a wall or a target within range (none of the empty world's does).
    assert seen > 0.0 or world == "empty"
