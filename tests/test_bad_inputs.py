"""Bad input, table-driven (issue 14): suite files, flags and API calls.

For each: exit code 2 (or the API's error type), a message naming the key or path at
fault, and nothing written anywhere under the working folder.
"""

from __future__ import annotations

import contextlib
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from antnav.brain import ConfigError, ObservationError, make_brain, preset
from antnav.cli import main
from antnav.world import WorldConfig
from antnav.world.config import WorldConfigError

GOOD_SUITE = 'world = "empty"\nsystems = ["system1"]\nruns = 2\niterations = 10\n'


def _suite(extra: str = "", **replace) -> str:
    lines = {
        "world": '"empty"',
        "systems": '["system1"]',
        "runs": "2",
        "iterations": "10",
        **replace,
    }
    return "".join(f"{k} = {v}\n" for k, v in lines.items()) + extra


#: (id, suite file text or bytes, the key the message must name)
BAD_SUITES = [
    ("runs_too_many", _suite(runs="1000000000000"), "runs: "),
    ("iterations_too_many", _suite(iterations="1000000000000"), "iterations: "),
    (
        "neurons_too_many",
        _suite("[overrides.system1]\nn_neurons = 1000000000000\n"),
        "overrides.system1.n_neurons: ",
    ),
    ("binary_file", bytes(range(256)) * 4, "(file): not a UTF-8 text file"),
    (
        "utf8_bom",
        b"\xef\xbb\xbf" + GOOD_SUITE.encode(),
        "(file): starts with a UTF-8 byte-order mark",
    ),
    ("latin1_file", _suite('description = "caf\xe9"\n').encode("latin-1"), "(file)"),
    ("name_escapes_logs", _suite(name='"../../escape"'), "name: "),
    ("name_is_dotdot", _suite(name='".."'), "name: "),
    (
        "noise_not_a_number",
        _suite('[world_config]\nproximity_noise = "abc"\n'),
        "world_config.proximity_noise: ",
    ),
    ("speed_is_a_bool", _suite("[world_config]\nspeed = true\n"), "world_config.speed: "),
    ("speed_tunnels", _suite("[world_config]\nspeed = 100.0\n"), "world_config.speed: "),
    (
        "negative_noise_seed",
        _suite("[world_config]\nproximity_noise = 0.1\nnoise_seed = -1\n"),
        "world_config.noise_seed: ",
    ),
    (
        "actuator_width_underflows",
        _suite("[overrides.system1]\nactuator_width = 1e-200\n"),
        "overrides.system1.actuator_width: ",
    ),
    (
        "second_override_is_the_bad_one",
        _suite("[overrides.system1]\nphi = 0.5\nphi_hat = 0.0\n"),
        "overrides.system1.phi_hat: ",
    ),
]


def _tree(root: Path) -> dict[str, int]:
    return {
        str(p.relative_to(root)): (p.stat().st_size if p.is_file() else -1) for p in root.rglob("*")
    }


@pytest.fixture
def workdir(tmp_path, monkeypatch):
    """An empty working folder: default outputs (logs/...) would land here."""
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    return work


def _exits_2_naming(argv, named, capsys, root: Path):
    before = _tree(root)
    code = main([str(a) for a in argv])
    err = capsys.readouterr().err
    assert code == 2, err
    assert named in err, err
    assert "Traceback" not in err
    assert _tree(root) == before, "something was written"
    return err


@pytest.mark.parametrize(
    ("text", "named"), [c[1:] for c in BAD_SUITES], ids=[c[0] for c in BAD_SUITES]
)
def test_bad_suite_file_exits_2_naming_the_key(workdir, capsys, text, named):
    path = workdir / "bad.toml"
    if isinstance(text, bytes):
        path.write_bytes(text)
    else:
        path.write_text(text)
    err = _exits_2_naming(["suite", path, "--out", workdir / "out"], named, capsys, workdir)
    assert str(path) in err


RUN = ["run", "--iterations", "5", "--seed", "1"]

