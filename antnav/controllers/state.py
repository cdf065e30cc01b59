"""A controller's ``state()``, read as the contract allows it (issue 34).

``state()`` may give a (batch,) or (batch, k) float array, its channels named by the
controller's ``state_names`` (else ``state_0`` ..), or a mapping ``name -> (batch,)``
numbers, its keys the names (as ``events()`` gives its kinds). Both become a (batch, k)
float64 table, k ≤ :data:`MAX_STATE_CHANNELS`, with its k names: what the run's
controller_state.npz keeps and the recording's timeline draws.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from antnav.errors import AntnavError

MAX_STATE_CHANNELS = 16

__all__ = ["MAX_STATE_CHANNELS", "StateError", "read_state", "state_names"]


class StateError(AntnavError, ValueError):
    """``state()`` gave something the contract does not allow; the message says what."""


def state_names(controller, k: int) -> tuple[str, ...]:
    """The names of a controller's k array ``state()`` channels: its ``state_names`` when it
    gives k of them, else ``state_0`` .. ``state_{k-1}`` (the run summary's and the
    recording's)."""
    names = tuple(str(n) for n in (getattr(controller, "state_names", ()) or ()))
    return names if len(names) == k else tuple(f"state_{j}" for j in range(k))


def read_state(controller, state, batch: int) -> tuple[np.ndarray, tuple[str, ...]]:
    """``state`` (what ``controller.state()`` returned for ``batch`` robots) as a (batch, k)
    float64 table and its k channel names; StateError naming the problem otherwise."""
    if isinstance(state, Mapping):
        if not state:
            raise StateError("state() gave an empty mapping; give at least one channel")
        names = tuple(str(name) for name in state)
        columns = [_numbers(value, f"state()[{name!r}]") for name, value in state.items()]
        for name, column in zip(names, columns, strict=True):
            if column.shape != (batch,):
                raise StateError(
                    f"state()[{name!r}] has shape {column.shape}, expected ({batch},): one "
                    "number per robot"
                )
        table = np.stack(columns, axis=1)
    else:
        table = _numbers(state, "state()")
        if table.ndim == 1:
            table = table[:, None]
        if table.ndim != 2 or table.shape[0] != batch:
            raise StateError(
                f"state() has shape {np.shape(state)}, expected ({batch},) or ({batch}, k), "
                f"or a mapping name -> ({batch},)"
            )
        names = state_names(controller, table.shape[1])
    if not 1 <= table.shape[1] <= MAX_STATE_CHANNELS:
        raise StateError(
            f"state() has {table.shape[1]} channels, at most {MAX_STATE_CHANNELS} are kept"
        )
    return table, names


def _numbers(value, what: str) -> np.ndarray:
    try:
        return np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as error:
        raise StateError(f"{what} is not numbers ({type(value).__name__}: {error})") from None
