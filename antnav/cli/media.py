"""What a run may make besides its files: the flags of its rerun recording and of its video.

``antnav run`` takes both groups (``--record``, ``--record-every``, ``--connect``;
``--video``, ``--video-every``), ``antnav report`` the video's (``--video`` without a file).
The flags are read here into plain values, checked before the run starts, and handed to the
recording layer (:class:`antnav.recording.Recorder`) and the report's videos
(:mod:`antnav.report.video`), which know no flag.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from antnav.cli.common import UsageError, positive

#: ``--record`` or ``--video`` given without a file: the file goes beside the run's results.
BESIDE_RESULTS = ""


def add_record_arguments(parser: argparse.ArgumentParser) -> None:
    """``--record [FILE.rrd]``, ``--record-every N``, ``--connect [ADDR]`` (``antnav run``)."""
    from antnav.recording.recorder import DEFAULT_CONNECT_URL
    from antnav.recording.viewer import RUN_RECORDING_NAME

    group = parser.add_argument_group("recording (rerun)")
    group.add_argument(
        "--record",
        nargs="?",
        const=BESIDE_RESULTS,
        default=None,
        metavar="FILE.rrd",
        help=f"write a rerun recording of the run (default: DIR/{RUN_RECORDING_NAME})",
    )
    group.add_argument(
        "--record-every",
        type=positive,
        default=1,
        metavar="N",
        help="record the per-iteration data every N iterations, the 67 rays every 10·N and the "
        "RR and AR weights every 500·N (events are always kept; default 1)",
    )
    group.add_argument(
        "--connect",
        nargs="?",
        const=DEFAULT_CONNECT_URL,
        default=None,
        metavar="ADDR",
        help=f"stream the recording to a running rerun viewer (default {DEFAULT_CONNECT_URL})",
    )


def recorder_from_args(args: argparse.Namespace, run_dir: Path):
    """The Recorder that ``antnav run``'s options ask for, or None when they ask for none.

    ``--record`` alone writes ``run_dir/run.rrd``; ``--record FILE`` writes FILE
    (relative to the working directory); ``--connect`` streams to a viewer, and
    may be combined with ``--record``. The Recorder is checked (writable path,
    viewer listening) before it is returned, so a bad path fails before the run
    starts, with a RecordingError naming it.
    """
    record, connect, every = args.record, args.connect, args.record_every
    if record is None and connect is None:
        if every != 1:
            raise UsageError(
                f"--record-every {every} needs --record or --connect (nothing is being recorded)"
            )
        return None
    from antnav.recording.recorder import Recorder
    from antnav.recording.viewer import RUN_RECORDING_NAME

    path = None
    if record is not None:
        path = Path(run_dir) / RUN_RECORDING_NAME if record == BESIDE_RESULTS else Path(record)
    name = f"antnav {Path(run_dir).name}"
    recorder = Recorder(path=path, connect=connect, every=every, recording_name=name)
    recorder.check()
    return recorder


def add_video_arguments(parser: argparse.ArgumentParser, report: bool = False) -> None:
    """``--video [FILE.mp4]`` (``antnav run``) or ``--video`` (``antnav report``), and
    ``--video-every N``."""
    from antnav.report.video import DEFAULT_EVERY, FPS, VIDEO_NAME

    group = parser.add_argument_group("video (MuJoCo offscreen, MP4)")
    if report:
        group.add_argument(
            "--video",
            action="store_true",
            help="also render the example run's saved trajectory to MP4 (no re-run): "
            f"a run's DIR/{VIDEO_NAME}, a suite's figures/WORLD_SYSTEM_runK_video.mp4",
        )
    else:
        group.add_argument(
            "--video",
            nargs="?",
            const=BESIDE_RESULTS,
            default=None,
            metavar="FILE.mp4",
            help=f"render the run to MP4, the world from above beside a camera following the "
            f"robot (default: DIR/{VIDEO_NAME})",
        )
    group.add_argument(
        "--video-every",
        type=positive,
        default=DEFAULT_EVERY,
        metavar="N",
        help=f"one video frame every N iterations (default {DEFAULT_EVERY}; {FPS} frames/s)",
    )


def video_path_from_args(args: argparse.Namespace, run_dir: Path) -> Path | None:
    """The MP4 that ``antnav run``'s ``--video`` asks for, or None; checked before the run
    (a ``.mp4`` name in an existing, writable folder, a video encoder and a renderer), so
    a bad path fails first."""
    from antnav.report.video import DEFAULT_EVERY, VIDEO_NAME
    from antnav.runs.outdir import name_too_long, probe_write, shown_path

    video, every = args.video, args.video_every
    if video is None:
        if every != DEFAULT_EVERY:
            raise UsageError(f"--video-every {every} needs --video (no video is being made)")
        return None
    path = Path(run_dir) / VIDEO_NAME if video == BESIDE_RESULTS else Path(video)
    if path.suffix.lower() != ".mp4":
        raise UsageError(f"--video {video}: the file must end in .mp4")
    too_long = name_too_long(path)
    if too_long is not None:
        raise UsageError(f"--video {shown_path(str(path))}: too long, {too_long}")
    folder = path.parent
    if video != BESIDE_RESULTS and not folder.is_dir():
        raise UsageError(f"--video {video}: folder {folder} does not exist")
    if path.is_dir():
        raise UsageError(f"--video {video}: {path} is a directory")
    if folder.is_dir():
        try:
            probe_write(folder, suffix=".mp4")
        except OSError as error:
            raise UsageError(
                f"--video {video or path}: folder {folder} is not writable ({error.strerror})"
            ) from None
    from antnav.report.video import VideoError, check_encoder

    try:
        check_encoder()
    except VideoError as error:
        raise UsageError(f"--video {error}") from None
    check_video_renderer()
    return path


def check_video_renderer() -> None:
    """UsageError now, before a run or report, when MuJoCo cannot render here (MUJOCO_GL)."""
    from antnav.report.video import VideoError, check_renderer

    try:
        check_renderer()
    except VideoError as error:
        raise UsageError(f"--video: {error}") from None
