"""``antnav calibrate``: an Optuna study of the model's unknowns against the paper."""

from __future__ import annotations

from antnav.cli import common

NAME = "calibrate"
HELP = "search the model's unknowns against the paper (a study file, tasks/studies/)"
DESCRIPTION = (
    "Run or continue a study: Optuna trials, each a set of suites run through the "
    "usual backends, screened cheaply and the best confirmed at full size. Writes "
    "journal.log (the Optuna storage), runs/ (every run once), trials/, study.md, "
    "best.toml and figures/ in --out. A bad study file exits 2 before anything is "
    "written. See docs/STUDIES.md."
)


def add_arguments(cal) -> None:
    """The command's flags, added to its parser."""
    common.add_study_flags(
        cal,
        "the study file",
        "ask no new trial and start no later stage after H hours of this session (resume "
        "later with --resume)",
    )
    cal.add_argument(
        "--trials",
        type=common.positive,
        default=None,
        metavar="N",
        help="first-stage trials in all, over every session (default: the file's search.trials)",
    )
    cal.add_argument(
        "--storage",
        default=None,
        metavar="URL",
        help="an Optuna RDB URL (e.g. sqlite:///study.db) instead of the journal file",
    )


def handle(args) -> int:
    from antnav.studies import load_study
    from antnav.studies.calibration.search import check_storage, run_study

    common.check_backend_flags(args)
    study = load_study(args.file)  # a StudyError: exit 2 before anything is written
    if args.storage is not None:
        check_storage(args.storage)  # a bad URL: exit 2 before --out is made
    out_dir = common.study_folder(args, study.name, "study.json")
    outcome = run_study(
        study,
        out_dir,
        resume=args.resume,
        trials=args.trials,
        hours=args.hours,
        storage=args.storage,
        **common.backend_options(args),
    )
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
    done = outcome.best is not None or outcome.trials_done == 0
    return common.EXIT_OK if done else common.EXIT_FAILED
