"""``antnav view``: which command it runs, and what it says when it cannot."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

from antnav.recording import open_viewer, viewer
from antnav.recording.viewer import has_display, resolve_recording


@pytest.fixture
def recording(tmp_path):
    path = tmp_path / "run.rrd"
    # A rerun file's first bytes, then a stand-in: the viewer is not started in these tests.
    path.write_bytes(b"RRF2 stand-in: the viewer is not started in these tests")
    return path


@pytest.fixture
def calls(monkeypatch):
    seen = []

    def fake_call(command, env, preexec_fn=None):
        seen.append((command, env))
        return 0

    monkeypatch.setattr(viewer.subprocess, "call", fake_call)
    monkeypatch.setattr(viewer, "rerun_executable", lambda: "/opt/rerun")
    return seen


def test_a_run_directory_means_its_run_rrd(recording):
    assert resolve_recording(recording.parent) == recording
    assert resolve_recording(recording) == recording


def test_a_directory_without_a_recording_is_named(tmp_path):
    with pytest.raises(FileNotFoundError, match=f"{tmp_path} holds no run.rrd"):
        resolve_recording(tmp_path)


def test_a_missing_recording_exits_2_with_a_message(tmp_path, capsys, calls):
    assert open_viewer(tmp_path / "nope.rrd") == 2
    assert "nope.rrd" in capsys.readouterr().err
    assert calls == []


def test_without_a_display_the_native_viewer_is_refused(recording, monkeypatch, capsys, calls):
    monkeypatch.setattr(sys, "platform", "linux")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert open_viewer(recording) == 3
    err = capsys.readouterr().err
    assert "no display" in err and "--web" in err
    assert calls == []


def test_the_native_viewer_opens_the_file_with_analytics_off(recording, monkeypatch, calls):
    monkeypatch.setattr(sys, "platform", "linux")
    monkeypatch.setenv("DISPLAY", ":0")
    assert open_viewer(recording.parent) == 0
    ((command, env),) = calls
    assert command == ["/opt/rerun", str(recording)]
    assert env["CI"] == "1" and env["DISPLAY"] == ":0"


def test_the_web_viewer_needs_no_display(recording, monkeypatch, calls):
    monkeypatch.setattr(sys, "platform", "linux")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert open_viewer(recording, web=True) == 0
    ((command, env),) = calls
    # --serve-web: serve only; --web-viewer would also open a browser here, writing its
    # profile into the home
    assert command[:2] == ["/opt/rerun", "--serve-web"] and command[-1] == str(recording)
    # This machine only, unless asked: nobody else on the network can read the run.
    assert command[command.index("--bind") + 1] == "127.0.0.1"
    assert env["CI"] == "1"


def test_the_web_viewer_says_where_it_listens(recording, monkeypatch, calls, capsys):
    monkeypatch.setattr(sys, "platform", "linux")
    assert open_viewer(recording, web=True, bind="0.0.0.0") == 0
    ((command, _),) = calls
    assert command[command.index("--bind") + 1] == "0.0.0.0"
    err = capsys.readouterr().err
    assert "http://0.0.0.0:9090/?url=rerun%2Bhttp%3A%2F%2F0.0.0.0%3A9876%2Fproxy" in err


def test_no_rerun_executable_exits_3(recording, monkeypatch, capsys):
    monkeypatch.setattr(viewer, "rerun_executable", lambda: None)
    assert open_viewer(recording, web=True) == 3
    assert "not installed" in capsys.readouterr().err


def test_display_detection():
    if sys.platform.startswith("linux"):
        assert has_display({"DISPLAY": ":1"})
        assert has_display({"WAYLAND_DISPLAY": "wayland-0"})
        assert not has_display({})


def test_a_file_that_is_not_a_recording_exits_2_naming_it(tmp_path, capsys, calls):
    path = tmp_path / "notes.rrd"
    path.write_text("hello\n")
    assert open_viewer(path, web=True) == 2
    err = capsys.readouterr().err
    assert f"{path}: not a rerun recording" in err
    assert calls == []


def _free_ports() -> int:
    """A port N with N and N + 1 free on 127.0.0.1."""
    import socket

    for _ in range(50):
        with socket.socket() as probe:
            probe.bind(("127.0.0.1", 0))
            port = probe.getsockname()[1]
        if port < 65534 and viewer.taken_port("127.0.0.1", (port, port + 1)) is None:
            return port
    pytest.skip("no two free ports")


def test_a_taken_port_is_named_before_the_viewer_starts(recording, capsys, calls):
    import socket

    port = _free_ports()
    with socket.socket() as other:  # another program listens on N + 1
        other.bind(("127.0.0.1", port + 1))
        other.listen()
        assert open_viewer(recording, web=True, port=port) == 2
    err = capsys.readouterr().err
    assert f"port {port + 1} on 127.0.0.1 is taken" in err and "--port" in err
    assert calls == []


def test_port_chooses_both_ports(recording, calls, capsys):
    port = _free_ports()
    assert open_viewer(recording, web=True, port=port) == 0
    ((command, _),) = calls
    assert command[command.index("--web-viewer-port") + 1] == str(port)
    assert command[command.index("--port") + 1] == str(port + 1)
    assert f"http://localhost:{port}/" in capsys.readouterr().err


def test_port_without_web_exits_2(recording, capsys):
    from antnav.cli import main

    assert main(["view", str(recording), "--port", "9000"]) == 2
    assert "--port 9000: only the web viewer" in capsys.readouterr().err


def test_the_viewer_runs_the_binary_not_the_python_wrapper():
    """The ``rerun`` console script is a Python wrapper that starts the binary as its own
    child; killing the wrapper would leave the binary serving."""
    path = viewer.rerun_executable()
    if path is None:
        pytest.skip("rerun is not installed")
    with open(path, "rb") as handle:
        assert not handle.read(2) == b"#!", f"{path} is a script"


def _children(pid: int) -> list[int]:
    found = []
    for name in os.listdir("/proc"):
        if name.isdigit():
            try:
                with open(f"/proc/{name}/stat") as stat:
                    fields = stat.read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                found.append(int(name))
    return found


def _alive(pid: int) -> bool:
    """Whether ``pid`` runs (a zombie, dead but not yet reaped, does not)."""
    try:
        with open(f"/proc/{pid}/stat") as stat:
            return stat.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


@pytest.fixture(scope="module")
def recorded_run(tmp_path_factory) -> Path:
    """A real run with its recording, made once for the viewer's kill tests (the viewer
    only reads it)."""
    from antnav.cli import main

    if viewer.rerun_executable() is None:
        pytest.skip("rerun is not installed")
    run = tmp_path_factory.mktemp("viewed") / "run"
    assert main(["run", "--iterations", "20", "--seed", "1", "--out", str(run), "--record"]) == 0
    return run


@pytest.mark.slow  # 9.2 CPU-s for the three: a real viewer each, bench/bench_tests.py
@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
@pytest.mark.parametrize("sig", ["SIGKILL", "SIGTERM", "SIGINT"])
def test_the_web_viewer_dies_with_antnav_view(recorded_run, sig):
    """A real ``antnav view --web``: after kill -9 (or kill, or a SIGINT to it alone) its
    rerun child is gone within seconds, and its ports with it."""
    import signal
    import subprocess
    import time

    run = recorded_run
    port = _free_ports()
    children = []
    # A process started with SIGINT ignored keeps ignoring it (Python installs its handler
    # only over the default), and an earlier test can leave this process so: start the
    # viewer with the default, as a terminal would.
    parent = subprocess.Popen(
        [sys.executable, "-m", "antnav.cli", "view", str(run), "--web", "--port", str(port)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not children:
            children = _children(parent.pid)
            time.sleep(0.1)
        assert children, "antnav view started no viewer"
        while time.monotonic() < deadline and viewer.taken_port("127.0.0.1", (port,)) is None:
            time.sleep(0.1)  # serving
        parent.send_signal(getattr(signal, sig))
        parent.wait(timeout=30)
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline and any(_alive(c) for c in children):
            time.sleep(0.1)
        assert not any(_alive(c) for c in children), f"the viewer outlived a {sig}"
        if sig == "SIGTERM":
            assert parent.returncode == 143  # as every antnav command (CHANGELOG)
    finally:
        if parent.poll() is None:
            parent.kill()
        for child in children:  # re-parented by now: only their pids find them
            if _alive(child):
                os.kill(child, signal.SIGKILL)


@pytest.mark.parametrize(("stop", "code", "said"), [("term", 143, "terminated"), ("int", 130, "")])
def test_a_stopped_view_exits_as_the_other_commands_do(
    recording, monkeypatch, capsys, stop, code, said
):
    """SIGTERM while the viewer runs (the CLI raises Terminated in the main thread) exits 143
    as CHANGELOG says, Ctrl-C 130; before, both were 130."""
    from antnav import cli

    def stopped(command, env, preexec_fn=None):
        raise cli.Terminated() if stop == "term" else KeyboardInterrupt()

    monkeypatch.setattr(viewer.subprocess, "call", stopped)
    monkeypatch.setattr(viewer, "rerun_executable", lambda: "/opt/rerun")
    monkeypatch.setattr(sys, "platform", "linux")
    monkeypatch.setenv("DISPLAY", ":0")
    assert cli.main(["view", str(recording)]) == code
    assert said in capsys.readouterr().err
