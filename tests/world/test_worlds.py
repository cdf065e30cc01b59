"""Worlds by name or path, their description, and one clear error per bad world (MODEL R9)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from antnav.world import WorldError, load_world
from antnav.world.families import FAMILIES
from antnav.world.worlds import WORLDS_DIR, known_worlds

WALL = '<geom name="wall_a" class="repulsive" pos="0.5 0 0.05" size="0.05 0.5 0.05"/>'
TARGET = '<body name="target_a" mocap="true" pos="-0.5 0 0.05"><geom class="attractive"/></body>'


def test_shipped_worlds_are_the_three_of_the_spec(shipped_worlds):
    assert set(known_worlds()) == {"empty", "risky", "rich"}
    for name, spec in shipped_worlds.items():
        assert spec.name == name
        # empty and risky are built in code from their parameters (MODEL R25)
        assert spec.path == (None if name in FAMILIES else WORLDS_DIR / f"{name}.xml")
        assert (spec.params is None) == (name not in FAMILIES)
        assert len(spec.starts) == 3


def test_empty_world_matches_paper_fig1(shipped_worlds):
    """40 × 40 u walled square, two 2 × 2 u targets at (−10, 10) and (10, −10) (MODEL R9)."""
    spec = shipped_worlds["empty"]
    targets = [o for o in spec.objects if o.cls == "attractive"]
    walls = [o for o in spec.objects if o.cls == "repulsive"]
    assert len(walls) == 4 and len(targets) == 2
    centres = sorted(tuple(np.round(t.footprint[:-1].mean(axis=0), 9)) for t in targets)
    assert centres == [(-10.0, 10.0), (10.0, -10.0)]
    for target in targets:
        ring = target.footprint
        assert np.array_equal(ring[0], ring[-1])  # closed
        assert np.ptp(ring[:, 0]) == pytest.approx(2.0) and np.ptp(ring[:, 1]) == pytest.approx(2.0)
    # the free square inside the walls is 40 u wide
    inner_east = min(w.footprint[:, 0].min() for w in walls if w.name == "wall_east")
    inner_west = max(w.footprint[:, 0].max() for w in walls if w.name == "wall_west")
    assert inner_east - inner_west == pytest.approx(40.0)


def test_risky_world_has_a_60_degree_corner_and_a_3_5_u_gap(shipped_worlds):
    """The corridor's block leaves 3.5 u to the long wall, 6 u from the outer wall (MODEL R9)."""
    spec = shipped_worlds["risky"]
    by_name = {o.name: o for o in spec.objects}
    long_wall = by_name["wall_corridor"].footprint
    block = by_name["obstacle_block"].footprint
    south = by_name["wall_south"].footprint
    assert long_wall[:, 1].min() - south[:, 1].max() == pytest.approx(6.0)
    assert long_wall[:, 1].min() - block[:, 1].max() == pytest.approx(3.5)
    # arm directions from their outlines' longest edges
    angles = []
    for name in ("wall_corner_a", "wall_corner_b"):
        ring = by_name[name].footprint
        edges = np.diff(ring, axis=0)
        longest = edges[np.argmax(np.hypot(edges[:, 0], edges[:, 1]))]
        angles.append(math.degrees(math.atan2(longest[1], longest[0])) % 180.0)
    assert abs(angles[0] - angles[1]) == pytest.approx(60.0)
    assert len(spec.target_names) == 4


def test_rich_world_has_many_shapes_and_four_targets(shipped_worlds):
    spec = shipped_worlds["rich"]
    assert len(spec.target_names) == 4
    assert sum(o.cls == "repulsive" for o in spec.objects) >= 10


def test_a_world_by_path_is_named_after_its_file(write_world):
    spec = load_world(write_world(WALL + TARGET, name="my_room"))
    assert spec.name == "my_room"
    assert [o.name for o in spec.objects] == ["wall_a", "target_a"]
    assert spec.bounds == pytest.approx((-6.0, 5.5, -5.0, 5.0))


def test_class_comes_from_class_or_name_never_colour(make_world):
    # a yellow wall (by name) and a blue target (by class): colour decides nothing
    body = (
        '<geom name="wall_yellow" type="box" pos="0.5 0 0.05" size="0.05 0.5 0.05" '
        'rgba="1 1 0 1"/>'
        '<body name="prize" mocap="true" pos="-0.5 0 0.05">'
        '<geom class="attractive" rgba="0 0 1 1"/></body>'
        '<body name="obstacles" pos="0 0.6 0.05">'
        '<geom name="anything" type="sphere" size="0.05" class="repulsive" rgba="1 1 0 1"/>'
        "</body>"
    )
    spec = make_world(body)
    classes = {o.name: o.cls for o in spec.objects}
    assert classes == {"wall_yellow": "repulsive", "anything": "repulsive", "prize": "attractive"}


def test_nested_default_class_counts(make_world):
    defaults = """
      <default>
        <default class="repulsive"><geom type="box" rgba="0 0 1 1"/>
          <default class="low_wall"><geom rgba="0 0.5 1 1"/></default>
        </default>
        <default class="attractive"><geom type="box" size="0.1 0.1 0.05"/></default>
      </default>"""
    body = '<geom name="w" class="low_wall" pos="0.5 0 0.05" size="0.05 0.5 0.05"/>' + TARGET
    spec = make_world(body, defaults=defaults)
    assert {o.name: o.cls for o in spec.objects}["w"] == "repulsive"


