"""``antnav run``: one run, its files and figures (and a recording, a video)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

from antnav.cli import common, media
from antnav.world.vocabulary import DRIVES, is_world_path

NAME = "run"
HELP = "one run"
DESCRIPTION = (
    "One run. Writes DIR/summary.json (counts, wall time, the full config), "
    "DIR/events.csv (iteration, kind, x, y, object), DIR/trajectory.npz (poses) and "
    "the figures DIR/trajectory.png and DIR/learning.png."
)


def add_arguments(run) -> None:
    """The command's flags, added to its parser."""
    from antnav.brain.config import SYSTEMS
    from antnav.runs.spec import BUILTIN_CONTROLLERS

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
        metavar="|".join((*SYSTEMS, *BUILTIN_CONTROLLERS)),
        help="the navigation system (default system2, or the suite's only one); "
        "braitenberg: the reference vehicle that learns nothing; with --from, any of the "
        "suite's systems, a controller of its [controllers] tables too",
    )
    run.add_argument(
        "--controller",
        default=None,
        metavar="REF",
        help="a controller of your own instead of --system: 'path/to/file.py:function' "
        "(relative to the working directory) or 'package.module:function', a factory "
        "(batch, seeds, **params) -> object with step(observation) -> delta (README)",
    )
    common.add_size_flags(
        run,
        None,
        None,
        "number of iterations (0.1 s of simulated time each); required unless --from",
        "seed of the initial weights (the run's only randomness); required unless "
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
        type=common.non_negative,
        default=0,
        metavar="K",
        help="start pose index of the world (default 0)",
    )
    common.add_key_value_flag(
        run, "--set", "override a brain config value (repeatable), e.g. --set phi=0.4"
    )
    common.add_key_value_flag(
        run,
        "--controller-set",
        "a param of --controller's factory or of --system braitenberg (repeatable), "
        "e.g. --controller-set gain=2",
    )
    common.add_key_value_flag(
        run,
        "--world-set",
        "override a world config value (repeatable), e.g. --world-set sensor_range=6",
    )
    common.add_key_value_flag(
        run,
        "--world-param",
        "a family world's geometry (repeatable; empty and risky only, MODEL R25), "
        "e.g. --world-param arena_side=60 --world-param target_side=1",
    )
    run.add_argument(
        "--out",
        default=None,
        metavar="DIR",
        help="output directory (default logs/run-WORLD-SYSTEM-seedS-iN, then the start, "
        "drive, --from suite and a digest of --set/--world-set/--world-param when given)",
    )
    media.add_record_arguments(run)
    media.add_video_arguments(run)


def handle(args) -> int:
    spec, world_spec = run_spec(args, *run_values(args))
    default = common.default_run_dir(spec, world_spec.name, args.from_suite)
    from antnav.report.render import report
    from antnav.report.video import run_video
    from antnav.runs.single import run_one

    # The video's flags are checked before the output folder is made, so a bad one leaves
    # nothing behind.
    video = media.video_path_from_args(args, Path(default if args.out is None else args.out))
    if video is not None and spec.world_config.get("target_return", "capture") != "capture":
        raise common.UsageError(
            "--video: a video replays only the default target return rule (capture), not "
            f"--world-set target_return={spec.world_config['target_return']}"
        )
    out_dir = common.checked_out_dir(args.out, default, "summary.json")
    recorder = media.recorder_from_args(args, out_dir)
    summary = run_one(spec, world_spec, out_dir, observer=recorder)
    report(out_dir)  # the run's figures
    print_run(summary, out_dir)
    if video is not None:
        print(f"  {run_video(out_dir, video, every=args.video_every)}")
    return common.EXIT_OK


def run_values(args) -> tuple[dict, dict, dict, object]:
    """``antnav run``'s flags, over ``--from SUITE``'s values when given: fills in
    args.world, system, drive, iterations and seed; returns (overrides, world config,
    world params, the suite's ControllerRef of the system or None)."""
    from antnav.brain.config import SYSTEMS
    from antnav.runs.spec import BUILTIN_CONTROLLERS

    sets = common.parse_set(args.set, "--set")
    world_sets = common.parse_set(args.world_set, "--world-set")
    params = common.parse_set(args.world_param, "--world-param")
    if args.from_suite is None:
        missing = [
            f for f, v in (("--iterations", args.iterations), ("--seed", args.seed)) if v is None
        ]
        if missing:
            raise common.UsageError(
                f"the following arguments are required: {', '.join(missing)} (or --from SUITE)"
            )
        args.world = args.world or "empty"
        args.system = args.system or "system2"
        args.drive = args.drive or "kinematic"
        if args.system not in (*SYSTEMS, *BUILTIN_CONTROLLERS):
            raise common.UsageError(
                f"--system {args.system!r}: one of {', '.join((*SYSTEMS, *BUILTIN_CONTROLLERS))}"
                " (a suite's own controller: --from SUITE --system NAME; a file: --controller)"
            )
        return sets, world_sets, params, None
    from antnav.runs.from_suite import merge_run_flags

    flags = {k: getattr(args, k) for k in ("system", "world", "drive", "iterations", "seed")}
    values = merge_run_flags(args.from_suite, flags, sets, world_sets, params)
    for key in flags:
        setattr(args, key, getattr(values.spec, key))
    spec = values.spec
    return spec.overrides, spec.world_config, spec.world_params, spec.controller


