"""The innate repertoires: contact onsets and the innate turn away from walls (MODEL R19).

While a repulsive contact lasts, the innate repertoire overrides the actuator with
δ = −15° · sign(mean bearing of the contacting positions), the sign chosen at the contact
episode's first iteration and kept until the contact ends. An attractive contact elicits no
override. Every contact onset (per class) is a reinforcement that triggers learning once.
"""

from __future__ import annotations

import numpy as np

from antnav.brain.columns import N_SENSORS

__all__ = ["contact_onsets", "innate_turn"]

# 2i − 66 has the sign of θ_i and is an exact integer, so a symmetric contact gives exactly 0.
_SIDE = 2 * np.arange(N_SENSORS) - (N_SENSORS - 1)
_SIDE.setflags(write=False)


def contact_onsets(present: np.ndarray, previous: np.ndarray) -> np.ndarray:
    """Onsets: a contact of a class present now and not at the previous iteration (R7, R19).

    present, previous: bool arrays of the same shape (per run and class). Returns bool.
    """
    return present & ~previous


def innate_turn(contacts: np.ndarray, proximity: np.ndarray, delta: float) -> np.ndarray:
    """The innate δ in degrees for a repulsive contact episode's first iteration (MODEL R19).

    contacts: (B, 67) repulsive contact flags (0/1); proximity: (B, 67) proximities;
    delta: |δ| of the turn (15°). δ = −delta · sign(mean bearing of the contacting positions)
    (turn away). At mean bearing 0, turn away from the side with more total proximity; when
    that ties too, turn left (+), the actuator's tie-break side. Returns (B,).
    """
    contacts = np.asarray(contacts, dtype=bool)
    side = np.sign((contacts * _SIDE).sum(axis=1))
    left = (proximity * (_SIDE > 0)).sum(axis=1)
    right = (proximity * (_SIDE < 0)).sum(axis=1)
    by_proximity = np.sign(left - right)
    side = np.where(side == 0, by_proximity, side)
    side = np.where(side == 0, -1.0, side)
    return -delta * side
