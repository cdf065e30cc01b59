"""Suites end to end on tiny runs: every run written once and atomically, the same numbers
whatever the workers, batches or backend, resume after kill -9, failures reported."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
from pathlib import Path

import pytest

import antnav.world
from antnav.runs import load_suite, run_suite
from antnav.runs.outdir import LOCK_FILE
from antnav.runs.results import is_done, read_summary
from antnav.runs.schedule import SuiteStateError
from antnav.runs.sessions import cpu_seconds, read_sessions
from tests.stopping import start_stopping_at, wait_until_stopped

ROOT = Path(__file__).resolve().parents[2]

TINY = """
name = "tiny"
world = "empty"
systems = ["system1", "system2"]
runs = 3
iterations = {iterations}
seed = 11
batch_size = {batch_size}

# λ(0) lowered from 2300 to 100 quiet iterations: monotony events within a short run.
[overrides.system1]
lambda0 = 100.0
[overrides.system2]
lambda0 = 100.0

[reference]
source = "made up"
[reference.system1]
collisions = 2
captures = 1
"""


#: Long enough for every run to collide and have a monotony event, and for captures.
ITERATIONS = 1200


def tiny(tmp_path, iterations=ITERATIONS, batch_size=3, name="tiny.toml"):
    path = tmp_path / name
    path.write_text(TINY.format(iterations=iterations, batch_size=batch_size))
    return path


def run_files(out: Path) -> dict[str, bytes]:
    """The deterministic files of every run (summary minus its timing fields)."""
    files = {}
    for run in sorted(out.glob("*/*/run_*")):
        rel = str(run.relative_to(out))
        files[rel + "/events.csv"] = (run / "events.csv").read_bytes()
        files[rel + "/trajectory.npz"] = (run / "trajectory.npz").read_bytes()
        summary = read_summary(run)
        for key in ("wall_seconds", "robot_iterations_per_second", "batch_id", "batch_size"):
            summary.pop(key)
        files[rel + "/summary"] = json.dumps(summary, sort_keys=True).encode()
    return files


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    """The tiny suite run in this process, one batch per system."""
    tmp = tmp_path_factory.mktemp("serial")
    out = tmp / "out"
    cpu_before = cpu_seconds()
    outcome = run_suite(load_suite(tiny(tmp)), out, workers=1)
    return out, outcome, cpu_seconds() - cpu_before


def test_suite_writes_every_run(serial):
    out, outcome, cpu_spent = serial
    assert outcome.ok and outcome.finished == 6 and outcome.skipped == 0
    runs = sorted(out.glob("empty/*/run_*"))
    assert [str(r.relative_to(out)) for r in runs] == [
        f"empty/{s}/run_{i:03d}" for s in ("system1", "system2") for i in range(3)
    ]
    assert all(is_done(r) for r in runs)
    summary = read_summary(out / "empty/system2/run_002")
    assert (summary["seed"], summary["start"], summary["run_index"]) == (13, 2, 2)
    assert json.loads((out / "suite.json").read_text())["seeds"] == [11, 12, 13]
    assert (out / "empty" / "world.json").is_file()
    (session,) = read_sessions(out)  # the progress lines replaced by the final one
    assert session["runs_finished"] == 6 and session["robot_iterations"] == 6 * ITERATIONS
    assert session["stopped_by"] == "done"
    # One process steps both batches, one after the other: their wall times fit in its own,
    # and its CPU time is part of the CPU time this process spent in run_suite. (How much
    # of the wall time was CPU time depends on the machine's load: not tested.)
    assert 0 < session["worker_seconds"] <= session["wall_seconds"]
    assert 0 < session["cpu_seconds"] <= cpu_spent + 0.001  # the line's rounding


def test_the_runs_compared_hold_every_kind_of_event(serial):
    # What the comparisons of files below are worth: runs with collisions, captures and
    # monotony events, not quiet starts.
    out, *_ = serial
    runs = sorted(out.glob("empty/*/run_*"))
    counts = [read_summary(run) for run in runs]
    assert all(c["collisions"] >= 3 and c["monotonies"] >= 1 for c in counts), counts
    assert sum(c["captures"] for c in counts) >= 3, counts


@pytest.mark.slow  # 4.0 CPU-s: two worker processes, bench/bench_tests.py
def test_workers_and_batch_size_do_not_change_the_numbers(serial, tmp_path):
    out, *_ = serial
    other = tmp_path / "out"
    # two worker processes and batches of one or two runs instead of one batch of three
    outcome = run_suite(load_suite(tiny(tmp_path, batch_size=2)), other, workers=2)
    assert outcome.ok
    assert run_files(other) == run_files(out)


@pytest.mark.parametrize("text", ["{cut", "[1, 2]", "null"])
def test_an_unreadable_suite_json_is_named_and_kept(tmp_path, text):
    out = tmp_path / "out"
    out.mkdir()
    (out / "suite.json").write_text(text)
    with pytest.raises(SuiteStateError, match=r"suite\.json: unreadable"):
        run_suite(load_suite(tiny(tmp_path)), out, workers=1, resume=True)
    assert {p.name for p in out.iterdir()} <= {"suite.json", LOCK_FILE}  # nothing written
    assert (out / "suite.json").read_text() == text


def test_existing_results_need_resume_and_the_same_suite(serial, tmp_path):
    out, *_ = serial
    with pytest.raises(SuiteStateError, match="--resume"):
        run_suite(load_suite(tiny(tmp_path)), out, workers=1)
    with pytest.raises(SuiteStateError, match=r"different suite.*iterations"):
        run_suite(
            load_suite(tiny(tmp_path, iterations=ITERATIONS + 1)), out, workers=1, resume=True
        )
    again = run_suite(load_suite(tiny(tmp_path)), out, workers=1, resume=True)
    assert again.finished == 0 and again.skipped == 6


def test_a_corrected_paper_value_resumes_and_is_kept(serial, tmp_path):
    # The paper's values change no run: --resume goes on, and the folder keeps the new ones.
    out = tmp_path / "out"
    shutil.copytree(serial[0], out)
    corrected = tiny(tmp_path)
    corrected.write_text(corrected.read_text().replace("collisions = 2", "collisions = 3"))
    again = run_suite(load_suite(corrected), out, workers=1, resume=True)
    assert again.finished == 0 and again.skipped == 6
    stored = json.loads((out / "suite.json").read_text())
    assert stored["reference"]["empty"]["system1"]["collisions"] == 3
    assert "collisions = 3" in (out / "suite.toml").read_text()


@pytest.mark.slow  # 3.3 CPU-s: a suite killed in a fresh process, bench/bench_tests.py
def test_resume_after_kill_gives_the_uninterrupted_results(tmp_path):
    # Batches of one, one after the other, killed between two of them.
    suite_file = tiny(tmp_path, iterations=300, batch_size=1)
    out = tmp_path / "uninterrupted"
    assert run_suite(load_suite(suite_file), out, workers=1).ok
    killed = tmp_path / "killed"
    command = ["suite", suite_file, "--out", killed, "--workers", "1", "--no-report"]
    # The session's line appears after its first batch (a progress line), not at its end:
    # the suite stops itself there and is killed, whatever the machine's load.
    process = start_stopping_at(
        "runs_finished",
        1,
        command,
        cwd=tmp_path,
        start_new_session=True,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    wait_until_stopped(process)
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()
    done = [r for r in killed.glob("empty/*/run_*") if is_done(r)]
    assert len(done) == 1
    (cut,) = read_sessions(killed)
    # What the killed session did is on record, up to its last batch.
    assert cut["stopped_by"] == "running" and cut["runs_finished"] == 1
    assert cut["robot_iterations"] == 300
    assert cut["worker_seconds"] > 0
    resumed = run_suite(load_suite(suite_file), killed, workers=1, resume=True)
    assert resumed.ok and resumed.skipped == len(done) and resumed.finished == 6 - len(done)
    assert run_files(killed) == run_files(out)
    assert [(s["stopped_by"], s["runs_finished"]) for s in read_sessions(killed)] == [
        ("running", cut["runs_finished"]),
        ("done", 6 - len(done)),
    ]


def test_failing_runs_are_reported_and_the_others_go_on(tmp_path, monkeypatch):
    real = antnav.world.Simulation

    class Broken(real):
        def act(self, delta):
            if self.iteration == 30:
                raise RuntimeError("wheel fell off")
            super().act(delta)

    def build(world_spec, drive, start, config, seed=None):
        cls = Broken if start == 1 else real
        return cls(world_spec, drive=drive, start=start, config=config, seed=seed)

    monkeypatch.setattr(antnav.world, "Simulation", build)
    out = tmp_path / "out"
    outcome = run_suite(load_suite(tiny(tmp_path)), out, workers=1)
    assert sorted(outcome.failures) == ["empty/system1/run_001", "empty/system2/run_001"]
    assert outcome.finished == 4
    assert not is_done(out / "empty/system1/run_001")
    assert "wheel fell off" in (out / "empty/system1/run_001/error.txt").read_text()
    assert "empty/system2/run_001" in (out / "failures.txt").read_text()
    assert read_sessions(out)[-1]["stopped_by"] == "failures"
    # resume re-runs exactly the failed runs, which now succeed
    monkeypatch.setattr(antnav.world, "Simulation", real)
    again = run_suite(load_suite(tiny(tmp_path)), out, workers=1, resume=True)
    assert again.ok and again.finished == 2 and again.skipped == 4
    assert not (out / "failures.txt").exists()
    assert [s["stopped_by"] for s in read_sessions(out)] == ["failures", "done"]


def test_an_interrupted_session_keeps_its_line(tmp_path, monkeypatch):
    # Ctrl-C or SIGTERM (raised as KeyboardInterrupt by the CLI) after the first batch: the
    # session's line holds that batch and says it was interrupted, not done.
    from antnav.runs import schedule

    real, written = schedule._write_batch, []

    def write_then_stop(*args):
        if written:
            raise KeyboardInterrupt
        written.append(real(*args))

    monkeypatch.setattr(schedule, "_write_batch", write_then_stop)
    out = tmp_path / "out"
    with pytest.raises(KeyboardInterrupt):
        run_suite(load_suite(tiny(tmp_path)), out, workers=1)
    (line,) = read_sessions(out)
    assert line["stopped_by"] == "interrupted" and line["runs_finished"] == 3
    assert line["robot_iterations"] == 3 * ITERATIONS and line["worker_seconds"] > 0


@pytest.mark.slow  # over 5 CPU-s (measured 2026-12-24)
def test_ray_backend_gives_the_local_numbers_on_the_smoke_suite(tmp_path):
    try:
        import ray  # noqa: F401
    except ImportError:
        pytest.skip("Ray is not installed (pip install 'antnav[ray]'); CI installs it")
    smoke = load_suite(ROOT / "tasks" / "smoke.toml")
    # serial here: a pool gives the serial numbers (test_workers_and_batch_size_...)
    local = run_suite(smoke, tmp_path / "local", workers=1)
    remote = run_suite(smoke, tmp_path / "ray", workers=2, backend="ray")
    assert local.ok and remote.ok and remote.finished == len(smoke.planned_runs())
    assert run_files(tmp_path / "ray") == run_files(tmp_path / "local")


def test_unknown_backend_is_refused(tmp_path):
    with pytest.raises(ValueError, match="unknown backend 'slurm'"):
        run_suite(load_suite(tiny(tmp_path)), tmp_path / "out", backend="slurm")
    assert not (tmp_path / "out").exists()


def test_suite_file_lines_are_what_the_docs_say():
    # tasks/*.toml are the paper's experiments (MODEL §10)
    table1 = load_suite(ROOT / "tasks" / "table1.toml")
    assert (table1.worlds, table1.systems, table1.runs, table1.iterations) == (
        ("empty",),
        ("system1", "system2"),
        30,
        150000,
    )
    assert [p.spec.start for p in table1.planned_runs()[:4]] == [0, 1, 2, 0]
    assert table1.reference["empty"]["system2"]["collisions"] == 84
    table2 = load_suite(ROOT / "tasks" / "table2.toml")
    assert table2.worlds == ("risky",) and table2.reference["risky"]["system1"]["runs"] == 22
    cycles = load_suite(ROOT / "tasks" / "cycles.toml")
    assert (cycles.systems, cycles.runs, cycles.iterations) == (("system0",), 38, 3000)


def test_recorded_run_gets_its_recording_and_the_same_numbers(serial, tmp_path):
    out, *_ = serial
    path = tiny(tmp_path)
    path.write_text(path.read_text().replace("batch_size = 3", "batch_size = 3\nrecord = [1]"))
    recorded = tmp_path / "recorded"
    outcome = run_suite(load_suite(path), recorded, workers=1)
    assert outcome.ok
    for system in ("system1", "system2"):
        rrd = recorded / "empty" / system / "run_001" / "run.rrd"
        assert rrd.is_file() and rrd.stat().st_size > 0
        assert not (recorded / "empty" / system / "run_000" / "run.rrd").exists()
        assert read_summary(rrd.parent)["batch_size"] == 1  # recorded alone
    assert run_files(recorded) == run_files(out)


def test_a_suites_world_json_and_summaries_show_its_world_params(tmp_path):
    path = tmp_path / "wide.toml"
    path.write_text(
        'world = "risky"\nsystems = ["system1"]\nruns = 1\niterations = 20\n'
        "[world_params]\ncorridor_width = 8.0\n"
    )
    out = tmp_path / "out"
    run_suite(load_suite(path), out, workers=1)
    world = json.loads((out / "risky" / "world.json").read_text())
    assert world["params"]["corridor_width"] == 8.0
    walls = {o["name"]: o["footprint"] for o in world["objects"]}
    south_face = min(y for _, y in walls["wall_corridor"])
    outer_face = max(y for _, y in walls["wall_south"])
    assert south_face - outer_face == pytest.approx(8.0)
    summary = read_summary(out / "risky" / "system1" / "run_000")
    assert summary["world_params"] == {"corridor_width": 8.0}
    assert summary["config"]["world_params"]["corridor_width"] == 8.0


def test_a_bad_sessions_file_stops_no_resume_after_its_first_batch(tmp_path, capsys):
    """Not UTF-8: the resume runs to its end, the bad line kept and named; a folder in its
    place: refused before any run (before: a crash writing the first batch's line)."""
    from antnav.runs.sessions import SessionsFileError

    suite = load_suite(tiny(tmp_path, iterations=40, batch_size=1))
    out = tmp_path / "out"
    (out / "empty").mkdir(parents=True)
    (out / "sessions.jsonl").mkdir()
    with pytest.raises(SessionsFileError, match=r"out/sessions\.jsonl: is not a file"):
        run_suite(suite, out, workers=1)
    assert {p.name for p in out.iterdir()} - {LOCK_FILE} == {"empty", "sessions.jsonl"}
    (out / "sessions.jsonl").rmdir()
    (out / "sessions.jsonl").write_bytes(b"\xff not text\n")
    outcome = run_suite(suite, out, workers=1, resume=True)
    assert outcome.finished == 6 and not outcome.failures
    assert (out / "sessions.jsonl").read_bytes().startswith(b"\xff not text\n")
    assert len(read_sessions(out)) == 1
    assert "sessions.jsonl: line(s) 1 are not UTF-8 text, skipped" in capsys.readouterr().err
