"""The paper's claims C1–C5, measured on saved suites (MODEL §10; rules in docs/CLAIMS.md).

The compute step of the claims: a suite's per-run records in
(:class:`~antnav.claims.records.SuiteRecords`, extracted once from a collected
:class:`~antnav.runs.collect.SuiteData` or read back from runs.csv), one :class:`ClaimRow`
per claim, suite, world and measure out, each with its statistic, 95% CI, test, the paper's
value and a verdict (the words of 2026-12-24, :mod:`antnav.claims.verdicts`). Every row is
computed from the records alone, so run folders and runs.csv give the same rows. Claims no
suite given can measure get one "not measured" row each.
"""

from __future__ import annotations

import math
from functools import partial

import numpy as np

from antnav.claims import verdicts
from antnav.claims.records import (
    MIN_CAPTURES,
    MIN_R2,
    AfterMonotony,
    SuiteRecords,
    after_monotony_of,
    as_records,
)
from antnav.claims.rows import (
    ClaimRow,
    claim_row,
    difference_row,
    fraction_row,
    interval_fields,
    levels_off,
    paper_system_ratio,
    ratio_row,
)
from antnav.claims.statistics import (
    describe,
    signed_rank_p,
)
from antnav.paper import (
    CLAIM_IDS,
    CLAIMS,
    CYCLE_CAPTURES,
    LEVEL_OFF_ITERATION,
    MIN_RATIO_ITERATIONS,
    PAPER_ITERATIONS,
    PAPER_TABLES,
)
from antnav.runs.collect import RunData, SuiteData, pairs

__all__ = [
    "MIN_CAPTURES",
    "MIN_R2",
    "MIN_TAIL",
    "AfterMonotony",
    "after_last_monotony",
    "c1_rows",
    "c1b_rows",
    "c2_rows",
    "c5_rows",
    "compute_claims",
    "levels_off",
    "ratio_rows",
    "suite_claim_rows",
]

#: C2: runs whose last monotony event leaves fewer iterations than this are left out (too
#: little time after it to tell whether collisions stopped).
MIN_TAIL = 10_000
NAN = math.nan


# C1 ----------------------------------------------------------------------------------------


def c1_rows(suite: SuiteData | SuiteRecords, world: str) -> list[ClaimRow]:
    """C1 (§II): the fraction of System 0's runs that end in a cycle (cycles.find_cycle),
    with a Wilson interval (runs shorter than the window left out), and captures per run
    against the paper's 2."""
    suite = as_records(suite)
    rows = [_cycle_row(suite, world, "C1", "fraction of runs ending in a cycle", "cycle")]
    captures = describe([r.counts["captures"] for r in suite.of(world, "system0")])
    rows.append(_cell_row(suite, world, "C1", "system0", "captures", captures, CYCLE_CAPTURES))
    return rows


def c1b_rows(suite: SuiteData | SuiteRecords, world: str) -> list[ClaimRow]:
    """C1b (docs/CLAIMS.md), beside C1: the fraction of System 0's runs that end in a long
    cycle (a period up to 1000 iterations: cycles.LONG_CYCLE), with a Wilson interval."""
    measure = "fraction of runs ending in a long cycle (period ≤ 1000, C1b)"
    return [_cycle_row(as_records(suite), world, "C1b", measure, "long_cycle")]


def _cycle_row(suite: SuiteRecords, world: str, claim: str, measure: str, which) -> ClaimRow:
    tried = [getattr(r, which) for r in suite.of(world, "system0")]
    reasons = {}
    for c in tried:
        reasons[c.reason] = reasons.get(c.reason, 0) + 1
    # a run shorter than the window cannot say whether it ends in a cycle
    found = [c for c in tried if c.reason != "too short"]
    k, n = sum(c.cyclic for c in found), len(found)
    periods = sorted(c.period for c in found if c.cyclic)
    note = ", ".join(f"{reason}: {count}" for reason, count in sorted(reasons.items()))
    if periods:
        note += f"; periods {periods[0]}…{periods[-1]} iterations"
    return fraction_row(
        suite,
        world,
        claim,
        "system0",
        measure,
        k,
        n,
        verdicts.judge_fraction,
        paper="ends in an endless cycle (Fig. 1)",
        note=note,
    )


# C2 ----------------------------------------------------------------------------------------


