"""``antnav scene``: write one self-contained MJCF scene a MuJoCo user can open (MODEL R9).

    antnav scene --world risky --out scene.xml
    python -m mujoco.viewer --mjcf scene.xml

The scene is the world with the robot at a start pose, its 67 rangefinders and touch sensors,
and two cameras (antnav.world.mjcf.scene). The world must first pass the model test
(antnav.world.mjcf.check.check_world). Bad input (an unknown world, a bad --world-param or
--world-set, an output that is a folder, the --world file itself, in a folder that does not
exist or cannot be written, a --png not ending in .png, or no renderer for --png) is an
error naming it, exit 2, and nothing is written.
"""

from __future__ import annotations

import os
import shlex
import sys
from pathlib import Path

from antnav.atomic import atomic_write_bytes
from antnav.cli.common import EXIT_OK, EXIT_USAGE, add_key_value_flag, parse_set
from antnav.errors import AntnavError
from antnav.world.vocabulary import DRIVES, start_problem

NAME = "scene"
HELP = "write an MJCF scene (world + robot + sensors + cameras) for MuJoCo's viewer"
DESCRIPTION = (
    "Writes one self-contained MJCF file: the world, the robot at a start pose with its "
    "67 rangefinders (rays drawn by `python -m mujoco.viewer --mjcf FILE`) and touch "
    "sensors, and two cameras (overview, robot/follow). The world first passes the "
    "model test: every start pose clear of the walls, 1000 iterations of random "
    "commands in each drive with no MuJoCo warning and no NaN."
)


def add_arguments(scene) -> None:
    """The command's flags, added to its parser."""
    scene.add_argument(
        "--world",
        required=True,
        metavar="NAME|PATH",
        help="world name (empty, risky, rich) or MJCF world file",
    )
    add_key_value_flag(
        scene,
        "--world-param",
        "a family world's geometry (repeatable; empty and risky only, MODEL R25)",
    )
    add_key_value_flag(
        scene,
        "--world-set",
        "a world config value (repeatable), e.g. --world-set sensor_range=6 (the "
        "rangefinders' cutoff)",
    )
    scene.add_argument(
        "--drive",
        default="dynamic",
        choices=DRIVES,
        help="the model's drive: dynamic (default: wheels, gravity; the viewer simulates it) "
        "or kinematic (free joint, no gravity)",
    )
    scene.add_argument(
        "--start", type=int, default=0, metavar="K", help="start pose of the robot (default 0)"
    )
    scene.add_argument("--out", required=True, metavar="FILE", help="the scene file to write")
    scene.add_argument(
        "--png", default=None, metavar="FILE", help="also an offscreen render of the scene"
    )


def handle(args) -> int:
    """Check the world, write the scene (and the render); exit 2 naming what is wrong."""
    try:
        written = _scene(args)
    except _SceneError as error:
        print(f"antnav scene: error: {error}", file=sys.stderr)
        return EXIT_USAGE
    for path in written:
        print(path)
    return EXIT_OK


class _SceneError(AntnavError):
    """Bad input to ``antnav scene``; the message names the world, flag or file."""


def _scene(args) -> list[Path]:
    from antnav.world.config import WorldConfig
    from antnav.world.errors import WorldConfigError, WorldError, WorldParamError
    from antnav.world.gl_backend import RenderError
    from antnav.world.mjcf.check import check_world
    from antnav.world.mjcf.scene import render_scene, scene_files, scene_mjcf, write_scene_files
    from antnav.world.vocabulary import is_world_path
    from antnav.world.worlds import load_world

    # Every output is checked before any work, and nothing is written until the scene (and
    # its render) are made in memory: a bad --png, or no renderer, leaves no scene behind.
    out = _output_file("--out", args.out)
    png = None if args.png is None else _output_file("--png", args.png, suffix=".png")
    if png is not None and _same_file(png, out):
        raise _SceneError(f"--png {args.png}: the same file as --out {args.out}")
    # A malformed KEY=VALUE raises the CLI's own usage error (exit 2, naming the flag).
    params = parse_set(args.world_param, "--world-param")
    overrides = parse_set(args.world_set, "--world-set")
    try:
        config = WorldConfig.from_dict(overrides)
    except WorldConfigError as error:
        raise _SceneError(f"--world-set {error.key}: {error}") from None
    world = str(Path(args.world).resolve()) if is_world_path(args.world) else args.world
    if is_world_path(args.world):
        for flag, path in (("--out", out), ("--png", png)):
            if path is not None and _same_file(path, Path(world)):
                raise _SceneError(
                    f"{flag} {path}: is the --world file {args.world}; it would be overwritten"
                )
    try:
        spec = load_world(world, params)
    except WorldParamError as error:
        raise _SceneError(f"--world-param {error}") from None
    except WorldError as error:
        raise _SceneError(f"--world {args.world!r}: {error}") from None
    problem = start_problem(args.start, len(spec.starts))
    if problem:
        raise _SceneError(f"--start {args.start}: world {spec.name!r} {problem}")
    try:
        check_world(spec, config)
    except WorldError as error:
        raise _SceneError(f"--world {args.world!r} fails the model test: {error}") from None
    command = shlex.join(["antnav", "scene", *_flags(args)])
    text, assets = scene_files(scene_mjcf(spec, args.drive, config, args.start), command)
    picture = None
    if png is not None:
        try:
            picture = render_scene(text, assets)
        except RenderError as error:
            raise _SceneError(f"--png {args.png}: {error}; nothing was written") from None
    written = write_scene_files(text, assets, out)
    if picture is not None:
        atomic_write_bytes(png, picture)
        written.append(png)
    return written


def _output_file(flag: str, text: str, suffix: str | None = None) -> Path:
    """The file ``flag`` names, checked before any work: a name (not '' nor too long), not
    a folder, with ``suffix`` if given, in an existing folder where a file can be made."""
    from antnav.runs.outdir import name_too_long, probe_write, shown_path

    if not text.strip():
        raise _SceneError(f"{flag} {text!r}: an empty file name; give a file")
    too_long = name_too_long(text)
    if too_long is not None:
        raise _SceneError(f"{flag} {shown_path(text)}: too long, {too_long}")
    path = Path(text)
    if suffix is not None and path.suffix.lower() != suffix:
        raise _SceneError(f"{flag} {text}: the file must end in {suffix}")
    if path.is_dir():
        raise _SceneError(f"{flag} {text}: is a folder; give a file name in it")
    if not path.parent.is_dir():
        raise _SceneError(f"{flag} {path}: folder {path.parent} does not exist")
    try:
        probe_write(path.parent)
    except OSError as error:
        raise _SceneError(
            f"{flag} {text}: cannot write in folder {path.parent} ({error.strerror or error})"
        ) from None
    return path


def _same_file(a: Path, b: Path) -> bool:
    """Whether ``a`` and ``b`` name one file (through links too), existing or not."""
    try:
        return (a.exists() and b.exists() and os.path.samefile(a, b)) or a.resolve() == b.resolve()
    except OSError:
        return False


def _flags(args) -> list[str]:
    """The command's flags as given, for the scene's header (paths as the user wrote them)."""
    flags = ["--world", args.world]
    for item in args.world_param:
        flags += ["--world-param", item]
    for item in args.world_set:
        flags += ["--world-set", item]
    if args.drive != "dynamic":
        flags += ["--drive", args.drive]
    if args.start:
        flags += ["--start", str(args.start)]
    return [*flags, "--out", str(args.out)]
