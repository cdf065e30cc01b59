"""The colour identifier (CI) repertoire: the [7] model (MODEL R13, R14).

Same shape as the PI (22 columns × l neurons), input = the column's four colour codes.
Reasoning is a plain argmin winner with y = exp(−‖x − w‖² / φ_C) (no u); learning moves the
winner with a rate that decays with use. Distances and the argmin are
:func:`antnav.brain.proximity_identifier.squared_distances` and ``select_winner`` with no
proud neuron.
"""

from __future__ import annotations

import numpy as np

from antnav.brain.config import BrainConfig

__all__ = ["learn", "output"]


def output(d2: np.ndarray, config: BrainConfig) -> np.ndarray:
    """y = exp(−‖x − w‖² / φ_C) of the CI winner, given its squared distance (MODEL R13)."""
    return np.exp(-d2 / config.phi_c)


def learn(x: np.ndarray, w: np.ndarray, eta: np.ndarray, m: np.ndarray):
    """CI learning of the argmin winner on any contact (MODEL R14).

    x: (n, 4) inputs; w: (n, 4) the winners' weights; eta: (n,) rates η_j; m: (n,) use
    counts m_j. Returns the new (w, eta, m): w ← w + η_j (x − w), then
    η_j ← η_j · m_j / (m_j + 1) and m_j ← m_j + 1.
    """
    w_new = w + eta[:, None] * (x - w)
    eta_new = eta * m / (m + 1.0)
    return w_new, eta_new, m + 1.0
