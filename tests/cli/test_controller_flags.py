"""`antnav run --controller` and the README's example suite beside system2 (issue 34)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from antnav.cli import main

ROOT = Path(__file__).resolve().parents[2]


def test_the_example_controller_runs_with_its_params_and_is_named(tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)
    out = tmp_path / "run"
    code = main(
        [
            "run",
            "--controller",
            "examples/steer_away.py:make",
            "--controller-set",
            "gain=20",
            "--iterations",
            "60",
            "--seed",
            "3",
            "--out",
            str(out),
        ]
    )
    assert code == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["system"] == "steer_away"
    assert summary["controller"]["params"] == {"gain": 20}
    assert summary["controller"]["reference"] == f"{ROOT / 'examples/steer_away.py'}:make"
    assert (out / "controller_state.npz").is_file() and (out / "trajectory.png").is_file()


def test_a_bad_controller_exits_2_naming_it_and_writes_nothing(tmp_path, capsys):
    (tmp_path / "bad.py").write_text("def make(batch, seeds):\n    return object()\n")
    out = tmp_path / "out"
    code = main(
        [
            "run",
            "--controller",
            f"{tmp_path / 'bad.py'}:make",
            "--iterations",
            "10",
            "--seed",
            "4",
            "--out",
            str(out),
        ]
    )
    assert code == 2
    err = capsys.readouterr().err
    assert "controller 'bad'" in err and "seeds [4]" in err and "no step(observation)" in err
    assert not out.exists()


@pytest.mark.slow  # 3.6 CPU-s: a suite and its report, bench/bench_tests.py
def test_the_example_suite_runs_beside_system2_and_reports(tmp_path):
    out = tmp_path / "suite"
    code = main(
        [
            "suite",
            str(ROOT / "examples/steer_away.toml"),
            "--out",
            str(out),
            "--workers",
            "1",
            "--no-progress",
        ]
    )
    assert code == 0
    report = (out / "report.md").read_text()
    assert "| steer_away | 3 |" in report and "| system2 | 3 |" in report
    assert "system2 / steer_away" in report


@pytest.mark.slow  # 2.0 CPU-s: a suite and three runs, bench/bench_tests.py
def test_one_run_of_a_suites_own_controller_is_that_suites_run(tmp_path, capsys):
    suite_file = tmp_path / "mine.toml"
    suite_file.write_text(
        (ROOT / "examples/steer_away.toml")
        .read_text()
        .replace("runs = 3", "runs = 2")
        .replace("iterations = 2000", "iterations = 60")
        .replace('"steer_away.py:make"', f'"{ROOT / "examples/steer_away.py"}:make"')
    )
    suite_out, one = tmp_path / "suite", tmp_path / "one"
    assert main(["suite", str(suite_file), "--out", str(suite_out), "--workers", "1"]) == 0
    run_args = ["run", "--from", str(suite_file), "--system", "steer_away", "--seed", "2"]
    assert main([*run_args, "--start", "1", "--out", str(one)]) == 0
    # run 1 of the suite: seed 1 + 1, start 1 mod 3, the suite's factory and params
    theirs = suite_out / "empty" / "steer_away" / "run_001"
    not_compared = ("wall_seconds", "robot_iterations_per_second", "batch_size", "provenance")
    not_compared += ("batch_id", "run_index", "suite")  # where a suite's run sits in it
    summary, suites = (json.loads((d / "summary.json").read_text()) for d in (one, theirs))
    assert {k: v for k, v in summary.items() if k not in not_compared} == {
        k: v for k, v in suites.items() if k not in not_compared
    }
    for name in ("events.csv", "trajectory.npz", "controller_state.npz"):
        assert (one / name).read_bytes() == (theirs / name).read_bytes(), name
    assert summary["controller"]["params"] == {"gain": 30.0, "wobble": 2.0}
    tuned = tmp_path / "tuned"
    assert main([*run_args, "--controller-set", "gain=5", "--out", str(tuned)]) == 0
    params = json.loads((tuned / "summary.json").read_text())["controller"]["params"]
    assert params == {"gain": 5, "wobble": 2.0}  # --controller-set over the suite's params
    capsys.readouterr()
    assert main(["run", "--system", "steer_away", "--seed", "2", "--iterations", "5"]) == 2
    assert "--system 'steer_away': one of system0" in capsys.readouterr().err
    assert main([*run_args, "--set", "phi=1", "--out", str(tmp_path / "no")]) == 2
    err = capsys.readouterr().err
    assert "controllers.steer_away: a controller has no brain config (--set phi=1)" in err
    assert not (tmp_path / "no").exists()
