"""The paper's Table I / II layout: per system, mean ± sd [95% CI] of each count with
the paper's value beside it, then the comparison between systems (MODEL §10)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from antnav.claims.rows import PairedRatio
from antnav.claims.statistics import Compared, Described, ratio_of
from antnav.report.markdown import pipe_table
from antnav.runs.results import csv_text
from antnav.world.vocabulary import COUNTS


@dataclass(frozen=True)
class Row:
    """One system's line of the table in one world."""

    world: str
    system: str
    runs_planned: int
    stats: dict  # metric -> Described
    paper: dict  # the suite's reference entry (may be empty)


@dataclass(frozen=True)
class Comparison:
    """One metric compared between two systems in one world."""

    world: str
    metric: str
    system_a: str
    system_b: str
    result: Compared
    paper_ratio: float | None


@dataclass(frozen=True)
class PairRow:
    """One pair of systems in one world on one count, seed-paired (issue 34): system_a /
    system_b with the paired statistics, and the Holm-adjusted Wilcoxon p across the
    world's pairs of systems."""

    world: str
    metric: str
    system_a: str
    system_b: str
    paired: PairedRatio
    holm_p: float


def _number(value: float, digits: int = 1) -> str:
    if value is None:
        return "–"
    if math.isnan(value):
        return "–"
    if math.isinf(value):
        return "∞"
    return f"{value:.{digits}f}"


def _p(value: float | None) -> str:
    if value is None or math.isnan(value):
        return "–"
    return f"{value:.2g}" if value >= 1e-4 else f"{value:.1e}"


def cell(stat: Described) -> str:
    """ "mean ± sd [ci_low, ci_high]" with one decimal; "–" for an empty sample."""
    if stat.n == 0:
        return "–"
    ci = f"[{_number(stat.ci_low)}, {_number(stat.ci_high)}]"
    return f"{_number(stat.mean)} ± {_number(stat.sd)} {ci}"


def paper_ratio(paper_a: dict, paper_b: dict, metric: str) -> float | None:
    """The paper's ratio of means a / b, when it gives both values."""
    if metric in paper_a and metric in paper_b:
        return ratio_of(float(paper_a[metric]), float(paper_b[metric]))
    return None


def markdown_table(rows: list[Row], metrics=COUNTS) -> str:
    """Per system: runs, then for each metric ours (mean ± sd [95% CI]) and the paper's mean
    (MODEL §10, the layout of the paper's Tables I and II)."""
    header = ["system", "runs (paper)"]
    for metric in metrics:
        header += [f"{metric}: mean ± sd [95% CI]", "paper"]
    lines = []
    for row in rows:
        n = max((row.stats[m].n for m in metrics), default=0)
        runs = f"{n}/{row.runs_planned}" if n != row.runs_planned else f"{n}"
        if "runs" in row.paper:
            runs += f" ({row.paper['runs']})"
        cells = [row.system, runs]
        for metric in metrics:
            paper = row.paper.get(metric)
            cells += [cell(row.stats[metric]), "–" if paper is None else f"{paper:g}"]
        lines.append(cells)
    return pipe_table(header, lines)


def markdown_comparisons(comparisons: list[Comparison]) -> str:
    """Ratio of means (ours, the paper's), Mann–Whitney U, and the seed-paired Wilcoxon p."""
    header = [
        "metric",
        "ratio",
        "ours",
        "paper",
        "Mann–Whitney U",
        "p (two-sided)",
        "Wilcoxon p (seed-paired)",
    ]
    cells = [
        [
            c.metric,
            f"{c.system_a} / {c.system_b}",
            _number(c.result.ratio, 2),
            _number(c.paper_ratio, 2) if c.paper_ratio is not None else "–",
            _number(c.result.u, 1),
            _p(c.result.p),
            _p(c.result.wilcoxon_p),
        ]
        for c in comparisons
    ]
    return pipe_table(header, cells)


def table_csv(rows: list[Row], metrics=COUNTS) -> str:
    """Long-format CSV: one line per world, system and metric."""
    header = (
        "world",
        "system",
        "metric",
        "runs",
        "runs_planned",
        "mean",
        "sd",
        "ci_low",
        "ci_high",
        "paper_mean",
        "paper_runs",
    )
    return csv_text(
        header,
        (
            (
                row.world,
                row.system,
                metric,
                s.n,
                row.runs_planned,
                s.mean,
                s.sd,
                s.ci_low,
                s.ci_high,
                row.paper.get(metric),
                row.paper.get("runs"),
            )
            for row in rows
            for metric in metrics
            for s in (row.stats[metric],)
        ),
    )


#: The first columns of a CSV line about a pair of systems: where, what, which two.
PAIR_KEY_COLUMNS = ("world", "metric", "system_a", "system_b")


def comparisons_csv(comparisons: list[Comparison]) -> str:
    """One line per world, metric and pair of systems."""
    header = (
        *PAIR_KEY_COLUMNS,
        "ratio",
        "paper_ratio",
        "mannwhitney_u",
        "mannwhitney_p",
        "wilcoxon_p",
    )
    return csv_text(
        header,
        (
            (
                c.world,
                c.metric,
                c.system_a,
                c.system_b,
                c.result.ratio,
                c.paper_ratio,
                c.result.u,
                c.result.p,
                c.result.wilcoxon_p,
            )
            for c in comparisons
        ),
    )


def _g(value: float) -> str:
    if math.isnan(value):
        return "–"
    return "∞" if math.isinf(value) else f"{value:.3g}"


def _interval(low: float, high: float) -> str:
    return "–" if math.isnan(low) or math.isnan(high) else f"[{_g(low)}, {_g(high)}]"


def markdown_pairs(rows: list[PairRow]) -> str:
    """Every pair of systems, seed-paired: ratio of means [paired bootstrap 95% CI],
    Hodges–Lehmann fold [95% CI], pairs where the second is lower, Wilcoxon p and Holm's."""
    header = [
        "metric",
        "pair (first / second)",
        "pairs",
        "ratio of means [95% CI]",
        "HL fold [95% CI]",
        "second lower",
        "Wilcoxon p",
        "Holm p",
    ]
    lines = []
    for r in rows:
        p = r.paired
        cells = [
            r.metric,
            f"{r.system_a} / {r.system_b}",
            str(p.n),
            f"{_g(p.ratio)} {_interval(p.ci_low, p.ci_high)}",
            f"{_g(p.fold)} {_interval(p.fold_low, p.fold_high)}",
            f"{p.second_lower} of {p.n}",
            _p(p.p),
            _p(r.holm_p),
        ]
        lines.append(cells)
    return pipe_table(header, lines)


def pairs_csv(rows: list[PairRow]) -> str:
    """pairs.csv: one line per world, metric and pair of systems (full precision)."""
    header = (
        *PAIR_KEY_COLUMNS,
        "pairs",
        "ratio",
        "ratio_ci_low",
        "ratio_ci_high",
        "fold",
        "fold_ci_low",
        "fold_ci_high",
        "pairs_second_lower",
        "wilcoxon_p",
        "holm_p",
    )
    return csv_text(
        header,
        (
            (
                r.world,
                r.metric,
                r.system_a,
                r.system_b,
                r.paired.n,
                r.paired.ratio,
                r.paired.ci_low,
                r.paired.ci_high,
                r.paired.fold,
                r.paired.fold_low,
                r.paired.fold_high,
                r.paired.second_lower,
                r.paired.p,
                r.holm_p,
            )
            for r in rows
        ),
    )
