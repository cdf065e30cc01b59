"""What a new user expects of the command line (issue 22, items 12, 13, 14, 18)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from antnav.cli import build_parser, main

ROOT = Path(__file__).resolve().parents[1]
TIMING = ("wall_seconds", "robot_iterations_per_second")


def _summary(folder: Path) -> dict:
    data = json.loads((folder / "summary.json").read_text())
    for key in (*TIMING, "provenance"):
        data.pop(key, None)
    return data


# Item 12: one run at a suite's values -----------------------------------------------------

# tasks/table1_calibrated.toml's System 1 values, copied by hand from the file: the flags a
# user had to type before --from.
BY_HAND = [
    *("--set", "eta_r=0.8544887141672732", "--set", "rr_weight_max=7.586034645911953"),
    *("--set", "beta_a=0.6891113878469811", "--set", "actuator_width=1.555293717394088"),
    *("--set", "actuator_threshold=0.016156689262255164", "--set", "second_layer_wiring=own"),
    *("--set", "monotony_quiet=no_onset", "--world-set", "sensor_range=17.841674820921305"),
    *("--world-set", "target_return=iterations", "--world-set", "target_return_after=4117"),
    *("--world-param", "arena_side=54.67796547546486"),
    *("--world-param", "target_side=2.4331318179602017"),
]


@pytest.mark.slow
def test_run_from_a_suite_is_the_run_typed_by_hand(tmp_path):
    common = ["--system", "system1", "--seed", "1", "--iterations", "600"]
    by_hand = tmp_path / "by_hand"
    assert main(["run", *common, *BY_HAND, "--out", str(by_hand)]) == 0
    suite = ROOT / "tasks" / "table1_calibrated.toml"
    from_file = tmp_path / "from_file"
    assert main(["run", "--from", str(suite), *common, "--out", str(from_file)]) == 0
    for name in ("events.csv", "trajectory.npz", "world.json"):
        assert (from_file / name).read_bytes() == (by_hand / name).read_bytes(), name
    assert _summary(from_file) == _summary(by_hand)
    # by the shipped suite's name, the same run
    by_name = tmp_path / "by_name"
    assert main(["run", "--from", "table1_calibrated", *common, "--out", str(by_name)]) == 0
    assert (by_name / "events.csv").read_bytes() == (by_hand / "events.csv").read_bytes()


def test_flags_beside_from_override_the_file(tmp_path):
    out = tmp_path / "run"
    code = main(
        [
            *("run", "--from", "table1_calibrated", "--system", "system2"),
            *("--iterations", "50", "--set", "eta_r=0.5", "--world-set", "sensor_range=9"),
            *("--world-param", "arena_side=50", "--drive", "dynamic", "--out", str(out)),
        ]
    )
    assert code == 0
    summary = json.loads((out / "summary.json").read_text())
    # the flags' values ...
    assert summary["overrides"]["eta_r"] == 0.5
    assert summary["config"]["world"]["sensor_range"] == 9
    assert summary["world_params"] == {"arena_side": 50, "target_side": 2.4331318179602017}
    assert (summary["drive"], summary["iterations"]) == ("dynamic", 50)
    assert summary["system"] == "system2"
    # ... and the file's where no flag was given: its values, run 0's seed, start 0
    assert summary["overrides"]["rr_weight_max"] == 7.586034645911953
    assert summary["config"]["world"]["target_return_after"] == 4117
    assert (summary["seed"], summary["start"]) == (2001, 0)


def test_run_from_a_suite_records(tmp_path):
    out = tmp_path / "run"
    code = main(
        [
            *("run", "--from", "smoke", "--system", "system2", "--seed", "3"),
            *("--iterations", "30", "--record", "--out", str(out)),
        ]
    )
    assert code == 0
    assert (out / "run.rrd").stat().st_size > 0
    # smoke's System 2 override (delta_t = 10) is in the run
    assert json.loads((out / "summary.json").read_text())["overrides"] == {"delta_t": 10}


@pytest.mark.parametrize(
    ("flags", "message"),
    [
        (["--system", "system0"], "table1_calibrated.toml: systems: has no system0"),
        ([], "table1_calibrated.toml: systems: lists system1, system2: choose one"),
        (["--system", "system1", "--set", "nosuch=1"], "--set nosuch"),
    ],
)
def test_bad_from_exits_2_naming_the_file_and_key(tmp_path, capsys, flags, message):
    out = tmp_path / "run"
    code = main(["run", "--from", "table1_calibrated", *flags, "--out", str(out)])
    assert code == 2
    assert message in capsys.readouterr().err
    assert not out.exists()


def test_run_without_from_still_needs_iterations_and_seed(tmp_path, capsys):
    assert main(["run", "--out", str(tmp_path / "x")]) == 2
    assert "--iterations, --seed" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()


def test_run_from_a_suite_renders_its_video(tmp_path):
    # smoke keeps the default target return rule (capture), which a video replays
    out = tmp_path / "run"
    code = main(
        [
            *("run", "--from", "smoke", "--system", "system2", "--iterations", "40"),
            *("--video", "--video-every", "20", "--out", str(out)),
        ]
    )
    assert code == 0
    assert (out / "video.mp4").read_bytes()[4:8] == b"ftyp"  # an MP4 container


def test_video_with_from_is_checked_before_the_run(tmp_path, capsys):
    # table1_calibrated returns targets after N iterations, a rule the video cannot replay:
    # refused before anything runs, as for the same flags typed by hand
    out = tmp_path / "run"
    flags = ["--system", "system1", "--video", "--out", str(out)]
    code = main(["run", "--from", "table1_calibrated", *flags])
    assert code == 2
    assert "--world-set target_return=iterations" in capsys.readouterr().err
    assert not out.exists()


# Item 13: suites ship with the package ----------------------------------------------------


def test_suite_list_names_every_shipped_suite_once(capsys):
    assert main(["suite", "--list"]) == 0
    lines = capsys.readouterr().out.splitlines()
    names = [line.split()[0] for line in lines]
    expected = sorted(p.stem for p in (ROOT / "tasks").glob("*.toml"))
    expected += sorted(f"physics/{p.stem}" for p in (ROOT / "tasks" / "physics").glob("*.toml"))
    assert names == expected
    smoke = lines[names.index("smoke")]
    assert "3 x 300" in smoke and "A few short runs" in smoke


@pytest.mark.slow
def test_a_suite_runs_by_name(tmp_path):
    out = tmp_path / "smoke"
    # one worker: the runs go in the command's process (the pool is tested in tests/runs)
    command = ["suite", "smoke", "--out", str(out), "--no-report", "--workers", "1"]
    done = subprocess.run(
        [sys.executable, "-m", "antnav.cli", *command],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    assert "9 runs done" in done.stdout
    suite = json.loads((out / "suite.json").read_text())
    assert Path(suite["source"]).resolve() == (ROOT / "tasks" / "smoke.toml").resolve()


def test_an_unknown_suite_name_exits_2_listing_the_shipped_ones(tmp_path, capsys):
    assert main(["suite", "tabel1", "--out", str(tmp_path / "x")]) == 2
    err = capsys.readouterr().err
    assert "tabel1: (file): no such file and no shipped suite" in err and "table1," in err
    assert not (tmp_path / "x").exists()
    assert main(["suite", str(tmp_path / "missing.toml")]) == 2
    assert "missing.toml: (file): cannot read" in capsys.readouterr().err


def test_suite_without_a_file_or_list_exits_2(capsys):
    assert main(["suite"]) == 2
    assert "give a suite file or a shipped suite's name" in capsys.readouterr().err


# Item 18: the small things ----------------------------------------------------------------


def _help(command: str) -> str:
    commands = build_parser()._subparsers._group_actions[0].choices
    return commands[command].format_help()


def test_report_help_prints_a_single_percent_sign():
    text = " ".join(_help("report").split())
    assert "95% bootstrap CI" in text and "%%" not in text


def test_record_every_help_says_when_rays_are_drawn(tmp_path):
    from antnav.recording import Recorder

    text = " ".join(_help("run").split())
    assert "the 67 rays every 10·N" in text
    # the recorder's own default, read from an instance rather than its source
    assert Recorder(path=tmp_path / "r.rrd", every=3).ray_every == 30


def test_the_run_lists_world_json_among_the_files_written(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["run", "--iterations", "20", "--seed", "1", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert str(out / "world.json") in printed and (out / "world.json").is_file()


def test_the_recording_docstring_gives_the_colour_key():
    import antnav.recording
    from antnav import colour_key

    doc = " ".join(antnav.recording.__doc__.split())
    # the key: the robot green, collisions green, captures red (colour_key's values)
    assert colour_key.ROBOT[1] > max(colour_key.ROBOT[0], colour_key.ROBOT[2])
    assert colour_key.COLLISION[1] > max(colour_key.COLLISION[0], colour_key.COLLISION[2])
    assert colour_key.CAPTURE[0] > max(colour_key.CAPTURE[1], colour_key.CAPTURE[2])
    assert "the robot as a green disc" in doc
    assert "collision (green), capture (red)" in doc
    assert "red disc" not in doc


def test_the_licence_is_mit_as_the_metadata_says():
    import tomllib

    text = (ROOT / "LICENSE").read_text()
    assert text.startswith("MIT License")
    assert "Permission is hereby granted, free of charge" in text
    meta = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert meta["license"] == {"text": "MIT"}


@pytest.mark.parametrize("doc", ["docs/MODEL.md", "docs/REPRODUCTION.md", "README.md"])
def test_docs_cite_no_path_outside_the_repository(doc):
    import re

    text = (ROOT / doc).read_text()
    for match in re.finditer(r"(?<![\w.])((?:\.\./)+[\w./-]+|/work/[\w./-]+)", text):
        target = (ROOT / doc).parent / match.group(1)
        assert ROOT in target.resolve().parents, f"{doc} cites {match.group(1)}"


# Item 14: the demo says what it shows -----------------------------------------------------


def test_the_demo_prints_table_i_and_the_calibrated_command(tmp_path, capsys):
    out = tmp_path / "demo"
    assert main(["demo", "--iterations", "40", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    # the paper's Table I, System 2 (Antonelo et al. 2006): 84 collisions, 44 captures, 7
    # monotony events over 150 000 iterations
    assert "collisions 84, captures 44, monotony events 7" in printed
    assert "(this run: 40 iterations, the paper's: 150000)" in printed
    assert "reconstruction's defaults" in printed
    command = next(line for line in printed.splitlines() if "antnav run --from" in line)
    args = command.split()[1:]
    assert args[:3] == ["run", "--from", "table1_calibrated"]
    # the command it prints runs (here into a folder of the test's)
    assert main([*args, "--out", str(tmp_path / "calibrated")]) == 0
    assert json.loads((tmp_path / "calibrated" / "summary.json").read_text())["overrides"]


def test_readme_and_demo_help_give_one_time():
    import re

    help_text = " ".join(_help("demo").split())
    readme = " ".join((ROOT / "README.md").read_text().split())
    times = {
        re.search(r"about (\d+) s of CPU time on one core", t).group(1) for t in (help_text, readme)
    }
    assert len(times) == 1, times
    # the README's figure is a measurement: it says when and how it was taken (issue 35)
    measured = r"about \d+ s of CPU time on one core \(measured on \d{4}-\d{2}-\d{2} with "
    assert re.search(measured + r"`/usr/bin/time`, user \+ system", readme)
