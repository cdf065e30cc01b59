"""The recording options of ``antnav run`` and the ``antnav view`` command."""

from __future__ import annotations

import argparse

import pytest

from antnav.cli import build_parser
from antnav.cli.common import UsageError
from antnav.cli.media import add_record_arguments, recorder_from_args
from antnav.recording import RecordingError, viewer
from antnav.recording.recorder import DEFAULT_CONNECT_URL


def _parse(*argv):
    parser = argparse.ArgumentParser(prog="antnav run")
    add_record_arguments(parser)
    return parser.parse_args(list(argv))


def test_no_recording_options_means_no_recorder(tmp_path):
    assert recorder_from_args(_parse(), tmp_path) is None


def test_record_alone_writes_beside_the_results(tmp_path):
    recorder = recorder_from_args(_parse("--record"), tmp_path / "run-dir")
    assert recorder.path == tmp_path / "run-dir" / "run.rrd"
    assert recorder.every == 1 and recorder.connect is None
    assert (tmp_path / "run-dir").is_dir()  # checked: the directory can hold it


def test_record_to_a_file_with_thinning(tmp_path):
    recorder = recorder_from_args(
        _parse("--record", str(tmp_path / "x.rrd"), "--record-every", "10"), tmp_path
    )
    assert recorder.path == tmp_path / "x.rrd" and recorder.every == 10


def test_connect_defaults_to_the_local_viewer():
    args = _parse("--connect")
    assert args.connect == DEFAULT_CONNECT_URL and args.record is None


@pytest.mark.parametrize("value", ["0", "-3", "ten"])
def test_record_every_must_be_a_positive_whole_number(value, capsys):
    with pytest.raises(SystemExit):
        _parse("--record", "--record-every", value)
    err = capsys.readouterr().err
    assert "--record-every" in err and "whole number >= 1" in err and value in err


def test_record_every_without_a_recording_is_an_error(tmp_path):
    with pytest.raises(UsageError, match="--record-every 5 needs --record or --connect"):
        recorder_from_args(_parse("--record-every", "5"), tmp_path)


def test_an_unwritable_record_path_fails_before_the_run(tmp_path):
    (tmp_path / "file").write_text("")
    with pytest.raises(RecordingError, match=r"cannot write recording .*file/run\.rrd"):
        recorder_from_args(_parse("--record", str(tmp_path / "file" / "run.rrd")), tmp_path)


def test_view_command_calls_the_viewer(tmp_path, monkeypatch):
    seen = []
    monkeypatch.setattr(
        viewer,
        "open_viewer",
        lambda target, web, bind, port=None: seen.append((target, web, bind)) or 7,
    )
    parser = build_parser()
    args = parser.parse_args(["view", str(tmp_path), "--web"])
    assert args.func(args) == 7
    assert seen == [(tmp_path, True, "127.0.0.1")]  # this machine only, unless --bind
    args = parser.parse_args(["view", str(tmp_path), "--web", "--bind", "::"])
    assert args.func(args) == 7
    assert seen[-1] == (tmp_path, True, "::")


@pytest.mark.parametrize(
    ("flags", "message"),
    [
        (["--bind", "::"], "--bind ::: only the web viewer (--web) listens"),
        (["--web", "--bind", "here"], "--bind 'here': not an IP address"),
        (["--port", "9000"], "--port 9000: only the web viewer (--web) listens"),
    ],
)
def test_view_flags_the_viewer_would_ignore_exit_2_naming_them(tmp_path, capsys, flags, message):
    from antnav.cli import main

    assert main(["view", str(tmp_path), *flags]) == 2
    assert f"antnav view: error: {message}" in capsys.readouterr().err


def test_view_port_must_leave_room_for_the_data_port(capsys):
    with pytest.raises(SystemExit):
        build_parser().parse_args(["view", "x.rrd", "--web", "--port", "65535"])
    assert "expected a port from 1 to 65534, got 65535" in capsys.readouterr().err


def test_antnav_run_record_writes_the_recording_beside_the_results(tmp_path, capsys):
    from antnav.cli import main
    from antnav.recording import entities as ent
    from antnav.recording.readback import read_recording

    out = tmp_path / "run"
    argv = ["run", "--iterations", "150", "--seed", "3", "--out", str(out), "--record"]
    assert main([*argv, "--record-every", "5"]) == 0
    assert (out / "summary.json").is_file()
    back = read_recording(out / "run.rrd", components={"Scalars:scalars"})
    assert back[ent.ROBOT].times.tolist() == list(range(0, 150, 5))
    assert str(out / "run.rrd") in capsys.readouterr().out


def test_antnav_run_with_an_unwritable_recording_never_starts(tmp_path, capsys):
    from antnav.cli import main

    (tmp_path / "blocker").write_text("a file, not a directory")
    out = tmp_path / "run"
    bad = tmp_path / "blocker" / "run.rrd"
    argv = ["run", "--iterations", "50", "--seed", "0", "--out", str(out), "--record", str(bad)]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert f"cannot write recording {bad}" in err
    assert not (out / "summary.json").exists()  # never reported as done


def test_antnav_run_whose_recording_fails_is_not_done(tmp_path, capsys, monkeypatch):
    import rerun as rr

    from antnav.cli import main
    from antnav.recording import entities as ent

    real = rr.RecordingStream.send_columns

    def disk_full(self, entity, *args, **kwargs):
        if entity == ent.ROBOT:
            raise RuntimeError("Failed to write: No space left on device (os error 28)")
        return real(self, entity, *args, **kwargs)

    monkeypatch.setattr(rr.RecordingStream, "send_columns", disk_full)
    out = tmp_path / "run"
    argv = ["run", "--iterations", "300", "--seed", "0", "--out", str(out), "--record"]
    assert main(argv) != 0
    assert "No space left" in capsys.readouterr().err
    assert not (out / "summary.json").exists()
