"""The antnav command line end to end, on tiny runs."""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from antnav.cli import build_parser, main, parse_set

ROOT = Path(__file__).resolve().parents[2]
TIMING = ("wall_seconds", "robot_iterations_per_second")


def antnav(*args, cwd=None):
    """Run the installed console script's code in a fresh interpreter."""
    return subprocess.run(
        [sys.executable, "-m", "antnav.cli", *map(str, args)],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=300,
    )


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("run") / "a"
    code = main(
        [
            "run",
            "--world",
            "empty",
            "--system",
            "system1",
            "--iterations",
            "400",
            "--seed",
            "4",
            "--start",
            "2",
            "--set",
            "lambda0=150",
            "--out",
            str(out),
        ]
    )
    assert code == 0
    return out


def test_run_writes_the_files_described(run_dir):
    for name in (
        "summary.json",
        "events.csv",
        "trajectory.npz",
        "trajectory.png",
        "learning.png",
        "world.json",
    ):
        assert (run_dir / name).is_file(), name
    summary = json.loads((run_dir / "summary.json").read_text())
    for key in (
        "world",
        "system",
        "drive",
        "seed",
        "start",
        "iterations",
        "collisions",
        "captures",
        "monotonies",
        "wall_seconds",
        "config",
    ):
        assert key in summary
    assert (summary["world"], summary["system"], summary["drive"]) == (
        "empty",
        "system1",
        "kinematic",
    )
    assert (summary["seed"], summary["start"], summary["iterations"]) == (4, 2, 400)
    assert summary["config"]["brain"]["lambda0"] == 150.0
    assert summary["overrides"] == {"lambda0": 150}
    assert summary["config"]["world"]["sensor_range"] == 8.0
    with (run_dir / "events.csv").open() as handle:
        header, *rows = list(csv.reader(handle))
    assert header == ["iteration", "kind", "x", "y", "object"]
    kinds = [row[1] for row in rows]
    assert len(rows) == summary["collisions"] + summary["captures"] + summary["monotonies"]
    assert summary["collisions"] == kinds.count("collision")
    assert summary["captures"] == kinds.count("capture")
    assert summary["monotonies"] == kinds.count("monotony")
    with np.load(run_dir / "trajectory.npz", allow_pickle=False) as data:
        assert data["poses"].shape == (401, 3)


