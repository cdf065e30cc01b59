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


def straight_run(sim, iterations):
    """Drive straight ahead; per iteration the captured targets and the targets active."""
    captures, active = {}, {}
    for _ in range(iterations):
        sim.sense()
        captures[sim.iteration] = [e.object for e in sim.events if e.kind == "capture"]
        active[sim.iteration] = sim.target_active.tolist()
        sim.act(0.0)
    return captures, active


def _captured(captures):
    return [(n, name) for n, names in captures.items() for name in names]


def test_rule_iterations_brings_a_target_back_after_n_whatever_is_captured(make_world):
    # A is captured at 4 and B at 26 (the first test); with N = 30 A stays out through B's
    # capture and is back at 4 + 30 = 34, B at 26 + 30 = 56 (MODEL R25).
    config = WorldConfig(target_return="iterations", target_return_after=30)
    sim = Simulation(make_world(FAR_WALL + TWO_TARGETS), start=0, config=config)
    captures, active = straight_run(sim, 60)
    assert _captured(captures) == [(4, "target_a"), (26, "target_b")]
    # a capture consumes its target after the sensing that found it
    assert active[25] == [False, True] and active[26] == [False, False]  # both out at once
    assert active[33] == [False, False] and active[34] == [True, False]
    assert active[55] == [True, False] and active[56] == [True, True]


def test_rule_first_takes_whichever_comes_first(make_world):
    world = make_world(FAR_WALL + TWO_TARGETS)
    # N = 30: B's capture (26) comes before 4 + 30, so A is back at 26, as today
    late = Simulation(
        world, start=0, config=WorldConfig(target_return="first", target_return_after=30)
    )
    captures, active = straight_run(late, 60)
    assert _captured(captures) == [(4, "target_a"), (26, "target_b")]
    assert active[27] == [True, False] and active[55] == [True, False]
    assert active[56] == [True, True]  # a lone consumed target (B) comes back after N
    # N = 15: A is back at 19, before B's capture; the robot's rim has left A (at 5.32 − 1 u)
    early = Simulation(
        world, start=0, config=WorldConfig(target_return="first", target_return_after=15)
    )
    captures, active = straight_run(early, 45)
    assert _captured(captures) == [(4, "target_a"), (26, "target_b")]
    assert active[18] == [False, True] and active[19] == [True, True]
    assert active[40] == [True, False] and active[41] == [True, True]


def test_rule_iterations_with_n_0_brings_a_target_back_at_the_next_iteration(make_world):
    config = WorldConfig(target_return="iterations", target_return_after=0)
    sim = Simulation(make_world(FAR_WALL + LONE_TARGET), start=0, config=config)
    captures, _ = straight_run(sim, 20)
    # the rim enters the target (front face at 2 u) at iteration 4 and the disc overlaps it
    # until its centre passes the back face (4 u) + r (1 u), after iteration 17: each of these
    # iterations is a new capture, the target being back at once
    assert [n for n, _ in _captured(captures)] == list(range(4, 18))  # 0.28·17 < 5.02 u


@pytest.mark.parametrize(
    ("field", "value", "problem"),
    [
        ("target_return", "later", "must be one of capture, iterations, first"),
        ("target_return_after", -1, "0..20000"),
        ("target_return_after", 20001, "0..20000"),
        ("target_return_after", 2.5, "integer"),
        ("target_return_after", True, "integer"),
    ],
)
def test_bad_return_rule_is_named(field, value, problem):
    with pytest.raises(ValueError, match=field) as caught:
        WorldConfig(**{field: value})
    assert problem in str(caught.value)
