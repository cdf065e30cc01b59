"""Print the README's reproduction status table from committed claims.csv files.

    python -m scripts.status_table defaults=results/defaults calibrated=results/calibrated \
        searched=results/searched joint=results/joint

Each ``NAME=FOLDER`` is a column: the rows of ``FOLDER/claims.csv`` (written by `antnav
report`), each cell "ours [95% CI]" and its verdict, in the order given. Nothing is typed in
by hand: a row a folder does not have is "–", and a folder whose claims.csv is missing is an
error naming it.

``FOLDER/cells.toml`` (optional) says which of the column's cells a study fitted and which
are its predictions, by row label (:data:`ROWS`)::

    fitted = ["C3 Table I S1 collisions per run", ...]     # the study aimed at these
    predicted = ["C4 Table II S2 collisions per run", ...]  # fitted elsewhere, predicted here

A fitted cell is marked *(fitted)* and a predicted one *(predicted)*; every other cell is
held out. The last lines count each column's verdicts over its tested (held-out and
predicted) rows only, and its fitted rows apart: a fitted cell that matches the paper is
what the fit aimed at, not a test.
"""

from __future__ import annotations

import argparse
import csv
import sys
import tomllib
from pathlib import Path

#: (label, claim, systems, how the measure starts, paper): the rows shown, in order. The
#: kinematic suites only: a `_dynamic` suite's rows are the physics validation's.
ROWS = (
    ("C1 System 0 ends in a cycle", "C1", "system0", "fraction of runs ending in a cycle", "yes"),
    ("C1b ... a long cycle (period ≤ 1000)", "C1b", "system0", "fraction of runs", "yes"),
    ("C1 System 0 captures per run", "C1", "system0", "captures per run", "2"),
    ("C2 collisions stop after the last monotony event (S1)", "C2", "system1",
     "fraction of runs whose collisions stop", "stop"),
    ("C3 Table I collisions S1 / S2", "C3", "system1 / system2", "collisions: ratio", "0.86"),
    ("C3 Table I S1 collisions per run", "C3", "system1", "collisions per run", "72"),
    ("C3 Table I S1 captures per run", "C3", "system1", "captures per run", "47"),
    ("C3 Table I S1 monotony events per run", "C3", "system1", "monotonies per run", "5"),
    ("C3 Table I S2 collisions per run", "C3", "system2", "collisions per run", "84"),
    ("C4 Table II collisions S1 / S2", "C4", "system1 / system2", "collisions: ratio", "6.27"),
    ("C4 Table II S1 collisions per run", "C4", "system1", "collisions per run", "445"),
    ("C4 Table II S1 captures per run", "C4", "system1", "captures per run", "317"),
    ("C4 Table II S2 collisions per run", "C4", "system2", "collisions per run", "71"),
    ("C4 Table II S2 captures per run", "C4", "system2", "captures per run", "384"),
    ("C4 runs in a collision orbit, S1", "C4", "system1", "orbits: fraction", "–"),
    ("C4 runs in a collision orbit, S2", "C4", "system2", "orbits: fraction", "–"),
    ("C5 S2 − S1 runs without collisions after 80 000", "C5", "system2 − system1",
     "difference of the fractions", "> 0"),
)  # fmt: skip


def _number(text: str) -> str:
    return f"{float(text):.3g}" if text else "–"


def load(folder: Path) -> list[dict]:
    """The kinematic rows of ``folder/claims.csv``; SystemExit naming the file if missing."""
    path = folder / "claims.csv"
    if not path.is_file():
        raise SystemExit(f"status_table: {path}: no such file (run `antnav report` first)")
    with path.open(newline="") as stream:
        rows = list(csv.DictReader(stream))
    return [r for r in rows if not r["suite"].endswith("_dynamic") and r["suite"] != "–"]


def cell(rows: list[dict], claim: str, systems: str, measure: str) -> tuple[str, str]:
    """The cell "ours [CI] verdict" of the first row matching, and its verdict ("" if none)."""
    for row in rows:
        if (row["claim"], row["systems"]) == (claim, systems) and row["measure"].startswith(
            measure
        ):
            value = _number(row["statistic"])
            if row["ci_low"] and row["ci_high"]:
                value += f" [{_number(row['ci_low'])}, {_number(row['ci_high'])}]"
            # bold marks what the paper's claim would need; an orbit row has no verdict
            shown = {"reproduced": "**reproduced**", "descriptive": ""}.get(
                row["verdict"], row["verdict"]
            )
            return (f"{value} {shown}".strip(), row["verdict"])
    return ("–", "")


FITTED, PREDICTED = "fitted", "predicted"


