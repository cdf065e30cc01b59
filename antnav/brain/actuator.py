"""The actuator network: RR and AR votes become one direction adjustment δ (MODEL R18).

31 first-layer neurons, one per adjustment δ_a ∈ {−15°, −14°, …, +15°}; column k's
attraction votes for δ_att(k) = clip(θ_k, −15°, 15°) (towards what it sees) and its
repulsion for δ_rep(k) = −sign(θ_k) · 15° · cos θ_k (away, most for frontal obstacles):

    h_a = Σ_k y^AR_k G(δ_a − δ_att(k)) + Σ_k y^RR_k G(δ_a − δ_rep(k)),

G a Gaussian of width 2°. The output neuron takes δ of the largest h_a when max h ≥ 0.05,
else δ = 0 (straight on). Ties go to the smaller |δ|, then to the left (+).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np

from antnav.brain.columns import COLUMN_BEARINGS_DEG
from antnav.brain.config import BrainConfig

__all__ = ["TIE_TOLERANCE", "Actuator"]

TIE_TOLERANCE = 1e-9
"""Votes closer than this count as a tie (MODEL R18): a mirror-symmetric scene sums the same
terms in mirrored order, which can differ in the last bit."""


class Actuator:
    """The actuator network for one configuration, or one per run of a batch (MODEL R18).

    ``deltas``: (A,) the first-layer adjustments in degrees, in tie-break order (smaller |δ|
    first, left before right). ``kernel``: (2, q, A): row 0 the RR votes G(δ_a − δ_rep(k)),
    row 1 the AR votes G(δ_a − δ_att(k)).
    """

    def __init__(self, config: BrainConfig | Sequence[BrainConfig]):
        configs = [config] if isinstance(config, BrainConfig) else list(config)
        own = _Grid(configs[0])
        self._per_run = None
        self.deltas = own.deltas
        self.delta_attract, self.delta_repel = own.delta_attract, own.delta_repel
        self.kernel = own.kernel
        self.threshold = own.threshold
        self._kernel2 = self.kernel.reshape(-1, self.kernel.shape[-1])
        self._silent = float(self.choose(np.zeros((1, len(self.deltas))))[0])
        for a in (self.deltas, self.delta_attract, self.delta_repel, self.kernel):
            a.setflags(write=False)
        values = {repr((c.delta_max, c.actuator_width, c.actuator_threshold)) for c in configs}
        if len(values) > 1:
            # Runs of one batch with actuators of their own (MODEL R18 values per run): each
            # run's grid, kernel and threshold as this class builds them for it alone, stacked.
            grids = [own if c is configs[0] else _Grid(c) for c in configs]
            if len({len(g.deltas) for g in grids}) > 1:
                raise ValueError(
                    "Actuator: the runs' delta_max give grids of different sizes "
                    f"{sorted({len(g.deltas) for g in grids})}; a batch shares round(delta_max)"
                )
            self._per_run = _PerRun(
                deltas=np.stack([g.deltas for g in grids]),
                kernel2=np.stack([g.kernel.reshape(-1, g.kernel.shape[-1]) for g in grids]),
                threshold=np.array([g.threshold for g in grids]),
                silent=np.array([Actuator(c)._silent for c in configs]),
            )

    def votes(self, y_second: np.ndarray) -> np.ndarray:
        """h_a for every first-layer neuron (MODEL R18).

        y_second: (B, 2, q), row 0 y^RR, row 1 y^AR. Returns (B, A) in ``deltas`` order.
        The sum over the voters (a middle axis, no BLAS) runs in order for each run, so a
        batch gives bit for bit what single runs give (test_actuator.py checks it). Only the
        voters active in some run enter the sum: a silent voter adds an exact +0.0, so
        leaving it out changes no bit, and most voters are silent most of the time.
        """
        y = y_second.reshape(y_second.shape[0], -1)
        return self._sum_votes(y, np.logical_or.reduce(y, axis=0).nonzero()[0])

    def _sum_votes(self, y: np.ndarray, active: np.ndarray) -> np.ndarray:
        if self._per_run is not None:
            # The same (B, voters, A) products and sum as with one shared kernel.
            kernel = self._per_run.kernel2[:, active]
            return np.add.reduce(y[:, active, None] * kernel, axis=1)
        return np.add.reduce(y[:, active, None] * self._kernel2[active], axis=1)

    def adjust(self, y_second: np.ndarray) -> np.ndarray:
        """δ in degrees (B,) from the second layer's outputs (B, 2, q): choose(votes(y)) (R18).

        When every voter of every run is silent, all h_a are 0 and δ is what :meth:`choose`
        gives for zero votes (0°, straight on), known without the vote arithmetic.
        """
        y = y_second.reshape(y_second.shape[0], -1)
        active = np.logical_or.reduce(y, axis=0).nonzero()[0]
        if not len(active):
            if self._per_run is not None:
                return self._per_run.silent.copy()
            return np.full(len(y), self._silent)
        return self.choose(self._sum_votes(y, active))

    def choose(self, h: np.ndarray) -> np.ndarray:
        """δ in degrees (B,): the adjustment with the largest vote, 0 when max h < threshold.

        Ties (within :data:`TIE_TOLERANCE`) go to the smaller |δ|, then to the left (+).
        """
        h_max = np.maximum.reduce(h, axis=1)
        best = (h >= (h_max - TIE_TOLERANCE)[:, None]).argmax(axis=1)
        if self._per_run is not None and len(h) == len(self._per_run.threshold):
            per_run = self._per_run
            chosen = per_run.deltas[np.arange(len(h)), best]
            return np.where(h_max >= per_run.threshold, chosen, 0.0)
        return np.where(h_max >= self.threshold, self.deltas[best], 0.0)


class _Grid:
    """One configuration's first-layer adjustments, vote targets and kernel (MODEL R18)."""

    def __init__(self, config: BrainConfig):
        d_max = config.delta_max
        n_side = max(1, round(d_max))
        grid = d_max * np.arange(-n_side, n_side + 1) / n_side
        # Stable sort on |δ|, with + before − at equal |δ|: argmax then breaks ties for us.
        order = np.lexsort((grid < 0, np.abs(grid)))
        self.deltas = grid[order]
        theta = COLUMN_BEARINGS_DEG
        self.delta_attract = np.clip(theta, -d_max, d_max)
        self.delta_repel = -np.sign(theta) * d_max * np.cos(np.radians(theta))
        width2 = 2.0 * config.actuator_width**2
        targets = np.stack([self.delta_repel, self.delta_attract])  # (2, q)
        self.kernel = np.exp(-((self.deltas - targets[..., None]) ** 2) / width2)
        self.threshold = config.actuator_threshold


@dataclasses.dataclass(frozen=True)
class _PerRun:
    """The stacked actuators of a batch whose runs differ in δ_max, G's σ or the threshold."""

    deltas: np.ndarray  # (B, A)
    kernel2: np.ndarray  # (B, 2q, A)
    threshold: np.ndarray  # (B,)
    silent: np.ndarray  # (B,) δ of zero votes
