"""antnav sensitivity end to end on tiny synthetic studies: the known answer is found, a
failing sample is reported and excluded with its trajectory, kill -9 loses nothing, a bad
file exits 2 naming the key."""

from __future__ import annotations

import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from antnav.runs.sessions import read_sessions
from antnav.studies.sensitivity.run import SAMPLE_JSON, SAMPLES, run_sensitivity
from antnav.studies.sensitivity.study import load_sensitivity
from tests.stopping import signal_stopped, start_stopping_at, wait_until_stopped

ROOT = Path(__file__).resolve().parents[3]

#: One constant matters (eta_r: the metric is (eta_r - 0.4)², read back from the runs'
#: saved config by the engine's synthetic term), one does not (beta_a).
SYNTHETIC = """
name = "synth"
seed = {seed}
chunk = {chunk}

[method]
trajectories = {trajectories}
levels = 4

[constants]
set = "none"
{constants}

[suites.probe]
world = "empty"
systems = ["system1"]
seed = 5

[size]
runs = 1
iterations = {iterations}

[metrics.synth]
kind = "term"
suite = "probe"
term = "synthetic_distance"
options = {{ target = {{ eta_r = 0.4 }} }}

[metrics.collisions]
kind = "count"
suite = "probe"
system = "system1"
metric = "collisions"

[claims.near]
metric = "synth"
holds = "<= 0.2"
"""

CONSTANTS = """
[constants.eta_r]
low = 0.4
high = 1.6
log = false
[constants.beta_a]
low = 0.1
high = 0.4
log = false
"""


def synthetic(tmp_path, seed=3, trajectories=6, chunk=4, iterations=10, constants=CONSTANTS):
    path = tmp_path / "sens.toml"
    path.write_text(
        SYNTHETIC.format(
            seed=seed,
            trajectories=trajectories,
            chunk=chunk,
            iterations=iterations,
            constants=constants,
        )
    )
    return path


def with_method(tmp_path, method: str) -> Path:
    """The synthetic study with another [method] body (e.g. 'name = "sobol"...')."""
    text = synthetic(tmp_path).read_text().replace("trajectories = 6\nlevels = 4", method)
    path = tmp_path / "method.toml"
    path.write_text(text)
    return path


def run(path, out, **kwargs):
    return run_sensitivity(load_sensitivity(path), out, workers=1, show_progress=False, **kwargs)


def rows(out: Path) -> list[dict]:
    with (out / "sensitivity.csv").open() as handle:
        return list(csv.DictReader(handle))


@pytest.mark.slow
def test_ranks_the_constant_that_matters_first(tmp_path):
    """eta_r first, beta_a's μ* exactly 0. Morris' steps on a 4-level grid are Δ = 2/3 of
    the range: eta_r 0.4 -> 1.2 (EE (0.64 - 0) / (2/3) = 0.96) or 0.8 -> 1.6
    ((1.44 - 0.16) / (2/3) = 1.92), so μ* lies in [0.96, 1.92]. The claim (eta_r - 0.4)²
    ≤ 0.2 holds for eta_r ≤ 0.847: at the levels 0.4 and 0.8, not 1.2 and 1.6."""
    out = tmp_path / "out"
    outcome = run(synthetic(tmp_path), out)
    assert len(outcome.records) == 6 * 3 and not outcome.failed
    table = {(r["metric"], r["constant"]): r for r in rows(out)}
    eta, beta = table["synth", "eta_r"], table["synth", "beta_a"]
    assert eta["rank"] == "1" and beta["rank"] == "2"
    assert 0.96 - 1e-9 <= float(eta["mu_star"]) <= 1.92 + 1e-9
    assert float(beta["mu_star"]) == 0.0 and float(beta["sigma"]) == 0.0
    assert json.loads((out / "ranking.json").read_text())["constants"] == ["eta_r", "beta_a"]
    text = (out / "sensitivity.md").read_text()
    assert "Free (1): `beta_a`" in text and "Change the verdict (1): `eta_r`" in text
    assert "free: no step changed the verdict (the others' values decide it)" in text
    line = next(x for x in text.splitlines() if x.startswith("| `eta_r` |") and "steps" in x)
    assert "holds in [0.4, 0.8]" in line or "holds in [0.4, 0.4]" in line
    assert (out / "figures" / "synth.png").stat().st_size > 1000
    assert "## Provenance" in text and "- 1 sessions: antnav " in text  # issue 22
    # Each sample's value is the term of its own runs' saved config.
    for record in outcome.records.values():
        assert record["metrics"]["synth"] == pytest.approx((record["values"]["eta_r"] - 0.4) ** 2)


