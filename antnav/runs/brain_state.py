"""The brain's state summarised per run, always on (issue 25): brain_state.npz beside a run.

Sampled after the brain's step at every iteration n with n mod k = 0, k = δ_T for System 2
(its adaptation steps, MODEL P eq. 11-12) and :data:`EVERY_FIXED` for Systems 0-1: φ, Θ, ψ,
ν, the case of eq. 11-12 that fired (antnav.brain.adaptation.CASE_*, −1 none), the largest
RR and AR outputs, per column the RR output, the RR weight from the PI winner and the PI
winner's identity (its neuron index), and δ (degrees, after the innate override). About
7 000 rows per 150 000-iteration System 2 run, compressed; the run's events and poses do not
depend on it, and it is no part of the run cache key.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from antnav.atomic import atomic_write_bytes
from antnav.brain.state_summary import NO_CASE, summary_row

__all__ = [
    "BRAIN_STATE",
    "EVERY_FIXED",
    "FIELDS",
    "BrainStateLog",
    "read_brain_state",
    "write_brain_state",
]

BRAIN_STATE = "brain_state.npz"
EVERY_FIXED = 100
"""Iterations between samples for Systems 0-1 (no δ_T of their own)."""

#: Saved arrays and their dtypes (rows: samples; winners: (samples, q)).
FIELDS = {
    "iteration": np.int32,
    "phi": np.float64,
    "theta": np.float64,
    "psi": np.uint8,
    "nu": np.uint8,
    "case": np.int8,
    "rr_max": np.float32,
    "ar_max": np.float32,
    "delta": np.float32,
    "rr_out": np.float16,
    "rr_weights": np.float32,
    "winners": np.uint8,
}
_PER_COLUMN = ("rr_out", "rr_weights", "winners")
#: Fields every brain_state.npz has (the others were added with it, but a reader copes).
CORE = ("iteration", "phi", "theta", "psi", "nu", "case", "rr_max", "delta", "winners")


class BrainStateLog:
    """Samples of a batch's brain state, preallocated for ``iterations`` iterations.

    Each run is sampled at its own period k (δ_T for System 2, which may differ per run of a
    packed batch), so its samples do not depend on the runs beside it; the batch calls
    :meth:`sample` every ``every`` iterations, the gcd of the runs' periods.
    """

    def __init__(self, brain, iterations: int):
        c = brain.config
        self.brain = brain
        self.adaptive = bool(c.adaptive_phi_theta)
        b, q = brain.batch, brain.pi_weights.shape[1]
        if self.adaptive:
            self.periods = np.array(brain._k.per_run("delta_t"), dtype=np.int64).reshape(b)
        else:
            self.periods = np.full(b, EVERY_FIXED, dtype=np.int64)
        self.every = int(np.gcd.reduce(self.periods))
        rows = -(-iterations // int(self.periods.min()))  # n = 0, k, 2k, ... < iterations
        self.data = {
            key: np.zeros((rows, b, q) if key in _PER_COLUMN else (rows, b), dtype=dtype)
            for key, dtype in FIELDS.items()
            if key != "iteration"
        }
        self.iterations = np.zeros((rows, b), dtype=np.int32)
        self.data["case"][:] = NO_CASE
        self.rows = np.zeros(b, dtype=np.int64)

    def sample(self, n: int, deltas: np.ndarray) -> None:
        """Record the state after iteration ``n``'s step of the runs whose period divides n
        (call when n mod every == 0)."""
        due = np.flatnonzero(n % self.periods == 0)
        if not due.size:
            return
        row = summary_row(self.brain, adapted=self.adaptive)
        i = self.rows[due]
        for key, value in row.items():
            self.data[key][i, due] = np.asarray(value)[due]
        self.data["delta"][i, due] = np.asarray(deltas)[due]
        self.iterations[i, due] = n
        self.rows[due] = i + 1

    def of_run(self, b: int) -> dict[str, np.ndarray]:
        """Run ``b``'s samples (only the rows recorded: a failed batch stops early)."""
        rows = int(self.rows[b])
        out = {"iteration": self.iterations[:rows, b].copy()}
        for key, value in self.data.items():
            out[key] = value[:rows, b].copy()
        return out


def write_brain_state(run_dir: Path, state: dict[str, np.ndarray]) -> Path:
    """Write one run's samples as brain_state.npz (compressed, atomically)."""
    buffer = io.BytesIO()
    np.savez_compressed(
        buffer,
        **{k: np.asarray(state[k], dtype=dtype) for k, dtype in FIELDS.items() if k in state},
    )
    path = Path(run_dir) / BRAIN_STATE
    atomic_write_bytes(path, buffer.getvalue())
    return path


def read_brain_state(run_dir: Path) -> dict[str, np.ndarray] | None:
    """A run's samples, or None when it has no brain_state.npz (a run from before it);
    ValueError naming the file when it is unreadable or lacks a field of :data:`CORE`."""
    path = Path(run_dir) / BRAIN_STATE
    if not path.is_file():
        return None
    try:
        with np.load(path, allow_pickle=False) as data:
            state = {key: data[key] for key in FIELDS if key in data.files}
            missing = [key for key in CORE if key not in state]
            if missing:
                raise KeyError(f"no {', '.join(missing)}")
    except (OSError, ValueError, KeyError) as error:
        raise ValueError(f"{path}: unreadable brain state summary: {error}") from None
    return state
