"""Batched tensor columns: what goes in is what a reader gets back."""

from __future__ import annotations

import numpy as np
import pytest
import rerun as rr

from antnav.recording.columns import (
    bar_chart_column,
    colours_column,
    floats_column,
    scalars_column,
    tensor_column,
    tensor_data_array,
    vectors_column,
)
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


def _same_column(mine, theirs) -> None:
    """The same component, the same Arrow values and the same rows (offsets)."""
    assert mine.component_descriptor() == theirs.component_descriptor()
    assert mine.as_arrow_array().equals(theirs.as_arrow_array())


def test_direct_columns_equal_rerun_s_own_converters():
    rng = np.random.default_rng(3)
    xy, vec = rng.normal(size=(5, 2)), rng.normal(size=(5, 2))
    (theirs,) = rr.Points2D.columns(positions=xy)
    _same_column(vectors_column(rr.Points2D.descriptor_positions(), xy), theirs)
    theirs = {c.component_descriptor(): c for c in rr.Arrows2D.columns(origins=xy, vectors=vec)}
    for desc, values in (
        (rr.Arrows2D.descriptor_origins(), xy),
        (rr.Arrows2D.descriptor_vectors(), vec),
    ):
        _same_column(vectors_column(desc, values), theirs[desc])
    pos, quat = rng.normal(size=(4, 3)), rng.normal(size=(4, 4))
    theirs = {
        c.component_descriptor(): c
        for c in rr.Transform3D.columns(translation=pos, quaternion=quat)
    }
    _same_column(
        vectors_column(rr.Transform3D.descriptor_translation(), pos),
        theirs[rr.Transform3D.descriptor_translation()],
    )
    _same_column(
        vectors_column(rr.Transform3D.descriptor_quaternion(), quat),
        theirs[rr.Transform3D.descriptor_quaternion()],
    )
    values = rng.normal(size=(6, 3))
    (theirs,) = rr.Scalars.columns(scalars=values)
    _same_column(scalars_column(values), theirs)
    rgb = rng.integers(0, 256, size=(6, 3), dtype=np.uint8)
    radii = rng.uniform(0.01, 1.0, size=6).astype(np.float32)
    theirs = {
        c.component_descriptor(): c
        for c in rr.LineStrips2D.columns(colors=rgb, radii=radii).partition([2, 2, 2])
    }
    _same_column(
        colours_column(rr.LineStrips2D.descriptor_colors(), rgb, 2),
        theirs[rr.LineStrips2D.descriptor_colors()],
    )
    _same_column(
        floats_column(rr.LineStrips2D.descriptor_radii(), radii, 2),
        theirs[rr.LineStrips2D.descriptor_radii()],
    )


def test_a_colour_is_packed_as_rgba_opaque():
    column = colours_column(rr.Points2D.descriptor_colors(), np.array([[1, 2, 3]], dtype=np.uint8))
    assert column.as_arrow_array().to_pylist() == [[0x010203FF]]


def test_direct_columns_copy_what_they_are_given():
    # The recorder refills its buffers while rerun still holds the sent chunk.
    values = np.ones((3, 2), dtype=np.float32)
    column = vectors_column(rr.Points2D.descriptor_positions(), values)
    scalars = np.ones((3, 1))
    scalar_column = scalars_column(scalars)
    values[:] = 7.0
    scalars[:] = 7.0
    assert column.as_arrow_array().to_pylist() == [[[1.0, 1.0]]] * 3
    assert scalar_column.as_arrow_array().to_pylist() == [[1.0]] * 3


def test_direct_columns_refuse_rows_that_do_not_divide():
    with pytest.raises(ValueError, match="rows of 2"):
        floats_column(rr.LineStrips2D.descriptor_radii(), np.ones(5), 2)
    with pytest.raises(ValueError, match=r"\(n, 2\)"):
        vectors_column(rr.Points2D.descriptor_positions(), np.ones((3, 3)))
