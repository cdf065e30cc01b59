"""Rendering writes no Mesa shader cache into the user's home (issue 35 item 7)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from antnav.world.shader_cache import MESA_CHOICES, PREFIX, private_shader_cache

# The pre-run render check (what --video runs first), a scene's render and Gymnasium's
# render(), each in a fresh process, as Mesa reads where its cache goes once per process.
RENDERS = """
import sys
from pathlib import Path

import pytest
from antnav.world.render import check_can_render
from antnav.cli import main
import antnav
check_can_render()
assert main(["scene", "--world", "empty", "--out", sys.argv[1] + "/s.xml",
             "--png", sys.argv[1] + "/s.png"]) == 0
env = antnav.make_gym_env("empty", render_mode="rgb_array")
env.reset(seed=1)
assert env.render().shape == (400, 800, 3)
env.close()
"""


@pytest.mark.slow  # 7.1 CPU-s: three renders in a fresh process, bench/bench_tests.py
def test_renders_keep_mesas_shader_cache_out_of_the_users_cache_folder(tmp_path):
    cache = tmp_path / "xdg_cache"  # where Mesa puts it by default (mesa_shader_cache*)
    env = {k: v for k, v in os.environ.items() if k not in MESA_CHOICES}
    env.update(XDG_CACHE_HOME=str(cache), HOME=str(tmp_path / "home"))
    done = subprocess.run(
        [sys.executable, "-c", RENDERS, str(tmp_path)], env=env, capture_output=True, text=True
    )
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "s.png").stat().st_size > 10_000
    # matplotlib's font list may be there (README.md says so); Mesa's cache may not.
    assert not [p.name for p in cache.glob("*") if "mesa" in p.name]


def test_the_cache_goes_to_a_temporary_folder_unless_the_user_chose_one(monkeypatch):
    """The function itself, in this process (the render above is the slow tier's)."""
    for name in MESA_CHOICES:
        monkeypatch.delenv(name, raising=False)
    folder = Path(private_shader_cache())
    try:
        assert folder.name.startswith(PREFIX) and folder.is_dir()
        assert os.environ["MESA_SHADER_CACHE_DIR"] == str(folder)
        for name, value in (("MESA_SHADER_CACHE_DIR", "/mine"), ("MESA_SHADER_CACHE_DISABLE", "1")):
            for other in MESA_CHOICES:
                monkeypatch.delenv(other, raising=False)
            monkeypatch.setenv(name, value)
            assert private_shader_cache() is None
            assert os.environ[name] == value and not os.environ.get("MESA_GLSL_CACHE_DIR")
    finally:
        folder.rmdir()
