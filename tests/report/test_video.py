"""Videos: a run's saved trajectory replayed to MP4, checked by decoding the file."""

from __future__ import annotations

import math
from pathlib import Path

import imageio_ffmpeg
import numpy as np
import pytest

from antnav.brain import make_brain
from antnav.cli import main
from antnav.report.video import consumed_targets, run_video
from antnav.runs.results import EventTable
from antnav.world import Simulation, load_world

VIEW = (400, 400)  # antnav.world.render.VIEW_SIZE, two of them side by side


def decode(path):
    """(frame count, (width, height)) of an MP4, by decoding every frame."""
    frames = imageio_ffmpeg.read_frames(str(path))
    meta = next(frames)
    width, height = meta["size"]
    count = 0
    for raw in frames:
        assert len(raw) == width * height * 3
        count += 1
    return count, (width, height)


def table(rows):
    cols = list(zip(*rows, strict=True)) if rows else [(), (), (), (), ()]
    return EventTable(
        iteration=np.array(cols[0], dtype=np.int64),
        kind=np.array(cols[1], dtype=str),
        x=np.array(cols[2], dtype=float),
        y=np.array(cols[3], dtype=float),
        object=np.array(cols[4], dtype=str),
    )


def test_consumed_targets_follow_the_world_event_book():
    # Independent of the replay rule: the Simulation's own mocap states after each sense().
    spec = load_world("rich")
    sim = Simulation(spec)
    brain = make_brain("system2", seeds=[1])
    hidden_after, rows = [], []
    for _ in range(500):
        obs = sim.sense()
        rows += [(e.iteration, e.kind, e.x, e.y, e.object) for e in sim.events]
        z = sim.data.mocap_pos[sim.index.target_mocap, 2]
        hidden = np.flatnonzero(z < -1.0)  # moved below the floor (MODEL R8)
        hidden_after.append(int(hidden[0]) if len(hidden) else -1)
        sim.act(float(brain.step(obs)[0]))
    events = table(rows)
    assert (events.kind == "capture").sum() >= 2  # the check needs target changes
    frames = np.arange(1, 501)  # what sense(n) leaves is what frame n + 1 shows
    replayed = consumed_targets(frames, events, spec.target_names, 500)
    assert replayed.tolist() == hidden_after


def test_a_lone_target_comes_back_after_single_return_iterations():
    events = table([(10, "capture", 0.0, 0.0, "t"), (12, "collision", 0.0, 0.0, "wall")])
    frames = np.arange(8, 18)
    consumed = consumed_targets(frames, events, ["t"], single_return=5)
    # captured at 10 (still seen in frame 10), gone for 11..14, back at 15 = 10 + 5
    assert consumed.tolist() == [-1, -1, -1, 0, 0, 0, 0, -1, -1, -1]


@pytest.mark.slow
def test_run_video_has_one_frame_per_n_iterations(tmp_path, capsys):
    out = tmp_path / "run"
    args = ["run", "--world", "empty", "--iterations", "60", "--seed", "1", "--out", out]
    assert main([*map(str, args), "--video", "--video-every", "7"]) == 0
    path = out / "video.mp4"
    assert str(path) in capsys.readouterr().out
    assert decode(path) == (math.ceil(61 / 7), (2 * VIEW[0], VIEW[1]))  # pose rows 0…60
    # antnav report DIR --video replays the same saved trajectory, into DIR/video.mp4
    path.unlink()
    assert main(["report", str(out), "--video", "--video-every", "20"]) == 0
    assert decode(path) == (4, (2 * VIEW[0], VIEW[1]))  # rows 0, 20, 40, 60
    assert not list(out.glob(".*partial*"))


@pytest.mark.slow
def test_video_to_a_named_file(tmp_path):
    path = tmp_path / "clip.mp4"
    args = ["run", "--iterations", "9", "--seed", "2", "--out", str(tmp_path / "r")]
    assert main([*args, "--video", str(path), "--video-every", "1"]) == 0
    assert decode(path) == (10, (2 * VIEW[0], VIEW[1]))
    assert not (tmp_path / "r" / "video.mp4").exists()


