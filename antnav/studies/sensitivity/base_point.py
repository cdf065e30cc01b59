"""The base point of a sensitivity study and the paper's value: the noise floor and how far
each constant moves a metric toward what the paper reports (sensitivity.md's sections).

The base point is every constant at its base value, evaluated on several seed sets
(``[base_point]``): each metric's spread over them is the seed noise one sample carries.
An elementary effect from that noise alone is about √2 · sd / Δ (two independent seed sets,
the design's step Δ = p / (2 (p − 1)) of the range for p Morris levels); the design's
samples share one seed set (common random numbers), so their noise is at most this.
"""

from __future__ import annotations

import math

import numpy as np


def number_text(x) -> str:
    """A number in a report cell: 4 significant digits, "nan" when not finite."""
    return "nan" if not math.isfinite(x) else f"{x:.4g}"


def base_spread(study, outcome) -> dict[str, tuple[float, float, int]]:
    """metric -> (mean, sample standard deviation, replicates) of the base point's
    replicates that did not fail (sd NaN below two)."""
    out = {}
    for metric in study.metrics:
        values = [
            r["metrics"][metric]
            for r in outcome.base_records.values()
            if r.get("error") is None and metric in r["metrics"]
        ]
        sd = float(np.std(values, ddof=1)) if len(values) >= 2 else math.nan
        out[metric] = (float(np.mean(values)) if values else math.nan, sd, len(values))
    return out


def effect_floor(study, sd: float) -> float:
    """The |elementary effect| that seed noise alone gives, as μ*'s units: two samples on
    independent seed sets differ by about √2 · sd, over the design's step Δ = p / (2 (p −
    1)) of the range (Morris, p levels). The design's samples share one seed set (common
    random numbers), so their noise is at most this."""
    p = study.method.levels
    return math.sqrt(2.0) * sd / (p / (2.0 * (p - 1)))


def base_point_lines(study, outcome) -> list[str]:
    """The base point's replicates: each metric's spread over seed sets, the noise floor."""
    if not study.replicates:
        return []
    spread = base_spread(study, outcome)
    failed = [k for k, r in outcome.base_records.items() if r.get("error") is not None]
    lines = ["", "## Base point (noise floor)", ""]
    lines.append(
        f"Every constant at its base value, on {study.replicates} seed sets (replicate k: "
        f"the design's seeds + k × the seed stride); {len(outcome.base_records)} evaluated"
        + (f", {len(failed)} failed ({', '.join(map(str, failed))})" if failed else "")
        + ". sd: over the replicates. Floor: the |elementary effect| seed noise alone gives "
        "(√2 · sd / Δ, independent seeds; the design's common seeds give at most this)."
    )
    lines += ["", "| metric | replicates | mean | sd | floor for μ* |", "|---|---|---|---|---|"]
    for metric, (mean, sd, n) in spread.items():
        floor = effect_floor(study, sd) if study.method.name == "morris" else math.nan
        lines.append(
            f"| `{metric}` | {n} | {number_text(mean)} | {number_text(sd)} | {number_text(floor)} |"
        )
    if outcome.base_records:
        lines += ["", "| replicate | " + " | ".join(f"`{m}`" for m in study.metrics) + " |"]
        lines.append("|---" * (len(study.metrics) + 1) + "|")
        for k, record in sorted(outcome.base_records.items()):
            cells = [number_text(record["metrics"].get(m, math.nan)) for m in study.metrics]
            lines.append(f"| {k} | " + " | ".join(cells) + " |")
    return lines


def level_means(study, outcome, result, metric: str) -> dict[str, list[tuple[float, float, int]]]:
    """constant -> [(value, the metric's mean over the analysed samples at that level, how
    many)] per level of its range (Morris' grid, one-at-a-time sweeps), lowest first."""
    rows = sorted({r for g in result["groups"] for r in g})
    units = outcome.design.units
    out = {}
    for j, c in enumerate(study.constants):
        at = {}
        for r in rows:
            u = units[r, j]
            if math.isfinite(u):
                at.setdefault(round(float(u), 9), []).append(outcome.records[r]["metrics"][metric])
        out[c.label] = [(c.value(u), float(np.mean(v)), len(v)) for u, v in sorted(at.items())]
    return out


def toward_paper_lines(study, outcome, result) -> list[str]:
    """For each metric with the paper's value: every constant's levels, their mean, and how
    far the best level moves the metric toward the paper's value from the base point."""
    lines: list[str] = []
    if study.method.name == "sobol":
        return lines
    spread = base_spread(study, outcome) if study.replicates else {}
    for metric in (m for m in study.metrics.values() if m.paper is not None):
        if not result["groups"]:
            continue
        _mean, sd, _n = spread.get(metric.name, (math.nan, math.nan, 0))
        # the design's samples share replicate 0's seeds: the base point to compare them with
        own = outcome.base_records.get(0, {})
        base = (
            own.get("metrics", {}).get(metric.name, math.nan) if not own.get("error") else math.nan
        )
        lines += ["", f"## `{metric.name}` toward the paper's {metric.paper:g}", ""]
        lines.append(
            "Per constant, the metric's mean over the analysed samples at each level of its "
            "range (value: mean (samples)); closest: the level whose mean is nearest the "
            "paper's value, and moved: its distance from the base point on the design's own "
            "seeds (replicate 0"
            + (
                f": {number_text(base)}; sd {number_text(sd)} over the seed sets"
                if math.isfinite(base)
                else ""
            )
            + ") in the paper's direction."
        )
        lines += [
            "",
            "| constant | levels | closest level | its mean | moved |",
            "|---|---|---|---|---|",
        ]
        toward = 1.0 if metric.paper >= (base if math.isfinite(base) else 0.0) else -1.0
        for name, levels in level_means(study, outcome, result, metric.name).items():
            if not levels:
                continue
            value, mean, _count = min(levels, key=lambda lv: abs(lv[1] - metric.paper))
            moved = toward * (mean - base) if math.isfinite(base) else math.nan
            cells = "; ".join(f"{number_text(v)}: {number_text(m)} ({c})" for v, m, c in levels)
            lines.append(
                f"| `{name}` | {cells} | {number_text(value)} | {number_text(mean)} "
                f"| {number_text(moved)} |"
            )
        values = [
            (outcome.records[r]["metrics"][metric.name], r) for g in result["groups"] for r in g
        ]
        if values:
            best, row = min(values, key=lambda v: abs(v[0] - metric.paper))
            lines += [
                "",
                f"Closest sample: {number_text(best)} (sample {row}: "
                + ", ".join(
                    f"`{k}` {number_text(v)}" for k, v in outcome.records[row]["values"].items()
                )
                + ").",
            ]
    return lines
