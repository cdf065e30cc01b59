"""Does a run end in a cycle? The paper's §II claim about System 0 (MODEL §10, claim C1).

The paper shows (Fig. 1) that the [7] system "ends in an endless cyclic trajectory" in the
empty world, but gives no test. Here a run ends in a cycle when, over its final window of
``window`` iterations,

1. no contact happens (no collision and no capture event: a loop that keeps hitting a wall
   or capturing a target is the world resetting the robot, not a free cycle), and
2. the trajectory repeats itself with some period T (in iterations): every pose of the
   window, compared with the pose T iterations later, is within ``position_tol`` u in
   position and ``heading_tol`` rad in heading, with the window covering at least
   ``min_periods`` periods (T ≤ window / min_periods).

The smallest such T is the period. Poses are sampled once per iteration, so a loop whose true
period is not a whole number of iterations repeats only up to half a step; the default
tolerances (0.5 u, 0.3 rad) are above half a step at the default speed (0.28 u) and turn
limit (15° = 0.26 rad) per iteration, and below the robot's size (1 u). A robot that does not
move (every pose the same) is not on a cycle: it has no trajectory to repeat.

Used by the report (C1) and, with other tolerances, by calibration; numpy only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: Defaults of :func:`find_cycle` (see the module docstring for why these values).
WINDOW = 1000  # iterations
POSITION_TOL = 0.5  # u
HEADING_TOL = 0.3  # rad
MIN_PERIODS = 3
MIN_PERIOD = 2  # iterations
#: Event kinds that are contacts (MODEL R7); monotony events are the brain's, not contacts.
CONTACT_KINDS = ("collision", "capture")


@dataclass(frozen=True)
class Cycle:
    """What :func:`find_cycle` found in a run's final window.

    cyclic: the run ends in a cycle.
    period: the smallest period T (iterations) when cyclic, else None.
    error: when cyclic, the largest position error (u) at T; otherwise the smallest over the
        tried periods of the largest position error (nan when no period was tried).
    reason: "cycle", "contact in the window", "stationary", "no period", "too short".
    """

    cyclic: bool
    period: int | None
    error: float
    reason: str


def _contact_iterations(events) -> np.ndarray:
    """Iterations of the contact events of ``events`` (an EventTable or a list of Events)."""
    if hasattr(events, "kind") and hasattr(events, "iteration"):
        kind = np.asarray(events.kind)
        iteration = np.asarray(events.iteration)
        if kind.ndim == 1:
            return iteration[np.isin(kind, CONTACT_KINDS)]
    return np.array([e.iteration for e in events if e.kind in CONTACT_KINDS], dtype=np.int64)


def find_cycle(
    poses,
    events=(),
    window: int = WINDOW,
    position_tol: float = POSITION_TOL,
    heading_tol: float = HEADING_TOL,
    min_periods: int = MIN_PERIODS,
    min_period: int = MIN_PERIOD,
) -> Cycle:
    """Whether the run with ``poses`` and ``events`` ends in a cycle (MODEL §10, C1).

    poses: (N + 1, 3): x u, y u, heading rad; row n is the pose at iteration n.
    events: the run's events (an EventTable or Events with ``iteration`` and ``kind``); only
        collisions and captures count, as contacts.
    window: the final window, iterations (its poses are rows N − window … N).
    position_tol: u; heading_tol: rad (the heading difference is wrapped to (−π, π]).
    min_periods: the window must cover at least this many periods.
    min_period: the smallest period tried, iterations.
    """
    poses = np.asarray(poses, dtype=np.float64)
    if poses.ndim != 2 or poses.shape[1] != 3:
        raise ValueError(f"poses: expected shape (N + 1, 3), got {poses.shape}")
    if window < 1 or min_periods < 1 or min_period < 1:
        raise ValueError("window, min_periods and min_period must be >= 1")
    if not (position_tol > 0 and heading_tol > 0):
        raise ValueError("position_tol and heading_tol must be > 0")
    n = poses.shape[0] - 1  # iterations
    if n < window:
        return Cycle(False, None, math.nan, "too short")
    first = n - window
    contacts = _contact_iterations(events)
    if np.any(contacts >= first):
        return Cycle(False, None, math.nan, "contact in the window")
    tail = poses[first:]
    xy, heading = tail[:, :2], tail[:, 2]
    if np.all(np.hypot(*(xy - xy[0]).T) <= position_tol):
        return Cycle(False, None, math.nan, "stationary")
    best = math.inf
    for period in range(min_period, window // min_periods + 1):
        distance = np.hypot(*(xy[period:] - xy[:-period]).T).max()
        turn = np.angle(np.exp(1j * (heading[period:] - heading[:-period])))
        best = min(best, float(distance))
        if distance <= position_tol and np.abs(turn).max() <= heading_tol:
            return Cycle(True, period, float(distance), "cycle")
    return Cycle(False, None, best if math.isfinite(best) else math.nan, "no period")
