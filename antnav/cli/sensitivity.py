"""``antnav sensitivity``: a SALib study of the claims' sensitivity to the constants."""

from __future__ import annotations

from pathlib import Path

from antnav.cli.common import (
    EXIT_FAILED,
    EXIT_OK,
    UsageError,
    add_backend_flags,
    check_backend_flags,
    hours,
    show_progress,
)


def add_parser(commands) -> None:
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
        type=hours,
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
    add_backend_flags(sen, "the study folder (default logs/STUDY_NAME)")
    sen.set_defaults(func=handle)


def handle(args) -> int:
    from antnav.studies import StudyError
    from antnav.studies.calibration.search import StudyStateError
    from antnav.studies.sensitivity.run import run_sensitivity
    from antnav.studies.sensitivity.study import load_sensitivity

    check_backend_flags(args)
    try:
        study = load_sensitivity(args.file)  # StudyError -> exit 2 before anything is written
    except StudyError as error:
        raise UsageError(str(error)) from None
    out_dir = Path(args.out) if args.out else Path("logs") / study.name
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
            show_progress=show_progress(args),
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
