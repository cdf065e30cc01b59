"""The physics-validation table (MODEL R26) on hand-made suites with known answers."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from antnav.claims import condition, physics
from antnav.runs.suite import load_suite

from .test_measure import in_memory, run

TASKS = Path(__file__).resolve().parents[2] / "tasks"


def suite_of(runs, name, drive="kinematic", world_config=None, claims=("C3",), iterations=100):
    data = in_memory(runs, name=name, iterations=iterations)
    data.suite["drive"] = drive
    data.suite["world_config"] = dict(world_config or {})
    return dataclasses.replace(data, claims={"empty": list(claims)})


def c3_runs(s1_collisions, s2_collisions, seeds=range(1, 9)):
    runs = []
    for seed in seeds:
        runs.append(run("system1", seed, collisions=range(s1_collisions), captures=range(5)))
        runs.append(run("system2", seed, collisions=range(s2_collisions), captures=range(5)))
    return runs


def test_conditions_are_drive_and_world_config_and_baselines_follow_the_rule():
    kin = suite_of(c3_runs(6, 2), "k")
    dyn = suite_of(c3_runs(6, 2), "d", drive="dynamic")
    half = suite_of(c3_runs(6, 2), "h", drive="dynamic", world_config={"physics_timestep": 0.0025})
    grouped = physics.conditions([kin, dyn, half])
    labels = [c.label for c in grouped]
    assert labels == ["kinematic", "dynamic", "dynamic, physics_timestep=0.0025"]
    baselines = [None if c.baseline is None else c.baseline.label for c in grouped]
    assert baselines == [None, "kinematic", "dynamic"]
    assert condition.wants_physics_table([kin, dyn]) and not condition.wants_physics_table([kin])
    # suites that differ only by their systems' brain overrides are not physics conditions
    tuned = suite_of(c3_runs(6, 2), "t")
    tuned.suite["overrides"] = {"system1": {"eta_r": 0.5}, "system2": {"eta_r": 0.5}}
    assert not condition.wants_physics_table([kin, tuned])
    # a calibrated suite (its world config and overrides) beside the defaults' suite: no
    # condition has a baseline among them, so no physics table; its twin on wheels has one
    calibrated = suite_of(c3_runs(6, 2), "c", world_config={"sensor_range": 17.8})
    calibrated.suite["overrides"] = tuned.suite["overrides"]
    assert not condition.wants_physics_table([kin, calibrated])
    wheels = suite_of(c3_runs(6, 2), "cw", drive="dynamic", world_config={"sensor_range": 17.8})
    wheels.suite["overrides"] = tuned.suite["overrides"]
    assert condition.wants_physics_table([kin, calibrated, wheels])


def test_c3_same_runs_agree_and_a_reversed_ratio_differs():
    kin = suite_of(c3_runs(6, 2), "k")
    same = suite_of(c3_runs(6, 2), "d", drive="dynamic")
    [c] = [
        c for c in physics.comparisons(physics.conditions([kin, same])) if "collisions" in c.column
    ]
    assert c.verdict == physics.AGREES and c.p is None and c.n == 8
    assert c.statistic == c.baseline_statistic == pytest.approx(3.0)
    flipped = suite_of(c3_runs(2, 6), "d", drive="dynamic")
    [c] = [
        c
        for c in physics.comparisons(physics.conditions([kin, flipped]))
        if "collisions" in c.column
    ]
    # 8 pairs, every log-ratio difference the same sign: exact two-sided p = 2 / 2^8
    assert c.p == pytest.approx(2 / 2**8) and c.verdict == physics.DIFFERS
    assert c.statistic == pytest.approx(1 / 3) and c.baseline_statistic == pytest.approx(3.0)
    captures = [
        c for c in physics.comparisons(physics.conditions([kin, flipped])) if "captures" in c.column
    ]
    assert captures[0].verdict == physics.AGREES  # equal captures everywhere


def c2_runs(stop: bool, seeds=range(1, 11)):
    """System 1 and 2 runs of 20 000 iterations with a monotony event at 100; collisions
    after it when not ``stop``."""
    runs = []
    for system in ("system1", "system2"):
        for seed in seeds:
            after = () if stop else (5000, 9000)
            runs.append(
                run(system, seed, iterations=20000, collisions=(50, *after), monotonies=(100,))
            )
    return runs


def test_c2_mcnemar_on_runs_whose_collisions_stop():
    base = suite_of(c2_runs(stop=True), "b", claims=("C2",), iterations=20000)
    worse = suite_of(
        c2_runs(stop=False), "w", "kinematic", {"proximity_noise": 0.1}, ("C2",), 20000
    )
    compared = physics.comparisons(physics.conditions([base, worse]))
    assert [c.column for c in compared] == ["C2 collisions stop (S1)", "C2 collisions stop (S2)"]
    for c in compared:
        # 10 discordant pairs, all one way: exact McNemar p = 2 · 0.5^10
        assert c.n == 10 and c.statistic == 0.0 and c.baseline_statistic == 1.0
        assert c.p == pytest.approx(2 * 0.5**10) and c.verdict == physics.DIFFERS


def test_unpaired_runs_are_not_tested():
    kin = suite_of(c3_runs(6, 2, seeds=range(1, 5)), "k")
    dyn = suite_of(c3_runs(6, 2, seeds=range(10, 14)), "d", drive="dynamic")
    compared = physics.comparisons(physics.conditions([kin, dyn]))
    assert {c.verdict for c in compared} == {physics.UNTESTED} and all(c.n == 0 for c in compared)


def test_physics_files_have_one_row_per_condition_and_the_cells(tmp_path):
    kin = suite_of(c3_runs(6, 2), "k")
    dyn = suite_of(c3_runs(2, 6), "d", drive="dynamic")
    md, table = physics.write_physics([kin, dyn], tmp_path)
    text = md.read_text()
    lines = [line for line in text.splitlines() if line.startswith("| kinematic")]
    assert len(lines) == 1 and "C3 collisions S1/S2" in text
    assert "| dynamic | kinematic | C3 collisions S1/S2 | 8 | 0.333 | 3 |" in text
    rows = table.read_text().splitlines()
    assert rows[0].startswith("kind,condition,measure")
    assert sum(r.startswith("paired,") for r in rows) == 2
    assert sum(r.startswith("claim,") for r in rows) == 4  # 2 conditions x 2 columns


def test_cell_text_gives_verdict_statistic_interval_and_n():
    kin = suite_of(c3_runs(6, 2), "k")
    row = physics.key_rows([kin])["C3 collisions S1/S2"]
    text = physics.cell_text(row)
    assert text.startswith(row.verdict + ": 3, n 8") or text.startswith(row.verdict + ": 3 [")
    assert physics.cell_text(None) == "–"


# -- the study's suite files -------------------------------------------------------------

KINEMATIC_RATE = 20000.0
#: the dynamic drive's planned robot-iterations per CPU-second by physics step (None: 0.005 s)
DYNAMIC_RATE = {None: 2800.0, 0.0025: 2000.0, 0.01: 5000.0, 0.02: 7000.0}


def test_physics_suites_load_share_their_runs_and_fit_four_cpu_hours():
    files = sorted((TASKS / "physics").glob("*.toml"))
    assert len(files) == 34
    suites = [load_suite(f) for f in files]
    seconds = 0.0
    kinds: dict[str, set] = {}
    for suite in suites:
        kind = "table1" if suite.name.startswith("physics_table1") else "cycles"
        plan = tuple((r.spec.seed, r.spec.start, r.spec.system) for r in suite.planned_runs())
        kinds.setdefault(kind, set()).add((plan, suite.iterations))
        step = suite.world_config.get("physics_timestep")
        rate = KINEMATIC_RATE if suite.drive == "kinematic" else DYNAMIC_RATE[step]
        seconds += len(suite.planned_runs()) * suite.iterations / rate
    # every suite of a kind runs the same seeds, starts and lengths: paired by run
    assert all(len(plans) == 1 for plans in kinds.values())
    assert 3.0 * 3600 < seconds < 4.0 * 3600  # the header's 3.9 CPU-hours
    conditions = {
        physics.Condition(s.drive, tuple(sorted(s.world_config.items())), "") for s in suites
    }
    assert len(conditions) == 17


def test_dynamic_suites_are_the_kinematic_ones_on_wheels():
    for name in ("table2", "cycles"):
        kin = load_suite(TASKS / f"{name}.toml", check_worlds=False, check_brain=False)
        dyn = load_suite(TASKS / f"{name}_dynamic.toml", check_worlds=False, check_brain=False)
        assert dyn.drive == "dynamic" and kin.drive == "kinematic"
        same = [dataclasses.replace(r.spec, drive="dynamic") for r in kin.planned_runs()]
        assert same == [r.spec for r in dyn.planned_runs()]
        assert dyn.claims == kin.claims


# -- end to end: antnav report over saved suites of both drives ---------------------------


def write_drive_suite(out, drive, poses_of, runs=8, iterations=1200, collisions=(10, 100)):
    """A System 0 suite (claim C1) of ``drive`` whose run i has poses_of(i) and collisions."""
    from antnav.runs.layout import run_dir_of
    from antnav.runs.results import write_run
    from antnav.runs.spec import RunResult, RunSpec, count_events
    from tests.synthetic import events_at, suite_json, write_suite

    suite = suite_json(f"c_{drive}", "empty", ["system0"], runs, iterations, claims=["C1"])
    suite["drive"] = drive
    write_suite(out, suite, {})
    for i in range(runs):
        events = events_at(collisions=collisions)
        spec = RunSpec("empty", "system0", drive, suite["seeds"][i], i % 3, iterations)
        result = RunResult(spec, events, poses_of(i), count_events(events), 0.5, {}, 1)
        write_run(run_dir_of(out, "empty", "system0", i), result, extra={"run_index": i})
    return out


@pytest.mark.slow
def test_report_over_both_drives_writes_the_table_and_the_overlay(tmp_path):
    from matplotlib.image import imread

    from antnav.report.render import report_many
    from tests.synthetic import circle_poses, line_poses

    kin = write_drive_suite(tmp_path / "kin", "kinematic", lambda i: circle_poses(1200, 40))
    dyn = write_drive_suite(tmp_path / "dyn", "dynamic", lambda i: line_poses(1200))
    [first, _] = report_many([kin, dyn], out=tmp_path / "out")
    names = sorted(p.name for p in first.claims)
    assert names == [
        "claims.csv",
        "claims.md",
        "drives_trajectory.png",
        "physics.csv",
        "physics.md",
    ]
    text = (tmp_path / "out" / "physics.md").read_text()
    # kinematic: all 8 runs cycle (circles, no contact in the last 1000 iterations); dynamic:
    # none (a line); 8 discordant pairs: exact McNemar p = 2 / 2^8
    assert (
        "| dynamic | kinematic | C1 cycle (S0) | 8 | 0 | 1 | exact McNemar | 0.00781 | differs |"
        in text
    )
    image = imread(tmp_path / "out" / "drives_trajectory.png")
    assert image.shape[0] > 500 and image.shape[1] > 500
    # one suite alone: no physics table
    [alone] = report_many([kin], out=tmp_path / "alone")
    assert sorted(p.name for p in alone.claims) == ["claims.csv", "claims.md"]


def test_fewer_than_eight_pairs_are_not_tested_even_when_every_pair_differs():
    kin = suite_of(c3_runs(6, 2, seeds=range(1, 8)), "k")
    dyn = suite_of(c3_runs(2, 6, seeds=range(1, 8)), "d", drive="dynamic")
    [c] = [c for c in physics.comparisons(physics.conditions([kin, dyn])) if "coll" in c.column]
    # 7 pairs all one way: p = 2 / 2^7 = 0.0156, which can never be < 0.01
    assert c.n == 7 and c.p == pytest.approx(2 / 2**7) and c.verdict == physics.UNTESTED


def test_per_run_counts_a_doubled_count_differs_and_an_equal_one_agrees(tmp_path):
    seeds = range(1, 11)
    kin = suite_of(c3_runs(6, 2, seeds), "k")
    dyn = suite_of(c3_runs(12, 2, seeds), "d", drive="dynamic")
    found = {c.column: c for c in physics.count_comparisons(physics.conditions([kin, dyn]))}
    assert set(found) == {
        f"{m} per run ({s})" for m in ("collisions", "captures") for s in ("system1", "system2")
    }
    doubled = found["collisions per run (system1)"]
    # 10 pairs, every difference log(13) − log(7) > 0: exact two-sided p = 2 / 2^10
    assert doubled.n == 10 and doubled.statistic == 12.0 and doubled.baseline_statistic == 6.0
    assert doubled.p == pytest.approx(2 / 2**10) and doubled.verdict == physics.DIFFERS
    same = found["collisions per run (system2)"]
    assert same.p is None and same.verdict == physics.AGREES and same.statistic == 2.0
    text = physics.write_physics([kin, dyn], tmp_path)[0].read_text()
    assert "| dynamic | kinematic | collisions per run (system1) | 10 | 12 | 6 | 2 |" in text
    # the claim's ratio moved too (3 → 6), so the claims table says so independently
    assert "| dynamic | kinematic | C3 collisions S1/S2 | 10 | 6 | 3 |" in text


def test_per_run_counts_with_few_pairs_are_not_tested():
    kin = suite_of(c3_runs(6, 2, range(1, 6)), "k")
    dyn = suite_of(c3_runs(12, 2, range(1, 6)), "d", drive="dynamic")
    compared = physics.count_comparisons(physics.conditions([kin, dyn]))
    assert compared and {c.verdict for c in compared} == {physics.UNTESTED}
    assert {c.n for c in compared} == {5}


def test_a_dynamic_twin_with_a_shared_config_is_compared_with_its_kinematic_suite():
    """A calibrated suite and its twin on wheels share a world config that is no physics
    condition: with no unchanged dynamic suite given, the drives are what is compared."""
    config = {"sensor_range": 6.0}
    kin = suite_of(c3_runs(6, 2), "k", world_config=config)
    dyn = suite_of(c3_runs(2, 6), "d", drive="dynamic", world_config=config)
    grouped = physics.conditions([kin, dyn])
    compared = physics.comparisons(grouped)
    assert {c.baseline for c in compared} == {"kinematic, sensor_range=6.0"}
    [c] = [c for c in compared if "collisions" in c.column]
    assert c.condition == "dynamic, sensor_range=6.0" and c.verdict == physics.DIFFERS
    assert physics.count_comparisons(grouped)
    # with the unchanged dynamic drive among the suites, the config is a condition of it
    plain = suite_of(c3_runs(2, 6), "p", drive="dynamic")
    compared = physics.comparisons(physics.conditions([kin, dyn, plain]))
    assert {c.baseline for c in compared if c.condition.startswith("dynamic, ")} == {"dynamic"}