def test_same_seed_gives_identical_files(run_dir, tmp_path):
    out = tmp_path / "b"
    assert (
        main(
            [
                "run",
                "--system",
                "system1",
                "--iterations",
                "400",
                "--seed",
                "4",
                "--start",
                "2",
                "--set",
                "lambda0=150",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    for name in ("events.csv", "trajectory.npz"):
        assert (out / name).read_bytes() == (run_dir / name).read_bytes()
    a = json.loads((run_dir / "summary.json").read_text())
    b = json.loads((out / "summary.json").read_text())
    for key in TIMING:
        a.pop(key), b.pop(key)
    assert a == b


def test_report_of_a_run_redraws_its_figures(run_dir, capsys):
    (run_dir / "trajectory.png").unlink()
    assert main(["report", str(run_dir)]) == 0
    assert (run_dir / "trajectory.png").is_file()


@pytest.mark.slow  # over 5 CPU-s (measured 2026-12-24)
def test_smoke_suite_then_report(tmp_path):
    out = tmp_path / "smoke"
    done = antnav(
        "suite", ROOT / "tasks" / "smoke.toml", "--out", out, "--workers", "2", "--no-report"
    )
    assert done.returncode == 0, done.stderr
    assert "9 runs done" in done.stdout
    assert not (out / "report.md").exists()
    report = antnav("report", out)
    assert report.returncode == 0, report.stderr
    text = (out / "report.md").read_text()
    assert "| system0 | 3 |" in text and "Mann–Whitney U" in text
    with (out / "table.csv").open() as handle:
        rows = list(csv.DictReader(handle))
    extra = {"collisions_last_third", "collisions_after_last_monotony"}
    assert {r["metric"] for r in rows} - extra == {"collisions", "captures", "monotonies"}
    rows = [r for r in rows if r["metric"] not in extra]
    assert {(r["system"], r["metric"]) for r in rows} == {
        (s, m)
        for s in ("system0", "system1", "system2")
        for m in ("collisions", "captures", "monotonies")
    }
    for row in rows:  # the table's means are the runs' means
        summaries = [
            json.loads(p.read_text())
            for p in (out / "empty" / row["system"]).glob("run_*/summary.json")
        ]
        assert float(row["mean"]) == pytest.approx(np.mean([s[row["metric"]] for s in summaries]))
    figures = sorted(p.name for p in (out / "figures").glob("*.png"))
    assert "empty_mean_curves.png" in figures
    assert "empty_system2_run000_trajectory.png" in figures
    assert "empty_system2_run000_learning.png" in figures
    # the claims over this suite: smoke names none, so they are inferred from its world
    # (empty) and systems (0, 1, 2): C1 (and C1b beside it), C2, C3; C4 and C5 need the
    # risky world
    assert f"claims: {out / 'claims.md'}" in report.stdout
    with (out / "claims.csv").open() as handle:
        claims = list(csv.DictReader(handle))
    assert {r["claim"] for r in claims if r["suite"] == "smoke"} == {"C1", "C1b", "C2", "C3"}
    assert {r["verdict"] for r in claims if r["claim"] in ("C4", "C5")} == {"not measured"}
    assert "inferred from its world and systems" in (out / "claims.md").read_text()


SUITE = """world = "empty"
systems = ["system1"]
runs = 2
iterations = 10
"""


@pytest.mark.parametrize(
    ("change", "key"),
    [
        ("colour = 3", "colour"),
        ('runs = "two"', "runs"),
        ('world = "atlantis"', "world"),
        ('systems = ["system5"]', "systems[0]"),
        ("runs = 0", "runs"),
        ("iterations = -5", "iterations"),
    ],
)
def test_bad_suite_exits_2_naming_file_and_key_and_writes_nothing(tmp_path, capsys, change, key):
    name = change.split("=")[0].strip()
    lines = [line for line in SUITE.splitlines() if line.split("=")[0].strip() != name]
    path = tmp_path / "bad.toml"
    path.write_text("\n".join([*lines, change]) + "\n")
    out = tmp_path / "out"
    assert main(["suite", str(path), "--out", str(out)]) == 2
    error = capsys.readouterr().err
    assert f"{path}: {key}: " in error
    assert len(error.strip().splitlines()) == 1
    assert not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.toml"]


def test_bad_flags_exit_2_with_a_message(tmp_path, capsys):
    out = tmp_path / "x"
    assert (
        main(["run", "--iterations", "5", "--seed", "1", "--set", "nope=1", "--out", str(out)]) == 2
    )
    assert "--set nope: unknown brain config key" in capsys.readouterr().err
    assert (
        main(["run", "--iterations", "5", "--seed", "1", "--world", "atlantis", "--out", str(out)])
        == 2
    )
    assert "--world 'atlantis'" in capsys.readouterr().err
    assert main(["run", "--iterations", "5", "--seed", "1", "--start", "9", "--out", str(out)]) == 2
    assert "--start 9" in capsys.readouterr().err
    assert main(["report", str(tmp_path)]) == 2
    assert not out.exists()
    with pytest.raises(SystemExit) as caught:
        main(["run", "--iterations", "0", "--seed", "1"])
    assert caught.value.code == 2


def test_set_values_are_read_as_toml():
    assert parse_set(["phi=0.4", "proud_neurons=false", "delta_t=12", "name=abc"]) == {
        "phi": 0.4,
        "proud_neurons": False,
        "delta_t": 12,
        "name": "abc",
    }


def test_set_takes_the_reading_switches_as_bare_words(tmp_path):
    values = [
        "second_layer_wiring=both",
        "monotony_quiet=no_contact",
        "adaptation_cases=as_written",
    ]
    assert parse_set([*values, "proud_literal_complete=true"]) == {
        "second_layer_wiring": "both",
        "monotony_quiet": "no_contact",
        "adaptation_cases": "as_written",
        "proud_literal_complete": True,
    }
    out = tmp_path / "r22"
    args = ["run", "--iterations", "5", "--seed", "1", "--out", str(out)]
    assert main([*args, "--set", "monotony_quiet=no_contact"]) == 0
    brain = json.loads((out / "summary.json").read_text())["config"]["brain"]
    assert brain["monotony_quiet"] == "no_contact" and brain["second_layer_wiring"] == "own"


def test_a_bad_reading_switch_exits_2_listing_the_choices(tmp_path, capsys):
    out = tmp_path / "x"
    args = ["run", "--iterations", "5", "--seed", "1", "--out", str(out)]
    assert main([*args, "--set", "second_layer_wiring=crossed"]) == 2
    err = capsys.readouterr().err
    assert "--set second_layer_wiring: " in err and "one of 'own', 'both'" in err
    assert not out.exists()


def test_every_flag_is_documented_in_help():
    parser = build_parser()
    commands = parser._subparsers._group_actions[0].choices
    assert set(commands) >= {"demo", "run", "suite", "report", "view"}
    for name, sub in commands.items():
        text = sub.format_help()
        for action in sub._actions:
            for flag in action.option_strings:
                assert flag in text, (name, flag)
            if action.option_strings and action.help is None:
                pytest.fail(f"antnav {name} {action.option_strings[0]} has no help")
    run_help = commands["run"].format_help()
    for flag in (
        "--world",
        "--system",
        "--iterations",
        "--seed",
        "--drive",
        "--start",
        "--set",
        "--out",
        "--record",
    ):
        assert flag in run_help
    suite_help = commands["suite"].format_help()
    for flag in ("--workers", "--backend", "--address", "--resume"):
        assert flag in suite_help


def test_failed_runs_exit_1_listing_them(tmp_path, capsys, monkeypatch):
    import antnav.world

    real = antnav.world.Simulation

    class Broken(real):
        def sense_world(self):  # a robot's part of a sense, in a batch (WorldBatch)
            if self.iteration == 5:
                raise RuntimeError("sensor unplugged")
            return super().sense_world()

    monkeypatch.setattr(
        antnav.world,
        "Simulation",
        lambda spec, drive, start, config, seed=None: (Broken if start == 0 else real)(
            spec, drive=drive, start=start, config=config, seed=seed
        ),
    )
    path = tmp_path / "s.toml"
    path.write_text(SUITE)
    out = tmp_path / "out"
    assert main(["suite", str(path), "--out", str(out), "--workers", "1"]) == 1
    error = capsys.readouterr().err
    assert "1 runs failed" in error
    assert "empty/system1/run_000: RuntimeError: sensor unplugged" in error
    assert (out / "empty/system1/run_001/summary.json").is_file()
    assert (out / "report.md").is_file()  # the finished run is still reported


def test_world_set_changes_the_world(tmp_path):
    out = tmp_path / "slow"
    assert (
        main(
            [
                "run",
                "--iterations",
                "30",
                "--seed",
                "1",
                "--world-set",
                "speed=0.14",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    with np.load(out / "trajectory.npz", allow_pickle=False) as data:
        poses = data["poses"]
    steps = np.hypot(*np.diff(poses[:, :2], axis=0).T)
    assert np.median(steps) == pytest.approx(0.14)  # half the paper's v = 0.28 u
    summary = json.loads((out / "summary.json").read_text())
    assert summary["world_config"] == {"speed": 0.14}
    assert summary["config"]["world"]["speed"] == 0.14


def test_bad_world_set_exits_2(tmp_path, capsys):
    out = tmp_path / "x"
    assert (
        main(
            [
                "run",
                "--iterations",
                "5",
                "--seed",
                "1",
                "--world-set",
                "gravity=0",
                "--out",
                str(out),
            ]
        )
        == 2
    )
    assert "--world-set gravity: unknown world config key" in capsys.readouterr().err
    assert not out.exists()


def test_world_param_builds_the_world_the_run_uses(tmp_path):
    out = tmp_path / "big"
    args = ["run", "--iterations", "40", "--seed", "1", "--out", str(out)]
    params = ["--world-param", "arena_side=60", "--world-param", "target_side=1"]
    assert main([*args, *params]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["world_params"] == {"arena_side": 60, "target_side": 1}
    # every parameter actually used, defaults included (MODEL R25)
    assert summary["config"]["world_params"] == {
        "arena_side": 60.0,
        "target_side": 1.0,
        "targets": [[-0.25, 0.25], [0.25, -0.25]],
    }
    world = json.loads((out / "world.json").read_text())
    assert world["params"] == summary["config"]["world_params"]
    east = next(o for o in world["objects"] if o["name"] == "wall_east")
    assert min(x for x, _ in east["footprint"]) == pytest.approx(30.0)  # inner face at L/2
    target = next(o for o in world["objects"] if o["name"] == "target_0")
    xs = [x for x, _ in target["footprint"]]
    assert (min(xs), max(xs)) == pytest.approx((-15.5, -14.5))  # −L/4 ± 0.5 u
    # the default run's files say the shipped geometry, in the same keys
    default = tmp_path / "default"
    assert main(["run", "--iterations", "5", "--seed", "1", "--out", str(default)]) == 0
    assert json.loads((default / "summary.json").read_text())["world_params"] == {}
    assert json.loads((default / "world.json").read_text())["params"]["arena_side"] == 40.0


@pytest.mark.parametrize(
    ("world", "param", "message"),
    [
        ("empty", "arena_side=20", "--world-param arena_side: 20 u is outside its range 30..100"),
        ("empty", "arena_side=nan", "--world-param arena_side: must be a finite number"),
        ("empty", "arena_side=wide", "--world-param arena_side: expected a number"),
        ("empty", "colour=3", "--world-param colour: unknown parameter of world 'empty'"),
        ("empty", "sensor_range=6", "--world-param sensor_range: is a world config value"),
        (
            "empty",
            "targets=[[0.5,0]]",
            "--world-param targets: target 0 at (0.5, 0) L does not fit",
        ),
        ("risky", "corridor_width=3", "--world-param corridor_width: 3 u is outside its range"),
        ("risky", "gap_beside_block=7", "--world-param gap_beside_block: 7 u is outside"),
        ("risky", "corner_angle=120", "--world-param corner_angle: 120 degrees is outside"),
        ("rich", "arena_side=50", "--world-param arena_side: world 'rich' is an MJCF file"),
    ],
)
def test_bad_world_param_exits_2_naming_the_key_and_writes_nothing(
    tmp_path, capsys, world, param, message
):
    out = tmp_path / "x"
    args = ["run", "--world", world, "--iterations", "5", "--seed", "1", "--out", str(out)]
    assert main([*args, "--world-param", param]) == 2
    error = capsys.readouterr().err
    assert message in error
    assert len(error.strip().splitlines()) == 1  # one message
    assert not out.exists()


def test_report_exit_codes(tmp_path, capsys):
    from tests.synthetic import table_suite

    folder = table_suite(tmp_path / "s", "s", "empty", [3, 4, 5], [6, 8, 10])
    # a flag naming a run the suite does not have: exit 2, nothing written
    assert main(["report", str(folder), "--example-run", "99"]) == 2
    err = capsys.readouterr().err
    assert "--example-run 99: example run 99 is not a run of suite 's'" in err
    assert "runs 0…2" in err
    assert not (folder / "report.md").exists() and not (folder / "claims.md").exists()
    # a corrupt run: reported without it, named on stderr, exit 1
    summary = folder / "empty" / "system1" / "run_002" / "summary.json"
    summary.write_text(summary.read_text().replace('"collisions": 5', '"collisions": "five"'))
    assert main(["report", str(folder), "--out", str(tmp_path / "out")]) == 1
    captured = capsys.readouterr()
    assert f"{summary}: collisions: expected a whole number >= 0, got 'five'" in captured.err
    assert f"claims: {tmp_path / 'out' / 'claims.md'}" in captured.out
    assert not (folder / "report.md").exists()  # --out: nothing written into the suite
    # a suite.json that is not JSON: exit 2 naming it
    (folder / "suite.json").write_text("{")
    assert main(["report", str(folder)]) == 2
    assert f"{folder / 'suite.json'}: cannot read" in capsys.readouterr().err


@pytest.mark.slow
def test_a_suite_writes_its_claims_with_its_report(tmp_path, capsys):
    suite = tmp_path / "tiny.toml"
    suite.write_text(
        'world = "empty"\nsystems = ["system1", "system2"]\nruns = 2\niterations = 60\n'
        'claims = ["C3"]\n'
    )
    out = tmp_path / "tiny"
    assert main(["suite", str(suite), "--out", str(out), "--workers", "1", "--no-progress"]) == 0
    printed = capsys.readouterr().out
    assert f"claims: {out / 'claims.md'}" in printed
    with (out / "claims.csv").open() as handle:
        rows = list(csv.DictReader(handle))
    # the suite names C3 only: every other claim is measured by no suite
    assert {r["claim"] for r in rows if r["suite"] != "–"} == {"C3"}
    assert {r["note"] for r in rows if r["suite"] == "–"} == {"no suite given measures this claim"}
    # and its runs of 60 iterations are too short for C3's verdicts (issue 22)
    c3 = [r for r in rows if r["claim"] == "C3"]
    assert {r["verdict"] for r in c3} == {"not measured"}
    # the paper's rows say why; the orbit rows beside them (issue 25) leave short runs out
    paper_rows = [r for r in c3 if not r["measure"].startswith(("orbits", "orbit-free"))]
    assert len(paper_rows) == 8 and len(c3) == 13
    assert all(r["note"].startswith("runs shorter than") for r in paper_rows)
    assert all(
        "short runs left out" in r["note"] for r in c3 if r["measure"].startswith("orbits: fr")
    )


@pytest.mark.parametrize(
    ("setting", "problem"),
    [
        ("dead_sensor=99", "--world-set dead_sensor: world config: dead_sensor must be an integer"),
        ("colour_misread=2", "--world-set colour_misread: world config: colour_misread must be"),
        ("robot_mass=0", "--world-set robot_mass: world config: robot_mass must be a number"),
    ],
)
def test_bad_physics_condition_exits_2_naming_the_key(tmp_path, capsys, setting, problem):
    out = tmp_path / "x"
    args = ["run", "--iterations", "5", "--seed", "1", "--world-set", setting, "--out", str(out)]
    assert main(args) == 2
    assert problem in capsys.readouterr().err
    assert not out.exists()


def test_bad_physics_condition_in_a_suite_exits_2(tmp_path, capsys):
    suite = tmp_path / "bad.toml"
    suite.write_text(
        'name = "bad"\nworld = "empty"\nsystems = ["system0"]\nruns = 1\niterations = 10\n'
        "[world_config]\nwheel_noise = 0.9\n"
    )
    out = tmp_path / "out"
    assert main(["suite", str(suite), "--out", str(out)]) == 2
    assert "world_config.wheel_noise: world config: wheel_noise must be" in capsys.readouterr().err
    assert not out.exists()


def test_a_run_records_the_noise_seed_it_used(tmp_path):
    from antnav.world.conditions import run_noise_seed

    out = tmp_path / "noisy"
    args = ["run", "--iterations", "5", "--seed", "4", "--out", str(out)]
    assert main([*args, "--world-set", "proximity_noise=0.1"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["noise_seed_used"] == run_noise_seed(0, 4) != 0


# --- MUJOCO_GL (issue 22, item 1) -------------------------------------------------------


def _with_gl(value: str, *args, cwd=None):
    import os

    unset = ("DISPLAY", "WAYLAND_DISPLAY", "PYOPENGL_PLATFORM")
    env = {k: v for k, v in os.environ.items() if k not in unset}
    env["MUJOCO_GL"] = value
    return subprocess.run(
        [sys.executable, "-m", "antnav.cli", *map(str, args)],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )


@pytest.mark.slow  # over 5 CPU-s (measured 2026-12-24)
def test_commands_that_do_not_render_work_whatever_mujoco_gl_says(tmp_path):
    done = _with_gl("bogus", "--help")
    assert done.returncode == 0 and "Traceback" not in done.stderr, done.stderr
    out = tmp_path / "r"
    done = _with_gl("bogus", "run", "--iterations", "5", "--seed", "1", "--out", out)
    assert done.returncode == 0, done.stderr
    assert (out / "summary.json").is_file()


@pytest.mark.slow
def test_the_api_imports_whatever_mujoco_gl_says():
    import os

    code = "import antnav.recording, antnav.world.task, antnav.world.render; print('ok')"
    done = subprocess.run(
        [sys.executable, "-c", code],
        env={**os.environ, "MUJOCO_GL": "bogus"},
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0 and done.stdout.strip() == "ok", done.stderr


@pytest.mark.slow  # 6.4 CPU-s for the two: a fresh process each, bench/bench_tests.py
@pytest.mark.parametrize(
    ("value", "named"),
    [
        ("bogus", "MUJOCO_GL='bogus' is not an OpenGL backend"),
        ("glfw", "MUJOCO_GL='glfw' renders through a window system"),
    ],
)
def test_video_refuses_a_mujoco_gl_that_cannot_render_naming_what_works(tmp_path, value, named):
    out = tmp_path / "r"
    done = _with_gl(value, "run", "--iterations", "5", "--seed", "1", "--out", out, "--video")
    assert done.returncode == 2, done.stderr
    assert named in done.stderr and "egl" in done.stderr
    assert "Traceback" not in done.stderr and len(done.stderr.strip().splitlines()) == 1
    assert not out.exists()  # refused before the run


@pytest.mark.slow  # 3.6 CPU-s: a fresh process, bench/bench_tests.py
def test_osmesa_without_its_library_is_one_line(tmp_path):
    import ctypes.util

    if ctypes.util.find_library("OSMesa"):
        pytest.skip("libOSMesa is installed here")
    out = tmp_path / "r"
    done = _with_gl("osmesa", "run", "--iterations", "5", "--seed", "1", "--out", out, "--video")
    assert done.returncode == 2, done.stderr
    assert "MUJOCO_GL=osmesa" in done.stderr and "OSMesa" in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1, done.stderr


MAIN = "import sys; from antnav.cli import main; sys.exit(main())"


@pytest.mark.slow
def test_a_reader_that_leaves_early_gets_no_traceback():
    # `antnav suite --list | head -1`: the pipe's read end is closed before antnav writes,
    # so its first write fails with EPIPE, deterministically.
    import os
    import subprocess

    read, write = os.pipe()
    os.close(read)
    try:
        done = subprocess.run(
            [sys.executable, "-c", MAIN, "suite", "--list"],
            stdout=write,
            stderr=subprocess.PIPE,
            text=True,
            timeout=120,
        )
    finally:
        os.close(write)
    assert "Traceback" not in done.stderr and "BrokenPipeError" not in done.stderr, done.stderr
    assert done.returncode == 141  # 128 + SIGPIPE


@pytest.mark.slow
@pytest.mark.skipif(not Path("/dev/full").exists(), reason="needs /dev/full")
def test_a_listing_to_a_full_stdout_is_one_line_and_exit_1():
    # `antnav suite --list > /dev/full`: every write fails with ENOSPC (before: an OSError
    # traceback, or a message telling to resume `antnav suite None`).
    import subprocess

    with open("/dev/full", "w") as full:
        done = subprocess.run(
            [sys.executable, "-c", MAIN, "suite", "--list"],
            stdout=full,
            stderr=subprocess.PIPE,
            text=True,
            timeout=120,
        )
    assert done.returncode == 1
    assert done.stderr.splitlines() == [
        "antnav suite: error: cannot write standard output: No space left on device"
    ]
