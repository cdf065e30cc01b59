"""The Menagerie-style model test of a world (antnav.world.mjcf.check, MODEL R9)."""

from __future__ import annotations

import dataclasses

import mujoco
import pytest

from antnav.world import load_world
from antnav.world.errors import WorldError
from antnav.world.mjcf.check import check_model, check_world
from tests.world.conftest import RUG, VASE, WALL_AND_TARGET


@pytest.mark.slow
@pytest.mark.parametrize(
    ("world", "params"),
    [("empty", None), ("risky", None), ("rich", None), ("risky", {"corner_angle": 60})],
)
def test_every_shipped_world_passes_the_model_test_in_both_drives(world, params):
    check_world(load_world(world, params))  # raises WorldError on a failure


def test_a_start_pose_in_a_wall_fails_naming_the_pose_and_the_wall():
    spec = load_world("risky")
    wall = next(o for o in spec.objects if o.name == "wall_west")
    x = float(wall.footprint[:, 0].mean())
    y = float(wall.footprint[:, 1].mean())
    inside = dataclasses.replace(spec, starts=[spec.starts[0], (x, y, 0.0), spec.starts[2]])
    with pytest.raises(WorldError, match=r"start pose 1 puts the robot inside 'wall_west'"):
        check_world(inside, iterations=5)


def test_a_visual_geom_on_the_sensor_plane_fails_naming_it(make_world):
    """A decoration the rangefinders would see and the rays would not (MODEL R3)."""
    check_world(make_world(WALL_AND_TARGET + RUG), iterations=5)  # below the plane: fine
    with pytest.raises(WorldError, match=r"visual geom 'vase' crosses the robot's sensor plane"):
        check_world(make_world(WALL_AND_TARGET + VASE), iterations=5)


def test_an_unstable_model_fails_naming_the_mujoco_warning():
    # A stiff spring at a 1 s step: the integration blows up within a few steps.
    model = mujoco.MjModel.from_xml_string(
        '<mujoco><option timestep="1" integrator="Euler"/><worldbody><body>'
        '<joint name="j" type="slide" stiffness="1e9"/><geom size="0.1" mass="0.001"/>'
        '</body></worldbody><actuator><motor joint="j" ctrlrange="-1 1"/></actuator></mujoco>'
    )
    data = mujoco.MjData(model)
    data.qpos[0] = 0.1
    with pytest.raises(WorldError, match=r"step \d+: (MuJoCo warning mjWARN_BADQACC|.*NaN)"):
        check_model(model, data, steps=1000)
