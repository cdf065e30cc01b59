"""``antnav report``: tables, figures and the paper's claims from saved results."""

from __future__ import annotations

import sys
from pathlib import Path

from antnav.cli import common, media

NAME = "report"
HELP = "tables, figures and the paper's claims from saved results"
DESCRIPTION = (
    "From each suite's output directory: report.md and table.csv in the layout of the "
    "paper's Tables I and II (mean, sd, 95% bootstrap CI, the paper's values beside, "
    "ratios, Mann–Whitney U, seed-paired Wilcoxon), comparisons.csv, and figures/; "
    "from a run's directory: its figures. Over all the suites given: claims.md and "
    "claims.csv, the paper's claims C1–C5 with our statistic, 95% CI, test, the "
    "paper's value and a verdict (rules in docs/CLAIMS.md), in the first suite's "
    "directory or --out. Never re-runs anything. Exit code 1 when some runs' files "
    "are unusable (each is named on stderr and in the reports, and left out), 2 on "
    "bad input."
)


def add_arguments(rep) -> None:
    """The command's flags, added to its parser."""
    rep.add_argument("dir", nargs="+", metavar="DIR", help="a suite's or a run's output directory")
    rep.add_argument(
        "--example-run",
        type=common.non_negative,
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
    media.add_video_arguments(rep, report=True)


def handle(args) -> int:
    from antnav.report.render import ReportError, report_many

    if args.video:
        media.check_video_renderer()  # before the report is written, not after
    try:
        results = report_many(
            [Path(d) for d in args.dir],
            out=Path(args.out) if args.out else None,
            example_run=args.example_run,
        )
    except ReportError as error:
        if str(error).startswith("example run"):
            raise common.UsageError(f"--example-run {args.example_run}: {error}") from None
        raise common.UsageError(str(error)) from None
    skipped, failed = [], {}
    for files in results:
        if files.markdown:
            print(f"report: {files.markdown}")
        for path in files.csv + files.figures:
            print(f"  {path}")
        if files.missing:
            print(f"  ({len(files.missing)} planned runs have no results yet)")
        skipped += files.skipped
        failed.update(files.failed)
    for files in results:
        for path in files.claims:
            print(f"claims: {path}")
    if args.video:
        from antnav.report.video import example_run_videos

        for directory in args.dir:
            for path in example_run_videos(Path(directory), args.example_run, args.video_every):
                print(f"video: {path}")
    if failed:
        print(f"{len(failed)} runs failed (their errors in failures.txt):", file=sys.stderr)
        for relpath, error in sorted(failed.items()):
            print(f"  {relpath}: {(error.splitlines() or [''])[0]}", file=sys.stderr)
    if skipped:
        print(f"{len(skipped)} runs skipped, their files are unusable:", file=sys.stderr)
        for entry in skipped:
            print(f"  {entry}", file=sys.stderr)
    return common.EXIT_FAILED if skipped or failed else common.EXIT_OK