#: (id, argv, what the message must name)
BAD_FLAGS = [
    (
        "two_sets_blame_the_second",
        [*RUN, "--set", "phi=0.5", "--set", "phi_hat=0"],
        "--set phi_hat:",
    ),
    (
        "world_set_type",
        [*RUN, "--world-set", "proximity_noise=abc"],
        "--world-set proximity_noise:",
    ),
    ("world_set_bool", [*RUN, "--world-set", "speed=true"], "--world-set speed:"),
    ("world_set_tunnel", [*RUN, "--world-set", "speed=100"], "--world-set speed:"),
    (
        "noise_seed",
        [*RUN, "--world-set", "proximity_noise=0.1", "--world-set", "noise_seed=-3"],
        "--world-set noise_seed:",
    ),
    ("actuator_width", [*RUN, "--set", "actuator_width=1e-200"], "--set actuator_width:"),
    (
        "run_iterations_too_many",
        ["run", "--iterations", str(10**12), "--seed", "1"],
        "--iterations:",
    ),
    ("run_neurons_too_many", [*RUN, "--set", f"n_neurons={10**12}"], "--set n_neurons:"),
    ("demo_iterations_too_many", ["demo", "--iterations", str(10**12)], "--iterations:"),
    ("out_is_empty", [*RUN, "--out", ""], "--out '':"),
    ("out_is_unwritable", [*RUN, "--out", "/proc/x"], "--out /proc/x:"),
    ("out_name_too_long", [*RUN, "--out", "d" * 300], "too long, a name of 300 bytes"),
    (
        "out_path_too_long",
        [*RUN, "--out", "/".join(["d" * 200] * 25)],
        "too long, a path of",
    ),
    ("report_dir_too_long", ["report", "d" * 300], "too long, a name of 300 bytes"),
    (
        "report_out_too_long",
        ["report", "d", "--out", "/".join(["o" * 200] * 25)],
        "--out ",
    ),
    (
        "video_name_too_long",
        [*RUN, "--video", "v" * 300 + ".mp4"],
        "too long, a name of 304 bytes",
    ),
    ("view_bind_without_web", ["view", "somewhere", "--bind", "0.0.0.0"], "--bind 0.0.0.0:"),
    (
        "view_bind_not_an_address",
        ["view", "somewhere", "--web", "--bind", "everyone"],
        "--bind 'everyone':",
    ),
]


@pytest.mark.parametrize(
    ("argv", "named"), [c[1:] for c in BAD_FLAGS], ids=[c[0] for c in BAD_FLAGS]
)
def test_bad_flag_exits_2_naming_it(workdir, capsys, argv, named):
    _exits_2_naming(argv, named, capsys, workdir)


def test_out_that_is_a_file_is_refused_before_the_run(workdir, capsys):
    existing = workdir / "results.txt"
    existing.write_text("keep me\n")
    _exits_2_naming(
        [*RUN, "--out", existing], f"--out {existing}: is an existing file", capsys, workdir
    )
    assert existing.read_text() == "keep me\n"


def test_suite_flags_that_would_be_ignored(workdir, capsys):
    path = workdir / "ok.toml"
    path.write_text(GOOD_SUITE)
    out = workdir / "out"
    _exits_2_naming(
        ["suite", path, "--address", "10.0.0.1:6379", "--out", out], "--address", capsys, workdir
    )
    _exits_2_naming(
        [
            "suite",
            path,
            "--backend",
            "ray",
            "--address",
            "10.0.0.1:6379",
            "--workers",
            "2",
            "--out",
            out,
        ],
        "--workers 2:",
        capsys,
        workdir,
    )


def test_suite_out_is_a_file(workdir, capsys):
    path = workdir / "ok.toml"
    path.write_text(GOOD_SUITE)
    _exits_2_naming(
        ["suite", path, "--out", path], f"--out {path}: is an existing file", capsys, workdir
    )


def test_a_second_suite_in_a_locked_folder_exits_2(workdir, capsys):
    from antnav.runs.outdir import folder_lock

    path = workdir / "ok.toml"
    path.write_text(GOOD_SUITE)
    out = workdir / "out"
    with folder_lock(out):  # another suite is running there
        err = _exits_2_naming(
            ["suite", path, "--out", out, "--workers", "1"], str(out), capsys, workdir
        )
    assert f"pid {os.getpid()}" in err and "another antnav suite" in err
    assert sorted(p.name for p in out.iterdir()) == [".antnav.lock"]


# --- the Python API --------------------------------------------------------------------


