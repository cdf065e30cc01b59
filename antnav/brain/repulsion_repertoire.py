"""The repulsion repertoire (RR): one neuron per PI column (MODEL §4, P eq. 7–10, R15, R16).

RR neuron k reads PI column k through l weights w^RR_k; only the PI winner's output is
non-zero, so s_k = y^{PI,k} · w^RR_k[i^k].
"""

from __future__ import annotations

import numpy as np

from antnav.brain.config import BrainConfig

__all__ = [
    "activity_update",
    "hebbian",
    "monotony_decay",
    "output",
    "relax_beta",
]


def output(s: np.ndarray, beta, alpha: float) -> np.ndarray:
    """y^RR_k: 0 if s ≤ β, α (s − β) if β < s < β + 1/α, 1 above (MODEL P eq. 7).

    s: (..., q) inner products; beta: β, broadcastable. Written as clip(α (s − β), 0, 1),
    which is the same piecewise-linear function.
    """
    y = s - beta
    y *= alpha
    np.maximum(y, 0.0, out=y)
    np.minimum(y, 1.0, out=y)
    return y


def relax_beta(beta: np.ndarray, config: BrainConfig) -> np.ndarray:
    """β ← β + η_β (β0 − β), once per iteration (MODEL R15, the paper's eq. 7 line)."""
    return beta + config.eta_beta * (config.beta0 - beta)


def activity_update(e: np.ndarray, y_rr: np.ndarray, config: BrainConfig) -> np.ndarray:
    """Degree of activity: e_k ← e_k (1 + φ_e) if y^RR_k > κ, else e_k (1 − σ) (MODEL P eq. 8).

    Kept in [e_min, e_max] = [0.1, 5].
    """
    e = e * np.where(y_rr > config.kappa, 1.0 + config.phi_e, 1.0 - config.sigma)
    np.maximum(e, config.e_min, out=e)
    np.minimum(e, config.e_max, out=e)
    return e


def hebbian(w: np.ndarray, y: np.ndarray, config: BrainConfig) -> np.ndarray:
    """w^RR_k[j] ← w^RR_k[j] + η_R · y_j, kept in [0, w_max] (MODEL R16).

    w: (n,) the learning winners' RR weights; y: (n,) their PI outputs after the PI update
    (the contact is the unconditioned stimulus).
    """
    return np.clip(w + config.eta_r * y, 0.0, config.rr_weight_max)


def monotony_decay(w: np.ndarray, e: np.ndarray, config: BrainConfig) -> np.ndarray:
    """w^RR_k ← w^RR_k − η e_k w^RR_k for neurons with e_k > τ (MODEL P eq. 9).

    w: (..., l, q) RR weights; e: (..., q). The factor 1 − η e_k is kept >= 0. (β ← β1,
    eq. 10, is applied by the caller with the β dynamics switch.)
    """
    factor = np.where(e > config.tau, np.maximum(0.0, 1.0 - config.eta * e), 1.0)
    return w * factor[..., None, :]
