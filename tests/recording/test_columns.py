"""Batched tensor columns: what goes in is what a reader gets back."""

from __future__ import annotations

import numpy as np
import pytest
import rerun as rr

from antnav.recording.columns import bar_chart_column, tensor_column, tensor_data_array
from antnav.recording.readback import read_recording


def test_each_row_becomes_one_tensor_with_its_shape_and_values():
    rows = np.arange(2 * 3 * 4, dtype=np.float64).reshape(2, 3, 4)
    array = tensor_data_array(rows, ["column k", "neuron j"])
    assert len(array) == 2
    second = array[1].as_py()
    assert second["shape"] == [3, 4]
    assert second["names"] == ["column k", "neuron j"]
    assert second["buffer"] == list(range(12, 24))


def test_rows_need_a_leading_axis_and_matching_names():
    with pytest.raises(ValueError, match=r"\(5,\)"):
        tensor_data_array(np.zeros(5))
    with pytest.raises(ValueError, match="dim_names"):
        tensor_data_array(np.zeros((2, 3, 4)), ["only one"])


def test_columns_are_sent_in_one_call_and_read_back(tmp_path):
    path = tmp_path / "columns.rrd"
    stream = rr.RecordingStream("antnav-test")
    stream.save(path)
    times = rr.TimeColumn("iteration", sequence=[5, 6, 7])
    bars = np.array([[1, 2], [3, 4], [5, 6]], dtype=np.float32)
    stream.send_columns("bars", indexes=[times], columns=[bar_chart_column(bars)], strict=True)
    weights = np.arange(3 * 2 * 2, dtype=np.float32).reshape(3, 2, 2)
    stream.send_columns("w", indexes=[times], columns=[tensor_column(weights)], strict=True)
    stream.flush()
    stream.disconnect()
    back = read_recording(path)
    assert back["bars"].times.tolist() == [5, 6, 7]
    assert [row[0]["buffer"] for row in back["bars"].columns["BarChart:values"]] == bars.tolist()
    last = back["w"].columns["Tensor:data"][2][0]
    assert last["shape"] == [2, 2] and last["buffer"] == [8.0, 9.0, 10.0, 11.0]