# -- one clear error per bad world -------------------------------------------------------------


def test_unknown_world_name_lists_the_known_ones():
    known = r"known worlds are empty, rich, risky"
    with pytest.raises(WorldError, match=rf"unknown world 'nowhere': {known}"):
        load_world("nowhere")


def test_missing_path(tmp_path):
    missing = tmp_path / "gone.xml"
    with pytest.raises(WorldError, match=rf"{missing}.* does not exist"):
        load_world(missing)


def test_directory_instead_of_a_file(tmp_path):
    with pytest.raises(WorldError, match=rf"{tmp_path} is a directory, not an MJCF file"):
        load_world(tmp_path)


def test_file_that_is_not_mjcf(tmp_path):
    path = tmp_path / "broken.xml"
    path.write_text("<mujoco><worldbody><geom type='box'</worldbody>")
    with pytest.raises(WorldError, match=rf"{path}: cannot read the MJCF"):
        load_world(path)


def test_mjcf_that_does_not_compile(write_world):
    # a box with a negative size parses but MuJoCo refuses to compile it
    body = '<geom name="wall_bad" class="repulsive" pos="0.5 0 0.05" size="-0.05 0.5 0.05"/>'
    path = write_world(body + TARGET)
    with pytest.raises(WorldError, match=rf"{path}: the MJCF does not compile"):
        load_world(path)


def test_world_without_targets(write_world):
    path = write_world(WALL)
    with pytest.raises(WorldError, match=rf"{path}: the world has no targets"):
        load_world(path)


def test_world_without_repulsive_objects(write_world):
    path = write_world(TARGET)
    with pytest.raises(WorldError, match=rf"{path}: the world has no repulsive objects"):
        load_world(path)


def test_world_without_floor(write_world):
    path = write_world(WALL + TARGET, floor="")
    with pytest.raises(WorldError, match=rf"{path}: the world has no floor"):
        load_world(path)


def test_geom_of_no_class(write_world):
    body = WALL + TARGET + '<geom name="crate" type="box" pos="0 0.5 0.05" size="0.1 0.1 0.05"/>'
    path = write_world(body)
    with pytest.raises(WorldError, match=rf"{path}: geom crate is neither repulsive nor"):
        load_world(path)


def test_visual_geom_of_no_class_is_allowed(make_world):
    body = (
        WALL + TARGET + '<geom name="rug" type="box" pos="0 0.5 0.001" size="0.2 0.2 0.001" '
        'contype="0" conaffinity="0"/>'
    )
    assert [o.name for o in make_world(body).objects] == ["wall_a", "target_a"]


def test_target_that_is_not_a_mocap_body(write_world):
    body = WALL + '<body name="target_a" pos="-0.5 0 0.05"><geom class="attractive"/></body>'
    path = write_world(body)
    with pytest.raises(WorldError, match=rf"{path}: target geom .* is not in a mocap body"):
        load_world(path)


def test_target_inside_a_wall(write_world):
    body = (
        WALL
        + '<body name="target_a" mocap="true" pos="0.5 0 0.05"><geom class="attractive"/></body>'
    )
    path = write_world(body)
    with pytest.raises(
        WorldError, match=rf"{path}: target 'target_a' overlaps repulsive object 'wall_a'"
    ):
        load_world(path)


def test_moving_repulsive_object(write_world):
    body = TARGET + (
        '<body name="cart" pos="0.5 0 0.05"><joint type="slide" axis="1 0 0"/>'
        '<geom name="wall_cart" class="repulsive" size="0.05 0.5 0.05"/></body>'
    )
    path = write_world(body)
    with pytest.raises(WorldError, match=rf"{path}: repulsive object 'wall_cart' is not static"):
        load_world(path)


def test_object_below_the_sensor_plane(write_world):
    body = '<geom name="wall_low" class="repulsive" pos="0.5 0 0.01" size="0.05 0.5 0.01"/>'
    path = write_world(body + TARGET)
    problem = "object 'wall_low' .* misses the robot's sensor plane"
    with pytest.raises(WorldError, match=rf"{path}: {problem}"):
        load_world(path)


@pytest.mark.parametrize(
    ("starts", "problem"),
    [
        (("0 0 0", "0 0 90"), r"missing start pose\(s\) start_2"),
        (("0 0 0", "0 0", "0 0 90"), r"start pose 'start_1' must be three finite numbers"),
        (("0 0 0", "0 0 90", "0 0 nan"), r"start pose 'start_2' must be three finite numbers"),
        (("0 0 0", "9 0 90", "0 0 0"), r"start pose 'start_1' at \(90, 0\) u lies outside"),
        (("0.45 0 0", "0 0 90", "0 0 0"), r"start pose 'start_0' .* inside repulsive object"),
    ],
)
def test_malformed_start_pose(write_world, starts, problem):
    path = write_world(WALL + TARGET, starts=starts)
    with pytest.raises(WorldError, match=rf"{path}: {problem}"):
        load_world(path)


def test_start_pose_with_a_wrong_name(write_world):
    path = write_world(WALL + TARGET, starts=("0 0 0", "0 0 90", "0 0 0", "1 1 1"))
    with pytest.raises(WorldError, match=rf"{path}: start pose 'start_3' is not one of"):
        load_world(path)
