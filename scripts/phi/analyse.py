"""The φ test's pairing and analysis, exactly as pre-registered in results/phi/RULE.md.

    python -m scripts.phi.analyse logs/phi --out results/phi

Reads every block folder OUT_RUNS/<arm>/b<k> written by scripts/phi/run_blocks.py, pairs the
four arms by (seed, start), keeps the seeds finished in all four, and writes ``phi.md``
(every number of RULE.md), ``phi.csv`` (one row per comparison) and ``runs.csv`` (one row
per run and arm). Nothing here is tuned on the results: the comparisons, the tests, the
correction and the decision rule are RULE.md's.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
import sys
from pathlib import Path

import numpy as np

from antnav.claims.orbit_rows import run_orbit
from antnav.claims.rows import ratio_ci, wilson
from antnav.claims.statistics import describe, hodges_lehmann, holm, mcnemar, signed_rank_p
from antnav.claims.verdicts import judge_ratio
from antnav.paper import PAPER_TABLES
from antnav.report.diagnostics import SATURATED
from antnav.report.region_report import run_regions
from antnav.report.regions import regions_of
from antnav.report.runs_table import run_rows, runs_csv
from antnav.runs.brain_state import read_brain_state
from antnav.runs.collect import collect_suite

ARMS = ("A", "B", "C", "D")
ARM_NAMES = {
    "A": "System 1",
    "B": "System 2",
    "C": "System 2, φ frozen at φ̂ = 0.4 (theta_only)",
    "D": "System 2, φ frozen at 0.5 (theta_only, phi_hat = 0.5)",
}
PRIMARY = (("B", "C"), ("A", "C"), ("A", "D"))
DESCRIPTIVE = (("A", "B"), ("C", "D"))
ALPHA = 0.01
FOLD = 1.5


def paper_ratio() -> float:
    """Table II's System 1 / System 2 collisions (445 / 71)."""
    _, table = PAPER_TABLES["C4"]
    return table["system1"]["collisions"] / table["system2"]["collisions"]


def load(folder: Path) -> tuple[dict, dict, list[str]]:
    """{arm: {(seed, start): RunData}}, {arm: [SuiteData]} and the problems met."""
    runs, suites, problems = {}, {}, []
    for arm in ARMS:
        runs[arm], suites[arm] = {}, []
        for block in sorted((folder / arm).glob("b*")):
            data = collect_suite(block)
            suites[arm].append(data)
            problems += [f"{arm}: {block}: {m} not finished" for m in data.missing]
            problems += [f"{arm}: {s}" for s in data.skipped]
            for label in data.suite["world_labels"]:
                for system in data.suite["systems"]:
                    for run in data.of(label, system):
                        runs[arm][(run.seed, run.start)] = run
    return runs, suites, problems


def compare(x_runs, y_runs, with_verdict: bool) -> dict:
    """One comparison X / Y over the paired runs (RULE.md, "Reported beside each")."""
    x = np.array([r.counts["collisions"] for r in x_runs], dtype=np.float64)
    y = np.array([r.counts["collisions"] for r in y_runs], dtype=np.float64)
    q = np.log((x + 1.0) / (y + 1.0))
    located = hodges_lehmann(q)
    low, high = ratio_ci(x, y)
    row = {
        "pairs": len(q),
        "mean_x": float(x.mean()),
        "mean_y": float(y.mean()),
        "ratio": float(x.mean() / y.mean()) if y.mean() > 0 else math.nan,
        "ratio_ci_low": low,
        "ratio_ci_high": high,
        "hl_fold": math.exp(located.estimate),
        "hl_ci_low": math.exp(located.ci_low),
        "hl_ci_high": math.exp(located.ci_high),
        "hl_log": located.estimate,
        "second_less": int(np.sum(y < x)),
        "first_less": int(np.sum(x < y)),
        "ties": int(np.sum(x == y)),
        "p": signed_rank_p(q, np.zeros_like(q)),
    }
    row["verdict"] = str(judge_ratio(low, high, paper_ratio())) if with_verdict else ""
    return row


