"""The outputs of a sensitivity study: sensitivity.md, sensitivity.csv, ranking.json and a
figure per metric (matplotlib's object-oriented API, no pyplot state)."""

from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path

import numpy as np

from antnav.runs import provenance
from antnav.runs.results import atomic_write_bytes, atomic_write_text
from antnav.runs.sessions import cut_off, read_sessions, session_cpu_seconds
from antnav.studies.sensitivity import analysis
from antnav.studies.sensitivity.base_point import base_point_lines, number_text, toward_paper_lines
from antnav.studies.sensitivity.study import RANKING_JSON, planned_iterations
from antnav.studies.symbols import mathtext, symbol

#: robot-iterations per CPU-second measured on this machine (docs/STUDIES.md, 2026-12-16).
MEASURED_RATE = 18_800.0

MARKDOWN = "sensitivity.md"
CSV = "sensitivity.csv"
FIGURES = "figures"
MORRIS_COLUMNS = ("mu_star", "mu_star_conf", "mu", "sigma")
SOBOL_COLUMNS = ("S1", "S1_conf", "ST", "ST_conf")
OAT_COLUMNS = analysis.OAT_KEYS
#: What a method's ranking index is called in the report.
INDEX_NAME = {"morris": "μ*", "sobol": "ST", "oat": "span"}
#: What a method's groups are called (singular, plural).
GROUP_WORDS = {"morris": ("trajectory", "trajectories"), "sobol": ("block", "blocks"),
               "oat": ("sweep", "sweeps")}  # fmt: skip


def analyse(study, outcome) -> dict:
    """Everything the outputs show: indices per metric, ranking, verdicts per claim."""
    design = outcome.design
    names = [c.label for c in study.constants]
    failed = outcome.failed
    rows = range(len(design.units))
    missing = {r for r in rows if r not in outcome.records}
    groups = analysis.whole_groups(design, failed | missing)
    tables = {}
    for metric in study.metrics:
        values = np.array(
            [
                outcome.records[r]["metrics"].get(metric, math.nan)
                if r in outcome.records and outcome.records[r].get("error") is None
                else math.nan
                for r in rows
            ]
        )
        tables[metric] = analysis.indices(
            design, names, values, groups, study.method.levels, study.seed
        )
    verdicts = {}
    for claim in study.claims.values():
        held = {
            r: claim.holds(outcome.records[r]["metrics"][claim.metric]) for g in groups for r in g
        }
        verdicts[claim.name] = (
            analysis.verdicts(design, study.constants, claim, held, groups),
            (sum(held.values()), len(held)),
        )
    return {
        "groups": groups,
        "missing": missing,
        "tables": tables,
        "ranking": analysis.ranking(tables, study.method.name, names),
        "verdicts": verdicts,
    }


def write_outputs(study, outcome) -> dict:
    """Write the outputs into the study folder; returns the analysis."""
    out = Path(outcome.out_dir)
    result = analyse(study, outcome)
    atomic_write_text(out / CSV, _csv(study, result))
    ranking = {
        "method": study.method.name,
        "complete": not result["missing"],
        "constants": [n for n, _s in result["ranking"]],
        "score": dict(result["ranking"]),
    }
    atomic_write_text(out / RANKING_JSON, json.dumps(ranking, indent=2) + "\n")
    figures = {}
    for metric, table in result["tables"].items():
        # a metric no constant moves (e.g. a system the constants do not reach) has no figure
        if table and any(analysis.importance(table, study.method.name).values()):
            path = out / FIGURES / f"{metric}.png"
            atomic_write_bytes(path, _figure(study, metric, table))
            figures[metric] = path.relative_to(out)
    atomic_write_text(out / MARKDOWN, _markdown(study, outcome, result, figures))
    return result


def _columns(study) -> tuple[str, ...]:
    return {"morris": MORRIS_COLUMNS, "sobol": SOBOL_COLUMNS, "oat": OAT_COLUMNS}[study.method.name]


def _csv(study, result) -> str:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    columns = _columns(study)
    writer.writerow(("method", "metric", "constant", "rank", *columns))
    for metric, table in result["tables"].items():
        if not table:
            continue
        index = analysis.importance(table, study.method.name)
        ordered = sorted(table, key=lambda n: -index[n])
        for rank, name in enumerate(ordered, 1):
            writer.writerow(
                (study.method.name, metric, name, rank, *(repr(table[name][c]) for c in columns))
            )
    return buffer.getvalue()


def _figure(study, metric: str, table: dict) -> bytes:
    """:func:`draw_figure` as PNG bytes."""
    buffer = io.BytesIO()
    draw_figure(study, metric, table).savefig(buffer, format="png", dpi=110)
    return buffer.getvalue()


