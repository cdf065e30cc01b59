"""CPU time of each test: the fast tier's size (issue 35), or any selection of the tests.

    python bench/bench_tests.py                      # the fast tier: pytest -m "not slow"
    python bench/bench_tests.py --all                # every test (what CI runs)
    python bench/bench_tests.py --top 60 --out /tmp/cpu.tsv -- tests/runs  # extra pytest args

Runs pytest in this process, one test at a time (no xdist workers), and charges each test
the CPU time (user + system) of its setup, call and teardown: this process's
(``getrusage(RUSAGE_SELF)``), plus that of the processes below it: the larger of the
children it waited for (``RUSAGE_CHILDREN``: subprocesses, multiprocessing workers) and the
CPU seen by sampling its descendants (psutil, 4 times a second: Ray's GCS, raylet and
workers, which are not waited for; what a process spends after its last sample is missed).
CPU time, not wall time: others' load on a shared machine inflates wall time
(``--durations``), hardly CPU time. A module- or session-scoped fixture's setup is charged
to the first test that uses it; its cost is also printed on its own ("shared"), so marking
that test slow moves the cost to the next test of its file, it does not remove it. Prints
the top N tests, the total per test file and the total. Not a test: nothing is asserted,
figures are printed.
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import resource
import sys
import threading
import time
from collections import defaultdict
from pathlib import Path

import pytest


class Descendants:
    """CPU seen in the processes below this one that are not waited for by it (Ray's GCS,
    raylet and workers are not): every descendant is sampled a few times a second, and at
    each test's start and end, its CPU so far kept. What a process spends after its last
    sample is not seen. Without psutil, nothing is seen."""

    def __init__(self, interval: float = 0.25) -> None:
        self.seen: dict[tuple[int, float], float] = {}
        self.lock = threading.Lock()
        try:
            import psutil
        except ImportError:
            self.me = None
            return
        self.me = psutil.Process()
        threading.Thread(target=self._run, args=(interval,), daemon=True).start()

    def _run(self, interval: float) -> None:
        while True:
            time.sleep(interval)
            self.sample()

    def sample(self) -> float:
        """Sample every descendant now; the CPU seen in all of them so far."""
        if self.me is None:
            return 0.0
        import psutil

        try:
            below = self.me.children(recursive=True)
        except psutil.Error:
            below = []
        for process in below:
            try:
                with process.oneshot():
                    key = (process.pid, process.create_time())
                    times = process.cpu_times()
            except psutil.Error:
                continue
            with self.lock:
                self.seen[key] = max(self.seen.get(key, 0.0), times.user + times.system)
        with self.lock:
            return sum(self.seen.values())


class Clock:
    """CPU seconds since the clock was read last, by this process and below it: this
    process's (``RUSAGE_SELF``), plus the larger of its waited-for children's
    (``RUSAGE_CHILDREN``) and the CPU seen in its descendants (``Descendants``): a child that
    is waited for is counted once, at the end; one that is not, as it goes."""

    def __init__(self) -> None:
        self.descendants = Descendants()

    def read(self) -> tuple[float, float, float]:
        own = resource.getrusage(resource.RUSAGE_SELF)
        children = resource.getrusage(resource.RUSAGE_CHILDREN)
        return (
            own.ru_utime + own.ru_stime,
            children.ru_utime + children.ru_stime,
            self.descendants.sample(),
        )

    @staticmethod
    def spent(start: tuple[float, float, float], end: tuple[float, float, float]) -> float:
        own, waited, seen = (b - a for a, b in zip(start, end, strict=True))
        return own + max(waited, seen)


class CpuTimes:
    """A pytest plugin: CPU seconds per test (setup + call + teardown) and per shared fixture."""

    def __init__(self, live: Path | None = None) -> None:
        self.live = live  # each test's row is appended there as soon as it is measured
        self.tests: dict[str, tuple[float, float]] = {}  # nodeid -> (cpu, wall)
        self.shared: dict[str, float] = defaultdict(float)  # nodeid -> its shared fixtures' cpu
        self.fixtures: list[tuple[float, str, str, str]] = []  # (cpu, scope, fixture, nodeid)
        self.outcomes: dict[str, str] = {}
        self._current = ""
        self.clock = Clock()
        self._session_start = self.clock.read()
        self.session_cpu = 0.0

    @pytest.hookimpl(tryfirst=True)
    def pytest_sessionstart(self, session):
        self._session_start = self.clock.read()

    @pytest.hookimpl(hookwrapper=True)
    def pytest_runtest_protocol(self, item, nextitem):
        self._current = item.nodeid
        cpu, wall = self.clock.read(), time.perf_counter()
        yield
        spent = self.clock.spent(cpu, self.clock.read())
        self.tests[item.nodeid] = (spent, time.perf_counter() - wall)
        if self.live is not None:
            spent, seconds = self.tests[item.nodeid]
            with self.live.open("a", encoding="utf-8") as f:
                shared = self.shared[item.nodeid]
                f.write(f"{spent:.3f}\t{shared:.3f}\t{seconds:.3f}\t{item.nodeid}\n")

    @pytest.hookimpl(hookwrapper=True)
    def pytest_fixture_setup(self, fixturedef, request):
        if fixturedef.scope == "function":
            yield
            return
        cpu = self.clock.read()
        yield
        spent = self.clock.spent(cpu, self.clock.read())
        self.fixtures.append((spent, fixturedef.scope, fixturedef.argname, self._current))
        self.shared[self._current] += spent

    def pytest_runtest_logreport(self, report):
        if report.when == "call" or report.outcome != "passed":
            self.outcomes.setdefault(report.nodeid, report.outcome)

    @pytest.hookimpl(trylast=True)
    def pytest_sessionfinish(self, session):
        self.session_cpu = self.clock.spent(self._session_start, self.clock.read())


def report(plugin: CpuTimes, top: int, out: Path | None) -> None:
    rows = sorted(plugin.tests.items(), key=lambda kv: -kv[1][0])
    total = sum(cpu for cpu, _ in plugin.tests.values())
    if out is not None:
        with out.open("w", encoding="utf-8") as f:
            f.write("cpu_s\tshared_fixture_cpu_s\twall_s\toutcome\ttest\n")
            for nodeid, (cpu, wall) in rows:
                outcome = plugin.outcomes.get(nodeid, "?")
                f.write(
                    f"{cpu:.3f}\t{plugin.shared[nodeid]:.3f}\t{wall:.3f}\t{outcome}\t{nodeid}\n"
                )
    print(f"\nTop {min(top, len(rows))} of {len(rows)} tests by CPU seconds (setup+call+teardown):")
    print(f"{'cpu s':>8} {'shared':>7} {'wall s':>7}  test")
    for nodeid, (cpu, wall) in rows[:top]:
        shared = plugin.shared[nodeid]
        print(f"{cpu:8.2f} {shared:7.2f} {wall:7.2f}  {nodeid}")
    fixtures = sorted(plugin.fixtures, reverse=True)
    if fixtures:
        print("\nShared fixtures (module/session scope) over 0.5 CPU s, charged to the test named:")
        for cpu, scope, name, nodeid in fixtures:
            if cpu >= 0.5:
                print(f"{cpu:8.2f}  {scope:<8} {name:<28} {nodeid}")
    per_file: dict[str, float] = defaultdict(float)
    for nodeid, (cpu, _) in plugin.tests.items():
        per_file[nodeid.split("::")[0]] += cpu
    print(f"\nTest files by CPU seconds (top {min(top, len(per_file))} of {len(per_file)}):")
    for name, cpu in sorted(per_file.items(), key=lambda kv: -kv[1])[:top]:
        print(f"{cpu:8.2f}  {name}")
    print(
        f"\nTotal: {total:.1f} CPU s over {len(rows)} tests "
        f"({plugin.session_cpu:.1f} CPU s for the whole session, collection included)"
    )


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--all", action="store_true", help="every test, the slow ones too")
    parser.add_argument("--top", type=int, default=30, help="how many tests to print")
    parser.add_argument("--out", type=Path, default=None, help="also write every test's row (TSV)")
    parser.add_argument(
        "--live", type=Path, default=None, help="append each test's row there as it ends"
    )
    parser.add_argument("pytest_args", nargs="*", help="more pytest arguments (after --)")
    args = parser.parse_args()
    argv = ["-q"]
    if importlib.util.find_spec("xdist") is not None:
        argv += ["-n", "0"]  # one process: getrusage is then per test
    if not args.all:
        argv += ["-m", "not slow"]
    plugin = CpuTimes(args.live)
    # the checkout's root, as `python -m pytest` from it has: the tests import `tests.*`
    root = str(Path(__file__).resolve().parents[1])
    if root not in sys.path:
        sys.path.insert(0, root)
    os.chdir(root)
    code = pytest.main(argv + args.pytest_args, plugins=[plugin])
    report(plugin, args.top, args.out)
    return int(code)


if __name__ == "__main__":
    sys.exit(main())