def decide(rows: dict) -> tuple[str, str]:
    """RULE.md's decision on H from the B / C and A / C rows (with Holm-adjusted p)."""
    bc, ac = rows[("B", "C")], rows[("A", "C")]

    def significant(row):
        return math.isfinite(row["p_holm"]) and row["p_holm"] < ALPHA and row["hl_log"] > 0

    if significant(bc) and significant(ac):
        return "supported", "B / C and A / C both > 1 at Holm-corrected p < 0.01"
    small = all(r["hl_ci_high"] < FOLD for r in (bc, ac))
    if not significant(bc) and not significant(ac) and small:
        return "refuted", (
            "neither B / C nor A / C is > 1 at Holm-corrected p < 0.01, and both "
            f"Hodges–Lehmann CIs lie below a {FOLD}-fold effect"
        )
    why = []
    for name, row in (("B / C", bc), ("A / C", ac)):
        why.append(
            f"{name}: {'significant' if significant(row) else 'not significant'} "
            f"(Holm p = {row['p_holm']:.3g}, fold {row['hl_fold']:.3g} "
            f"[{row['hl_ci_low']:.3g}, {row['hl_ci_high']:.3g}])"
        )
    return "inconclusive", "; ".join(why)


def _fmt(value: float) -> str:
    return "–" if value is None or not math.isfinite(value) else f"{value:.3g}"


