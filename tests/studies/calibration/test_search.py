"""The study engine end to end on tiny studies: it finds a known optimum, survives kill -9,
reuses cached runs, prunes, confirms the best at the next stage's size."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
import tomllib
from pathlib import Path

import optuna
import pytest
from optuna.trial import TrialState

from antnav.runs.results import read_summary
from antnav.runs.sessions import read_sessions
from antnav.studies import load_study
from antnav.studies.calibration.search import JOURNAL, StudyStateError, open_storage, run_study
from tests.stopping import start_stopping_at, wait_until_stopped
from tests.studies.conftest import synthetic_text

ROOT = Path(__file__).resolve().parents[3]


def trials_of(out: Path, name: str) -> list[tuple]:
    """(number, state, value, params) of every trial of study ``name`` in a study folder."""
    study = optuna.load_study(study_name=name, storage=open_storage(out, None))
    return [(t.number, t.state.name, t.value, t.params) for t in study.get_trials()]


def run(path, out, **kwargs):
    return run_study(load_study(path), out, workers=1, show_progress=False, **kwargs)


@pytest.mark.slow  # 7.3 CPU-s: a 40-trial study, bench/bench_tests.py
def test_finds_the_known_optimum(write_study, tmp_path):
    """TPE on the synthetic objective (optimum eta_r = 1.2, sensor_range = 6.5, read back
    from the runs' saved configs) gets within 10% of each range of it, and beats its own
    random start."""
    path = write_study(synthetic_text(trials=40, startup=10, seed=7))
    outcome = run(path, tmp_path / "out")
    assert outcome.trials_done == 40 and outcome.best is not None
    best = outcome.best["params"]
    assert abs(best["eta_r"] - 1.2) < 0.19
    assert abs(best["sensor_range"] - 6.5) < 0.8
    values = [t[2] for t in trials_of(tmp_path / "out", "synthetic")]
    assert min(values[10:]) < min(values[:10])
    # The value is the objective of the runs' saved config, not of the suggestion alone.
    trial_dir = tmp_path / "out" / "trials" / "screen" / f"{outcome.best['number']:04d}"
    summary = read_summary(trial_dir / "probe" / "empty" / "system1" / "run_000")
    assert summary["config"]["brain"]["eta_r"] == best["eta_r"]
    assert summary["config"]["world"]["sensor_range"] == best["sensor_range"]
    expected = ((best["eta_r"] - 1.2) / 0.19) ** 2 + ((best["sensor_range"] - 6.5) / 0.8) ** 2
    assert outcome.best["value"] == pytest.approx(expected, rel=1e-12)


@pytest.mark.slow
def test_cached_runs_are_reused(write_study, tmp_path):
    """Categorical parameters with two values each: a trial whose values an earlier trial
    had reads its runs back. 8 trials x 2 runs, d distinct configs -> 2 d runs computed."""
    parameters = """
[parameters.eta_r]
target = "overrides"
choices = [1.2, 0.8]

[parameters.sensor_range]
target = "world_config"
choices = [5.0, 7.0]
"""
    text = synthetic_text(trials=8, runs=2, parameters=parameters)
    path = write_study(text)
    outcome = run(path, tmp_path / "out")
    distinct = {tuple(sorted(t[3].items())) for t in trials_of(tmp_path / "out", "synthetic")}
    assert outcome.runs_computed == 2 * len(distinct)
    assert outcome.runs_reused == 2 * 8 - 2 * len(distinct)
    assert len(distinct) < 8
    # Again, with no new trial: nothing computed, nothing asked.
    again = run(path, tmp_path / "out", resume=True)
    assert (again.runs_computed, again.finished_here) == (0, 0)


def test_confirmation_runs_the_best_at_its_size(write_study, tmp_path):
    extra = "\n[stages.confirm]\nruns = 3\niterations = 25\ntop = 2\nseed = 100\n"
    path = write_study(synthetic_text(trials=6, extra=extra))
    out = tmp_path / "out"
    outcome = run(path, out)
    screen = trials_of(out, "synthetic")
    top = sorted((t for t in screen if t[1] == "COMPLETE"), key=lambda t: (t[2], t[0]))[:2]
    confirm = optuna.load_study(study_name="synthetic.confirm", storage=open_storage(out, None))
    confirmed = confirm.get_trials()
    assert sorted(t.user_attrs["from_trial"] for t in confirmed) == sorted(t[0] for t in top)
    for t in confirmed:
        run_dir = out / "trials" / "confirm" / f"{t.user_attrs['from_trial']:04d}" / "probe"
        summaries = [read_summary(d) for d in sorted(run_dir.glob("empty/system1/run_*"))]
        assert [(s["iterations"], s["seed"]) for s in summaries] == [
            (25, 100),
            (25, 101),
            (25, 102),
        ]
    assert outcome.best["stage"] == "confirm"
    assert outcome.best["value"] == min(t.value for t in confirmed)


@pytest.mark.slow
def test_pruning_skips_the_later_suites(write_study, tmp_path):
    """A trial whose first suite's terms already exceed prune_factor x the best objective
    of earlier waves is pruned and its second suite never runs."""
    extra = (
        '\n[suites.later]\nworld = "empty"\nsystems = ["system1"]\n'
        '[[objective.cells]]\nsuite = "later"\nsystem = "system1"\nmetric = "collisions"\n'
        "paper = 0\n"
    )
    path = write_study(synthetic_text(trials=12, search_extra="prune_factor = 1.5", extra=extra))
    out = tmp_path / "out"
    run(path, out)
    trials = trials_of(out, "synthetic")
    study = optuna.load_study(study_name="synthetic", storage=open_storage(out, None))
    pruned = [t for t in study.get_trials() if t.state == TrialState.PRUNED]
    assert pruned, "the synthetic distance varies enough for some trial to be pruned"
    for t in pruned:
        wave_start = t.number - t.number % 2
        earlier = [v for n, s, v, _ in trials if s == "COMPLETE" and n < wave_start]
        assert t.intermediate_values[0] > 1.5 * min(earlier)
        assert not (out / "trials" / "screen" / f"{t.number:04d}" / "later").exists()


def test_an_occupied_folder_needs_resume(write_study, tmp_path):
    path = write_study(synthetic_text(trials=2))
    run(path, tmp_path / "out")
    with pytest.raises(StudyStateError, match="--resume"):
        run(path, tmp_path / "out")
    changed = write_study(synthetic_text(trials=2, seed=4), "changed.toml")
    with pytest.raises(StudyStateError, match="different study"):
        run(changed, tmp_path / "out", resume=True)


@pytest.mark.slow
def test_hours_stops_the_search_and_resume_finishes_it(write_study, tmp_path):
    path = write_study(synthetic_text(trials=6))
    out = tmp_path / "out"
    first = run(path, out, hours=1e-9)
    # a deadline past at once still runs the session's first wave (search.parallel = 2)
    assert first.stopped_by == "hours" and first.trials_done == 2 and first.finished_here == 2
    second = run(path, out, resume=True)
    assert second.stopped_by == "trials" and second.trials_done == 6
    reference = tmp_path / "reference"
    run(path, reference)
    assert trials_of(out, "synthetic") == trials_of(reference, "synthetic")


def _cli(*args, **kwargs):
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.Popen(
        [sys.executable, "-m", "antnav.cli", "calibrate", *map(str, args), "--workers", "1"],
        cwd=ROOT,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        **kwargs,
    )


def _finished(out: Path) -> int:
    """Trials told so far, from the journal (state changes to a finished state)."""
    path = out / JOURNAL
    if not path.exists():
        return 0
    count = 0
    for line in path.read_text().splitlines():
        try:
            log = json.loads(line)
        except ValueError:
            continue
        finished = (TrialState.COMPLETE.value, TrialState.PRUNED.value, TrialState.FAIL.value)
        # op_code 6: Optuna's journal operation SET_TRIAL_STATE_VALUES
        if log.get("op_code") == 6 and log.get("state") in finished:
            count += 1
    return count


@pytest.mark.slow  # 8.7 CPU-s: a study killed and resumed, bench/bench_tests.py
def test_kill_then_resume_loses_no_trial(write_study, tmp_path):
    """kill -9 mid-study, then --resume: the same trials, values and best as an
    uninterrupted study with the same seed, and no finished trial lost or redone."""
    path = write_study(synthetic_text(trials=10, iterations=60, runs=2))
    killed = tmp_path / "killed"
    # killed once its line shows progress (a session writes it after every wave): the
    # study stops itself there, whatever the machine's load
    process = start_stopping_at(
        "trials_finished",
        4,
        ["calibrate", path, "--out", killed, "--workers", "1"],
        cwd=ROOT,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    wait_until_stopped(process)
    assert _finished(killed) >= 4
    os.kill(process.pid, signal.SIGKILL)
    process.wait()
    before = [t for t in trials_of(killed, "synthetic") if t[1] != "RUNNING"]
    assert 4 <= len(before) < 10
    (line,) = read_sessions(killed)
    assert line["stopped_by"] == "running" and 4 <= line["trials_finished"] <= len(before)
    assert line["runs_computed"] >= line["trials_finished"] and line["robot_iterations"] > 0
    resumed = _cli(path, "--out", killed, "--resume")
    _out, err = resumed.communicate(timeout=300)
    assert resumed.returncode == 0, err
    after = trials_of(killed, "synthetic")
    assert len(after) == 10 and all(t[1] != "RUNNING" for t in after)
    assert after[: len(before)] == before  # nothing finished before the kill changed

    reference = tmp_path / "reference"
    run(path, reference)
    assert after == trials_of(reference, "synthetic")
    best = tomllib.loads((killed / "best.toml").read_text())
    assert best == tomllib.loads((reference / "best.toml").read_text())
    sessions = read_sessions(killed)
    assert [s["stopped_by"] for s in sessions] == ["running", "trials"]
    assert sessions[1]["trials_finished"] >= 10 - len(before)
    assert "- 2 sessions" in (killed / "study.md").read_text()
    assert "1 of the sessions cut off before their end" in (killed / "study.md").read_text()


def test_an_interrupted_session_says_so_in_its_line(write_study, tmp_path, monkeypatch):
    # Ctrl-C or SIGTERM (raised as KeyboardInterrupt by the CLI) after the first wave: the
    # session's line must not claim its trials were all done.
    from antnav.studies.calibration import search

    path = write_study(synthetic_text(trials=6, iterations=60, runs=2))
    real = search.Engine.search

    def search_then_stop(self, budget, deadline, outcome):
        real(self, 2, deadline, outcome)
        raise KeyboardInterrupt

    monkeypatch.setattr(search.Engine, "search", search_then_stop)
    with pytest.raises(KeyboardInterrupt):
        run(path, tmp_path / "out")
    (line,) = read_sessions(tmp_path / "out")
    assert line["stopped_by"] == "interrupted" and line["trials_finished"] == 2


@pytest.mark.slow
def test_bad_study_file_exits_2_naming_the_key(write_study, tmp_path):
    path = write_study(synthetic_text().replace("high = 12.0", "high = 2.0"))
    process = _cli(path, "--out", tmp_path / "out")
    _out, err = process.communicate(timeout=120)
    assert process.returncode == 2
    assert "parameters.sensor_range.high" in err and str(path) in err
    assert not (tmp_path / "out").exists()


def test_evaluate_points_without_a_search(write_study, tmp_path):
    """Points chosen by another engine (issue 10's sensitivity study) are evaluated with the
    same suites, cache and objective; a repeated point reads its runs back."""
    from antnav.studies.calibration.search import Engine

    study = load_study(write_study(synthetic_text(runs=2)))
    engine = Engine(study, tmp_path / "out", workers=1, show_progress=False)
    points = [{"eta_r": 1.2, "sensor_range": 6.5}, {"eta_r": 0.2, "sensor_range": 6.5}]
    with engine.pool:
        first = engine.evaluate(points)
        again = engine.evaluate(points[:1])
    assert [w.value for w in first] == [0.0, pytest.approx((1.0 / 0.19) ** 2, rel=1e-12)]
    assert again[0].value == 0.0
    assert (engine.cache.counts.computed, engine.cache.counts.reused) == (4, 2)
    assert (tmp_path / "out" / "samples" / "screen" / "0001" / "probe" / "suite.toml").is_file()


@pytest.mark.slow
def test_rdb_storage_gives_the_same_study(write_study, tmp_path):
    """--storage URL (here SQLite) instead of the journal: the same trials."""
    path = write_study(synthetic_text(trials=4))
    url = f"sqlite:///{tmp_path / 'study.db'}"
    run(path, tmp_path / "rdb", storage=url)
    assert not (tmp_path / "rdb" / JOURNAL).exists()
    run(path, tmp_path / "journal")
    study = optuna.load_study(study_name="synthetic", storage=url)
    got = [(t.number, t.state.name, t.value, t.params) for t in study.get_trials()]
    assert got == trials_of(tmp_path / "journal", "synthetic")


@pytest.mark.slow
def test_a_failing_trial_is_recorded_and_the_study_goes_on(write_study, tmp_path, monkeypatch):
    """Runs that raise (here: any run with a sensor range above 9 u) fail their trial, with
    the error kept; the failed runs are not cached; the other trials complete."""
    import antnav.world

    real = antnav.world.Simulation

    class Broken(real):
        def act(self, delta):
            if self.config.sensor_range > 9.0:
                raise RuntimeError("sensor fell off")
            super().act(delta)

    monkeypatch.setattr(antnav.world, "Simulation", Broken)
    out = tmp_path / "out"
    outcome = run(write_study(synthetic_text(trials=8)), out)
    study = optuna.load_study(study_name="synthetic", storage=open_storage(out, None))
    failed = [t for t in study.get_trials() if t.state == TrialState.FAIL]
    complete = [t for t in study.get_trials() if t.state == TrialState.COMPLETE]
    assert failed and complete
    assert all(t.params["sensor_range"] > 9.0 for t in failed)
    assert all(t.params["sensor_range"] <= 9.0 for t in complete)
    for t in failed:
        assert "sensor fell off" in t.user_attrs["error"]
        assert (
            "sensor fell off"
            in (out / "trials/screen" / f"{t.number:04d}" / "error.txt").read_text()
        )
    assert outcome.runs_failed == len(failed)  # one run per trial
    assert outcome.runs_computed == len(complete)
    assert outcome.best["params"]["sensor_range"] <= 9.0


def test_a_bad_storage_url_writes_nothing(write_study, tmp_path):
    path = write_study(synthetic_text(trials=2))
    with pytest.raises(StudyStateError, match="--storage"):
        run(path, tmp_path / "out", storage="nosuchdb://x")
    assert not (tmp_path / "out").exists()


@pytest.mark.slow  # 6.5 CPU-s: a Ray instance, bench/bench_tests.py
def test_ray_backend_gives_the_local_study(write_study, tmp_path):
    pytest.importorskip("ray", reason="Ray is not installed (pip install 'antnav[ray]')")
    path = write_study(synthetic_text(trials=4, runs=2))
    run_study(load_study(path), tmp_path / "ray", backend="ray", workers=2, show_progress=False)
    run(path, tmp_path / "local")
    assert trials_of(tmp_path / "ray", "synthetic") == trials_of(tmp_path / "local", "synthetic")


def test_noise_is_stored_and_the_rung_cut_uses_it(write_study, tmp_path):
    # Runs alike (the synthetic term reads the config, not the counts): every trial's noise
    # is sd 0, so the cut stands at `top` and is clear of the noise; study.md shows it.
    extra = (
        "\n[stages.rung2]\nruns = 3\niterations = 10\ntop = 2\nmax_top = 4\n"
        "\n[noise]\ndraws = 20\nseed = 2\n"
    )
    path = write_study(synthetic_text(trials=6, runs=2, extra=extra))
    out = tmp_path / "out"
    run(path, out)
    screen = optuna.load_study(study_name="synthetic", storage=open_storage(out, None))
    for t in screen.get_trials(states=(TrialState.COMPLETE,)):
        noise = t.user_attrs["noise"]
        assert noise["draws"] == 20 and noise["sd"] == pytest.approx(0.0, abs=1e-12)
        assert noise["lo"] == pytest.approx(t.value) and noise["hi"] == pytest.approx(t.value)
    rung = optuna.load_study(study_name="synthetic.rung2", storage=open_storage(out, None))
    assert len(rung.get_trials()) == 2
    text = (out / "study.md").read_text()
    assert "## Ranking and noise" in text
    assert "Promoted to rung2: the best 2 (cut clear of the noise)" in text


def test_a_bad_storage_url_from_the_command_line_makes_no_folder(write_study, tmp_path, capsys):
    from antnav.cli import main

    path = write_study(synthetic_text(trials=2))
    out = tmp_path / "out"
    code = main(["calibrate", str(path), "--out", str(out), "--storage", "nosuchdb://x"])
    assert code == 2
    assert "--storage 'nosuchdb://x'" in capsys.readouterr().err
    assert not out.exists()


@pytest.mark.slow
def test_hours_also_hold_back_a_later_stage_and_resume_runs_it(write_study, tmp_path, monkeypatch):
    """The first stage ends within --hours but the deadline passes before the confirmation:
    that stage waits for the next session, which gives what one session would."""
    from antnav.studies.calibration.search import Engine

    extra = "\n[stages.confirm]\nruns = 2\niterations = 15\ntop = 2\nseed = 100\n"
    path = write_study(synthetic_text(trials=4, extra=extra))
    real = Engine.search

    def search_then_late(self, budget, deadline, outcome):
        real(self, budget, None, outcome)  # every first-stage trial, then past the deadline
        while time.monotonic() < deadline:
            time.sleep(0.01)

    monkeypatch.setattr(Engine, "search", search_then_late)
    first = run(path, tmp_path / "out", hours=1e-5)
    assert first.stopped_by == "hours" and first.trials_done == 4
    assert trials_of(tmp_path / "out", "synthetic.confirm") == []
    monkeypatch.setattr(Engine, "search", real)
    second = run(path, tmp_path / "out", resume=True)
    assert (
        second.stopped_by == "trials" and len(trials_of(tmp_path / "out", "synthetic.confirm")) == 2
    )
    run(path, tmp_path / "reference")
    for name in ("synthetic", "synthetic.confirm"):
        assert trials_of(tmp_path / "out", name) == trials_of(tmp_path / "reference", name)


def test_calibrate_with_a_tiny_hours_runs_one_wave_and_exits_0(write_study, tmp_path, capsys):
    """`--hours 1e-9`: before, 0 trials and exit 0 although no trial completed; now the
    first wave runs (docs/STUDIES.md) and its best is written."""
    from antnav.cli import main

    path = write_study(synthetic_text(trials=6))
    out = tmp_path / "out"
    argv = ["calibrate", str(path), "--out", str(out), "--hours", "1e-9", "--workers", "1"]
    assert main([*argv, "--no-progress"]) == 0
    said = capsys.readouterr().out
    assert "2/6 trials done (2 this session" in said and "stopped by --hours" in said
    assert (out / "best.toml").is_file()
