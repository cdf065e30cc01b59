"""The physics-validation table: the claims under each drive and condition (MODEL R26).

Suites that differ only by drive and world config (``[world_config]``: the conditions of
antnav.world.conditions, the physics time step) are the rows' *conditions*. For each
condition, the claims of its suites are computed as in claims.md (antnav.claims.measure) and
the *key measure* of each claim becomes one cell: its verdict with the statistic, CI and run
count. Then every condition is compared with its *baseline*, paired per claim:

- the dynamic drive with no other change against the kinematic drive (the two drives);
- any other condition against the same drive with no change (so the half time step against
  the default step: time-step convergence);
- a dynamic condition whose unchanged dynamic drive is not among the suites against the
  kinematic drive with the same world config (a calibrated suite and its twin on wheels).

Each condition's per-run counts are compared with its baseline's too (a description, not a
claim).

Runs are paired by system, seed and start (MODEL R10): the same run under two conditions.
The rules are in docs/CLAIMS.md ("Physics validation").
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from antnav.claims import verdicts
from antnav.claims.condition import (
    Condition,
    baseline_among,
    conditions,
)
from antnav.claims.measure import (
    MIN_TAIL,
    after_last_monotony,
    levels_off,
    suite_claim_rows,
)
from antnav.claims.rows import ClaimRow
from antnav.claims.statistics import mcnemar, signed_rank_p
from antnav.paper import LEVEL_OFF_ITERATION
from antnav.runs.collect import RunData, SuiteData
from antnav.runs.results import atomic_write_text, csv_text

PHYSICS_MD, PHYSICS_CSV = "physics.md", "physics.csv"
NAN = math.nan
#: Verdicts of the paired comparison with the baseline.
AGREES, DIFFERS, UNTESTED = "agrees", "differs", "not tested"
#: Fewer pairs than this cannot differ: the smallest two-sided p of the exact McNemar and
#: signed-rank tests on n pairs is 2 / 2^n, which is ≥ ALPHA = 0.01 up to n = 7.
MIN_PAIRS = 8


@dataclass(frozen=True)
class Column:
    """A claim's key measure: the claim, which claims.py row it is, a short title."""

    claim: str
    title: str
    systems: str
    measure_starts: str


#: The key measure of each claim (one column each), in claims.md's words.
COLUMNS = (
    Column("C1", "C1 cycle (S0)", "system0", "fraction of runs ending in a cycle"),
    Column("C2", "C2 collisions stop (S1)", "system1", "fraction of runs whose collisions stop"),
    Column("C2", "C2 collisions stop (S2)", "system2", "fraction of runs whose collisions stop"),
    Column("C3", "C3 collisions S1/S2", "system1 / system2", "collisions: ratio"),
    Column("C3", "C3 captures S1/S2", "system1 / system2", "captures: ratio"),
    Column("C4", "C4 collisions S1/S2", "system1 / system2", "collisions: ratio"),
    Column("C4", "C4 captures S1/S2", "system1 / system2", "captures: ratio"),
    Column("C5", "C5 S2 − S1 levels off", "system2 − system1", "difference of the fractions"),
)


# -- cells ---------------------------------------------------------------------------------


def _matches(row: ClaimRow, column: Column) -> bool:
    return (
        row.claim == column.claim
        and row.systems == column.systems
        and row.measure.startswith(column.measure_starts)
    )


def key_rows(group: list[SuiteData]) -> dict[str, ClaimRow]:
    """Column title → the key claims row of one condition (first suite measuring it)."""
    found: dict[str, ClaimRow] = {}
    for suite in group:
        for world, ids in suite.claims.items():
            for claim in ids:
                for row in suite_claim_rows(suite, claim, world):
                    for column in COLUMNS:
                        if column.title not in found and _matches(row, column):
                            found[column.title] = row
    return found


def cell_text(row: ClaimRow | None) -> str:
    """'verdict: statistic [CI], n' of a key row ('–' when no suite measures it)."""
    if row is None:
        return "–"
    if not math.isfinite(row.statistic):
        return f"{row.verdict} (n {row.n})"
    ci = ""
    if math.isfinite(row.ci_low) and math.isfinite(row.ci_high):
        ci = f" [{row.ci_low:.3g}, {row.ci_high:.3g}]"
    return f"{row.verdict}: {row.statistic:.3g}{ci}, n {row.n}"


