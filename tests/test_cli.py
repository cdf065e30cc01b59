"""The antnav command line end to end, on tiny runs."""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from antnav.cli import build_parser, main, parse_set

ROOT = Path(__file__).resolve().parents[1]
TIMING = ("wall_seconds", "robot_iterations_per_second")


def antnav(*args, cwd=None):
    """Run the installed console script's code in a fresh interpreter."""
    return subprocess.run(
        [sys.executable, "-m", "antnav.cli", *map(str, args)],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=300,
    )


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("run") / "a"
    code = main(
        [
            "run",
            "--world",
            "empty",
            "--system",
            "system1",
            "--iterations",
            "400",
            "--seed",
            "4",
            "--start",
            "2",
            "--set",
            "lambda0=150",
            "--out",
            str(out),
        ]
    )
    assert code == 0
    return out


def test_run_writes_the_files_described(run_dir):
    for name in (
        "summary.json",
        "events.csv",
        "trajectory.npz",
        "trajectory.png",
        "learning.png",
        "world.json",
    ):
        assert (run_dir / name).is_file(), name
    summary = json.loads((run_dir / "summary.json").read_text())
    for key in (
        "world",
        "system",
        "drive",
        "seed",
        "start",
        "iterations",
        "collisions",
        "captures",
        "monotonies",
        "wall_seconds",
        "config",
    ):
        assert key in summary
    assert (summary["world"], summary["system"], summary["drive"]) == (
        "empty",
        "system1",
        "kinematic",
    )
    assert (summary["seed"], summary["start"], summary["iterations"]) == (4, 2, 400)
    assert summary["config"]["brain"]["lambda0"] == 150.0
    assert summary["overrides"] == {"lambda0": 150}
    assert summary["config"]["world"]["sensor_range"] == 8.0
    with (run_dir / "events.csv").open() as handle:
        header, *rows = list(csv.reader(handle))
    assert header == ["iteration", "kind", "x", "y", "object"]
    kinds = [row[1] for row in rows]
    assert len(rows) == summary["collisions"] + summary["captures"] + summary["monotonies"]
    assert summary["collisions"] == kinds.count("collision")
    assert summary["captures"] == kinds.count("capture")
    assert summary["monotonies"] == kinds.count("monotony")
    with np.load(run_dir / "trajectory.npz", allow_pickle=False) as data:
        assert data["poses"].shape == (401, 3)


