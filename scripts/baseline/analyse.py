"""The Braitenberg baseline's analysis (issue 34 item 5): from the committed runs.csv files.

    python -m scripts.baseline.analyse [--results results/baseline]

For each suite of tasks/baseline/ (Tables I and II at the defaults and at the joint values)
and each count (collisions, captures): every pair of its systems, seed-paired by (seed,
start), the first-listed over the other: the ratio of means with its paired bootstrap 95% CI,
the Hodges–Lehmann fold with its CI, the pairs where the second is lower, the two-sided
Wilcoxon signed-rank p, and Holm's adjustment across the suite's pairs and counts
(3 pairs × 2 counts = 6 tests), significant at 0.01; and each system's collisions per
capture (its mean collisions over its mean captures, bootstrap CI over its runs). Writes
RESULTS/baseline.md and RESULTS/baseline.csv; the numbers are the package's own
(antnav.claims.rows.paired_ratio, ratio_ci, antnav.claims.statistics.holm).
"""

from __future__ import annotations

import argparse
import csv
import itertools
import math
import sys
from pathlib import Path

from antnav.claims.rows import paired_ratio, ratio_ci
from antnav.claims.statistics import holm
from antnav.runs.results import atomic_write_text, csv_text

SUITES = {
    "table2_joint_braitenberg": "Table II, joint values",
    "table2_braitenberg": "Table II, defaults",
    "table1_joint_braitenberg": "Table I, joint values",
    "table1_braitenberg": "Table I, defaults",
}
SYSTEMS = ("system1", "system2", "braitenberg")
COUNTS = ("collisions", "captures")
ALPHA = 0.01
HEADER = (
    "suite", "metric", "system_a", "system_b", "pairs", "mean_a", "mean_b", "ratio",
    "ratio_ci_low", "ratio_ci_high", "fold", "fold_ci_low", "fold_ci_high",
    "pairs_second_lower", "wilcoxon_p", "holm_p", "significant",
)  # fmt: skip


def read_runs(path: Path) -> dict[str, dict[tuple[int, int], dict]]:
    """system -> (seed, start) -> the run's row of runs.csv."""
    runs: dict[str, dict] = {}
    with path.open() as handle:
        for row in csv.DictReader(handle):
            runs.setdefault(row["system"], {})[int(row["seed"]), int(row["start"])] = row
    return runs


def suite_rows(name: str, runs: dict) -> list[tuple]:
    """The suite's 6 pair rows (HEADER's fields), Holm across them."""
    found = []
    for metric in COUNTS:
        for a, b in itertools.combinations(SYSTEMS, 2):
            keys = sorted(set(runs.get(a, {})) & set(runs.get(b, {})))
            x = [float(runs[a][k][metric]) for k in keys]
            y = [float(runs[b][k][metric]) for k in keys]
            found.append((metric, a, b, x, y, paired_ratio(x, y)))
    adjusted = holm([r[-1].p for r in found])
    rows = []
    for (metric, a, b, x, y, p), q in zip(found, adjusted, strict=True):
        mean_a, mean_b = sum(x) / len(x), sum(y) / len(y)
        rows.append(
            (name, metric, a, b, p.n, mean_a, mean_b, p.ratio, p.ci_low, p.ci_high, p.fold,
             p.fold_low, p.fold_high, p.second_lower, p.p, q, bool(q < ALPHA))
        )  # fmt: skip
    return rows


def per_capture(runs: dict) -> dict[str, tuple[float, float, float]]:
    """system -> (mean collisions / mean captures, its 95% CI over the runs, each run's
    two counts resampled together)."""
    out = {}
    for system in SYSTEMS:
        rows = list(runs.get(system, {}).values())
        hits = [float(r["collisions"]) for r in rows]
        caught = [float(r["captures"]) for r in rows]
        if rows and sum(caught) > 0:
            out[system] = (sum(hits) / sum(caught), *ratio_ci(hits, caught))
    return out


def _g(x: float, digits: int = 3) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "–"
    if isinstance(x, float) and math.isinf(x):
        return "∞"
    return f"{x:.{digits}g}"


def markdown(rows: list[tuple], missing: list[str], costs: dict) -> str:
    lines = [
        "# The Braitenberg baseline: Systems 1 and 2 beside a vehicle that learns nothing",
        "",
        "Written by `scripts/baseline/analyse.py` from the runs.csv beside this file (issue 34 "
        "item 5). Seeds 10001–10060 (run i: seed 10001 + i, start i mod 3), 150 000 "
        "iterations, kinematic drive; each pair seed-paired by (seed, start), the "
        "first-listed over the other. Ratio: of means, paired bootstrap 95% CI; fold: "
        "Hodges–Lehmann exp(median log((a + 1) / (b + 1))) with its exact CI; second lower: "
        "pairs where the second system's count is lower; Wilcoxon: two-sided signed-rank; "
        f"Holm: across a suite's 6 tests (3 pairs × 2 counts); significant: Holm p < {ALPHA}.",
        "",
    ]
    if missing:
        lines += ["No runs.csv here for: " + ", ".join(missing) + ".", ""]
    for name, title in SUITES.items():
        mine = [r for r in rows if r[0] == name]
        if not mine:
            continue
        lines += [f"## {title} (`{name}`)", ""]
        lines += [
            "| count | pair | pairs | means | ratio [95% CI] | fold [95% CI] | second lower "
            "| Wilcoxon p | Holm p | significant |",
            "|---|---|---|---|---|---|---|---|---|---|",
        ]
        for r in mine:
            (_s, metric, a, b, n, ma, mb, ratio, lo, hi, fold, flo, fhi, lower, p, q, sig) = r
            lines.append(
                f"| {metric} | {a} / {b} | {n} | {ma:.1f} / {mb:.1f} | {_g(ratio)} "
                f"[{_g(lo)}, {_g(hi)}] | {_g(fold)} [{_g(flo)}, {_g(fhi)}] | {lower} of {n} "
                f"| {_g(p, 2)} | {_g(q, 2)} | {'yes' if sig else 'no'} |"
            )
        lines += ["", "| system | collisions per capture [95% CI] |", "|---|---|"]
        for system, (value, low, high) in costs.get(name, {}).items():
            lines.append(f"| {system} | {_g(value)} [{_g(low)}, {_g(high)}] |")
        lines.append("")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", type=Path, default=Path("results/baseline"))
    args = parser.parse_args(argv)
    rows, missing, costs = [], [], {}
    for name in SUITES:
        path = args.results / name / "runs.csv"
        if not path.is_file():
            missing.append(name)
            continue
        runs = read_runs(path)
        rows += suite_rows(name, runs)
        costs[name] = per_capture(runs)
    if not rows:
        print(f"analyse: no runs.csv under {args.results}", file=sys.stderr)
        return 1
    atomic_write_text(args.results / "baseline.csv", csv_text(HEADER, rows))
    atomic_write_text(args.results / "baseline.md", markdown(rows, missing, costs) + "\n")
    print(f"analyse: {len(rows)} rows -> {args.results / 'baseline.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
