"""tasks/make_calibrated.py: the calibrated suites carry the fitted values and fresh seeds."""

from __future__ import annotations

import importlib.util
import tomllib
from pathlib import Path

from antnav.runs.suite import suite_from_data

ROOT = Path(__file__).resolve().parents[1]
BEST = {
    "overrides": {
        "system0": {"eta_r": 0.5, "monotony_quiet": "no_contact"},
        "system1": {"eta_r": 0.5, "monotony_quiet": "no_contact"},
    },
    "world_config": {"sensor_range": 6.0, "target_return": "first", "target_return_after": 900},
    "world_params": {"arena_side": 70.0, "target_side": 1.0},
}


def _module():
    spec = importlib.util.spec_from_file_location(
        "make_calibrated", ROOT / "tasks" / "make_calibrated.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_every_calibrated_suite_validates_with_the_fitted_values(tmp_path):
    make = _module()
    for name, spec in make.SUITES.items():
        text = make.suite(name, spec, BEST, Path("best.toml"))
        suite = suite_from_data(tomllib.loads(text), tmp_path / f"{name}.toml")
        world = spec["world"]
        assert suite.world_params == {world: {"arena_side": 70.0, "target_side": 1.0}}
        assert suite.world_config["target_return"] == "first"
        # System 2 gets System 1's fitted values (the fit had no System 2)
        for system in suite.systems:
            assert suite.overrides[system] == BEST["overrides"]["system1"]
        seeds = [run.spec.seed for run in suite.planned_runs()]
        # never a seed of the fit: screening from 1001, confirmation 1 ... 38
        assert min(seeds) == 2001 and not set(seeds) & set(range(1, 1100))
