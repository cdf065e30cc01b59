"""ColumnBuffer: bounded rows, shapes from the first row, drained in order."""

from __future__ import annotations

import numpy as np
import pytest

from antnav.recording.buffers import ColumnBuffer


def test_rows_come_back_in_order_and_the_buffer_empties():
    buf = ColumnBuffer(3, {"pose": np.float64, "flag": bool})
    for n in range(3):
        buf.append(10 * n, pose=[n, -n, 0.5], flag=n % 2 == 1)
    assert buf.full
    times, rows = buf.drain()
    assert times.tolist() == [0, 10, 20]
    assert rows["pose"][:, 1].tolist() == [0.0, -1.0, -2.0]
    assert rows["flag"].tolist() == [False, True, False]
    assert buf.size == 0 and not buf.full
    buf.append(30, pose=[9, 9, 9], flag=True)
    times, rows = buf.drain()
    assert times.tolist() == [30] and rows["pose"].tolist() == [[9.0, 9.0, 9.0]]


def test_drained_rows_are_copies():
    buf = ColumnBuffer(2, {"x": np.float32})
    buf.append(0, x=[1.0, 2.0])
    _, rows = buf.drain()
    buf.append(1, x=[5.0, 6.0])
    assert rows["x"].tolist() == [[1.0, 2.0]]


def test_a_full_buffer_refuses_rows():
    buf = ColumnBuffer(1, {"x": float})
    buf.append(0, x=1.0)
    with pytest.raises(OverflowError):
        buf.append(1, x=2.0)


def test_every_field_is_required():
    buf = ColumnBuffer(2, {"x": float, "y": float})
    with pytest.raises(KeyError, match="y"):
        buf.append(0, x=1.0)


def test_an_empty_buffer_drains_to_nothing():
    times, rows = ColumnBuffer(4, {"x": float}).drain()
    assert len(times) == 0 and rows == {}
