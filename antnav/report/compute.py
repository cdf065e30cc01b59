"""The compute step of a suite's report: its numbers, from collected results only.

Per world of the suite: the Table I / II rows (mean ± sd of each count per system), every
pair of systems compared on every count, and the levelling-off rows (MODEL §10). The render
step (:mod:`antnav.report.render`) writes them.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

from antnav.claims.statistics import compare, describe
from antnav.report.levelling import levelling_row
from antnav.report.tables import COUNTS, Comparison, Row, paper_ratio
from antnav.runs.collect import RunData, SuiteData, pairs

__all__ = ["WorldTables", "compute_suite", "world_comparisons"]


@dataclass
class WorldTables:
    """The computed tables of one world of a suite."""

    label: str
    rows: list[Row]
    comparisons: list[Comparison]
    levels: list[Row]


def _metric(runs: list[RunData], metric: str) -> list[float]:
    return [r.counts[metric] for r in runs]


def world_comparisons(data: SuiteData, label: str) -> list[Comparison]:
    """Every pair of the suite's systems, every metric: ratio of means and Mann–Whitney U
    over all usable runs, and the Wilcoxon signed-rank test over the seed-matched pairs
    (same seed and start, :func:`antnav.claims.measure.pairs`), never over run indices."""
    reference = data.suite.get("reference", {}).get(label, {})
    comparisons = []
    for a, b in itertools.combinations(data.suite["systems"], 2):
        runs_a, runs_b = data.of(label, a), data.of(label, b)
        matched = pairs(runs_a, runs_b)
        for metric in COUNTS:
            result = compare(_metric(runs_a, metric), _metric(runs_b, metric))
            paired = compare(
                [ra.counts[metric] for ra, _ in matched],
                [rb.counts[metric] for _, rb in matched],
                paired=True,
            )
            result = type(result)(result.ratio, result.u, result.p, paired.wilcoxon_p)
            comparisons.append(
                Comparison(
                    world=label,
                    metric=metric,
                    system_a=a,
                    system_b=b,
                    result=result,
                    paper_ratio=paper_ratio(reference.get(a, {}), reference.get(b, {}), metric),
                )
            )
    return comparisons


def compute_suite(data: SuiteData) -> list[WorldTables]:
    """The compute step: per world, the Table I / II rows, the comparisons and the
    levelling-off rows, from collected results only."""
    suite = data.suite
    tables = []
    for label in suite["world_labels"]:
        reference = suite.get("reference", {}).get(label, {})
        rows, levels = [], []
        for system in suite["systems"]:
            runs = data.of(label, system)
            rows.append(
                Row(
                    world=label,
                    system=system,
                    runs_planned=suite["runs"],
                    stats={m: describe(_metric(runs, m)) for m in COUNTS},
                    paper=reference.get(system, {}),
                )
            )
            levels.append(
                levelling_row(
                    label,
                    system,
                    suite["runs"],
                    {r.index: r.events for r in runs},
                    suite["iterations"],
                )
            )
        tables.append(WorldTables(label, rows, world_comparisons(data, label), levels))
    return tables