# -- paired comparison with the baseline ---------------------------------------------------


@dataclass(frozen=True)
class BaselineComparison:
    """A condition against its baseline on one claim's key measure, paired by run."""

    condition: str
    baseline: str
    column: str
    n: int
    statistic: float
    baseline_statistic: float
    test: str
    p: float | None
    verdict: str


def _by_run(suites: list[SuiteData], system: str) -> dict[tuple, RunData]:
    runs = {}
    for suite in suites:
        for (world, sys), found in suite.runs.items():
            if sys == system:
                for r in found:
                    runs.setdefault((world, suite.suite["iterations"], r.seed, r.start), r)
    return runs


def _paired(a_suites, b_suites, system):
    a, b = _by_run(a_suites, system), _by_run(b_suites, system)
    keys = sorted(set(a) & set(b), key=lambda k: (k[0], k[2], k[3]))
    return [(a[k], b[k]) for k in keys]


def _mcnemar(x: list[bool], y: list[bool]) -> float:
    return mcnemar(zip(x, y, strict=True))[2]


def _binary_comparison(pairs_, measure) -> tuple[int, float, float, str, float]:
    """(n, fraction under A, under B, test, p) of a per-run yes/no measure (None: skip)."""
    values = [(measure(a), measure(b)) for a, b in pairs_]
    values = [(x, y) for x, y in values if x is not None and y is not None]
    if not values:
        return 0, NAN, NAN, "", NAN
    x, y = [v[0] for v in values], [v[1] for v in values]
    return len(values), float(np.mean(x)), float(np.mean(y)), "exact McNemar", _mcnemar(x, y)


def _cycle(run: RunData):
    found = run.cycle()
    return None if found.reason == "too short" else bool(found.cyclic)


def _stops(run: RunData):
    after = after_last_monotony(run, MIN_TAIL)
    return None if after is None else after.collisions_after == 0


def _ratio_comparison(a_suites, b_suites, metric):
    """Per seed, q = log((S1 + 1) / (S2 + 1)) of ``metric``; Wilcoxon of q under A vs B."""
    s1 = _paired(a_suites, b_suites, "system1")
    s2 = {(a.seed, a.start, a.world): (a, b) for a, b in _paired(a_suites, b_suites, "system2")}
    qa, qb, ra, rb = [], [], [[], []], [[], []]
    for a1, b1 in s1:
        key = (a1.seed, a1.start, a1.world)
        if key not in s2:
            continue
        a2, b2 = s2[key]
        ca = (a1.counts[metric], a2.counts[metric])
        cb = (b1.counts[metric], b2.counts[metric])
        qa.append(math.log((ca[0] + 1) / (ca[1] + 1)))
        qb.append(math.log((cb[0] + 1) / (cb[1] + 1)))
        for k in (0, 1):
            ra[k].append(ca[k])
            rb[k].append(cb[k])
    if not qa:
        return 0, NAN, NAN, "", NAN

    def ratio(r):
        return float(np.mean(r[0]) / np.mean(r[1])) if np.mean(r[1]) > 0 else NAN

    test = "Wilcoxon signed-rank of log((S1+1)/(S2+1)) per seed"
    return len(qa), ratio(ra), ratio(rb), test, signed_rank_p(qa, qb)


def _levels_comparison(a_suites, b_suites):
    """Per seed, levels_off(S2) − levels_off(S1) under A vs B (Wilcoxon signed-rank)."""

    def per_seed(suites):
        s2, s1 = _by_run(suites, "system2"), _by_run(suites, "system1")
        return {
            k: float(levels_off(s2[k], LEVEL_OFF_ITERATION)) - levels_off(s1[k])
            for k in s2
            if k in s1 and k[1] > LEVEL_OFF_ITERATION
        }

    a, b = per_seed(a_suites), per_seed(b_suites)
    keys = sorted(set(a) & set(b))
    if not keys:
        return 0, NAN, NAN, "", NAN
    x, y = [a[k] for k in keys], [b[k] for k in keys]
    return (
        len(keys),
        float(np.mean(x)),
        float(np.mean(y)),
        "Wilcoxon signed-rank",
        signed_rank_p(x, y),
    )


