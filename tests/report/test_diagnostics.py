"""The report's orbit, region and brain-state sections on a hand-made suite."""

from __future__ import annotations

import csv

import numpy as np

from antnav.report.render import suite_report
from antnav.runs.brain_state import write_brain_state
from antnav.runs.layout import run_dir_of
from antnav.world import Event
from tests.synthetic import line_poses, suite_json, write_suite

N = 30_000


def test_orbits_regions_and_brain_state_in_the_report(tmp_path):
    suite = suite_json("diag", "empty", ("system1", "system2"), 2, N)
    orbit = [Event(int(t), "collision", 0.0, -18.5, "wall_south") for t in range(5_000, N, 40)]
    spread = [Event(int(t), "collision", -18.5, float(t % 30 - 15), "wall_west") for t in (9, 99)]
    runs = {
        ("system1", 0): (spread, line_poses(N)),
        ("system1", 1): (spread, line_poses(N)),
        ("system2", 0): (orbit, line_poses(N)),
        ("system2", 1): (spread, line_poses(N)),
    }
    out = write_suite(tmp_path / "suite", suite, runs)
    state = {
        "iteration": np.arange(0, N, 10, dtype=np.int32),
        "phi": np.full(N // 10, 0.02),
        "theta": np.full(N // 10, 0.2),
        "psi": np.full(N // 10, 9),
        "nu": np.full(N // 10, 3),
        "case": np.where(np.arange(N // 10) % 4 == 0, 1, 2),
        "rr_max": np.ones(N // 10),
        "delta": np.full(N // 10, -9.0),
        "winners": np.zeros((N // 10, 22), dtype=np.uint8),
    }
    write_brain_state(run_dir_of(out, "empty", "system2", 0), state)
    files = suite_report(out)
    text = files.markdown.read_text()
    assert "system2: 1 of 2 runs end in a collision orbit" in text
    assert "run 0 (seed 1): onset 5000" in text
    assert "system1: 0 of 2 runs" in text
    # brain state: one System 2 run with a summary; narrow on 1 of 4 steps
    assert "| system2 | 1 of 2 | 25.0% / 75.0% / 0.0% / 0.0% |" in text
    assert "| system1 | 0 of 2 |" in text
    with open(out / "regions.csv") as handle:
        rows = {(r["system"], r["region"]): r for r in csv.DictReader(handle)}
    # the orbit's spot (0, −18.5) is 1.5 u from the south wall's face at −20: open walls
    assert int(rows[("system2", "open walls")]["collisions"]) == len(orbit) + 2
    assert int(rows[("system1", "open walls")]["collisions"]) == 4
    # the line y = 0 from x = −2 to 2 is open floor, all of it
    assert float(rows[("system1", "open floor")]["time_share"]) == 1.0
    assert (out / "figures" / "empty_collision_map.png").is_file()
    with open(out / "orbits.csv") as handle:
        orbits = list(csv.DictReader(handle))
    assert [r["orbit"] for r in orbits].count("True") == 1
