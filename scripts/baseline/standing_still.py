"""How long each Braitenberg run stood still (issue 34 item 5: the first vehicle's deadlock).

    python -m scripts.baseline.standing_still SUITE_OUT [SUITE_OUT ...] --out FILE.csv

From each run's trajectory.npz (not committed: the suites' output folders): per braitenberg
run, its collisions, the iteration of its first collision, the iterations at which its
position did not change (a move blocked, |Δ(x, y)| < 1e-9 u) and their share of the run,
and the share of the iterations after its first collision. The first vehicle (commit
41f94f1) re-chose its front turn's side every step; the second (e3e32a2) holds it.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from antnav.runs.results import EVENTS, atomic_write_text, csv_text, read_events

HEADER = (
    "suite", "run", "seed", "start", "collisions", "captures", "first_collision",
    "still_iterations", "still_share", "still_share_after_first_collision",
)  # fmt: skip


def run_row(suite: str, run_dir: Path) -> tuple:
    summary = json.loads((run_dir / "summary.json").read_text())
    poses = np.load(run_dir / "trajectory.npz")["poses"]
    still = np.linalg.norm(np.diff(poses[:, :2], axis=0), axis=1) < 1e-9
    events = read_events(run_dir / EVENTS)
    hits = events.iteration[events.of_kind("collision")]
    first = int(hits.min()) if len(hits) else None
    after = float(still[first:].mean()) if first is not None and first < len(still) else 0.0
    return (
        suite, int(run_dir.name.split("_")[1]), summary["seed"], summary["start"],
        summary["collisions"], summary["captures"], first, int(still.sum()),
        float(still.mean()), after,
    )  # fmt: skip


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("suites", nargs="+", type=Path)
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)
    rows = []
    for out in args.suites:
        for run_dir in sorted(out.glob("*/braitenberg/run_*")):
            if (run_dir / "summary.json").is_file():
                rows.append(run_row(out.name, run_dir))
    if not rows:
        print("standing_still: no finished braitenberg run", file=sys.stderr)
        return 1
    atomic_write_text(args.out, csv_text(HEADER, rows))
    shares = np.array([r[9] for r in rows])
    print(
        f"{len(rows)} runs; still after the first collision: median {np.median(shares):.3f}, "
        f"min {shares.min():.3f}, max {shares.max():.3f} -> {args.out}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
