"""Write failures: named before the run starts; a half-written recording is never passed as done."""

from __future__ import annotations

import re
import socket
from pathlib import Path

import numpy as np
import pytest
import rerun as rr

from antnav.recording import Recorder, RecordingError
from antnav.recording.sinks import grpc_address
from antnav.world import Event

from .fakes import FakeBrain, FakeSim, drive, fake_world, obs_of, run_result, run_spec


def test_a_path_under_a_file_fails_the_check_naming_it(tmp_path):
    blocker = tmp_path / "results.txt"
    blocker.write_text("not a directory")
    path = blocker / "run.rrd"
    with pytest.raises(RecordingError, match=f"cannot write recording {path}"):
        Recorder(path=path).check()


def test_a_directory_is_not_a_recording_file(tmp_path):
    with pytest.raises(RecordingError, match="it is a directory"):
        Recorder(path=tmp_path).check()


def test_the_check_leaves_no_file_behind_and_keeps_an_existing_one(tmp_path):
    fresh = tmp_path / "deep" / "er" / "run.rrd"
    Recorder(path=fresh).check()
    assert fresh.parent.is_dir() and not fresh.exists()
    old = tmp_path / "old.rrd"
    old.write_bytes(b"previous recording")
    Recorder(path=old).check()
    assert old.read_bytes() == b"previous recording"


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="needs Linux /dev/full")
def test_a_full_disk_fails_at_begin_naming_the_file():
    recorder = Recorder(path="/dev/full")
    recorder.check()  # it can be opened...
    with pytest.raises(RecordingError, match=r"/dev/full failed \(open\).*No space left"):
        drive(recorder, iterations=5)  # ...but not written: the batch never starts


def test_a_write_failure_mid_run_raises_from_the_iteration(tmp_path, monkeypatch):
    path = tmp_path / "run.rrd"
    recorder = Recorder(path=path, flush_every=8)
    sims, brain = [FakeSim()], FakeBrain(1)
    recorder.begin([run_spec()], fake_world(), brain)

    def full_disk(*args, **kwargs):
        raise RuntimeError("Failed to write: No space left on device (os error 28)")

    monkeypatch.setattr(recorder._stream, "send_columns", full_disk)
    with pytest.raises(RecordingError, match=f"{path} failed \\(write\\).*No space left"):
        for n in range(8):
            recorder.iteration(n, sims, obs_of(1), np.zeros(1), brain, [[]])


def test_a_recording_gone_before_the_end_is_an_error(tmp_path):
    path = tmp_path / "run.rrd"
    recorder = Recorder(path=path)
    sims, brain = [FakeSim()], FakeBrain(1)
    recorder.begin([run_spec()], fake_world(), brain)
    recorder.iteration(0, sims, obs_of(1), np.zeros(1), brain, [[]])
    path.unlink()  # e.g. a cleanup job removed the run directory's file
    result = run_result(run_spec())
    with pytest.raises(RecordingError, match="was not written"):
        recorder.end([result])


def test_counts_that_disagree_with_the_run_are_an_error(tmp_path):
    recorder = Recorder(path=tmp_path / "run.rrd")
    sims, brain = [FakeSim()], FakeBrain(1)
    recorder.begin([run_spec()], fake_world(), brain)
    recorder.iteration(0, sims, obs_of(1), np.zeros(1), brain, [[]])
    wall = Event(0, "collision", 0.0, 0.0, "wall_north")
    result = run_result(run_spec(), [wall] * 3)  # a run with 3 collisions the recorder never saw
    with pytest.raises(RecordingError, match="saw 0 collisions but the run reports 3"):
        recorder.end([result])


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_connect_without_a_viewer_fails_the_check_naming_the_address():
    url = f"rerun+http://127.0.0.1:{_free_port()}/proxy"
    with pytest.raises(RecordingError, match=re.escape(f"no rerun viewer listens at {url}")):
        Recorder(connect=url).check()


def test_connect_streams_to_a_listening_viewer(tmp_path):
    # A gRPC server from the SDK stands in for the viewer (`rerun` listens the same way).
    server = rr.RecordingStream("viewer-stand-in")
    url = server.serve_grpc(grpc_port=_free_port())
    try:
        recorder = Recorder(connect=url, path=tmp_path / "also.rrd")
        recorder.check()
        drive(recorder, iterations=20, batch=1)
        assert (tmp_path / "also.rrd").stat().st_size > 0
    finally:
        server.disconnect()


@pytest.mark.parametrize(
    ("url", "address"),
    [
        ("rerun+http://127.0.0.1:9876/proxy", ("127.0.0.1", 9876)),
        ("rerun+http://viewer.lan/proxy", ("viewer.lan", 9876)),
        ("rerun+https://example.org/proxy", ("example.org", 443)),
        ("rerun://10.0.0.2:1234/proxy", ("10.0.0.2", 1234)),
    ],
)
def test_viewer_addresses_are_understood(url, address):
    assert grpc_address(url) == address


@pytest.mark.parametrize("url", ["localhost:9876", "http://host/proxy", "rerun+http://:9/proxy"])
def test_other_addresses_are_refused_by_name(url):
    with pytest.raises(RecordingError, match=re.escape(repr(url))):
        grpc_address(url)
