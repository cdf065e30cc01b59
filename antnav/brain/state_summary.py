"""The brain's state in a few numbers per run, for the per-run summary (issue 25).

One row per run after a step: φ, Θ (MODEL P eq. 11-12), ψ and ν (the counts of PI winners
above ȳ_a and below ȳ_b that eq. 11-12 compare), the case of eq. 11-12 that fired (System 2
on its δ_T steps; :data:`NO_CASE` otherwise), the largest RR and AR outputs (eq. 7, R17),
every column's RR output and RR weight from its PI winner, and the PI winners' identities
(the winning neuron j of each of the q columns, eq. 3). Read from the state the step left;
nothing is changed, so the run's events are the same with or without it.
"""

from __future__ import annotations

import numpy as np

from antnav.brain import adaptation

__all__ = ["NO_CASE", "summary_row"]

NO_CASE = -1
"""The case code of a step where eq. 11-12 did not run (Systems 0-1, or not a δ_T step)."""

_REP, _ATT = 0, 1  # the pathways of Brain's internal arrays: PI / RR, CI / AR


def summary_row(brain, adapted: bool) -> dict[str, np.ndarray]:
    """Every run's row after the last step: {"phi", "theta", "psi", "nu", "case", "rr_max",
    "ar_max", "rr_out", "rr_weights", "winners"}, each (B,) ((B, q) for the last three: every
    column's RR output, the RR weight from its PI winner, and the winner's index j).

    adapted: the last step ran eq. 11-12 (System 2, an iteration divisible by δ_T); then ψ,
    ν and the case are the adaptation's own; otherwise ψ and ν count the PI winners' outputs
    (matches, with ``adaptation_compares_match``) as eq. 11 would, and the case is NO_CASE.
    """
    c = brain._k0  # per-run constants (y_a, y_b) in a packed batch, else run 0's config
    win, y1, y2, _, _ = brain._last
    if adapted and brain.adaptation_values is not None:
        values = brain.adaptation_values
        case = np.asarray(brain.adaptation_case, dtype=np.int8)
    else:
        values = y1[_REP]
        if c.adaptation_compares_match:
            u = np.take_along_axis(brain._u[:, _REP], win[_REP][None], axis=0)[0]
            values = values / u
        case = np.full(brain.batch, NO_CASE, dtype=np.int8)
    # RR neuron k's weight from its column's PI winner: with y1 it sets the RR input (eq. 7)
    rr_weights = np.take_along_axis(brain._w2[:, _REP], win[_REP][None], axis=0)[0]
    seen = np.logical_or.reduce(brain._x[:, _REP], axis=0)  # R30's columns that see
    psi, nu = adaptation.counts(values, c, seen)
    return {
        "phi": brain._phi.copy(),
        "theta": brain._theta.copy(),
        "psi": psi,
        "nu": nu,
        "case": case,
        "rr_max": y2[_REP].max(axis=-1),
        "ar_max": y2[_ATT].max(axis=-1),
        "rr_out": y2[_REP],
        "rr_weights": rr_weights,
        "winners": win[_REP],
    }