def after_last_monotony(run: RunData, min_tail: int = MIN_TAIL) -> AfterMonotony | None:
    """C2's measures of one collected run (records.RunRecord.after_monotony); None when it
    has no monotony event or fewer than ``min_tail`` iterations follow its last one."""
    return after_monotony_of(run, min_tail)


def c2_rows(
    suite: SuiteData | SuiteRecords, world: str, min_tail: int = MIN_TAIL
) -> list[ClaimRow]:
    """C2 (Table I): per system, among runs with a monotony event and ≥ ``min_tail``
    iterations after the last one: the fraction whose collisions stop after it (beside it,
    the Wilcoxon test of the collision rate after against before), and the fraction whose
    captures grow linearly after it."""
    suite = as_records(suite)
    rows = []
    paper = CLAIMS["C2"]
    for system in [s for s in paper.any_of if s in suite.suite["systems"]]:
        runs = suite.of(world, system)
        measured = [m for m in (r.after_monotony(min_tail) for r in runs) if m is not None]
        n = len(measured)
        base = (
            f"{n} of {len(runs)} runs have a monotony event with ≥ {min_tail} iterations after it"
        )
        stop = sum(m.collisions_after == 0 for m in measured)
        before = [m.rate_before for m in measured]
        after = [m.rate_after for m in measured]
        p = signed_rank_p(after, before)
        rate = (
            f"; collisions per 1000 iterations before {np.mean(before):.3g}, after "
            f"{np.mean(after):.3g}"
            if n
            else ""
        )
        system_row = partial(fraction_row, suite, world, "C2", system)
        rows.append(
            system_row(
                "fraction of runs whose collisions stop after the last monotony event",
                stop,
                n,
                verdicts.judge_fraction,
                test="Wilcoxon signed-rank, collision rate after vs before (paired by run)",
                p=p,
                paper="collisions stop (Figs. 5–8)",
                note=base + rate,
            )
        )
        linear = sum(m.linear for m in measured)
        r2 = [m.r2 for m in measured if math.isfinite(m.r2)]
        rows.append(
            system_row(
                (
                    f"fraction of runs whose captures grow linearly after the last monotony "
                    f"event (≥ {MIN_CAPTURES} captures, R² ≥ {MIN_R2})"
                ),
                linear,
                n,
                verdicts.judge_fraction,
                paper="captures grow linearly (Fig. 6)",
                note=base + (f"; median R² {np.median(r2):.3f}" if r2 else ""),
            )
        )
    return rows


# C3, C4 ------------------------------------------------------------------------------------


def ratio_rows(suite: SuiteData | SuiteRecords, world: str, claim: str) -> list[ClaimRow]:
    """C3 (Table I) or C4 (Table II): System 1 / System 2, collisions and captures: ratio of
    means over seed-matched pairs with a paired bootstrap CI, the Wilcoxon signed-rank test,
    against the paper's ratio, the Hodges–Lehmann fold and the pairs where System 2's count
    is lower; then every table cell ours / paper."""
    suite = as_records(suite)
    table_name, table = PAPER_TABLES[claim]
    matched = pairs(suite.of(world, "system1"), suite.of(world, "system2"))
    iterations = suite.suite["iterations"]
    why_not = (
        f"runs shorter than a ratio needs: {iterations} < {MIN_RATIO_ITERATIONS} iterations"
        if iterations < MIN_RATIO_ITERATIONS
        else ""
    )
    rows = []
    for metric in ("collisions", "captures"):
        paper = f"{table['system1'][metric]} / {table['system2'][metric]}"
        paper += f" = {paper_system_ratio(claim, metric):.3g} ({table_name})"
        rows.append(
            ratio_row(
                suite,
                world,
                claim,
                matched,
                metric,
                why_not,
                measure=f"{metric}: ratio of means System 1 / System 2",
                test="Wilcoxon signed-rank (seed-matched pairs)",
                paper=paper,
                note=f"{len(matched)} seed-matched pairs",
            )
        )
    for system, values in table.items():
        for metric, value in values.items():
            sample = describe([r.counts[metric] for r in suite.of(world, system)])
            rows.append(_cell_row(suite, world, claim, system, metric, sample, value))
    return rows


