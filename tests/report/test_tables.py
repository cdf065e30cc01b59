"""Table I / II layout: our statistics beside the paper's values, ratios, tests."""

from __future__ import annotations

import csv
import io

import pytest

from antnav.claims.statistics import compare, describe
from antnav.report.tables import (
    Comparison,
    Row,
    comparisons_csv,
    markdown_comparisons,
    markdown_table,
    paper_ratio,
    table_csv,
)

PAPER = {
    "system1": {"collisions": 445, "captures": 317, "runs": 22},
    "system2": {"collisions": 71, "captures": 384, "runs": 18},
}


def rows():
    data = {
        "system1": {"collisions": [10, 12, 14], "captures": [1, 2, 3], "monotonies": [4, 4, 4]},
        "system2": {"collisions": [2, 3, 4], "captures": [5, 6, 7], "monotonies": [6, 7, 8]},
    }
    return [
        Row("risky", s, 3, {m: describe(v) for m, v in data[s].items()}, PAPER[s]) for s in data
    ]


def cells(markdown: str) -> list[list[str]]:
    lines = [line for line in markdown.splitlines() if line.startswith("|")]
    return [[c.strip() for c in line.strip("|").split("|")] for line in lines[2:]]


def test_markdown_table_puts_the_paper_beside_ours():
    table = cells(markdown_table(rows()))
    system1 = table[0]
    assert system1[0] == "system1" and system1[1] == "3 (22)"
    assert system1[2].startswith("12.0 ± 2.0 [")  # mean 12, sd 2 of (10, 12, 14)
    assert system1[3] == "445"
    assert system1[6] == "4.0 ± 0.0 [4.0, 4.0]" and system1[7] == "–"  # no paper value


def test_paper_ratio_is_the_papers_527_percent():
    assert paper_ratio(PAPER["system1"], PAPER["system2"], "collisions") == pytest.approx(445 / 71)
    assert paper_ratio(PAPER["system1"], PAPER["system2"], "monotonies") is None


def test_comparison_table_and_csv():
    comparison = Comparison(
        "risky", "collisions", "system1", "system2", compare([10, 12, 14], [2, 3, 4]), 445 / 71
    )
    line = cells(markdown_comparisons([comparison]))[0]
    assert line[:4] == ["collisions", "system1 / system2", "4.00", "6.27"]  # 12 / 3
    assert line[4] == "9.0"  # every system1 run above every system2 run: U = 3 · 3
    parsed = list(csv.DictReader(io.StringIO(comparisons_csv([comparison]))))
    assert float(parsed[0]["ratio"]) == 4.0 and float(parsed[0]["mannwhitney_u"]) == 9.0


def test_table_csv_is_long_format_with_paper_values():
    parsed = list(csv.DictReader(io.StringIO(table_csv(rows()))))
    assert len(parsed) == 6  # 2 systems x 3 metrics
    first = parsed[0]
    assert (first["world"], first["system"], first["metric"]) == ("risky", "system1", "collisions")
    assert float(first["mean"]) == 12.0 and float(first["sd"]) == 2.0
    assert first["paper_mean"] == "445" and first["paper_runs"] == "22"
    monotony = next(r for r in parsed if r["metric"] == "monotonies")
    assert monotony["paper_mean"] == ""
