"""Columns: 67 positions into 22 columns of 4 at stride 3 (MODEL R11)."""

from __future__ import annotations

import numpy as np

from antnav.brain.columns import (
    COLUMN_BEARINGS_DEG,
    COLUMN_MEMBERS,
    COLUMN_POSITIONS,
    N_COLUMNS,
    SENSOR_BEARINGS_DEG,
    columns_touched,
)


def test_22_columns_of_4_neighbours_share_one_position():
    assert N_COLUMNS == 22 and COLUMN_POSITIONS.shape == (22, 4)
    assert list(COLUMN_POSITIONS[0]) == [0, 1, 2, 3] and list(COLUMN_POSITIONS[21]) == [
        63,
        64,
        65,
        66,
    ]
    for k in range(21):
        assert set(COLUMN_POSITIONS[k]) & set(COLUMN_POSITIONS[k + 1]) == {3 * k + 3}
    assert set(COLUMN_POSITIONS.ravel()) == set(range(67))


def test_bearings():
    assert SENSOR_BEARINGS_DEG[0] == -90 and SENSOR_BEARINGS_DEG[66] == 90
    assert SENSOR_BEARINGS_DEG[33] == 0
    # Columns 10 and 11 sit at ∓4.1° (MODEL R18), symmetric about the heading.
    np.testing.assert_allclose(COLUMN_BEARINGS_DEG[[10, 11]], [-4.0909, 4.0909], atol=1e-4)
    np.testing.assert_allclose(COLUMN_BEARINGS_DEG, -COLUMN_BEARINGS_DEG[::-1], atol=1e-12)


def test_a_contact_concerns_every_column_holding_it():
    flags = np.zeros((2, 67))
    flags[0, 3] = 1  # shared by columns 0 and 1
    flags[1, 66] = 1  # only column 21
    touched = columns_touched(flags)
    assert list(np.flatnonzero(touched[0])) == [0, 1]
    assert list(np.flatnonzero(touched[1])) == [21]


def test_membership_matrix():
    assert np.all(COLUMN_MEMBERS.sum(axis=0) == 4)
    shared = COLUMN_MEMBERS.sum(axis=1)
    assert set(np.flatnonzero(shared == 2)) == set(range(3, 64, 3))
    assert COLUMN_MEMBERS[34, 11] == 1 and COLUMN_MEMBERS[34, 10] == 0
