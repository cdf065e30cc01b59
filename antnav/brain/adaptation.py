"""System 2's adaptive φ and Θ of the PI repertoire (MODEL §7, P eq. 11–12, R20).

Every δ_T iterations: ψ = the number of columns whose PI winner value exceeds ȳ_a, ν = the
number below ȳ_b (the paper's sum "to l" means the q columns). In this order of priority:

    ψ > ψ̄:      φ ← φ + α1 (φ̃ − φ),  Θ ← Θ̃
    ν > ν̄:      φ ← φ + α2 (φ̂ − φ),  Θ ← Θ + β_Θ (Θ̂ − Θ)
    otherwise:  φ ← φ + α3 (φ̂ − φ),  Θ ← Θ̂

The winner value is its output y (the literal reading, default) or its match y/u (R20).

R24 (``adaptation_cases = "as_written"``): the paper's third line asks ψ < ψ̄ *and* ν < ν̄,
strictly, and its last line keeps φ(n), Θ(n); so when no case holds (ψ = ψ̄ with ν ≤ ν̄, or
ψ < ψ̄ with ν = ν̄) φ and Θ stay as they are. The default ("otherwise") takes the third
line for every step where the first two do not hold.
"""

from __future__ import annotations

import numpy as np

from antnav.brain.config import BrainConfig

__all__ = ["CASE_NARROW", "CASE_NONE", "CASE_OTHER", "CASE_WIDEN", "adapt", "counts"]

CASE_NONE, CASE_NARROW, CASE_WIDEN, CASE_OTHER = 0, 1, 2, 3
"""Which case of eq. (11)-(12) applied: none (R24 only), ψ > ψ̄, ν > ν̄, the third."""


def counts(values: np.ndarray, config: BrainConfig, seen: np.ndarray | None = None):
    """(ψ, ν), each (B,): the PI winners above ȳ_a and below ȳ_b (eq. 11), over the columns
    R30 and R31 say (default: all q columns)."""
    if config.adaptation_sum_to == "l":  # R31: the sum's k = 1 … l, literally
        values = values[:, : config.n_neurons]
        seen = None if seen is None else seen[:, : config.n_neurons]
    # Per-run thresholds (B,) compare against their own row of values (B, q).
    y_a, y_b = config.y_a, config.y_b
    if np.ndim(y_a):
        y_a = np.asarray(y_a)[:, None]
    if np.ndim(y_b):
        y_b = np.asarray(y_b)[:, None]
    above, below = values > y_a, values < y_b
    if config.adaptation_columns == "seen" and seen is not None:  # R30
        above, below = above & seen, below & seen
    return above.sum(axis=1), below.sum(axis=1)


def adapt(
    phi: np.ndarray,
    theta: np.ndarray,
    values: np.ndarray,
    config: BrainConfig,
    seen: np.ndarray | None = None,
):
    """One adaptation of φ and Θ (MODEL P eq. 11, 12, R20; readings R27-R31).

    phi, theta: (B,); values: (B, q) the PI winners' outputs (or matches, R20); seen: (B, q)
    bool, columns whose distance sensors see something (needed by R30 "seen" only); config: a
    BrainConfig, or any object with its fields as scalars or (B,) arrays, one per run
    (:meth:`antnav.brain.constants.Constants.at`). Returns
    (phi, theta, case) with case (B,) int in {CASE_NARROW, CASE_WIDEN, CASE_OTHER}, and
    CASE_NONE where, under ``adaptation_cases = "as_written"`` (R24), no case holds and
    φ, Θ are returned unchanged. R27 / R28 off: the narrow / widen case never fires (its
    steps fall to the next case); R29: only φ or only Θ changes.
    """
    psi, nu = counts(values, config, seen)
    narrow = psi > config.psi_bar
    if not config.adaptation_narrow:  # R27
        narrow = np.zeros_like(narrow)
    widen = ~narrow & (nu > config.nu_bar)
    if not config.adaptation_widen:  # R28
        widen = np.zeros_like(widen)
    case = np.where(narrow, CASE_NARROW, np.where(widen, CASE_WIDEN, CASE_OTHER))
    phi_new = np.where(
        narrow,
        phi + config.alpha1 * (config.phi_tilde - phi),
        phi + np.where(widen, config.alpha2, config.alpha3) * (config.phi_hat - phi),
    )
    theta_new = np.where(
        narrow,
        config.theta_tilde,
        np.where(widen, theta + config.beta_theta * (config.theta_hat - theta), config.theta_hat),
    )
    if config.adaptation_cases == "as_written":
        third = (psi < config.psi_bar) & (nu < config.nu_bar)
        none = ~narrow & ~widen & ~third
        case = np.where(none, CASE_NONE, case)
        phi_new = np.where(none, phi, phi_new)
        theta_new = np.where(none, theta, theta_new)
    if config.adaptive_parts == "phi_only":  # R29: Θ stays Θ(0) = Θ̂
        theta_new = theta
    elif config.adaptive_parts == "theta_only":  # R29: φ stays φ(0) = φ̂
        phi_new = phi
    return phi_new, theta_new, case
