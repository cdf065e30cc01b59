"""The objective's bootstrap noise and the promotion cut, against hand-computed values."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from antnav.runs.suite import suite_from_data
from antnav.studies.noise import (
    NoiseSettings,
    bootstrap_values,
    promotion_cut,
    summarize,
    trial_noise,
)
from antnav.studies.objective import Cell, ClaimTerm, Objective, TrialResults


def _results(tmp_path, counts: dict[str, list[int]]) -> TrialResults:
    """A suite of len(counts[s]) runs per system whose summaries hold the given collisions."""
    systems = list(counts)
    runs = len(counts[systems[0]])
    data = {"world": "empty", "systems": systems, "runs": runs, "iterations": 100}
    suite = suite_from_data(data, tmp_path / "t.toml", check_worlds=False, check_brain=False)
    for run in suite.planned_runs():
        summary = {"collisions": counts[run.spec.system][run.index], "captures": 1}
        run_dir = tmp_path / "out" / run.relpath
        run_dir.mkdir(parents=True)
        (run_dir / "summary.json").write_text(json.dumps(summary))
    return TrialResults({"t": (suite, tmp_path / "out")})


def test_runs_alike_have_no_noise(tmp_path):
    results = _results(tmp_path, {"system1": [7, 7, 7, 7, 7]})
    objective = Objective((Cell("t", "system1", "collisions", paper=3),))
    values = bootstrap_values(objective, results, 50, 1)
    expected = math.log(7.5 / 3.5) ** 2
    assert np.all(values == pytest.approx(expected, rel=1e-15))
    assert summarize(values)["sd"] == pytest.approx(0.0, abs=1e-15)


def test_a_heavy_tailed_run_is_left_out_as_often_as_chance_says(tmp_path):
    # Counts 0, 0, 0, 100: a resample of 4 misses the one heavy run with probability
    # (3/4)^4 = 0.3164, and then the mean is 0 and the term ln(0.5 / 25.5)^2.
    results = _results(tmp_path, {"system1": [0, 0, 0, 100]})
    objective = Objective((Cell("t", "system1", "collisions", paper=25),))
    values = bootstrap_values(objective, results, 4000, 7)
    empty = math.log(0.5 / 25.5) ** 2
    share = float(np.mean(np.isclose(values, empty, rtol=1e-12)))
    sigma = math.sqrt(0.3164 * 0.6836 / 4000)
    assert abs(share - 0.3164) < 4 * sigma
    # Every other draw has mean 25 k for k heavy picks (k = 1..4): nothing else occurs.
    possible = [empty] + [math.log((25 * k + 0.5) / 25.5) ** 2 for k in range(1, 5)]
    assert all(np.isclose(values, v, rtol=1e-12).any() for v in possible)
    assert all(np.isclose(possible, v, rtol=1e-12).any() for v in values)


def test_resamples_are_seed_paired(tmp_path):
    # Run i of both systems collides alike, runs differ: a paired resample keeps the ratio of
    # means at exactly 1 (the term ln(1 / 2)^2 every time); unpaired draws would not.
    counts = [1, 5, 40, 300, 2, 9]
    results = _results(tmp_path, {"system1": counts, "system2": counts})
    ratio = ClaimTerm(
        "ratio", "t", 1.0, {"systems": ["system1", "system2"], "metric": "collisions", "paper": 2}
    )
    values = bootstrap_values(Objective((), (ratio,)), results, 200, 3)
    assert np.all(values == pytest.approx(math.log(0.5) ** 2, rel=1e-12))


def test_noise_is_deterministic_per_trial_and_off_at_zero_draws(tmp_path):
    results = _results(tmp_path, {"system1": [0, 3, 8, 50, 1]})
    objective = Objective((Cell("t", "system1", "collisions", paper=5),))
    settings = NoiseSettings(draws=100, level=0.9, seed=4)
    a = trial_noise(settings, objective, results, 0, 12)
    assert a == trial_noise(settings, objective, results, 0, 12)
    assert a != trial_noise(settings, objective, results, 0, 13)
    assert a["lo"] <= a["hi"] and a["sd"] > 0 and a["draws"] == 100
    assert trial_noise(NoiseSettings(draws=0), objective, results, 0, 12) is None


def test_the_cut_moves_down_while_the_next_trial_is_within_the_noise():
    # Gaps 0.05 (noise √2 · 0.1 = 0.141: within), then 0.95 (clear).
    ranked = [(1.0, 0.1), (1.05, 0.1), (2.0, 0.1), (3.0, 0.1)]
    assert promotion_cut(ranked, 1, 3) == promotion_cut(ranked, 1, 4)
    cut = promotion_cut(ranked, 1, 3)
    assert (cut.promoted, cut.clear) == (2, True)
    # Without max_top exactly `top`; a cut at max_top still within the noise says so.
    assert promotion_cut(ranked, 1, None).promoted == 1
    cut = promotion_cut([(1.0, 1.0), (1.1, 1.0), (1.2, 1.0)], 1, 2)
    assert (cut.promoted, cut.clear) == (2, False)
    # Fewer trials than top: all of them; no noise stored: exactly top.
    assert promotion_cut(ranked[:2], 3, 5).promoted == 2
    assert promotion_cut([(1.0, None), (1.01, None)], 1, 2).promoted == 1
