"""A video keeps Mesa's shader cache out of the user's home (issue 22, item 19)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from antnav.cli import main
from antnav.report.render_caches import MESA_CHOICES

VIDEO = """
import json, os, sys
from pathlib import Path

import pytest
from antnav.report.video import run_video
run_video(Path(sys.argv[1]), Path(sys.argv[1]) / "v.mp4", every=5)
folder = os.environ.get("MESA_SHADER_CACHE_DIR")
files = sum(len(f) for _, _, f in os.walk(folder)) if folder else 0
print(json.dumps({"folder": folder, "files": files}))
"""


def _env(**extra) -> dict:
    env = {k: v for k, v in os.environ.items() if k not in MESA_CHOICES}
    return {**env, **extra}


def _video(run: Path, env: dict) -> dict:
    done = subprocess.run(
        [sys.executable, "-c", VIDEO, str(run)], env=env, capture_output=True, text=True
    )
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout.splitlines()[-1])


@pytest.mark.slow  # 3.5 CPU-s: a video in a fresh process, bench/bench_tests.py
def test_the_shader_cache_is_a_temporary_folder_removed_at_exit(tmp_path):
    run = tmp_path / "run"
    assert main(["run", "--iterations", "20", "--seed", "1", "--out", str(run)]) == 0
    seen = _video(run, _env())
    folder = Path(seen["folder"])
    assert folder.name.startswith("antnav-mesa-")
    assert not folder.exists()  # gone with the process, whatever Mesa wrote there
    assert (run / "v.mp4").stat().st_size > 0


def test_a_users_own_cache_choice_is_kept(tmp_path):
    mine = str(tmp_path / "my_cache")
    code = (
        "import os; from antnav.report.render_caches import private_shader_cache as p; "
        "print(p(), os.environ.get('MESA_SHADER_CACHE_DIR'))"
    )
    for name, value in (("MESA_SHADER_CACHE_DIR", mine), ("MESA_SHADER_CACHE_DISABLE", "true")):
        env = _env(**{name: value})
        done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        # theirs untouched; with the cache disabled, no folder is made or set
        expected = mine if name == "MESA_SHADER_CACHE_DIR" else "None"
        assert done.stdout.split() == ["None", expected]