@pytest.mark.parametrize(
    ("flags", "message"),
    [
        (["--video", "clip.avi"], ".mp4"),
        (["--video", "no/such/folder/clip.mp4"], "does not exist"),
        (["--video-every", "3"], "needs --video"),
        (["--video", "--video-every", "0"], "--video-every"),
        (["--video", "/proc/clip.mp4"], "--video /proc/clip.mp4: folder /proc is not writable"),
        (["--video", "v" * 300 + ".mp4"], "too long, a name of 304 bytes"),
    ],
)
def test_bad_video_flags_exit_2_before_running(tmp_path, capsys, flags, message):
    out = tmp_path / "r"
    args = ["run", "--iterations", "5", "--seed", "1", "--out", str(out)]
    try:
        code = main([*args, *flags])
    except SystemExit as error:  # argparse's own errors
        code = error.code
    assert code == 2
    assert message in capsys.readouterr().err
    assert not out.exists()  # nothing was run or written


@pytest.mark.slow  # 4.9 CPU-s: a suite and its video, bench/bench_tests.py
def test_suite_report_video_is_of_the_example_run(tmp_path):
    out = tmp_path / "suite"
    suite = tmp_path / "s.toml"
    suite.write_text('world = "empty"\nsystems = ["system1"]\nruns = 2\niterations = 30\n')
    assert main(["suite", str(suite), "--out", str(out), "--no-progress", "--no-report"]) == 0
    assert main(["report", str(out), "--video", "--example-run", "1", "--video-every", "10"]) == 0
    assert decode(out / "figures" / "empty_system1_run001_video.mp4")[0] == 4


def test_a_run_directory_with_unreadable_files_is_a_clear_error(tmp_path):
    from antnav.report.video import VideoError

    with pytest.raises(VideoError, match="cannot read"):
        run_video(tmp_path)


def test_a_family_world_is_replayed_with_its_own_geometry(tmp_path):
    """A run in a larger empty world (MODEL R25): the replay loads the run's own world
    parameters, so every capture the run saved is a capture of that world's targets."""
    out = tmp_path / "big"
    args = ["run", "--iterations", "30", "--seed", "1", "--out", str(out)]
    assert main([*args, "--world-param", "arena_side=60", "--video", "--video-every", "10"]) == 0
    assert decode(out / "video.mp4") == (4, (2 * VIEW[0], VIEW[1]))


def test_another_target_return_rule_is_refused_before_the_run(tmp_path, capsys):
    out = tmp_path / "r"
    args = ["run", "--iterations", "30", "--seed", "1", "--out", str(out), "--video"]
    assert main([*args, "--world-set", "target_return=iterations"]) == 2
    assert "target_return" in capsys.readouterr().err
    assert not out.exists()


def test_a_video_that_cannot_be_written_is_one_line_naming_it():
    from antnav.report.video import VideoError, write_mp4

    frames = [np.zeros((16, 16, 3), dtype=np.uint8)] * 3
    with pytest.raises(VideoError, match=r"^/proc/clip.mp4: cannot write the video: ") as info:
        write_mp4(Path("/proc/clip.mp4"), frames)
    assert "\n" not in str(info.value)


def test_a_renderer_failing_after_the_run_keeps_its_results(tmp_path, monkeypatch):
    from antnav.report.video import VideoError
    from antnav.world import gl_backend

    out = tmp_path / "run"
    assert main(["run", "--iterations", "20", "--seed", "1", "--out", str(out)]) == 0
    before = sorted(p.name for p in out.iterdir())
    monkeypatch.setattr(gl_backend, "refused", "bogus")  # as if MUJOCO_GL=bogus
    with pytest.raises(VideoError, match="MUJOCO_GL='bogus' is not an OpenGL backend"):
        run_video(out)
    assert sorted(p.name for p in out.iterdir()) == before