def paired_test(a_suites, b_suites, column: Column):
    """(n, statistic under A, under B, test, p) of one column, A against B, paired by run."""
    if column.claim == "C1":
        return _binary_comparison(_paired(a_suites, b_suites, "system0"), _cycle)
    if column.claim == "C2":
        return _binary_comparison(_paired(a_suites, b_suites, column.systems), _stops)
    if column.claim in ("C3", "C4"):
        metric = column.title.split()[1]
        return _ratio_comparison(a_suites, b_suites, metric)
    return _levels_comparison(a_suites, b_suites)


def _measures(suites: list[SuiteData], column: Column) -> bool:
    return any(column.claim in ids for s in suites for ids in s.claims.values())


def comparisons(grouped: dict[Condition, list[SuiteData]]) -> list[BaselineComparison]:
    """Every condition whose baseline is among the suites, against it, per measured column."""
    out = []
    for condition, group in grouped.items():
        base = baseline_among(condition, grouped)
        if base is None:
            continue
        for column in COLUMNS:
            if not (_measures(group, column) and _measures(grouped[base], column)):
                continue
            n, stat_a, stat_b, test, p = paired_test(group, grouped[base], column)
            out.append(_comparison(condition, base, column.title, n, stat_a, stat_b, test, p))
    return out


def _comparison(condition, base, measure, n, stat_a, stat_b, test, p) -> BaselineComparison:
    """A BaselineComparison with its verdict: not tested under MIN_PAIRS pairs; agrees when every
    pair is equal (no test applies, and none is needed) or p ≥ ALPHA; differs below it."""
    if n < MIN_PAIRS:
        verdict = UNTESTED
    else:
        verdict = DIFFERS if math.isfinite(p) and p < verdicts.ALPHA else AGREES
    p = None if not math.isfinite(p) else p
    return BaselineComparison(
        condition.label, base.label, measure, n, stat_a, stat_b, test, p, verdict
    )


# -- per-run counts against the baseline ---------------------------------------------------

#: The counts compared run by run (a calibration fits them: a condition can keep a claim's
#: ratio and still move both systems' counts).
COUNT_METRICS = ("collisions", "captures")


def count_comparisons(grouped: dict[Condition, list[SuiteData]]) -> list[BaselineComparison]:
    """Every condition against its baseline on each system's per-run counts, paired by run.

    Per system and metric: the mean count under the condition and under the baseline, and
    the Wilcoxon signed-rank test of log(count + 1) per pair (+1: runs with 0 events). Not a
    claim of the paper: it shows what a condition does to the numbers a claim's ratio hides.
    """
    out = []
    for condition, group in grouped.items():
        base = baseline_among(condition, grouped)
        if base is None:
            continue
        systems = sorted({sys for s in group for (_, sys) in s.runs})
        for system in systems:
            pairs_ = _paired(group, grouped[base], system)
            for metric in COUNT_METRICS:
                counts = [(a.counts[metric], b.counts[metric]) for a, b in pairs_]
                # math.log1p, not numpy's: the exact bits decide which differences tie
                logs = [[math.log1p(c) for c in pair] for pair in counts]
                p = signed_rank_p(*zip(*logs, strict=True)) if counts else NAN
                mean = np.mean(counts, axis=0) if counts else (NAN, NAN)
                test = "Wilcoxon signed-rank of log(count + 1) per run"
                measure = f"{metric} per run ({system})"
                out.append(_comparison(condition, base, measure, len(counts), *mean, test, p))
    return out


# -- files ---------------------------------------------------------------------------------


def _g(value: float) -> str:
    return "–" if value is None or not math.isfinite(value) else f"{value:.3g}"


