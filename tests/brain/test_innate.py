"""Innate repertoires: onsets and the innate turn away (MODEL R19)."""

from __future__ import annotations

import numpy as np

from antnav.brain.innate import contact_onsets, innate_turn


def flags(*positions):
    f = np.zeros((1, 67))
    f[0, list(positions)] = 1
    return f


def test_onset_is_present_now_and_absent_before():
    now = np.array([True, True, False])
    before = np.array([False, True, True])
    assert list(contact_onsets(now, before)) == [True, False, False]


def test_turns_away_from_the_contact_side():
    prox = np.zeros((1, 67))
    assert innate_turn(flags(40, 41, 42), prox, 15.0)[0] == -15.0  # contact left: turn right
    assert innate_turn(flags(10, 11), prox, 15.0)[0] == 15.0  # contact right: turn left
    # Mean bearing of positions 20 and 50 is (−35.45 + 46.36)/2 > 0: turn right.
    assert innate_turn(flags(20, 50), prox, 15.0)[0] == -15.0


def test_at_bearing_zero_away_from_the_side_with_more_proximity():
    prox = np.zeros((1, 67))
    prox[0, 50:55] = 0.8  # more on the left
    assert innate_turn(flags(33), prox, 15.0)[0] == -15.0
    assert innate_turn(flags(30, 36), prox, 15.0)[0] == -15.0  # symmetric pair
    prox = prox[:, ::-1].copy()
    assert innate_turn(flags(33), prox, 15.0)[0] == 15.0
    # Nothing to choose from: left, the actuator's tie side.
    assert innate_turn(flags(33), np.zeros((1, 67)), 15.0)[0] == 15.0
