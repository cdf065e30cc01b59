"""Synthetic sensor input for the brain's tests: no world, only arrays."""

from __future__ import annotations

import numpy as np

N = 67
WALL, TARGET = 0.2 + 0.8 * (2 / 3), 0.2 + 0.8 * (1 / 6)  # colour codes of blue, yellow (R4)


def quiet(batch: int | None = None) -> dict[str, np.ndarray]:
    """An observation with nothing seen and no contact, (67,) or (batch, 67)."""
    shape = (N,) if batch is None else (batch, N)
    return {
        "proximity": np.zeros(shape),
        "colour": np.zeros(shape),
        "contact_repulsive": np.zeros(shape),
        "contact_attractive": np.zeros(shape),
    }


def touching(positions, kind: str = "repulsive") -> dict[str, np.ndarray]:
    """A single-run observation (67,) touching an object at ``positions``."""
    obs = quiet()
    pos = list(positions)
    obs["proximity"][pos] = 1.0
    obs["colour"][pos] = WALL if kind == "repulsive" else TARGET
    obs[f"contact_{kind}"][pos] = 1.0
    return obs


class Stream:
    """One run's synthetic observations: random proximities and colours, contact episodes.

    Episodes start at random iterations (rate per iteration ``contact_rate``), last 1–4
    iterations, touch 1–3 adjacent positions (proximity 1) and are repulsive or attractive.
    Long quiet stretches happen when ``quiet_after`` is set (no contacts from then on).
    """

    def __init__(self, seed: int, contact_rate: float = 0.02, quiet_after: int | None = None):
        self.rng = np.random.default_rng(seed)
        self.rate = contact_rate
        self.quiet_after = quiet_after
        self.n = 0
        self.episode = 0
        self.kind = "repulsive"
        self.where = np.array([0])

    def next(self) -> dict[str, np.ndarray]:
        rng = self.rng
        seen = rng.random(N) < 0.4
        obs = {
            "proximity": rng.random(N) * seen,
            "colour": np.where(rng.random(N) < 0.5, WALL, TARGET) * seen,
            "contact_repulsive": np.zeros(N),
            "contact_attractive": np.zeros(N),
        }
        allowed = self.quiet_after is None or self.n < self.quiet_after
        if self.episode == 0 and allowed and rng.random() < self.rate:
            self.episode = int(rng.integers(1, 5))
            self.kind = "repulsive" if rng.random() < 0.6 else "attractive"
            start = int(rng.integers(0, N - 3))
            self.where = np.arange(start, start + int(rng.integers(1, 4)))
        if self.episode > 0:
            self.episode -= 1
            obs["proximity"][self.where] = 1.0
            obs["colour"][self.where] = WALL if self.kind == "repulsive" else TARGET
            obs[f"contact_{self.kind}"][self.where] = 1.0
        self.n += 1
        return obs


def stack(observations) -> dict[str, np.ndarray]:
    """B single-run observations as one batched observation (B, 67)."""
    return {k: np.stack([o[k] for o in observations]) for k in observations[0]}
