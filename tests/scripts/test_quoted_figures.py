"""scripts/quoted_figures.py: the docs' quoted figures from runs.csv rows, checked by hand."""

from __future__ import annotations

import csv

from scripts import quoted_figures

COLUMNS = ["system", "run", "seed", "start", "collisions", "captures", "monotonies", "orbit",
           "orbit_onset", "orbit_period", "orbit_collisions"]  # fmt: skip


def _write(path, rows):
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as stream:
        writer = csv.DictWriter(stream, COLUMNS)
        writer.writeheader()
        writer.writerows(rows)


def _run(system, i, collisions, captures=0, monotonies=0, onset=None, held=0):
    return {
        "system": system, "run": i, "seed": 100 + i, "start": i % 3, "collisions": collisions,
        "captures": captures, "monotonies": monotonies, "orbit": "1" if onset else "0",
        "orbit_onset": onset or "", "orbit_period": 4.0 if onset else "",
        "orbit_collisions": held if onset else "",
    }  # fmt: skip


def test_table2_figures_by_hand(tmp_path):
    rows = [
        _run("system1", 0, 10),
        _run("system1", 1, 30, onset=140_000, held=20),
        _run("system1", 2, 50, onset=20_000, held=40),
        _run("system2", 0, 20),
        _run("system2", 1, 10),
        _run("system2", 2, 50),
    ]
    lines = quoted_figures.table2_lines(rows, "x")
    assert lines[0] == "- collisions per run, medians: System 1 30, System 2 20 (x)"
    # pairs: 20 > 10, 10 < 30, 50 = 50
    assert lines[1].startswith(
        "- pairs where System 2 collides less than System 1: 1 of 3 (more: 1, ties: 1)"
    )
    # System 1's orbits hold (20 + 40) of its 90 collisions
    assert (
        "system1: 2 of 3 runs end in a collision orbit, holding 67% of its collisions" in lines[2]
    )
    assert (
        "after iteration 127 000: 1 of 2; before 50 000: 1 (1 of them System 1's), "
        "holding 40 of the 60" in lines[4]
    )
    assert (
        "seed 102, period 4 from iteration 20000, 40 collisions in the orbit, 50 in the run"
        in lines[5]
    )
    assert lines[6] == "- orbit-free pairs: 1, collisions ratio of means S1 / S2 0.5 (x)"


def test_two_kinds_of_run_by_hand(tmp_path):
    rows = [_run("system1", i, 5, captures=c, monotonies=m) for i, (c, m) in
            enumerate([(2, 20), (3, 18), (200, 3), (190, 4)])]  # fmt: skip
    (line,) = quoted_figures.table1_lines(rows, "x")
    assert line == (
        "- system1: 2 of 4 runs capture fewer than 10 targets (median 2.5 captures, median 19 "
        "monotony events); the other 2 capture 195 on average (median 3.5 monotony events) (x)"
    )


def test_a_missing_file_is_said(tmp_path, capsys):
    assert quoted_figures.main([str(tmp_path)]) == 0
    assert "not computed: " in capsys.readouterr().out


def test_the_committed_quoted_figures_follow_from_the_committed_runs(capsys):
    from scripts import ROOT

    assert quoted_figures.main([str(ROOT / "results/joint")]) == 0
    text = capsys.readouterr().out.replace(str(ROOT) + "/", "")
    assert text == (ROOT / "results/joint/quoted.md").read_text()