@pytest.mark.slow
def test_sobol_ranks_them_too(tmp_path):
    """Sobol: the metric depends on eta_r alone, so its true ST is 1 and beta_a's 0 (the
    estimate at N = 16 is rough: only the order and the exact zero are checked)."""
    path = with_method(tmp_path, 'name = "sobol"\nsamples = 16')
    outcome = run(path, tmp_path / "out")
    assert len(outcome.records) == 16 * (2 + 2)
    table = {(r["metric"], r["constant"]): r for r in rows(tmp_path / "out")}
    assert table["synth", "eta_r"]["rank"] == "1"
    assert float(table["synth", "eta_r"]["ST"]) > 0.3
    assert float(table["synth", "beta_a"]["ST"]) == 0.0


def test_one_at_a_time_sweeps_find_the_constant_and_its_range(tmp_path):
    """5 levels of eta_r over [0.4, 1.6] (linear): 0.4, 0.7, 1.0, 1.3, 1.6, so the metric
    (eta_r - 0.4)² is 0, 0.09, 0.36, 0.81, 1.44: span 1.44, largest step 1.44 - 0.81 =
    0.63, and the claim (≤ 0.2) holds at 0.4 and 0.7 only (one flip in four steps). beta_a's
    sweep leaves eta_r at its base (BrainConfig's 0.8: metric 0.16, the claim holds), so its
    span is 0 and it is free over its whole range."""
    path = with_method(tmp_path, 'name = "oat"\nlevels = 5')
    out = tmp_path / "out"
    outcome = run(path, out)
    assert len(outcome.records) == 2 * 5 and not outcome.failed
    table = {(r["metric"], r["constant"]): r for r in rows(out)}
    eta, beta = table["synth", "eta_r"], table["synth", "beta_a"]
    assert eta["rank"] == "1" and beta["rank"] == "2"
    assert float(eta["span"]) == pytest.approx(1.44)
    assert float(eta["low_to_high"]) == pytest.approx(1.44)
    assert float(eta["max_step"]) == pytest.approx(0.63)
    assert float(beta["span"]) == 0.0
    beta_sweep = [r for r in outcome.records.values() if r["values"]["eta_r"] == 0.8]
    assert len(beta_sweep) == 5
    assert [r["metrics"]["synth"] for r in beta_sweep] == [pytest.approx(0.16)] * 5
    text = (out / "sensitivity.md").read_text()
    assert "one at a time: 2 sweeps × 5 levels = 10 samples" in text
    line = next(x for x in text.splitlines() if x.startswith("| `eta_r` |") and "steps" in x)
    assert "changes the verdict in 1 of 4 steps; holds in [0.4, 0.7]" in line
    line = next(x for x in text.splitlines() if x.startswith("| `beta_a` | 4 | 0 |"))
    assert "free: holds over the whole range" in line
    assert (out / "figures" / "synth.png").stat().st_size > 1000


