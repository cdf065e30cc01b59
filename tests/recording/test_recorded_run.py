"""Real short runs (MuJoCo world, numpy brain) recorded and read back."""

from __future__ import annotations

import math

import numpy as np
import pytest
import rerun as rr

from antnav.recording import Recorder, RecordingError
from antnav.recording import entities as ent
from antnav.recording.readback import read_recording
from antnav.runs import RunSpec, run_batch

ITERATIONS = 400


def _specs(batch=2, iterations=ITERATIONS):
    return [
        RunSpec("empty", "system2", "kinematic", seed, seed % 3, iterations, {})
        for seed in range(batch)
    ]


@pytest.fixture(scope="module")
def unrecorded():
    return run_batch(_specs())


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    path = tmp_path_factory.mktemp("recorded") / "run.rrd"
    rr.set_strict_mode(True)
    results = run_batch(_specs(), observer=Recorder(path=path, run_index=1, flush_every=128))
    return path, results


def test_the_recording_holds_the_expected_entities(recorded):
    path, _ = recorded
    back = read_recording(path)
    for entity in (
        ent.WORLD,
        ent.TARGETS,
        ent.ROBOT,
        ent.HEADING,
        ent.RAYS,
        ent.TRAJECTORY,
        ent.EVENT_COUNTS,
        ent.BRAIN_PARAMETERS,
        ent.MONOTONY,
        ent.LEARNING,
        ent.DELTA,
        *ent.COLUMN_BARS.values(),
        *ent.WEIGHTS.values(),
    ):
        assert entity in back, entity
    walls = [e for e in back if e.startswith(ent.OBSTACLES + "/")]
    assert walls  # the empty world's four walls, as static outlines
    assert all(back[w].static for w in walls)


def test_one_sample_per_iteration_and_the_counts_of_the_run(recorded):
    path, results = recorded
    back = read_recording(path, components={"Scalars:scalars", "Points2D:positions"})
    assert back[ent.ROBOT].times.tolist() == list(range(ITERATIONS))
    counts = results[1].counts
    assert back[ent.EVENT_COUNTS].scalars(0)[-1] == counts["collisions"]
    assert back[ent.EVENT_COUNTS].scalars(1)[-1] == counts["captures"]
    assert back[ent.EVENT_COUNTS].scalars(2)[-1] == counts["monotonies"]
    assert counts["collisions"] + counts["captures"] > 0  # the run did something to count


def test_the_recorded_path_is_the_runs_trajectory(recorded):
    path, results = recorded
    back = read_recording(path, components={"Points2D:positions"})
    recorded_xy = np.array([row[0] for row in back[ent.ROBOT].columns["Points2D:positions"]])
    poses = results[1].poses  # (iterations + 1, 3): the pose sensed at each iteration
    assert np.allclose(recorded_xy, poses[:ITERATIONS, :2], atol=1e-4)  # float32 in the file


def test_event_marks_sit_where_the_events_happened(recorded):
    path, results = recorded
    back = read_recording(path, components={"Points2D:positions"})
    collisions = [e for e in results[1].events if e.kind == "collision"]
    if not collisions:
        pytest.skip("no collision in this short run")
    marks = back[ent.event_mark_entity("collision")]
    assert marks.times.tolist() == [e.iteration for e in collisions]
    first = marks.columns["Points2D:positions"][0][0]
    assert first == pytest.approx([collisions[0].x, collisions[0].y], abs=1e-4)


def test_recording_does_not_change_the_runs(recorded, unrecorded):
    _, results = recorded
    for with_rec, without in zip(results, unrecorded, strict=True):
        assert with_rec.counts == without.counts
        assert np.array_equal(with_rec.poses, without.poses)


def test_thinned_recording_samples_every_nth_iteration(tmp_path):
    path = tmp_path / "thin.rrd"
    (result,) = run_batch(_specs(batch=1, iterations=300), observer=Recorder(path=path, every=7))
    back = read_recording(path, components={"Scalars:scalars"})
    assert back[ent.ROBOT].times.tolist() == list(range(0, 300, 7))
    assert len(back[ent.ROBOT].times) == math.ceil(300 / 7)
    assert back[ent.EVENT_COUNTS].scalars(0)[-1] == result.counts["collisions"]


def test_a_failing_recording_fails_the_batch(tmp_path, monkeypatch):
    path = tmp_path / "run.rrd"
    recorder = Recorder(path=path, flush_every=50)
    real = rr.RecordingStream.send_columns

    def disk_full_after_a_while(self, entity, *args, **kwargs):
        if entity == ent.ROBOT and recorder._samples.times[0] >= 100:
            raise RuntimeError("Failed to write: No space left on device (os error 28)")
        return real(self, entity, *args, **kwargs)

    monkeypatch.setattr(rr.RecordingStream, "send_columns", disk_full_after_a_while)
    with pytest.raises(RecordingError, match="No space left"):
        run_batch(_specs(batch=1, iterations=300), observer=recorder)


def test_the_brain_state_summary_is_in_the_recording(recorded):
    path, results = recorded
    back = read_recording(path, components={"Scalars:scalars"})
    state = results[1].brain_state
    summary = back[ent.BRAIN_SUMMARY]
    assert summary.times.tolist() == state["iteration"].tolist()  # every δ_T iterations
    assert summary.scalars(0).tolist() == state["psi"].astype(float).tolist()
    assert summary.scalars(2).tolist() == state["case"].astype(float).tolist()
