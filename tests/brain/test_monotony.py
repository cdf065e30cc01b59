"""Monotony module: the event at λ quiet iterations and λ's growth (MODEL §6)."""

from __future__ import annotations

import numpy as np

from antnav.brain import BrainConfig
from antnav.brain.monotony import MonotonyClock, grow_lambda


def quiet_until_event(clock, start):
    n = start
    while True:
        event = clock.tick(n, None)
        if event is not None and event.any():
            return n
        n += 1


def test_event_at_exactly_lambda_quiet_iterations():
    clock = MonotonyClock(1, BrainConfig())
    for n in range(2299):  # iterations 0 … 2298: 2299 quiet iterations
        assert clock.tick(n, None) is None or not clock.tick(n, None).any()
    assert clock.count(2298)[0] == 2299
    assert clock.tick(2299, None)[0]  # the 2300th
    assert clock.count(2299)[0] == 0 and clock.lam[0] == 2760.0


def test_an_onset_restarts_the_count():
    clock = MonotonyClock(2, BrainConfig())
    for n in range(1000):
        clock.tick(n, None)
    clock.tick(1000, np.array([True, False]))  # run 0 touches something
    assert list(clock.count(1000)) == [0, 1001]
    assert quiet_until_event(clock, 1001) == 2299  # run 1 first
    assert list(clock.tick(3300, None)) == [True, False]  # run 0: 2300 after iteration 1000


def test_lambda_grows_by_a_fifth_up_to_8000():
    c = BrainConfig()
    lam = np.array([2300.0])
    seen = []
    for _ in range(9):
        lam = grow_lambda(lam, c)
        seen.append(round(float(lam[0]), 6))
    assert seen == [2760.0, 3312.0, 3974.4, 4769.28, 5723.136, 6867.7632, 8000, 8000, 8000]


def test_fractional_lambda_needs_the_next_whole_iteration():
    clock = MonotonyClock(1, BrainConfig(lambda0=3974.4))
    assert quiet_until_event(clock, 0) == 3974  # count 3975 >= 3974.4
