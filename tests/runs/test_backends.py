"""Dead workers and a dead driver (issue 14).

A worker killed with SIGKILL costs only the batch it held, which is run again on a fresh
worker; a driver killed with SIGKILL takes every process of its suite with it (workers,
multiprocessing's resource tracker, a local Ray instance). The runs are short so the
tests stay fast; the kills are placed by the workers' own messages (a batch has started,
a batch has made progress), not by timing, so they hold on a loaded machine.
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pytest

from antnav.runs import backends
from antnav.runs.backends import BatchTask, run_local, run_serial
from antnav.runs.spec import RunSpec
from antnav.runs.suite import load_suite

ROOT = Path(__file__).resolve().parents[2]


def _tasks(n=4, iterations=600):
    specs = [
        RunSpec("empty", "system1", "kinematic", seed, seed % 3, iterations) for seed in range(n)
    ]
    return [BatchTask(k, (spec,)) for k, spec in enumerate(specs)]


class Killer:
    """on_start / on_progress hooks that SIGKILL the worker holding ``batch`` mid-batch.

    ``times``: how many of that batch's workers to kill (each on its first progress report,
    i.e. after about 1/200 of the batch, so it is certainly mid-batch).
    """

    def __init__(self, batch: int, times: int = 1):
        self.batch, self.times = batch, times
        self.starts: dict[int, list[int]] = {}
        self.killed: list[int] = []

    def on_start(self, batch_id: int, pid: int) -> None:
        self.starts.setdefault(batch_id, []).append(pid)

    def on_progress(self, batch_id: int, done: int) -> None:
        pids = self.starts.get(batch_id, [])
        if batch_id == self.batch and len(self.killed) < self.times and pids[-1] not in self.killed:
            os.kill(pids[-1], signal.SIGKILL)
            self.killed.append(pids[-1])


def _same(a, b) -> bool:
    return (
        a.counts == b.counts
        and np.array_equal(a.poses, b.poses, equal_nan=True)
        and a.events == b.events
    )


@pytest.mark.slow
def test_a_dead_worker_costs_only_its_batch_which_is_run_again():
    tasks = _tasks()
    killer = Killer(batch=1)
    outcomes = {o.batch_id: o for o in run_local(tasks, 2, killer.on_progress, killer.on_start)}
    reference = {o.batch_id: o for o in run_serial(tasks, lambda b, d: None)}

    assert sorted(outcomes) == [0, 1, 2, 3]
    assert all(o.error is None for o in outcomes.values())
    assert len(killer.killed) == 1
    # Only batch 1 ran twice, on two different processes; every other batch once.
    assert len(killer.starts[1]) == 2 and killer.starts[1][0] != killer.starts[1][1]
    assert all(len(killer.starts[b]) == 1 for b in (0, 2, 3))
    for b in reference:
        assert _same(outcomes[b].results[0], reference[b].results[0]), b


@pytest.mark.slow
def test_a_batch_whose_workers_keep_dying_is_reported_failed_and_the_rest_go_on():
    tasks = _tasks(n=3, iterations=400)
    killer = Killer(batch=0, times=2)
    outcomes = {o.batch_id: o for o in run_local(tasks, 2, killer.on_progress, killer.on_start)}
    assert len(killer.starts[0]) == 2
    assert outcomes[0].results is None
    assert "died (killed by SIGKILL), 2 times" in outcomes[0].error
    assert outcomes[1].error is None and outcomes[2].error is None


@pytest.mark.slow
def test_a_suite_with_a_killed_worker_equals_an_undisturbed_one(tmp_path, monkeypatch):
    from antnav.runs.schedule import run_suite

    path = tmp_path / "s.toml"
    path.write_text(
        'name = "k"\nworld = "empty"\nsystems = ["system1"]\nruns = 4\niterations = 500\n'
        "batch_size = 1\n"
    )
    suite = load_suite(path)
    quiet = run_suite(suite, tmp_path / "quiet", workers=1)  # in this process: no workers

    killer = Killer(batch=2)
    real = backends.run_local

    def run_local_with_a_kill(tasks, workers, on_progress):
        def progress(batch_id, done):
            killer.on_progress(batch_id, done)
            on_progress(batch_id, done)

        return real(tasks, workers, progress, killer.on_start)

    monkeypatch.setattr(backends, "run_local", run_local_with_a_kill)
    killed = run_suite(suite, tmp_path / "killed", workers=2)

    assert killer.killed and killed.ok and quiet.ok
    assert killed.finished == quiet.finished == 4
    for run in suite.planned_runs():
        for name in ("events.csv", "trajectory.npz"):
            a = (tmp_path / "quiet" / run.relpath / name).read_bytes()
            b = (tmp_path / "killed" / run.relpath / name).read_bytes()
            assert a == b, (run.relpath, name)


# --- the driver killed -----------------------------------------------------------------


def _session_processes(sid: int) -> set[int]:
    """Live (non-zombie) processes of session ``sid``."""
    found = set()
    for name in os.listdir("/proc"):
        if not name.isdigit():
            continue
        try:
            with open(f"/proc/{name}/stat") as stat:
                fields = stat.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if fields[0] != "Z" and int(fields[3]) == sid:
            found.add(int(name))
    return found


def _describe(pids) -> dict:
    """What each pid runs and whether it carries the guardian's token (for the message)."""
    out = {}
    for pid in pids:
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                cmd = f.read().replace(b"\0", b" ").decode(errors="replace")[:120]
            with open(f"/proc/{pid}/environ", "rb") as f:
                marked = b"ANTNAV_RAY_GUARD=" in f.read()
        except OSError as error:
            cmd, marked = f"({error})", None
        out[pid] = (cmd, marked)
    return out


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as stat:
            return stat.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def _kill_driver_and_watch(tmp_path, backend: str, expected: int, env_extra=None):
    suite = tmp_path / "long.toml"
    # Long enough that nothing finishes before the kill (a few minutes of work).
    suite.write_text(
        'name = "long"\nworld = "empty"\nsystems = ["system1"]\nruns = 4\n'
        "iterations = 200000\nbatch_size = 1\n"
    )
    env = dict(os.environ, PYTHONPATH=str(ROOT), **(env_extra or {}))
    driver = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "antnav.cli",
            "suite",
            str(suite),
            "--out",
            str(tmp_path / "out"),
            "--workers",
            "2",
            "--backend",
            backend,
            "--no-progress",
        ],
        env=env,
        start_new_session=True,  # the suite's processes are its session: found by sid
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        deadline = time.monotonic() + 120
        procs = set()
        while time.monotonic() < deadline:
            procs = _session_processes(driver.pid)
            if len(procs) >= expected:
                break
            time.sleep(0.3)
        assert len(procs) >= expected, f"the suite did not start its processes: {procs}"
        time.sleep(2.0)  # let them get to work (the workers import MuJoCo, start batches)
        procs = _session_processes(driver.pid)
    finally:
        driver.kill()
        driver.wait()
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        left = {p for p in procs if _alive(p)} | _session_processes(driver.pid)
        if not left:
            break
        time.sleep(0.3)
    return procs, left


