"""tasks/make_calibrated.py: the calibrated suites carry the fitted values and fresh seeds;
a later study's values go on top of an earlier one's, per system and per world."""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest

from antnav.runs.suite import suite_from_data
from tests.tasks import task_script

ROOT = Path(__file__).resolve().parents[1]
BEST = {
    "overrides": {
        "system0": {"eta_r": 0.5, "monotony_quiet": "no_contact"},
        "system1": {"eta_r": 0.5, "monotony_quiet": "no_contact"},
    },
    "world_config": {"sensor_range": 6.0, "target_return": "first", "target_return_after": 900},
    "world_params": {"arena_side": 70.0, "target_side": 1.0},
}


def test_every_calibrated_suite_validates_with_the_fitted_values(tmp_path):
    make = task_script("make_calibrated.py")
    values = make.merged([BEST])
    for name, spec in make.SUITES.items():
        text = make.suite(name, spec, values, [Path("best.toml")])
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


@pytest.mark.parametrize(
    ("suffix", "seed", "sources"),
    [
        ("calibrated", 2001, ["results/studies/table1_fit/best.toml"]),
        (
            "searched",
            4001,
            ["results/studies/table1_fit/best.toml", "results/studies/table2_search/best.toml"],
        ),
    ],
)
def test_the_committed_suites_are_the_scripts_output(suffix, seed, sources):
    make = task_script("make_calibrated.py")
    sources = [Path(s) for s in sources]
    values = make.merged([tomllib.loads((ROOT / s).read_text()) for s in sources])
    for reference, spec in make.SUITES.items():
        name = f"{reference}_{suffix}"
        assert (ROOT / "tasks" / f"{name}.toml").read_text() == make.suite(
            name, spec, values, sources, seed
        )
        dynamic = f"{name}_dynamic"
        assert (ROOT / "tasks" / f"{dynamic}.toml").read_text() == make.suite(
            dynamic, spec, values, sources, seed, drive="dynamic"
        )


def test_a_dynamic_suite_plans_the_kinematic_suites_runs_on_wheels(tmp_path):
    """What the physics report pairs: same systems, seeds, starts, lengths and values."""
    make = task_script("make_calibrated.py")
    values = make.merged([BEST, SEARCHED])
    for name, spec in make.SUITES.items():
        planned = {}
        for drive in ("kinematic", "dynamic"):
            text = make.suite(name, spec, values, [Path("best.toml")], drive=drive)
            suite = suite_from_data(tomllib.loads(text), tmp_path / f"{name}_{drive}.toml")
            assert {run.spec.drive for run in suite.planned_runs()} == {drive}
            planned[drive] = [
                (r.spec.system, r.spec.seed, r.spec.start, r.spec.iterations, r.spec.overrides)
                for r in suite.planned_runs()
            ]
        assert planned["dynamic"] == planned["kinematic"]
        assert len(planned["dynamic"]) == spec["runs"] * len(spec["systems"])


def test_fewer_runs_on_wheels_are_the_first_of_the_kinematic_runs(tmp_path):
    make = task_script("make_calibrated.py")
    best = tmp_path / "best.toml"
    best.write_text(make.dumps(BEST))
    argv = ["--dynamic", "--runs", "12", "--dynamic-runs", "5", "--name", "x", str(best)]
    assert make.main([*argv, "--out", str(tmp_path)]) == 0

    def runs(name):
        suite = suite_from_data(tomllib.loads((tmp_path / f"{name}.toml").read_text()), best)
        return [(r.spec.system, r.spec.seed, r.spec.start) for r in suite.planned_runs()]

    for table in ("table1", "table2"):
        wheels, placed = runs(f"{table}_x_dynamic"), runs(f"{table}_x")
        assert (len(wheels), len(placed)) == (10, 24)  # two systems each
        for system in ("system1", "system2"):
            first = [r for r in placed if r[0] == system][:5]
            assert [r for r in wheels if r[0] == system] == first
    assert len(runs("cycles_x_dynamic")) == len(runs("cycles_x")) == 38  # System 0 keeps its
    with pytest.raises(SystemExit) as stop:
        make.main(["--dynamic", "--runs", "12", "--dynamic-runs", "13", str(best)])
    assert stop.value.code == 2


SEARCHED = {
    "overrides": {
        "system1": {"eta_r": 0.7, "second_layer_wiring": "both"},
        "system2": {"eta_r": 0.7, "second_layer_wiring": "both", "delta_t": 7, "psi_bar": 4},
    },
    "world_params": {"corridor_width": 5.0, "gap_beside_block": 3.0, "corner_angle": 45.0},
}


def test_a_later_studys_values_go_on_top_per_system_and_world(tmp_path):
    make = task_script("make_calibrated.py")
    values = make.merged([BEST, SEARCHED])
    sources = [Path("a/best.toml"), Path("b/best.toml")]
    suites = {
        name: suite_from_data(
            tomllib.loads(make.suite(name, spec, values, sources, seed=4001)),
            tmp_path / f"{name}.toml",
        )
        for name, spec in make.SUITES.items()
    }
    cycles, table1, table2 = suites["cycles"], suites["table1"], suites["table2"]
    # System 0 was not searched: its own fitted values, and the readings searched for
    # System 1 (model-wide), not System 2's own
    assert cycles.overrides["system0"] == {
        "eta_r": 0.7,
        "monotony_quiet": "no_contact",
        "second_layer_wiring": "both",
    }
    for suite in (table1, table2):
        assert "system0" not in suite.overrides
        assert suite.overrides["system1"] == {
            "eta_r": 0.7,
            "monotony_quiet": "no_contact",
            "second_layer_wiring": "both",
        }
        assert suite.overrides["system2"] == {
            **suite.overrides["system1"],
            "delta_t": 7,
            "psi_bar": 4,
        }
        assert suite.world_config["sensor_range"] == 6.0
    for suite in suites.values():
        seeds = [run.spec.seed for run in suite.planned_runs()]
        assert min(seeds) == 4001 and not set(seeds) & set(range(1, 4001))
    # the corridor, gap and corner are risky's; the empty world takes only the sides
    assert table1.world_params == {"empty": {"arena_side": 70.0, "target_side": 1.0}}
    assert table2.world_params["risky"] == {
        "arena_side": 70.0,
        "target_side": 1.0,
        "corridor_width": 5.0,
        "gap_beside_block": 3.0,
        "corner_angle": 45.0,
    }


def test_a_study_of_both_worlds_gives_each_world_its_own_parameters(tmp_path):
    # The joint study (issue 21) writes [world_params.empty] and [world_params.risky].
    make = task_script("make_calibrated.py")
    joint = {
        "overrides": {"system1": {"eta_r": 0.7}},
        "world_params": {
            "empty": {"arena_side": 50.0, "target_side": 1.5},
            "risky": {"arena_side": 62.0, "target_side": 1.5, "corridor_width": 8.0},
        },
    }
    stage2 = {"overrides": {"system2": {"delta_t": 30}}}
    values = make.merged([joint, stage2])
    for name, spec in make.SUITES.items():
        text = make.suite(name, spec, values, [Path("a.toml"), Path("b.toml")], 9001, runs=60)
        suite = suite_from_data(tomllib.loads(text), tmp_path / f"{name}.toml")
        world = spec["world"]
        assert suite.world_params == {world: joint["world_params"][world]}
        assert suite.runs == (38 if name == "cycles" else 60)
        if "system2" in suite.systems:
            assert suite.overrides["system2"] == {"eta_r": 0.7, "delta_t": 30}
