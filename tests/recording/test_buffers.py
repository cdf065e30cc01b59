"""RowBuffer: bounded rows, drained in order as columns."""

from __future__ import annotations

import numpy as np
import pytest

from antnav.recording.buffers import RowBuffer


def test_rows_come_back_in_order_as_columns_and_the_buffer_empties():
    buf = RowBuffer(3)
    for n in range(3):
        buf.append(10 * n, (n, -n), n % 2 == 1)
    assert buf.full and len(buf) == 3
    times, (poses, flags) = buf.drain()
    assert times.tolist() == [0, 10, 20]
    assert poses == ((0, 0), (1, -1), (2, -2))
    assert flags == (False, True, False)
    assert len(buf) == 0 and not buf.full
    buf.append(30, "again", True)
    times, columns = buf.drain()
    assert times.tolist() == [30] and columns == [("again",), (True,)]


def test_a_full_buffer_refuses_rows():
    buf = RowBuffer(1)
    buf.append(0, 1.0)
    with pytest.raises(OverflowError):
        buf.append(1, 2.0)


def test_rows_must_have_the_same_length():
    buf = RowBuffer(2)
    buf.append(0, 1.0, 2.0)
    buf.append(1, 1.0)
    with pytest.raises(ValueError):
        buf.drain()


def test_an_empty_buffer_drains_to_nothing():
    times, columns = RowBuffer(4).drain()
    assert len(times) == 0 and columns == []


def test_capacity_must_be_positive():
    with pytest.raises(ValueError, match="got 0"):
        RowBuffer(0)


def test_array_rows_copy_values_in():
    from antnav.recording.buffers import ArrayRows

    rows = ArrayRows(2)
    source = np.array([1.0, 2.0, 3.0])
    rows.append(4, source, 7)
    source[:] = -1.0  # the caller reuses its array: the row must not change
    rows.append(5, source, 8)
    assert rows.full
    times, (values, ints) = rows.drain()
    assert times.tolist() == [4, 5]
    assert values.tolist() == [[1.0, 2.0, 3.0], [-1.0, -1.0, -1.0]]
    assert ints.tolist() == [7, 8]
    assert len(rows) == 0
    with pytest.raises(OverflowError):
        rows.append(6, source, 1)
        rows.append(7, source, 1)
        rows.append(8, source, 1)
