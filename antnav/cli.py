"""The ``antnav`` console script: demo, run, suite, report, view.

Exit codes: 0 done; 1 some runs failed; 2 bad input (a suite file, a flag, a world);
130 interrupted.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
import tomllib
from pathlib import Path

from antnav import __version__
from antnav.argtypes import whole_number

EXIT_OK, EXIT_FAILED, EXIT_USAGE, EXIT_INTERRUPTED = 0, 1, 2, 130
#: The demo: one run of System 2 in the empty world, about a minute on one core.
DEMO_ITERATIONS = 150_000
DEMO_SEED = 1


class UsageError(Exception):
    """Bad input from the command line; the message names the flag and value."""


class RunFailed(Exception):
    """The run raised; its error was written to DIR/error.txt."""


def parse_set(items: list[str], flag: str = "--set") -> dict:
    """``--set KEY=VALUE`` pairs as overrides; VALUE is read as a TOML value (0.4, true, 3),
    else kept as a string."""
    overrides = {}
    for item in items or []:
        key, sep, text = item.partition("=")
        key = key.strip()
        if not sep or not key:
            raise UsageError(f"{flag} {item!r}: expected KEY=VALUE")
        try:
            value = tomllib.loads(f"v = {text.strip()}")["v"]
        except tomllib.TOMLDecodeError:
            value = text.strip()
        overrides[key] = value
    return overrides


def _run_spec(args, overrides, world_config):
    from antnav.runs import RunSpec
    from antnav.runs.suite import check_overrides, check_world_config

    problem = check_overrides(args.system, overrides)
    if problem is not None:
        raise UsageError(f"--set {problem}")
    problem = check_world_config(world_config)
    if problem is not None:
        raise UsageError(f"--world-set {problem}")
    world = args.world
    if world.endswith(".xml") or "/" in world:
        world = str(Path(world).resolve())
    from antnav.world import load_world

    try:
        world_spec = load_world(world)
    except Exception as error:
        raise UsageError(f"--world {args.world!r}: unknown or invalid world: {error}") from None
    if not 0 <= args.start < len(world_spec.starts):
        raise UsageError(
            f"--start {args.start}: world {world_spec.name!r} has start poses "
            f"0…{len(world_spec.starts) - 1}"
        )
    spec = RunSpec(
        world=world,
        system=args.system,
        drive=args.drive,
        seed=args.seed,
        start=args.start,
        iterations=args.iterations,
        overrides=overrides,
        world_config=world_config,
    )
    return spec, world_spec


def run_one(spec, world_spec, out_dir: Path, observer=None) -> dict:
    """Run ``spec`` alone, write its files and figures into ``out_dir``; returns the summary."""
    from antnav.runs import run_batch
    from antnav.runs.figures import world_drawing
    from antnav.runs.layout import WORLD_JSON
    from antnav.runs.report import run_figures
    from antnav.runs.results import atomic_write_text, read_summary, write_run

    (result,) = run_batch([spec], observer=observer)
    if result.error is not None:
        write_run(out_dir, result)
        raise RunFailed(f"the run failed (see {out_dir / 'error.txt'}): {result.error}")
    world = world_drawing(world_spec)
    atomic_write_text(out_dir / WORLD_JSON, json.dumps(world, indent=1) + "\n")
    write_run(out_dir, result)
    run_figures(out_dir, world)
    return read_summary(out_dir)


def _print_run(summary: dict, out_dir: Path) -> None:
    rate = summary["iterations"] / max(summary["wall_seconds"], 1e-9)
    print(
        f"{summary['system']} in {summary['world']} (seed {summary['seed']}, start "
        f"{summary['start']}, {summary['drive']}): {summary['iterations']} iterations in "
        f"{summary['wall_seconds']:.1f} s ({rate:.0f} iterations/s)\n"
        f"  collisions {summary['collisions']}, captures {summary['captures']}, "
        f"monotony events {summary['monotonies']}"
    )
    for name in (
        "summary.json",
        "events.csv",
        "trajectory.npz",
        "trajectory.png",
        "learning.png",
        "run.rrd",
    ):
        if (out_dir / name).exists():
            print(f"  {out_dir / name}")


def cmd_run(args) -> int:
    spec, world_spec = _run_spec(
        args, parse_set(args.set, "--set"), parse_set(args.world_set, "--world-set")
    )
    out_dir = (
        Path(args.out)
        if args.out
        else Path("logs") / (f"run-{world_spec.name}-{spec.system}-seed{spec.seed}")
    )
    from antnav.recording.cli import recorder_from_args
    from antnav.runs.video import run_video, video_path_from_args

    recorder = recorder_from_args(args, out_dir)
    video = video_path_from_args(args, out_dir)  # checked before the run
    summary = run_one(spec, world_spec, out_dir, observer=recorder)
    _print_run(summary, out_dir)
    if video is not None:
        print(f"  {run_video(out_dir, video, every=args.video_every)}")
    return EXIT_OK


def cmd_demo(args) -> int:
    from antnav.runs import RunSpec
    from antnav.world import load_world

    world_spec = load_world("empty")
    spec = RunSpec("empty", "system2", "kinematic", args.seed, 0, args.iterations, {})
    out_dir = Path(args.out)
    print(
        f"antnav demo: System 2 learns in the empty world, {spec.iterations} iterations "
        f"(seed {spec.seed}); writing {out_dir}/ ...",
        flush=True,
    )
    summary = run_one(spec, world_spec, out_dir)
    _print_run(summary, out_dir)
    return EXIT_OK


def cmd_suite(args) -> int:
    from antnav.runs.schedule import SuiteStateError, run_suite
    from antnav.runs.suite import load_suite

    suite = load_suite(args.file)  # SuiteError -> exit 2 before anything is written
    out_dir = Path(args.out) if args.out else Path("logs") / suite.name
    started = time.perf_counter()
    try:
        outcome = run_suite(
            suite,
            out_dir,
            workers=args.workers,
            backend=args.backend,
            address=args.address,
            resume=args.resume,
            show_progress=None if not args.no_progress else False,
        )
    except SuiteStateError as error:
        raise UsageError(str(error)) from None
    wall = time.perf_counter() - started
    rate = outcome.robot_iterations / max(outcome.wall_seconds, 1e-9)
    print(
        f"suite {suite.name}: {outcome.finished} runs done, {outcome.skipped} already done, "
        f"{len(outcome.failures)} failed, in {wall:.1f} s ({rate:.0f} robot-iterations/s, "
        f"backend {args.backend})"
    )
    if not args.no_report and outcome.finished + outcome.skipped > 0:
        from antnav.runs.report import suite_report

        files = suite_report(out_dir)
        print(f"  report: {files.markdown}")
    print(f"  results: {out_dir}")
    if outcome.failures:
        print(
            f"{len(outcome.failures)} runs failed (details in {out_dir / 'failures.txt'}):",
            file=sys.stderr,
        )
        for relpath, error in sorted(outcome.failures.items()):
            last = error.strip().splitlines()[-1] if error.strip() else "unknown error"
            print(f"  {relpath}: {last}", file=sys.stderr)
        return EXIT_FAILED
    return EXIT_OK


def cmd_report(args) -> int:
    from antnav.runs.report import ReportError, report

    try:
        files = report(Path(args.dir), example_run=args.example_run)
    except ReportError as error:
        raise UsageError(str(error)) from None
    if files.markdown:
        print(f"report: {files.markdown}")
    for path in files.csv + files.figures:
        print(f"  {path}")
    if files.missing:
        print(f"  ({len(files.missing)} planned runs have no results yet)")
    if args.video:
        from antnav.runs.video import example_run_videos

        for path in example_run_videos(Path(args.dir), args.example_run, args.video_every):
            print(f"  {path}")
    return EXIT_OK


_positive = whole_number(1)
_non_negative = whole_number(0)


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of every subcommand (each documents all its flags in --help)."""
    from antnav.recording.cli import add_record_arguments, add_view_command
    from antnav.runs.video import add_video_arguments

    parser = argparse.ArgumentParser(
        prog="antnav",
        description=(
            "A wheeled robot learns, reward-free, to avoid walls and seek targets with a "
            "modular neural network and classical reinforcement (Antonelo et al., IJCNN 2006), "
            "under MuJoCo."
        ),
    )
    parser.add_argument("--version", action="version", version=f"antnav {__version__}")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    demo = commands.add_parser(
        "demo",
        help="a short run of System 2 in the empty world, with figures",
        description=(
            "One run of System 2 in the empty world (about a minute on one core). Writes the "
            "trajectory figure, the learning-evolution figure and the run's results under "
            "--out, and prints a summary with the paths."
        ),
    )
    demo.add_argument(
        "--out", default="logs/demo", metavar="DIR", help="output directory (default logs/demo)"
    )
    demo.add_argument(
        "--iterations",
        type=_positive,
        default=DEMO_ITERATIONS,
        metavar="N",
        help=f"iterations (default {DEMO_ITERATIONS}, one run of the paper)",
    )
    demo.add_argument(
        "--seed",
        type=_non_negative,
        default=DEMO_SEED,
        metavar="S",
        help=f"seed of the initial weights (default {DEMO_SEED})",
    )
    demo.set_defaults(func=cmd_demo)

    run = commands.add_parser(
        "run",
        help="one run",
        description=(
            "One run. Writes DIR/summary.json (counts, wall time, the full config), "
            "DIR/events.csv (iteration, kind, x, y, object), DIR/trajectory.npz (poses) and "
            "the figures DIR/trajectory.png and DIR/learning.png."
        ),
    )
    run.add_argument(
        "--world",
        default="empty",
        metavar="NAME|PATH",
        help="world name (empty, risky, rich) or MJCF file (default empty)",
    )
    run.add_argument(
        "--system",
        default="system2",
        choices=("system0", "system1", "system2"),
        help="the navigation system (default system2)",
    )
    run.add_argument(
        "--iterations",
        type=_positive,
        required=True,
        metavar="N",
        help="number of iterations (0.1 s of simulated time each)",
    )
    run.add_argument(
        "--seed",
        type=_non_negative,
        required=True,
        metavar="S",
        help="seed of the initial weights (the run's only randomness)",
    )
    run.add_argument(
        "--drive",
        default="kinematic",
        choices=("kinematic", "dynamic"),
        help="kinematic (the paper's robot, default) or dynamic (MuJoCo physics)",
    )
    run.add_argument(
        "--start",
        type=_non_negative,
        default=0,
        metavar="K",
        help="start pose index of the world (default 0)",
    )
    run.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a brain config value (repeatable), e.g. --set phi=0.4",
    )
    run.add_argument(
        "--world-set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a world config value (repeatable), e.g. --world-set sensor_range=6",
    )
    run.add_argument(
        "--out",
        default=None,
        metavar="DIR",
        help="output directory (default logs/run-WORLD-SYSTEM-seedS)",
    )
    add_record_arguments(run)
    add_video_arguments(run)
    run.set_defaults(func=cmd_run)

    suite = commands.add_parser(
        "suite",
        help="a whole experiment from a suite file (tasks/*.toml)",
        description=(
            "Run every run of a suite file in lockstep batches over worker processes or a "
            "Ray cluster, write each run's results as it finishes, then the report. "
            "A bad suite file exits 2 before anything is written."
        ),
    )
    suite.add_argument("file", metavar="FILE.toml", help="the suite file")
    suite.add_argument(
        "--workers",
        type=_positive,
        default=None,
        metavar="N",
        help="worker processes (local) or CPUs of a local Ray instance "
        "(default: the number of cores)",
    )
    suite.add_argument(
        "--backend",
        default="local",
        choices=("local", "ray"),
        help="local processes (default) or Ray (pip install 'antnav[ray]')",
    )
    suite.add_argument(
        "--address",
        default=None,
        metavar="ADDR",
        help="join this Ray cluster (default: start a local Ray instance)",
    )
    suite.add_argument(
        "--resume", action="store_true", help="run only the runs whose results are missing in --out"
    )
    suite.add_argument(
        "--out", default=None, metavar="DIR", help="output directory (default logs/SUITE_NAME)"
    )
    suite.add_argument(
        "--no-report", action="store_true", help="do not write the report at the end"
    )
    suite.add_argument("--no-progress", action="store_true", help="no progress bar")
    suite.set_defaults(func=cmd_suite)

    rep = commands.add_parser(
        "report",
        help="tables and figures from saved results",
        description=(
            "From a suite's output directory: report.md and table.csv in the layout of the "
            "paper's Tables I and II (mean, sd, 95%% bootstrap CI, the paper's values beside, "
            "ratios, Mann–Whitney U), comparisons.csv, and figures/. From a run's directory: "
            "its figures. Never re-runs anything."
        ),
    )
    rep.add_argument("dir", metavar="DIR", help="a suite's or a run's output directory")
    rep.add_argument(
        "--example-run",
        type=_non_negative,
        default=0,
        metavar="K",
        help="run index drawn as each system's example (default 0)",
    )
    add_video_arguments(rep, report=True)
    rep.set_defaults(func=cmd_report)

    add_view_command(commands)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``antnav`` console script; returns the exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    from antnav.recording import RecordingError
    from antnav.runs.backends import RayUnavailable
    from antnav.runs.suite import SuiteError
    from antnav.runs.video import VideoError

    try:
        return args.func(args)
    except (UsageError, SuiteError, RecordingError, RayUnavailable, VideoError) as error:
        print(f"antnav {args.command}: error: {error}", file=sys.stderr)
        return EXIT_USAGE
    except RunFailed as error:
        print(f"antnav {args.command}: error: {error}", file=sys.stderr)
        return EXIT_FAILED
    except KeyboardInterrupt:
        print(f"antnav {args.command}: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED


if __name__ == "__main__":
    sys.exit(main())
