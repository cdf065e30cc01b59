"""Run the Braitenberg baseline's suites (issue 34 item 5) one after another under a ceiling.

    python -m scripts.baseline.run_suites --out logs/baseline [--hours 2] [--workers 2]
        [--reuse-from DIR]

Each suite of ``SUITES`` (Table II first: the comparison the paper's claim is about) runs by
``antnav suite --resume --no-report`` into OUT/<suite name>, so a suite cut by the end of a
session resumes where it stopped. `OUT/ledger.jsonl` holds one line per finished invocation
with its CPU seconds by getrusage(RUSAGE_CHILDREN); a suite is not started when the CPU time
of the ledger plus the largest suite's so far would pass the ceiling. An invocation killed
with its session leaves no line: its CPU time is not counted (say so in the report).
``--reuse-from DIR``: each suite copies the runs DIR/<suite name> holds with its own run keys
(``antnav suite --reuse``), e.g. Systems 1 and 2 of an earlier pass whose vehicle changed.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import time
from pathlib import Path

from scripts import TASKS

#: Where its suite files are.
HERE = TASKS / "baseline"
SUITES = (
    "table2_joint_braitenberg",
    "table2_braitenberg",
    "table1_joint_braitenberg",
    "table1_braitenberg",
)


def ledger_rows(ledger: Path) -> list[dict]:
    """The ledger's rows, oldest first (none when it does not exist)."""
    if not ledger.is_file():
        return []
    return [json.loads(line) for line in ledger.read_text().splitlines() if line.strip()]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("logs/baseline"))
    parser.add_argument("--hours", type=float, default=2.0, help="CPU-hour ceiling")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--reuse-from", type=Path, default=None)
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    ledger = args.out / "ledger.jsonl"
    for name in SUITES:
        rows = ledger_rows(ledger)
        if any(r["suite"] == name and r["code"] == 0 for r in rows):
            continue
        spent = sum(r["cpu_seconds"] for r in rows)
        largest = max((r["cpu_seconds"] for r in rows), default=0.0)
        if spent + largest > args.hours * 3600:
            print(f"ceiling: {spent / 3600:.2f} CPU-h spent, {name} not started", flush=True)
            return 0
        command = [sys.executable, "-m", "antnav.cli", "suite", str(HERE / f"{name}.toml")]
        command += ["--resume", "--out", str(args.out / name), "--no-progress", "--no-report"]
        command += ["--workers", str(args.workers)]
        if args.reuse_from is not None and (args.reuse_from / name).is_dir():
            command += ["--reuse", str(args.reuse_from / name)]
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        started = time.perf_counter()
        code = subprocess.call(command)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        row = {"suite": name, "code": code, "cpu_seconds": round(cpu, 3)}
        row["wall_seconds"] = round(time.perf_counter() - started, 3)
        with ledger.open("a") as stream:
            stream.write(json.dumps(row) + "\n")
        print(json.dumps(row), flush=True)
        if code != 0:
            print(f"run_suites: {name} exited {code}; stopped", flush=True)
            return 1
    print("all suites done", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
