"""antnav.cli.common: the default folder of ``antnav run`` (issue 35: consecutive README
examples overwrote each other's files silently)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from antnav.cli import main
from antnav.cli.common import default_run_dir
from antnav.runs import RunSpec

BASE = RunSpec("empty", "system2", "kinematic", 1, 0, 5000)


def _with(**changes) -> RunSpec:
    return RunSpec(**{**BASE.__dict__, **changes})


def test_the_plain_run_has_the_documented_name():
    assert default_run_dir(BASE, "empty") == Path("logs/run-empty-system2-seed1-i5000")
    risky = _with(world="risky", system="system1", seed=3, start=2, drive="dynamic")
    assert default_run_dir(risky, "risky") == Path(
        "logs/run-risky-system1-seed3-i5000-start2-dynamic"
    )


def test_every_flag_that_changes_the_run_changes_the_folder():
    variants = {
        "plain": default_run_dir(BASE, "empty"),
        "iterations": default_run_dir(_with(iterations=20000), "empty"),
        "drive": default_run_dir(_with(drive="dynamic"), "empty"),
        "start": default_run_dir(_with(start=1), "empty"),
        "set": default_run_dir(_with(overrides={"phi_hat": 0.3}), "empty"),
        "set other value": default_run_dir(_with(overrides={"phi_hat": 0.4}), "empty"),
        "world-set": default_run_dir(_with(world_config={"sensor_range": 6}), "empty"),
        "world-param": default_run_dir(_with(world_params={"arena_side": 60}), "empty"),
        "from": default_run_dir(BASE, "empty", "tasks/table1_calibrated.toml"),
    }
    assert len(set(variants.values())) == len(variants), variants
    # the same values give the same folder, whatever the order they were given in
    two = {"phi_hat": 0.3, "eta_r": 0.5}
    assert default_run_dir(_with(overrides=two), "empty") == default_run_dir(
        _with(overrides=dict(reversed(two.items()))), "empty"
    )
    # --from names the suite by its file's stem, a name or a path alike
    assert default_run_dir(BASE, "empty", "table1_calibrated") == variants["from"]
    assert variants["from"].name.endswith("-from-table1_calibrated")


@pytest.mark.slow
def test_consecutive_runs_without_out_keep_each_others_files(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    common = ["run", "--iterations", "40", "--seed", "1"]
    assert main(common) == 0
    # the files it lists are the files it wrote, the brain-state summary among them
    printed = capsys.readouterr().out
    folder = Path("logs/run-empty-system2-seed1-i40")
    written = {p.name for p in folder.iterdir()}
    listed = {Path(line.strip()).name for line in printed.splitlines() if str(folder) in line}
    assert "brain_state.npz" in listed
    assert listed == written
    assert main([*common, "--drive", "dynamic"]) == 0
    assert main([*common, "--set", "phi_hat=0.3"]) == 0
    folders = sorted((tmp_path / "logs").iterdir())
    assert len(folders) == 3, folders
    seen = {}
    for folder in folders:
        summary = json.loads((folder / "summary.json").read_text())
        seen[folder.name] = (summary["drive"], summary["overrides"])
    assert seen["run-empty-system2-seed1-i40"] == ("kinematic", {})
    assert seen["run-empty-system2-seed1-i40-dynamic"] == ("dynamic", {})
    assert ("kinematic", {"phi_hat": 0.3}) in seen.values()
