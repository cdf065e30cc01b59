"""The ``antnav`` console script: demo, run, suite, report, calibrate, sensitivity, view, scene.

Exit codes: 0 done; 1 some runs failed; 2 bad input (a suite file, a flag, a world);
130 interrupted.
"""

from __future__ import annotations

import argparse
import signal
import sys
import threading
import time
import tomllib
from pathlib import Path

from antnav import __version__
from antnav.argtypes import whole_number
from antnav.world.vocabulary import DRIVES, is_world_path, start_problem

EXIT_OK, EXIT_FAILED, EXIT_USAGE, EXIT_INTERRUPTED = 0, 1, 2, 130
EXIT_TERMINATED = 128 + signal.SIGTERM  # 143, the shell's code for a SIGTERM death
#: The demo: one run of System 2 in the empty world (Table I's setting), about 30 s of CPU
#: time on one core (README.md gives the same figure).
DEMO_ITERATIONS = 150_000
DEMO_SEED = 1


class UsageError(Exception):
    """Bad input from the command line; the message names the flag and value.

    ``key``: the flag, config key or path at fault, when there is one.
    """

    def __init__(self, message: str, key: str | None = None):
        self.key = key
        super().__init__(message)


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


def _run_spec(args, overrides, world_config, world_params=None):
    from antnav.runs import RunSpec
    from antnav.runs.suite import validate_overrides, validate_world_config

    try:
        validate_overrides(args.system, overrides)
    except ValueError as error:
        raise UsageError(f"--set {error.key}: {error}", key=error.key) from None
    try:
        validate_world_config(world_config)
    except ValueError as error:
        raise UsageError(f"--world-set {error.key}: {error}", key=error.key) from None
    _check_run_memory(args.system, overrides, args.iterations)
    world = args.world
    if is_world_path(world):
        world = str(Path(world).resolve())
    from antnav.world import load_world
    from antnav.world.errors import WorldParamError

    try:
        world_spec = load_world(world, world_params)
        if is_world_path(world):  # a user's world file: the model test first (MODEL R9)
            from antnav.world.model_check import check_world

            check_world(world_spec, world_config)
    except WorldParamError as error:
        raise UsageError(f"--world-param {error}") from None
    except Exception as error:
        raise UsageError(f"--world {args.world!r}: unknown or invalid world: {error}") from None
    problem = start_problem(args.start, len(world_spec.starts))
    if problem:
        raise UsageError(f"--start {args.start}: world {world_spec.name!r} {problem}")
    spec = RunSpec(
        world=world,
        system=args.system,
        drive=args.drive,
        seed=args.seed,
        start=args.start,
        iterations=args.iterations,
        overrides=overrides,
        world_config=world_config,
        world_params=world_params or {},
    )
    return spec, world_spec


def _check_run_memory(system: str, overrides: dict, iterations: int) -> None:
    """UsageError with the estimate when one run of these sizes cannot fit in memory here."""
    from antnav.brain import preset
    from antnav.runs import budget

    n_neurons = preset(system, **overrides).n_neurons
    needed = budget.batch_bytes(1, iterations, n_neurons)
    # Blame the larger of the two parts: the poses (iterations) or the brain (neurons).
    poses = needed - budget.run_bytes(0, n_neurons)
    key = "--iterations" if poses >= needed - poses else "--set n_neurons"
    try:
        budget.check_fits(key, needed, f"a run of {iterations} iterations, {n_neurons} neurons")
    except budget.TooBig as error:
        raise UsageError(f"{key}: {error}", key=key) from None


def _out_dir(text, default: Path, marker: str | None = None) -> Path:
    """The checked output folder: ``--out`` if given (even ''), else ``default``; ``marker``:
    the file marking the command's kind of folder (a folder of another kind is refused)."""
    from antnav.runs.outdir import OutputDirError, check_out_dir

    try:
        return check_out_dir(default if text is None else text, marker=marker)
    except OutputDirError as error:
        raise UsageError(str(error), key="--out") from None


