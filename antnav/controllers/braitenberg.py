"""A Braitenberg vehicle: the reference controller that learns nothing (issue 34).

Hard-wired steering from the 67-position sensor fan (numpy only):

- **crossed inhibition from repulsive objects**: proximity to repulsive objects on one
  side turns the robot to the other side (a wall on the left turns it right);
- **uncrossed excitation toward targets**: proximity to a target on one side turns the
  robot toward that side;
- **front-wall turn**: when a repulsive object ahead is close, a full turn away from the
  side more crowded at the turn's first step (left on a tie), *held* until nothing is close
  ahead: re-choosing the side every step makes the vehicle wiggle ±15° against a wall or
  in a corner forever, its moves blocked (the first vehicle did so in every run of the
  baseline, docs/REPRODUCTION.md; MODEL R19 holds the innate turn for the same reason);
- **bumper reflex**: while a repulsive contact lasts (the touch flags), a full turn away
  from the side touched at the contact's first step (left on a tie), held until the contact
  ends, as MODEL R19's innate repertoire does for Systems 0-2: a wall touched where no ray
  sees it (a thin wall's end beside the robot, a pocket whose two sides balance the crossed
  inhibition) otherwise blocks every move forever (revision 2 stood still so in 99 % of its
  runs at the risky world's defaults);
- **motor wobble**: seeded Gaussian noise per row, from
  ``numpy.random.SeedSequence([seed, stream])``, so two runs from one start pose differ
  (without it run i would equal run i + 3) and a row draws the same alone or packed.

A ray is a target's when its colour code is within ``colour_tolerance`` of
``target_colour`` and repulsive otherwise (any non-zero code): the shipped worlds' targets
are yellow (c ≈ 0.318) and their repulsive objects blue (c ≈ 0.717, MODEL R4).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from antnav.controllers import N_SENSORS

__all__ = ["REVISION", "Braitenberg", "vehicle"]

#: The vehicle's revision, part of its runs' key (antnav.runs.spec.ControllerRef.key_dict):
#: raised whenever what it does changes, so no cached run of one revision is read as
#: another's. 1: the front turn re-chose its side every step; 2: held it; 3: the bumper
#: reflex (docs/REPRODUCTION.md, the Braitenberg baseline).
REVISION = 3

_BEARINGS_DEG = -90.0 + np.arange(N_SENSORS) * (180.0 / (N_SENSORS - 1))
_LEFT = _BEARINGS_DEG > 0.0
_RIGHT = _BEARINGS_DEG < 0.0
_PER_SIDE = float(_LEFT.sum())


def _row_sum(values: np.ndarray) -> np.ndarray:
    """Each row's sum, added in column order: the same bits whatever the batch size (a
    (B, n).sum(axis=1) may add in another order for another B)."""
    return np.cumsum(values, axis=1)[:, -1]


class Braitenberg:
    """The vehicle, stepping ``len(seeds)`` rows; see :func:`braitenberg` for the params."""

    state_names = ("repulsive_balance", "target_balance", "wobble_deg")

    def __init__(
        self,
        seeds: Sequence[int],
        *,
        avoid_gain_deg: float = 60.0,
        seek_gain_deg: float = 40.0,
        front_half_angle_deg: float = 20.0,
        front_threshold: float = 0.6,
        front_turn_deg: float = 15.0,
        wobble_deg: float = 3.0,
        target_colour: float = 0.3176,
        colour_tolerance: float = 0.05,
        stream: int = 0,
    ):
        values = {
            "avoid_gain_deg": avoid_gain_deg,
            "seek_gain_deg": seek_gain_deg,
            "front_half_angle_deg": front_half_angle_deg,
            "front_threshold": front_threshold,
            "front_turn_deg": front_turn_deg,
            "wobble_deg": wobble_deg,
            "target_colour": target_colour,
            "colour_tolerance": colour_tolerance,
        }
        for name, value in values.items():
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise ValueError(f"braitenberg {name}: expected a number, got {value!r}")
            if not np.isfinite(value) or value < 0:
                raise ValueError(f"braitenberg {name}: must be a finite number >= 0, got {value}")
        if isinstance(stream, bool) or not isinstance(stream, int) or stream < 0:
            raise ValueError(f"braitenberg stream: expected an integer >= 0, got {stream!r}")
        self.batch = len(seeds)
        self.avoid_gain = float(avoid_gain_deg)
        self.seek_gain = float(seek_gain_deg)
        self.front = np.abs(_BEARINGS_DEG) <= float(front_half_angle_deg)
        self.front_threshold = float(front_threshold)
        self.front_turn = float(front_turn_deg)
        self.wobble = float(wobble_deg)
        self.target_colour = float(target_colour)
        self.tolerance = float(colour_tolerance)
        # One generator per row: a row's draws depend on its seed only (not on its batch).
        self._rngs = [
            np.random.default_rng(np.random.SeedSequence([int(seed), int(stream)]))
            for seed in seeds
        ]
        self._state = np.zeros((self.batch, 3))
        self._turning = np.zeros(self.batch, dtype=bool)
        self._turn_began = np.zeros(self.batch, dtype=bool)
        self._side = np.ones(self.batch)  # the held front turn's sign (+1 left)
        self._touching = np.zeros(self.batch, dtype=bool)
        self._bump_side = np.ones(self.batch)  # the held bumper turn's sign (+1 left)

    def step(self, observation) -> np.ndarray:
        """δ per row in degrees, positive left (the world clips it to ±15°)."""
        proximity = observation["proximity"]
        colour = observation["colour"]
        target = np.abs(colour - self.target_colour) <= self.tolerance
        repulsive = (colour > 0.0) & ~target
        p_rep = np.where(repulsive, proximity, 0.0)
        p_tgt = np.where(target, proximity, 0.0)
        # Mean proximity per side, in [0, 1]: left minus right.
        rep_balance = (_row_sum(p_rep[:, _LEFT]) - _row_sum(p_rep[:, _RIGHT])) / _PER_SIDE
        tgt_balance = (_row_sum(p_tgt[:, _LEFT]) - _row_sum(p_tgt[:, _RIGHT])) / _PER_SIDE
        delta = self.seek_gain * tgt_balance - self.avoid_gain * rep_balance
        ahead = p_rep[:, self.front].max(axis=1) >= self.front_threshold
        self._turn_began = ahead & ~self._turning
        self._turning = ahead
        # the side is chosen at the turn's first step and held while it lasts
        away = np.where(rep_balance > 0.0, -1.0, 1.0)  # crowded left: turn right
        self._side = np.where(self._turn_began, away, self._side)
        delta = np.where(ahead, self._side * self.front_turn, delta)
        # the bumper reflex overrides both while a repulsive contact lasts (MODEL R19's rule)
        touch = observation["contact_repulsive"] > 0.0
        touching = touch.any(axis=1)
        began = touching & ~self._touching
        if began.any():
            side = _row_sum(np.where(touch, _BEARINGS_DEG, 0.0)) / np.maximum(touch.sum(1), 1)
            tie = _row_sum(p_rep[:, _LEFT]) >= _row_sum(p_rep[:, _RIGHT])
            away = np.where(side > 0.0, -1.0, np.where(side < 0.0, 1.0, np.where(tie, -1.0, 1.0)))
            self._bump_side = np.where(began, away, self._bump_side)
        self._touching = touching
        delta = np.where(touching, self._bump_side * self.front_turn, delta)
        wobble = np.array([rng.standard_normal() for rng in self._rngs]) * self.wobble
        delta = delta + wobble
        self._state[:, 0] = rep_balance
        self._state[:, 1] = tgt_balance
        self._state[:, 2] = wobble
        return delta

    def events(self) -> dict[str, np.ndarray]:
        """``front_turn``: the rows whose front-wall turn began this step."""
        return {"front_turn": self._turn_began}

    def state(self) -> np.ndarray:
        """(batch, 3): the repulsive and target balances (mean proximity left minus right,
        in [-1, 1]) and this step's wobble (degrees)."""
        return self._state


