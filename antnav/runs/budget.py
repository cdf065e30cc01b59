"""Memory a run or a suite needs, estimated before anything runs (MODEL §10).

A size nothing can hold (``runs = 10**12``, ``iterations = 10**12``, ``n_neurons = 10**12``)
must be refused with a message giving the estimate, not discovered as a MemoryError after
files were written. The estimate counts the arrays that grow with the sizes, from their
shapes in the code; it is a floor of what is needed (Python objects, MuJoCo models and
temporaries come on top), so a refused size would certainly not have fitted.
"""

from __future__ import annotations

import os

from antnav.brain.columns import COLUMN_SIZE, N_COLUMNS
from antnav.errors import AntnavError

#: Bytes of one pose row in RunResult.poses: x, y, heading as float64.
POSE_BYTES = 3 * 8
#: Bytes per (neuron, run, column) of the brain's state (antnav/brain/brain.py): first-layer
#: weights and their differences, (m, l, 2, B, q) float64 each, plus about 13 float64 and
#: bool arrays of shape (l, 2, B, q) (second-layer weights, u, η, m, W^k, distances, ranks).
BRAIN_BYTES_PER_NEURON = 2 * (2 * COLUMN_SIZE * 8) + 2 * 13 * 8
#: Bytes the driver keeps per planned run (its RunSpec, PlannedRun and dicts), measured
#: roughly with sys.getsizeof over a suite's planned runs.
PLANNED_RUN_BYTES = 2_000


class TooBig(AntnavError, ValueError):
    """The sizes asked for need more memory than this machine has; ``key`` names the size."""

    def __init__(self, key: str, message: str, needed: int):
        self.key = key
        self.needed = needed
        super().__init__(message)


def physical_memory() -> int | None:
    """Bytes of physical memory of this machine, or None when unknown."""
    try:
        return os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (AttributeError, ValueError, OSError):
        return None


def run_bytes(iterations: int, n_neurons: int) -> int:
    """Bytes one run needs while it is stepped: its poses and its brain state."""
    poses = (iterations + 1) * POSE_BYTES
    brain = n_neurons * N_COLUMNS * BRAIN_BYTES_PER_NEURON
    return poses + brain


def batch_bytes(batch: int, iterations: int, n_neurons: int) -> int:
    """Bytes a lockstep batch of ``batch`` runs needs: each run's state, and its poses once
    more when the results are pickled back to the driver."""
    return batch * (run_bytes(iterations, n_neurons) + (iterations + 1) * POSE_BYTES)


def human(n: float) -> str:
    """``n`` bytes as a short human-readable size (1 kB = 1000 B)."""
    for unit in ("B", "kB", "MB", "GB", "TB", "PB"):
        if abs(n) < 1000 or unit == "PB":
            return f"{n:.0f} {unit}" if unit == "B" else f"{n:.1f} {unit}"
        n /= 1000
    raise AssertionError("unreachable")


def check_fits(key: str, needed: int, what: str, available: int | None = None) -> None:
    """Raise :class:`TooBig` naming ``key`` when ``needed`` bytes exceed this machine's memory."""
    available = physical_memory() if available is None else available
    if available is not None and needed > available:
        raise TooBig(
            key,
            f"{what} needs at least {human(needed)} of memory (estimate: poses and brain "
            f"state), more than this machine's {human(available)}",
            needed,
        )


def suite_bytes(
    planned_runs: int, batch: int, workers: int, iterations: int, n_neurons: int
) -> int:
    """Bytes a suite needs at its peak: the driver's plan, and ``workers`` batches at once."""
    return planned_runs * PLANNED_RUN_BYTES + workers * batch_bytes(batch, iterations, n_neurons)
