"""The proximity identifier (PI) repertoire: reasoning with proud neurons and learning.

22 columns × l neurons; column k's input x^k is its four proximities (MODEL §3). All
functions work on arrays with any leading axes (batch, column): the neuron axis is the last
axis of ``d2``/``u``/``proud`` and the second-to-last of the weights ``w``.
"""

from __future__ import annotations

import numpy as np

from antnav.brain.config import BrainConfig

__all__ = [
    "learn",
    "monotony_decay",
    "select_winner",
    "squared_distances",
    "winner_output",
]


def squared_distances(x: np.ndarray, w: np.ndarray) -> np.ndarray:
    """‖x − w_j‖² for every neuron j (MODEL P eq. 2, 3).

    x: (..., m) inputs; w: (..., l, m) weights. Returns (..., l). The sum over the m inputs
    is spelt out in a fixed order so the result does not depend on the array's shape (a
    batch of B runs gives bit for bit what B single runs give).
    """
    diff = x[..., None, :] - w
    np.multiply(diff, diff, out=diff)
    d2 = diff[..., 0] + diff[..., 1]
    for i in range(2, diff.shape[-1]):
        d2 += diff[..., i]
    return d2


def select_winner(d2: np.ndarray, proud: np.ndarray, radius2) -> np.ndarray:
    """The winner i^k of eq. (3) with acceptance radius² ``radius2`` (MODEL P eq. 3, R12).

    d2: (..., l) squared distances; proud: (..., l) bool, the set W^k; radius2: Θ² (reasoning)
    or O² (learning, eq. 4), broadcastable to d2. P = proud neurons with ‖x − w‖ < radius.
    The winner is the argmin over P if P is not empty, else over the neurons not in W^k,
    else (R12: every neuron proud, P empty) over all. With no proud neuron this is the
    plain argmin of System 0. Returns (...,) int.
    """
    inside = d2 < radius2
    inside &= proud
    # Category 0: in P; 1: fresh (not in W^k); 2: proud but outside the radius.
    category = np.where(inside, 0, proud + 1)
    allowed = category == category.min(axis=-1, keepdims=True)
    return np.where(allowed, d2, np.inf).argmin(axis=-1)


def winner_output(u: np.ndarray, d2: np.ndarray, phi) -> np.ndarray:
    """y_j^k = u_j^k · exp(−‖x^k − w_j^k‖² / φ) of the winner (MODEL P eq. 1, 2).

    u, d2: the winner's activation potential and squared distance; phi: φ (> 0).
    Every other neuron's output is 0.
    """
    return u * np.exp(-d2 / phi)


def learn(x: np.ndarray, w: np.ndarray, eta: np.ndarray, u: np.ndarray, config: BrainConfig):
    """PI learning of the learning winner on a repulsive contact (MODEL P eq. 4, 5).

    x: (n, m) inputs; w: (n, m) the winners' weights; eta: (n,) their rates η_j; u: (n,)
    their potentials. Returns the new (w, eta, u): w ← w + η_j (x − w), then η_j ← ε η_j,
    and u ← u + η̂ (γ − u). The winner j = j^k(n, O) is chosen by :func:`select_winner`
    with radius O (``config.acceptance``).
    """
    w_new = w + eta[:, None] * (x - w)
    eta_new = config.epsilon * eta
    u_new = u + config.eta_hat * (config.gamma - u)
    return w_new, eta_new, u_new


def monotony_decay(u: np.ndarray, e: np.ndarray, config: BrainConfig) -> np.ndarray:
    """u_j^k ← u_j^k − η_m e_k u_j^k for every j, in columns with e_k > τ (MODEL P eq. 6).

    u: (..., q, l) potentials; e: (..., q) degrees of activity. The factor 1 − η_m e_k is
    kept >= 0 so a potential never turns negative. Returns the new u.
    """
    factor = np.where(e > config.tau, np.maximum(0.0, 1.0 - config.eta_m * e), 1.0)
    return u * factor[..., None]
