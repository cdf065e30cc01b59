"""The figures docs/REPRODUCTION.md, docs/ARTICLE.md and the README quote from the joint
test, computed from the committed per-run files (results/joint/*/runs.csv), nothing typed in.

    python -m scripts.quoted_figures results/joint > results/joint/quoted.md

The per-run files come from `python -m antnav.report.runs_table SUITE_OUT results/... --check`.

Each line names the figure, the value and the runs.csv it comes from. The joint test's
suites: table1_joint, table2_joint (stage 2's System 2) and 2b/table1_joint2b,
2b/table2_joint2b (stage 2b's System 2; System 1's runs are table*_joint's, reused).
"""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

import numpy as np


def read(path: Path) -> list[dict]:
    """The rows of a runs.csv; SystemExit naming the file when it is missing."""
    if not path.is_file():
        raise SystemExit(f"quoted_figures: {path}: no such file")
    with path.open(newline="") as stream:
        return list(csv.DictReader(stream))


def of(rows: list[dict], system: str) -> list[dict]:
    return sorted((r for r in rows if r["system"] == system), key=lambda r: int(r["seed"]))


def counts(rows: list[dict], key: str) -> np.ndarray:
    return np.array([float(r[key]) for r in rows])


def g(value: float) -> str:
    return f"{value:.4g}"


def paired(rows: list[dict]) -> tuple[list[dict], list[dict]]:
    """System 1's and System 2's runs paired by (seed, start)."""
    s2 = {(r["seed"], r["start"]): r for r in of(rows, "system2")}
    s1 = [r for r in of(rows, "system1") if (r["seed"], r["start"]) in s2]
    return s1, [s2[(r["seed"], r["start"])] for r in s1]


def table2_lines(rows: list[dict], source: str) -> list[str]:
    s1, s2 = paired(rows)
    c1, c2 = counts(s1, "collisions"), counts(s2, "collisions")
    lines = [
        f"- collisions per run, medians: System 1 {g(np.median(c1))}, System 2 "
        f"{g(np.median(c2))} ({source})",
        f"- pairs where System 2 collides less than System 1: {int(np.sum(c2 < c1))} of "
        f"{len(c1)} (more: {int(np.sum(c2 > c1))}, ties: {int(np.sum(c2 == c1))}) ({source})",
    ]
    orbit = {s: [r for r in of(rows, s) if r["orbit"] == "1"] for s in ("system1", "system2")}
    for system, runs in orbit.items():
        total = counts(of(rows, system), "collisions").sum()
        held = sum(float(r["orbit_collisions"]) for r in runs)
        lines.append(
            f"- {system}: {len(runs)} of {len(of(rows, system))} runs end in a collision orbit, "
            f"holding {100 * held / total:.0f}% of its collisions ({source})"
        )
    everyone = orbit["system1"] + orbit["system2"]
    if everyone:
        late = sum(int(r["orbit_onset"]) > 127_000 for r in everyone)
        early = [r for r in everyone if int(r["orbit_onset"]) < 50_000]
        held = sum(float(r["orbit_collisions"]) for r in early)
        all_held = sum(float(r["orbit_collisions"]) for r in everyone)
        lines.append(
            f"- orbits beginning after iteration 127 000: {late} of {len(everyone)}; before "
            f"50 000: {len(early)} ({sum(r['system'] == 'system1' for r in early)} of them "
            f"System 1's), holding {g(held)} of the {g(all_held)} orbit collisions ({source})"
        )
        top = max(orbit["system1"], key=lambda r: float(r["orbit_collisions"]), default=None)
        if top is not None:
            share = float(top["collisions"]) / counts(of(rows, "system1"), "collisions").sum()
            lines.append(
                f"- System 1's largest orbit: seed {top['seed']}, period "
                f"{g(float(top['orbit_period']))} from iteration {top['orbit_onset']}, "
                f"{top['orbit_collisions']} collisions in the orbit, {top['collisions']} in the "
                f"run ({100 * share:.1f}% of System 1's) ({source})"
            )
    free = [(a, b) for a, b in zip(s1, s2, strict=True) if a["orbit"] != "1" and b["orbit"] != "1"]
    if free:
        a = counts([p[0] for p in free], "collisions")
        b = counts([p[1] for p in free], "collisions")
        lines.append(
            f"- orbit-free pairs: {len(free)}, collisions ratio of means S1 / S2 "
            f"{g(a.mean() / b.mean())} ({source})"
        )
    return lines


def table1_lines(rows: list[dict], source: str) -> list[str]:
    lines = []
    for system in ("system1", "system2"):
        runs = of(rows, system)
        few = [r for r in runs if int(r["captures"]) < 10]
        many = [r for r in runs if int(r["captures"]) >= 10]
        if not runs:
            continue
        text = f"- {system}: {len(few)} of {len(runs)} runs capture fewer than 10 targets"
        if few:
            text += (
                f" (median {g(np.median(counts(few, 'captures')))} captures, median "
                f"{g(np.median(counts(few, 'monotonies')))} monotony events)"
            )
        if many:
            text += (
                f"; the other {len(many)} capture {g(counts(many, 'captures').mean())} on "
                f"average (median {g(np.median(counts(many, 'monotonies')))} monotony events)"
            )
        lines.append(text + f" ({source})")
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("joint", type=Path, help="results/joint")
    args = parser.parse_args(argv)
    out = ["# Figures quoted from the joint test (scripts/quoted_figures.py)\n"]
    for title, path, kind in (
        ("Table II, stage 2's values", args.joint / "table2_joint" / "runs.csv", table2_lines),
        ("Table I, stage 2's values", args.joint / "table1_joint" / "runs.csv", table1_lines),
        ("Table II, stage 2b's values", args.joint / "2b/table2_joint2b/runs.csv", table2_lines),
        ("Table I, stage 2b's values", args.joint / "2b/table1_joint2b/runs.csv", table1_lines),
    ):
        if not path.is_file():
            out.append(f"\n## {title}\n\n- not computed: {path} is missing\n")
            continue
        rows = read(path)
        out.append(f"\n## {title}\n\n" + "\n".join(kind(rows, str(path))) + "\n")
    sys.stdout.write("".join(out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
