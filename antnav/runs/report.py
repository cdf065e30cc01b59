"""Tables and figures of a suite (or of one run) from its saved results, without re-running.

A suite's output directory holds suite.json (the validated suite), <world>/world.json
(the world's drawing), and <world>/<system>/run_NNN/ (each run's files). The report
writes report.md, table.csv, comparisons.csv and figures/ beside them.
"""

from __future__ import annotations

import itertools
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from antnav.runs import figures
from antnav.runs.layout import SESSIONS, SUITE_JSON, WORLD_JSON, run_dir_of
from antnav.runs.results import (
    SUMMARY,
    EventTable,
    atomic_write_text,
    is_done,
    read_events,
    read_poses,
    read_summary,
)
from antnav.runs.statistics import compare, describe
from antnav.runs.tables import (
    METRICS,
    Comparison,
    Row,
    cell,
    comparisons_csv,
    markdown_comparisons,
    markdown_table,
    paper_ratio,
    table_csv,
)

#: Points of the per-suite mean curves.
CURVE_POINTS = 301


class ReportError(ValueError):
    """The directory holds neither a suite's results nor a run's."""


@dataclass
class ReportFiles:
    """What a report wrote."""

    markdown: Path | None = None
    csv: list[Path] = field(default_factory=list)
    figures: list[Path] = field(default_factory=list)
    missing: list[str] = field(default_factory=list)  # planned runs without results


def run_figures(run_dir: Path, world: dict, title: str = "") -> list[Path]:
    """A run's trajectory figure and learning-evolution figure, from its saved files."""
    run_dir = Path(run_dir)
    summary = read_summary(run_dir)
    events = read_events(run_dir / "events.csv")
    poses = read_poses(run_dir)
    title = title or (
        f"{summary['system']} in {summary['world']} (seed {summary['seed']}, "
        f"start {summary['start']})"
    )
    return [
        figures.trajectory_figure(run_dir / "trajectory.png", world, poses, events, title),
        figures.learning_figure(run_dir / "learning.png", events, summary["iterations"], title),
    ]


def report(directory: Path, example_run: int = 0) -> ReportFiles:
    """Write the report of a suite's output directory, or the figures of one run's."""
    directory = Path(directory)
    if (directory / SUITE_JSON).is_file():
        return suite_report(directory, example_run=example_run)
    if (directory / SUMMARY).is_file():
        world = _read_json(directory / WORLD_JSON)
        return ReportFiles(figures=run_figures(directory, world))
    raise ReportError(
        f"{directory}: no {SUITE_JSON} (a suite's results) nor {SUMMARY} (a run's) here"
    )


#: Whether collisions level off (MODEL §10: "after the last monotony event collisions stop";
#: Table II: "collisions level off after about 80 000 iterations").
LEVELLING = ("collisions_last_third", "collisions_after_last_monotony")


def levelling_off(events: EventTable, iterations: int) -> dict[str, float]:
    """Collisions in the last third of a run (iterations ≥ 2N/3), and collisions after its
    last monotony event (nan when it had none) (MODEL §10)."""
    collisions = events.iteration[events.of_kind("collision")]
    monotony = events.iteration[events.of_kind("monotony")]
    after = float(np.sum(collisions > monotony.max())) if len(monotony) else math.nan
    return {
        "collisions_last_third": float(np.sum(collisions >= 2 * iterations / 3)),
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
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for row in rows:
        last, after = row.stats[LEVELLING[0]], row.stats[LEVELLING[1]]
        lines.append(f"| {row.system} | {cell(last)} | {cell(after)} ({after.n}) |")
    return "\n".join(lines) + "\n"


def _sessions(out_dir: Path) -> list[dict]:
    path = Path(out_dir) / SESSIONS
    if not path.exists():
        return []
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()]


def _read_json(path: Path) -> dict:
    try:
        return json.loads(Path(path).read_text())
    except (OSError, ValueError) as error:
        raise ReportError(f"{path}: cannot read: {error}") from None


