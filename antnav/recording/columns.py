"""Column builders for ``rr.send_columns`` that rerun 0.41's Python API lacks.

``rr.BarChart.columns`` and ``rr.Tensor.columns`` accept a single tensor only
("Tensors do not support batches"), so a buffer of per-iteration bar charts
(one 22-vector per row) or weight matrices (one 22 × 12 array per row) would
need one log call per row. Here the rows become one Arrow ``TensorData``
array in the component's own Arrow type, sent as one column.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence

import numpy as np
import pyarrow as pa
import rerun as rr


class _ArrowBatch:
    """A ready Arrow array, in the shape rerun's ``ComponentColumn`` wants (``as_arrow_array``)."""

    def __init__(self, array: pa.Array) -> None:
        self._array = array

    def as_arrow_array(self) -> pa.Array:
        return self._array


@functools.lru_cache(maxsize=16)
def _tensor_scaffold(n: int, shape: tuple[int, ...], dim_names: tuple[str, ...] | None):
    """The parts of n TensorData elements that depend only on n, shape and names.

    Every flush sends the same number of rows of the same shape: build these once.
    """
    data_type = rr.components.TensorDataBatch._ARROW_DATATYPE
    # Children are built in the exact (non-null) field types: Arrow cannot cast unions.
    shapes = pa.ListArray.from_arrays(
        pa.array(np.arange(n + 1, dtype=np.int32) * len(shape)),
        pa.array(np.tile(np.asarray(shape, dtype=np.uint64), n)),
        type=data_type.field("shape").type,
    )
    names_type = data_type.field("names").type
    if dim_names is None:
        names = pa.nulls(n, type=names_type)
    else:
        names = pa.ListArray.from_arrays(
            pa.array(np.arange(n + 1, dtype=np.int32) * len(shape)),
            pa.array(list(dim_names) * n, type=pa.string()),
            type=names_type,
        )
    union_type = data_type.field("buffer").type
    f32 = [f.name for f in union_type].index("F32")
    type_ids = pa.array(np.full(n, union_type.type_codes[f32], dtype=np.int8))
    offsets = pa.array(np.arange(n, dtype=np.int32))
    value_offsets = pa.array(np.arange(n + 1, dtype=np.int32) * int(np.prod(shape)))
    empty = [pa.nulls(0, type=f.type) for f in union_type]
    return data_type, shapes, names, union_type, f32, type_ids, offsets, value_offsets, empty


def tensor_data_array(rows: np.ndarray, dim_names: Sequence[str] | None = None) -> pa.Array:
    """One Arrow ``rerun.components.TensorData`` element per leading row of ``rows`` (float32).

    ``rows`` has shape (n, *shape); every element gets that ``shape`` and, when
    given, the ``dim_names`` (one per axis of ``shape``).
    """
    rows = np.ascontiguousarray(rows, dtype=np.float32)
    if rows.ndim < 2:
        raise ValueError(f"tensor rows need shape (n, ...), got {rows.shape}")
    n, shape = rows.shape[0], rows.shape[1:]
    if dim_names is not None and len(dim_names) != len(shape):
        raise ValueError(f"{len(dim_names)} dim_names for a tensor of shape {shape}")
    names_key = None if dim_names is None else tuple(dim_names)
    data_type, shapes, names, union_type, f32, type_ids, offsets, value_offsets, empty = (
        _tensor_scaffold(n, tuple(shape), names_key)
    )
    values = pa.ListArray.from_arrays(
        value_offsets, pa.array(rows.reshape(-1)), type=union_type[f32].type
    )
    children = list(empty)
    children[f32] = values
    buffer = pa.Array.from_buffers(
        type=union_type,
        length=n,
        buffers=[None, type_ids.buffers()[1], offsets.buffers()[1]],
        children=children,
    )
    return pa.Array.from_buffers(
        type=data_type, length=n, buffers=[None], children=[shapes, names, buffer]
    )


def bar_chart_column(rows: np.ndarray) -> rr.ComponentColumn:
    """A ``BarChart:values`` column: row i of ``rows`` (n, k) is the bar chart at index i."""
    rows = np.asarray(rows)
    if rows.ndim != 2:
        raise ValueError(f"bar chart rows need shape (n, k), got {rows.shape}")
    return rr.ComponentColumn(rr.BarChart.descriptor_values(), _ArrowBatch(tensor_data_array(rows)))


def tensor_column(rows: np.ndarray, dim_names: Sequence[str] | None = None) -> rr.ComponentColumn:
    """A ``Tensor:data`` column: ``rows[i]`` (any shape) is the tensor at index i."""
    return rr.ComponentColumn(
        rr.Tensor.descriptor_data(), _ArrowBatch(tensor_data_array(rows, dim_names))
    )


def line_strips_array(strips: np.ndarray) -> pa.Array:
    """One Arrow ``rerun.components.LineStrip2D`` per strip of ``strips`` (m, p, 2), float32.

    rerun's own converter loops over strips in Python (about 1 µs each: 67 rays
    every K iterations add up); every strip here has the same p points.
    """
    strips = np.ascontiguousarray(strips, dtype=np.float32)
    if strips.ndim != 3 or strips.shape[2] != 2:
        raise ValueError(f"line strips need shape (m, points, 2), got {strips.shape}")
    m, p, _ = strips.shape
    data_type = rr.components.LineStrip2DBatch._ARROW_DATATYPE
    point_type = data_type.value_type
    points = pa.FixedSizeListArray.from_arrays(
        pa.array(strips.reshape(-1), type=point_type.value_type), type=point_type
    )
    offsets = pa.array(np.arange(m + 1, dtype=np.int32) * p)
    return pa.ListArray.from_arrays(offsets, points, type=data_type)


