"""The φ test's driver and analysis (tasks/phi/, pre-registered in results/phi/RULE.md)."""

from __future__ import annotations

import csv

import pytest

from antnav.runs.identity import run_key
from antnav.runs.suite import load_suite
from scripts import ROOT
from scripts.phi import analyse, run_blocks


def test_blocks_cover_the_seeds_once_and_keep_the_starts():
    blocks = run_blocks.blocks()
    sizes = [runs for _, _, runs in blocks]
    assert sizes == [24, 24, 24, 24, 4]
    seeds = [seed + i for _, seed, runs in blocks for i in range(runs)]
    assert seeds == list(range(9801, 9901))
    # a block starting at a multiple of 3 gives its run j the start j mod 3 = global i mod 3
    assert all((seed - 9801) % 3 == 0 for _, seed, _ in blocks)


def test_a_block_plans_the_arms_own_runs(tmp_path):
    script = run_blocks
    path = script.block_suite("C", 4, 9897, 4, tmp_path)
    whole = load_suite(ROOT / "tasks/phi/phi_C.toml").planned_runs()
    part = load_suite(path).planned_runs()
    assert [run_key(r.spec) for r in part] == [run_key(r.spec) for r in whole[96:]]
    assert [(r.spec.seed, r.spec.start) for r in part] == [
        (9897, 0),
        (9898, 1),
        (9899, 2),
        (9900, 0),
    ]


@pytest.mark.slow
def test_runs_then_analysis_end_to_end(tmp_path, monkeypatch):
    monkeypatch.setenv("MUJOCO_GL", "egl")
    out = tmp_path / "phi"
    code = run_blocks.main(
        ["--out", str(out), "--seeds", "3", "--iterations", "1500", "--workers", "1"]
    )
    assert code == 0
    ledger = (out / "ledger.jsonl").read_text().splitlines()
    assert len(ledger) == 4  # one block, four arms
    assert analyse.main([str(out), "--out", str(tmp_path / "r")]) == 0
    text = (tmp_path / "r" / "phi.md").read_text()
    assert "Seeds finished in all four arms: 3" in text and "## Decision: H is **" in text
    with (tmp_path / "r" / "phi.csv").open() as stream:
        rows = list(csv.DictReader(stream))
    assert [r["comparison"] for r in rows] == ["B / C", "A / C", "A / D", "A / B", "C / D"]
    for row in rows:
        parts = int(row["second_less"]) + int(row["first_less"]) + int(row["ties"])
        assert parts == int(row["pairs"]) == 3
    with (tmp_path / "r" / "runs.csv").open() as stream:
        runs = list(csv.DictReader(stream))
    assert sorted({r["arm"] for r in runs}) == ["A", "B", "C", "D"] and len(runs) == 12
    # the B / C row's means are the runs' own
    b = [int(r["collisions"]) for r in runs if r["arm"] == "B"]
    assert float(rows[0]["mean_x"]) == sum(b) / 3