def _cell_row(suite, world, claim, system, metric, sample, paper: float) -> ClaimRow:
    """A cell with a paper value: our mean with its CI, and ours / paper with its CI; its
    verdict (verdicts.judge_count) only on runs of the paper's length (PAPER_ITERATIONS),
    else "not measured"."""
    why_not = verdicts.run_length_problem(suite.suite["iterations"], PAPER_ITERATIONS[claim])
    return claim_row(
        suite,
        world,
        claim,
        verdicts.judge_count(sample.n, sample.ci_low, sample.ci_high, paper),
        systems=system,
        measure=f"{metric} per run (mean), ours / paper",
        **interval_fields(sample),
        paper=f"{paper:g}",
        paper_value=float(paper),
        ratio_to_paper=sample.mean / paper,
        ratio_low=sample.ci_low / paper,
        ratio_high=sample.ci_high / paper,
        why_not=why_not,
    )


# C5 ----------------------------------------------------------------------------------------


def c5_rows(
    suite: SuiteData | SuiteRecords, world: str, after: int = LEVEL_OFF_ITERATION
) -> list[ClaimRow]:
    """C5 (Table II): per system, the fraction of runs with no collision after ``after``
    iterations (System 2: most, System 1: few), then System 2 against System 1 on
    seed-matched pairs: the mean per-pair difference with its bootstrap CI (judged by its
    sign, verdicts.judge_difference), and the exact McNemar test."""
    suite = as_records(suite)
    if suite.suite["iterations"] <= after:
        reason = f"runs of {suite.suite['iterations']} iterations end before {after}"
        return [
            claim_row(
                suite,
                world,
                "C5",
                systems="system1 / system2",
                measure=f"fraction of runs with no collision after {after} iterations",
                paper="System 2 levels off, System 1 never",
                note=reason,
            )
        ]
    rows = []
    for system, most, paper in (
        ("system1", False, "never levels off (Fig. 10)"),
        ("system2", True, "levels off after about 80 000 iterations (Fig. 12)"),
    ):
        runs = suite.of(world, system)
        k, n = sum(r.levels_off(after) for r in runs), len(runs)
        row = fraction_row(
            suite,
            world,
            "C5",
            system,
            f"fraction of runs with no collision after {after} iterations",
            k,
            n,
            partial(verdicts.judge_fraction, most=most),
            paper=paper,
        )
        rows.append(row)
    matched = pairs(suite.of(world, "system2"), suite.of(world, "system1"))
    rows.append(
        difference_row(
            suite,
            world,
            "C5",
            [(a.levels_off(after), b.levels_off(after)) for a, b in matched],
            partial(verdicts.judge_difference, paper_sign=1.0),
            "pairs where only System 2 levels off: {only2}, only System 1: {only1}",
            measure=f"difference of the fractions with no collision after {after} iterations",
            test="exact McNemar (seed-matched pairs)",
            paper="System 2 levels off, System 1 never",
        )
    )
    return rows


# All claims ---------------------------------------------------------------------------------


def suite_claim_rows(suite: SuiteData | SuiteRecords, claim: str, world: str) -> list[ClaimRow]:
    """The rows of one claim measured on one world of one suite."""
    suite = as_records(suite)
    if claim == "C1":
        # C1b is C1's second rule (docs/CLAIMS.md), measured on the same runs beside it
        return c1_rows(suite, world) + c1b_rows(suite, world)
    if claim == "C2":
        return c2_rows(suite, world)
    # The orbit rows (issue 25) come after the paper's, which stay as they are.
    from antnav.claims.orbit_rows import orbit_claim_rows

    if claim in ("C3", "C4"):
        return ratio_rows(suite, world, claim) + orbit_claim_rows(suite, world, claim)
    if claim == "C5":
        return c5_rows(suite, world) + orbit_claim_rows(suite, world, claim)
    raise ValueError(f"unknown claim {claim!r}; one of {CLAIM_IDS}")


def compute_claims(suites: list[SuiteData | SuiteRecords]) -> list[ClaimRow]:
    """Every claim over every suite given (collected suites or their records), claim by
    claim; a claim no suite measures gets one "not measured" row."""
    suites = [as_records(s) for s in suites]
    rows = []
    for claim in CLAIM_IDS:
        found = False
        for suite in suites:
            for world, ids in suite.claims.items():
                if claim in ids:
                    found = True
                    rows += suite_claim_rows(suite, claim, world)
        if not found:
            c = CLAIMS[claim]
            needs = c.systems or c.any_of
            rows.append(
                ClaimRow(
                    claim=claim,
                    suite="–",
                    world=c.world,
                    systems=" / ".join(needs),
                    measure=c.text,
                    paper=c.source,
                    note="no suite given measures this claim",
                )
            )
    return rows
