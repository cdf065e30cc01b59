"""A run's files: written atomically, summary last, and read back exactly."""

from __future__ import annotations

import json

import numpy as np
import pytest

from antnav import atomic
from antnav.runs.results import is_done, read_events, read_poses, read_summary, write_run


def test_written_run_reads_back_exactly(tmp_path, events, make_result):
    result = make_result(events)
    write_run(tmp_path, result, extra={"run_index": 4})
    summary = read_summary(tmp_path)
    assert (summary["collisions"], summary["captures"], summary["monotonies"]) == (2, 1, 1)
    assert summary["seed"] == 3 and summary["start"] == 1 and summary["iterations"] == 10
    assert summary["run_index"] == 4 and summary["overrides"] == {"eta_r": 0.5}
    assert summary["config"] == {"phi": 0.5, "proud_neurons": True}
    # 10 iterations x 2 runs in 1.5 s
    assert summary["robot_iterations_per_second"] == pytest.approx(20 / 1.5)
    table = read_events(tmp_path / "events.csv")
    assert table.iteration.tolist() == [2, 4, 7, 9]
    assert table.kind.tolist() == ["collision", "capture", "monotony", "collision"]
    # floats round-trip bit for bit, including 1/3 and a denormal-ish tiny value
    assert table.x[1] == 1 / 3 and table.y[2] == 1e-17
    assert table.object.tolist() == ["wall_north", "target_0", "", "wall_east"]
    np.testing.assert_array_equal(read_poses(tmp_path), result.poses)
    assert is_done(tmp_path)


def test_trajectory_file_loads_without_pickle(tmp_path, events, make_result):
    write_run(tmp_path, make_result(events))
    with np.load(tmp_path / "trajectory.npz", allow_pickle=False) as data:
        assert data["poses"].shape == (11, 3) and data["poses"].dtype == np.float64


def test_same_result_gives_identical_bytes(tmp_path, events, make_result):
    write_run(tmp_path / "a", make_result(events))
    write_run(tmp_path / "b", make_result(events))
    for name in ("events.csv", "trajectory.npz", "summary.json"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes()


def test_crash_before_summary_leaves_a_run_not_done(tmp_path, events, monkeypatch, make_result):
    real = atomic.atomic_write_bytes

    def dying(path, data):
        if path.name == "summary.json":
            raise KeyboardInterrupt  # killed between the data files and the summary
        real(path, data)

    monkeypatch.setattr(atomic, "atomic_write_bytes", dying)
    with pytest.raises(KeyboardInterrupt):
        write_run(tmp_path, make_result(events))
    assert (tmp_path / "events.csv").exists()
    assert not is_done(tmp_path)


def test_failed_run_writes_its_error_and_is_not_done(tmp_path, events, make_result):
    write_run(tmp_path, make_result(events))
    write_run(tmp_path, make_result(events, error="iteration 5 (act): ValueError: NaN"))
    assert not is_done(tmp_path)
    assert "NaN" in (tmp_path / "error.txt").read_text()


@pytest.mark.parametrize(
    "content",
    ["", "{not json", json.dumps({"world": "empty"}), json.dumps([1, 2])],
)
def test_partial_or_foreign_summary_is_not_done(tmp_path, events, content, make_result):
    write_run(tmp_path, make_result(events))
    (tmp_path / "summary.json").write_text(content)
    assert not is_done(tmp_path)


def test_malformed_events_file_names_file_and_line(tmp_path):
    path = tmp_path / "events.csv"
    # a controller's own kind is any identifier (collect checks it against the run's counts);
    # a kind that is not one, or a row of the wrong length, is malformed
    path.write_text("iteration,kind,x,y,object\n3,collision,0.0,1.0,wall\n4,blew up!,0,0,x\n")
    with pytest.raises(ValueError, match=r"events\.csv:3"):
        read_events(path)
    path.write_text("iteration,kind,x,y,object\n3,collision,0.0,1.0\n")
    with pytest.raises(ValueError, match=r"events\.csv:2"):
        read_events(path)


def test_empty_events_file_reads_as_no_events(tmp_path, make_result):
    write_run(tmp_path, make_result([]))
    table = read_events(tmp_path / "events.csv")
    assert len(table) == 0 and table.iteration.dtype == np.int64


def test_a_csv_cell_of_a_numpy_float_is_its_number():
    """numpy 2's repr of a numpy float is "np.float64(0.25)": a cell must read back as the
    same number (0.25 is exact in binary), a NaN as empty, other values as str."""
    import numpy as np

    from antnav.runs.results import csv_value

    assert csv_value(np.float64(0.25)) == "0.25" and float(csv_value(np.float64(0.1))) == 0.1
    assert csv_value(np.float64("nan")) == "" and csv_value(None) == ""
    assert csv_value(0.1) == "0.1" and csv_value(3) == "3" and csv_value("a") == "a"