def _print_run(summary: dict, out_dir: Path, after_counts: list[str] = ()) -> None:
    rate = summary["iterations"] / max(summary["wall_seconds"], 1e-9)
    print(
        f"{summary['system']} in {summary['world']} (seed {summary['seed']}, start "
        f"{summary['start']}, {summary['drive']}): {summary['iterations']} iterations in "
        f"{summary['wall_seconds']:.1f} s ({rate:.0f} iterations/s)\n"
        f"  collisions {summary['collisions']}, captures {summary['captures']}, "
        f"monotony events {summary['monotonies']}"
    )
    for line in after_counts:
        print(line)
    for name in (
        "summary.json",
        "world.json",
        "events.csv",
        "trajectory.npz",
        "trajectory.png",
        "learning.png",
        "run.rrd",
    ):
        if (out_dir / name).exists():
            print(f"  {out_dir / name}")


def _run_values(args) -> tuple[dict, dict, dict]:
    """``antnav run``'s flags, over ``--from SUITE``'s values when given: fills in
    args.world, system, drive, iterations and seed; returns (overrides, world config,
    world params)."""
    sets = parse_set(args.set, "--set")
    world_sets = parse_set(args.world_set, "--world-set")
    params = parse_set(args.world_param, "--world-param")
    if args.from_suite is None:
        missing = [
            f for f, v in (("--iterations", args.iterations), ("--seed", args.seed)) if v is None
        ]
        if missing:
            raise UsageError(
                f"the following arguments are required: {', '.join(missing)} (or --from SUITE)"
            )
        args.world = args.world or "empty"
        args.system = args.system or "system2"
        args.drive = args.drive or "kinematic"
        return sets, world_sets, params
    from antnav.runs.from_suite import merge_run_flags

    flags = {k: getattr(args, k) for k in ("system", "world", "drive", "iterations", "seed")}
    values = merge_run_flags(args.from_suite, flags, sets, world_sets, params)
    for key in flags:
        setattr(args, key, getattr(values, key))
    return values.overrides, values.world_config, values.world_params


def cmd_run(args) -> int:
    spec, world_spec = _run_spec(args, *_run_values(args))
    default = Path("logs") / f"run-{world_spec.name}-{spec.system}-seed{spec.seed}"
    from antnav.recording.cli import recorder_from_args
    from antnav.runs.single import run_one
    from antnav.runs.video import run_video, video_path_from_args

    # The video's flags are checked before the output folder is made, so a bad one leaves
    # nothing behind.
    video = video_path_from_args(args, Path(default if args.out is None else args.out))
    if video is not None and spec.world_config.get("target_return", "capture") != "capture":
        raise UsageError(
            "--video: a video replays only the default target return rule (capture), not "
            f"--world-set target_return={spec.world_config['target_return']}"
        )
    out_dir = _out_dir(args.out, default, "summary.json")
    recorder = recorder_from_args(args, out_dir)
    summary = run_one(spec, world_spec, out_dir, observer=recorder)
    _print_run(summary, out_dir)
    if video is not None:
        print(f"  {run_video(out_dir, video, every=args.video_every)}")
    return EXIT_OK


def cmd_demo(args) -> int:
    from antnav.runs import RunSpec
    from antnav.runs.single import run_one
    from antnav.world import load_world

    world_spec = load_world("empty")
    spec = RunSpec("empty", "system2", "kinematic", args.seed, 0, args.iterations, {})
    _check_run_memory("system2", {}, args.iterations)
    out_dir = _out_dir(args.out, Path("logs/demo"), "summary.json")
    print(
        f"antnav demo: System 2 learns in the empty world, {spec.iterations} iterations "
        f"(seed {spec.seed}); writing {out_dir}/ ...",
        flush=True,
    )
    summary = run_one(spec, world_spec, out_dir)
    from antnav.runs.demo import demo_lines

    _print_run(summary, out_dir, after_counts=demo_lines(summary))
    return EXIT_OK