def _symbols(names) -> dict[str, str]:
    """Each constant's symbol in the paper, as mathtext (antnav.studies.symbols)."""
    return {n: mathtext(symbol(n)) for n in names}


def draw_figure(study, metric: str, table: dict):
    """μ* against σ (Morris; S1 against ST for Sobol) and a ranked bar chart with CIs; one at
    a time, each constant's sweep (the metric against the constant's value / its base) and
    the ranked spans. Constants by the paper's symbols; a matplotlib Figure."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from antnav.report.label_placement import place_labels

    if study.method.name == "oat":
        return _sweep_figure(study, metric, table)
    morris = study.method.name == "morris"
    x_key, y_key, conf = ("mu_star", "sigma", "mu_star_conf") if morris else ("ST", "S1", "ST_conf")
    names = sorted(table, key=lambda n: -_zero(table[n][x_key]))
    symbols = _symbols(names)
    height = max(4.0, 0.22 * len(names) + 1.5)
    figure = Figure(figsize=(12, height), layout="constrained")
    FigureCanvasAgg(figure)
    left, right = figure.subplots(1, 2)
    xs = np.array([_zero(table[n][x_key]) for n in names])
    ys = np.array([_zero(table[n][y_key]) for n in names])
    left.scatter(xs, ys, s=18)
    left.set_xlabel(
        "μ*: mean |elementary effect| (metric units per whole range)" if morris else "ST"
    )
    left.set_ylabel("σ of the elementary effects" if morris else "S1")
    described = _describe(study.metrics[metric]) if metric in study.metrics else ""
    left.set_title(
        f"{metric}: {'μ* against σ' if morris else 'ST against S1'}"
        + (f"\n{described}" if described else ""),
        fontsize="medium",
    )
    errors = np.array([_zero(table[n][conf]) for n in names])
    positions = np.arange(len(names))
    # the interval's low end is cut at 0: μ* (a mean of absolute values) and ST are ≥ 0
    low = np.minimum(errors, np.maximum(xs, 0.0))
    right.barh(positions, xs, xerr=np.vstack([low, errors]), capsize=2)
    right.set_yticks(positions, [symbols[n] for n in names], fontsize=7)
    right.invert_yaxis()
    right.set_xlim(left=0.0)
    right.set_xlabel(
        ("μ*" if morris else "ST") + " with its 95 % confidence interval (cut at 0 below)"
    )
    right.set_title(f"{metric}: ranked", fontsize="medium")
    # label the most influential, not all (legibility), none over another
    place_labels(left, xs[:8], ys[:8], [symbols[n] for n in names[:8]], avoid=(xs, ys))
    return figure


def _sweep_figure(study, metric: str, table: dict):
    from matplotlib.figure import Figure

    constants = {c.label: c for c in study.constants}
    names = sorted(table, key=lambda n: -_zero(table[n]["span"]))
    symbols = _symbols(names)
    figure = Figure(figsize=(12, 4.5), layout="constrained")
    left, right = figure.subplots(1, 2)
    for name in names:
        curve = table[name]["curve"]
        if curve:
            c = constants[name]
            x = [c.value(u) / c.base if c.base else c.value(u) for u, _y in curve]
            left.plot(x, [y for _u, y in curve], marker="o", label=symbols[name])
    if all(constants[n].log and constants[n].base > 0 for n in names):
        left.set_xscale("log")
    left.axvline(1.0, color="0.6", linewidth=0.8)
    left.set_xlabel("value / base value")
    left.set_ylabel(metric)
    left.set_title(f"{metric}: one constant at a time, the others at their base")
    left.legend(fontsize=7)
    positions = np.arange(len(names))
    right.barh(positions, [_zero(table[n]["span"]) for n in names])
    right.set_yticks(positions, [symbols[n] for n in names], fontsize=7)
    right.invert_yaxis()
    right.set_xlabel("span (largest − smallest value over the sweep)")
    right.set_title(f"{metric}: ranked")
    return figure


def _zero(x: float) -> float:
    return x if math.isfinite(x) else 0.0


def _markdown(study, outcome, result, figures) -> str:
    """sensitivity.md, one section after another."""
    lines = _method(study, outcome, result)
    lines += base_point_lines(study, outcome)
    lines += _ranking(study, result)
    lines += _per_metric(study, result, figures)
    lines += toward_paper_lines(study, outcome, result)
    lines += _claim_verdicts(study, result)
    lines += _failed(study, outcome)
    lines += _cost(outcome)
    return "\n".join(lines) + "\n"


def _method(study, outcome, result) -> list[str]:
    """The title, the design, its size and cost, the constants and their ranges."""
    design = outcome.design
    method = study.method
    n, k = design.units.shape
    per_sample = planned_iterations(study)
    lines = [f"# Sensitivity study `{study.name}`", ""]
    if study.description:
        lines += [study.description, ""]
    if method.name == "morris":
        what = (
            f"Morris elementary effects: {method.trajectories} trajectories × ({k} + 1) = {n} "
            f"samples on a {method.levels}-level grid"
        )
    elif method.name == "oat":
        what = (
            f"one at a time: {k} sweeps × {method.levels} levels = {n} samples, each "
            "constant over its range with the others at their base values"
        )
    else:
        what = f"Sobol indices (first, total order): N = {method.samples} × ({k} + 2) = {n} samples"
    lines += [
        f"- Method: {what} "
        + (
            "(no random design)." if method.name == "oat" else f"(SALib; design seed {study.seed})."
        ),
        f"- Base values: {study.base_source}.",
        f"- Each sample: {per_sample:,} robot-iterations "
        f"({', '.join(_size(study, s) for s in study.suites)}).",
        f"- Planned: {n * per_sample:,} robot-iterations, about "
        f"{n * per_sample / MEASURED_RATE / 3600:.2f} CPU-hours at {MEASURED_RATE:,.0f} "
        "robot-iterations per CPU-second (measured 2026-12-16).",
        f"- Evaluated: {len(outcome.records)} of {n} samples; failed: {len(outcome.failed)}; "
        f"groups analysed: {len(result['groups'])} of {len(design.groups)}"
        + (" (the study is not finished: --resume)" if result["missing"] else "")
        + ".",
        "",
        "## Constants and ranges",
        "",
        "| constant | base | low | high | scale | note |",
        "|---|---|---|---|---|---|",
    ]
    for c in study.constants:
        scale = "log" if c.log else "linear"
        lines.append(
            f"| `{c.label}` | {c.base:g} | {c.low:g} | {c.high:g} | {scale} | {c.clipped} |"
        )
    return lines


def _ranking(study, result) -> list[str]:
    """The metrics, and the constants ranked over all of them."""
    method = study.method
    lines: list[str] = []
    lines += ["", "## Metrics", ""]
    for metric in study.metrics.values():
        lines.append(f"- `{metric.name}`: {_describe(metric)}")
    lines += ["", "## Ranking (all metrics)", ""]
    lines += [
        "Score: the mean over the metrics of the constant's "
        + INDEX_NAME[method.name]
        + " divided by that metric's largest (1: the first on every metric).",
        "",
        "| rank | constant | score |",
        "|---|---|---|",
    ]
    for rank, (name, score) in enumerate(result["ranking"], 1):
        lines.append(f"| {rank} | `{name}` | {score:.3f} |")
    return lines


def _per_metric(study, result, figures) -> list[str]:
    """Each metric's indices per constant (and its figure; a one-at-a-time sweep's curve)."""
    method = study.method
    lines: list[str] = []
    columns = _columns(study)
    for metric, table in result["tables"].items():
        lines += ["", f"## `{metric}`", ""]
        if not table:
            lines.append("No whole group: nothing to analyse.")
            continue
        if metric in figures:
            lines += [f"![{metric}]({figures[metric]})", ""]
        else:
            lines += ["No constant moves this metric (every index 0): no figure.", ""]
        sweep = method.name == "oat"
        head = ["constant", *columns] + (["sweep (value: metric)"] if sweep else [])
        lines += ["| " + " | ".join(head) + " |", "|---" * len(head) + "|"]
        index = analysis.importance(table, method.name)
        constants = {c.label: c for c in study.constants}
        for name in sorted(table, key=lambda m: -index[m]):
            cells = [f"`{name}`", *(number_text(table[name][c]) for c in columns)]
            if sweep:
                c = constants[name]
                curve = table[name]["curve"]
                cells.append(
                    "; ".join(f"{number_text(c.value(u))}: {number_text(y)}" for u, y in curve)
                    or "–"
                )
            lines.append("| " + " | ".join(cells) + " |")
    return lines


def _claim_verdicts(study, result) -> list[str]:
    """Per claim: where it holds, the constants that are free and those that change it."""
    lines: list[str] = []
    lines += ["", "## Claims: verdicts per constant", ""]
    lines.append(
        "A claim holds at a sample when its rule holds for the sample's metric. A constant "
        "is free when no step of it (two samples of whole groups differing in it alone) "
        "changes the verdict; the range where the claim holds spans the constant's levels at "
        "which it holds in at least half the samples."
    )
    for claim in study.claims.values():
        table, (held, total) = result["verdicts"][claim.name]
        lines += ["", f"### `{claim.name}`: {claim.rule}", ""]
        if claim.description:
            lines += [claim.description, ""]
        lines += [f"Holds in {held} of {total} analysed samples.", ""]
        free = [v.constant for v in table if v.free and v.steps]
        changes = [v.constant for v in table if not v.free]
        lines += [f"Free ({len(free)}): " + (", ".join(f"`{f}`" for f in free) or "none"), ""]
        lines += [
            f"Change the verdict ({len(changes)}): "
            + (", ".join(f"`{c}`" for c in changes) or "none"),
            "",
        ]
        lines += ["| constant | steps | flips | verdict | held by level |", "|---|---|---|---|---|"]
        for v in table:
            levels = "; ".join(f"{number_text(a)}: {f:.2f} ({m})" for a, _b, m, f in v.levels)
            lines.append(f"| `{v.constant}` | {v.steps} | {v.flips} | {v.text()} | {levels} |")
    return lines


def _failed(study, outcome) -> list[str]:
    """The samples that failed, and the groups left out with them."""
    design, method = outcome.design, study.method
    lines: list[str] = []
    lines += ["", "## Failed samples", ""]
    failed = sorted(outcome.failed)
    if not failed:
        lines.append("None.")
    else:
        dropped = sorted({design.group_of(r) for r in failed})
        word = GROUP_WORDS[method.name][1]
        lines.append(
            f"{len(failed)} samples failed; their {word} ({len(dropped)}: "
            f"{', '.join(map(str, dropped))}) are left out of the analysis."
        )
        lines.append("")
        for row in failed:
            error = _short(outcome.records[row]["error"])
            one = GROUP_WORDS[method.name][0]
            lines.append(f"- sample {row} ({one} {design.group_of(row)}): {error}")
    return lines


def _cost(outcome) -> list[str]:
    """CPU time and robot-iterations over all sessions."""
    lines: list[str] = []
    lines += ["", "## Cost", ""]
    history = read_sessions(outcome.out_dir)
    cpu = sum(session_cpu_seconds(s) for s in history)
    iterations = sum(s["robot_iterations"] for s in history)
    cut = cut_off(history)
    lines += [
        f"- Sessions: {len(history)}; CPU time (this process and its workers, getrusage): "
        f"{cpu:.1f} s = {cpu / 3600:.3f} CPU-hours"
        + (
            f"; {cut} of the sessions cut off before their end (a kill), counted to their "
            "last progress line (after a chunk of samples); the batches running at the "
            "kill are not counted."
            if cut
            else "."
        ),
        f"- Robot-iterations computed: {iterations:,}"
        + (f" ({iterations / cpu:,.0f} per CPU-second)" if cpu > 0 else "")
        + f"; runs computed {_total(history, 'runs_computed')}, read back "
        f"{_total(history, 'runs_reused')}, failed {_total(history, 'runs_failed')}.",
    ]
    lines += ["", *provenance.section_lines([s.get("provenance") for s in history], "sessions")]
    return lines


def _short(error: str) -> str:
    """An error in one line: where (its first line) and what (its last: the exception)."""
    lines = [x.strip() for x in error.splitlines() if x.strip()]
    head, last = lines[0].split(": Traceback")[0], lines[-1]
    return (head if head == last else f"{head}: {last}")[:400]


def _total(history, key: str) -> int:
    return sum(s[key] for s in history)


def _size(study, suite: str) -> str:
    runs, iterations, _seed = study.stage.size(suite)
    systems = len(study.suites[suite].get("systems", []))
    return f"{suite}: {systems} systems × {runs} runs × {iterations:,} iterations"


def _describe(metric) -> str:
    scale = f", per {metric.paper_iterations:,} iterations" if metric.paper_iterations else ""
    if metric.kind == "count":
        return f"mean {metric.metric} of {metric.systems[0]} in `{metric.suite}`{scale}"
    if metric.kind == "difference":
        a, b = metric.systems
        return f"mean {metric.metric} of {a} minus {b} in `{metric.suite}`{scale}"
    if metric.kind == "ratio":
        a, b = metric.systems
        paper = f" (the paper: {metric.paper:g})" if metric.paper is not None else ""
        return f"mean {metric.metric} of {a} over {b} in `{metric.suite}`{paper}"
    if metric.kind == "c1_fraction":
        return (
            f"fraction of System 0's runs of `{metric.suite}` ending in a cycle "
            f"(find_cycle, window {metric.window})"
        )
    return f"claim term `{metric.term}` of `{metric.suite}` {metric.options}"