@pytest.mark.slow
@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_killing_the_driver_ends_its_workers_and_resource_tracker(tmp_path):
    # driver + resource tracker + 2 workers
    procs, left = _kill_driver_and_watch(tmp_path, "local", expected=4)
    assert len(procs) >= 4
    assert not left, f"survived the driver: {left}"


@pytest.mark.slow  # 5.7 CPU-s: a driver and its Ray instance, bench/bench_tests.py
@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_killing_the_driver_ends_its_local_ray_instance_and_removes_its_files(tmp_path):
    pytest.importorskip("ray")
    # Ray's socket paths must stay short: its temp folder goes under a short TMPDIR.
    temp = Path(tempfile.mkdtemp(prefix="an-", dir="/tmp"))
    try:
        # driver, GCS, raylet, agents, 2 workers at least
        _procs, left = _kill_driver_and_watch(
            tmp_path, "ray", expected=6, env_extra={"TMPDIR": str(temp)}
        )
        assert not left, f"survived the driver: {_describe(left)}"
        deadline = time.monotonic() + 30
        while any(temp.iterdir()) and time.monotonic() < deadline:
            time.sleep(0.3)  # the guardian removes Ray's folder after its sweep
        assert not any(temp.iterdir()), list(temp.rglob("*"))[:5]
    finally:
        shutil.rmtree(temp, ignore_errors=True)


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_the_guardian_finds_a_process_by_a_file_open_in_the_session_folder(tmp_path):
    """Ray's agents may overwrite their environment (setproctitle): a process without the
    token but with a log file open in Ray's folder is the guardian's too; one elsewhere not."""
    from antnav.runs.backends.guardian import marked_processes

    session, elsewhere = tmp_path / "session", tmp_path / "elsewhere"
    session.mkdir()
    elsewhere.mkdir()
    hold = (
        "import sys, time; f = open(sys.argv[1], 'w'); print('ready', flush=True); time.sleep(60)"
    )
    inside = subprocess.Popen(
        [sys.executable, "-c", hold, str(session / "agent.log")], stdout=subprocess.PIPE
    )
    outside = subprocess.Popen(
        [sys.executable, "-c", hold, str(elsewhere / "other.log")], stdout=subprocess.PIPE
    )
    try:
        assert inside.stdout.readline() == outside.stdout.readline() == b"ready\n"
        found = marked_processes("no-such-token", {os.getpid()}, str(session))
        assert inside.pid in found and outside.pid not in found
    finally:
        for process in (inside, outside):
            process.kill()
            process.wait()


