"""Videos of runs: a saved trajectory replayed through MuJoCo's offscreen renderer, to MP4.

``antnav run ... --video [FILE.mp4]`` and ``antnav report DIR --video`` both replay a run's
saved files (``trajectory.npz``, ``events.csv``, ``summary.json``); nothing is re-run, so
a video is the run's own trajectory, bit for bit. Every frame is the world from above
beside a camera following the robot (:class:`antnav.world.render.SceneCamera`), one frame
every N iterations, its iteration and the run's counts so far (collisions, captures,
monotony events) written across its top. The targets' states (MODEL R8) are rebuilt from
the capture events.
Encoded with the ffmpeg shipped by ``imageio-ffmpeg`` (H.264, yuv420p), in the ``video``
extra.

Under the dynamic drive the frames show the saved planar pose (x, y, heading), which is
the dynamic robot's whole pose: it is held upright (docs/MODEL.md, "Dynamic robot
upright"); its wheel angles are not saved and are drawn at rest.
"""

from __future__ import annotations

import contextlib
import os
from pathlib import Path

import numpy as np

from antnav.errors import AntnavError
from antnav.runs.layout import SUITE_JSON, run_dir_of
from antnav.runs.results import EventTable, read_events, read_poses, read_summary

VIDEO_NAME = "video.mp4"
"""A run's video, beside its results, unless ``--video FILE`` names another."""
DEFAULT_EVERY = 10
"""One frame every this many iterations (1 s of simulated time, MODEL R1)."""
FPS = 30
"""Frames per second of the MP4: 30 frames of 10 iterations are 30 s of simulated time."""


class VideoError(AntnavError, ValueError):
    """A video that cannot be made; the message names the file."""


def consumed_targets(
    frames: np.ndarray, events: EventTable, target_names: list[str], single_return: int
) -> np.ndarray:
    """Per frame iteration, the index of the consumed target, −1 for none (MODEL R8).

    Pose row n is sensed at iteration n; a capture found at iteration i consumes its target
    after that sensing, so the target is gone from frame i + 1 on, until the next capture
    brings it back (or, with a single target, until ``single_return`` iterations later).
    """
    captures = events.of_kind("capture")
    at = events.iteration[captures]
    names = events.object[captures]
    index = {name: k for k, name in enumerate(target_names)}
    unknown = sorted(set(names) - set(index))
    if unknown:
        raise VideoError(f"captured targets {unknown} are not in the world {target_names}")
    # The last capture strictly before each frame's iteration.
    last = np.searchsorted(at, frames, side="left") - 1
    consumed = np.full(len(frames), -1, dtype=np.int64)
    has = last >= 0
    consumed[has] = [index[n] for n in names[last[has]]]
    if len(target_names) == 1:
        back = np.zeros(len(frames), dtype=bool)
        back[has] = frames[has] - at[last[has]] >= single_return
        consumed[back] = -1
    return consumed


#: The caption band at the top of every frame: its height in pixels, its shade.
CAPTION_HEIGHT = 22
CAPTION_SHADE = (30, 30, 30)


def frame_counts(frames: np.ndarray, events: EventTable) -> dict[str, np.ndarray]:
    """Per kind of event, how many the run had at iterations ≤ each frame's iteration (an
    event found when sensing pose row n belongs to frame n on)."""
    counts = {}
    for kind in ("collision", "capture", "monotony"):
        at = np.sort(events.iteration[events.of_kind(kind)])
        counts[kind] = np.searchsorted(at, frames, side="right")
    return counts


def caption(iteration: int, collisions: int, captures: int, monotonies: int) -> str:
    """What a frame says: its iteration and the counts so far."""
    return (
        f"iteration {iteration}   collisions {collisions}   captures {captures}   "
        f"monotony events {monotonies}"
    )


