"""The world's names that the other layers use, defined once (MODEL §1, §9, R9).

Drives, observation keys, event kinds, the number of start poses and what names a world
file: the runs layer, the recorder and the CLI import them from here. Plain Python: importing
this module loads neither MuJoCo nor numpy (``antnav.world`` imports its physics lazily).
"""

from __future__ import annotations

import numbers
from pathlib import Path

__all__ = [
    "COUNTS",
    "COUNT_KEYS",
    "DRIVES",
    "EVENT_KINDS",
    "N_STARTS",
    "OBSERVATION_KEYS",
    "check_drive",
    "is_world_path",
    "start_problem",
]

DRIVES = ("kinematic", "dynamic")
"""How δ moves the robot: set the pose, or drive the wheels through MuJoCo (MODEL R1)."""

OBSERVATION_KEYS = ("proximity", "colour", "contact_repulsive", "contact_attractive")
"""The observables of each iteration, each 67 values (MODEL §1, R3–R5)."""

EVENT_KINDS = ("collision", "capture", "monotony")
"""Event kinds: a collision and a capture are the world's (MODEL R7, R8), a monotony event
the brain's (MODEL §6)."""

COUNT_KEYS = {"collision": "collisions", "capture": "captures", "monotony": "monotonies"}
#: A run's counts (summary.json keys, the tables' metrics), in one order everywhere.
COUNTS = tuple(COUNT_KEYS.values())
"""Event kind -> the name of its count in a run's results (MODEL §10)."""

N_STARTS = 3
"""Start poses per world, ``start_0`` … ``start_2`` (MODEL R9: run i starts at pose i mod 3)."""


def check_drive(drive: str) -> None:
    """Raise ValueError unless ``drive`` is one of :data:`DRIVES`."""
    if drive not in DRIVES:
        raise ValueError(f"drive must be one of {', '.join(DRIVES)}, got {drive!r}")


def is_world_path(world: str | Path) -> bool:
    """Whether ``world`` names an MJCF file (a Path, or text with "/" or ending ".xml")
    rather than a world shipped in ``antnav/models/worlds`` (MODEL R9)."""
    text = str(world)
    return isinstance(world, Path) or "/" in text or text.endswith(".xml")


def start_problem(start, n_starts: int) -> str | None:
    """None if ``start`` is an index into ``n_starts`` start poses, else what is wrong (R9)."""
    if isinstance(start, numbers.Integral) and 0 <= start < n_starts:
        return None
    return f"has {n_starts} start poses (0…{n_starts - 1}), got {start!r}"
