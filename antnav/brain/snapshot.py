"""The brain's state after a step as read-only data, and the rows a recorder writes (MODEL §2–8).

What a step computed comes as a :class:`StepOutputs`; ``activity`` is (B, q) e_k and
``values`` the (β, φ, Θ, λ, monotony count), each (B,).
"""

from __future__ import annotations

import dataclasses
from typing import NamedTuple

import numpy as np

__all__ = ["ROW_BARS", "ROW_SCALARS", "BrainSnapshot", "StepOutputs", "build_snapshot", "write_row"]


@dataclasses.dataclass(frozen=True)
class BrainSnapshot:
    """A read-only copy of the network state after a step, every field (B, ...) (MODEL §2–8).

    pi_winner, ci_winner: (B, 22) int, reasoning winners i^k; pi_output, ci_output: (B, 22)
    their outputs y; rr_output, ar_output: (B, 22); activity: (B, 22) e_k; beta, phi, theta,
    lam: (B,); monotony_count: (B,) quiet iterations; monotony_event, repulsive_learning,
    attractive_learning: (B,) bool, the events of this step; rr_weights, ar_weights:
    (B, 22, l).
    """

    pi_winner: np.ndarray
    pi_output: np.ndarray
    ci_winner: np.ndarray
    ci_output: np.ndarray
    rr_output: np.ndarray
    ar_output: np.ndarray
    activity: np.ndarray
    beta: np.ndarray
    phi: np.ndarray
    theta: np.ndarray
    lam: np.ndarray
    monotony_count: np.ndarray
    monotony_event: np.ndarray
    repulsive_learning: np.ndarray
    attractive_learning: np.ndarray
    rr_weights: np.ndarray
    ar_weights: np.ndarray


#: BrainSnapshot fields that :func:`write_row` writes, in its order: one value per run
ROW_SCALARS = (
    "beta",
    "phi",
    "theta",
    "lam",
    "monotony_count",
    "monotony_event",
    "repulsive_learning",
    "attractive_learning",
)
#: ... and q values per run (one per column k).
ROW_BARS = (
    "pi_winner",
    "pi_output",
    "ci_winner",
    "ci_output",
    "rr_output",
    "ar_output",
    "activity",
)


class StepOutputs(NamedTuple):
    """What one step of the brain computed (B runs), the pathway axis first.

    winners, first_outputs, second_outputs: (2, B, q); index 0 the repulsive pathway (PI
    winners i^k and outputs y, RR output), index 1 the attractive pathway (CI, AR).
    onset: (B, 2) contact onsets, repulsive, attractive; event: (B,) bool monotony events.
    """

    winners: np.ndarray
    first_outputs: np.ndarray
    second_outputs: np.ndarray
    onset: np.ndarray
    event: np.ndarray


def write_row(
    b: int, scalars: np.ndarray, bars: np.ndarray, step: StepOutputs, activity, values
) -> None:
    """Run ``b``'s row: scalars (8,) in :data:`ROW_SCALARS` order, bars (7, q) in :data:`ROW_BARS`.

    Assignment casts (e.g. to float32).
    """
    winners, first_outputs, second_outputs, onset, event = step
    # Rows 0-3 interleave PI and CI (winner, output): two strided copies, not four.
    bars[0:4:2] = winners[:, b]  # pi_winner, ci_winner
    bars[1:4:2] = first_outputs[:, b]  # pi_output, ci_output
    bars[4:6] = second_outputs[:, b]  # rr_output, ar_output
    bars[6] = activity[b]
    # One assignment of Python numbers: .item() makes no numpy scalar, and a tuple of
    # numpy scalars (or eight item-by-item assignments) costs about twice as much.
    beta, phi, theta, lam, count = values
    scalars[:] = (
        beta.item(b),
        phi.item(b),
        theta.item(b),
        lam.item(b),
        count.item(b),
        event.item(b),
        onset.item(b, 0),
        onset.item(b, 1),
    )


def build_snapshot(
    step: StepOutputs, activity, values, rr_weights: np.ndarray, ar_weights: np.ndarray
) -> BrainSnapshot:
    """A :class:`BrainSnapshot` of copies (arguments as :func:`write_row`'s; weights kept)."""
    winners, first_outputs, second_outputs, onset, event = step
    b = activity.shape[0]
    beta, phi, theta, lam, count = values
    # One copy per dtype and shape, then views: a snapshot is taken every recorded
    # iteration, and 17 separate copies cost more than the recording of them.
    # Views of a read-only array are read-only themselves.
    win = frozen_copy(winners)
    outputs = _frozen(np.concatenate((first_outputs, second_outputs, activity[None])))
    # np.concatenate, not np.stack / np.column_stack: those cost several µs of Python.
    scalars = _frozen(np.concatenate((beta, phi, theta, lam)).reshape(4, b))
    flags = _frozen(np.concatenate((onset, event[:, None]), axis=1))  # (B, 3)
    return BrainSnapshot(
        pi_winner=win[0],
        pi_output=outputs[0],
        ci_winner=win[1],
        ci_output=outputs[1],
        rr_output=outputs[2],
        ar_output=outputs[3],
        activity=outputs[4],
        beta=scalars[0],
        phi=scalars[1],
        theta=scalars[2],
        lam=scalars[3],
        monotony_count=_frozen(count),
        monotony_event=flags[:, 2],
        repulsive_learning=flags[:, 0],
        attractive_learning=flags[:, 1],
        rr_weights=rr_weights,
        ar_weights=ar_weights,
    )


def _frozen(a: np.ndarray) -> np.ndarray:
    """``a`` itself, made read-only: only for arrays just made, that nothing else holds."""
    a.setflags(write=False)
    return a


def frozen_copy(a: np.ndarray) -> np.ndarray:
    """A read-only C-ordered copy of ``a``."""
    return _frozen(np.array(a, copy=True, order="C"))