def test_frames_say_their_iteration_and_the_counts_so_far():
    from antnav.report.video import CAPTION_HEIGHT, caption, frame_counts, stamp

    events = table(
        [
            (3, "collision", 0.0, 0.0, "wall"),
            (5, "capture", 0.0, 0.0, "t"),
            (5, "collision", 0.0, 0.0, "wall"),
            (8, "monotony", 0.0, 0.0, ""),
        ]
    )
    counts = frame_counts(np.array([0, 3, 5, 9]), events)
    # an event found at iteration i is counted from frame i on
    assert counts["collision"].tolist() == [0, 1, 2, 2]
    assert counts["capture"].tolist() == [0, 0, 1, 1]
    assert counts["monotony"].tolist() == [0, 0, 0, 1]
    assert caption(9, 2, 1, 1) == ("iteration 9   collisions 2   captures 1   monotony events 1")
    frame = np.full((100, 800, 3), 245, dtype=np.uint8)  # a video frame: two 400 px views
    out = stamp(frame, caption(9, 2, 1, 1))
    assert out.shape == frame.shape and out.dtype == np.uint8
    band = out[:CAPTION_HEIGHT]
    assert (band == 255).all(axis=2).any()  # white text …
    assert (band[:, -1] == 30).all()  # … on the dark band, across the whole width
    np.testing.assert_array_equal(out[CAPTION_HEIGHT:], frame[CAPTION_HEIGHT:])  # rest as is


def test_a_run_video_carries_the_caption_band(tmp_path):
    from antnav.report.video import CAPTION_HEIGHT

    out = tmp_path / "run"
    args = ["run", "--world", "empty", "--iterations", "20", "--seed", "1", "--out", out]
    assert main([*map(str, args), "--video", "--video-every", "10"]) == 0
    frames = imageio_ffmpeg.read_frames(str(out / "video.mp4"))
    width, height = next(frames)["size"]
    first = np.frombuffer(next(frames), dtype=np.uint8).reshape(height, width, 3)
    # the band is dark (H.264 blurs its edge), the world below it light
    assert first[2 : CAPTION_HEIGHT - 2, -20:].mean() < 60
    assert first[CAPTION_HEIGHT + 40 : CAPTION_HEIGHT + 60, 100:120].mean() > 150


TICKER = """
import numpy as np

def make(batch, seeds):
    class Ticker:
        def step(self, observation):
            return np.full(batch, 3.0)
        def events(self):  # its own kind, every step: events.csv holds them beside the world's
            return {"tick": np.ones(batch, dtype=bool)}
    return Ticker()
"""


@pytest.mark.slow  # 4.5 CPU-s: two videos, bench/bench_tests.py
def test_a_controllers_run_and_its_suite_are_replayed(tmp_path):
    (tmp_path / "ticker.py").write_text(TICKER)
    out = tmp_path / "run"
    args = ["run", "--controller", f"{tmp_path / 'ticker.py'}:make", "--iterations", "30"]
    assert main([*args, "--seed", "1", "--out", str(out), "--video", "--video-every", "10"]) == 0
    assert "tick" in (out / "events.csv").read_text()
    assert decode(out / "video.mp4") == (4, (2 * VIEW[0], VIEW[1]))  # pose rows 0, 10, 20, 30
    suite = tmp_path / "s.toml"
    suite.write_text(
        'world = "empty"\nsystems = ["ticker"]\nruns = 1\niterations = 20\n'
        '[controllers.ticker]\nfactory = "ticker.py:make"\n'
    )
    folder = tmp_path / "suite"
    assert main(["suite", str(suite), "--out", str(folder), "--no-progress", "--no-report"]) == 0
    assert main(["report", str(folder), "--video", "--video-every", "10"]) == 0
    assert decode(folder / "figures" / "empty_ticker_run000_video.mp4")[0] == 3  # 0, 10, 20
