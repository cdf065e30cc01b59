"""runs.csv: one row per run, from the saved files alone (antnav.report.runs_table)."""

from __future__ import annotations

import csv
import io

import pytest

from antnav.claims.measure import compute_claims
from antnav.claims.table import claims_csv
from antnav.report.render import report_many
from antnav.report.runs_table import (
    BASE_COLUMNS,
    derive_from_runs,
    run_rows,
    runs_csv,
    suite_tables,
    write_runs_folder,
)
from antnav.runs.collect import collect_suite
from antnav.runs.suite import load_suite
from tests.claims.test_records import three_suites
from tests.synthetic import table_suite


def test_one_row_per_run_with_the_given_counts(tmp_path):
    out = table_suite(
        tmp_path / "t", "t", "empty", [4, 0, 7], [1, 2, 3], captures=([5, 6, 7], [0, 1, 2])
    )
    rows = list(
        csv.DictReader(io.StringIO(runs_csv(run_rows(collect_suite(out)), leading=("arm",))))
    )
    assert [(r["system"], r["run"], r["collisions"], r["captures"]) for r in rows] == [
        ("system1", "0", "4", "5"),
        ("system1", "1", "0", "6"),
        ("system1", "2", "7", "7"),
        ("system2", "0", "1", "0"),
        ("system2", "1", "2", "1"),
        ("system2", "2", "3", "2"),
    ]
    # seed i + 1 and start i mod 3, as the suite planned them
    assert [(r["seed"], r["start"]) for r in rows[:3]] == [("1", "0"), ("2", "1"), ("3", "2")]
    header = list(rows[0])
    assert header[0] == "arm" and header[1 : 1 + len(BASE_COLUMNS)] == list(BASE_COLUMNS)
    region_columns = [c for c in header if c.startswith("collisions: ")]
    assert len(region_columns) == 4  # the empty world's four regions
    for row in rows:
        # the regions partition the floor: every collision is in exactly one
        assert sum(int(row[c]) for c in region_columns) == int(row["collisions"])
        assert row["orbit"] == ""  # 200 iterations: too short for the orbit rule


def test_a_report_keeps_its_runs_csv_and_its_tables_follow_from_it(tmp_path):
    out = table_suite(tmp_path / "t", "t", "empty", [4, 0, 7], [1, 2, 3])
    report_many([out], out=tmp_path / "report")
    folder = tmp_path / "report" / "t"
    rows = list(csv.DictReader(io.StringIO((folder / "runs.csv").read_text())))
    assert [r["collisions"] for r in rows] == ["4", "0", "7", "1", "2", "3"]
    derived = derive_from_runs([folder])  # from runs.csv and suite_meta.json alone
    for name in ("table.csv", "comparisons.csv"):
        assert derived[folder][name] == (folder / name).read_text(), name
    assert derived["claims.csv"] == (tmp_path / "report" / "claims.csv").read_text()


@pytest.mark.slow
def test_rows_from_runs_csv_equal_the_rows_from_run_folders(tmp_path):
    suites = three_suites(tmp_path)
    collected = [collect_suite(f) for f in suites]
    dests = [tmp_path / "runs" / f.name for f in suites]
    for data, dest in zip(collected, dests, strict=True):
        write_runs_folder(data, dest)
    derived = derive_from_runs(dests)
    claims = claims_csv(compute_claims(collected))
    assert derived["claims.csv"] == claims
    for data, dest in zip(collected, dests, strict=True):
        assert derived[dest] == suite_tables(data)
    # the rows measure something: cycles found, C2's runs, orbits judged, C5 levelled off
    lines = claims.splitlines()
    assert any(line.startswith("C1,cyc,empty,system0,fraction of runs ending in a cycle,4,0.5,")
               for line in lines)  # fmt: skip
    assert any(line.startswith("C1b,cyc,empty,system0,") and ",4,0.5," in line for line in lines)
    assert any(line.startswith("C4,t2,risky,system2,orbits:") and ",8,0.25," in line
               for line in lines)  # fmt: skip
    assert any(line.startswith("C2,t1,empty,system1,") and ",6," in line for line in lines)


SUITE = """name = "{name}"
world = "{world}"
systems = {systems}
runs = 3
iterations = 2500
drive = "kinematic"
seed = 7
batch_size = 3
"""


@pytest.mark.slow
def test_a_real_short_suite_gives_the_same_files_from_runs_csv(tmp_path):
    from antnav.runs.schedule import run_suite

    folders = []
    for name, world, systems in (
        ("short_cycles", "empty", '["system0", "system1", "system2"]'),
        ("short_risky", "risky", '["system1", "system2"]'),
    ):
        path = tmp_path / f"{name}.toml"
        path.write_text(SUITE.format(name=name, world=world, systems=systems))
        run_suite(load_suite(path), tmp_path / name, workers=1, show_progress=False)
        folders.append(tmp_path / name)
    report_many(folders, out=tmp_path / "report")
    dests = [tmp_path / "report" / folder.name for folder in folders]  # its own runs.csv
    derived = derive_from_runs(dests)
    assert derived["claims.csv"] == (tmp_path / "report" / "claims.csv").read_text()
    for folder, dest in zip(folders, dests, strict=True):
        for name in ("table.csv", "comparisons.csv"):
            assert derived[dest][name] == (tmp_path / "report" / folder.name / name).read_text()
    rows = list(csv.DictReader(io.StringIO((dests[0] / "runs.csv").read_text())))
    assert len(rows) == 9 and {
        r["cycle_reason"] != "" for r in rows if r["system"] == "system0"
    } == {True}


def test_the_command_line_writes_runs_csv_and_checks_the_committed_tables(tmp_path, capsys):
    from antnav.report.runs_table import main

    out = table_suite(tmp_path / "t", "t", "empty", [4, 0, 7], [1, 2, 3])
    dest = tmp_path / "results" / "t"
    dest.mkdir(parents=True)
    for name, text in suite_tables(collect_suite(out)).items():
        (dest / name).write_text(text)
    assert main([str(out), str(dest), "--check"]) == 0
    assert (dest / "runs.csv").is_file() and (dest / "suite_meta.json").is_file()
    (dest / "table.csv").write_text("world\n")
    assert main([str(out), str(dest), "--check"]) == 1
    assert f"{dest / 'table.csv'}: differs" in capsys.readouterr().err
    assert main([str(tmp_path / "nowhere"), str(dest)]) == 2
    assert "suite.json: cannot read" in capsys.readouterr().err
