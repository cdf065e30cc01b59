"""Tables and figures of a suite (or of one run) from its saved results, without re-running.

A suite's output directory holds suite.json (the validated suite), <world>/world.json
(the world's drawing), and <world>/<system>/run_NNN/ (each run's files). The report
writes report.md, table.csv, comparisons.csv, runs.csv (one row per run) and figures/
beside them (or into another folder), in three steps: collect
(:func:`antnav.runs.collect.collect_suite`: read and check the saved files), compute
(:func:`antnav.report.compute.compute_suite`: the numbers) and render
(:func:`render_suite`: the files). :func:`report_many` adds the paper's claims over several
suites (claims.md, claims.csv; :mod:`antnav.claims.measure`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from antnav.claims.orbit_rows import orbits_csv
from antnav.report import figures
from antnav.report.compute import WorldTables, compute_suite, tables_csv
from antnav.report.diagnostics import world_diagnostics
from antnav.report.levelling import markdown_levelling
from antnav.report.region_report import regions_csv
from antnav.report.tables import markdown_comparisons, markdown_pairs, markdown_table
from antnav.report.trajectory_figure import trajectory_figure
from antnav.runs import provenance
from antnav.runs.collect import (
    ReportError,
    RunData,
    Skipped,
    SuiteData,
    collect_suite,
    read_json,
    read_trajectory,
    unfinished_problem,
)
from antnav.runs.layout import SUITE_JSON, WORLD_JSON
from antnav.runs.outdir import FOLDER_KINDS, folder_kind, name_too_long, shown_path
from antnav.runs.results import SUMMARY, atomic_write_text, read_events, read_summary
from antnav.runs.sessions import cut_off, session_cpu_seconds

#: Points of the per-suite mean curves.
CURVE_POINTS = 301


__all__ = ["ReportError", "ReportFiles", "report", "report_many", "run_figures", "suite_report"]


@dataclass
class ReportFiles:
    """What a report wrote."""

    markdown: Path | None = None
    csv: list[Path] = field(default_factory=list)
    figures: list[Path] = field(default_factory=list)
    missing: list[str] = field(default_factory=list)  # planned runs without results
    skipped: list[Skipped] = field(default_factory=list)  # runs with unusable files
    failed: dict[str, str] = field(default_factory=dict)  # runs that failed -> their error
    claims: list[Path] = field(default_factory=list)  # claims.md, claims.csv


def run_figures(
    run_dir: Path, world: dict, title: str = "", dest: Path | None = None
) -> list[Path]:
    """A run's trajectory figure and learning-evolution figure, from its saved files, into
    ``dest`` (default: the run's directory)."""
    run_dir = Path(run_dir)
    summary = read_summary(run_dir)
    events = read_events(run_dir / "events.csv")
    poses = read_trajectory(run_dir)
    title = title or (
        f"{summary['system']} in {summary['world']} (seed {summary['seed']}, "
        f"start {summary['start']})"
    )
    dest = Path(dest) if dest is not None else run_dir
    return [
        trajectory_figure(dest / "trajectory.png", world, poses, events, title),
        figures.learning_figure(
            dest / "learning.png",
            events,
            summary["iterations"],
            title,
            brain=summary.get("controller") is None,
        ),
    ]


def run_world_json(run_dir: Path) -> Path:
    """The world drawing of a run: ``run_dir/world.json`` (``antnav run``), or, for a run of
    a suite (``SUITE/WORLD/SYSTEM/run_NNN``), its world's ``SUITE/WORLD/world.json``.
    ReportError saying what to pass when there is neither."""
    run_dir = Path(run_dir)
    for candidate in (run_dir / WORLD_JSON, run_dir.parent.parent / WORLD_JSON):
        if candidate.is_file():
            return candidate
    suite = run_dir.parent.parent.parent
    hint = (
        f"; or pass the suite's folder {suite}"
        if (suite / SUITE_JSON).is_file()
        else " (a run's folder from `antnav run`, or a suite's folder)"
    )
    raise ReportError(f"{run_dir}: no {WORLD_JSON} here nor two levels up{hint}")


def report(directory: Path, example_run: int = 0, dest: Path | None = None) -> ReportFiles:
    """Write the report of a suite's output directory, or the figures of one run's, into
    ``dest`` (default: the directory itself)."""
    directory = Path(directory)
    if (directory / SUITE_JSON).is_file():
        return suite_report(directory, example_run=example_run, dest=dest)
    if (directory / SUMMARY).is_file():
        problem = unfinished_problem(directory)
        if problem is not None:
            raise ReportError(f"{directory}: not a finished run: {problem}")
        world = read_json(run_world_json(directory))
        try:
            return ReportFiles(figures=run_figures(directory, world, dest=dest))
        except (ValueError, KeyError) as error:
            raise ReportError(f"{directory}: cannot draw the run: {error}") from None
    raise ReportError(
        f"{directory}: no {SUITE_JSON} (a suite's results) nor {SUMMARY} (a run's) here"
    )


def seeds_text(seeds: list[int]) -> str:
    """How a suite's seeds read in its report (MODEL R10): a base and run i's offset when
    they are consecutive, else the list itself."""
    seeds = list(seeds)
    if len(seeds) == 1:
        return f"seed {seeds[0]}"
    if seeds == list(range(seeds[0], seeds[0] + len(seeds))):
        return f"seeds {seeds[0]}…{seeds[-1]} (run i: seed {seeds[0]} + i)"
    return f"seeds {seeds} (run i: the i-th)"


def _header(data: SuiteData) -> list[str]:
    suite = data.suite
    sections = [f"# Suite {suite['name']}\n\n"]
    if suite.get("description"):
        sections.append(" ".join(suite["description"].split()) + "\n\n")
    sections.append(
        f"{suite['runs']} runs per system × {suite['iterations']} iterations, drive "
        f"{suite.get('drive', 'kinematic')}, {seeds_text(suite['seeds'])}, starts "
        f"{suite['starts'] if suite.get('starts') else 'i mod 3'}.\n"
    )
    if suite.get("reference_source"):
        sections.append(f"\nPaper values: {suite['reference_source']}.\n")
    sessions = data.sessions
    if sessions:
        try:
            total = sum(s["wall_seconds"] for s in sessions)
            iterations = sum(s["robot_iterations"] for s in sessions)
            where = ", ".join(f"{s['backend']} x{s['workers']}" for s in sessions)
            sections.append(
                f"\nWall time: {total:.1f} s over {len(sessions)} session(s) ({where}), "
                f"{iterations} robot-iterations, {iterations / max(total, 1e-9):.0f} "
                "robot-iterations per second.\n" + _cpu_text(sessions)
            )
        except (KeyError, TypeError):
            sections.append("\nWall time: sessions.jsonl is unreadable.\n")
    return sections


def _cpu_text(sessions: list[dict]) -> str:
    """The sessions' CPU time, when their lines hold it (older lines have no CPU time)."""
    if not any("cpu_seconds" in s for s in sessions):
        return ""
    cpu = sum(session_cpu_seconds(s) for s in sessions)
    cut = cut_off(sessions)
    text = f"CPU time: {cpu:.1f} s ({cpu / 3600:.3f} CPU-hours, this process and its workers)"
    if cut:
        text += f"; {cut} session(s) cut off by a kill, counted to their last batch"
    return text + ".\n"


def _speed(runs: list[RunData]) -> str:
    if not runs:
        return ""
    robot_iterations = sum(r.iterations for r in runs)
    batch_walls = {}
    for r in runs:
        batch_walls.setdefault(r.summary.get("batch_id", id(r)), r.summary.get("wall_seconds", 0))
    total = sum(batch_walls.values())
    return (
        f"\nSpeed: {robot_iterations} robot-iterations in {len(batch_walls)} batches "
        f"totalling {total:.1f} s of worker wall time "
        f"({robot_iterations / max(total, 1e-9):.0f} robot-iterations per worker-second).\n"
    )


def render_suite(
    data: SuiteData, tables: list[WorldTables], dest: Path, example_run: int = 0
) -> ReportFiles:
    """The render step: report.md, table.csv, comparisons.csv and figures/ into ``dest``.

    report.md: the suite's header, per world its tables, diagnostics and figures, then the
    provenance and the runs that are missing or skipped.
    """
    dest = Path(dest)
    figure_dir = dest / "figures"
    files = ReportFiles(
        missing=list(data.missing), skipped=list(data.skipped), failed=dict(data.failed)
    )
    sections = _header(data)
    region_rows, region_counts = [], {}
    for world in tables:
        sections += _world_tables(data, world)
        # Orbits, regions and the brain state: antnav.report.diagnostics.
        diagnostics = world_diagnostics(data, world.label, figure_dir)
        sections.append(diagnostics.markdown)
        files.figures += diagnostics.figures
        region_rows += diagnostics.regions
        region_counts |= diagnostics.run_regions
        for text, paths in (
            _mean_curves(data, world.label, figure_dir),
            _example_runs(data, world.label, figure_dir, example_run),
        ):
            sections += text
            files.figures += paths
    sections += _footer(data, files)
    files.markdown = dest / "report.md"
    atomic_write_text(files.markdown, "".join(sections))
    files.csv = _write_csv(data, tables, region_rows, dest, region_counts)
    return files


def _world_tables(data: SuiteData, world: WorldTables) -> list[str]:
    """A world's section of report.md up to its diagnostics: the Table I / II rows, the
    comparisons, the levelling-off rows, the paper's notes and the speed."""
    suite, label = data.suite, world.label
    sections = [f"\n## World `{label}`\n\n", markdown_table(world.rows)]
    if world.comparisons:
        sections.append("\n" + markdown_comparisons(world.comparisons))
    if world.pairs:
        sections.append(
            "\nEvery pair of systems, seed-paired (same seed and start): the first-listed over "
            "the other, the ratio of mean collisions with its paired bootstrap 95% CI, the "
            "Hodges–Lehmann fold exp(median log((first + 1) / (second + 1))) with its 95% CI, "
            "the pairs where the second collides less, the Wilcoxon signed-rank p and Holm's "
            "across the pairs.\n\n" + markdown_pairs(world.pairs)
        )
    sections.append("\n" + markdown_levelling(world.levels))
    reference = suite.get("reference", {}).get(label, {})
    for system in suite["systems"]:
        note = reference.get(system, {}).get("note")
        if note:
            sections.append(f"\nPaper, {system}: {note}\n")
    sections.append(_speed([r for s in suite["systems"] for r in data.of(label, s)]))
    return sections


def _mean_curves(data: SuiteData, label: str, figure_dir: Path) -> tuple[list[str], list[Path]]:
    """The figure of a world's per-suite mean cumulative collisions and captures per system
    (none when no system has a usable run): its markdown and its path."""
    suite = data.suite
    grid = np.linspace(0, suite["iterations"], CURVE_POINTS).round().astype(np.int64)
    curves = {}
    for system in suite["systems"]:
        runs = data.of(label, system)
        if runs:
            curves[system] = {
                kind: np.stack([figures.cumulative(r.events, kind, grid) for r in runs])
                for kind in ("collision", "capture")
            }
    if not curves:
        return [], []
    path = figure_dir / f"{label}_mean_curves.png"
    title = f"{suite['name']}: {label} world"
    figure = figures.suite_curves_figure(path, curves, grid, title=title)
    return [f"\n![mean curves](figures/{path.name})\n"], [figure]


def _example_runs(
    data: SuiteData, label: str, figure_dir: Path, example_run: int
) -> tuple[list[str], list[Path]]:
    """The trajectory and learning figures of run ``example_run`` of each system in a world
    (the paper's "randomly chosen" run), or why there are none: markdown and paths."""
    suite = data.suite
    drawing = data.worlds.get(label, {})
    sections, paths = [], []
    for system in suite["systems"]:
        run = next((r for r in data.of(label, system) if r.index == example_run), None)
        if run is None:
            sections.append(
                f"\nExample run {example_run} of {system}: no usable results "
                "(missing, failed or skipped, below).\n"
            )
            continue
        if not drawing:
            sections.append(f"\nNo {label}/{WORLD_JSON}: no trajectory figure.\n")
            continue
        title = f"{suite['name']}: {system}, run {example_run} (seed {run.seed}, start {run.start})"
        stem = f"{label}_{system}_run{example_run:03d}"
        trajectory = trajectory_figure(
            figure_dir / f"{stem}_trajectory.png", drawing, run.poses(), run.events, title
        )
        learning = figures.learning_figure(
            figure_dir / f"{stem}_learning.png",
            run.events,
            run.iterations,
            title,
            brain=run.summary.get("controller") is None,
        )
        paths += [trajectory, learning]
        sections.append(
            f"\n![{system} trajectory](figures/{trajectory.name}) "
            f"![{system} learning](figures/{learning.name})\n"
        )
    return sections, paths


def _footer(data: SuiteData, files: ReportFiles) -> list[str]:
    """The end of report.md: where the runs were computed, the missing, failed (with the
    first line of their error, failures.txt) and skipped runs."""
    suite = data.suite
    runs = [
        r for label in suite["world_labels"] for s in suite["systems"] for r in data.of(label, s)
    ]
    sections = [provenance.markdown([r.summary.get("provenance") for r in runs])]
    if files.missing:
        sections.append(
            f"\nMissing runs ({len(files.missing)}): " + ", ".join(files.missing) + "\n"
        )
    if files.failed:
        sections.append(f"\nFailed runs ({len(files.failed)}), errors in failures.txt:\n\n")
        sections += [
            f"- {relpath}: {(error.splitlines() or ['(no message)'])[0]}\n"
            for relpath, error in sorted(files.failed.items())
        ]
    if files.skipped:
        sections.append(f"\nSkipped runs ({len(files.skipped)}), their files are unusable:\n\n")
        sections += [f"- {s.relpath}: {s}\n" for s in files.skipped]
    return sections


def _write_csv(
    data: SuiteData, tables: list[WorldTables], region_rows, dest: Path, region_counts=None
) -> list[Path]:
    """table.csv (the rows, then the levelling-off rows), comparisons.csv, pairs.csv,
    orbits.csv, when a world has regions regions.csv, and the per-run data every one of
    them is computed from (runs.csv with suite_meta.json, :mod:`antnav.report.runs_table`)
    into ``dest``; their paths. ``region_counts``: the runs' region counts the diagnostics
    computed, (world, system, run index) -> :func:`run_regions`, so runs.csv reads no pose
    again."""
    from antnav.report.runs_table import write_runs_folder

    texts = tables_csv(tables)
    table_path, comparison_path = dest / "table.csv", dest / "comparisons.csv"
    atomic_write_text(table_path, texts["table.csv"])
    atomic_write_text(comparison_path, texts["comparisons.csv"])
    pairs_path = dest / "pairs.csv"
    atomic_write_text(pairs_path, texts["pairs.csv"])
    orbit_path = dest / "orbits.csv"
    atomic_write_text(orbit_path, orbits_csv(data))
    written = [table_path, comparison_path, pairs_path, orbit_path]
    if region_rows:
        region_path = dest / "regions.csv"
        atomic_write_text(region_path, regions_csv(region_rows))
        written.append(region_path)
    return written + write_runs_folder(data, dest, region_counts)


def check_example_run(data: SuiteData, example_run: int) -> None:
    """ReportError when ``example_run`` is not a run index of the suite."""
    runs = data.suite["runs"]
    if not 0 <= example_run < runs:
        raise ReportError(
            f"example run {example_run} is not a run of suite {data.name!r} "
            f"({data.path}: runs 0…{runs - 1})"
        )


def suite_report(out_dir: Path, example_run: int = 0, dest: Path | None = None) -> ReportFiles:
    """Table I / II layout (markdown and CSV) and the figures of a suite's saved results:
    collect, compute, render into ``dest`` (default ``out_dir``).

    example_run: the run (index per system) whose trajectory and learning evolution are
    drawn, like the paper's "randomly chosen" run; ReportError when the suite has no such run.
    """
    data = collect_suite(out_dir)
    check_example_run(data, example_run)
    return render_suite(data, compute_suite(data), dest or out_dir, example_run)


def _check_writable(folders: list[Path]) -> None:
    """ReportError naming the first of ``folders`` that cannot be written (a read-only
    folder), before any report is written."""
    from antnav.runs.outdir import OutputDirError, check_out_dir

    for folder in folders:
        try:
            check_out_dir(folder, flag="report into")
        except OutputDirError as error:
            raise ReportError(str(error)) from None


def report_many(
    directories: list[Path], out: Path | None = None, example_run: int = 0
) -> list[ReportFiles]:
    """The report of each directory (a suite's or a run's) and the paper's claims over all
    the suites among them (claims.md, claims.csv; MODEL §10, docs/CLAIMS.md); when the
    suites span several drives or world configs, also physics.md / physics.csv (MODEL R26).

    Without ``out``: each report goes into its directory and the claims into the first
    suite's. With ``out``: nothing is written into the directories; directory D's report
    goes into out/<D's name>/ and the claims into out/. Every directory is read and checked
    before anything is written (ReportError: exit code 2 at the CLI).
    """
    from antnav.claims.condition import wants_physics_table
    from antnav.claims.measure import compute_claims
    from antnav.claims.physics import drives_overlaid, write_physics
    from antnav.claims.table import write_claims
    from antnav.report.drive_figure import write_drives_figure

    directories = [Path(d) for d in directories]
    if not directories:
        raise ReportError("no directory given")
    for given, path in [("", d) for d in directories] + ([("--out ", out)] if out else []):
        too_long = name_too_long(path)
        if too_long is not None:
            raise ReportError(f"{given}{shown_path(str(path))}: too long, {too_long}")
    if out is not None:
        out = Path(out)
        if out.exists() and not out.is_dir():
            raise ReportError(f"{out}: exists and is not a directory")
        kind = folder_kind(out)
        if kind is not None and kind != SUITE_JSON:
            # a study's or a run's own folder: the report's files would mix with its state
            raise ReportError(
                f"--out {out}: holds {kind}, {FOLDER_KINDS[kind]}, not a place for reports; "
                "choose another --out"
            )
        names = [d.resolve().name for d in directories]
        twice = sorted({n for n in names if names.count(n) > 1})
        if twice:
            raise ReportError(
                f"two directories have the same name {twice[0]!r}: with --out, each report "
                "goes into OUT/<name>/; give them different names"
            )
    collected: list[SuiteData | None] = []
    for directory in directories:
        if (directory / SUITE_JSON).is_file():
            # with --out, not even the runs' endings cache is written into the directory
            data = collect_suite(directory, keep_endings=out is None)
            check_example_run(data, example_run)
            collected.append(data)
        elif (directory / SUMMARY).is_file():
            collected.append(None)
        else:
            raise ReportError(
                f"{directory}: no {SUITE_JSON} (a suite's results) nor {SUMMARY} (a run's) here"
            )
    _check_writable(directories if out is None else [out])
    results = []
    for directory, data in zip(directories, collected, strict=True):
        dest = directory if out is None else out / directory.resolve().name
        if data is None:
            results.append(report(directory, dest=dest))
        else:
            results.append(render_suite(data, compute_suite(data), dest, example_run))
    suites = [d for d in collected if d is not None]
    if suites:
        claims_dir = out if out is not None else suites[0].path
        written = write_claims(compute_claims(suites), suites, claims_dir)
        if wants_physics_table(suites):
            # suites of several drives / conditions: the physics-validation table (R26)
            written += write_physics(suites, claims_dir)
            overlaid = drives_overlaid(suites)
            if overlaid is not None:
                written += write_drives_figure(*overlaid, claims_dir)
        results[collected.index(suites[0])].claims = written
    return results
