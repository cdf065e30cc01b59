"""A row of claims.md / claims.csv (a measure of a claim, MODEL §10) and its builders: one
place that knows a row's fields, its intervals (Wilson, paired bootstrap), its paired tests
(Wilcoxon for counts, McNemar for flags) and its defaults (what is not measured)."""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np
from scipy import stats

from antnav.claims import verdicts
from antnav.claims.statistics import (
    BOOTSTRAP_SEED,
    CONFIDENCE,
    RESAMPLES,
    describe,
    mcnemar,
    ratio_of,
    signed_rank_p,
)
from antnav.paper import LEVEL_OFF_ITERATION, PAPER_TABLES
from antnav.runs.collect import SuiteData

NAN = math.nan


@dataclass(frozen=True)
class ClaimRow:
    """One line of claims.md / claims.csv.

    statistic, ci_low, ci_high: the measure's value and 95% CI (nan when none).
    n: runs (or seed-matched pairs) it is computed from.
    test, p: the test applied and its p-value ("" and None when none applies).
    paper: the paper's value, as text; paper_value: as a number when it is one.
    ratio_to_paper, ratio_low, ratio_high: ours / paper with its CI, for cells with a
        paper value (the numbers a calibration aims at).
    why_not: why a row that could have a verdict is "not measured" (runs shorter than the
        paper's), shown beside the verdict; "" otherwise.
    """

    claim: str
    suite: str
    world: str
    systems: str
    measure: str
    n: int = 0
    statistic: float = NAN
    ci_low: float = NAN
    ci_high: float = NAN
    test: str = ""
    p: float | None = None
    paper: str = ""
    paper_value: float | None = None
    verdict: str = verdicts.NOT_MEASURED
    note: str = ""
    ratio_to_paper: float = NAN
    ratio_low: float = NAN
    ratio_high: float = NAN
    why_not: str = ""


def wilson(k: int, n: int) -> tuple[float, float]:
    """95% Wilson score interval of k successes in n (nan, nan when n = 0)."""
    if n == 0:
        return NAN, NAN
    ci = stats.binomtest(k, n).proportion_ci(confidence_level=CONFIDENCE, method="wilson")
    return float(ci.low), float(ci.high)


def _ratio_of_means(a, b, axis=-1):
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.mean(a, axis=axis) / np.mean(b, axis=axis)


def ratio_ci(a, b) -> tuple[float, float]:
    """95% CI of mean(a) / mean(b) over seed-matched pairs (a[i], b[i]): scipy's paired
    bootstrap, BCa (percentile when BCa is undefined), fixed random state. A sample with no
    spread in either system gives the point value; fewer than two pairs, none."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    ratio = ratio_of(float(a.mean()), float(b.mean())) if len(a) else NAN
    if len(a) < 2 or not math.isfinite(ratio):
        return NAN, NAN
    if (np.all(a == a[0]) and np.all(b == b[0])) or np.all(a == b):
        # no spread, or every pair equal: every resample's ratio is this one (or 0 / 0)
        return ratio, ratio
    for method in ("BCa", "percentile"):
        # BCa is undefined when the jackknife is degenerate; scipy warns and gives nan, and
        # the percentile interval is used instead.
        with np.errstate(divide="ignore", invalid="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore", stats.DegenerateDataWarning)
            result = stats.bootstrap(
                (a, b),
                _ratio_of_means,
                paired=True,
                vectorized=True,
                confidence_level=CONFIDENCE,
                n_resamples=RESAMPLES,
                method=method,
                rng=np.random.default_rng(BOOTSTRAP_SEED),
            )
        low, high = float(result.confidence_interval.low), float(result.confidence_interval.high)
        if math.isfinite(low) and math.isfinite(high):
            return low, high
    return NAN, NAN


def paper_ratio(claim: str, metric: str) -> float:
    """The paper's System 1 / System 2 of one count (C3: Table I, C4: Table II)."""
    _, table = PAPER_TABLES[claim]
    return table["system1"][metric] / table["system2"][metric]


def ratio_row(suite, world, claim, matched, metric, why_not="", **values) -> ClaimRow:
    """System 1 / System 2 of one count over seed-matched pairs [(run 1, run 2), ...]: the
    ratio of means with its paired bootstrap CI and the Wilcoxon signed-rank p, judged
    against the paper's ratio (verdicts.ratio_verdict; "not measured" when ``why_not``)."""
    a = [pa.counts[metric] for pa, _ in matched]
    b = [pb.counts[metric] for _, pb in matched]
    ratio = ratio_of(float(np.mean(a)), float(np.mean(b))) if matched else NAN
    low, high = ratio_ci(a, b)
    p = signed_rank_p(a, b)
    paper = paper_ratio(claim, metric)
    verdict = verdicts.ratio_verdict(ratio, low, high, p, paper)
    return claim_row(
        suite,
        world,
        claim,
        systems="system1 / system2",
        n=len(matched),
        statistic=ratio,
        ci_low=low,
        ci_high=high,
        p=p,
        verdict=verdicts.NOT_MEASURED if why_not else verdict,
        paper_value=paper,
        why_not=why_not,
        **values,
    )


def difference_row(suite, world, claim, flags, verdict, note: str, **values) -> ClaimRow:
    """System 2 − System 1 of a yes/no property over seed-matched pairs [(flag of run 2, flag
    of run 1), ...]: the mean per-pair difference (+1 only System 2, −1 only System 1, 0 both
    or neither) with its bootstrap CI, and the exact McNemar p. ``verdict(difference, p)``
    judges it ("not measured" without pairs); ``note`` is formatted with the discordant
    pairs' counts ``only2`` and ``only1``."""
    flags = list(flags)
    only2, only1, p = mcnemar(flags)
    per_pair = describe([float(f2) - float(f1) for f2, f1 in flags])
    return claim_row(
        suite,
        world,
        claim,
        systems="system2 − system1",
        n=len(flags),
        statistic=per_pair.mean,
        ci_low=per_pair.ci_low,
        ci_high=per_pair.ci_high,
        p=p,
        verdict=verdict(per_pair.mean, p) if flags else verdicts.NOT_MEASURED,
        note=note.format(only2=only2, only1=only1),
        **values,
    )


def claim_row(suite: SuiteData, world: str, claim: str, **values) -> ClaimRow:
    """A row of ``claim`` measured on ``world`` of ``suite`` (the other fields as given)."""
    return ClaimRow(claim=claim, suite=suite.name, world=world, **values)


def fraction_row(suite, world, claim, system, measure, k, n, verdict, **values) -> ClaimRow:
    """A row whose statistic is the fraction k / n of runs with a property, with its 95%
    Wilson interval; ``verdict(n, low, high)`` gives its verdict."""
    low, high = wilson(k, n)
    return claim_row(
        suite,
        world,
        claim,
        systems=system,
        measure=measure,
        n=n,
        statistic=k / n if n else NAN,
        ci_low=low,
        ci_high=high,
        verdict=verdict(n, low, high),
        **values,
    )


def levels_off(run, after: int = LEVEL_OFF_ITERATION) -> bool:
    """C5: no collision after iteration ``after``."""
    collisions = run.events.iteration[run.events.of_kind("collision")]
    return not np.any(collisions > after)
