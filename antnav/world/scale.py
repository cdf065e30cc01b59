"""The one place where the paper's units meet MuJoCo's SI units (MODEL R1).

The paper measures lengths in abstract distance units (u) and time in iterations. MuJoCo
works in metres and seconds. The MJCF files in ``antnav/models/`` are written in metres at this
scale, so changing it means rescaling those files too.
"""

from __future__ import annotations

METRES_PER_UNIT = 0.1
"""1 u = 0.1 m in the MJCF files (MODEL R1)."""

UNITS_PER_METRE = 10.0
"""1 / METRES_PER_UNIT, exact: conversions divide or multiply by 10, correctly rounded."""

SECONDS_PER_ITERATION = 0.1
"""One iteration is 0.1 s of simulated time, so v = 0.28 u/iteration is 0.28 m/s (MODEL R1)."""


def metres(units: float) -> float:
    """Length in metres of ``units`` distance units (MODEL R1)."""
    return units / UNITS_PER_METRE


def units(metres_: float) -> float:
    """Length in distance units (u) of ``metres_`` metres (MODEL R1)."""
    return metres_ * UNITS_PER_METRE
