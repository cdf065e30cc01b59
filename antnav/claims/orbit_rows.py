"""Collision orbits in the claims and the report: new rows beside the paper's (issue 25).

For C3 and C4: per system the fraction of runs that end in a collision orbit
(antnav.runs.endings.orbits; Wilson interval), System 2 − System 1 over seed-matched pairs with the
exact McNemar test, and System 1 / System 2 collisions and captures over the pairs where
neither run orbits (paired bootstrap CI, Wilcoxon, the ratio rule against the paper's ratio,
the Hodges–Lehmann fold). For C5: the level-off difference over the orbit-free pairs
(McNemar, judged by its sign). The paper's rows stay as they are (docs/CLAIMS.md, "Collision
orbits"). The rows are computed from the suite's per-run records (antnav.claims.records);
orbits.csv and the report's orbit lines from the collected runs.
"""

from __future__ import annotations

import csv
import io
from functools import partial

from antnav.claims import verdicts
from antnav.claims.records import SuiteRecords, as_records, run_orbit
from antnav.claims.rows import (
    ClaimRow,
    difference_row,
    fraction_row,
    paper_system_ratio,
    ratio_row,
)
from antnav.paper import LEVEL_OFF_ITERATION, PAPER_TABLES
from antnav.runs.collect import SuiteData, pairs

__all__ = ["DESCRIPTIVE", "markdown_orbits", "orbit_claim_rows", "orbits_csv", "run_orbit"]

DESCRIPTIVE = "descriptive"
"""The verdict of a row with no paper value (the paper does not speak of orbits)."""


def _judged_pairs(suite: SuiteRecords, world: str):
    """Seed-matched System 1 / System 2 records whose runs are both judged by the orbit rule."""
    matched = pairs(suite.of(world, "system1"), suite.of(world, "system2"))
    return [(a, b) for a, b in matched if a.orbit is not None and b.orbit is not None]


def orbit_claim_rows(suite: SuiteData | SuiteRecords, world: str, claim: str) -> list[ClaimRow]:
    """The orbit rows of one claim (C3, C4 or C5) on one world of one suite."""
    suite = as_records(suite)
    judged = _judged_pairs(suite, world)
    if claim == "C5":
        return [_c5_row(suite, world, judged)]
    rows = []
    for system in ("system1", "system2"):
        records = suite.of(world, system)
        flags = [r.orbit for r in records if r.orbit is not None]
        k, n = sum(flags), len(flags)
        rows.append(
            fraction_row(
                suite,
                world,
                claim,
                system,
                "orbits: fraction of runs ending in a collision orbit",
                k,
                n,
                _descriptive,
                paper="– (the paper does not report orbits)",
                note=f"{k} of {n} runs" + ("" if n == len(records) else "; short runs left out"),
            )
        )
    rows.append(
        difference_row(
            suite,
            world,
            claim,
            [(b.orbit, a.orbit) for a, b in judged],
            lambda *_: verdicts.Judgement(DESCRIPTIVE),
            "pairs where only System 2 orbits: {only2}, only System 1: {only1}",
            measure="orbits: difference of the fractions ending in a collision orbit",
            test="exact McNemar (seed-matched pairs)",
            paper="–",
        )
    )
    free = [(a, b) for a, b in judged if not a.orbit and not b.orbit]
    table_name = PAPER_TABLES[claim][0]
    orbit_free = partial(ratio_row, suite, world, claim, free)
    for metric in ("collisions", "captures"):
        rows.append(
            orbit_free(
                metric,
                measure=f"orbit-free pairs: {metric} ratio of means System 1 / System 2",
                test="Wilcoxon signed-rank (seed-matched pairs, neither run orbits)",
                paper=f"{paper_system_ratio(claim, metric):.3g} ({table_name}, all runs)",
                note=f"{len(free)} of {len(judged)} pairs orbit-free",
            )
        )
    return rows


def _descriptive(n: int, *_) -> verdicts.Judgement:
    # a row with no paper value has no rule to judge it by: measured, or not
    return verdicts.Judgement(DESCRIPTIVE if n else verdicts.NOT_MEASURED)


def _c5_row(suite, world, judged) -> ClaimRow:
    after = LEVEL_OFF_ITERATION
    free = [(a, b) for a, b in judged if not a.orbit and not b.orbit]
    enough = suite.suite["iterations"] > after
    flags = [(b.levels_off(after), a.levels_off(after)) for a, b in free] if enough else []
    return difference_row(
        suite,
        world,
        "C5",
        flags,
        partial(verdicts.judge_difference, paper_sign=1.0),
        "only System 2 levels off: {only2}, only System 1: {only1}",
        measure=(
            f"orbit-free pairs: difference of the fractions with no collision after {after} "
            "iterations"
        ),
        test="exact McNemar (seed-matched pairs, neither run orbits)",
        paper="System 2 levels off, System 1 never",
    )


def orbits_csv(suite: SuiteData) -> str:
    """orbits.csv: one line per run and its verdict (empty fields: no orbit / not judged)."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    fields = ("onset", "x", "y", "object", "period", "collisions", "share", "final_collisions")
    writer.writerow(("world", "system", "run", "seed", "start", "judged", "orbit", *fields))
    for (world, system), runs in suite.runs.items():
        for r in runs:
            o = run_orbit(r)
            values = o.to_dict() if o else {}
            row = [world, system, r.index, r.seed, r.start, o is not None, bool(o and o.orbit)]
            for f in fields:
                v = values.get(f)
                row.append("" if v is None else (repr(v) if isinstance(v, float) else v))
            writer.writerow(row)
    return buffer.getvalue()


def markdown_orbits(suite: SuiteData, world: str) -> str:
    """Per system: how many runs orbit, and each orbit's run, onset, place, period, share."""
    lines = []
    for system in suite.suite["systems"]:
        runs = suite.of(world, system)
        judged = [(r, run_orbit(r)) for r in runs]
        judged = [(r, o) for r, o in judged if o is not None]
        if not judged:
            lines.append(f"- {system}: not judged (runs shorter than 20 000 iterations).\n")
            continue
        orbiting = [(r, o) for r, o in judged if o.orbit]
        total = sum(r.counts["collisions"] for r, _ in judged)
        held = sum(o.collisions for _, o in orbiting)
        share = f"{100 * held / total:.0f}%" if total else "–"
        lines.append(
            f"- {system}: {len(orbiting)} of {len(judged)} runs end in a collision orbit; "
            f"their orbits hold {held} of the system's {total} collisions ({share}).\n"
        )
        for r, o in orbiting:
            lines.append(
                f"  - run {r.index} (seed {r.seed}): onset {o.onset}, place ({o.x:.1f}, "
                f"{o.y:.1f}) u on {o.object}, period {o.period:g} iterations, "
                f"{o.collisions} collisions ({100 * o.share:.0f}% of the run's)\n"
            )
    return "".join(lines)