def _simulation():
    from antnav.world import Simulation, load_world

    return Simulation(load_world("empty"))


def _task_step(action):
    from antnav.world.task import make_env

    env = make_env("empty", iterations=5)
    env.reset()
    env.step(action)


def _brain_step(kind):
    from antnav.brain import make_brain

    keys = ("proximity", "colour", "contact_repulsive", "contact_attractive")
    make_brain().step({k: np.zeros(67, dtype=kind) for k in keys})


def _make_gym_env(**kwargs):
    from antnav.world.gym_env import make_gym_env

    return make_gym_env(**kwargs)


def _make_env(**kwargs):
    from antnav.world.task import make_env

    return make_env(**kwargs)


#: (id, call, error type, the key the error must carry (or None), words of the message)
API = [
    ("act_true", lambda: _simulation().act(True), ValueError, None, "real number"),
    ("act_complex", lambda: _simulation().act(1 + 2j), ValueError, None, "real number"),
    ("act_numpy_complex", lambda: _simulation().act(np.complex128(3)), ValueError, None, "real"),
    ("act_string", lambda: _simulation().act("5"), ValueError, None, "real number"),
    ("task_action_bool", lambda: _task_step(np.array([True])), ValueError, None, "real δ"),
    ("task_action_complex", lambda: _task_step(np.array([1j])), ValueError, None, "real δ"),
    ("brain_complex_obs", lambda: _brain_step(complex), ObservationError, None, "complex"),
    ("make_brain_seeds_int", lambda: make_brain(seeds=5), ConfigError, "seeds", "sequence"),
    ("make_brain_batch_bool", lambda: make_brain(batch=True), ConfigError, "batch", "positive"),
    (
        "brain_two_overrides",
        lambda: preset("system2", phi=0.5, phi_hat=0),
        ConfigError,
        "phi_hat",
        "> 0",
    ),
    (
        "brain_actuator_width",
        lambda: preset("system1", actuator_width=1e-200),
        ConfigError,
        "actuator_width",
        "underflows",
    ),
    ("world_speed_bool", lambda: WorldConfig(speed=True), WorldConfigError, "speed", "real"),
    (
        "world_noise_str",
        lambda: WorldConfig(proximity_noise="abc"),
        WorldConfigError,
        "proximity_noise",
        "real number",
    ),
    (
        "world_noise_seed",
        lambda: WorldConfig(proximity_noise=0.1, noise_seed=-1),
        WorldConfigError,
        "noise_seed",
        "[0, 2**63)",
    ),
    ("world_tunnels", lambda: WorldConfig(speed=100.0), WorldConfigError, "speed", "diameter"),
    (
        "gym_config_is_a_string",
        lambda: _make_gym_env(config="x"),
        TypeError,
        None,
        "config: expected a WorldConfig (antnav.world.WorldConfig) or None, got str 'x'",
    ),
    (
        "env_config_is_a_dict",
        lambda: _make_env(config={"speed": 1.0}),
        TypeError,
        None,
        "config: expected a WorldConfig",
    ),
    (
        "world_unknown_key",
        lambda: WorldConfig.from_dict({"gravity": 0}),
        WorldConfigError,
        "gravity",
        "unknown",
    ),
]


@pytest.mark.parametrize(
    ("call", "error", "key", "words"), [c[1:] for c in API], ids=[c[0] for c in API]
)
def test_bad_api_call_raises_naming_the_key(call, error, key, words):
    with pytest.raises(error) as caught:
        call()
    assert words in str(caught.value)
    if key is not None:
        assert caught.value.key == key
        assert key in str(caught.value)


# --- folders of another kind, locks, read-only folders (issue 22, items 6-8) ------------


def _study_file(workdir: Path) -> Path:
    from tests.studies.conftest import synthetic_text

    path = workdir / "study.toml"
    path.write_text(synthetic_text(trials=2))
    return path


def _sensitivity_file(workdir: Path) -> Path:
    from tests.studies.sensitivity.test_run import synthetic

    return synthetic(workdir)


def _folder_of(root: Path, marker: str) -> Path:
    """A folder as the command owning ``marker`` leaves it (its marker and its study.toml
    or suite.toml), with nothing else: the commands refuse it on the marker alone."""
    folder = root / marker.removesuffix(".json")
    folder.mkdir()
    (folder / marker).write_text('{"name": "theirs"}\n')
    (folder / ("suite.toml" if marker == "suite.json" else "study.toml")).write_text("keep\n")
    return folder


