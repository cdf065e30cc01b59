"""Physics validation of a user's controller (issue 34 item 3): the same controller under
both drives gives physics.md rows of its own per-run counts against its kinematic runs,
paired by seed and start, and no paper-claim cells for it."""

from __future__ import annotations

import csv

from antnav.cli import main

# A vehicle that turns away from the nearer side, no learning, no noise of its own.
VEHICLE = """
import numpy as np

def make(batch, seeds, gain=20.0):
    class Vehicle:
        def step(self, observation):
            near = observation["proximity"]  # left: columns 34.., right: ..32
            left, right = near[:, 34:].mean(axis=1), near[:, :33].mean(axis=1)
            return gain * (right - left)

    return Vehicle()
"""

SUITE = """
name = "vehicle_{drive}"
world = "empty"
systems = ["vehicle"]
runs = 3
iterations = 150
drive = "{drive}"
seed = 11

[controllers.vehicle]
factory = "vehicle.py:make"
"""


def test_a_controller_under_both_drives_gets_its_count_rows(tmp_path):
    (tmp_path / "vehicle.py").write_text(VEHICLE)
    outs = []
    for drive in ("kinematic", "dynamic"):
        path = tmp_path / f"{drive}.toml"
        path.write_text(SUITE.format(drive=drive))
        out = tmp_path / drive
        args = ["suite", str(path), "--out", str(out), "--workers", "1", "--no-progress"]
        assert main([*args, "--no-report"]) == 0
        outs.append(out)
    assert main(["report", *map(str, outs), "--out", str(tmp_path / "report")]) == 0
    text = (tmp_path / "report" / "physics.md").read_text()
    with (tmp_path / "report" / "physics.csv").open() as handle:
        rows = list(csv.DictReader(handle))
    # Its counts per run, dynamic against kinematic, on its 3 runs paired by seed and start
    # (too few pairs for a test: "not tested", never a verdict on 3 pairs).
    for metric in ("collisions", "captures"):
        line = next(x for x in text.splitlines() if f"| {metric} per run (vehicle) |" in x)
        assert line.startswith("| dynamic | kinematic |") and "| 3 |" in line
        assert "not tested" in line
    # Numbers, not numpy reprs (numpy 2 writes "np.float64(0.0)" for a numpy float's repr).
    counts = [r for r in rows if r["measure"] == "collisions per run (vehicle)"]
    assert len(counts) == 1 and float(counts[0]["baseline_statistic"]) >= 0.0
    # No claim of the paper is about a user's controller: no C-cell names it.
    assert not any(
        "vehicle" in str(row.values()) and row.get("claim", "").startswith("C") for row in rows
    )
    assert "C3 collisions S1/S2" not in "".join(x for x in text.splitlines() if "vehicle" in x)
