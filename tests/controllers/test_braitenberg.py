"""The Braitenberg vehicle's wiring, checked on hand-made observations."""

from __future__ import annotations

import numpy as np
import pytest

from antnav.controllers.braitenberg import vehicle

BEARINGS = -90.0 + np.arange(67) * 180.0 / 66
TARGET, WALL = 0.3176, 0.7167


def observation(proximity, colour):
    zeros = np.zeros((1, 67))
    return {
        "proximity": np.asarray(proximity, float)[None],
        "colour": np.asarray(colour, float)[None],
        "contact_repulsive": zeros,
        "contact_attractive": zeros,
    }


def side(sign, value, near=(30, 80)):
    """One side's rays (sign 1 left, -1 right) between |bearing| near[0]..near[1] at value."""
    mask = (
        (np.sign(BEARINGS) == sign) & (np.abs(BEARINGS) >= near[0]) & (np.abs(BEARINGS) <= near[1])
    )
    return np.where(mask, value, 0.0)


def test_a_wall_on_the_left_turns_right_and_a_target_on_the_left_turns_left():
    quiet = vehicle(1, [1], wobble_deg=0.0)
    wall_left = side(1, 0.5)
    (delta,) = quiet.step(observation(wall_left, np.where(wall_left > 0, WALL, 0.0)))
    # 60° per unit of mean proximity: the left rays at 30..80° (n of them) at 0.5, of 33
    n = int(((BEARINGS >= 30) & (BEARINGS <= 80)).sum())
    assert delta == pytest.approx(-60.0 * 0.5 * n / 33)
    target_left = side(1, 0.5)
    (delta,) = quiet.step(observation(target_left, np.where(target_left > 0, TARGET, 0.0)))
    assert delta == pytest.approx(40.0 * 0.5 * n / 33)


def test_a_close_wall_ahead_turns_fully_away_from_the_crowded_side_and_is_an_event():
    quiet = vehicle(1, [1], wobble_deg=0.0)
    ahead = np.where(np.abs(BEARINGS) <= 5, 0.9, 0.0) + side(-1, 0.2)  # more on the right
    obs = observation(ahead, np.where(ahead > 0, WALL, 0.0))
    assert quiet.step(obs)[0] == 15.0  # away from the right: left
    assert quiet.events()["front_turn"].tolist() == [True]
    quiet.step(obs)
    assert quiet.events()["front_turn"].tolist() == [False]  # the onset only


def test_the_front_turn_holds_its_side_while_the_wall_stays_ahead():
    """Pressed against a wall whose crowded side flips every step (a corner, the robot
    turning in it), the turn keeps the side chosen at its first step: +15° four times,
    not ±15° alternately (the wiggle that pinned the first vehicle). Once nothing is close
    ahead, the next front turn chooses again: the right crowded, so left; the left, right."""
    quiet = vehicle(1, [1], wobble_deg=0.0)
    front = np.where(np.abs(BEARINGS) <= 5, 0.9, 0.0)
    right, left = front + side(-1, 0.2), front + side(1, 0.2)
    obs = [observation(x, np.where(x > 0, WALL, 0.0)) for x in (right, left, right, left)]
    assert [quiet.step(o)[0] for o in obs] == [15.0, 15.0, 15.0, 15.0]
    clear = observation(np.zeros(67), np.zeros(67))
    assert quiet.step(clear)[0] == 0.0
    assert quiet.step(obs[1])[0] == -15.0  # a new turn: the left crowded, so right
    assert quiet.events()["front_turn"].tolist() == [True]


def test_a_touch_turns_away_from_the_touched_side_and_holds_it():
    """A repulsive contact at bearing +57° (left, unseen by the front sector) with more
    proximity on the right (crossed inhibition alone would turn left into the contact): the
    bumper turns right, -15°, and keeps -15° while the contact lasts even when the contact
    moves to the right side; with no contact the wiring is back (a straight run here)."""
    quiet = vehicle(1, [1], wobble_deg=0.0)
    left_touch = np.where(np.isclose(BEARINGS, BEARINGS[np.argmin(abs(BEARINGS - 57))]), 1.0, 0)
    right_touch = left_touch[::-1]
    seen = side(-1, 0.5)  # the right crowded
    colour = np.where(seen > 0, WALL, 0.0)

    def touching(flags):
        obs = observation(seen, colour)
        obs["contact_repulsive"] = flags[None].astype(float)
        return obs

    assert quiet.step(touching(left_touch))[0] == -15.0
    assert quiet.step(touching(right_touch))[0] == -15.0  # held: chosen at the first step
    (free,) = quiet.step(observation(np.zeros(67), np.zeros(67)))
    assert free == 0.0
    assert quiet.step(touching(right_touch))[0] == 15.0  # a new contact chooses again


def test_the_revision_is_in_the_run_key_and_recorded():
    """A revised vehicle's runs never share a key with the earlier revision's: the key holds
    the revision, summary.json records it, and a run read back keeps the revision it
    recorded (a run recorded before revisions were has none), never the current one."""
    from antnav.controllers import braitenberg
    from antnav.runs.identity import run_key
    from antnav.runs.spec import ControllerRef, RunSpec

    run = RunSpec("empty", "braitenberg", "kinematic", seed=1, start=0, iterations=10)
    assert run.controller.revision == braitenberg.REVISION
    recorded = run.to_dict()["controller"]
    assert recorded["revision"] == braitenberg.REVISION
    read_back = RunSpec(**{**run.to_dict(), "controller": recorded})
    assert run_key(read_back) == run_key(run)
    older = {k: v for k, v in recorded.items() if k != "revision"}  # revisions 1 and 2
    assert ControllerRef.from_dict(older).revision is None
    assert run_key(RunSpec(**{**run.to_dict(), "controller": older})) != run_key(run)
    earlier = {**recorded, "revision": braitenberg.REVISION - 1}
    assert run_key(RunSpec(**{**run.to_dict(), "controller": earlier})) != run_key(run)


def test_the_wobble_differs_by_seed_and_is_the_rows_own():
    empty = observation(np.zeros(67), np.zeros(67))
    packed = vehicle(3, [5, 6, 7])
    alone = vehicle(1, [6])
    three = {k: np.repeat(v, 3, axis=0) for k, v in empty.items()}
    for _ in range(5):
        d3 = packed.step(three)
        d1 = alone.step(empty)
        assert d3[1] == d1[0]
        assert len(set(d3.tolist())) == 3
    assert np.std([packed.step(three)[0] for _ in range(2000)]) == pytest.approx(3.0, rel=0.1)


@pytest.mark.parametrize(
    "params, problem",
    [({"wobble_deg": -1.0}, "wobble_deg"), ({"stream": 1.5}, "stream"), ({"gain": 1}, "gain")],
)
def test_bad_params_name_themselves(params, problem):
    with pytest.raises((ValueError, TypeError), match=problem):
        vehicle(1, [1], **params)