def physics_markdown(grouped: dict[Condition, list[SuiteData]]) -> tuple[str, list[list]]:
    """physics.md and the rows of physics.csv."""
    cells = {c: key_rows(g) for c, g in grouped.items()}
    used = [col for col in COLUMNS if any(col.title in found for found in cells.values())]
    lines = [
        "# Physics validation: the claims under each drive and condition",
        "",
        "Cells: verdict: key statistic [95% CI], n (runs or seed-matched pairs); rules in "
        "docs/CLAIMS.md (Physics validation). Rows: suites that differ only by drive and "
        "world config.",
        "",
        "| condition | suites | runs | " + " | ".join(c.title for c in used) + " |",
        "|---" * (3 + len(used)) + "|",
    ]
    csv_rows = []
    for condition, group in grouped.items():
        found = cells[condition]
        runs = sum(len(v) for s in group for v in s.runs.values())
        names = ", ".join(s.name for s in group)
        texts = [cell_text(found.get(c.title)) for c in used]
        lines.append(f"| {condition.label} | {names} | {runs} | " + " | ".join(texts) + " |")
        for c in used:
            row = found.get(c.title)
            csv_rows.append(
                [
                    "claim",
                    condition.label,
                    c.title,
                    "",
                    row.n if row else 0,
                    row.statistic if row else NAN,
                    row.ci_low if row else NAN,
                    row.ci_high if row else NAN,
                    "",
                    "",
                    row.verdict if row else "not measured",
                ]
            )
    compared = comparisons(grouped)
    lines += [
        "",
        "## Each condition against its baseline (paired by system, seed and start)",
        "",
        "Baseline: the kinematic drive for the dynamic drive; the same drive without the "
        f"change for every other condition. *differs*: p < {verdicts.ALPHA}; *agrees*: not "
        "significantly different (not a proof of equality).",
        "",
        "| condition | baseline | measure | n | condition's | baseline's | test | p | result |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for c in compared:
        p = "–" if c.p is None else f"{c.p:.3g}"
        lines.append(
            f"| {c.condition} | {c.baseline} | {c.column} | {c.n} | {_g(c.statistic)} | "
            f"{_g(c.baseline_statistic)} | {c.test} | {p} | {c.verdict} |"
        )
        csv_rows.append(_comparison_row("paired", c))
    if not compared:
        lines.append("| – | – | no condition has its baseline among the suites | | | | | | |")
    counted = count_comparisons(grouped)
    if counted:
        lines += [
            "",
            "## Per-run counts against the baseline (paired by system, seed and start)",
            "",
            "Not a claim: what each condition does to the counts themselves (a claim's ratio "
            "can hold while both systems' counts move). *differs*: p < "
            f"{verdicts.ALPHA}.",
            "",
            "| condition | baseline | measure | n | condition's mean | baseline's mean | "
            "ratio | p | result |",
            "|---|---|---|---|---|---|---|---|---|",
        ]
    for c in counted:
        p = "–" if c.p is None else f"{c.p:.3g}"
        ratio = c.statistic / c.baseline_statistic if c.baseline_statistic else NAN
        lines.append(
            f"| {c.condition} | {c.baseline} | {c.column} | {c.n} | {_g(c.statistic)} | "
            f"{_g(c.baseline_statistic)} | {_g(ratio)} | {p} | {c.verdict} |"
        )
        csv_rows.append(_comparison_row("counts", c))
    return "\n".join(lines) + "\n", csv_rows


def _comparison_row(kind: str, c: BaselineComparison) -> list:
    """One physics.csv row of a comparison (kind "paired": a claim; "counts": a count)."""
    p = "" if c.p is None else c.p
    return [kind, c.condition, c.column, c.baseline, c.n, c.statistic, NAN, NAN,
            c.baseline_statistic, p, c.verdict]  # fmt: skip


CSV_HEADER = (
    "kind",
    "condition",
    "measure",
    "baseline",
    "n",
    "statistic",
    "ci_low",
    "ci_high",
    "baseline_statistic",
    "p",
    "verdict",
)


def drives_overlaid(suites: list[SuiteData]) -> tuple[list[SuiteData], list[SuiteData]] | None:
    """The suites of the first dynamic condition and of the kinematic drive it is compared
    with (their runs are drawn overlaid in drives_trajectory.png by the report), or None when
    the suites do not hold both drives."""
    grouped = conditions(suites)
    for condition, group in grouped.items():
        base = baseline_among(condition, grouped)
        if condition.drive == "dynamic" and base is not None and base.drive != "dynamic":
            return grouped[base], group
    return None


def write_physics(suites: list[SuiteData], out_dir: Path) -> list[Path]:
    """Write physics.md and physics.csv into ``out_dir``; returns the paths written (the
    report adds the drives figure, :func:`drives_overlaid`)."""
    grouped = conditions(suites)
    text, rows = physics_markdown(grouped)
    md, table = Path(out_dir) / PHYSICS_MD, Path(out_dir) / PHYSICS_CSV
    atomic_write_text(md, text)
    atomic_write_text(table, csv_text(CSV_HEADER, rows))
    return [md, table]
