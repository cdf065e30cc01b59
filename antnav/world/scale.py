"""The one place where the paper's units meet MuJoCo's SI units (MODEL R1).

The paper measures lengths in abstract distance units (u) and time in iterations. MuJoCo
works in metres and seconds. The MJCF files in ``models/`` are written in metres at this
scale, so changing it means rescaling those files too.
"""

from __future__ import annotations

METRES_PER_UNIT = 0.1
"""1 u = 0.1 m in the MJCF files (MODEL R1)."""

SECONDS_PER_ITERATION = 0.1
"""One iteration is 0.1 s of simulated time, so v = 0.28 u/iteration is 0.28 m/s (MODEL R1)."""


def metres(units: float) -> float:
    """Length in metres of ``units`` distance units (MODEL R1)."""
    return units * METRES_PER_UNIT


def units(metres_: float) -> float:
    """Length in distance units (u) of ``metres_`` metres (MODEL R1)."""
    return metres_ / METRES_PER_UNIT
