"""runs.csv: one row per run of a suite, the per-run data every aggregate is computed from.

A reader can check a claims row, a table cell or a quoted median from these rows alone
(docs/REPRODUCTION.md): the counts, how the run ends (the orbit rule, docs/CLAIMS.md) and
where its collisions happened (antnav/report/regions.py). With suite_meta.json beside it
(the suite.json keys the claims and tables read), runs.csv is enough to compute the suite's
claims rows, table.csv and comparisons.csv again (:func:`derive_from_runs`): they are
computed from the same per-run records (antnav.claims.records) either way.

Columns: the records' (antnav.claims.records.RECORD_COLUMNS: world (the suite's label),
system, run (index), seed, start, iterations, collisions, captures, monotonies; orbit (0/1;
empty for a run too short to judge), orbit_onset, orbit_period (iterations),
orbit_collisions; C1's and C1b's cycle verdict, reason and period (System 0's runs);
last_monotony and the collisions, captures and R² after it (C2); last_collision and
levels_off (C5, at 80 000 iterations); collisions_last_third); then one
``collisions: REGION`` column per region of a family world; then, when the run has a
brain_state.npz, the medians of φ and Θ over its samples and the fraction of samples with
the RR saturated.
"""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

import numpy as np

from antnav.claims.records import (
    RECORD_COLUMNS,
    RUNS_CSV,
    SUITE_META,
    SuiteRecords,
    as_records,
    read_runs_folder,
    record_row,
)
from antnav.report.diagnostics import SATURATED
from antnav.report.region_report import run_regions
from antnav.report.regions import regions_of
from antnav.runs.brain_state import read_brain_state
from antnav.runs.collect import RunData, SuiteData
from antnav.runs.results import atomic_write_text

__all__ = [
    "BASE_COLUMNS",
    "derive_from_runs",
    "run_rows",
    "runs_csv",
    "write_runs_folder",
]

BASE_COLUMNS = RECORD_COLUMNS
BRAIN_COLUMNS = ("median_phi", "median_theta", "rr_saturated")


def _row(run: RunData, record, regions, known: dict | None) -> dict:
    row = record_row(record)
    if regions is not None:
        counts = (known or run_regions(regions, run.events, run.poses()))["collisions"]
        for name, count in zip(regions.names, counts, strict=True):
            row[f"collisions: {name}"] = int(count)
    try:
        state = read_brain_state(run.path)
    except ValueError:
        state = None
    if state is not None and len(state["iteration"]):
        row["median_phi"] = float(np.median(state["phi"]))
        row["median_theta"] = float(np.median(state["theta"]))
        row["rr_saturated"] = float(np.mean(state["rr_max"] >= SATURATED))
    return row


def run_rows(data: SuiteData, region_counts: dict | None = None) -> list[dict]:
    """One row per finished run of ``data``, world by world, system by system, by index.
    ``region_counts``: (world, system, run index) -> the run's
    :func:`~antnav.report.region_report.run_regions`, when already computed."""
    region_counts = region_counts or {}
    records = as_records(data)
    rows = []
    for label in data.suite["world_labels"]:
        drawing = data.worlds.get(label) or {}
        name = drawing.get("name")
        regions = regions_of(name, drawing.get("params")) if name else None
        for system in data.suite["systems"]:
            runs, kept = data.of(label, system), records.of(label, system)
            rows += [
                _row(run, record, regions, region_counts.get((label, system, run.index)))
                for run, record in zip(runs, kept, strict=True)
            ]
    return rows


def runs_csv(rows: list[dict], leading: tuple[str, ...] = ()) -> str:
    """The rows as CSV: ``leading`` (columns a caller adds, e.g. an arm), :data:`BASE_COLUMNS`,
    the region columns in the order met, then the brain-state columns when any row has them
    (empty where a row lacks a column)."""
    columns = [*leading, *BASE_COLUMNS]
    for row in rows:
        columns += [k for k in row if k.startswith("collisions: ") and k not in columns]
    if any("median_phi" in row for row in rows):
        columns += BRAIN_COLUMNS
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=columns, restval="", lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: _text(v) for k, v in row.items()})
    return buffer.getvalue()


def _text(value) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return "" if value != value else repr(value)  # nan: an empty cell
    return str(value)


