"""Objective terms computed from saved summaries, against hand-computed values."""

from __future__ import annotations

import json
import math

import pytest

from antnav.runs.suite import suite_from_data
from antnav.studies.objective import (
    CLAIM_TERMS,
    Cell,
    ClaimTerm,
    Objective,
    TrialResults,
    register_claim,
)


@pytest.fixture
def results(tmp_path):
    """A two-system suite of 2 runs x 100 iterations with hand-written summaries."""
    data = {
        "world": "empty",
        "systems": ["system1", "system2"],
        "runs": 2,
        "iterations": 100,
    }
    suite = suite_from_data(data, tmp_path / "t.toml", check_worlds=False, check_brain=False)
    counts = {
        "system1": [(3, 10, 0), (5, 14, 1)],
        "system2": [(8, 2, 0), (8, 4, 0)],
    }
    for run in suite.planned_runs():
        c, p, m = counts[run.spec.system][run.index]
        summary = {
            "collisions": c,
            "captures": p,
            "monotonies": m,
            "config": {"brain": {"eta_r": 0.5}, "world": {"sensor_range": 6.0}},
        }
        run_dir = tmp_path / "out" / run.relpath
        run_dir.mkdir(parents=True)
        (run_dir / "summary.json").write_text(json.dumps(summary))
    return TrialResults({"t": (suite, tmp_path / "out")})


def test_cell_term_is_the_squared_log_ratio(results):
    # System 1 collisions: mean 4 over 100 iterations -> 8 per 200; paper 9; c = 0.5.
    cell = Cell("t", "system1", "collisions", paper=9, weight=2.0, paper_iterations=200)
    assert cell.mean(results) == 8.0
    assert cell.term(results, 0.5) == pytest.approx(2.0 * math.log(8.5 / 9.5) ** 2, rel=1e-15)
    # A mean equal to the paper's is a zero term; zero against zero too.
    assert Cell("t", "system2", "collisions", paper=8).term(results, 0.5) == 0.0
    assert Cell("t", "system2", "monotonies", paper=0).term(results, 0.5) == 0.0
    # Ratio, not difference: twice and half the paper cost the same.
    twice = Cell("t", "system1", "captures", paper=6).term(results, 0.0)  # 12 vs 6
    half = Cell("t", "system1", "captures", paper=24).term(results, 0.0)  # 12 vs 24
    assert twice == pytest.approx(half, rel=1e-12)


def test_objective_sums_the_terms_of_the_suites_done(results):
    @register_claim("test_constant", options={"value": float})
    def constant(results, suite, value=1.0):
        return value

    try:
        objective = Objective(
            cells=(Cell("t", "system2", "captures", paper=3),),
            claims=(ClaimTerm("test_constant", "t", 0.5, {"value": 4.0}),),
            pseudo_count=0.5,
        )
        terms = objective.terms(results)
        assert terms == {"t:system2:captures": 0.0, "t:test_constant": 2.0}
        assert objective.terms(results, done=set()) == {}
    finally:
        del CLAIM_TERMS["test_constant"]


def test_synthetic_distance_reads_the_saved_config(results):
    claim = ClaimTerm(
        "synthetic_distance",
        "t",
        1.0,
        {"target": {"eta_r": 0.7, "sensor_range": 5.0}, "scale": {"eta_r": 0.1}},
    )
    assert claim.term(results) == pytest.approx(2.0**2 + 1.0**2, rel=1e-12)


def test_a_negative_claim_value_is_an_error(results):
    CLAIM_TERMS["test_negative"] = CLAIM_TERMS["synthetic_distance"].__class__(
        "test_negative", lambda results, suite: -1.0, {}
    )
    try:
        with pytest.raises(ValueError, match="test_negative"):
            ClaimTerm("test_negative", "t").term(results)
    finally:
        del CLAIM_TERMS["test_negative"]


