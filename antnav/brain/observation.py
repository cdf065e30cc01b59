"""What the brain reads of the world each iteration, and its checks (MODEL §1, R3–R5).

The brain never imports the world: :data:`OBSERVATION_KEYS` is the brain's own list of the
observables it reads, and a test checks it equals the world's.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from antnav.brain.columns import N_SENSORS
from antnav.errors import AntnavError

__all__ = ["OBSERVATION_KEYS", "ObservationError", "load"]

OBSERVATION_KEYS = ("proximity", "colour", "contact_repulsive", "contact_attractive")
"""The world's observable names the brain reads, each (B, 67) (MODEL §1, R3–R5)."""

_ONE_BITS = np.array(1.0).view(np.uint64)


class ObservationError(AntnavError, ValueError):
    """An observation has a missing key, a wrong shape, NaN or a value outside [0, 1]."""


def load(observation: Mapping[str, np.ndarray], buf: np.ndarray) -> np.ndarray:
    """Copy ``observation`` into ``buf`` (4, B, 67) in :data:`OBSERVATION_KEYS` order.

    Each value must be (B, 67) (or (67,) when B = 1), real, in [0, 1], the contact flags
    0 or 1; otherwise ObservationError names the key (and the run and position of a bad
    value). Returns ``buf``.
    """
    batch = buf.shape[1]
    want_shape = buf.shape[1:]
    for i, key in enumerate(OBSERVATION_KEYS):
        try:
            a = observation[key]
        except (KeyError, TypeError, IndexError):
            raise ObservationError(
                f"observation needs the key {key!r} (a mapping with {OBSERVATION_KEYS}), "
                f"got {type(observation).__name__}"
            ) from None
        if np.iscomplexobj(a):
            # numpy would drop the imaginary part with only a warning.
            raise ObservationError(f"observation[{key!r}] is complex, expected real numbers")
        shape = a.shape if isinstance(a, np.ndarray) else np.shape(a)
        if shape != want_shape and not (batch == 1 and shape == (N_SENSORS,)):
            want = f"{want_shape}" + (f" or ({N_SENSORS},)" if batch == 1 else "")
            raise ObservationError(f"observation[{key!r}] has shape {shape}, expected {want}")
        try:
            buf[i] = a
        except (TypeError, ValueError) as err:
            raise ObservationError(f"observation[{key!r}] is not numeric: {err}") from None
    # One pass: the uint64 patterns of 0.0 … 1.0 are exactly those <= the pattern of 1.0
    # (negatives, NaN and values above 1 have larger ones). −0.0 has a large pattern too,
    # so a failure is confirmed by comparing values (NaN fails both comparisons).
    if np.maximum.reduce(buf.view(np.uint64), axis=None) > _ONE_BITS and not (
        np.minimum.reduce(buf, axis=None) >= 0.0 and np.maximum.reduce(buf, axis=None) <= 1.0
    ):
        _bad_values(buf, lambda v: ~((v >= 0.0) & (v <= 1.0)), "outside [0, 1] or NaN")
    contacts = buf[2:]
    # Values in [0, 1] sum to the number of non-zeros only if every non-zero is a 1.
    if np.count_nonzero(contacts) != np.add.reduce(contacts, axis=None):
        _bad_values(buf, lambda v: (v != 0.0) & (v != 1.0), "not a 0/1 contact flag", 2)
    return buf


def _bad_values(buf: np.ndarray, is_bad, what: str, first: int = 0) -> None:
    for i in range(first, len(OBSERVATION_KEYS)):
        where = np.argwhere(is_bad(buf[i]))
        if len(where):
            run, pos = where[0]
            raise ObservationError(
                f"observation[{OBSERVATION_KEYS[i]!r}] run {run} position {pos} = "
                f"{float(buf[i, run, pos])!r}: {what}"
            )
    raise AssertionError("unreachable: a bad value was detected but not found")
