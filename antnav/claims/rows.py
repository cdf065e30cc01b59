"""A row of claims.md / claims.csv (a measure of a claim, MODEL §10) and its builders: one
place that knows a row's fields, its intervals (Wilson, paired bootstrap), its paired tests
(Wilcoxon for counts, McNemar for flags) and its defaults (what is not measured)."""

from __future__ import annotations

import math
import warnings
from dataclasses import asdict, dataclass

import numpy as np
from scipy import stats

from antnav.claims import verdicts
from antnav.claims.statistics import (
    BOOTSTRAP_SEED,
    CONFIDENCE,
    RESAMPLES,
    Described,
    describe,
    hodges_lehmann,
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
    how_far: for an "excluded" row, how far the paper's value lies from our CI (the verdict
        words of 2026-12-24, antnav.claims.verdicts); "" otherwise.
    fold, fold_low, fold_high: beside a ratio row, the Hodges–Lehmann median of
        log((S1 + 1) / (S2 + 1)) over the pairs, as a fold exp(·), with its 95% CI.
    second_lower: beside a ratio row, the pairs where the second system's count is lower.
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
    how_far: str = ""
    fold: float = NAN
    fold_low: float = NAN
    fold_high: float = NAN
    second_lower: int | None = None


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


def paper_system_ratio(claim: str, metric: str) -> float:
    """The paper's System 1 / System 2 of one count (C3: Table I, C4: Table II)."""
    _, table = PAPER_TABLES[claim]
    return table["system1"][metric] / table["system2"][metric]


@dataclass(frozen=True)
class PairedRatio:
    """Two counts over seed-matched pairs (a[i], b[i]): the ratio of means a / b with its
    paired bootstrap CI (:func:`ratio_ci`), the Hodges–Lehmann fold exp(median of
    log((a + 1) / (b + 1))) with its 95% CI, the pairs where b is lower than a, and the
    two-sided Wilcoxon signed-rank p (nan: untestable)."""

    n: int
    ratio: float
    ci_low: float
    ci_high: float
    fold: float
    fold_low: float
    fold_high: float
    second_lower: int
    p: float

    def row_fields(self) -> dict:
        """Its values as a claim row's fields (the ratio is the row's statistic)."""
        fields = asdict(self)
        fields["statistic"] = fields.pop("ratio")
        return fields


def paired_ratio(a, b) -> PairedRatio:
    """:class:`PairedRatio` of the paired counts ``a`` and ``b`` (equal lengths)."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    if len(a) != len(b):
        raise ValueError(f"paired samples must have equal lengths, got {len(a)} and {len(b)}")
    ratio = ratio_of(float(np.mean(a)), float(np.mean(b))) if len(a) else NAN
    low, high = ratio_ci(a, b)
    located = hodges_lehmann(np.log((a + 1.0) / (b + 1.0)))
    return PairedRatio(
        n=len(a),
        ratio=ratio,
        ci_low=low,
        ci_high=high,
        fold=math.exp(located.estimate),
        fold_low=math.exp(located.ci_low),
        fold_high=math.exp(located.ci_high),
        second_lower=int(np.sum(b < a)),
        p=signed_rank_p(a, b),
    )


def ratio_row(suite, world, claim, matched, metric, why_not="", **values) -> ClaimRow:
    """System 1 / System 2 of one count over seed-matched pairs [(run 1, run 2), ...]: the
    ratio of means with its paired bootstrap CI and the Wilcoxon signed-rank p, judged
    against the paper's ratio (verdicts.judge_ratio; "not measured" when ``why_not``), and
    beside it the Hodges–Lehmann fold with its CI and the pairs where System 2's count is
    lower."""
    paired = paired_ratio(
        [pa.counts[metric] for pa, _ in matched], [pb.counts[metric] for _, pb in matched]
    )
    paper = paper_system_ratio(claim, metric)
    return claim_row(
        suite,
        world,
        claim,
        verdicts.judge_ratio(paired.ci_low, paired.ci_high, paper),
        systems="system1 / system2",
        paper_value=paper,
        why_not=why_not,
        **paired.row_fields(),
        **values,
    )


def difference_row(suite, world, claim, flags, verdict, note: str, **values) -> ClaimRow:
    """System 2 − System 1 of a yes/no property over seed-matched pairs [(flag of run 2, flag
    of run 1), ...]: the mean per-pair difference (+1 only System 2, −1 only System 1, 0 both
    or neither) with its bootstrap CI, and the exact McNemar p. ``verdict(low, high)``
    judges its CI (a verdicts.Judgement; "not measured" without pairs); ``note`` is
    formatted with the discordant pairs' counts ``only2`` and ``only1``."""
    flags = list(flags)
    only2, only1, p = mcnemar(flags)
    per_pair = describe([float(f2) - float(f1) for f2, f1 in flags])
    judged = (
        verdict(per_pair.ci_low, per_pair.ci_high)
        if flags
        else verdicts.Judgement(verdicts.NOT_MEASURED)
    )
    return claim_row(
        suite,
        world,
        claim,
        judged,
        systems="system2 − system1",
        **interval_fields(per_pair),
        p=p,
        note=note.format(only2=only2, only1=only1),
        **values,
    )


def claim_row(
    suite: SuiteData, world: str, claim: str, judged: verdicts.Judgement | None = None, **values
) -> ClaimRow:
    """A row of ``claim`` measured on ``world`` of ``suite`` (the other fields as given);
    ``judged`` gives its verdict and how far, "not measured" for a row that says why not."""
    if judged is not None:
        if values.get("why_not"):
            judged = verdicts.Judgement(verdicts.NOT_MEASURED)
        values |= {"verdict": judged.verdict, "how_far": judged.how_far}
    return ClaimRow(claim=claim, suite=suite.name, world=world, **values)


def interval_fields(sample: Described) -> dict:
    """A described sample's runs, mean and 95% CI as a claim row's fields."""
    return {
        "n": sample.n,
        "statistic": sample.mean,
        "ci_low": sample.ci_low,
        "ci_high": sample.ci_high,
    }


def fraction_row(suite, world, claim, system, measure, k, n, verdict, **values) -> ClaimRow:
    """A row whose statistic is the fraction k / n of runs with a property, with its 95%
    Wilson interval; ``verdict(n, low, high)`` judges it (a verdicts.Judgement)."""
    low, high = wilson(k, n)
    return claim_row(
        suite,
        world,
        claim,
        verdict(n, low, high),
        systems=system,
        measure=measure,
        n=n,
        statistic=k / n if n else NAN,
        ci_low=low,
        ci_high=high,
        **values,
    )


def levels_off(run, after: int = LEVEL_OFF_ITERATION) -> bool:
    """C5: no collision after iteration ``after`` of a collected run (the physics table;
    the claims read antnav.claims.records.RunRecord.levels_off)."""
    collisions = run.events.iteration[run.events.of_kind("collision")]
    return not np.any(collisions > after)
