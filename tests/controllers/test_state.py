"""A controller's state() as the contract allows it: an array or a mapping of named channels."""

from __future__ import annotations

import numpy as np
import pytest

from antnav.controllers import MAX_STATE_CHANNELS, StateError, read_state


class Named:
    state_names = ("a", "b")


def test_an_array_takes_its_names_from_state_names_or_numbers_them():
    table, names = read_state(Named(), np.arange(6).reshape(3, 2), 3)
    assert table.shape == (3, 2) and table.dtype == np.float64 and names == ("a", "b")
    table, names = read_state(object(), [1, 2, 3], 3)
    assert table.tolist() == [[1.0], [2.0], [3.0]] and names == ("state_0",)
    _, names = read_state(Named(), np.zeros((3, 3)), 3)  # 2 names for 3 channels: numbered
    assert names == ("state_0", "state_1", "state_2")


def test_a_mapping_gives_one_column_per_key_in_its_order():
    table, names = read_state(Named(), {"turn": [1, 2], "gain": np.array([5.0, 6.0])}, 2)
    assert names == ("turn", "gain")  # the mapping's own names win over state_names
    assert table.tolist() == [[1.0, 5.0], [2.0, 6.0]]


@pytest.mark.parametrize(
    "state, problem",
    [
        ({}, "an empty mapping"),
        ({"turn": [1, 2, 3]}, r"state\(\)\['turn'\] has shape \(3,\), expected \(2,\)"),
        ({"turn": ["left", "right"]}, r"state\(\)\['turn'\] is not numbers"),
        ({"x": np.zeros((2, 2))}, r"has shape \(2, 2\), expected \(2,\)"),
        (np.zeros((3,)), r"has shape \(3,\), expected \(2,\) or \(2, k\)"),
        (np.zeros((2, 2, 2)), r"has shape \(2, 2, 2\)"),
        ("fast", "is not numbers"),
        (np.zeros((2, MAX_STATE_CHANNELS + 1)), f"17 channels, at most {MAX_STATE_CHANNELS}"),
        ({f"c{j}": [0, 0] for j in range(17)}, "17 channels"),
    ],
)
def test_what_the_contract_does_not_allow_is_named(state, problem):
    with pytest.raises(StateError, match=problem):
        read_state(object(), state, 2)
