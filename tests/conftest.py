"""Shared helpers for the runs layer's tests: hand-made events and results."""

from __future__ import annotations

import numpy as np
import pytest

from antnav.runs.spec import RunResult, RunSpec, count_events
from antnav.world import Event


def _make_result(events, iterations=10, seed=3, start=1, error=None) -> RunResult:
    spec = RunSpec("empty", "system1", "kinematic", seed, start, iterations, {"eta_r": 0.5})
    n = iterations + 1
    poses = np.column_stack([np.linspace(0, 1, n), np.linspace(0, -2, n), np.zeros(n)])
    return RunResult(
        spec=spec,
        events=list(events),
        poses=poses,
        counts=count_events(events),
        wall_seconds=1.5,
        config={"phi": 0.5, "proud_neurons": True},
        batch_size=2,
        error=error,
    )


@pytest.fixture
def events():
    return [
        Event(2, "collision", 0.1, -0.2, "wall_north"),
        Event(4, "capture", 1 / 3, 2.0, "target_0"),
        Event(7, "monotony", -5.5, 1e-17, ""),
        Event(9, "collision", 3.0, 4.0, "wall_east"),
    ]


@pytest.fixture
def make_result():
    """Build a hand-made RunResult from a list of events."""
    return _make_result


@pytest.fixture
def fake_event():
    """The world's Event class, to build hand-made event lists."""
    return Event