def run_controller(args, overrides, from_suite=None):
    """(system name, ControllerRef or None) of ``--controller`` / ``--system`` (issue 34);
    ``from_suite``: the ``--from`` suite's controller of ``--system``, its params under
    ``--controller-set``'s."""
    from antnav.runs.controllers import ControllerError, controller_ref, resolve_reference
    from antnav.runs.spec import BUILTIN_CONTROLLERS, ControllerRef

    params = common.parse_set(getattr(args, "controller_set", None), "--controller-set")
    reference = getattr(args, "controller", None)
    if reference is None and from_suite is not None:  # --set was refused with the suite
        return args.system, dataclasses.replace(from_suite, params={**from_suite.params, **params})
    if reference is None and args.system not in BUILTIN_CONTROLLERS:
        if params:
            raise common.UsageError("--controller-set: needs --controller or a controller --system")
        return args.system, None
    if overrides:
        raise common.UsageError("--set: a controller has no brain config; use --controller-set")
    if reference is None:
        return args.system, ControllerRef(BUILTIN_CONTROLLERS[args.system], params)
    try:
        resolved = resolve_reference(reference, Path.cwd())
        ref = controller_ref(resolved, params)
    except ControllerError as error:
        raise common.UsageError(f"--controller: {error}") from None
    module = resolved.rsplit(":", 1)[0]
    name = Path(module).stem if module.endswith(".py") else module.rsplit(".", 1)[-1]
    return name, ref


def run_spec(args, overrides, world_config, world_params=None, suite_controller=None):
    """The RunSpec of ``antnav run``'s flags and its loaded world, checked once
    (:func:`antnav.runs.checks.validate_run`, as a suite's runs are): UsageError naming the
    flag at fault; a controller's dry first step before anything is written.
    ``suite_controller``: the ``--from`` suite's controller of ``--system`` (or None)."""
    from antnav.runs import RunSpec
    from antnav.runs.checks import RunValueError, validate_run

    system, controller = run_controller(args, overrides, suite_controller)
    world = args.world
    if is_world_path(world):
        world = str(Path(world).resolve())
    spec = RunSpec(
        world=world,
        system=system,
        drive=args.drive,
        seed=args.seed,
        start=args.start,
        iterations=args.iterations,
        overrides=overrides,
        world_config=world_config,
        world_params=world_params or {},
        controller=controller,
    )
    try:
        world_spec = validate_run(spec)
    except RunValueError as error:
        raise _flag_error(args, error) from None
    if controller is not None:  # a dry first step, before the output folder is made
        from antnav.runs.controllers import ControllerError, dry_step

        try:
            dry_step(spec, [spec.seed])
        except ControllerError as error:
            raise common.UsageError(f"--controller: {error}") from None
    return spec, world_spec


def _flag_error(args, error) -> common.UsageError:
    """The UsageError naming the flag of a RunValueError's part."""
    if error.part == "overrides":
        return common.UsageError(f"--set {error.key}: {error}", key=error.key)
    if error.part == "world_config":
        return common.UsageError(f"--world-set {error.key}: {error}", key=error.key)
    if error.part == "world_params":
        return common.UsageError(f"--world-param {error}")
    if error.part == "memory":
        key = "--iterations" if error.key == "iterations" else "--set n_neurons"
        return common.UsageError(f"{key}: {error}", key=key)
    if error.part == "start":
        return common.UsageError(f"--start {args.start}: {error}")
    return common.UsageError(f"--world {args.world!r}: {error}")


def print_run(summary: dict, out_dir: Path, after_counts: list[str] = ()) -> None:
    """A run's counts, the lines ``after_counts`` (the demo's comparison) and its files."""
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
        "brain_state.npz",
        "trajectory.png",
        "learning.png",
        "run.rrd",
    ):
        if (out_dir / name).exists():
            print(f"  {out_dir / name}")
