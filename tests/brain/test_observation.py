"""The brain's observation checks on their own (MODEL §1, R3–R5)."""

from __future__ import annotations

import numpy as np
import pytest

from antnav.brain.observation import OBSERVATION_KEYS, ObservationError, load


def test_load_copies_each_key_into_its_block_in_key_order():
    buf = np.full((4, 2, 67), -1.0)
    obs = {key: np.zeros((2, 67)) for key in OBSERVATION_KEYS}
    for i, key in enumerate(OBSERVATION_KEYS):
        obs[key][1, 10 + i] = 1.0
    assert load(obs, buf) is buf
    for i in range(4):
        assert np.argwhere(buf[i]).tolist() == [[1, 10 + i]]


def test_load_names_the_key_run_and_position_of_a_bad_value():
    buf = np.empty((4, 1, 67))
    obs = {key: np.zeros(67) for key in OBSERVATION_KEYS}  # (67,) is fine for B = 1
    obs["contact_repulsive"][30] = 0.25
    with pytest.raises(ObservationError, match=r"'contact_repulsive'\] run 0 position 30"):
        load(obs, buf)
    obs["contact_repulsive"][30] = 1.0
    obs["colour"] = np.zeros(67, dtype=complex)
    with pytest.raises(ObservationError, match="complex"):
        load(obs, buf)
