"""The columns: how 67 sensor positions feed 22 columns of 4 (MODEL R11).

Bearings are in degrees from the heading, positive to the left (MODEL §1).
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "COLUMN_BEARINGS_DEG",
    "COLUMN_MEMBERS",
    "COLUMN_POSITIONS",
    "COLUMN_SIZE",
    "COLUMN_STRIDE",
    "N_COLUMNS",
    "N_SENSORS",
    "SENSOR_BEARINGS_DEG",
    "columns_touched",
]

N_SENSORS = 67
"""Sensor positions over the front half (MODEL P §1)."""

COLUMN_SIZE = 4
"""m, adjacent positions per column (MODEL R11)."""

COLUMN_STRIDE = 3
"""Positions between the first sensors of neighbouring columns; neighbours share one (R11)."""

N_COLUMNS = (N_SENSORS - COLUMN_SIZE) // COLUMN_STRIDE + 1
"""q = 22 columns (MODEL R11: the only tidy way to cut 67 into 22)."""

SENSOR_BEARINGS_DEG = -90.0 + np.arange(N_SENSORS) * (180.0 / (N_SENSORS - 1))
"""θ_i = −90° + i·180°/66, degrees (MODEL P §1)."""

COLUMN_POSITIONS = COLUMN_STRIDE * np.arange(N_COLUMNS)[:, None] + np.arange(COLUMN_SIZE)
"""(22, 4) int: column k holds positions 3k … 3k+3 (MODEL R11)."""

COLUMN_BEARINGS_DEG = SENSOR_BEARINGS_DEG[COLUMN_POSITIONS].mean(axis=1)
"""θ_k, the mean of column k's four bearings, degrees (MODEL R11)."""

COLUMN_MEMBERS = np.zeros((N_SENSORS, N_COLUMNS))
"""(67, 22): 1 where position i belongs to column k, else 0 (MODEL R11)."""
COLUMN_MEMBERS[COLUMN_POSITIONS, np.arange(N_COLUMNS)[:, None]] = 1.0

assert COLUMN_POSITIONS[-1, -1] == N_SENSORS - 1  # the columns cover every position

for _a in (SENSOR_BEARINGS_DEG, COLUMN_POSITIONS, COLUMN_BEARINGS_DEG, COLUMN_MEMBERS):
    _a.setflags(write=False)


def columns_touched(flags: np.ndarray) -> np.ndarray:
    """Which columns hold a flagged position (MODEL R11: a contact concerns each column holding it).

    flags: (..., 67) bool or 0/1. Returns (..., 22) bool.
    """
    return np.asarray(flags, dtype=bool)[..., COLUMN_POSITIONS].any(axis=-1)
