"""Events, the world's facts: collision and capture onsets, target consumption (MODEL R7, R8).

The world reports events; it gives no reward. The brain only sees the contact sensors.
"""

from __future__ import annotations

import dataclasses

import numpy as np

HIDDEN_DEPTH_M = 100.0
"""A consumed target waits this far below the floor: no ray or contact reaches it (MODEL R8)."""


@dataclasses.dataclass(frozen=True)
class Event:
    """One event: ``kind`` is "collision", "capture" (world) or "monotony" (brain).

    ``x``, ``y``: the robot's centre in u when the event was sensed; ``object``: the name of the
    repulsive object touched or the target captured ("" for monotony); ``iteration``: the
    iterations acted before the sensing that found it (MODEL R7).
    """

    iteration: int
    kind: str
    x: float
    y: float
    object: str


#: When a consumed target comes back (MODEL R8, R25): "capture" (today) when another target
#: is captured, a lone target after ``single_return`` iterations; "iterations" after N
#: iterations; "first" whichever of the two comes first.
RETURN_RULES = ("capture", "iterations", "first")
MAX_RETURN_AFTER = 20_000
"""The largest N of the "iterations" and "first" rules (MODEL §11: N ∈ [0, 20 000])."""


class EventBook:
    """Contact episodes and target states of one run (MODEL R7, R8).

    A collision is the first iteration of a contact episode with repulsive objects (any
    number of them; the episode lasts while some repulsive contact does). A capture is contact
    with an active target: the target is consumed at once, so each capture is the onset of
    its contact. A consumed target is out of the world (moved below the floor, so it is
    neither seen nor touched) until it returns by ``rule`` (:data:`RETURN_RULES`):

    - ``"capture"`` (default, MODEL R8): when another target is captured; a lone target
      after ``single_return`` iterations;
    - ``"iterations"``: N = ``after`` iterations after its capture (at the first sensing of
      an iteration ≥ capture + N; N = 0 and 1 both mean the next iteration), whatever else is
      captured, so several targets can be out at once;
    - ``"first"``: whichever of the two comes first (a lone target: after N).

    Its state lives in MjData (``mocap_pos``), per run.
    """

    def __init__(self, data, index, single_return: int, rule: str = "capture", after: int = 0):
        if rule not in RETURN_RULES:
            raise ValueError(f"target return rule must be one of {RETURN_RULES}, got {rule!r}")
        self.data = data
        self.index = index
        self.single_return = single_return
        self.rule = rule
        self.after = after
        self.home = np.array(data.mocap_pos[index.target_mocap], dtype=float)
        self.active = np.ones(len(index.target_mocap), dtype=bool)
        self.consumed_since = np.zeros(len(index.target_mocap), dtype=np.int64)
        """Iteration each consumed target was captured (meaningful where not active)."""
        self.consumed: int = -1
        """The target consumed last while any is out, −1 when all are active."""
        self.consumed_at: int = 0
        self.in_repulsive_contact = False
        self.moved = True
        """A target moved since the Simulation last ran mj_kinematics (it resets this)."""

    def reset(self) -> None:
        """All targets back home and active; no contact episode under way."""
        for k in range(len(self.active)):
            self._show(k)
        self.consumed = -1
        self.in_repulsive_contact = False

    def _show(self, target: int) -> None:
        self.data.mocap_pos[self.index.target_mocap[target]] = self.home[target]
        self.active[target] = True
        self.moved = True

    def _hide(self, target: int) -> None:
        hidden = self.home[target].copy()
        hidden[2] -= HIDDEN_DEPTH_M
        self.data.mocap_pos[self.index.target_mocap[target]] = hidden
        self.active[target] = False
        self.moved = True

    def before_sensing(self, iteration: int) -> None:
        """Bring back the consumed targets whose time has come (MODEL R8)."""
        if self.consumed < 0:
            return
        if self.rule == "capture":
            if len(self.active) == 1 and iteration - self.consumed_at >= self.single_return:
                self._show(self.consumed)
                self.consumed = -1
            return
        for target in np.flatnonzero(~self.active):
            if iteration - self.consumed_since[target] >= self.after:
                self._show(int(target))
        self._update_consumed()

    def _update_consumed(self) -> None:
        out = np.flatnonzero(~self.active)
        if len(out) == 0:
            self.consumed = -1
        else:
            last = int(out[np.argmax(self.consumed_since[out])])
            self.consumed, self.consumed_at = last, int(self.consumed_since[last])

    def update(
        self,
        iteration: int,
        x_u: float,
        y_u: float,
        repulsive_object: int,
        touched_targets: list[int],
    ) -> list[Event]:
        """Events of this iteration's sensing; consumes captured targets (MODEL R7, R8).

        ``repulsive_object``: the nearest repulsive geom in contact, −1 for none;
        ``touched_targets``: targets in contact (only active ones can be touched).
        """
        events: list[Event] = []
        touching = repulsive_object >= 0
        if touching and not self.in_repulsive_contact:
            name = self.index.geom_names[repulsive_object]
            events.append(Event(iteration, "collision", x_u, y_u, name))
        self.in_repulsive_contact = touching
        for target in touched_targets:
            if not self.active[target]:
                continue
            events.append(Event(iteration, "capture", x_u, y_u, self.index.target_names[target]))
            if self.rule == "capture":
                if self.consumed >= 0:
                    self._show(self.consumed)
            elif self.rule == "first":
                for other in np.flatnonzero(~self.active):
                    self._show(int(other))
            self._hide(target)
            self.consumed_since[target] = iteration
            self.consumed = target
            self.consumed_at = iteration
        return events
