"""``antnav view``: which command it runs, and what it says when it cannot."""

from __future__ import annotations

import sys

import pytest

from antnav.recording import open_viewer, viewer
from antnav.recording.viewer import has_display, resolve_recording


@pytest.fixture
def recording(tmp_path):
    path = tmp_path / "run.rrd"
    path.write_bytes(b"stand-in: the viewer is not started in these tests")
    return path


@pytest.fixture
def calls(monkeypatch):
    seen = []

    def fake_call(command, env):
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
