"""Collecting a suite's saved results: runs whose files are unusable or belong to another
suite are left out with the file and the problem named; a bad suite.json is an error."""

from __future__ import annotations

import json

import numpy as np
import pytest

from antnav.runs.collect import ReportError, collect_suite, read_trajectory
from antnav.runs.layout import run_dir_of
from tests.synthetic import events_at, line_poses, suite_json, table_suite, write_one

COLLISIONS = [3, 4, 5]


@pytest.fixture
def folder(tmp_path):
    return table_suite(tmp_path / "s", "s", "empty", COLLISIONS, COLLISIONS)


def run_dir(folder, system="system1", i=1):
    return run_dir_of(folder, "empty", system, i)


def only_skipped(folder):
    data = collect_suite(folder)
    (skipped,) = data.skipped
    assert skipped.relpath == "empty/system1/run_001"
    assert [r.index for r in data.of("empty", "system1")] == [0, 2]
    assert len(data.of("empty", "system2")) == 3
    return skipped


def test_a_clean_suite_is_collected_whole(folder):
    data = collect_suite(folder)
    assert not data.skipped and not data.missing
    runs = data.of("empty", "system1")
    assert [r.counts["collisions"] for r in runs] == COLLISIONS
    assert [(r.seed, r.start) for r in runs] == [(1, 0), (2, 1), (3, 2)]
    assert runs[0].poses().shape == (201, 3)


def test_an_unknown_event_kind(folder):
    path = run_dir(folder) / "events.csv"
    path.write_text(path.read_text().replace("collision", "teleport", 1))
    skipped = only_skipped(folder)
    assert skipped.file == path and "bad event row" in skipped.problem
    assert str(path) in str(skipped)


def test_a_count_that_is_not_a_number(folder):
    path = run_dir(folder) / "summary.json"
    summary = json.loads(path.read_text())
    summary["collisions"] = "many"
    path.write_text(json.dumps(summary))
    skipped = only_skipped(folder)
    assert skipped.file == path and "collisions" in skipped.problem and "'many'" in skipped.problem


def test_a_count_that_disagrees_with_the_events(folder):
    path = run_dir(folder) / "summary.json"
    summary = json.loads(path.read_text())
    summary["captures"] = 11
    path.write_text(json.dumps(summary))
    assert "events.csv has 10 capture events" in only_skipped(folder).problem


def test_a_truncated_trajectory(folder):
    path = run_dir(folder) / "trajectory.npz"
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])
    skipped = only_skipped(folder)
    assert skipped.file == path and "cannot read the poses" in skipped.problem
    with pytest.raises(ValueError, match=r"trajectory\.npz"):
        read_trajectory(run_dir(folder))


def test_a_trajectory_of_the_wrong_length(folder):
    buffer = run_dir(folder) / "trajectory.npz"
    np.savez_compressed(buffer, poses=line_poses(50))
    assert "shape (51, 3), expected (201, 3)" in only_skipped(folder).problem


def test_a_run_of_another_suite(folder):
    # other iterations: same seed and start, but 50 iterations instead of the suite's 200
    suite = json.loads((folder / "suite.json").read_text())
    write_one(folder, suite, "system1", 1, events_at(), line_poses(50), iterations=50)
    skipped = only_skipped(folder)
    assert skipped.file.name == "summary.json"
    assert "iterations is 50, the suite's suite.json says 200" in skipped.problem


def test_a_run_with_another_seed(folder):
    suite = json.loads((folder / "suite.json").read_text())
    write_one(folder, suite, "system1", 1, events_at(), line_poses(200), seed=99)
    assert "seed is 99" in only_skipped(folder).problem


def test_missing_runs_are_listed(folder):
    (run_dir(folder, "system2", 2) / "summary.json").unlink()
    data = collect_suite(folder)
    assert data.missing == ["empty/system2/run_002"] and not data.skipped


@pytest.mark.parametrize(
    "text, problem",
    [
        ("{not json", "cannot read"),
        ("[1, 2]", "expected a JSON object"),
        (json.dumps({**suite_json("x", "empty", ("system1",), 2, 10), "runs": "two"}), "runs"),
        (json.dumps({**suite_json("x", "empty", ("system1",), 2, 10), "seeds": [1]}), "seeds"),
        (json.dumps({"name": "x"}), "world_labels: missing"),
    ],
)
def test_a_bad_suite_json_is_an_error_naming_it(tmp_path, text, problem):
    (tmp_path / "suite.json").write_text(text)
    with pytest.raises(ReportError, match=problem) as error:
        collect_suite(tmp_path)
    assert str(tmp_path / "suite.json") in str(error.value)


@pytest.mark.slow
def test_a_hand_written_run_lacking_summary_keys_is_named_not_planned(folder, capsys):
    """A run folder written by another program with a summary.json lacking keys is not a
    run planned and not done: the file and the missing keys are named, and `antnav
    report` exits 1 (docs/RUN_FOLDER.md)."""
    from antnav.cli import main

    path = run_dir(folder) / "summary.json"
    summary = json.loads(path.read_text())
    for key in ("drive", "wall_seconds"):
        del summary[key]
    path.write_text(json.dumps(summary))
    skipped = only_skipped(folder)
    assert skipped.file == path
    assert (
        skipped.problem
        == f"{path}: missing keys drive, wall_seconds (every run's summary has them)"
    )
    assert not collect_suite(folder).missing
    capsys.readouterr()
    assert main(["report", str(folder)]) == 1
    err = capsys.readouterr().err
    assert "1 runs skipped" in err and f"{path}: missing keys drive, wall_seconds" in err


@pytest.mark.parametrize(
    "damage, file, problem",
    [
        (lambda r: (r / "summary.json").write_text("{cut"), "summary.json", "cannot read"),
        (lambda r: (r / "summary.json").write_text("[1]"), "summary.json", "a JSON object"),
        (lambda r: (r / "events.csv").unlink(), "events.csv", "missing"),
        (lambda r: (r / "trajectory.npz").unlink(), "trajectory.npz", "missing"),
    ],
)
def test_a_summary_beside_unusable_files_is_named(folder, damage, file, problem):
    damage(run_dir(folder))
    skipped = only_skipped(folder)
    assert skipped.file == run_dir(folder) / file
    assert skipped.problem.startswith(f"{run_dir(folder) / file}: ") and problem in skipped.problem


def test_a_run_folder_without_a_summary_is_planned_not_done(folder):
    # what a killed writer leaves: the data files, no summary.json (written last)
    (run_dir(folder) / "summary.json").unlink()
    data = collect_suite(folder)
    assert data.missing == ["empty/system1/run_001"] and not data.skipped