def roles(folder: Path) -> dict[str, str]:
    """{row label: "fitted" | "predicted"} from ``folder/cells.toml`` ({} without one);
    SystemExit naming the file and the label for a label that is not a row of ROWS."""
    path = folder / "cells.toml"
    if not path.is_file():
        return {}
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as error:
        raise SystemExit(f"status_table: {path}: not valid TOML: {error}") from None
    labels = {row[0] for row in ROWS}
    out = {}
    for role in (FITTED, PREDICTED):
        for label in data.get(role, []):
            if label not in labels:
                raise SystemExit(f"status_table: {path}: {role}: {label!r} is not a row label")
            out[label] = role
    return out


def table(columns: list[tuple[str, Path]]) -> str:
    """The markdown table of ``columns`` (name, folder), one line per row of :data:`ROWS`."""
    loaded = [(name, load(folder)) for name, folder in columns]
    marks = {name: roles(folder) for name, folder in columns}
    head = "| claim | " + " | ".join(name for name, _ in loaded) + " | paper |"
    lines = [head, "|---" * (len(loaded) + 2) + "|"]
    counts = {name: {} for name, _ in loaded}
    fitted = dict.fromkeys(counts, 0)
    for label, claim, systems, measure, paper in ROWS:
        cells = []
        for name, rows in loaded:
            text, verdict = cell(rows, claim, systems, measure)
            role = marks[name].get(label)
            if role == FITTED and verdict:
                # a fitted cell is what the fit aimed at: shown, not bold, not counted
                text = text.replace("**", "") + " *(fitted)*"
                fitted[name] += 1
            elif verdict and verdict != "descriptive":
                counts[name][verdict] = counts[name].get(verdict, 0) + 1
                if role == PREDICTED:
                    text += " *(predicted)*"
            cells.append(text)
        lines.append(f"| {label} | " + " | ".join(cells) + f" | {paper} |")
    summary = [
        ", ".join(f"{v} {k}" for k, v in sorted(counts[name].items())) or "–" for name, _ in loaded
    ]
    lines.append("| verdicts of the tested rows | " + " | ".join(summary) + " | |")
    lines.append(
        "| fitted rows (not counted) | " + " | ".join(str(fitted[n]) for n, _ in loaded) + " | |"
    )
    return "\n".join(lines) + "\n"


#: The right panel's rows (a fraction the paper says is most, or C5's difference) and the
#: no-effect value drawn for each; every other row with a number is drawn as ours / paper.
DIRECTION_ROWS = {
    "C1 System 0 ends in a cycle": 0.5,
    "C1b ... a long cycle (period ≤ 1000)": 0.5,
    "C2 collisions stop after the last monotony event (S1)": 0.5,
    "C5 S2 − S1 runs without collisions after 80 000": 0.0,
}


def _found(rows: list[dict], claim: str, systems: str, measure: str) -> dict | None:
    for row in rows:
        if (row["claim"], row["systems"]) == (claim, systems) and row["measure"].startswith(
            measure
        ):
            return row
    return None


def figure(columns: list[tuple[str, Path]], path: Path) -> Path:
    """The forest plot of the same cells (antnav.report.forest), ours / paper per row."""
    from antnav.report.forest import FITTED, HELD_OUT, PREDICTED, ForestPoint, forest_plot

    loaded = [(name, load(folder), roles(folder)) for name, folder in columns]
    left, right = [], []
    for label, claim, systems, measure, paper in ROWS:
        points = {}
        for name, rows, marks in loaded:
            row = _found(rows, claim, systems, measure)
            if row is None or not row["statistic"] or row["verdict"] == "descriptive":
                continue
            role = {"fitted": FITTED, "predicted": PREDICTED}.get(marks.get(label), HELD_OUT)
            values = [
                float(row[k]) if row[k] else float("nan")
                for k in ("statistic", "ci_low", "ci_high")
            ]
            if label not in DIRECTION_ROWS:
                values = [v / float(paper) for v in values]
            points[name] = ForestPoint(*values, role=role)
        if label in DIRECTION_ROWS:
            right.append((label, points, DIRECTION_ROWS[label]))
        elif paper not in ("–",):
            left.append((f"{label} (paper {paper})", points))
    return forest_plot(
        path,
        left,
        right,
        [name for name, _ in columns],
        title="Antonelo et al. (2006) reproduced: ours against the paper, 95% CIs",
    )


def _column(text: str) -> tuple[str, Path]:
    name, sep, folder = text.partition("=")
    if not sep or not name or not folder:
        raise argparse.ArgumentTypeError(f"{text!r}: expected NAME=FOLDER")
    return name, Path(folder)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("columns", nargs="+", type=_column, help="NAME=FOLDER, in order")
    parser.add_argument("--figure", type=Path, help="also draw the forest plot to this PNG")
    args = parser.parse_args(argv)
    sys.stdout.write(table(args.columns))
    if args.figure:
        figure(args.columns, args.figure)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
