"""Per-iteration values held in preallocated arrays until they are sent as columns."""

from __future__ import annotations

import numpy as np


class ColumnBuffer:
    """Rows of several named fields sharing one ``iteration`` index, with a fixed capacity.

    fields: name -> dtype. Each field's row shape is taken from the first row
    appended (so 67 rays or 22 columns are whatever the world and brain give);
    ``append`` copies one row per field into preallocated arrays; ``drain``
    hands back the filled rows and empties the buffer, so memory stays at
    ``capacity`` rows however long the run.
    """

    def __init__(self, capacity: int, fields: dict[str, type]) -> None:
        if capacity < 1:
            raise ValueError(f"buffer capacity must be >= 1, got {capacity}")
        self.capacity = capacity
        self.dtypes = dict(fields)
        self.times = np.empty(capacity, dtype=np.int64)
        self.fields: dict[str, np.ndarray] | None = None
        self.size = 0

    def append(self, n: int, **row) -> None:
        """Add the row at iteration ``n``; every field must be given, in its first row's shape."""
        if self.size == self.capacity:
            raise OverflowError("ColumnBuffer full: drain it before appending")
        if row.keys() != self.dtypes.keys():
            raise KeyError(f"row fields {sorted(row)} != buffer fields {sorted(self.dtypes)}")
        if self.fields is None:
            self.fields = {
                name: np.empty((self.capacity, *np.shape(row[name])), dtype=dtype)
                for name, dtype in self.dtypes.items()
            }
        i = self.size
        self.times[i] = n
        for name, value in row.items():
            self.fields[name][i] = value
        self.size = i + 1

    @property
    def full(self) -> bool:
        return self.size == self.capacity

    def drain(self) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        """(times (k,), {name: rows (k, ...)}) of the k filled rows; the buffer is empty after."""
        k = self.size
        self.size = 0
        if self.fields is None:
            return self.times[:0].copy(), {}
        return self.times[:k].copy(), {name: rows[:k].copy() for name, rows in self.fields.items()}
