"""scripts/status_table.py: the README's status table is read from claims.csv files, cell by
cell, kinematic suites only; a missing file is an error naming it."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

from scripts import status_table

FIELDS = ["claim", "suite", "systems", "measure", "statistic", "ci_low", "ci_high", "verdict"]


def _claims(folder: Path, rows: list[dict]) -> Path:
    folder.mkdir(parents=True)
    with (folder / "claims.csv").open("w", newline="") as stream:
        writer = csv.DictWriter(stream, FIELDS, extrasaction="ignore")
        writer.writeheader()
        writer.writerows({k: "" for k in FIELDS} | row for row in rows)
    return folder


RATIO = {"claim": "C4", "systems": "system1 / system2", "measure": "collisions: ratio of means"}


def test_cells_come_from_the_kinematic_rows_with_their_intervals(tmp_path):
    table = status_table.table
    a = _claims(
        tmp_path / "a",
        [
            RATIO | dict(suite="table2_dynamic", statistic="9.0", verdict="reproduced"),
            RATIO | dict(suite="table2", statistic="0.55781", ci_low="0.4123", ci_high="0.7478",
                         verdict="reversed"),
        ],
    )  # fmt: skip
    b = _claims(tmp_path / "b", [RATIO | dict(suite="table2_joint", statistic="6.0", verdict="x")])
    text = table([("before", a), ("after", b)])
    line = next(row for row in text.splitlines() if row.startswith("| C4 Table II collisions"))
    # three significant digits, the interval, the verdict; the dynamic row (9.0) not shown
    assert line == "| C4 Table II collisions S1 / S2 | 0.558 [0.412, 0.748] reversed | 6 x | 6.27 |"
    header, rule = text.splitlines()[:2]
    assert header == "| claim | before | after | paper |" and rule == "|---|---|---|---|"
    # a row the folder does not have is "–", and only found rows are counted
    c1 = next(row for row in text.splitlines() if row.startswith("| C1 System 0 ends"))
    assert c1.split(" | ")[1:3] == ["–", "–"]
    assert text.splitlines()[-2] == "| verdicts of the tested rows | 1 reversed | 1 x | |"
    assert text.splitlines()[-1] == "| fitted rows (not counted) | 0 | 0 | |"


def test_fitted_and_predicted_cells_are_marked_and_fitted_ones_not_counted(tmp_path):
    module = status_table
    s1 = {"claim": "C4", "systems": "system1", "measure": "collisions per run (mean)"}
    s2 = {"claim": "C4", "systems": "system2", "measure": "collisions per run (mean)"}
    folder = _claims(
        tmp_path / "j",
        [
            RATIO | dict(suite="t2", statistic="1.24", verdict="excluded"),
            s1 | dict(suite="t2", statistic="549", verdict="reproduced"),
            s2 | dict(suite="t2", statistic="441", verdict="excluded"),
        ],
    )
    (folder / "cells.toml").write_text(
        'fitted = ["C4 Table II S1 collisions per run"]\n'
        'predicted = ["C4 Table II S2 collisions per run"]\n'
    )
    lines = module.table([("joint", folder)]).splitlines()
    row = {line.split(" | ")[0][2:]: line.split(" | ")[1] for line in lines[2:]}
    # a fitted "reproduced" is not bold: it is what the fit aimed at
    assert row["C4 Table II S1 collisions per run"] == "549 reproduced *(fitted)*"
    assert row["C4 Table II S2 collisions per run"] == "441 excluded *(predicted)*"
    assert row["C4 Table II collisions S1 / S2"] == "1.24 excluded"  # held out: no mark
    assert lines[-2] == "| verdicts of the tested rows | 2 excluded | |"
    assert lines[-1] == "| fitted rows (not counted) | 1 | |"
    (folder / "cells.toml").write_text('fitted = ["C9 no such row"]\n')
    with pytest.raises(SystemExit, match=r"j/cells.toml: fitted: 'C9 no such row' is not a row"):
        module.table([("joint", folder)])


def test_a_missing_claims_file_is_named(tmp_path, capsys):
    module = status_table
    with pytest.raises(SystemExit, match=r"nowhere/claims.csv: no such file"):
        module.main([f"x={tmp_path / 'nowhere'}"])
    with pytest.raises(SystemExit) as bad:
        module.main(["no-equals-sign"])
    assert bad.value.code == 2 and "expected NAME=FOLDER" in capsys.readouterr().err
