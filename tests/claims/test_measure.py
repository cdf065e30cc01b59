"""The paper's claims C1–C5 measured on hand-made results with known answers."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from antnav.claims import verdicts
from antnav.claims.measure import (
    after_last_monotony,
    c1_rows,
    c1b_rows,
    c2_rows,
    c5_rows,
    compute_claims,
    ratio_rows,
)
from antnav.claims.rows import wilson
from antnav.paper import MIN_RATIO_ITERATIONS
from antnav.runs.collect import RunData, SuiteData, collect_suite, pairs
from antnav.runs.results import EventTable
from tests.synthetic import circle_poses, events_at, suite_json, table_suite, write_suite

Z = 1.959963984540054  # the 97.5% normal quantile


def wilson_by_hand(k, n):
    """The Wilson score interval, written out (Wilson 1927)."""
    centre = (k + Z**2 / 2) / (n + Z**2)
    half = Z / (n + Z**2) * math.sqrt(k * (n - k) / n + Z**2 / 4)
    return centre - half, centre + half


def table(events) -> EventTable:
    return EventTable(
        iteration=np.array([e.iteration for e in events], dtype=np.int64),
        kind=np.array([e.kind for e in events], dtype=str),
        x=np.zeros(len(events)),
        y=np.zeros(len(events)),
        object=np.array([e.object for e in events], dtype=str),
    )


def run(system, seed, iterations=100, index=None, start=0, **at) -> RunData:
    events = events_at(**at)
    counts = {
        "collisions": len(at.get("collisions", ())),
        "captures": len(at.get("captures", ())),
        "monotonies": len(at.get("monotonies", ())),
    }
    return RunData(
        world="empty",
        system=system,
        index=seed if index is None else index,
        seed=seed,
        start=start,
        iterations=iterations,
        counts=counts,
        events=table(events),
        path=Path("/nonexistent"),
    )


def in_memory(runs: list[RunData], name="mem", iterations=100, world="empty") -> SuiteData:
    systems = sorted({r.system for r in runs})
    grouped = {}
    for r in runs:
        grouped.setdefault((world, r.system), []).append(r)
    return SuiteData(
        path=Path("/nonexistent"),
        suite=suite_json(name, world, systems, 1, iterations),
        runs=grouped,
        worlds={},
        sessions=[],
        claims={world: []},
        claims_inferred=False,
    )


def test_wilson_interval():
    for k, n in ((0, 38), (3, 4), (10, 10), (7, 30)):
        assert wilson(k, n) == pytest.approx(wilson_by_hand(k, n), abs=1e-9)
    assert all(math.isnan(v) for v in wilson(0, 0))


# C3 / C4 -----------------------------------------------------------------------------------

S2 = [14, 21, 28, 35, 42, 49, 56, 63, 70, 77, 84, 91]
NOISE = [1, -1] * 6


def c3_rows(tmp_path, s1, s2, name="t", iterations=MIN_RATIO_ITERATIONS):
    # runs long enough for a ratio's verdict (issue 22)
    suite = table_suite(tmp_path / name, name, "empty", s1, s2, iterations=iterations)
    data = collect_suite(suite)
    assert not data.skipped and not data.missing
    rows = ratio_rows(data, "empty", "C3")
    return {r.measure.split(":")[0]: r for r in rows if "ratio of means" in r.measure}, rows


def test_c3_reproduced_when_the_paper_ratio_is_in_our_interval(tmp_path):
    s1 = [c * 6 // 7 + e for c, e in zip(S2, NOISE, strict=True)]  # 6/7 = 72/84, ± 1
    ratios, _ = c3_rows(tmp_path, s1, S2)
    collisions = ratios["collisions"]
    assert collisions.statistic == pytest.approx(sum(s1) / sum(S2)) and sum(s1) * 7 == sum(S2) * 6
    assert collisions.ci_low < 72 / 84 < collisions.ci_high < 1  # holds 72/84, excludes 1
    assert collisions.n == 12 and collisions.verdict == verdicts.REPRODUCED
    assert collisions.how_far == ""
    assert collisions.paper_value == pytest.approx(72 / 84)


def test_c3_excluded_same_direction_when_the_direction_holds_but_not_the_size(tmp_path):
    s1 = [c * 3 // 7 for c in S2]  # ratio 3/7, every pair System 1 < System 2
    ratios, _ = c3_rows(tmp_path, s1, S2)
    collisions = ratios["collisions"]
    assert collisions.statistic == pytest.approx(3 / 7)
    assert collisions.p == pytest.approx(2 / 2**12)  # exact: all 12 signed ranks one way
    assert collisions.ci_high < 72 / 84
    # the paper's 72/84 above our CI, which is all below 1 as the paper's ratio is
    assert collisions.verdict == verdicts.EXCLUDED
    far = 72 / 84 / collisions.ci_high
    assert collisions.how_far == (
        f"0.857 is {far:.2g}× the upper bound {collisions.ci_high:.3g}; same direction"
    )
    # beside it: in every pair System 2 collides more (none lower), the typical fold < 1
    assert collisions.second_lower == 0 and collisions.fold_high < 1


def test_c3_reversed_when_the_opposite_holds(tmp_path):
    ratios, _ = c3_rows(tmp_path, [2 * c for c in S2[:8]], S2[:8])
    assert ratios["collisions"].statistic == pytest.approx(2.0)
    assert ratios["collisions"].p == pytest.approx(2 / 2**8)
    # our CI is all above 1, the paper's 72/84 below: excluded, reversed
    assert ratios["collisions"].verdict == verdicts.EXCLUDED
    assert ratios["collisions"].how_far.endswith("; reversed")


def test_hodges_lehmann_fold_and_pairs_where_system2_is_lower(tmp_path):
    # S1 + 1 = 2 (S2 + 1) in every pair: log((S1 + 1) / (S2 + 1)) = log 2 in each, so every
    # Walsh average is log 2 and the fold and both bounds are 2; System 2 lower in all 12
    ratios, _ = c3_rows(tmp_path, [2 * c + 1 for c in S2], S2)
    collisions = ratios["collisions"]
    assert (collisions.fold, collisions.fold_low, collisions.fold_high) == pytest.approx(
        (2.0, 2.0, 2.0)
    )
    assert collisions.second_lower == 12
    # 10 captures each: log(11 / 11) = 0, a fold of 1, no pair lower
    assert (ratios["captures"].fold, ratios["captures"].second_lower) == (1.0, 0)


@pytest.mark.slow
def test_verdicts_only_on_runs_of_the_papers_length(tmp_path):
    s1 = [c * 6 // 7 + e for c, e in zip(S2, NOISE, strict=True)]  # reproduced at 20 000
    ratios, rows = c3_rows(tmp_path, s1, S2, name="short", iterations=19_999)
    for ratio in ratios.values():
        assert ratio.verdict == verdicts.NOT_MEASURED
        assert ratio.why_not == "runs shorter than a ratio needs: 19999 < 20000 iterations"
        assert math.isfinite(ratio.statistic)  # the numbers are still given
    # Table I's cells (the paper's runs: 150 000 iterations) at 20 000: not measured
    ratios, rows = c3_rows(tmp_path, s1, S2, name="ratio_only")
    assert ratios["collisions"].verdict == verdicts.REPRODUCED
    cells = [r for r in rows if "per run (mean)" in r.measure]
    assert len(cells) == 6
    for cell in cells:
        assert cell.verdict == verdicts.NOT_MEASURED
        assert cell.why_not == "runs shorter than the paper's: 20000 < 150000 iterations"
    # at the paper's length the cells have verdicts (none of these means is the paper's)
    _, rows = c3_rows(tmp_path, s1, S2, name="full", iterations=150_000)
    cells = [r for r in rows if "per run (mean)" in r.measure]
    assert {c.verdict for c in cells} == {verdicts.EXCLUDED} and not cells[0].why_not


@pytest.mark.parametrize(
    ("iterations", "why_not"),
    [
        (3000, ""),
        (2999, "runs shorter than the paper's: 2999 < 3000 iterations"),
        (6000, "runs longer than the paper's: 6000 > 3000 iterations"),
    ],
)
def test_c1_captures_need_the_papers_3000_iterations(tmp_path, iterations, why_not):
    # two captures in every run, the paper's value: reproduced only on runs of its length
    suite = suite_json("cyc", "empty", ("system0",), 3, iterations)
    runs = {
        ("system0", i): (events_at(captures=[10, 20]), circle_poses(iterations, 40))
        for i in range(3)
    }
    _, captures = c1_rows(collect_suite(write_suite(tmp_path / "c", suite, runs)), "empty")
    assert captures.statistic == 2.0 and captures.why_not == why_not
    assert captures.verdict == (verdicts.NOT_MEASURED if why_not else verdicts.REPRODUCED)


@pytest.mark.slow
def test_c3_excluded_when_no_difference(tmp_path):
    ratios, rows = c3_rows(tmp_path, S2, S2, iterations=150_000)  # Table I's run length
    assert ratios["collisions"].statistic == 1.0
    assert (ratios["collisions"].ci_low, ratios["collisions"].ci_high) == (1.0, 1.0)
    # [1, 1] misses 72/84 = 0.857 by a factor 1 / 0.857 = 1.17; it touches 1: no side
    assert ratios["collisions"].verdict == verdicts.EXCLUDED
    assert ratios["collisions"].how_far == "the lower bound 1 is 1.2× 0.857"
    # 10 captures each: ratio 1, the paper's 47 / 44 = 1.07 is not in [1, 1]
    assert ratios["captures"].verdict == verdicts.EXCLUDED
    assert ratios["captures"].how_far == "1.07 is 1.1× the upper bound 1"
    # every pair equal: the typical fold is exactly 1, no pair has System 2 lower
    assert (ratios["collisions"].fold, ratios["collisions"].fold_low) == (1.0, 1.0)
    assert ratios["collisions"].second_lower == 0
    # the cells: System 1's collisions per run against the paper's 72
    cell = next(r for r in rows if r.systems == "system1" and r.measure.startswith("collisions"))
    assert cell.statistic == pytest.approx(np.mean(S2)) and cell.paper_value == 72
    assert cell.ratio_to_paper == pytest.approx(np.mean(S2) / 72)
    assert cell.ratio_low == pytest.approx(cell.ci_low / 72)
    assert cell.ci_high < 72 and cell.verdict == verdicts.EXCLUDED


def test_c3_not_measured_with_one_pair(tmp_path):
    ratios, _ = c3_rows(tmp_path, [3], [5])
    assert ratios["collisions"].verdict == verdicts.NOT_MEASURED


def test_c4_uses_table_two(tmp_path):
    data = collect_suite(table_suite(tmp_path / "t2", "t2", "risky", [9] * 4, [3] * 4))
    rows = ratio_rows(data, "risky", "C4")
    assert rows[0].paper_value == pytest.approx(445 / 71)
    cells = {(r.systems, r.measure.split()[0]): r.paper_value for r in rows[2:]}
    assert cells == {
        ("system1", "collisions"): 445,
        ("system1", "captures"): 317,
        ("system2", "collisions"): 71,
        ("system2", "captures"): 384,
    }


def test_runs_are_paired_by_seed_not_by_index():
    # System 2's runs are listed in the opposite seed order; run with seed s has
    # s + 1 more collisions in System 2 than in System 1 (and System 1 has 50 − 3s)
    s1 = [run("system1", s, collisions=range(1, 51 - 3 * s)) for s in range(1, 11)]
    s2 = [
        run("system2", s, index=10 - s, collisions=range(1, 51 - 3 * s + s + 1))
        for s in range(10, 0, -1)
    ]
    matched = pairs(s1, s2)
    assert [(a.seed, b.seed) for a, b in matched] == [(s, s) for s in range(1, 11)]
    rows = ratio_rows(in_memory(s1 + s2), "empty", "C3")
    # every seed-matched difference is negative: exact two-sided p = 2 / 2^10 (by index,
    # the differences would change sign)
    assert rows[0].p == pytest.approx(2 / 2**10)
    assert rows[0].n == 10


def test_pairs_need_the_same_start_and_leave_out_the_unmatched():
    a = [run("system1", 1, start=0), run("system1", 2, start=1), run("system1", 3)]
    b = [run("system2", 1, start=0), run("system2", 2, start=2)]
    assert [(x.seed, y.seed) for x, y in pairs(a, b)] == [(1, 1)]


# C1 ----------------------------------------------------------------------------------------


def test_c1_on_known_cycles_and_non_cycles(tmp_path):
    rng = np.random.default_rng(3)
    heading = np.cumsum(rng.uniform(-0.26, 0.26, 3001))
    walk = np.cumsum(0.28 * np.column_stack([np.cos(heading), np.sin(heading)]), axis=0)
    suite = suite_json("cyc", "empty", ("system0",), 4, 3000, claims=["C1"])
    runs = {
        ("system0", 0): (events_at(captures=[100, 200]), circle_poses(3000, 40)),
        ("system0", 1): (events_at(captures=[150, 1999]), circle_poses(3000, 50)),
        ("system0", 2): (events_at(captures=[100, 200, 2500]), circle_poses(3000, 40)),
        ("system0", 3): (events_at(), np.column_stack([walk, heading])),
    }
    data = collect_suite(write_suite(tmp_path / "cyc", suite, runs))
    fraction, captures = c1_rows(data, "empty")
    assert fraction.n == 4 and fraction.statistic == 0.5
    assert (fraction.ci_low, fraction.ci_high) == pytest.approx(wilson_by_hand(2, 4))
    assert fraction.verdict == verdicts.INCONCLUSIVE  # [0.15, 0.85] holds 1/2
    assert "contact in the window: 1" in fraction.note and "no period: 1" in fraction.note
    assert "periods 40…50" in fraction.note
    assert captures.statistic == pytest.approx(7 / 4) and captures.paper_value == 2
    assert captures.ratio_to_paper == pytest.approx(7 / 8)


def test_c1_reproduced_when_most_runs_cycle(tmp_path):
    suite = suite_json("cyc", "empty", ("system0",), 5, 3000)
    runs = {
        ("system0", i): (events_at(captures=[10, 20]), circle_poses(3000, 40)) for i in range(5)
    }
    data = collect_suite(write_suite(tmp_path / "c", suite, runs))
    fraction, captures = c1_rows(data, "empty")
    assert fraction.statistic == 1.0 and fraction.verdict == verdicts.REPRODUCED
    # two captures in every run: the paper's "both targets only once", exactly
    assert captures.statistic == 2.0 and captures.verdict == verdicts.REPRODUCED


def test_c1b_counts_the_long_laps_c1_cannot_see(tmp_path):
    # three 850-iteration laps at 0.28 u a step (System 0's contact-free laps under R21
    # "both"), one 40-iteration circle hit 1500 iterations before the end (inside C1b's
    # 2000-iteration window, outside C1's 1000), one short 40-iteration cycle
    long_lap = circle_poses(3000, period=850, radius=0.28 * 850 / (2 * np.pi))
    suite = suite_json("cyc", "empty", ("system0",), 5, 3000, claims=["C1"])
    runs = {("system0", i): (events_at(captures=[10, 20]), long_lap) for i in range(3)}
    runs["system0", 3] = (events_at(captures=[10, 1500]), circle_poses(3000, 40))
    runs["system0", 4] = (events_at(captures=[10, 20]), circle_poses(3000, 40))
    data = collect_suite(write_suite(tmp_path / "c", suite, runs))
    c1, _ = c1_rows(data, "empty")
    (c1b,) = c1b_rows(data, "empty")
    assert c1.claim == "C1" and c1.statistic == 2 / 5  # only the short circles
    assert c1b.claim == "C1b" and c1b.statistic == 4 / 5  # the laps and the clean circle
    assert "contact in the window: 1" in c1b.note and "periods 40…850" in c1b.note
    # a C1 suite measures both rules, C1b beside C1's two rows
    assert [r.claim for r in compute_claims([data]) if r.claim.startswith("C1")] == [
        "C1",
        "C1",
        "C1b",
    ]


# C2 ----------------------------------------------------------------------------------------


def test_after_last_monotony_by_hand():
    steady = run(
        "system1",
        1,
        iterations=1000,
        monotonies=[200, 400],
        collisions=[50, 150, 350],
        captures=range(420, 1001, 20),
    )
    m = after_last_monotony(steady, min_tail=100)
    assert (m.last, m.collisions_after, m.captures_after) == (400, 0, 30)
    assert m.rate_before == pytest.approx(1000 * 3 / 400) and m.rate_after == 0.0
    assert m.r2 > 0.99 and m.linear
    colliding = run("system1", 2, iterations=1000, monotonies=[300], collisions=[100, 500, 700])
    m = after_last_monotony(colliding, min_tail=100)
    assert m.collisions_after == 2
    assert m.rate_before == pytest.approx(1000 / 300)
    assert m.rate_after == pytest.approx(1000 * 2 / 700)
    assert math.isnan(m.r2) and not m.linear  # no capture after it
    burst = run("system1", 3, iterations=1000, monotonies=[400], captures=range(410, 501, 10))
    m = after_last_monotony(burst, min_tail=100)
    assert m.captures_after == 10 and m.r2 < 0.9 and not m.linear  # then nothing
    assert after_last_monotony(run("system1", 4, iterations=1000), min_tail=100) is None
    late = run("system1", 5, iterations=1000, monotonies=[950])
    assert after_last_monotony(late, min_tail=100) is None  # only 50 iterations after it


def c2(runs, min_tail=100):
    rows = c2_rows(in_memory(runs, iterations=1000), "empty", min_tail=min_tail)
    return rows[0], rows[1]


def test_c2_reproduced_when_collisions_stop_and_captures_grow_linearly():
    runs = [
        run(
            "system1",
            s,
            iterations=1000,
            monotonies=[300],
            collisions=range(10, 300, 30),
            captures=range(310, 1001, 15),
        )
        for s in range(1, 11)
    ]
    stop, linear = c2(runs)
    assert stop.n == 10 and stop.statistic == 1.0 and stop.verdict == verdicts.REPRODUCED
    assert linear.statistic == 1.0 and linear.verdict == verdicts.REPRODUCED
    assert stop.p < 0.01  # every rate falls to zero


def test_c2_excluded_when_collisions_slow_down_but_go_on():
    # before: one collision per 30 iterations; after: one per 100 (rates differ run to run)
    runs = [
        run(
            "system1",
            s,
            iterations=1000,
            monotonies=[300],
            collisions=[*range(10, 300, 30 - s), *range(350, 1000, 100 + 10 * s)],
        )
        for s in range(1, 11)
    ]
    stop, linear = c2(runs)
    assert stop.statistic == 0.0
    assert stop.p < 0.01  # every run's rate falls (shown; the fraction alone decides)
    # 0 of 10: the Wilson interval [0, 0.278] is all below 1/2, the paper says most
    assert stop.verdict == verdicts.EXCLUDED
    assert stop.how_far == f"upper bound {wilson_by_hand(0, 10)[1]:.3g} < 1/2"
    assert linear.verdict == verdicts.EXCLUDED  # no captures at all: 0 of 10


def test_c2_excluded_when_collisions_grow_after_the_last_monotony_event():
    runs = [
        run(
            "system2",
            s,
            iterations=1000,
            monotonies=[500],
            collisions=[*range(10, 500, 100 + s), *range(510, 1000, 10 + s)],
        )
        for s in range(1, 11)
    ]
    stop, _ = c2(runs)
    assert stop.systems == "system2" and stop.statistic == 0.0
    assert stop.verdict == verdicts.EXCLUDED  # 0 of 10 stop


def test_c2_not_measured_without_monotony_events():
    stop, linear = c2([run("system1", s, iterations=1000, collisions=[5]) for s in range(3)])
    assert stop.n == 0 and stop.verdict == linear.verdict == verdicts.NOT_MEASURED


# C5 ----------------------------------------------------------------------------------------


def test_c5_reproduced_when_system2_levels_off_and_system1_does_not():
    s1 = [run("system1", s, collisions=[10, 60, 90]) for s in range(1, 11)]
    s2 = [run("system2", s, collisions=[10, 40]) for s in range(1, 11)]
    one, two, both = c5_rows(in_memory(s1 + s2), "empty", after=50)
    assert (one.systems, one.statistic, one.verdict) == ("system1", 0.0, verdicts.REPRODUCED)
    assert (two.systems, two.statistic, two.verdict) == ("system2", 1.0, verdicts.REPRODUCED)
    assert (one.ci_low, one.ci_high) == pytest.approx(wilson_by_hand(0, 10))
    assert both.statistic == 1.0 and both.p == pytest.approx(2 / 2**10)
    assert (both.ci_low, both.ci_high) == (1.0, 1.0)  # every pair +1
    assert both.verdict == verdicts.REPRODUCED


def test_c5_excluded_reversed_and_not_measured():
    s1 = [run("system1", s, collisions=[10]) for s in range(1, 11)]
    s2 = [run("system2", s, collisions=[10, 90]) for s in range(1, 11)]
    one, two, both = c5_rows(in_memory(s1 + s2), "empty", after=50)
    # System 1 levels off in 10 of 10 (paper: few), System 2 in none (paper: most)
    low, high = wilson_by_hand(10, 10)[0], wilson_by_hand(0, 10)[1]
    assert (one.verdict, one.how_far) == (verdicts.EXCLUDED, f"lower bound {low:.3g} > 1/2")
    assert (two.verdict, two.how_far) == (verdicts.EXCLUDED, f"upper bound {high:.3g} < 1/2")
    # every pair −1: the CI [−1, −1] is all below 0, the paper's sign is +
    assert both.statistic == -1.0 and both.verdict == verdicts.EXCLUDED
    assert both.how_far == "upper bound -1 < 0; reversed"
    (short,) = c5_rows(in_memory(s1 + s2, iterations=100), "empty")  # 100 ≤ 80 000
    assert short.verdict == verdicts.NOT_MEASURED and "end before 80000" in short.note


# All claims --------------------------------------------------------------------------------


def test_every_claim_gets_a_row_and_unmeasured_ones_say_so(tmp_path):
    data = collect_suite(table_suite(tmp_path / "t1", "t1", "empty", S2, S2))
    assert data.claims == {"empty": ["C2", "C3"]} and data.claims_inferred
    rows = compute_claims([data])
    assert [r.claim for r in rows if r.suite == "–"] == ["C1", "C4", "C5"]
    assert all(r.verdict == verdicts.NOT_MEASURED for r in rows if r.suite == "–")
    assert {r.claim for r in rows if r.suite == "t1"} == {"C2", "C3"}


def test_c1_not_measured_on_runs_shorter_than_the_window(tmp_path):
    suite = suite_json("short", "empty", ("system0",), 3, 300)
    runs = {("system0", i): (events_at(), circle_poses(300, 40)) for i in range(3)}
    fraction, _ = c1_rows(collect_suite(write_suite(tmp_path / "s", suite, runs)), "empty")
    assert fraction.n == 0 and fraction.verdict == verdicts.NOT_MEASURED
    assert "too short: 3" in fraction.note


def test_equal_pairs_have_a_point_interval_even_with_zero_means_in_resamples(tmp_path):
    ratios, _ = c3_rows(tmp_path, [0, 1, 1, 2], [0, 1, 1, 2])
    assert (ratios["collisions"].ci_low, ratios["collisions"].ci_high) == (1.0, 1.0)
    assert ratios["collisions"].verdict == verdicts.EXCLUDED  # [1, 1] misses 0.857