def test_a_long_tmpdir_puts_ray_under_a_short_root(tmp_path, monkeypatch):
    """Ray's socket paths (AF_UNIX, at most 107 bytes) below a 60-character TMPDIR would
    be 60 + 20 + 64 bytes long; its folder goes under /tmp instead."""
    from antnav.runs import backends

    long = tmp_path / ("t" * max(1, 60 - len(str(tmp_path))))
    long.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(long))
    assert backends.ray_temp_root() == "/tmp"
    short = Path(tempfile.mkdtemp(prefix="an-", dir="/tmp"))
    try:
        monkeypatch.setattr(tempfile, "tempdir", str(short))
        assert backends.ray_temp_root() == str(short)  # the user's, when it fits
    finally:
        short.rmdir()


def test_no_short_root_is_refused_naming_tmpdir(tmp_path, monkeypatch):
    from antnav.runs import backends
    from antnav.runs.backends import ray_cluster

    long = tmp_path / ("t" * 80)
    long.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(long))
    monkeypatch.setattr(ray_cluster, "SHORT_TEMP_ROOTS", (str(long),))
    with pytest.raises(backends.RayUnavailable, match=f"TMPDIR {long} is too long"):
        backends.check_backend("ray")


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="Ray's AF_UNIX sockets")
@pytest.mark.slow  # over 5 CPU-s (measured 2026-12-24)
def test_a_ray_suite_runs_under_a_long_tmpdir(tmp_path):
    pytest.importorskip("ray")
    long = tmp_path / ("t" * 40)
    long.mkdir()
    suite = tmp_path / "s.toml"
    suite.write_text('world = "empty"\nsystems = ["system1"]\nruns = 1\niterations = 10\n')
    command = [sys.executable, "-m", "antnav.cli", "suite", str(suite)]
    command += ["--out", str(tmp_path / "o"), "--backend", "ray", "--workers", "1"]
    done = subprocess.run(
        [*command, "--no-progress", "--no-report"],
        env=dict(os.environ, PYTHONPATH=str(ROOT), TMPDIR=str(long)),
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    assert (tmp_path / "o" / "empty" / "system1" / "run_000" / "summary.json").is_file()
