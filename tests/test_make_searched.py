"""tasks/make_searched.py: study 3's values go on top of study 1's, per system and world."""

from __future__ import annotations

import importlib.util
import tomllib
from pathlib import Path

from antnav.runs.suite import suite_from_data

ROOT = Path(__file__).resolve().parents[1]
BASE = {
    "overrides": {
        "system0": {"eta_r": 0.3},
        "system1": {"eta_r": 0.5, "second_layer_wiring": "own"},
    },
    "world_config": {"sensor_range": 6.0, "target_return": "first", "target_return_after": 900},
    "world_params": {"arena_side": 70.0, "target_side": 1.0},
}
SEARCHED = {
    "overrides": {
        "system1": {"second_layer_wiring": "both"},
        "system2": {"second_layer_wiring": "both", "delta_t": 7, "psi_bar": 4},
    },
    "world_params": {"corridor_width": 5.0, "gap_beside_block": 3.0, "corner_angle": 45.0},
}


def _module():
    spec = importlib.util.spec_from_file_location(
        "make_searched", ROOT / "tasks" / "make_searched.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_searched_values_override_the_calibrated_ones_per_system(tmp_path):
    make = _module()
    values = make.merged(BASE, SEARCHED)
    sources = [Path("a/best.toml"), Path("b/best.toml")]
    suites = {
        name: suite_from_data(
            tomllib.loads(make.suite(name, spec, values, sources)), tmp_path / f"{name}.toml"
        )
        for name, spec in make.SUITES.items()
    }
    table1, table2 = suites["table1_searched"], suites["table2_searched"]
    # System 0: study 1's own values, and the readings searched for System 1 (model-wide)
    cycles = suites["cycles_searched"]
    assert cycles.systems == ("system0",) or list(cycles.systems) == ["system0"]
    assert cycles.overrides["system0"] == {"eta_r": 0.3, "second_layer_wiring": "both"}
    assert cycles.runs == 38 and cycles.iterations == 3000
    for suite in (table1, table2):
        assert "system0" not in suite.overrides
        # System 1: study 1's value where study 3 searched nothing, study 3's where it did
        assert suite.overrides["system1"] == {"eta_r": 0.5, "second_layer_wiring": "both"}
        # System 2 starts from System 1's fitted values (study 1 had no System 2)
        assert suite.overrides["system2"] == {
            "eta_r": 0.5,
            "second_layer_wiring": "both",
            "delta_t": 7,
            "psi_bar": 4,
        }
        assert suite.world_config["sensor_range"] == 6.0
        seeds = [run.spec.seed for run in suite.planned_runs()]
        assert min(seeds) == 4001 and not set(seeds) & set(range(1, 4001))
        assert suite.runs == 30 and suite.iterations == 150000
    # the corridor, gap and corner are risky's; the empty world takes only the sides
    assert table1.world_params == {"empty": {"arena_side": 70.0, "target_side": 1.0}}
    assert table2.world_params["risky"] == {
        "arena_side": 70.0,
        "target_side": 1.0,
        "corridor_width": 5.0,
        "gap_beside_block": 3.0,
        "corner_angle": 45.0,
    }
