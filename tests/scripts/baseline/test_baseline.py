"""The Braitenberg baseline's scripts (tasks/baseline/, issue 34 item 5)."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest

from antnav.runs.suite import load_suite
from scripts import ROOT
from scripts.baseline import analyse, run_suites, standing_still


def test_the_suites_plan_three_systems_on_their_own_seeds():
    """60 seed-paired runs per system, seeds 10001-10060 (start i mod 3), and the joint
    suites carry the joint values (System 2's δ_T = 3 only in the joint ones)."""
    for name in run_suites.SUITES:
        runs = load_suite(ROOT / "tasks/baseline" / f"{name}.toml").planned_runs()
        by_system = {}
        for run in runs:
            by_system.setdefault(run.spec.system, []).append((run.spec.seed, run.spec.start))
        assert set(by_system) == {"system1", "system2", "braitenberg"}
        expected = [(10001 + i, i % 3) for i in range(60)]
        assert all(sorted(v) == expected for v in by_system.values())
        s2 = next(r.spec for r in runs if r.spec.system == "system2")
        assert (s2.overrides.get("delta_t") == 3) == ("joint" in name)


def test_pairs_their_ratio_and_holm_by_hand(tmp_path):
    """Four seed pairs: system1 collides 10, 20, 30, 40; system2 5, 10, 15, 20 (ratio of
    means 2, every pair's second lower); braitenberg 10, 20, 30, 40 (equal to system1:
    ratio 1, no pair lower, untestable p). 6 tests, Holm across them."""
    script = analyse
    counts = {
        "system1": [10, 20, 30, 40],
        "system2": [5, 10, 15, 20],
        "braitenberg": [10, 20, 30, 40],
    }
    path = tmp_path / "runs.csv"
    with path.open("w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["system", "seed", "start", "collisions", "captures"])
        for system, values in counts.items():
            for i, value in enumerate(values):
                writer.writerow([system, 10001 + i, i % 3, value, 7])
    rows = script.suite_rows("s", script.read_runs(path))
    assert len(rows) == 6
    found = {(r[1], r[2], r[3]): r for r in rows}
    s1_s2 = found["collisions", "system1", "system2"]
    assert s1_s2[4] == 4 and s1_s2[7] == pytest.approx(2.0) and s1_s2[13] == 4
    # exact two-sided signed-rank p of 4 positive differences: 2 / 2^4
    assert s1_s2[14] == pytest.approx(2 / 16)
    s1_br = found["collisions", "system1", "braitenberg"]
    assert s1_br[7] == pytest.approx(1.0) and s1_br[13] == 0
    assert all(not r[16] for r in rows)  # nothing at 0.01 with 4 pairs
    # collisions per capture: mean 25 over 7 for system1, 12.5 over 7 for system2
    costs = script.per_capture(script.read_runs(path))
    assert costs["system1"][0] == pytest.approx(25 / 7)
    assert costs["system2"][0] == pytest.approx(12.5 / 7)
    assert costs["system1"][1] <= 25 / 7 <= costs["system1"][2]


def test_standing_still_counts_the_blocked_iterations(tmp_path):
    """A run of 10 iterations that moves 3 times, then is blocked from its collision at
    iteration 3 on: 7 of 10 steps still, all 7 after the first collision."""
    script = standing_still
    run = tmp_path / "suite" / "risky" / "braitenberg" / "run_000"
    run.mkdir(parents=True)
    xy = [[0, 0], [1, 0], [2, 0], [3, 0]] + [[3, 0]] * 7
    poses = np.array([[x, y, 0.0] for x, y in xy], dtype=float)
    np.savez(run / "trajectory.npz", poses=poses)
    (run / "events.csv").write_text("iteration,kind,x,y,object\n3,collision,3.0,0.0,wall\n")
    (run / "summary.json").write_text(
        json.dumps({"seed": 5, "start": 2, "collisions": 1, "captures": 0})
    )
    row = script.run_row("suite", run)
    assert row[:7] == ("suite", 0, 5, 2, 1, 0, 3)
    assert row[7] == 7 and row[8] == pytest.approx(0.7) and row[9] == pytest.approx(1.0)


def test_the_committed_baseline_tables_follow_from_the_committed_runs(tmp_path):
    """results/baseline/baseline.md and .csv are what analyse.py writes from the committed
    runs.csv files: re-derived here byte for byte."""
    import shutil

    results = ROOT / "results" / "baseline"
    for name in analyse.SUITES:
        (tmp_path / name).mkdir()
        shutil.copy(results / name / "runs.csv", tmp_path / name / "runs.csv")
    assert analyse.main(["--results", str(tmp_path)]) == 0
    for file in ("baseline.md", "baseline.csv"):
        assert (tmp_path / file).read_text() == (results / file).read_text(), file
