"""``antnav scene``: a loadable scene with the flags' values; bad input exits 2, writes nothing."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from antnav.cli import main


@pytest.mark.slow  # 8.1 CPU-s: renders a PNG, bench/bench_tests.py
def test_antnav_scene_writes_a_loadable_scene_with_the_sensor_range(tmp_path, capsys):
    out = tmp_path / "scene.xml"
    png = tmp_path / "scene.png"
    args = ["scene", "--world", "risky", "--world-param", "arena_side=60"]
    assert main([*args, "--world-set", "sensor_range=5", "--out", str(out), "--png", str(png)]) == 0
    assert capsys.readouterr().out.split() == [str(out), str(png)]
    model = mujoco.MjModel.from_xml_path(str(out))
    ranges = [model.sensor(f"robot/range_{i}").id for i in range(67)]
    assert np.all(model.sensor_cutoff[ranges] == 0.5)  # 5 u
    assert png.stat().st_size > 10_000


@pytest.mark.parametrize(
    ("flags", "message"),
    [
        (["--world", "atlantis"], "--world 'atlantis'"),
        (["--world", "rich", "--world-param", "arena_side=60"], "--world-param arena_side"),
        (["--world", "risky", "--world-set", "sensor_range=-1"], "--world-set sensor_range"),
        (["--world", "risky", "--world-set", "oops"], "--world-set 'oops'"),
        (["--world", "risky", "--start", "7"], "--start 7"),
    ],
)
def test_antnav_scene_bad_input_exits_2_naming_it_and_writes_nothing(
    tmp_path, capsys, flags, message
):
    out = tmp_path / "scene.xml"
    assert main(["scene", *flags, "--out", str(out)]) == 2
    assert message in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


def test_antnav_scene_refuses_an_output_folder_that_does_not_exist(tmp_path, capsys):
    out = tmp_path / "missing" / "scene.xml"
    assert main(["scene", "--world", "empty", "--out", str(out)]) == 2
    assert f"--out {out}" in capsys.readouterr().err
    assert not out.parent.exists()


@pytest.mark.slow
def test_a_kinematic_scene_puts_the_free_robot_at_the_start_pose(tmp_path):
    out = tmp_path / "scene.xml"
    args = ["scene", "--world", "empty", "--drive", "kinematic", "--start", "1"]
    assert main([*args, "--out", str(out)]) == 0
    model = mujoco.MjModel.from_xml_path(str(out))
    data = mujoco.MjData(model)
    # The empty world's start 1 is (-12, -12) u heading 45 degrees (MODEL R9); no gravity.
    half = np.radians(45.0) / 2
    np.testing.assert_allclose(data.qpos[:7], [-1.2, -1.2, 0, np.cos(half), 0, 0, np.sin(half)])
    assert np.all(model.opt.gravity == 0.0)
    assert "--drive kinematic --start 1" in out.read_text()[:400]


def _bad_outputs(tmp_path):
    (tmp_path / "folder").mkdir()
    (tmp_path / "folder.png").mkdir()
    scene = str(tmp_path / "scene.xml")
    long = str(tmp_path / ("x" * 300 + ".xml"))
    return [
        (["--out", str(tmp_path / "folder")], f"--out {tmp_path / 'folder'}: is a folder"),
        (["--out", "/proc/scene.xml"], "--out /proc/scene.xml: cannot write in folder /proc"),
        (["--out", long], "too long, a name of 304 bytes"),
        (["--out", ""], "--out '': an empty file name"),
        (["--out", scene, "--png", "/proc/p.png"], "--png /proc/p.png: cannot write in folder"),
        (["--out", scene, "--png", str(tmp_path / "p.txt")], "p.txt: the file must end in .png"),
        (["--out", str(tmp_path / "s.png"), "--png", str(tmp_path / "s.png")], "the same file"),
        (["--out", scene, "--png", str(tmp_path / "folder.png")], "folder.png: is a folder"),
    ]


@pytest.mark.parametrize("case", range(8))
def test_antnav_scene_bad_outputs_exit_2_naming_them_before_anything_is_written(
    tmp_path, capsys, case
):
    flags, message = _bad_outputs(tmp_path)[case]
    before = sorted(tmp_path.iterdir())
    assert main(["scene", "--world", "empty", *flags]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert sorted(tmp_path.iterdir()) == before  # no scene, no FILE.partial


@pytest.mark.slow
def test_antnav_scene_refuses_to_overwrite_its_world_file(tmp_path, capsys):
    world = tmp_path / "world.xml"
    assert main(["scene", "--world", "empty", "--out", str(world)]) == 0
    mine = world.read_bytes()
    capsys.readouterr()
    same = str(tmp_path / "sub" / ".." / "world.xml")
    (tmp_path / "sub").mkdir()
    assert main(["scene", "--world", str(world), "--out", same]) == 2
    assert f"is the --world file {world}" in capsys.readouterr().err
    assert world.read_bytes() == mine


@pytest.mark.slow
def test_antnav_scene_without_a_renderer_writes_no_scene(tmp_path, capsys, monkeypatch):
    import antnav.world.render

    monkeypatch.setattr(antnav.world.render, "render_problem", lambda: "MUJOCO_GL=nothing here")
    out, png = tmp_path / "scene.xml", tmp_path / "scene.png"
    assert main(["scene", "--world", "empty", "--out", str(out), "--png", str(png)]) == 2
    err = capsys.readouterr().err
    assert f"--png {png}: MUJOCO_GL=nothing here; nothing was written" in err
    assert list(tmp_path.iterdir()) == []
