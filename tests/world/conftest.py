"""Fixtures of the world tests: small hand-made worlds whose geometry is easy to compute."""

from __future__ import annotations

import pytest

from antnav.world import load_world

DEFAULTS = """
  <default>
    <default class="repulsive"><geom type="box" rgba="0 0 1 1"/></default>
    <default class="attractive"><geom type="box" size="0.1 0.1 0.05" rgba="1 1 0 1"/></default>
  </default>
"""
FLOOR = '<geom name="floor" type="plane" size="5 5 0.1"/>'
STARTS = ("0 0 0", "0 0 90", "0 0 -90")

#: A wall and a target, and two visual decorations (MODEL R3): a rug below the sensor plane,
#: which the rangefinders cannot see, and a vase crossing it, which they would see and the
#: rays would not.
WALL_AND_TARGET = (
    '<geom name="wall" class="repulsive" size="0.05 2 0.1" pos="1.5 0 0.1"/>'
    '<body name="target" mocap="true" pos="-0.5 0.5 0.05"><geom class="attractive"/></body>'
)
_VISUAL = ' type="box" contype="0" conaffinity="0"'
RUG = f'<geom name="rug"{_VISUAL} size="0.2 0.2 0.01" pos="0.5 0 0.01"/>'
VASE = f'<geom name="vase"{_VISUAL} size="0.05 0.05 0.1" pos="0.5 0 0.1"/>'


def world_xml(body: str, starts=STARTS, defaults: str = DEFAULTS, floor: str = FLOOR) -> str:
    """An MJCF world: the test's worldbody lines, the usual classes, floor and start poses.

    Lengths in metres (1 u = 0.1 m).
    """
    numerics = "".join(
        f'<numeric name="start_{k}" data="{pose}"/>' for k, pose in enumerate(starts)
    )
    custom = f"<custom>{numerics}</custom>" if numerics else ""
    return f'<mujoco model="test">{defaults}{custom}<worldbody>{floor}{body}</worldbody></mujoco>'


@pytest.fixture
def write_world(tmp_path):
    """Write a world file built by :func:`world_xml` and return its path."""

    def write(body: str, name: str = "world", **kwargs):
        path = tmp_path / f"{name}.xml"
        path.write_text(world_xml(body, **kwargs))
        return path

    return write


@pytest.fixture
def make_world(write_world):
    """Write and load a world (a WorldSpec)."""

    def make(body: str, **kwargs):
        return load_world(write_world(body, **kwargs))

    return make


@pytest.fixture(scope="session")
def shipped_worlds():
    """The three shipped worlds, loaded once."""
    return {name: load_world(name) for name in ("empty", "risky", "rich")}
