"""The innate monotony module: an internally triggered reinforcement (MODEL §6, P).

A monotony event fires when λ iterations pass with no contact onset of either class. After
each event λ ← min(1.2 λ, 8000) and the count restarts. On the event the PI potentials decay
(eq. 6, :func:`antnav.brain.proximity_identifier.monotony_decay`), the RR weights decay
(eq. 9, :func:`antnav.brain.repulsion_repertoire.monotony_decay`) and β ← β1 (eq. 10).
"""

from __future__ import annotations

import numpy as np

from antnav.brain.config import BrainConfig

__all__ = ["count_quiet", "grow_lambda"]


def count_quiet(count: np.ndarray, onset: np.ndarray, lam: np.ndarray):
    """Advance the quiet-iteration count and detect monotony events (MODEL P §6).

    count: (B,) int, quiet iterations so far; onset: (B,) bool, a contact onset of either
    class this iteration; lam: (B,) λ. An onset resets the count to 0; otherwise it grows by
    one and an event fires when it reaches λ (the λ-th quiet iteration in a row; for a
    fractional λ, the first count >= λ). Returns (new count with events reset to 0, events).
    """
    count = (count + 1) * ~onset
    event = count >= lam
    return np.where(event, 0, count), event


def grow_lambda(lam: np.ndarray, config: BrainConfig) -> np.ndarray:
    """λ ← min(1.2 λ, 8000) after an event (MODEL P §6: λ(n+1) = λ(n) + 0.2 λ(n), capped)."""
    return np.minimum(lam * config.lambda_growth, config.lambda_max)
