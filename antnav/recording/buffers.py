"""Per-iteration values held until they are sent as columns."""

from __future__ import annotations

import numpy as np


class RowBuffer:
    """Rows of per-iteration values, each with its iteration, up to ``capacity`` rows.

    ``append`` only keeps a reference (the values must not change afterwards:
    the world's poses and the brain's snapshots are fresh copies), so the hot
    loop pays a list append; the rows become columns when drained, and are
    stacked into arrays by whoever sends them. Memory stays at ``capacity``
    rows however long the run.
    """

    def __init__(self, capacity: int) -> None:
        if capacity < 1:
            raise ValueError(f"buffer capacity must be >= 1, got {capacity}")
        self.capacity = capacity
        self._times: list[int] = []
        self._rows: list[tuple] = []

    def append(self, n: int, *values) -> None:
        """Add the row ``values`` at iteration ``n``."""
        if len(self._times) >= self.capacity:
            raise OverflowError("RowBuffer full: drain it before appending")
        self._times.append(n)
        self._rows.append(values)

    def __len__(self) -> int:
        return len(self._times)

    @property
    def full(self) -> bool:
        return len(self._times) >= self.capacity

    def drain(self) -> tuple[np.ndarray, list[tuple]]:
        """(times (k,), columns): column i holds value i of every row, in order.

        The buffer is empty after; with no rows, (empty times, []).
        """
        times, rows = self._times, self._rows
        self._times, self._rows = [], []
        if not rows:
            return np.zeros(0, dtype=np.int64), []
        return np.asarray(times, dtype=np.int64), list(zip(*rows, strict=True))