def write_runs_folder(data: SuiteData, dest: Path, region_counts: dict | None = None) -> list[Path]:
    """runs.csv and suite_meta.json of a collected suite into ``dest`` (created): the files
    :func:`derive_from_runs` computes the suite's rows from; their paths (``region_counts``:
    as :func:`run_rows` takes them)."""
    dest = Path(dest)
    dest.mkdir(parents=True, exist_ok=True)
    records = as_records(data)
    meta = dest / SUITE_META
    atomic_write_text(meta, json.dumps(records.suite, indent=2, ensure_ascii=False) + "\n")
    runs = dest / RUNS_CSV
    atomic_write_text(runs, runs_csv(run_rows(data, region_counts)))
    return [runs, meta]


def derive_from_runs(folders: list[Path]) -> dict:
    """The rows of suites computed again from their runs.csv and suite_meta.json: for each
    folder its table.csv and comparisons.csv text, and the claims over all of them
    (claims.csv text): {folder: {"table.csv": ..., "comparisons.csv": ...}, "claims.csv":
    ...}. RunsFolderError naming the file when one cannot be read."""
    from antnav.claims.measure import compute_claims
    from antnav.claims.table import claims_csv

    suites = [read_runs_folder(f) for f in folders]
    derived: dict = {f: suite_tables(s) for f, s in zip(folders, suites, strict=True)}
    derived["claims.csv"] = claims_csv(compute_claims(suites))
    return derived


def suite_tables(suite: SuiteData | SuiteRecords) -> dict[str, str]:
    """table.csv and comparisons.csv of a suite, as ``antnav report`` writes them."""
    from antnav.report.compute import compute_suite, tables_csv

    return tables_csv(compute_suite(suite))


def _text_of(path: Path) -> str | None:
    return path.read_text() if path.is_file() else None


def write_claims_from_runs(folders: list[Path], out: Path) -> list[Path]:
    """claims.md and claims.csv over the suites whose runs.csv and suite_meta.json are in
    ``folders``, into ``out``; their paths."""
    from antnav.claims.measure import compute_claims
    from antnav.claims.table import write_claims

    suites = [read_runs_folder(f) for f in folders]
    return write_claims(compute_claims(suites), suites, out)


def main(argv: list[str] | None = None) -> int:
    """``python -m antnav.report.runs_table SUITE_OUT DEST [--check]``: write runs.csv and
    suite_meta.json of the suite output folder SUITE_OUT into DEST; with ``--check``, also
    compute table.csv and comparisons.csv again from them and compare each with DEST's
    (exit 1 naming the file that differs). ``python -m antnav.report.runs_table --claims OUT
    FOLDER ...``: claims.md and claims.csv over the folders' runs.csv files into OUT. Bad
    input: exit 2 with the file named."""
    import sys

    from antnav.claims.records import RunsFolderError
    from antnav.runs.collect import ReportError, collect_suite

    args = sys.argv[1:] if argv is None else list(argv)
    if args[:1] == ["--claims"] and len(args) >= 3:
        try:
            written = write_claims_from_runs([Path(a) for a in args[2:]], Path(args[1]))
        except RunsFolderError as error:
            print(f"error: {error}", file=sys.stderr)
            return 2
        print("wrote " + ", ".join(str(p) for p in written))
        return 0
    check = "--check" in args
    args = [a for a in args if a != "--check"]
    if len(args) != 2:
        print(
            "usage: python -m antnav.report.runs_table SUITE_OUT DEST [--check]\n"
            "       python -m antnav.report.runs_table --claims OUT FOLDER ...",
            file=sys.stderr,
        )
        return 2
    source, dest = Path(args[0]), Path(args[1])
    try:
        data = collect_suite(source)
        if data.missing or data.skipped:
            problem = f"{len(data.missing)} planned runs missing, {len(data.skipped)} skipped"
            print(f"error: {source}: {problem}: runs.csv would not hold the suite", file=sys.stderr)
            return 2
        written = write_runs_folder(data, dest)
        print("wrote " + ", ".join(str(p) for p in written))
        if not check:
            return 0
        derived = derive_from_runs([dest])[dest]
    except (ReportError, RunsFolderError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    # pairs.csv is new (issue 34): the committed folders have table.csv and comparisons.csv
    checked = ("table.csv", "comparisons.csv")
    differs = [n for n in checked if _text_of(dest / n) != derived[n]]
    for name in differs:
        print(f"{dest / name}: differs from the rows computed from runs.csv", file=sys.stderr)
    if not differs:
        print(f"{dest}: table.csv and comparisons.csv equal the rows computed from runs.csv")
    return 1 if differs else 0


if __name__ == "__main__":
    raise SystemExit(main())
