"""``antnav suite``: every run of a suite file, then its report."""

from __future__ import annotations

import sys
import time
from pathlib import Path

from antnav.cli.common import (
    EXIT_FAILED,
    EXIT_OK,
    UsageError,
    add_backend_flags,
    check_backend_flags,
    checked_out_dir,
    show_progress,
)


def add_parser(commands) -> None:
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
        "--resume", action="store_true", help="run only the runs whose results are missing in --out"
    )
    add_backend_flags(suite, "output directory (default logs/SUITE_NAME)")
    suite.add_argument(
        "--no-report", action="store_true", help="do not write the report at the end"
    )
    suite.set_defaults(func=handle)


def handle(args) -> int:
    from antnav.runs.outdir import FolderLocked, folder_lock
    from antnav.runs.schedule import SuiteStateError, run_suite
    from antnav.runs.suite import load_suite

    suite = load_suite(args.file)  # SuiteError -> exit 2 before anything is written
    check_backend_flags(args)
    out_dir = checked_out_dir(args.out, Path("logs") / suite.name)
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
                show_progress=show_progress(args),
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
        from antnav.report.render import report_many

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
