"""A capture consumes its target; it returns after another capture, or after 500 (MODEL R7, R8)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from antnav.world import Simulation, WorldConfig
from antnav.world.sensors import contact_position

FAR_WALL = '<geom name="wall_far" class="repulsive" pos="-1.55 0 0.05" size="0.05 1.5 0.05"/>'
# Two targets on the robot's path (it starts at the origin heading +x): A's face at x = 2 u,
# B's face at x = 8.1 u.
TWO_TARGETS = (
    '<body name="target_a" mocap="true" pos="0.3 0 0.05"><geom class="attractive"/></body>'
    '<body name="target_b" mocap="true" pos="0.91 0 0.05"><geom class="attractive"/></body>'
)


LONE_TARGET = '<body name="target" mocap="true" pos="0.3 0 0.05"><geom class="attractive"/></body>'


def run_until_capture(sim, delta=0.0, limit=100):
    for _ in range(limit):
        obs = sim.sense()
        captures = [e for e in sim.events if e.kind == "capture"]
        if captures:
            return obs, captures
        sim.act(delta)
    raise AssertionError("no capture")


def test_a_capture_consumes_the_target_which_returns_after_another_capture(make_world):
    sim = Simulation(make_world(FAR_WALL + TWO_TARGETS), start=0)
    assert sim.target_names == ["target_a", "target_b"]
    assert sim.sense()["colour"][33] == pytest.approx(0.2 + 0.8 / 6)  # yellow ahead
    sim.act(0.0)

    # rim 0.12 u into A after four moves of 0.28 u
    obs, captures = run_until_capture(sim)
    assert [(c.iteration, c.object) for c in captures] == [(4, "target_a")]
    assert captures[0].x == pytest.approx(1.12) and captures[0].y == 0.0
    assert obs["contact_attractive"][33] == 1.0  # sensed on the capture iteration
    assert sim.target_active.tolist() == [False, True]

    # consumed: neither seen (the ray ahead reaches B's face) nor touched, though overlapped
    sim.act(0.0)
    obs = sim.sense()
    assert sim.distances[33] == pytest.approx(8.1 - 1.40 - 1.0)
    assert not obs["contact_attractive"].any() and sim.events == []

    # B: the rim reaches 8.1 − 0.02 u on the 26th move
    obs, captures = run_until_capture(sim)
    assert [(c.iteration, c.object) for c in captures] == [(26, "target_b")]
    assert sim.target_active.tolist() == [True, False]  # A is back

    # turn round: A is seen again, yellow, on the ray nearest its centre (3, 0) u
    for _ in range(12):
        sim.act(15.0)
        obs = sim.sense()
    x, y, heading = sim.pose
    toward_a = contact_position(math.atan2(0.0 - y, 3.0 - x) - heading)
    assert obs["colour"][toward_a] == pytest.approx(0.2 + 0.8 / 6)


def test_a_lone_target_returns_after_500_iterations(make_world):
    body = FAR_WALL + LONE_TARGET
    sim = Simulation(make_world(body), start=0)
    _, captures = run_until_capture(sim)
    captured_at = captures[0].iteration
    active = {}
    # turn round, drive 4 u back, then circle in place well away from the target's spot
    for delta in [15.0] * 12 + [0.0] * 15 + [15.0] * 493:
        sim.act(delta)
        sim.sense()
        active[sim.iteration] = bool(sim.target_active[0])
        assert not [e for e in sim.events if e.kind == "capture"]
    assert not active[captured_at + 499] and active[captured_at + 500]


def test_the_return_delay_is_a_parameter(make_world):
    body = FAR_WALL + LONE_TARGET
    sim = Simulation(make_world(body), start=0, config=WorldConfig(single_target_return=20))
    run_until_capture(sim)
    states = []
    for _ in range(25):
        sim.act(15.0)
        sim.sense()
        states.append(bool(sim.target_active[0]))
    assert states.index(True) == 19  # the sense at capture iteration + 20


def test_touching_a_wall_and_a_target_gives_both_events(make_world):
    # a target right in front of a wall: the robot touches the target first, then the wall
    body = (
        FAR_WALL
        + '<geom name="wall_end" class="repulsive" pos="0.45 0 0.05" size="0.05 1.5 0.05"/>'
        + LONE_TARGET
    )
    sim = Simulation(make_world(body), start=0)
    kinds = []
    for _ in range(20):
        sim.sense()
        kinds += [(e.kind, e.object) for e in sim.events]
        sim.act(0.0)
    assert kinds == [("capture", "target"), ("collision", "wall_end")]
    assert np.isclose(sim.pose[0], 4.0 - 1.0 - 0.01)
