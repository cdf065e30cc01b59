"""The constants of B lockstep runs: one :class:`BrainConfig` per run, as scalars or arrays.

A lockstep batch may hold runs whose constants differ (a study's trials, a sensitivity
design's samples): each numeric constant of MODEL §2–8 is then an array over the batch axis
where a batch of equals has one scalar. What chooses a code path or an array shape stays
batch-wide (:data:`BATCH_WIDE`: the §8 switches, the §11 readings R21–R24, l and the
actuator's number of first-layer neurons, MODEL R18).

Bit-identity: a run's arithmetic gives the same floats whether its constant is a scalar or an
element of an array, because every use is elementwise (numpy's binary operators on float64,
comparisons, ``np.where``, ``np.clip``); a scalar constant is a Python float or int, which
numpy (NEP 50) takes at float64 / int64 like the array's element. No constant enters a
reduction or a power.
"""

from __future__ import annotations

import dataclasses
import types
from collections.abc import Sequence
from typing import Any

import numpy as np

from antnav.brain.config import BrainConfig, ConfigError

__all__ = ["BATCH_WIDE", "Constants", "actuator_size", "lockstep_key"]


def _batch_wide_fields() -> tuple[str, ...]:
    names = []
    for fld in dataclasses.fields(BrainConfig):
        if fld.type in ("bool", bool) or "choices" in fld.metadata:
            names.append(fld.name)
    return (*names, "n_neurons")


BATCH_WIDE: tuple[str, ...] = _batch_wide_fields()
"""BrainConfig fields every run of a lockstep batch shares: the switches of MODEL §8, the
readings of §11 (R21–R24) and l (array shapes). The actuator's grid size 2·round(δ_max)+1
(MODEL R18) is shared too: see :func:`actuator_size`."""


def actuator_size(config: BrainConfig) -> int:
    """Number of the actuator's first-layer neurons, 2·max(1, round(δ_max)) + 1 (MODEL R18)."""
    return 2 * max(1, round(config.delta_max)) + 1


def lockstep_key(config: BrainConfig) -> tuple:
    """What runs must share, of their brain config, to be stepped in one lockstep batch."""
    return (*((name, getattr(config, name)) for name in BATCH_WIDE), actuator_size(config))


class Constants:
    """The constants of B runs (MODEL §2–8), one :class:`BrainConfig` per run.

    ``first``: run 0's config, whose batch-wide fields (:data:`BATCH_WIDE`) every run shares
    (else :class:`ConfigError` naming the field). ``varying``: the names of the numeric fields
    that differ between runs; each is an array (B,) (float64, or int64 for an int field) in
    :meth:`at`'s views, every other field the scalar of ``first``.
    """

    def __init__(self, configs: Sequence[BrainConfig]):
        configs = list(configs)
        if not configs:
            raise ConfigError("configs: need at least one BrainConfig (one per run)", key="config")
        for i, c in enumerate(configs):
            if not isinstance(c, BrainConfig):
                raise ConfigError(
                    f"configs[{i}] must be a BrainConfig, got {type(c).__name__}", key="config"
                )
        first = configs[0]
        key = lockstep_key(first)
        for i, c in enumerate(configs):
            if lockstep_key(c) != key:
                name = next(
                    (n for n in BATCH_WIDE if getattr(c, n) != getattr(first, n)), "delta_max"
                )
                raise ConfigError(
                    f"configs[{i}].{name} = {getattr(c, name)!r} differs from configs[0]'s "
                    f"{getattr(first, name)!r}; runs of one lockstep batch share the switches, "
                    "the readings R21-R24, n_neurons and the actuator's grid (round(delta_max))",
                    key=name,
                )
        self.first = first
        self.batch = len(configs)
        self._arrays: dict[str, np.ndarray] = {}
        for fld in dataclasses.fields(BrainConfig):
            if fld.name in BATCH_WIDE:
                continue
            values = [getattr(c, fld.name) for c in configs]
            if any(repr(v) != repr(values[0]) for v in values):  # -0.0 is not 0.0
                dtype = np.int64 if fld.type in ("int", int) else np.float64
                array = np.array(values, dtype=dtype)
                array.setflags(write=False)
                self._arrays[fld.name] = array
        self.varying = tuple(self._arrays)
        self._scalars = {
            f.name: getattr(first, f.name)
            for f in dataclasses.fields(BrainConfig)
            if f.name not in self._arrays
        }
        self._views: dict[int, Any] = {}

    def values(self, name: str) -> Any:
        """Field ``name``: its scalar when every run shares it, else the (B,) array."""
        return self._arrays[name] if name in self._arrays else self._scalars[name]

    def per_run(self, name: str) -> np.ndarray:
        """Field ``name`` as a (B,) array, whether or not it varies."""
        if name in self._arrays:
            return self._arrays[name]
        return np.full(self.batch, self._scalars[name])

    def at(self, index=None, trailing: int = 0):
        """The constants of the runs ``index`` (None: all), for elementwise use.

        Returns ``first`` itself when nothing varies (the path of a batch of equals); else a
        namespace with every field, the varying ones as ``array[index]`` with ``trailing``
        extra axes of length 1, so they broadcast against (runs, *trailing axes*) arrays.
        """
        if not self._arrays:
            return self.first
        if index is None and trailing in self._views:
            return self._views[trailing]
        view = dict(self._scalars)
        for name, array in self._arrays.items():
            a = array if index is None else array[index]
            view[name] = a.reshape(a.shape + (1,) * trailing)
        namespace = types.SimpleNamespace(**view)
        if index is None:
            self._views[trailing] = namespace
        return namespace