def test_c1_cycles_is_the_squared_shortfall_of_the_cycle_fraction(tmp_path):
    """Of four System 0 runs, the first three end on a square loop of period 40 (no contact in
    the final window), the last one walks at random: 3/4 cyclic, term (1 − 3/4)² = 1/16."""
    import numpy as np

    from antnav.runs.results import EVENTS, TRAJECTORY

    data = {"world": "empty", "systems": ["system0"], "runs": 4, "iterations": 1200}
    suite = suite_from_data(data, tmp_path / "c.toml", check_worlds=False, check_brain=False)
    side = np.linspace(0, 4, 10, endpoint=False)
    square = np.concatenate(
        [
            np.column_stack([side, np.zeros(10), np.zeros(10)]),
            np.column_stack([np.full(10, 4.0), side, np.full(10, np.pi / 2)]),
            np.column_stack([4.0 - side, np.full(10, 4.0), np.full(10, np.pi)]),
            np.column_stack([np.zeros(10), 4.0 - side, np.full(10, -np.pi / 2)]),
        ]
    )  # one period: 40 poses
    walk = np.column_stack(
        [np.cumsum(np.random.default_rng(0).normal(0, 0.3, (1201, 2)), axis=0), np.zeros(1201)]
    )
    for run in suite.planned_runs():
        poses = np.tile(square, (31, 1))[:1201] if run.index < 3 else walk
        run_dir = tmp_path / "out" / run.relpath
        run_dir.mkdir(parents=True)
        np.savez(run_dir / TRAJECTORY, poses=poses)
        # a collision long before the final window does not matter
        (run_dir / EVENTS).write_text("iteration,kind,x,y,object\n5,collision,0.0,0.0,wall\n")
    results = TrialResults({"cycles": (suite, tmp_path / "out")})
    assert ClaimTerm("c1_cycles", "cycles").term(results) == pytest.approx(1 / 16)
    assert ClaimTerm("c1_cycles", "cycles", 1.0, {"target": 0.75}).term(results) == 0.0
    with pytest.raises(ValueError, match="as long as the window"):
        ClaimTerm("c1_cycles", "cycles", 1.0, {"window": 5000}).term(results)


def test_ratio_is_the_squared_log_of_the_ratio_over_the_paper(results):
    # collisions: System 1 mean 4, System 2 mean 8: (4.5 / 8.5) against the paper's 0.5.
    claim = ClaimTerm("ratio", "t", 1.0, {"systems": ["system1", "system2"], "metric": "collisions",
                                       "paper": 0.5})  # fmt: skip
    assert claim.term(results) == pytest.approx(math.log(4.5 / 8.5 / 0.5) ** 2, rel=1e-12)
    # at the paper's ratio exactly: captures 12 and 3, (12.5 / 3.5)
    exact = {"systems": ["system1", "system2"], "metric": "captures", "paper": 12.5 / 3.5}
    assert ClaimTerm("ratio", "t", 1.0, exact).term(results) == pytest.approx(0.0, abs=1e-24)
    # the ratio is the first system's over the second's
    swapped = {"systems": ["system2", "system1"], "metric": "collisions", "paper": 2.0}
    assert ClaimTerm("ratio", "t", 1.0, swapped).term(results) == pytest.approx(
        math.log(8.5 / 4.5 / 2.0) ** 2, rel=1e-12
    )


@pytest.mark.parametrize(
    ("options", "key", "problem"),
    [
        ({"systems": ["system1"], "metric": "collisions", "paper": 6.0}, "systems", "two"),
        ({"systems": ["system1", "system3"], "metric": "collisions", "paper": 6.0}, "systems",
         "'system3' is not a system"),
        ({"systems": ["system1", "system2"], "metric": "bumps", "paper": 6.0}, "metric",
         "unknown metric"),
        ({"systems": ["system1", "system2"], "metric": "collisions", "paper": 0}, "paper",
         "> 0"),
        ({"systems": ["system1", "system2"], "metric": "collisions"}, "paper", "missing"),
    ],
)  # fmt: skip
def test_a_bad_ratio_option_is_named(options, key, problem):
    from antnav.studies.objective import parse_objective

    def fail(where, text):
        raise ValueError(f"{where}: {text}")

    suites = {"t": {"world": "empty", "systems": ["system1", "system2"]}}
    table = {"claims": [{"name": "ratio", "suite": "t", **options}]}
    with pytest.raises(ValueError, match=f"objective.claims\\[0\\].{key}: .*{problem}"):
        parse_objective(table, suites, fail)


def test_two_ratios_of_one_suite_are_two_terms_and_a_repeat_is_refused(results):
    from antnav.studies.objective import parse_objective

    def fail(where, text):
        raise ValueError(f"{where}: {text}")

    suites = {"t": {"world": "empty", "systems": ["system1", "system2"]}}
    pair = {"name": "ratio", "suite": "t", "systems": ["system1", "system2"], "paper": 1.0}
    table = {"claims": [{**pair, "metric": "collisions"}, {**pair, "metric": "captures"}]}
    objective = parse_objective(table, suites, fail)
    terms = objective.terms(results)
    assert sorted(terms) == ["t:ratio:captures", "t:ratio:collisions"]
    assert terms["t:ratio:captures"] == pytest.approx(math.log(12.5 / 3.5) ** 2, rel=1e-12)
    table["claims"].append({**pair, "metric": "captures", "paper": 2.0})
    with pytest.raises(ValueError, match=r"objective.claims\[2\]: a second claim term"):
        parse_objective(table, suites, fail)
