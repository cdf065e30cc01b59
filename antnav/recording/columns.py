"""Column builders for ``rr.send_columns`` that rerun 0.41's Python API lacks.

``rr.BarChart.columns`` and ``rr.Tensor.columns`` accept a single tensor only
("Tensors do not support batches"), so a buffer of per-iteration bar charts
(one 22-vector per row) or weight matrices (one 22 × 12 array per row) would
need one log call per row. Here the rows become one Arrow ``TensorData``
array in the component's own Arrow type, sent as one column.
"""

from __future__ import annotations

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
    data_type = rr.components.TensorDataBatch._ARROW_DATATYPE
    size = int(np.prod(shape))
    # Children are built in the exact (non-null) field types: Arrow cannot cast unions.
    shape_type = data_type.field("shape").type
    shapes = pa.ListArray.from_arrays(
        pa.array(np.arange(n + 1, dtype=np.int32) * len(shape)),
        pa.array(np.tile(np.asarray(shape, dtype=np.uint64), n)),
        type=shape_type,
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
    values = pa.ListArray.from_arrays(
        pa.array(np.arange(n + 1, dtype=np.int32) * size),
        pa.array(rows.reshape(-1)),
        type=union_type[f32].type,
    )
    children = [pa.nulls(0, type=f.type) for f in union_type]
    children[f32] = values
    type_ids = pa.array(np.full(n, union_type.type_codes[f32], dtype=np.int8))
    offsets = pa.array(np.arange(n, dtype=np.int32))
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