def vehicle(batch: int, seeds: Sequence[int], **params) -> Braitenberg:
    """The Braitenberg vehicle's factory (the controller contract, antnav.controllers),
    built in as ``braitenberg``.

    Params (all optional; a suite's ``[controllers.NAME] params`` or ``--controller-set``):

    - ``avoid_gain_deg`` (degrees, default 60): turn away per unit of repulsive balance,
      the mean repulsive proximity on the left minus the right (crossed inhibition);
    - ``seek_gain_deg`` (degrees, default 40): turn toward per unit of target balance
      (uncrossed excitation);
    - ``front_half_angle_deg`` (degrees, default 20): the front sector, |bearing| ≤ it;
    - ``front_threshold`` (proximity, 0..1, default 0.6): a repulsive ray in the front
      sector at least this close starts the front-wall turn;
    - ``front_turn_deg`` (degrees, default 15): that turn, away from the side more crowded
      at its first step, held while it lasts;
    - ``wobble_deg`` (degrees, default 3): standard deviation of the per-step motor wobble;
    - ``target_colour`` (colour code, default 0.3176: yellow) and ``colour_tolerance``
      (default 0.05): which rays see a target;
    - ``stream`` (integer, default 0): the wobble's stream beside the run's seed.
    """
    if len(seeds) != batch:
        raise ValueError(f"braitenberg: {len(seeds)} seeds for a batch of {batch}")
    return Braitenberg(seeds, **params)