def test_same_seed_gives_identical_files(run_dir, tmp_path):
    out = tmp_path / "b"
    assert (
        main(
            [
                "run",
                "--system",
                "system1",
                "--iterations",
                "400",
                "--seed",
                "4",
                "--start",
                "2",
                "--set",
                "lambda0=150",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    for name in ("events.csv", "trajectory.npz"):
        assert (out / name).read_bytes() == (run_dir / name).read_bytes()
    a = json.loads((run_dir / "summary.json").read_text())
    b = json.loads((out / "summary.json").read_text())
    for key in TIMING:
        a.pop(key), b.pop(key)
    assert a == b


def test_report_of_a_run_redraws_its_figures(run_dir, capsys):
    (run_dir / "trajectory.png").unlink()
    assert main(["report", str(run_dir)]) == 0
    assert (run_dir / "trajectory.png").is_file()


def test_smoke_suite_then_report(tmp_path):
    out = tmp_path / "smoke"
    done = antnav(
        "suite", ROOT / "tasks" / "smoke.toml", "--out", out, "--workers", "2", "--no-report"
    )
    assert done.returncode == 0, done.stderr
    assert "9 runs done" in done.stdout
    assert not (out / "report.md").exists()
    report = antnav("report", out)
    assert report.returncode == 0, report.stderr
    text = (out / "report.md").read_text()
    assert "| system0 | 3 |" in text and "Mann–Whitney U" in text
    with (out / "table.csv").open() as handle:
        rows = list(csv.DictReader(handle))
    extra = {"collisions_last_third", "collisions_after_last_monotony"}
    assert {r["metric"] for r in rows} - extra == {"collisions", "captures", "monotonies"}
    rows = [r for r in rows if r["metric"] not in extra]
    assert {(r["system"], r["metric"]) for r in rows} == {
        (s, m)
        for s in ("system0", "system1", "system2")
        for m in ("collisions", "captures", "monotonies")
    }
    for row in rows:  # the table's means are the runs' means
        summaries = [
            json.loads(p.read_text())
            for p in (out / "empty" / row["system"]).glob("run_*/summary.json")
        ]
        assert float(row["mean"]) == pytest.approx(np.mean([s[row["metric"]] for s in summaries]))
    figures = sorted(p.name for p in (out / "figures").glob("*.png"))
    assert "empty_mean_curves.png" in figures
    assert "empty_system2_run000_trajectory.png" in figures
    assert "empty_system2_run000_learning.png" in figures


SUITE = """world = "empty"
systems = ["system1"]
runs = 2
iterations = 10
"""


@pytest.mark.parametrize(
    ("change", "key"),
    [
        ("colour = 3", "colour"),
        ('runs = "two"', "runs"),
        ('world = "atlantis"', "world"),
        ('systems = ["system5"]', "systems[0]"),
        ("runs = 0", "runs"),
        ("iterations = -5", "iterations"),
    ],
)
def test_bad_suite_exits_2_naming_file_and_key_and_writes_nothing(tmp_path, capsys, change, key):
    name = change.split("=")[0].strip()
    lines = [line for line in SUITE.splitlines() if line.split("=")[0].strip() != name]
    path = tmp_path / "bad.toml"
    path.write_text("\n".join([*lines, change]) + "\n")
    out = tmp_path / "out"
    assert main(["suite", str(path), "--out", str(out)]) == 2
    error = capsys.readouterr().err
    assert f"{path}: {key}: " in error
    assert len(error.strip().splitlines()) == 1
    assert not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.toml"]


def test_bad_flags_exit_2_with_a_message(tmp_path, capsys):
    out = tmp_path / "x"
    assert (
        main(["run", "--iterations", "5", "--seed", "1", "--set", "nope=1", "--out", str(out)]) == 2
    )
    assert "--set nope: unknown brain config key" in capsys.readouterr().err
    assert (
        main(["run", "--iterations", "5", "--seed", "1", "--world", "atlantis", "--out", str(out)])
        == 2
    )
    assert "--world 'atlantis'" in capsys.readouterr().err
    assert main(["run", "--iterations", "5", "--seed", "1", "--start", "9", "--out", str(out)]) == 2
    assert "--start 9" in capsys.readouterr().err
    assert main(["report", str(tmp_path)]) == 2
    assert not out.exists()
    with pytest.raises(SystemExit) as caught:
        main(["run", "--iterations", "0", "--seed", "1"])
    assert caught.value.code == 2


def test_set_values_are_read_as_toml():
    assert parse_set(["phi=0.4", "proud_neurons=false", "delta_t=12", "name=abc"]) == {
        "phi": 0.4,
        "proud_neurons": False,
        "delta_t": 12,
        "name": "abc",
    }


def test_every_flag_is_documented_in_help():
    parser = build_parser()
    commands = parser._subparsers._group_actions[0].choices
    assert set(commands) >= {"demo", "run", "suite", "report", "view"}
    for name, sub in commands.items():
        text = sub.format_help()
        for action in sub._actions:
            for flag in action.option_strings:
                assert flag in text, (name, flag)
            if action.option_strings and action.help is None:
                pytest.fail(f"antnav {name} {action.option_strings[0]} has no help")
    run_help = commands["run"].format_help()
    for flag in (
        "--world",
        "--system",
        "--iterations",
        "--seed",
        "--drive",
        "--start",
        "--set",
        "--out",
        "--record",
    ):
        assert flag in run_help
    suite_help = commands["suite"].format_help()
    for flag in ("--workers", "--backend", "--address", "--resume"):
        assert flag in suite_help


def test_failed_runs_exit_1_listing_them(tmp_path, capsys, monkeypatch):
    import antnav.world

    real = antnav.world.Simulation

    class Broken(real):
        def sense_world(self):  # a robot's part of a sense, in a batch (WorldBatch)
            if self.iteration == 5:
                raise RuntimeError("sensor unplugged")
            return super().sense_world()

    monkeypatch.setattr(
        antnav.world,
        "Simulation",
        lambda spec, drive, start, config: (Broken if start == 0 else real)(
            spec, drive=drive, start=start, config=config
        ),
    )
    path = tmp_path / "s.toml"
    path.write_text(SUITE)
    out = tmp_path / "out"
    assert main(["suite", str(path), "--out", str(out), "--workers", "1"]) == 1
    error = capsys.readouterr().err
    assert "1 runs failed" in error
    assert "empty/system1/run_000: RuntimeError: sensor unplugged" in error
    assert (out / "empty/system1/run_001/summary.json").is_file()
    assert (out / "report.md").is_file()  # the finished run is still reported


def test_world_set_changes_the_world(tmp_path):
    out = tmp_path / "slow"
    assert (
        main(
            [
                "run",
                "--iterations",
                "30",
                "--seed",
                "1",
                "--world-set",
                "speed=0.14",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    with np.load(out / "trajectory.npz", allow_pickle=False) as data:
        poses = data["poses"]
    steps = np.hypot(*np.diff(poses[:, :2], axis=0).T)
    assert np.median(steps) == pytest.approx(0.14)  # half the paper's v = 0.28 u
    summary = json.loads((out / "summary.json").read_text())
    assert summary["world_config"] == {"speed": 0.14}
    assert summary["config"]["world"]["speed"] == 0.14


def test_bad_world_set_exits_2(tmp_path, capsys):
    out = tmp_path / "x"
    assert (
        main(
            [
                "run",
                "--iterations",
                "5",
                "--seed",
                "1",
                "--world-set",
                "gravity=0",
                "--out",
                str(out),
            ]
        )
        == 2
    )
    assert "--world-set gravity: unknown world config key" in capsys.readouterr().err
    assert not out.exists()
