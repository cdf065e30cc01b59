"""Actuator network: votes and the choice of δ (MODEL R18)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from antnav.brain import BrainConfig
from antnav.brain.actuator import Actuator
from antnav.brain.columns import COLUMN_BEARINGS_DEG

ACT = Actuator(BrainConfig())


def decide(rr=None, ar=None):
    y_rr, y_ar = np.zeros((1, 22)), np.zeros((1, 22))
    for k, v in (rr or {}).items():
        y_rr[0, k] = v
    for k, v in (ar or {}).items():
        y_ar[0, k] = v
    return float(ACT.adjust(np.stack([y_rr, y_ar], axis=1))[0])


def test_31_adjustments_in_tie_break_order():
    assert sorted(ACT.deltas) == list(range(-15, 16))
    assert list(ACT.deltas[:5]) == [0, 1, -1, 2, -2]


def test_vote_directions():
    theta = COLUMN_BEARINGS_DEG
    assert ACT.delta_attract[12] == pytest.approx(theta[12])  # 12.27°, inside ±15°
    assert ACT.delta_attract[20] == 15.0 and ACT.delta_attract[0] == -15.0
    # Column 14 at 28.64°: repulsion votes −15 cos 28.64° = −13.17° (away, to the right).
    assert ACT.delta_repel[14] == pytest.approx(-15 * math.cos(math.radians(theta[14])))
    assert ACT.delta_repel[14] == pytest.approx(-13.166, abs=1e-3)


def test_nothing_active_goes_straight():
    assert decide() == 0.0
    assert decide(rr={3: 0.04}) == 0.0  # max h = 0.04 < 0.05


def test_frontal_obstacle_turns_fully_and_ties_go_left():
    # Columns 10 and 11 (∓4.09°) vote for ±14.96°: equal votes at ±15°, the tie goes left.
    assert decide(rr={10: 1.0, 11: 1.0}) == 15.0
    # A front-right obstacle (column 8, −20.45°) turns left by 15 cos 20.45° = 14.06°.
    assert decide(rr={8: 1.0}) == 14.0


def test_lateral_target_turns_towards_it():
    assert decide(ar={12: 0.8}) == 12.0  # the nearest adjustment to 12.27°
    assert decide(ar={20: 0.8}) == 15.0  # beyond 15°: the largest turn
    assert decide(ar={4: 0.8}) == -15.0


def test_obstacle_and_target_at_once_the_stronger_vote_wins():
    # Wall at column 14 (votes −13.17°), target at column 12 (votes 12.27°).
    assert decide(rr={14: 1.0}, ar={12: 0.5}) == -13.0
    assert decide(rr={14: 0.3}, ar={12: 1.0}) == 12.0


def test_votes_of_a_batch_equal_single_runs_bit_for_bit():
    rng = np.random.default_rng(2)
    y = rng.random((32, 2, 22)) * (rng.random((32, 2, 22)) < 0.3)
    batch = ACT.votes(y)
    for b in range(32):
        assert np.array_equal(ACT.votes(y[b : b + 1])[0], batch[b])
    # The sum runs over the 44 voters in order (a plain Python sum gives the same bits).
    kernel = ACT.kernel.reshape(44, -1)
    flat = y[5].reshape(-1)
    for a in (0, 7, 30):
        total = 0.0
        for v in range(44):
            total += flat[v] * kernel[v, a]
        assert total == batch[5, a]


@pytest.mark.parametrize("threshold", [0.05, 0.0])
def test_adjust_is_choose_of_votes_also_when_every_voter_is_silent(threshold):
    act = Actuator(BrainConfig(actuator_threshold=threshold))
    rng = np.random.default_rng(4)
    y = rng.random((6, 2, 22)) * (rng.random((6, 2, 22)) < 0.1)
    y[2] = 0.0  # one silent run among active ones
    assert np.array_equal(act.adjust(y), act.choose(act.votes(y)))
    silent = np.zeros((3, 2, 22))
    # All votes 0: below a positive threshold δ = 0; at threshold 0 the first adjustment
    # in tie-break order, which is also 0° (straight on).
    assert np.array_equal(act.adjust(silent), act.choose(act.votes(silent)))
    assert list(act.adjust(silent)) == [0.0, 0.0, 0.0]