@pytest.mark.parametrize(
    ("command", "marker"),
    [
        ("calibrate --resume", "suite.json"),
        ("calibrate --resume", "sensitivity.json"),
        ("calibrate", "summary.json"),
        ("sensitivity --resume", "study.json"),
        ("sensitivity --report", "suite.json"),
        ("suite", "study.json"),
        ("suite --resume", "sensitivity.json"),
        ("run", "suite.json"),
        ("run", "study.json"),
    ],
)
def test_a_folder_of_another_command_is_refused_before_writing(workdir, capsys, command, marker):
    from antnav.runs.outdir import FOLDER_KINDS

    name, *flags = command.split()
    folder = _folder_of(workdir, marker)
    files = {
        "calibrate": lambda: [_study_file(workdir)],
        "sensitivity": lambda: [_sensitivity_file(workdir)],
        "suite": lambda: [workdir / "ok.toml"],
        "run": lambda: ["--iterations", "5", "--seed", "1"],
    }
    (workdir / "ok.toml").write_text(GOOD_SUITE)
    argv = [name, *files[name](), *flags, "--out", folder]
    err = _exits_2_naming(argv, f"--out {folder}: holds {FOLDER_KINDS[marker]}", capsys, workdir)
    assert f"({marker})" in err


def _hold_lock(out: Path, what: str):
    from antnav.runs.outdir import folder_lock

    return folder_lock(out, what)


@pytest.mark.parametrize("command", ["calibrate", "sensitivity"])
def test_a_second_study_session_in_a_locked_folder_exits_2(workdir, capsys, command):
    study = _study_file(workdir) if command == "calibrate" else _sensitivity_file(workdir)
    out = workdir / "out"
    what = "calibration study" if command == "calibrate" else "sensitivity study"
    with _hold_lock(out, what):  # a first session is running there
        err = _exits_2_naming(
            [command, study, "--out", out, "--resume", "--workers", "1", "--no-progress"],
            str(out),
            capsys,
            workdir,
        )
    assert f"another antnav {what} (pid {os.getpid()})" in err
    assert sorted(p.name for p in out.iterdir()) == [".antnav.lock"]


def test_a_suite_refuses_a_folder_a_study_is_running_in(workdir, capsys):
    out = workdir / "out"
    (workdir / "ok.toml").write_text(GOOD_SUITE)
    with _hold_lock(out, "calibration study"):
        err = _exits_2_naming(
            ["suite", workdir / "ok.toml", "--out", out, "--workers", "1"],
            str(out),
            capsys,
            workdir,
        )
    assert "another antnav calibration study" in err


@contextlib.contextmanager
def _read_only(folder: Path):
    """``folder`` read-only for this process: chmod, or as root (whom chmod does not stop) a
    read-only bind mount; the test is skipped where neither can be made."""
    folder.mkdir(exist_ok=True)
    if os.geteuid() != 0:
        folder.chmod(0o555)
        try:
            yield folder
        finally:
            folder.chmod(0o755)
        return
    mounted = subprocess.run(["mount", "--bind", folder, folder], capture_output=True)
    if mounted.returncode != 0:
        pytest.skip(f"as root, and cannot bind-mount {folder} read-only")
    try:
        remount = subprocess.run(
            ["mount", "-o", "remount,bind,ro", folder], capture_output=True, text=True
        )
        if remount.returncode != 0:
            pytest.skip(f"cannot remount {folder} read-only: {remount.stderr}")
        yield folder
    finally:
        subprocess.run(["umount", folder], check=False)


def _suite_folder(workdir: Path) -> Path:
    (workdir / "ok.toml").write_text(GOOD_SUITE)
    out = workdir / "suite_out"
    assert main(["suite", str(workdir / "ok.toml"), "--out", str(out), "--workers", "1"]) == 0
    return out