def test_an_invalid_sample_is_reported_and_its_trajectory_dropped(tmp_path):
    """e_min ∈ [0.05, 0.2], e(0) ∈ [0.15, 2]: each end is valid at the other's centre (the
    file loads), but BrainConfig rejects e_min > e(0); with seed 2 one sample has it."""
    constants = """
[constants.e_min]
low = 0.05
high = 0.2
log = false
[constants.e0]
low = 0.15
high = 2.0
log = false
"""
    out = tmp_path / "out"
    outcome = run(synthetic(tmp_path, seed=2, constants=constants), out)
    bad = {r for r, rec in outcome.records.items() if rec["values"]["e_min"] > rec["values"]["e0"]}
    assert bad and outcome.failed == bad
    for row in bad:
        assert "e_min" in outcome.records[row]["error"]
        assert not (out / SAMPLES / "sample" / f"{row:04d}" / "probe").exists()  # never ran
    dropped = {row // 3 for row in bad}
    text = (out / "sensitivity.md").read_text()
    assert f"groups analysed: {6 - len(dropped)} of 6" in text
    assert f"{len(bad)} samples failed; their trajectories ({len(dropped)}:" in text
    for row in bad:
        assert f"- sample {row} (trajectory {row // 3}):" in text


def test_a_failing_run_is_reported_and_excluded(tmp_path, monkeypatch):
    """Runs that raise (any with β_A above 0.3) fail their sample; the others are analysed."""
    import antnav.world

    real = antnav.world.Simulation

    class Broken(real):
        def act(self, delta):
            raise RuntimeError("wheel fell off")

    from antnav.studies.sensitivity import run as sensitivity

    original = sensitivity._invalid

    def patched(study, values):
        if values["beta_a"] > 0.3:
            monkeypatch.setattr(antnav.world, "Simulation", Broken)
        else:
            monkeypatch.setattr(antnav.world, "Simulation", real)
        return original(study, values)

    monkeypatch.setattr(sensitivity, "_invalid", patched)
    out = tmp_path / "out"
    outcome = run(synthetic(tmp_path, chunk=1), out)
    broken = {r for r, rec in outcome.records.items() if rec["values"]["beta_a"] > 0.3}
    assert broken and outcome.failed == broken
    assert all("wheel fell off" in outcome.records[r]["error"] for r in broken)
    assert "wheel fell off" in (out / "sensitivity.md").read_text()


def _cli(*args):
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.Popen(
        [sys.executable, "-m", "antnav.cli", "sensitivity", *map(str, args), "--workers", "1"],
        cwd=ROOT,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def _saved(out: Path) -> dict[Path, bytes]:
    return {p: p.read_bytes() for p in (out / SAMPLES).rglob(SAMPLE_JSON)}


def _running(path, out, saved: int):
    """The study started by the CLI in a subprocess, stopped (SIGSTOP) by itself once its
    progress line counts ``saved`` samples evaluated (whatever the machine's load)."""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    args = ["sensitivity", path, "--out", out, "--no-progress", "--workers", "1"]
    process = start_stopping_at(
        "samples_evaluated",
        saved,
        args,
        cwd=ROOT,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    wait_until_stopped(process)
    return process


@pytest.mark.slow  # over 5 CPU-s (measured 2026-12-24)
def test_kill_then_resume_loses_nothing(tmp_path):
    """kill -9 mid-study, then --resume: every sample written before the kill is kept as it
    was, and the results are those of an uninterrupted study."""
    path = synthetic(tmp_path, trajectories=4, chunk=2, iterations=1500)
    killed = tmp_path / "killed"
    process = _running(path, killed, saved=6)
    os.kill(process.pid, signal.SIGKILL)
    process.wait()
    before = _saved(killed)
    assert len(before) == 6
    (cut,) = read_sessions(killed)
    # The killed session's progress line, written after each chunk of 2, holds what it
    # evaluated.
    assert cut["stopped_by"] == "running"
    assert cut["samples_evaluated"] == 6 and cut["worker_seconds"] > 0
    resumed = _cli(path, "--out", killed, "--resume", "--no-progress")
    _out, err = resumed.communicate(timeout=300)
    assert resumed.returncode == 0, err
    after = _saved(killed)
    assert len(after) == 12
    assert all(after[p] == data for p, data in before.items())  # nothing redone
    sessions = read_sessions(killed)
    assert [s["stopped_by"] for s in sessions] == ["running", "design"]
    assert "1 of the sessions cut off before their end" in (killed / "sensitivity.md").read_text()
    assert sessions[-1]["samples_evaluated"] == 12 - len(before)

    reference = tmp_path / "reference"
    run(path, reference)
    assert rows(killed) == rows(reference)
    ref = {p.relative_to(reference): d for p, d in _saved(reference).items()}
    assert {p.relative_to(killed): d for p, d in after.items()} == ref


@pytest.mark.slow
def test_sigterm_stops_cleanly_and_records_the_session(tmp_path):
    """``kill PID`` (SIGTERM) mid-study: exit code 143, the workers stopped, the session's
    record written (what was evaluated and its CPU time), and --resume finishes the study
    with the samples saved before the stop untouched."""
    path = synthetic(tmp_path, trajectories=4, chunk=2, iterations=1500)
    out = tmp_path / "out"
    process = _running(path, out, saved=4)
    signal_stopped(process, signal.SIGTERM)
    _out, err = process.communicate(timeout=120)
    assert process.returncode == 143, err
    assert "terminated (SIGTERM)" in err
    before = _saved(out)
    sessions = [json.loads(x) for x in (out / "sessions.jsonl").read_text().splitlines()]
    assert len(sessions) == 1 and sessions[0]["samples_evaluated"] == len(before) < 12
    assert sessions[0]["cpu_seconds"] > 0 and sessions[0]["stopped_by"] == "interrupted"
    resumed = _cli(path, "--out", out, "--resume", "--no-progress")
    _out, err = resumed.communicate(timeout=300)
    assert resumed.returncode == 0, err
    after = _saved(out)
    assert len(after) == 12 and all(after[p] == data for p, data in before.items())


@pytest.mark.slow
def test_an_occupied_folder_needs_resume(tmp_path):
    from antnav.studies.calibration.search import StudyStateError

    path = synthetic(tmp_path, trajectories=2)
    run(path, tmp_path / "out")
    with pytest.raises(StudyStateError, match="--resume"):
        run(path, tmp_path / "out")
    again = run(path, tmp_path / "out", resume=True)
    assert again.evaluated_here == 0 and again.runs_computed == 0


@pytest.mark.slow
def test_bad_study_file_exits_2_naming_the_key(tmp_path):
    path = synthetic(tmp_path).read_text().replace("high = 0.4\n", "high = 0.4\nhihg = 1\n")
    bad = tmp_path / "bad.toml"
    bad.write_text(path)
    process = _cli(bad, "--out", tmp_path / "out")
    _out, err = process.communicate(timeout=120)
    assert process.returncode == 2
    assert "constants.beta_a.hihg" in err and str(bad) in err
    assert not (tmp_path / "out").exists()


class _Clock:
    """A clock for the sensitivity module alone: every reading is 0.6 h after the last."""

    def __init__(self):
        self.now = 0.0

    def monotonic(self):
        self.now += 0.6 * 3600.0
        return self.now

    strftime = staticmethod(time.strftime)


@pytest.mark.slow
def test_hours_stops_between_chunks_and_resume_finishes(tmp_path, monkeypatch):
    """--hours 1 on a clock that advances 0.6 h per reading: the first chunk (4 samples) is
    evaluated, the second is not started; the report covers trajectory 0 (samples 0-2), the
    only whole one, and says the study is unfinished. --resume then gives the uninterrupted
    study's results, and --report rewrites them without evaluating anything."""
    import antnav.studies.sensitivity.run as sensitivity

    path = synthetic(tmp_path, trajectories=4, chunk=4)
    out = tmp_path / "out"
    with monkeypatch.context() as patch:
        patch.setattr(sensitivity, "time", _Clock())
        stopped = run(path, out, hours=1.0)
    assert stopped.stopped_by == "hours"
    assert stopped.evaluated_here == 4 and len(_saved(out)) == 4
    assert json.loads((out / "ranking.json").read_text())["complete"] is False
    assert "(the study is not finished: --resume)" in (out / "sensitivity.md").read_text()

    finished = run(path, out, resume=True)
    assert finished.stopped_by == "design" and finished.evaluated_here == 12 - 4
    reference = tmp_path / "reference"
    run(path, reference)
    assert rows(out) == rows(reference)

    (out / "sensitivity.csv").unlink()
    report = _cli(path, "--out", out, "--report", "--no-progress")
    _out, err = report.communicate(timeout=120)
    assert report.returncode == 0, err
    assert rows(out) == rows(reference)
    sessions = [json.loads(x) for x in (out / "sessions.jsonl").read_text().splitlines()]
    assert sessions[-1]["samples_evaluated"] == 0 and sessions[-1]["runs_computed"] == 0


def test_hours_must_be_positive(tmp_path):
    with pytest.raises(ValueError, match="hours"):
        run(synthetic(tmp_path, trajectories=2), tmp_path / "out", hours=0.0)
