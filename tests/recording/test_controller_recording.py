"""A run steered by a user's controller (no brain), recorded and read back (issue 34)."""

from __future__ import annotations

import textwrap

import pytest
import rerun as rr

from antnav.cli import main
from antnav.recording import Recorder
from antnav.recording import entities as ent
from antnav.recording.readback import read_properties, read_recording
from antnav.runs.batch import run_batch
from antnav.runs.controllers import controller_ref, resolve_reference
from antnav.runs.spec import RunSpec

ITERATIONS = 120
TICK_EVERY = 25  # the controller's own event, on its steps 25, 50, ... (1-based)

# A controller whose state and events are known by hand: it counts its steps, turns left
# by 2° per step, and fires "tick" on every 25th step.
TICKER = f"""
import numpy as np

class Ticker:
    state_names = ("steps", "seed")

    def __init__(self, seeds):
        self.seeds = np.asarray(seeds, dtype=float)
        self.steps = 0

    def step(self, observation):
        self.steps += 1
        return np.full(len(self.seeds), 2.0)

    def events(self):
        return {{"tick": np.full(len(self.seeds), self.steps % {TICK_EVERY} == 0)}}

    def state(self):
        return np.column_stack([np.full(len(self.seeds), float(self.steps)), self.seeds])

def make(batch, seeds):
    return Ticker(seeds)
"""

BRAIN_ENTITIES = (
    ent.BRAIN_PARAMETERS,
    ent.MONOTONY,
    ent.LEARNING,
    ent.BRAIN_SUMMARY,
    *ent.COLUMN_BARS.values(),
    *ent.WEIGHTS.values(),
)


@pytest.fixture(scope="module")
def ticker(tmp_path_factory):
    folder = tmp_path_factory.mktemp("ticker")
    (folder / "ticker.py").write_text(textwrap.dedent(TICKER))
    return controller_ref(resolve_reference("ticker.py:make", folder))


@pytest.fixture(scope="module")
def recorded(ticker, tmp_path_factory):
    path = tmp_path_factory.mktemp("recorded") / "run.rrd"
    specs = [
        RunSpec("empty", "ticker", "kinematic", seed, 0, ITERATIONS, controller=ticker)
        for seed in (5, 6)
    ]
    rr.set_strict_mode(True)
    results = run_batch(specs, observer=Recorder(path=path, run_index=1, flush_every=32))
    return path, results


def test_no_brain_panels_but_the_world_rays_events_and_state(recorded):
    path, _ = recorded
    back = read_recording(path)
    for entity in (ent.ROBOT, ent.RAYS, ent.TRAJECTORY, ent.DELTA, ent.EVENT_COUNTS):
        assert entity in back, entity
    for entity in (ent.CONTROLLER_STATE, ent.count_entity("tick"), ent.EVENT_LOG):
        assert entity in back, entity
    assert ent.event_mark_entity("tick") in back
    assert not [e for e in BRAIN_ENTITIES if e in back]


def test_the_state_channels_are_on_the_timeline_at_every_iteration(recorded):
    path, _ = recorded
    state = read_recording(path)[ent.CONTROLLER_STATE]
    assert state.times.tolist() == list(range(ITERATIONS))
    # Sampled after step n (0-based): n + 1 steps; run_index 1 is the run of seed 6.
    assert state.scalars(0).tolist() == [float(n + 1) for n in range(ITERATIONS)]
    assert set(state.scalars(1).tolist()) == {6.0}
    assert state.static["SeriesLines:names"] == ["steps", "seed"]


def test_the_controllers_own_events_are_counted_and_logged(recorded):
    path, results = recorded
    back = read_recording(path)
    ticks = ITERATIONS // TICK_EVERY  # steps 25, 50, 75, 100: 4
    assert results[1].counts["tick"] == ticks
    assert back[ent.count_entity("tick")].scalars(0)[-1] == ticks
    assert back[ent.event_mark_entity("tick")].times.tolist() == [24, 49, 74, 99]
    texts = [row[0] for row in back[ent.EVENT_LOG].columns["TextLog:text"]]
    assert sum(t.startswith("tick event at") for t in texts) == ticks
    # the world's kinds only in the counts' entity: collisions, captures (no monotony)
    counts = back[ent.EVENT_COUNTS]
    assert counts.static["SeriesLines:names"] == ["collisions", "captures"]
    assert counts.scalars(0)[-1] == results[1].counts["collisions"]
    assert counts.scalars(1)[-1] == results[1].counts["captures"]


def test_the_recording_names_the_controller(recorded, ticker):
    path, _ = recorded
    props = read_properties(path)
    assert props["run"]["system"] == "ticker"
    assert props["run"]["controller"] == ticker.reference
    assert props["summary"]["tick"] == ITERATIONS // TICK_EVERY


def test_the_blueprint_has_the_controllers_state_and_no_network(recorded):
    from rerun.chunk import RrdReader

    path, _ = recorded
    reader = RrdReader(path)
    (blueprint,) = reader.blueprints()
    names = set()
    for chunk in reader.stream(store=blueprint).to_chunks():
        batch = chunk.to_record_batch()
        if "ViewBlueprint:display_name" in batch.schema.names:
            names.update(n[0] for n in batch.column("ViewBlueprint:display_name").to_pylist())
    assert {"World now", "Events (cumulative)", "Controller state", "Event log"} <= names
    assert not names & {"β, φ, Θ", "PI winner i^k", "RR weights"}


def test_antnav_run_records_the_example_controller(tmp_path, monkeypatch):
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    monkeypatch.chdir(root)
    out = tmp_path / "run"
    args = ["run", "--controller", "examples/steer_away.py:make", "--iterations", "40"]
    assert main([*args, "--seed", "2", "--out", str(out), "--record"]) == 0
    back = read_recording(out / "run.rrd")
    assert back[ent.CONTROLLER_STATE].times.tolist() == list(range(40))
    assert back[ent.CONTROLLER_STATE].static["SeriesLines:names"] == ["state_0"]
    assert read_properties(out / "run.rrd")["run"]["system"] == "steer_away"


def test_named_state_channels_are_the_recordings_series(tmp_path):
    (tmp_path / "moody.py").write_text(
        textwrap.dedent(
            """
            import numpy as np
            class Moody:
                def __init__(self, batch): self.batch, self.steps = batch, 0
                def step(self, observation):
                    self.steps += 1
                    return np.zeros(self.batch)
                def state(self):
                    steps = np.full(self.batch, self.steps)
                    return {"calm": np.ones(self.batch), "steps": steps}
            def make(batch, seeds): return Moody(batch)
            """
        )
    )
    ref = controller_ref(resolve_reference("moody.py:make", tmp_path))
    path = tmp_path / "run.rrd"
    spec = RunSpec("empty", "moody", "kinematic", 3, 0, 20, controller=ref)
    run_batch([spec], observer=Recorder(path=path, run_index=0, flush_every=8))
    state = read_recording(path)[ent.CONTROLLER_STATE]
    assert state.static["SeriesLines:names"] == ["calm", "steps"]
    assert state.scalars(1).tolist() == [float(n + 1) for n in range(20)]
