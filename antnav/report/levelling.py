"""Do collisions level off? The report's levelling-off statistics (MODEL §10).

The paper shows this in example figures only ("after the last monotony event collisions
stop"; Table II: "collisions level off after about 80 000 iterations"). Per system the
report gives collisions in the last third of each run and collisions after its last
monotony event; the claims (:mod:`antnav.claims`) turn them into verdicts.
"""

from __future__ import annotations

import math

import numpy as np

from antnav.claims.records import collisions_last_third
from antnav.claims.statistics import describe
from antnav.report.markdown import pipe_table
from antnav.report.tables import Row, cell
from antnav.runs.results import EventTable

__all__ = ["LEVELLING", "levelling_off", "levelling_row", "markdown_levelling"]

#: Whether collisions level off (MODEL §10: "after the last monotony event collisions stop";
#: Table II: "collisions level off after about 80 000 iterations").
LEVELLING = ("collisions_last_third", "collisions_after_last_monotony")


def levelling_off(events: EventTable, iterations: int) -> dict[str, float]:
    """Collisions in the last third of a run (iterations ≥ 2N/3), and collisions after its
    last monotony event (nan when it had none) (MODEL §10). The suite tables take the same
    numbers from the runs' records (antnav.claims.records)."""
    collisions = events.iteration[events.of_kind("collision")]
    monotony = events.iteration[events.of_kind("monotony")]
    after = float(np.sum(collisions > monotony.max())) if len(monotony) else math.nan
    return {
        "collisions_last_third": float(collisions_last_third(events, iterations)),
        "collisions_after_last_monotony": after,
    }


def levelling_row(label, system, runs, tables: dict[int, EventTable], iterations) -> Row:
    """One system's levelling-off statistics over its runs (runs without a monotony event
    are left out of the second)."""
    values = [levelling_off(t, iterations) for t in tables.values()]
    stats = {}
    for metric in LEVELLING:
        sample = [v[metric] for v in values if not math.isnan(v[metric])]
        stats[metric] = describe(sample)
    return Row(world=label, system=system, runs_planned=runs, stats=stats, paper={})


def markdown_levelling(rows: list[Row]) -> str:
    """Do collisions level off? Per system: collisions in the last third of the runs, the
    runs with none, and collisions after the last monotony event."""
    header = [
        "system",
        "collisions in the last third: mean ± sd [95% CI]",
        "collisions after the last monotony event: mean ± sd [95% CI] (runs with one)",
    ]
    cells = []
    for row in rows:
        last, after = row.stats[LEVELLING[0]], row.stats[LEVELLING[1]]
        cells.append([row.system, cell(last), f"{cell(after)} ({after.n})"])
    return pipe_table(header, cells)
