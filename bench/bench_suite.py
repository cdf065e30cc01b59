"""Speed of suites: robot-iterations per second, against a baseline measured in this run.

    python bench/bench_suite.py                       # batch-size scan only (seconds)
    python bench/bench_suite.py --suite tasks/table1.toml --out logs/bench-table1
                                                      # + the whole suite with the defaults

The baseline is one run stepped alone (B = 1) in this process; every figure is printed as
robot-iterations per second and as a ratio to that baseline. Not a test: nothing is
asserted, figures are printed.
"""

from __future__ import annotations

import argparse
import dataclasses
import shutil
import time
from pathlib import Path

from antnav.runs import RunSpec, load_suite, run_batch, run_suite
from antnav.runs.backends import default_workers


def rate(batch: int, iterations: int, system: str, world: str) -> float:
    """Robot-iterations per second of one lockstep batch of ``batch`` runs."""
    specs = [
        RunSpec(world, system, "kinematic", seed, seed % 3, iterations, {}) for seed in range(batch)
    ]
    started = time.perf_counter()
    run_batch(specs)
    return batch * iterations / (time.perf_counter() - started)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--suite", type=Path, default=None, help="also run this suite file")
    parser.add_argument(
        "--out",
        type=Path,
        default=Path("logs/bench-suite"),
        help="the suite's output directory (replaced)",
    )
    parser.add_argument("--workers", type=int, default=None, help="default: the cores here")
    parser.add_argument("--runs", type=int, default=None, help="shrink the suite: runs")
    parser.add_argument(
        "--iterations", type=int, default=None, help="shrink the suite: iterations per run"
    )
    parser.add_argument(
        "--batch-size",
        type=int,
        default=None,
        help="override the suite's batch_size (results do not change)",
    )
    parser.add_argument("--scan-iterations", type=int, default=3000)
    parser.add_argument("--system", default="system2")
    parser.add_argument("--world", default="empty")
    args = parser.parse_args()

    rate(1, 10, args.system, args.world)  # warm-up: imports, MJCF compilation, caches
    base = rate(1, args.scan_iterations, args.system, args.world)
    print(
        f"baseline: B = 1, {args.system} in {args.world}: {base:,.0f} robot-iterations/s "
        f"({1e6 / base:.1f} us per robot-iteration)"
    )
    for batch in (4, 8, 16, 32):
        r = rate(batch, args.scan_iterations, args.system, args.world)
        print(
            f"  B = {batch:2d}: {r:,.0f} robot-iterations/s = {r / base:.2f} x baseline "
            f"({1e6 / r:.1f} us per robot-iteration)"
        )

    if args.suite is None:
        return
    suite = load_suite(args.suite)
    changes = {k: v for k, v in (("runs", args.runs), ("iterations", args.iterations)) if v}
    if args.batch_size:
        suite = dataclasses.replace(suite, batch_size=args.batch_size)
    if changes:
        runs = changes.get("runs", suite.runs)
        changes["seeds"] = tuple(suite.seeds[0] + i for i in range(runs))
        changes["record"] = ()
        suite = dataclasses.replace(suite, **changes)
    if args.out.exists():
        shutil.rmtree(args.out)
    workers = args.workers or default_workers()
    started = time.perf_counter()
    outcome = run_suite(suite, args.out, workers=workers)
    wall = time.perf_counter() - started
    robot_iterations = outcome.robot_iterations
    r = robot_iterations / wall
    print(
        f"suite {suite.name}: {outcome.finished} runs x {suite.iterations} iterations on "
        f"{workers} workers in {wall:.1f} s ({wall / 60:.2f} min): {r:,.0f} robot-iterations/s "
        f"= {r / base:.2f} x baseline; {len(outcome.failures)} failed"
    )
    from antnav.report.render import suite_report

    started = time.perf_counter()
    files = suite_report(args.out)
    print(f"report in {time.perf_counter() - started:.1f} s: {files.markdown}")
    print(files.markdown.read_text())


if __name__ == "__main__":
    main()
