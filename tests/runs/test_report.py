"""Levelling-off statistics of the report, by hand (MODEL §10)."""

from __future__ import annotations

import math

from antnav.runs.report import levelling_off, levelling_row, markdown_levelling
from antnav.runs.results import read_events, write_run


def saved(tmp_path, make_result, events, name):
    write_run(tmp_path / name, make_result(events, iterations=9))
    return read_events(tmp_path / name / "events.csv")


def test_collisions_in_the_last_third_and_after_the_last_monotony(
    tmp_path, make_result, fake_event
):
    E = fake_event
    events = [
        E(2, "collision", 0, 0, "w"),
        E(3, "monotony", 0, 0, ""),
        E(4, "monotony", 0, 0, ""),
        E(5, "collision", 0, 0, "w"),
        E(6, "collision", 0, 0, "w"),
        E(7, "capture", 0, 0, "t"),
        E(8, "collision", 0, 0, "w"),
    ]
    # N = 9: the last third is iterations 6, 7, 8; the last monotony event is at 4
    assert levelling_off(saved(tmp_path, make_result, events, "a"), 9) == {
        "collisions_last_third": 2.0,
        "collisions_after_last_monotony": 3.0,
    }
    quiet = levelling_off(saved(tmp_path, make_result, events[:1], "b"), 9)
    assert quiet["collisions_last_third"] == 0.0
    assert math.isnan(quiet["collisions_after_last_monotony"])


def test_runs_without_a_monotony_event_are_left_out(tmp_path, make_result, fake_event):
    E = fake_event
    with_one = [E(1, "monotony", 0, 0, ""), E(7, "collision", 0, 0, "w")]
    without = [E(7, "collision", 0, 0, "w"), E(8, "collision", 0, 0, "w")]
    tables = {
        0: saved(tmp_path, make_result, with_one, "a"),
        1: saved(tmp_path, make_result, without, "b"),
    }
    row = levelling_row("empty", "system1", 2, tables, 9)
    assert row.stats["collisions_last_third"].mean == 1.5  # (1 + 2) / 2
    after = row.stats["collisions_after_last_monotony"]
    assert after.n == 1 and after.mean == 1.0
    assert "| system1 | 1.5 ± 0.7 [" in markdown_levelling([row])
    assert "(1) |" in markdown_levelling([row])