def regions_table(suites: dict, arms_runs: dict) -> str:
    """Per arm, pooled: collisions per run and per 1000 iterations spent, per region."""
    first = next(s for arm in ARMS for s in suites[arm])
    label = first.suite["world_labels"][0]
    drawing = first.worlds.get(label) or {}
    regions = regions_of(drawing.get("name"), drawing.get("params"))
    if regions is None:
        return "No regions (world.json missing).\n"
    lines = [
        "| arm | " + " | ".join(regions.names) + " |",
        "|---" * (len(regions.names) + 1) + "|",
    ]
    for arm in ARMS:
        runs = arms_runs[arm]
        per = [run_regions(regions, r.events, r.poses()) for r in runs]
        hits = np.sum([p["collisions"] for p in per], axis=0)
        spent = np.sum([p["iterations"] for p in per], axis=0)
        cells = [
            f"{h / len(runs):.1f} ({1000 * h / s:.2f})" if s else f"{h / len(runs):.1f} (–)"
            for h, s in zip(hits, spent, strict=True)
        ]
        lines.append(f"| {arm} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def brain_table(arms_runs: dict) -> str:
    """Per arm, pooled over every sample: medians of φ and Θ, RR saturated fraction."""
    lines = ["| arm | runs with a summary | median φ | median Θ | RR saturated |"]
    lines.append("|---|---|---|---|---|")
    for arm in ARMS:
        states = [read_brain_state(r.path) for r in arms_runs[arm]]
        kept = [s for s in states if s is not None and len(s["iteration"])]
        if not kept:
            lines.append(f"| {arm} | 0 | – | – | – |")
            continue
        phi = np.concatenate([s["phi"] for s in kept])
        theta = np.concatenate([s["theta"] for s in kept])
        rr = np.concatenate([s["rr_max"] for s in kept])
        lines.append(
            f"| {arm} | {len(kept)} | {np.median(phi):.3g} | {np.median(theta):.3g} | "
            f"{100 * np.mean(rr >= SATURATED):.1f}% |"
        )
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", type=Path, help="run_blocks.py's --out folder")
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)
    runs, suites, problems = load(args.runs)
    keys = sorted(set.intersection(*(set(runs[arm]) for arm in ARMS)))
    if len(keys) < 2:
        raise SystemExit(f"analyse: {args.runs}: fewer than 2 seeds finished in all four arms")
    left_out = sorted(set.union(*(set(runs[arm]) for arm in ARMS)) - set(keys))
    arms_runs = {arm: [runs[arm][k] for k in keys] for arm in ARMS}

    rows = {}
    for pair in PRIMARY + DESCRIPTIVE:
        rows[pair] = compare(arms_runs[pair[0]], arms_runs[pair[1]], pair[0] == "A")
    for pair, adjusted in zip(PRIMARY, holm([rows[p]["p"] for p in PRIMARY]), strict=True):
        rows[pair]["p_holm"] = adjusted
    for pair in DESCRIPTIVE:
        rows[pair]["p_holm"] = math.nan
    decision, why = decide(rows)

    args.out.mkdir(parents=True, exist_ok=True)
    ledger = args.runs / "ledger.jsonl"
    cpu = 0.0
    if ledger.is_file():
        cpu = sum(json.loads(line)["cpu_seconds"] for line in ledger.read_text().splitlines())

    md = ["# The φ test (results/phi/RULE.md)\n"]
    md.append(
        f"\nSeeds finished in all four arms: {len(keys)} (seeds {keys[0][0]}–{keys[-1][0]}); "
        f"left out: {len(left_out)}{' (' + ', '.join(str(k[0]) for k in left_out) + ')' if left_out else ''}. "  # noqa: E501
        f"CPU time by the ledger: {cpu / 3600:.2f} h of the 2 h ceiling.\n"
    )
    if problems:
        md.append("\nProblems met: " + "; ".join(problems) + "\n")
    md.append(f"\n## Decision: H is **{decision}**\n\n{why}.\n")
    md.append("\nArms: " + "; ".join(f"**{a}** {ARM_NAMES[a]}" for a in ARMS) + ".\n")
    md.append(
        "\n## Comparisons (collisions per run)\n\nq = log((x + 1) / (y + 1)) per seed; p: "
        "two-sided Wilcoxon signed-rank on q; Holm over the three primary rows; ratio: "
        "x̄ / ȳ with its paired bootstrap 95% CI; HL: the Hodges–Lehmann median of q as a "
        "fold exp(q) with its 95% CI; verdict: docs/CLAIMS.md (2026-12-24) against the "
        f"paper's 445 / 71 = {paper_ratio():.3g}, A / X rows only.\n\n"
        "| comparison | kind | x̄ | ȳ | ratio [95% CI] | HL fold [95% CI] | pairs where Y "
        "collides less / X less / ties | p | Holm p | verdict |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n"
    )
    table_rows = []
    for pair in PRIMARY + DESCRIPTIVE:
        r = rows[pair]
        kind = "primary" if pair in PRIMARY else "descriptive"
        name = f"{pair[0]} / {pair[1]}"
        md.append(
            f"| {name} | {kind} | {r['mean_x']:.1f} | {r['mean_y']:.1f} | {_fmt(r['ratio'])} "
            f"[{_fmt(r['ratio_ci_low'])}, {_fmt(r['ratio_ci_high'])}] | {_fmt(r['hl_fold'])} "
            f"[{_fmt(r['hl_ci_low'])}, {_fmt(r['hl_ci_high'])}] | {r['second_less']} / "
            f"{r['first_less']} / {r['ties']} of {r['pairs']} | {_fmt(r['p'])} | "
            f"{_fmt(r['p_holm'])} | {r['verdict'] or '–'} |\n"
        )
        table_rows.append({"comparison": name, "kind": kind, **r})

    md.append(
        "\n## Collision orbits (descriptive)\n\n"
        "| arm | runs in an orbit | fraction [95% Wilson] |\n|---|---|---|\n"
    )
    orbit = {}
    for arm in ARMS:
        flags = [bool(o and o.orbit) for o in map(run_orbit, arms_runs[arm])]
        orbit[arm] = flags
        low, high = wilson(sum(flags), len(flags))
        md.append(
            f"| {arm} | {sum(flags)} of {len(flags)} | "
            f"{sum(flags) / len(flags):.3g} [{low:.3g}, {high:.3g}] |\n"
        )
    md.append(
        "\n| comparison | only X in an orbit | only Y | exact McNemar p |\n|---|---|---|---|\n"
    )
    for pair in PRIMARY + DESCRIPTIVE:
        only_x, only_y, p = mcnemar(zip(orbit[pair[0]], orbit[pair[1]], strict=True))
        md.append(f"| {pair[0]} / {pair[1]} | {only_x} | {only_y} | {_fmt(p)} |\n")

    md.append("\n## Captures per run (descriptive)\n\n| arm | mean [95% CI] |\n|---|---|\n")
    for arm in ARMS:
        d = describe([r.counts["captures"] for r in arms_runs[arm]])
        md.append(f"| {arm} | {d.mean:.1f} [{d.ci_low:.1f}, {d.ci_high:.1f}] |\n")
    md.append(
        "\n## Regions (descriptive)\n\nCollisions per run (and per 1000 iterations spent "
        "there), all runs pooled; regions: antnav/report/regions.py.\n\n"
    )
    md.append(regions_table(suites, arms_runs))
    md.append("\n## Brain state (descriptive)\n\nPooled over every sample of every run.\n\n")
    md.append(brain_table(arms_runs))

    (args.out / "phi.md").write_text("".join(md))
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=list(table_rows[0]), lineterminator="\n")
    writer.writeheader()
    writer.writerows(table_rows)
    (args.out / "phi.csv").write_text(buffer.getvalue())
    per_run = []
    for arm in ARMS:
        for data in suites[arm]:
            per_run += [{"arm": arm, **row} for row in run_rows(data)]
    (args.out / "runs.csv").write_text(runs_csv(per_run, leading=("arm",)))
    print(f"H is {decision}: {why}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
