"""Parameters: values drawn in their range, placed where their target says."""

from __future__ import annotations

import optuna
import pytest

from antnav.studies.space import Parameter, parse_parameter
from antnav.studies.trial_suites import Stage, applies, suite_data


def fail(key, problem):
    raise ValueError(f"{key}: {problem}")


def test_suggest_stays_in_range():
    study = optuna.create_study(sampler=optuna.samplers.RandomSampler(seed=0))
    floats = parse_parameter(
        "phi", {"target": "overrides", "low": 0.01, "high": 1.0, "log": True}, fail
    )
    ints = parse_parameter(
        "n", {"target": "overrides", "type": "int", "low": 2, "high": 8, "step": 2}, fail
    )
    cats = parse_parameter("r", {"target": "world_params", "choices": ["capture", "after"]}, fail)
    for _ in range(50):
        trial = study.ask()
        assert 0.01 <= floats.suggest(trial) <= 1.0
        assert ints.suggest(trial) in (2, 4, 6, 8)
        assert cats.suggest(trial) in ("capture", "after")
        study.tell(trial, 0.0)


def test_values_go_to_their_targets(tmp_path):
    parameters = (
        Parameter("eta_r_s1", "eta_r", "overrides", "float", 0.1, 2.0, systems=("system1",)),
        Parameter("beta_a", "beta_a", "overrides", "float", 0.1, 2.0),
        Parameter("sensor_range", "sensor_range", "world_config", "float", 3.0, 20.0),
        Parameter("arena_side", "arena_side", "world_params", "float", 30.0, 100.0),
        Parameter("gap", "gap", "world_params", "float", 2.5, 6.0, worlds=("risky",)),
    )
    values = {"eta_r_s1": 0.3, "beta_a": 0.4, "sensor_range": 9.0, "arena_side": 50.0, "gap": 3.0}
    stage = Stage("screen", runs=4, iterations=100, seed=7, suites={"t": {"iterations": 50}})
    one = suite_data(
        "t",
        {"world": "empty", "systems": ["system1", "system2"]},
        stage,
        parameters,
        values,
        tmp_path / "s.toml",
    )
    assert one == {
        "world": "empty",
        "systems": ["system1", "system2"],
        "name": "t",
        "runs": 4,
        "iterations": 50,
        "seed": 7,
        "overrides": {"system1": {"eta_r": 0.3, "beta_a": 0.4}, "system2": {"beta_a": 0.4}},
        "world_config": {"sensor_range": 9.0},
        "world_params": {"arena_side": 50.0},
    }
    two = suite_data(
        "u",
        {"world": ["empty", "risky"], "systems": ["system2"]},
        stage,
        parameters,
        values,
        tmp_path / "s.toml",
    )
    assert two["world_params"] == {
        "empty": {"arena_side": 50.0},
        "risky": {"arena_side": 50.0, "gap": 3.0},
    }
    assert (two["runs"], two["iterations"]) == (4, 100)


def test_a_controller_param_goes_to_the_controllers_among_the_systems(tmp_path):
    parameters = (
        Parameter("gain", "avoid_gain_deg", "controllers", "float", 10.0, 90.0),
        Parameter("w", "wobble", "controllers", "float", 0.0, 5.0, systems=("mine",)),
        Parameter("beta_a", "beta_a", "overrides", "float", 0.1, 2.0),  # brains only
    )
    template = {
        "world": "empty",
        "systems": ["system2", "braitenberg", "mine"],
        "controllers": {"mine": {"factory": "mine.py:make", "params": {"gain": 1}}},
    }
    values = {"gain": 45.0, "w": 2.0, "beta_a": 0.3}
    data = suite_data("t", template, Stage("s", 2, 10), parameters, values, tmp_path / "s.toml")
    assert data["overrides"] == {"system2": {"beta_a": 0.3}}  # no brain config for vehicles
    assert data["controllers"] == {
        "braitenberg": {"params": {"avoid_gain_deg": 45.0}},  # a built-in: params only
        "mine": {"factory": "mine.py:make", "params": {"gain": 1, "avoid_gain_deg": 45.0,
                                                       "wobble": 2.0}},
    }  # fmt: skip
    assert template["controllers"]["mine"]["params"] == {"gain": 1}  # the template kept
    # a controller parameter in a study without controllers sets nothing
    assert not applies(parameters[0], {"world": "empty", "systems": ["system1"]}, tmp_path)
    assert applies(parameters[0], template, tmp_path)


@pytest.mark.parametrize(
    ("table", "key"),
    [
        ({"target": "overrides", "low": 1.0}, "parameters.p.high"),
        (
            {"target": "overrides", "low": 1.0, "high": 2.0, "step": 0.5, "log": True},
            "parameters.p.step",
        ),
        ({"target": "overrides", "type": "int", "low": 1.5, "high": 3}, "parameters.p.low"),
        ({"target": "overrides", "choices": ["a"]}, "parameters.p.choices"),
        (
            {"target": "world_config", "low": 1.0, "high": 2.0, "systems": ["system1"]},
            "parameters.p.systems",
        ),
        ({"target": "overrides", "low": 1.0, "high": float("nan")}, "parameters.p.high"),
        (
            {"target": "controllers", "low": 1.0, "high": 2.0, "worlds": ["empty"]},
            "parameters.p.worlds",
        ),
        ({"target": "controller", "low": 1.0, "high": 2.0}, "parameters.p.target"),
    ],
)
def test_bad_tables_name_the_key(table, key):
    with pytest.raises(ValueError, match=rf"^{key.replace('.', '[.]')}:"):
        parse_parameter("p", table, fail)