@pytest.mark.slow
@pytest.mark.parametrize(
    "command",
    [
        "calibrate new",
        "calibrate --resume",
        "sensitivity --resume",
        "sensitivity --report",
        "report",
        "report --video",
    ],
)
def test_a_read_only_folder_exits_2_naming_it(workdir, capsys, command):
    name, *flags = command.split()
    if name == "report":
        folder = _suite_folder(workdir)
        argv = ["report", folder, *flags]
        named = f"{folder}: cannot create or write the folder"
    elif flags == ["new"]:
        folder = workdir / "parent"
        argv = [name, _study_file(workdir), "--out", folder / "study"]
        named = f"--out {folder / 'study'}: cannot create or write the folder"
    else:
        folder = workdir / "study"
        study = _study_file(workdir) if name == "calibrate" else _sensitivity_file(workdir)
        argv = [name, study, *flags, "--out", folder, "--workers", "1", "--no-progress"]
        named = f"--out {folder}: cannot create or write the folder"
    if name == "sensitivity":
        folder.mkdir()
        (folder / "sensitivity.json").write_text("{}\n")  # a study's folder
    capsys.readouterr()
    with _read_only(folder):
        _exits_2_naming(argv, named, capsys, workdir)


# --- the minor ones (issue 22, item 11) -------------------------------------------------


def test_a_study_file_with_a_bom_is_named_as_such(workdir, capsys):
    path = _study_file(workdir)
    path.write_bytes(b"\xef\xbb\xbf" + path.read_bytes())
    err = _exits_2_naming(
        ["calibrate", path, "--out", workdir / "out"],
        "(file): starts with a UTF-8 byte-order mark",
        capsys,
        workdir,
    )
    assert str(path) in err


def test_the_dynamic_drive_speed_refusal_speaks_of_no_kinematic_move(workdir, capsys):
    err = _exits_2_naming(
        [*RUN, "--drive", "dynamic", "--world-set", "speed=3"],
        "--world-set speed:",
        capsys,
        workdir,
    )
    assert "kinematic" not in err and "diameter" in err


@pytest.mark.parametrize("where", ["empty", "missing"])
def test_sensitivity_report_on_a_folder_without_a_study_exits_2(workdir, capsys, where):
    out = workdir / "out"
    if where == "empty":
        out.mkdir()
    err = _exits_2_naming(
        ["sensitivity", _sensitivity_file(workdir), "--report", "--out", out],
        f"--out {out}: holds no sensitivity study (sensitivity.json)",
        capsys,
        workdir,
    )
    assert "--report" in err


@pytest.mark.parametrize(
    ("command", "hint"),
    [
        (["suite", "s.toml", "--out", "o"], "continue with `antnav suite s.toml --resume --out o`"),
        (["calibrate", "c.toml"], "continue with `antnav calibrate c.toml --resume`"),
        (["run", "--iterations", "5", "--seed", "1"], None),
    ],
)
def test_ctrl_c_says_how_to_resume(capsys, monkeypatch, command, hint):
    from antnav import cli

    def interrupted(_args):
        raise KeyboardInterrupt

    args = cli.build_parser().parse_args(command)
    args.func = interrupted
    assert cli._dispatch(args) == 130
    err = capsys.readouterr().err
    assert f"antnav {command[0]}: interrupted" in err
    if hint is None:
        assert "--resume" not in err
    else:
        assert hint in err


def test_resume_removes_the_temporaries_of_a_killed_driver(workdir):
    (workdir / "ok.toml").write_text(GOOD_SUITE)
    out = workdir / "out"
    argv = ["suite", str(workdir / "ok.toml"), "--out", str(out), "--workers", "1", "--no-report"]
    assert main(argv) == 0
    run_dir = out / "empty" / "system1" / "run_000"
    stale = [run_dir / ".events.csv.4242.tmp", run_dir / ".summary.json.4242.0a1b2c3d.tmp"]
    for path in stale:
        path.write_text("cut")
    kept = run_dir / ".notes"  # not an atomic write's
    kept.write_text("mine")
    assert main([*argv, "--resume"]) == 0
    assert not any(p.exists() for p in stale)
    assert kept.read_text() == "mine"


def test_a_recording_name_too_long_exits_2(workdir, capsys):
    assert main([*RUN, "--record", "r" * 300 + ".rrd", "--out", str(workdir / "o")]) == 2
    err = capsys.readouterr().err
    assert "cannot write recording rrrr" in err and "File name too long" in err
    assert "Traceback" not in err
