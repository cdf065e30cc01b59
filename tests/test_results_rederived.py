"""The committed results re-derived from their per-run files (issue 32): every results/
suite folder holding runs.csv gives its committed table.csv, comparisons.csv and its
column's claims.csv again, and the README's status table follows from them."""

from __future__ import annotations

import csv
import io
import shutil
from pathlib import Path

import pytest

from antnav.report.runs_table import derive_from_runs
from scripts import ROOT, status_table

RESULTS = ROOT / "results"
#: The status table's columns (README), in order: name -> folder.
COLUMNS = {
    "defaults": "defaults",
    "calibrated": "calibrated",
    "searched": "searched",
    "joint": "joint",
    "joint2b": "joint/2b",
}


def _suites(column: Path) -> list[Path]:
    return sorted(p.parent for p in column.glob("*/runs.csv"))


def _complete(column: Path) -> bool:
    """Every suite folder of the column holds its per-run files."""
    folders = [p for p in column.iterdir() if (p / "table.csv").is_file()]
    return bool(folders) and all((p / "runs.csv").is_file() for p in folders)


REDERIVED = [name for name, folder in COLUMNS.items() if _complete(RESULTS / folder)]


def test_the_joint_columns_have_their_per_run_files():
    # the columns the verdict on Table II rests on; the others follow as they are re-run
    assert {"joint", "joint2b"} <= set(REDERIVED)


@pytest.mark.parametrize("name", REDERIVED)
def test_tables_and_claims_from_runs_csv_equal_the_committed_ones(name):
    column = RESULTS / COLUMNS[name]
    folders = _suites(column)
    derived = derive_from_runs(folders)
    for folder in folders:
        for file in ("table.csv", "comparisons.csv"):
            assert derived[folder][file] == (folder / file).read_text(), folder / file
    committed = list(csv.DictReader((column / "claims.csv").open()))
    ours = {_key(r): r for r in csv.DictReader(io.StringIO(derived["claims.csv"]))}
    for row in committed:
        # Rows added by rules written after a folder's claims were (C1b, the orbit rows)
        # are not in its committed claims.csv; every row that is must come out the same,
        # the Hodges-Lehmann columns filled where a re-render left them empty.
        again = ours[_key(row)]
        for field, value in row.items():
            if value or field not in HODGES_LEHMANN:
                assert again[field] == value, (column, _key(row), field)


HODGES_LEHMANN = ("fold", "fold_ci_low", "fold_ci_high", "pairs_second_lower")


def _key(row: dict) -> tuple:
    return (row["claim"], row["suite"], row["world"], row["systems"], row["measure"])


@pytest.mark.slow
def test_the_readme_status_table_follows_from_the_runs(tmp_path):
    module = status_table
    columns = []
    for name, folder in COLUMNS.items():
        source = RESULTS / folder
        if name in REDERIVED:
            # claims.csv computed again from runs.csv, beside the column's cells.toml
            target = tmp_path / name
            target.mkdir()
            derived = derive_from_runs(_suites(source))["claims.csv"]
            # the rows the column's claims.csv holds (see the test above), computed again
            kept = {_key(r) for r in csv.DictReader((source / "claims.csv").open())}
            rows = [r for r in csv.DictReader(io.StringIO(derived)) if _key(r) in kept]
            with (target / "claims.csv").open("w", newline="") as stream:
                writer = csv.DictWriter(stream, list(rows[0]))
                writer.writeheader()
                writer.writerows(rows)
            if (source / "cells.toml").is_file():
                shutil.copy(source / "cells.toml", target / "cells.toml")
            columns.append((name, target))
        else:
            columns.append((name, source))
    table = module.table(columns)
    assert table in (ROOT / "README.md").read_text()


@pytest.mark.slow
def test_the_morris_screens_indices_follow_from_its_committed_samples(tmp_path):
    """results/morris_c4: sensitivity.csv and ranking.json are what `antnav sensitivity
    --report` writes from the committed sample.json files (no run needed)."""
    import shutil

    from antnav.studies.sensitivity.run import run_sensitivity
    from antnav.studies.sensitivity.study import load_sensitivity

    committed = ROOT / "results" / "morris_c4"
    out = tmp_path / "morris"
    shutil.copytree(committed, out, ignore=shutil.ignore_patterns("*.md", "*.png", "*.csv"))
    (out / "ranking.json").unlink()
    study = load_sensitivity(ROOT / "tasks/studies/sensitivity_table2_system2.toml", check=False)
    outcome = run_sensitivity(study, out, resume=True, max_samples=0, show_progress=False)
    assert len(outcome.records) == 44 and len(outcome.base_records) == 4
    for file in ("sensitivity.csv", "ranking.json"):
        assert (out / file).read_text() == (committed / file).read_text(), file
