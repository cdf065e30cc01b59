"""Controllers: what steers the robot, the paper's Systems 0-2 and anyone's (issue 34).

The contract (docs/ARCHITECTURE.md, README "Your own controller"). A *factory*::

    factory(batch: int, seeds: Sequence[int], **params) -> controller

returns an object stepping ``batch`` robots in lockstep, row b the run of seed
``seeds[b]``. Its members:

- ``step(observation) -> delta`` (required). ``observation`` maps each of
  :data:`OBSERVATION_KEYS` to a (batch, 67) float array, read-only, rewritten by the
  world every iteration (copy what you keep): ``proximity`` p_i = max(0, 1 - d_i/R) in
  [0, 1]; ``colour`` the hit object's colour code c_i (0 nothing within R; targets
  ≈ 0.318, repulsive objects ≈ 0.717 in the shipped worlds, MODEL R4); ``contact_repulsive``
  and ``contact_attractive`` 0/1 touch flags. Column i is the sensor at bearing
  θ_i = -90° + i·180°/66 from the heading, positive to the left. ``delta`` is (batch,)
  floats: the turn this iteration in degrees, positive left; the world clips it to ±15°
  (MODEL R1, δ_max) and the robot moves forward at its fixed speed.
- ``events()`` (optional): after each step, a mapping ``kind -> (batch,) bool`` of the
  rows where an event of that kind happened this step (a plain identifier; System 1's
  monotony event is ``"monotony"``). Each becomes an event at the robot's sensed pose in
  events.csv and a count ``counts.<kind>`` in summary.json.
- ``state()`` (optional): a (batch,) or (batch, k) float array, k ≤ 16, its channels named
  by ``state_names`` (optional), or a mapping ``name -> (batch,)`` numbers
  (:mod:`~antnav.controllers.state`), sampled every ``record_every`` iterations for the
  recording's timeline and the run's controller_state.npz.

A controller that draws random numbers keeps one generator per row, seeded from that
row's seed (e.g. ``numpy.random.default_rng(numpy.random.SeedSequence([seed, stream]))``),
so a run gives the same result alone and packed beside other runs.

This package is numpy only, like the brain (the import contracts in pyproject.toml): it
holds the contract's names and the built-in :mod:`~antnav.controllers.braitenberg`; loading a
user's factory by reference is the runs layer's (:mod:`antnav.runs.controllers`).
"""

from __future__ import annotations

from antnav.controllers.state import MAX_STATE_CHANNELS, StateError, read_state, state_names

OBSERVATION_KEYS = ("proximity", "colour", "contact_repulsive", "contact_attractive")
"""The observation's keys (equal to antnav.world.vocabulary.OBSERVATION_KEYS)."""

N_SENSORS = 67
DELTA_MAX_DEG = 15.0
"""The world clips every δ to ±15° (MODEL R1)."""

__all__ = [
    "DELTA_MAX_DEG",
    "MAX_STATE_CHANNELS",
    "N_SENSORS",
    "OBSERVATION_KEYS",
    "StateError",
    "read_state",
    "state_names",
]
