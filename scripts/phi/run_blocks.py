"""Run the φ test (results/phi/RULE.md) in seed blocks across its four arms, under a ceiling.

    python -m scripts.phi.run_blocks --out logs/phi [--hours 2] [--workers 2]

Block k holds seeds 9801 + 24k … (24 seeds, the last block 4), so every block holds the
three start poses equally; each block runs through arms A, B, C, D before the next starts,
so a stop leaves complete quadruples. Each (arm, block) is a suite derived from the arm's
pre-registered file (name, seed and runs replaced; checked to plan a subset of the arm's run
keys) run by `antnav suite --resume` into OUT/<arm>/b<k>; an interrupted block resumes.
`OUT/ledger.jsonl` holds one line per finished (arm, block) with its CPU seconds by
getrusage(RUSAGE_CHILDREN); the ceiling counts every line, earlier sessions' included.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import re
import resource
import subprocess
import sys
import time
from pathlib import Path

from scripts import TASKS

#: Where its suite files are.
HERE = TASKS / "phi"
ARMS = ("A", "B", "C", "D")
FIRST_SEED, RUNS, BLOCK = 9801, 100, 24


def blocks(runs: int = RUNS) -> list[tuple[int, int, int]]:
    """(block index, first seed, runs) of every block of the first ``runs`` seeds, in order."""
    return [(k, FIRST_SEED + s, min(BLOCK, runs - s)) for k, s in enumerate(range(0, runs, BLOCK))]


def block_suite(
    arm: str, k: int, seed: int, runs: int, folder: Path, iterations: int | None = None
) -> Path:
    """Write the suite file of arm ``arm``'s block ``k`` into ``folder`` and check that it plans
    exactly the arm's runs of those seeds (the same run keys). ``iterations`` (tests only)
    shortens the runs; the check is then on everything but the length."""
    from antnav.runs.identity import run_key
    from antnav.runs.suite import load_suite

    source = HERE / f"phi_{arm}.toml"
    text = source.read_text()
    replaced = [("name", f'"phi_{arm}_b{k}"'), ("seed", str(seed)), ("runs", str(runs))]
    if iterations is not None:
        replaced.append(("iterations", str(iterations)))
    for key, value in replaced:
        text, count = re.subn(rf"^{key} = .*$", f"{key} = {value}", text, count=1, flags=re.M)
        if count != 1:
            raise SystemExit(f"run_blocks: {source}: no top-level `{key}` to replace")
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"phi_{arm}_b{k}.toml"
    path.write_text(text)

    def keys(suite_path):
        specs = [r.spec for r in load_suite(suite_path).planned_runs()]
        if iterations is not None:
            specs = [dataclasses.replace(s, iterations=iterations) for s in specs]
        return [run_key(s) for s in specs]

    whole, part = set(keys(source)), keys(path)
    if not all(key in whole for key in part) or len(part) != runs:
        raise SystemExit(f"run_blocks: {path}: plans runs that {source} does not")
    return path


def spent(ledger: Path) -> tuple[float, float]:
    """(CPU seconds of every finished (arm, block) in the ledger, the largest block's)."""
    if not ledger.is_file():
        return 0.0, 0.0
    per_block: dict[int, float] = {}
    for line in ledger.read_text().splitlines():
        row = json.loads(line)
        per_block[row["block"]] = per_block.get(row["block"], 0.0) + row["cpu_seconds"]
    return sum(per_block.values()), max(per_block.values(), default=0.0)


def done(ledger: Path) -> set[tuple[str, int]]:
    if not ledger.is_file():
        return set()
    return {(r["arm"], r["block"]) for r in map(json.loads, ledger.read_text().splitlines())}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("logs/phi"))
    parser.add_argument("--hours", type=float, default=2.0, help="CPU-hour ceiling")
    parser.add_argument("--workers", type=int, default=2)
    # tests only: fewer seeds, shorter runs (not the pre-registered test)
    parser.add_argument("--seeds", type=int, default=RUNS, help=argparse.SUPPRESS)
    parser.add_argument("--iterations", type=int, default=None, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    ledger = args.out / "ledger.jsonl"
    finished = done(ledger)
    for k, seed, runs in blocks(args.seeds):
        total, largest = spent(ledger)
        if all((arm, k) in finished for arm in ARMS):
            continue
        if total + largest > args.hours * 3600:
            print(f"ceiling: {total / 3600:.2f} CPU-h spent, block {k} not started", flush=True)
            return 0
        for arm in ARMS:
            if (arm, k) in finished:
                continue
            path = block_suite(arm, k, seed, runs, args.out / "blocks", args.iterations)
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            started = time.perf_counter()
            command = [sys.executable, "-m", "antnav.cli", "suite", str(path), "--resume"]
            command += ["--out", str(args.out / arm / f"b{k}"), "--no-progress", "--no-report"]
            command += ["--workers", str(args.workers)]
            code = subprocess.call(command)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
            if code != 0:
                print(f"run_blocks: arm {arm} block {k} exited {code}; stopped", flush=True)
                return 1
            wall = round(time.perf_counter() - started, 3)
            row = {"arm": arm, "block": k, "first_seed": seed, "runs": runs}
            row.update(cpu_seconds=round(cpu, 3), wall_seconds=wall)
            with ledger.open("a") as stream:
                stream.write(json.dumps(row) + "\n")
            print(json.dumps(row), flush=True)
    print("all blocks done", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