def stamp(frame: np.ndarray, text: str) -> np.ndarray:
    """``frame`` (H, W, 3) uint8 with ``text`` in white on a dark band across its top
    CAPTION_HEIGHT rows (drawn by Pillow, matplotlib's own image library); a new array."""
    from PIL import Image, ImageDraw, ImageFont

    image = Image.fromarray(np.ascontiguousarray(frame))
    draw = ImageDraw.Draw(image)
    draw.rectangle((0, 0, image.width - 1, CAPTION_HEIGHT - 1), fill=CAPTION_SHADE)
    try:
        font = ImageFont.load_default(size=CAPTION_HEIGHT - 8)
    except (TypeError, OSError):  # a Pillow without FreeType: its fixed bitmap font
        font = ImageFont.load_default()
    draw.text((6, CAPTION_HEIGHT // 2), text, fill=(255, 255, 255), font=font, anchor="lm")
    return np.asarray(image)


def write_mp4(path: Path, frames, fps: int = FPS) -> int:
    """Encode ``frames`` (an iterable of equal (H, W, 3) uint8 arrays) to ``path``; returns
    the number of frames. Written to a temporary name beside it and renamed when complete,
    so an existing file is replaced only by a whole video. VideoError (one line naming
    ``path``) when ffmpeg cannot write it."""
    path = Path(path)
    partial = path.with_name(f".{path.stem}.partial{path.suffix}")
    try:
        try:
            # ffmpeg says on stderr, over several lines, why it cannot open a file, and
            # imageio then raises a broken pipe: the file is tried here first.
            partial.open("wb").close()
        except OSError as error:
            raise VideoError(f"{path}: cannot write the video: {error.strerror}") from None
        try:
            count = _encode(partial, frames, fps)
        except (OSError, RuntimeError) as error:
            # ffmpeg's own failures (a folder that refuses the file, a full disk) come back
            # as its stderr dump; one line names the file.
            raise VideoError(f"{path}: cannot write the video: {_first_line(error)}") from None
        if count == 0:
            raise VideoError(f"{path}: no frames to write")
        os.replace(partial, path)
    finally:
        partial.unlink(missing_ok=True)
    return count


def _first_line(error: BaseException) -> str:
    lines = [line.strip() for line in str(error).splitlines() if line.strip()]
    useful = [line for line in lines if "error" in line.lower() or ":" in line]
    return (useful or lines or [type(error).__name__])[-1][:300]


def _encode(partial: Path, frames, fps: int) -> int:
    """Encode ``frames`` into ``partial`` with ffmpeg; returns the number of frames."""
    import imageio_ffmpeg

    writer = None
    count = 0
    try:
        for frame in frames:
            if writer is None:
                height, width = frame.shape[:2]
                writer = imageio_ffmpeg.write_frames(
                    str(partial),
                    (width, height),
                    fps=fps,
                    codec="libx264",
                    pix_fmt_out="yuv420p",
                    macro_block_size=2,
                    ffmpeg_log_level="error",
                )
                writer.send(None)
            writer.send(np.ascontiguousarray(frame))
            count += 1
        if writer is not None:
            writer.close()
            writer = None
    finally:
        if writer is not None:
            with contextlib.suppress(OSError, RuntimeError):
                writer.close()
    return count


def run_video(run_dir: Path, path: Path | None = None, every: int = DEFAULT_EVERY) -> Path:
    """Render a run's saved trajectory to ``path`` (default ``run_dir/video.mp4``).

    One frame per ``every`` iterations, from pose row 0 (frames = ⌈(iterations + 1) /
    every⌉), each the top view beside the following view. Returns the path.
    """
    from antnav.world import load_world
    from antnav.world.config import WorldConfig
    from antnav.world.gl_backend import RenderError
    from antnav.world.render import SceneCamera

    run_dir = Path(run_dir)
    path = Path(path) if path is not None else run_dir / VIDEO_NAME
    try:
        summary = read_summary(run_dir)
        poses = read_poses(run_dir)
        events = read_events(run_dir / "events.csv")
    except (OSError, ValueError, KeyError) as error:
        raise VideoError(f"{run_dir}: cannot read the run's saved files: {error}") from None
    config = WorldConfig.from_dict(summary.get("config", {}).get("world", {}))
    if config.target_return != "capture":
        # The replay rebuilds one consumed target at a time, the R8 rule; the other rules
        # can hold several consumed targets at once (MODEL R25).
        raise VideoError(
            f"{run_dir}: a video replays only the default target return rule (capture), this "
            f"run used target_return = {config.target_return!r}"
        )
    spec = load_world(summary["world"], summary.get("world_params") or None)
    frames = np.arange(0, len(poses), every)
    consumed = consumed_targets(frames, events, spec.target_names, config.single_target_return)
    try:
        camera = SceneCamera(spec, config)
    except RenderError as error:
        raise VideoError(f"{path}: cannot render: {error}") from None
    counts = frame_counts(frames, events)
    texts = [
        caption(int(n), int(a), int(b), int(c))
        for n, a, b, c in zip(
            frames, counts["collision"], counts["capture"], counts["monotony"], strict=True
        )
    ]
    try:
        write_mp4(
            path,
            (
                stamp(camera.frame(poses[n], c), text)
                for n, c, text in zip(frames, consumed, texts, strict=True)
            ),
        )
    finally:
        camera.close()
    return path


def example_run_videos(directory: Path, example_run: int = 0, every: int = DEFAULT_EVERY):
    """Videos of a run's directory (``DIR/video.mp4``) or of a suite's example run of each
    system and world (``DIR/figures/WORLD_SYSTEM_runK_video.mp4``); returns their paths."""
    import json

    directory = Path(directory)
    if not (directory / SUITE_JSON).is_file():
        return [run_video(directory, every=every)]
    suite = json.loads((directory / SUITE_JSON).read_text())
    paths = []
    for label in suite["world_labels"]:
        for system in suite["systems"]:
            run_dir = run_dir_of(directory, label, system, example_run)
            if not (run_dir / "trajectory.npz").is_file():
                continue
            stem = f"{label}_{system}_run{example_run:03d}"
            (directory / "figures").mkdir(exist_ok=True)
            paths.append(run_video(run_dir, directory / "figures" / f"{stem}_video.mp4", every))
    return paths


def check_encoder() -> None:
    """VideoError now, before a run, when the video encoder (imageio-ffmpeg) is missing."""
    try:
        import imageio_ffmpeg  # noqa: F401
    except ImportError:
        raise VideoError("needs imageio-ffmpeg: pip install 'antnav[video]'") from None


def check_renderer() -> None:
    """VideoError now, before a run or report, when MuJoCo cannot render here (MUJOCO_GL)."""
    from antnav.world.gl_backend import RenderError
    from antnav.world.render import check_can_render

    try:
        check_can_render()
    except RenderError as error:
        raise VideoError(str(error)) from None