def cmd_suite(args) -> int:
    from antnav.runs.backends import check_backend
    from antnav.runs.outdir import FolderLocked, folder_lock
    from antnav.runs.packaged_suites import packaged_suites, resolve_suite, suite_line
    from antnav.runs.schedule import SuiteStateError, run_suite
    from antnav.runs.suite import load_suite

    if args.list:
        for name, path in packaged_suites().items():
            print(suite_line(name, path))
        return EXIT_OK
    if args.file is None:
        raise UsageError("give a suite file or a shipped suite's name (antnav suite --list)")
    suite = load_suite(resolve_suite(args.file))  # SuiteError -> exit 2 before anything is written
    if args.address is not None and args.backend != "ray":
        raise UsageError(
            f"--address {args.address}: joins a Ray cluster, so it needs --backend ray "
            f"(the {args.backend} backend would ignore it)",
            key="--address",
        )
    if args.address is not None and args.workers is not None:
        raise UsageError(
            f"--workers {args.workers}: sizes a local Ray instance; a cluster joined with "
            "--address uses its own CPUs",
            key="--workers",
        )
    check_backend(args.backend)
    out_dir = _out_dir(args.out, Path("logs") / suite.name, "suite.json")
    started = time.perf_counter()
    try:
        with folder_lock(out_dir):
            outcome = run_suite(
                suite,
                out_dir,
                workers=args.workers,
                backend=args.backend,
                address=args.address,
                resume=args.resume,
                show_progress=None if not args.no_progress else False,
                locked=True,
            )
            return _suite_summary(args, suite, out_dir, outcome, started)
    except (SuiteStateError, FolderLocked) as error:
        raise UsageError(str(error)) from None


def _suite_summary(args, suite, out_dir: Path, outcome, started: float) -> int:
    """Print the suite's outcome and write its report (under the folder's lock)."""
    wall = time.perf_counter() - started
    rate = outcome.robot_iterations / max(outcome.wall_seconds, 1e-9)
    print(
        f"suite {suite.name}: {outcome.finished} runs done, {outcome.skipped} already done, "
        f"{len(outcome.failures)} failed, in {wall:.1f} s ({rate:.0f} robot-iterations/s, "
        f"backend {args.backend})"
    )
    if not args.no_report and outcome.finished + outcome.skipped > 0:
        from antnav.runs.report import report_many

        (files,) = report_many([out_dir])
        print(f"  report: {files.markdown}")
        for path in files.claims:
            print(f"  claims: {path}")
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
    from antnav.runs.report import ReportError, report_many

    if args.video:
        from antnav.runs.video import check_renderer

        check_renderer()  # before the report is written, not after
    try:
        results = report_many(
            [Path(d) for d in args.dir],
            out=Path(args.out) if args.out else None,
            example_run=args.example_run,
        )
    except ReportError as error:
        if str(error).startswith("example run"):
            raise UsageError(f"--example-run {args.example_run}: {error}") from None
        raise UsageError(str(error)) from None
    skipped = []
    for files in results:
        if files.markdown:
            print(f"report: {files.markdown}")
        for path in files.csv + files.figures:
            print(f"  {path}")
        if files.missing:
            print(f"  ({len(files.missing)} planned runs have no results yet)")
        skipped += files.skipped
    for files in results:
        for path in files.claims:
            print(f"claims: {path}")
    if args.video:
        from antnav.runs.video import example_run_videos

        for directory in args.dir:
            for path in example_run_videos(Path(directory), args.example_run, args.video_every):
                print(f"video: {path}")
    if skipped:
        print(f"{len(skipped)} runs skipped, their files are unusable:", file=sys.stderr)
        for entry in skipped:
            print(f"  {entry}", file=sys.stderr)
        return EXIT_FAILED
    return EXIT_OK


