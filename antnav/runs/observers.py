"""State observers: what a batch keeps of its controller's state beside each run (issues 33, 34).

An observer follows a lockstep batch (:func:`antnav.runs.batch.run_batch`)::

    begin(specs, world_spec, controller)   # before the first iteration
    iteration(n, sims, obs, deltas, controller, events)   # after the step, before acting
    end(results)                           # the RunResults, before they are returned

``controller`` is the batch's Brain for Systems 0-2, else the user's controller object.
The recorder (antnav.recording.Recorder) is one; the two below fill a run's state summary:
the brain's (brain_state.npz, :mod:`antnav.runs.brain_state`) and a controller's
``state()`` samples (controller_state.npz).
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from antnav.atomic import atomic_write_bytes
from antnav.runs.brain_state import BrainStateLog
from antnav.runs.controllers import ControllerFailed, batch_label, state_channels

__all__ = [
    "CONTROLLER_STATE",
    "STATE_EVERY",
    "BrainStateObserver",
    "ControllerStateObserver",
    "read_controller_state",
    "write_controller_state",
]

CONTROLLER_STATE = "controller_state.npz"
STATE_EVERY = 100
"""Iterations between a controller's ``state()`` samples in its run summary."""


class BrainStateObserver:
    """The brain's state summary of every run (RunResult.brain_state)."""

    def __init__(self, iterations: int):
        self.iterations = iterations
        self.log = None

    def begin(self, specs, world_spec, brain) -> None:
        self.log = BrainStateLog(brain, self.iterations)

    def iteration(self, n, sims, obs, deltas, brain, events) -> None:
        if n % self.log.every == 0:
            self.log.sample(n, deltas)

    def end(self, results) -> None:
        for b, result in enumerate(results):
            result.brain_state = self.log.of_run(b)


class ControllerStateObserver:
    """A controller's ``state()`` every ``every`` iterations (RunResult.controller_state:
    ``iteration`` (S,) int32 and ``state`` (S, k) float32, with ``names`` its channels)."""

    def __init__(self, iterations: int, every: int = STATE_EVERY):
        self.every = int(every)
        self.rows = -(-iterations // self.every)
        self.samples: list[np.ndarray] = []
        self.at: list[int] = []
        self.names: tuple[str, ...] = ()
        self.specs = ()

    def begin(self, specs, world_spec, controller) -> None:
        self.specs = list(specs)

    def iteration(self, n, sims, obs, deltas, controller, events) -> None:
        if n % self.every:
            return
        table, names = state_channels(self.specs, controller, len(self.specs))
        if self.names and names != self.names:
            raise ControllerFailed(
                f"{batch_label(self.specs)}: state() at iteration {n} gave channels "
                f"{list(names)}, not {list(self.names)} as before; keep the same channels"
            )
        self.samples.append(table)
        self.at.append(n)
        self.names = names

    def end(self, results) -> None:
        at = np.asarray(self.at, dtype=np.int32)
        k = len(self.names)
        stack = np.stack(self.samples) if self.samples else np.zeros((0, len(results), k))
        for b, result in enumerate(results):
            result.controller_state = {
                "iteration": at.copy(),
                "state": stack[:, b, :].astype(np.float32),
                "names": np.asarray(self.names, dtype=str),
            }


def write_controller_state(run_dir: Path, state: dict) -> Path:
    """Write one run's controller_state.npz (compressed, atomically)."""
    buffer = io.BytesIO()
    np.savez_compressed(buffer, **{k: np.asarray(v) for k, v in state.items()})
    path = Path(run_dir) / CONTROLLER_STATE
    atomic_write_bytes(path, buffer.getvalue())
    return path


def read_controller_state(run_dir: Path) -> dict | None:
    """A run's controller_state.npz, or None when it has none."""
    path = Path(run_dir) / CONTROLLER_STATE
    if not path.is_file():
        return None
    with np.load(path, allow_pickle=False) as data:
        return {key: data[key] for key in data.files}
