"""The attraction repertoire (AR): one neuron per CI column (MODEL R17)."""

from __future__ import annotations

import numpy as np

from antnav.brain.columns import COLUMN_MEMBERS
from antnav.brain.config import BrainConfig

__all__ = ["hebbian", "output", "sees_colour"]


def sees_colour(colour: np.ndarray) -> np.ndarray:
    """(B, q) bool: column k sees some colour, one of its four codes is non-zero (MODEL R17).

    colour: (B, 67) colour codes (>= 0). A sum of codes >= 0 is > 0 exactly when one code is,
    whatever the order of summation, so a matrix product with the column membership does it.
    """
    return (colour @ COLUMN_MEMBERS) > 0.0


def output(s: np.ndarray, sees_colour: np.ndarray, config: BrainConfig) -> np.ndarray:
    """y^AR_k = clip(α (s_k − β_A), 0, 1), and 0 where column k sees no colour (MODEL R17).

    s: (..., q) inner products y^{CI,k} · w^AR_k; sees_colour: (..., q) bool, some of the
    column's four colour codes is non-zero (attraction needs something seen). The brain
    computes the same thing fused with the RR output (eq. 7's form with β_A).
    """
    y = s - config.beta_a
    y *= config.alpha
    np.maximum(y, 0.0, out=y)
    np.minimum(y, 1.0, out=y)
    y *= sees_colour
    return y


def hebbian(w: np.ndarray, y: np.ndarray, config: BrainConfig) -> np.ndarray:
    """w^AR_k[j] ← w^AR_k[j] + η' · y^CI_j, kept in [0, w_max] (MODEL P η', R17).

    w: (n,) the CI learning winners' AR weights; y: (n,) their CI outputs after the CI update.
    """
    return np.clip(w + config.eta_prime * y, 0.0, config.ar_weight_max)