def line_strips_column(strips: np.ndarray, per_row: int) -> rr.ComponentColumn:
    """A ``LineStrips2D:strips`` column: ``per_row`` strips in each row, in order."""
    if len(strips) % per_row:
        raise ValueError(f"{len(strips)} strips do not split into rows of {per_row}")
    return rr.ComponentColumn(
        rr.LineStrips2D.descriptor_strips(),
        _ArrowBatch(line_strips_array(strips)),
        lengths=np.full(len(strips) // per_row, per_row),
    )


# -- plain components, built straight into Arrow --------------------------------------------
#
# rerun's own ``Archetype.columns(...)`` converts through its generic batch converters
# (attrs classes, flatten, checks: about half a millisecond per column of a few thousand
# rows); a flush sends about twenty such columns. These build the same Arrow arrays in the
# components' own types, with the offsets computed once.


def _offsets(rows: int, per_row: int) -> np.ndarray:
    return np.arange(rows + 1, dtype=np.int32) * np.int32(per_row)


def _column(descriptor, array: pa.Array, rows: int, per_row: int) -> rr.ComponentColumn:
    if len(array) != rows * per_row:
        raise ValueError(f"{len(array)} values do not make {rows} rows of {per_row}")
    return rr.ComponentColumn(descriptor, _ArrowBatch(array), offsets=_offsets(rows, per_row))


def vectors_array(values: np.ndarray, data_type: pa.DataType) -> pa.Array:
    """Fixed-size float32 vectors (n, d) as one Arrow array of ``data_type``
    (rerun's Position2D, Vector2D, Translation3D, RotationQuat: fixed_size_list<float>[d])."""
    # A copy, always: Arrow would share a float32 array's memory, and the caller's
    # buffers are refilled while rerun still holds the chunk.
    values = np.array(values, dtype=np.float32, order="C")
    d = data_type.list_size
    if values.ndim != 2 or values.shape[1] != d:
        raise ValueError(f"vectors of {d} need shape (n, {d}), got {values.shape}")
    return pa.FixedSizeListArray.from_arrays(
        pa.array(values.reshape(-1), type=data_type.value_type), type=data_type
    )


def vectors_column(descriptor, values: np.ndarray, per_row: int = 1) -> rr.ComponentColumn:
    """A column of fixed-size vectors: ``per_row`` rows of ``values`` (n, d) at each index.

    ``descriptor``: the archetype's, e.g. ``rr.Points2D.descriptor_positions()``; the Arrow
    type is the component's (from the descriptor's component type).
    """
    data_type = _COMPONENT_TYPES[descriptor.component_type]
    return _column(descriptor, vectors_array(values, data_type), len(values) // per_row, per_row)


def scalars_column(values: np.ndarray) -> rr.ComponentColumn:
    """A ``Scalars:scalars`` column: row i of ``values`` (k, m) are the m series at index i."""
    values = np.array(values, dtype=np.float64, order="C")  # a copy, as in vectors_array
    if values.ndim != 2:
        raise ValueError(f"scalar rows need shape (k, m), got {values.shape}")
    k, m = values.shape
    return _column(rr.Scalars.descriptor_scalars(), pa.array(values.reshape(-1)), k, m)


def colours_column(descriptor, rgb: np.ndarray, per_row: int = 1) -> rr.ComponentColumn:
    """A column of opaque colours: ``rgb`` (n, 3) uint8, ``per_row`` of them at each index
    (rerun's Color: 0xRRGGBBAA as uint32)."""
    rgb = np.asarray(rgb, dtype=np.uint32)
    if rgb.ndim != 2 or rgb.shape[1] != 3:
        raise ValueError(f"colours need shape (n, 3), got {rgb.shape}")
    packed = (rgb[:, 0] << 24) | (rgb[:, 1] << 16) | (rgb[:, 2] << 8) | np.uint32(0xFF)
    return _column(descriptor, pa.array(packed, type=pa.uint32()), len(rgb) // per_row, per_row)


def floats_column(descriptor, values: np.ndarray, per_row: int = 1) -> rr.ComponentColumn:
    """A column of float32 values (e.g. rerun's Radius), ``per_row`` at each index."""
    values = np.array(values, dtype=np.float32, order="C").reshape(-1)  # a copy
    return _column(descriptor, pa.array(values), len(values) // per_row, per_row)


_COMPONENT_TYPES = {
    "rerun.components.Position2D": rr.components.Position2DBatch._ARROW_DATATYPE,
    "rerun.components.Vector2D": rr.components.Vector2DBatch._ARROW_DATATYPE,
    "rerun.components.Translation3D": rr.components.Translation3DBatch._ARROW_DATATYPE,
    "rerun.components.RotationQuat": rr.components.RotationQuatBatch._ARROW_DATATYPE,
}
