"""What a reader sees of the brain's state: read-only views of its weights, rates and proud
neurons in the contract's (B, q, l) order, the snapshot and the recorder's rows (MODEL §9).

:class:`BrainReadout` is the part of :class:`~antnav.brain.brain.Brain` that only reads;
the stepping and learning stay in :mod:`antnav.brain.brain`.
"""

from __future__ import annotations

import numpy as np

from antnav.brain.columns import N_COLUMNS
from antnav.brain.snapshot import BrainSnapshot, StepOutputs, build_snapshot, frozen_copy
from antnav.brain.snapshot import write_row as write_snapshot_row

# The pathway axis of the internal arrays: the repulsive pathway (first layer PI, second
# layer RR, contact class repulsive) and the attractive pathway (CI, AR, attractive).
_REPULSIVE_PATH, _ATTRACTIVE_PATH = 0, 1


def _view(name: str, path: int | None, what: str) -> property:
    """A property: the internal array ``name`` at pathway ``path`` (None: it has no pathway
    axis) as a read-only view in the contract's order, (l, B, q) -> (B, q, l) and
    (m, l, B, q) -> (B, q, l, m); None when the array is None (R21's crossed weights)."""

    def get(self) -> np.ndarray | None:
        a = getattr(self, name)
        if a is None:
            return None
        if path is not None:
            a = a[..., path, :, :]
        *neuron_axes, run_axis, column_axis = range(a.ndim)
        return _readonly(a.transpose(run_axis, column_axis, *reversed(neuron_axes)))

    return property(get, doc=f"{what} (a read-only view).")


class BrainReadout:
    """The reading half of :class:`~antnav.brain.brain.Brain` (it sets every array read
    here)."""

    # --- output for logging ----------------------------------------------------------------

    def write_row(self, b: int, scalars: np.ndarray, bars: np.ndarray) -> None:
        """Run ``b``'s snapshot values after the last step, written into preallocated rows.

        scalars: (8,) in :data:`ROW_SCALARS` order; bars: (7, 22) in :data:`ROW_BARS`
        order (assignment casts, e.g. to float32). The same values as :meth:`snapshot`
        without building one: a recorder samples every iteration, and a snapshot's 17
        arrays cost more than the recording of them.
        """
        if self._last is None:
            raise RuntimeError("Brain.write_row: no step yet")
        write_snapshot_row(b, scalars, bars, self._last, self._e, self._row_values())

    def snapshot(self) -> BrainSnapshot:
        """A read-only copy of the state after the last step (contract: docs/ARCHITECTURE.md)."""
        b, q = self.batch, N_COLUMNS
        last = self._last
        if last is None:
            zeros = np.zeros((2, b, q))
            win = np.zeros((2, b, q), dtype=np.int64)
            last = StepOutputs(win, zeros, zeros, np.zeros((b, 2), dtype=bool), self._no_event)
        if self._w2_copies is None or self._w2_copies[0] != self._w2_version:
            rr_copy, ar_copy = frozen_copy(self.rr_weights), frozen_copy(self.ar_weights)
            self._w2_copies = (self._w2_version, rr_copy, ar_copy)
        _, rr_weights, ar_weights = self._w2_copies
        values = self._row_values()
        return build_snapshot(last, self._e, values, rr_weights, ar_weights)

    def _row_values(self) -> tuple:
        """(β, φ, Θ, λ, monotony count), each (B,), for the snapshot and the recorder rows."""
        beta = self._beta[_REPULSIVE_PATH, :, 0]
        return beta, self._phi, self._theta, self._clock.lam, self._monotony_count()

    # --- read-only views in the contract's (B, q, l) order, for tests and analysis ---------

    pi_weights = _view("_w", _REPULSIVE_PATH, "(B, 22, l, 4) PI weights w_j^k")
    ci_weights = _view("_w", _ATTRACTIVE_PATH, "(B, 22, l, 4) CI weights")
    rr_weights = _view("_w2", _REPULSIVE_PATH, "(B, 22, l) RR weights w^RR_k")
    ar_weights = _view("_w2", _ATTRACTIVE_PATH, "(B, 22, l) AR weights w^AR_k")
    rr_ci_weights = _view(
        "_w2x",
        _ATTRACTIVE_PATH,
        "(B, 22, l) RR neuron k's weights from CI column k (R21 'both'; else None)",
    )
    ar_pi_weights = _view(
        "_w2x",
        _REPULSIVE_PATH,
        "(B, 22, l) AR neuron k's weights from PI column k (R21 'both'; else None)",
    )
    pi_potential = _view("_u", _REPULSIVE_PATH, "(B, 22, l) PI activation potentials u_j^k")
    pi_rate = _view("_eta", _REPULSIVE_PATH, "(B, 22, l) PI learning rates η_j")
    ci_rate = _view("_eta", _ATTRACTIVE_PATH, "(B, 22, l) CI learning rates η_j")
    ci_uses = _view("_ci_m", None, "(B, 22, l) CI use counts m_j")
    proud = _view("_proud", _REPULSIVE_PATH, "(B, 22, l) bool, the PI proud sets W^k")

    def state_arrays(self) -> dict[str, np.ndarray]:
        """Every array of the state by name (copies, (B, q, l) order), for health checks.

        Under R21 "both" also ``rr_ci_weights`` and ``ar_pi_weights``.
        """
        names = (
            "pi_weights ci_weights rr_weights ar_weights pi_potential pi_rate ci_rate ci_uses proud"
        ).split()
        if self._both:
            names += ["rr_ci_weights", "ar_pi_weights"]
        state = {name: np.array(getattr(self, name)) for name in names}
        state.update(
            activity=self._e.copy(),
            beta=self._beta[_REPULSIVE_PATH, :, 0].copy(),
            phi=self._phi.copy(),
            theta=self._theta.copy(),
            lam=self._clock.lam.copy(),
            monotony_count=self._monotony_count(),
            innate=self._innate.copy(),
        )
        return state


def _readonly(a: np.ndarray) -> np.ndarray:
    view = a.view()
    view.setflags(write=False)
    return view
