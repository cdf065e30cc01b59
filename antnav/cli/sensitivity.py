"""``antnav sensitivity``: a SALib study of the claims' sensitivity to the constants."""

from __future__ import annotations

from pathlib import Path

from antnav.cli import common

NAME = "sensitivity"
HELP = "global sensitivity of the claims to the constants (SALib: Morris, Sobol)"
DESCRIPTION = (
    "Run or continue a sensitivity study: a SALib design (Morris elementary effects, "
    "or Sobol indices) over the constants' ranges, every sample a set of suites run "
    "through the usual backends and run cache. Writes samples/, runs/, "
    "sensitivity.md, sensitivity.csv, ranking.json and figures/ in --out. A bad "
    "study file exits 2 before anything is written. See docs/STUDIES.md."
)


def add_arguments(sen) -> None:
    """The command's flags, added to its parser."""
    common.add_study_flags(
        sen,
        "the sensitivity study file",
        "start no new chunk of samples after H hours of this session; the report "
        "analyses the whole trajectories / blocks so far (resume later with --resume)",
    )
    sen.add_argument(
        "--report",
        action="store_true",
        help="evaluate nothing: write the report of the samples saved in --out (e.g. after a kill)",
    )


def handle(args) -> int:
    from antnav.studies.sensitivity.run import run_sensitivity
    from antnav.studies.sensitivity.study import load_sensitivity

    common.check_backend_flags(args)
    study = load_sensitivity(args.file)  # a StudyError: exit 2 before anything is written
    if args.report:
        from antnav.studies.sensitivity.run import report_problem

        problem = report_problem(Path(args.out or Path("logs") / study.name))
        if problem is not None:
            raise common.UsageError(problem)  # before the folder is made
    out_dir = common.study_folder(args, study.name, "sensitivity.json")
    outcome = run_sensitivity(
        study,
        out_dir,
        resume=args.resume or args.report,
        hours=args.hours,
        max_samples=0 if args.report else None,
        **common.backend_options(args),
    )
    total = len(outcome.design.units)
    print(
        f"sensitivity {study.name}: {len(outcome.records)}/{total} samples "
        f"({outcome.evaluated_here} this session, {len(outcome.failed)} failed), runs computed "
        f"{outcome.runs_computed}, reused {outcome.runs_reused}; {outcome.wall_seconds:.1f} s"
    )
    if outcome.stopped_by == "hours":
        print(f"  stopped by --hours: continue with --resume --out {out_dir}")
    print(f"  report: {out_dir / 'sensitivity.md'}")
    return common.EXIT_OK if len(outcome.failed) < total else common.EXIT_FAILED
