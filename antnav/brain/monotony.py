"""The innate monotony module: an internally triggered reinforcement (MODEL §6, P).

A monotony event fires when λ iterations pass with no contact onset of either class (or,
with ``monotony_quiet = "no_contact"`` (MODEL R22), with no contact at all: every iteration in
contact restarts the count, the paper's "does not detect any repulsive or attractive
contacts"). After each event λ ← min(1.2 λ, 8000) and the count restarts. On the event
the PI potentials decay (eq. 6, :func:`antnav.brain.proximity_identifier.monotony_decay`),
the RR weights decay (eq. 9, :func:`antnav.brain.repulsion_repertoire.monotony_decay`) and
β ← β1 (eq. 10).
"""

from __future__ import annotations

import numpy as np

from antnav.brain.config import BrainConfig

__all__ = ["MonotonyClock", "grow_lambda"]


def grow_lambda(lam: np.ndarray, config: BrainConfig) -> np.ndarray:
    """λ ← min(1.2 λ, 8000) after an event (MODEL P §6: λ(n+1) = λ(n) + 0.2 λ(n), capped)."""
    return np.minimum(lam * config.lambda_growth, config.lambda_max)


class MonotonyClock:
    """The quiet-iteration count and λ of B runs (MODEL P §6).

    The count is the number of quiet iterations in a row, ending at the last ticked
    iteration; a restart (a contact onset, or under R22 any contact) sets it to 0. An event
    fires on the iteration where the count reaches λ (the λ-th quiet iteration; for a
    fractional λ the first count >= λ), then the count restarts from 0 and λ grows. The
    clock keeps the iteration of each run's last reset and the earliest possible event, so a
    quiet iteration costs no array work.
    """

    def __init__(self, batch: int, config: BrainConfig):
        self.config = config
        self.lam = np.full(batch, config.lambda0)
        self._reset_at = np.full(batch, -1, dtype=np.int64)  # iteration of the last reset
        self._next = self._earliest_event()

    def _earliest_event(self) -> int:
        return int((self._reset_at + np.ceil(self.lam)).min())

    def tick(self, n: int, restart: np.ndarray | None) -> np.ndarray | None:
        """Account for iteration ``n`` (0, 1, …); restart: (B,) bool, the runs whose count
        this iteration restarts (a contact onset; any contact under R22), or None for none.

        Returns the (B,) bool events of this iteration, or None when none can fire.
        """
        if restart is not None:
            self._reset_at[restart] = n
            self._next = self._earliest_event()
        if n < self._next:
            return None
        event = (n - self._reset_at) >= self.lam
        self._reset_at[event] = n
        self.lam = np.where(event, grow_lambda(self.lam, self.config), self.lam)
        self._next = self._earliest_event()
        return event

    def count(self, n: int) -> np.ndarray:
        """(B,) int: the quiet-iteration count after iteration ``n`` was ticked."""
        return n - self._reset_at
