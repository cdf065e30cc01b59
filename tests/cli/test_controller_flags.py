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