def suite_report(out_dir: Path, example_run: int = 0) -> ReportFiles:
    """Table I / II layout (markdown and CSV) and the figures of a suite's saved results.

    example_run: the run (index per system) whose trajectory and learning evolution are
    drawn, like the paper's "randomly chosen" run.
    """
    out_dir = Path(out_dir)
    suite = _read_json(out_dir / SUITE_JSON)
    files = ReportFiles()
    rows: list[Row] = []
    level_rows: list[Row] = []
    comparisons: list[Comparison] = []
    figure_dir = out_dir / "figures"
    sections = [f"# Suite {suite['name']}\n\n"]
    if suite.get("description"):
        sections.append(" ".join(suite["description"].split()) + "\n\n")
    sections.append(
        f"{suite['runs']} runs per system × {suite['iterations']} iterations, drive "
        f"{suite['drive']}, seeds {suite['seeds'][0]}…{suite['seeds'][-1]} (run i: seed "
        f"{suite['seeds'][0]} + i), starts "
        f"{suite['starts'] if suite['starts'] else 'i mod 3'}.\n"
    )
    if suite.get("reference_source"):
        sections.append(f"\nPaper values: {suite['reference_source']}.\n")
    sessions = _sessions(out_dir)
    if sessions:
        total = sum(s["wall_seconds"] for s in sessions)
        iterations = sum(s["robot_iterations"] for s in sessions)
        where = ", ".join(f"{s['backend']} x{s['workers']}" for s in sessions)
        sections.append(
            f"\nWall time: {total:.1f} s over {len(sessions)} session(s) ({where}), "
            f"{iterations} robot-iterations, {iterations / max(total, 1e-9):.0f} "
            "robot-iterations per second.\n"
        )

    for label in suite["world_labels"]:
        world = _read_json(out_dir / label / WORLD_JSON)
        reference = suite["reference"].get(label, {})
        samples: dict[str, dict[int, dict]] = {}
        event_tables: dict[str, dict[int, EventTable]] = {}
        wall = []
        for system in suite["systems"]:
            done = {}
            for i in range(suite["runs"]):
                run_dir = run_dir_of(out_dir, label, system, i)
                if is_done(run_dir):
                    done[i] = read_summary(run_dir)
                    wall.append(done[i])
                else:
                    files.missing.append(f"{label}/{system}/run_{i:03d}")
            samples[system] = done
            event_tables[system] = {
                i: read_events(run_dir_of(out_dir, label, system, i) / "events.csv") for i in done
            }
            values = {m: [s[m] for s in done.values()] for m in METRICS}
            rows.append(
                Row(
                    world=label,
                    system=system,
                    runs_planned=suite["runs"],
                    stats={m: describe(values[m]) for m in METRICS},
                    paper=reference.get(system, {}),
                )
            )
        world_rows = [r for r in rows if r.world == label]
        world_comparisons = []
        for a, b in itertools.combinations(suite["systems"], 2):
            common = sorted(set(samples[a]) & set(samples[b]))
            for metric in METRICS:
                result = compare(
                    [s[metric] for s in samples[a].values()],
                    [s[metric] for s in samples[b].values()],
                )
                # Same index = same seed and start: a seed-paired test on the common runs.
                paired = compare(
                    [samples[a][i][metric] for i in common],
                    [samples[b][i][metric] for i in common],
                    paired=True,
                )
                result = type(result)(result.ratio, result.u, result.p, paired.wilcoxon_p)
                world_comparisons.append(
                    Comparison(
                        world=label,
                        metric=metric,
                        system_a=a,
                        system_b=b,
                        result=result,
                        paper_ratio=paper_ratio(reference.get(a, {}), reference.get(b, {}), metric),
                    )
                )
        comparisons += world_comparisons

        sections.append(f"\n## World `{label}`\n\n")
        sections.append(markdown_table(world_rows))
        if world_comparisons:
            sections.append("\n" + markdown_comparisons(world_comparisons))
        world_levels = [
            levelling_row(label, system, suite["runs"], event_tables[system], suite["iterations"])
            for system in suite["systems"]
        ]
        level_rows += world_levels
        sections.append("\n" + markdown_levelling(world_levels))
        for system in suite["systems"]:
            note = reference.get(system, {}).get("note")
            if note:
                sections.append(f"\nPaper, {system}: {note}\n")
        if wall:
            robot_iterations = sum(s["iterations"] for s in wall)
            batch_walls = {}
            for s in wall:
                batch_walls.setdefault(s.get("batch_id", id(s)), s["wall_seconds"])
            sections.append(
                f"\nSpeed: {robot_iterations} robot-iterations in {len(batch_walls)} batches "
                f"totalling {sum(batch_walls.values()):.1f} s of worker wall time "
                f"({robot_iterations / max(sum(batch_walls.values()), 1e-9):.0f} "
                "robot-iterations per worker-second).\n"
            )

        # Figures: per-suite mean curves, and one example run per system.
        grid = np.linspace(0, suite["iterations"], CURVE_POINTS).round().astype(np.int64)
        curves = {}
        for system in suite["systems"]:
            done = samples[system]
            if not done:
                continue
            tables = list(event_tables[system].values())
            curves[system] = {
                kind: np.stack([figures.cumulative(t, kind, grid) for t in tables])
                for kind in ("collision", "capture")
            }
        if curves:
            path = figure_dir / f"{label}_mean_curves.png"
            files.figures.append(
                figures.suite_curves_figure(
                    path, curves, grid, title=f"{suite['name']}: {label} world"
                )
            )
            sections.append(f"\n![mean curves](figures/{path.name})\n")
        for system in suite["systems"]:
            if example_run not in samples[system]:
                continue
            run_dir = run_dir_of(out_dir, label, system, example_run)
            summary = samples[system][example_run]
            events = read_events(run_dir / "events.csv")
            title = (
                f"{suite['name']}: {system}, run {example_run} (seed {summary['seed']}, "
                f"start {summary['start']})"
            )
            stem = f"{label}_{system}_run{example_run:03d}"
            trajectory = figures.trajectory_figure(
                figure_dir / f"{stem}_trajectory.png", world, read_poses(run_dir), events, title
            )
            learning = figures.learning_figure(
                figure_dir / f"{stem}_learning.png", events, summary["iterations"], title
            )
            files.figures += [trajectory, learning]
            sections.append(
                f"\n![{system} trajectory](figures/{trajectory.name}) "
                f"![{system} learning](figures/{learning.name})\n"
            )

    if files.missing:
        sections.append(
            f"\nMissing runs ({len(files.missing)}): " + ", ".join(files.missing) + "\n"
        )
    files.markdown = out_dir / "report.md"
    atomic_write_text(files.markdown, "".join(sections))
    table_path, comparison_path = out_dir / "table.csv", out_dir / "comparisons.csv"
    level_lines = table_csv(level_rows, metrics=LEVELLING).splitlines(keepends=True)[1:]
    atomic_write_text(table_path, table_csv(rows) + "".join(level_lines))
    atomic_write_text(comparison_path, comparisons_csv(comparisons))
    files.csv = [table_path, comparison_path]
    return files