def _hours(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of hours > 0, got {text!r}") from None
    if not (value > 0 and value < float("inf")):
        raise argparse.ArgumentTypeError(f"expected a number of hours > 0, got {text!r}")
    return value


def cmd_calibrate(args) -> int:
    from antnav.studies import StudyError, load_study
    from antnav.studies.engine import StudyStateError, run_study

    try:
        study = load_study(args.file)  # StudyError -> exit 2 before anything is written
    except StudyError as error:
        raise UsageError(str(error)) from None
    out_dir = _out_dir(args.out or None, Path("logs") / study.name, "study.json")
    try:
        outcome = run_study(
            study,
            out_dir,
            resume=args.resume,
            trials=args.trials,
            hours=args.hours,
            storage=args.storage,
            backend=args.backend,
            workers=args.workers,
            address=args.address,
            show_progress=None if not args.no_progress else False,
        )
    except StudyStateError as error:
        raise UsageError(str(error)) from None
    rate = outcome.robot_iterations / max(outcome.wall_seconds, 1e-9)
    print(
        f"study {study.name}: {outcome.trials_done}/{outcome.trials_budget} trials done "
        f"({outcome.finished_here} this session, {outcome.confirmed_here} confirmed), "
        f"runs computed {outcome.runs_computed}, reused {outcome.runs_reused}, failed "
        f"{outcome.runs_failed}; {outcome.wall_seconds:.1f} s ({rate:.0f} robot-iterations/s)"
    )
    if outcome.stopped_by == "hours":
        print(f"  stopped by --hours: continue with --resume --out {out_dir}")
    if outcome.best is not None:
        best = outcome.best
        print(f"  best: trial {best['number']} ({best['stage']}), objective {best['value']:.6g}")
        print(f"  values: {out_dir / 'best.toml'}")
    print(f"  report: {out_dir / 'study.md'}")
    return EXIT_OK if outcome.best is not None or outcome.trials_done == 0 else EXIT_FAILED


def cmd_sensitivity(args) -> int:
    from antnav.studies import StudyError
    from antnav.studies.engine import StudyStateError
    from antnav.studies.sensitivity import run_sensitivity
    from antnav.studies.sensitivity_file import load_sensitivity

    try:
        study = load_sensitivity(args.file)  # StudyError -> exit 2 before anything is written
    except StudyError as error:
        raise UsageError(str(error)) from None
    if args.report:
        from antnav.studies.sensitivity import report_problem

        problem = report_problem(Path(args.out or Path("logs") / study.name))
        if problem is not None:
            raise UsageError(problem)  # before the folder is made
    out_dir = _out_dir(args.out or None, Path("logs") / study.name, "sensitivity.json")
    try:
        outcome = run_sensitivity(
            study,
            out_dir,
            resume=args.resume or args.report,
            hours=args.hours,
            max_samples=0 if args.report else None,
            backend=args.backend,
            workers=args.workers,
            address=args.address,
            show_progress=None if not args.no_progress else False,
        )
    except StudyStateError as error:
        raise UsageError(str(error)) from None
    total = len(outcome.design.units)
    print(
        f"sensitivity {study.name}: {len(outcome.records)}/{total} samples "
        f"({outcome.evaluated_here} this session, {len(outcome.failed)} failed), runs computed "
        f"{outcome.runs_computed}, reused {outcome.runs_reused}; {outcome.wall_seconds:.1f} s"
    )
    if outcome.stopped_by == "hours":
        print(f"  stopped by --hours: continue with --resume --out {out_dir}")
    print(f"  report: {out_dir / 'sensitivity.md'}")
    return EXIT_OK if len(outcome.failed) < total else EXIT_FAILED


_positive = whole_number(1)
_non_negative = whole_number(0)


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of every subcommand (each documents all its flags in --help)."""
    from antnav.brain.config import SYSTEMS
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
            "One run of System 2 in the empty world at the reconstruction's defaults (about "
            "30 s of CPU time on one core). Writes the trajectory figure, the "
            "learning-evolution figure and the run's results under --out, and prints its "
            "counts beside the paper's Table I, the command for the values calibrated "
            "against Table I, and the paths."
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
        "--from",
        dest="from_suite",
        default=None,
        metavar="SUITE",
        help="take a suite's values for one run of --system: its brain overrides, world "
        "config, world and world parameters, drive, iterations and run 0's seed; a suite "
        "file or a shipped suite's name (antnav suite --list). Flags given beside it "
        "override the file's values",
    )
    run.add_argument(
        "--world",
        default=None,
        metavar="NAME|PATH",
        help="world name (empty, risky, rich) or MJCF file (default empty, or the suite's)",
    )
    run.add_argument(
        "--system",
        default=None,
        choices=SYSTEMS,
        help="the navigation system (default system2, or the suite's only one)",
    )
    run.add_argument(
        "--iterations",
        type=_positive,
        default=None,
        metavar="N",
        help="number of iterations (0.1 s of simulated time each); required unless --from",
    )
    run.add_argument(
        "--seed",
        type=_non_negative,
        default=None,
        metavar="S",
        help="seed of the initial weights (the run's only randomness); required unless "
        "--from (default: the suite's first seed)",
    )
    run.add_argument(
        "--drive",
        default=None,
        choices=DRIVES,
        help="kinematic (the paper's robot, default) or dynamic (MuJoCo physics); with "
        "--from, the suite's",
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
        "--world-param",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="a family world's geometry (repeatable; empty and risky only, MODEL R25), "
        "e.g. --world-param arena_side=60 --world-param target_side=1",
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
    suite.add_argument(
        "file",
        nargs="?",
        metavar="FILE.toml|NAME",
        help="the suite file, or the name of a suite shipped with antnav (e.g. table1)",
    )
    suite.add_argument(
        "--list", action="store_true", help="list the shipped suites, one line each, and exit"
    )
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
        help="tables, figures and the paper's claims from saved results",
        description=(
            "From each suite's output directory: report.md and table.csv in the layout of the "
            "paper's Tables I and II (mean, sd, 95% bootstrap CI, the paper's values beside, "
            "ratios, Mann–Whitney U, seed-paired Wilcoxon), comparisons.csv, and figures/; "
            "from a run's directory: its figures. Over all the suites given: claims.md and "
            "claims.csv, the paper's claims C1–C5 with our statistic, 95% CI, test, the "
            "paper's value and a verdict (rules in docs/CLAIMS.md), in the first suite's "
            "directory or --out. Never re-runs anything. Exit code 1 when some runs' files "
            "are unusable (each is named on stderr and in the reports, and left out), 2 on "
            "bad input."
        ),
    )
    rep.add_argument("dir", nargs="+", metavar="DIR", help="a suite's or a run's output directory")
    rep.add_argument(
        "--example-run",
        type=_non_negative,
        default=0,
        metavar="K",
        help="run index drawn as each system's example (default 0); must be a run of "
        "every suite given",
    )
    rep.add_argument(
        "--out",
        default=None,
        metavar="OUT",
        help="write everything here instead of into the directories: claims.md and "
        "claims.csv in OUT, the report of directory D in OUT/<D's name>/",
    )
    add_video_arguments(rep, report=True)
    rep.set_defaults(func=cmd_report)

    cal = commands.add_parser(
        "calibrate",
        help="search the model's unknowns against the paper (a study file, tasks/studies/)",
        description=(
            "Run or continue a study: Optuna trials, each a set of suites run through the "
            "usual backends, screened cheaply and the best confirmed at full size. Writes "
            "journal.log (the Optuna storage), runs/ (every run once), trials/, study.md, "
            "best.toml and figures/ in --out. A bad study file exits 2 before anything is "
            "written. See docs/STUDIES.md."
        ),
    )
    cal.add_argument("file", metavar="STUDY.toml", help="the study file")
    cal.add_argument(
        "--resume", action="store_true", help="continue the study in --out (after a stop or kill)"
    )
    cal.add_argument(
        "--trials",
        type=_positive,
        default=None,
        metavar="N",
        help="first-stage trials in all, over every session (default: the file's search.trials)",
    )
    cal.add_argument(
        "--hours",
        type=_hours,
        default=None,
        metavar="H",
        help="ask no new trial after H hours of this session (resume later with --resume)",
    )
    cal.add_argument(
        "--storage",
        default=None,
        metavar="URL",
        help="an Optuna RDB URL (e.g. sqlite:///study.db) instead of the journal file",
    )
    _add_study_execution(cal)
    cal.set_defaults(func=cmd_calibrate)

    sen = commands.add_parser(
        "sensitivity",
        help="global sensitivity of the claims to the constants (SALib: Morris, Sobol)",
        description=(
            "Run or continue a sensitivity study: a SALib design (Morris elementary effects, "
            "or Sobol indices) over the constants' ranges, every sample a set of suites run "
            "through the usual backends and run cache. Writes samples/, runs/, "
            "sensitivity.md, sensitivity.csv, ranking.json and figures/ in --out. A bad "
            "study file exits 2 before anything is written. See docs/STUDIES.md."
        ),
    )
    sen.add_argument("file", metavar="STUDY.toml", help="the sensitivity study file")
    sen.add_argument(
        "--resume", action="store_true", help="continue the study in --out (after a stop or kill)"
    )
    sen.add_argument(
        "--hours",
        type=_hours,
        default=None,
        metavar="H",
        help="start no new chunk of samples after H hours of this session; the report "
        "analyses the whole trajectories / blocks so far (resume later with --resume)",
    )
    sen.add_argument(
        "--report",
        action="store_true",
        help="evaluate nothing: write the report of the samples saved in --out (e.g. after a kill)",
    )
    _add_study_execution(sen)
    sen.set_defaults(func=cmd_sensitivity)

    add_view_command(commands)
    from antnav.scene_command import add_scene_parser

    add_scene_parser(commands, parse_set)
    return parser


def _add_study_execution(parser: argparse.ArgumentParser) -> None:
    """Where and how a study (calibrate, sensitivity) runs: backend, workers, folder, progress."""
    parser.add_argument(
        "--backend",
        default="local",
        choices=("local", "ray"),
        help="local processes (default) or Ray (pip install 'antnav[ray]')",
    )
    parser.add_argument(
        "--address", default=None, metavar="ADDR", help="join this Ray cluster (with --backend ray)"
    )
    parser.add_argument(
        "--workers",
        type=_positive,
        default=None,
        metavar="N",
        help="worker processes (default: the number of cores)",
    )
    parser.add_argument(
        "--out", default=None, metavar="DIR", help="the study folder (default logs/STUDY_NAME)"
    )
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")


class Terminated(KeyboardInterrupt):
    """SIGTERM (``kill PID``), raised in the main thread like Ctrl-C."""


def _terminate(signum, frame) -> None:
    # One clean stop: a second SIGTERM during the cleanup kills at once (as kill -9 would,
    # which every output survives).
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    raise Terminated()


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``antnav`` console script; returns the exit code.

    SIGTERM stops a command as Ctrl-C does, so that a study or suite stopped by ``kill``
    still closes its workers and records its session (exit code 143, 130 for Ctrl-C).
    """
    parser = build_parser()
    args = parser.parse_args(argv)
    in_main_thread = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGTERM, _terminate) if in_main_thread else None
    try:
        return _dispatch(args)
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


def _dispatch(args) -> int:
    from antnav.recording import RecordingError
    from antnav.runs.backends import RayUnavailable
    from antnav.runs.single import RunFailed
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
    except Terminated:
        print(f"antnav {args.command}: terminated (SIGTERM){_resume_hint(args)}", file=sys.stderr)
        return EXIT_TERMINATED
    except KeyboardInterrupt:
        print(f"antnav {args.command}: interrupted{_resume_hint(args)}", file=sys.stderr)
        return EXIT_INTERRUPTED


def _resume_hint(args) -> str:
    """How to continue a stopped command that can be resumed (suite, calibrate, sensitivity)."""
    if args.command not in ("suite", "calibrate", "sensitivity"):
        return ""
    out = f" --out {args.out}" if getattr(args, "out", None) else ""
    return (
        f"; the finished work is kept: continue with `antnav {args.command} {args.file} "
        f"--resume{out}`"
    )


if __name__ == "__main__":
    sys.exit(main())
