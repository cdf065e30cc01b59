"""The orbit rows of the claims (antnav.claims.orbit_rows) on hand-made suites."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from antnav.claims.orbit_rows import DESCRIPTIVE, orbit_claim_rows, orbits_csv
from antnav.runs.collect import RunData, SuiteData
from antnav.runs.results import EventTable
from tests.synthetic import suite_json

N = 150_000


def run(system, seed, orbit: bool, collisions: int) -> RunData:
    """A run with ``collisions`` collisions: every 50 iterations at one spot to the end
    (an orbit) or spread over the first 1000 iterations (none)."""
    if orbit:
        t = np.arange(N - 50 * collisions, N, 50)
    else:
        t = np.linspace(0, 1000, collisions).astype(np.int64)
    n = len(t)
    events = EventTable(
        iteration=t,
        kind=np.array(["collision"] * n, dtype=str),
        x=np.full(n, 5.0),
        y=np.full(n, -20.0),
        object=np.array(["wall_corridor"] * n, dtype=str),
    )
    counts = {"collisions": n, "captures": 0, "monotonies": 0}
    return RunData("risky", system, seed, seed, 0, N, counts, events, Path(f"/none/{seed}"))


def suite(runs) -> SuiteData:
    grouped = {}
    for r in runs:
        grouped.setdefault(("risky", r.system), []).append(r)
    return SuiteData(
        path=Path("/nonexistent"),
        suite=suite_json("mem", "risky", ["system1", "system2"], 8, N),
        runs=grouped,
        worlds={},
        sessions=[],
        claims={"risky": ["C4", "C5"]},
        claims_inferred=False,
    )


def test_fractions_mcnemar_and_the_orbit_free_ratio():
    # 8 pairs: System 2 orbits in pairs 0-5 (System 1 in none), pairs 6, 7 orbit-free
    s1 = [run("system1", i, False, 10 + i) for i in range(8)]
    s2 = [run("system2", i, i < 6, 400 if i < 6 else 5 * (i - 5)) for i in range(8)]
    rows = orbit_claim_rows(suite(s1 + s2), "risky", "C4")
    one, two, diff, collisions, captures = rows
    assert (one.statistic, one.n, one.verdict) == (0.0, 8, DESCRIPTIVE)
    assert two.statistic == pytest.approx(6 / 8)
    assert diff.statistic == pytest.approx(6 / 8)
    assert diff.p == pytest.approx(2 / 2**6)  # exact McNemar: 6 discordant pairs, one way
    # orbit-free pairs 6, 7: System 1 16 + 17, System 2 5 + 10
    assert collisions.n == 2
    assert collisions.statistic == pytest.approx((16 + 17) / (5 + 10))
    assert math.isnan(captures.statistic)  # no captures: 0 / 0


def test_c5_row_and_the_csv():
    s1 = [run("system1", i, False, 10) for i in range(4)]
    s2 = [run("system2", i, i == 0, 30) for i in range(4)]
    data = suite(s1 + s2)
    (row,) = orbit_claim_rows(data, "risky", "C5")
    # orbit-free pairs 1-3: every run's collisions end by iteration 1000: both level off
    assert row.n == 3 and row.statistic == 0.0
    lines = orbits_csv(data).splitlines()
    assert len(lines) == 1 + 8
    orbiting = [line for line in lines[1:] if ",True,True," in line]
    assert len(orbiting) == 1 and orbiting[0].startswith("risky,system2,0,0,0,True,True,148500,")
