"""A user's controller through suites: the Ray backend (its digest rechecked on the
workers), --resume and --reuse never mixing two versions of its source (issue 34)."""

from __future__ import annotations

import shutil
import sys
import tempfile
from pathlib import Path

import pytest

from antnav.runs import load_suite, run_suite
from antnav.runs.controllers import controller_ref, source_digest, user_module_dirs
from antnav.runs.schedule import SuiteStateError
from antnav.runs.spec import RunSpec
from tests.runs.test_schedule import run_files

SUITE = """
name = "mine_suite"
world = "empty"
systems = ["mine"]
runs = 2
iterations = 40
seed = 5
batch_size = 2

[controllers.mine]
factory = "mine.py:make"
params = { gain = 4.0 }
"""

MINE = """
import numpy as np
from helper import OFFSET

class Mine:
    def __init__(self, seeds, gain):
        self.rngs = [np.random.default_rng(np.random.SeedSequence([s, 1])) for s in seeds]
        self.gain = gain

    def step(self, observation):
        noise = np.array([rng.normal() for rng in self.rngs])
        return self.gain * noise + OFFSET - 20.0 * observation["proximity"].max(axis=1)

def make(batch, seeds, gain=1.0):
    return Mine(seeds, gain)
"""


def project(folder: Path, offset: float = 1.0) -> Path:
    """A user's project: the suite file, its controller and a sibling module."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "mine.py").write_text(MINE)
    (folder / "helper.py").write_text(f"OFFSET = {offset!r}\n")
    (folder / "s.toml").write_text(SUITE)
    return folder / "s.toml"


@pytest.fixture(scope="module")
def ray_here():
    """One local Ray instance for the module, its session files in a short folder of the
    test's own (Ray's socket paths must stay short), removed after."""
    pytest.importorskip("ray")
    from antnav.runs.backends import ray_cluster, ray_instance

    temp = Path(tempfile.mkdtemp(prefix="an-", dir="/tmp"))
    try:
        with pytest.MonkeyPatch.context() as patch:
            patch.setattr(ray_cluster, "ray_temp_root", lambda: str(temp))
            with ray_instance(2):
                yield temp
    finally:
        shutil.rmtree(temp, ignore_errors=True)


@pytest.mark.slow  # 7.2 CPU-s with the Ray instance of ray_here, bench/bench_tests.py
def test_a_user_controller_suite_on_ray_gives_the_local_numbers(ray_here, tmp_path):
    suite = load_suite(project(tmp_path / "p"))
    local = run_suite(suite, tmp_path / "local", workers=1)
    remote = run_suite(suite, tmp_path / "ray", workers=2, backend="ray")
    assert local.ok and remote.ok and remote.finished == 2
    assert run_files(tmp_path / "ray") == run_files(tmp_path / "local")


@pytest.mark.slow  # alone, it starts the module's Ray instance (7 CPU-s), bench/bench_tests.py
def test_a_ray_worker_whose_source_differs_fails_the_batch_naming_it(ray_here, tmp_path):
    path = project(tmp_path / "p")
    suite = load_suite(path)  # planned with OFFSET = 1.0
    (path.parent / "helper.py").write_text("OFFSET = 2.0\n")  # edited before the run
    outcome = run_suite(suite, tmp_path / "out", workers=2, backend="ray")
    assert not outcome.ok and outcome.finished == 0
    (error,) = set(outcome.failures.values())
    assert "controller 'mine'" in error and "differs from the one planned" in error
    failures = (tmp_path / "out" / "failures.txt").read_text()
    assert "empty/mine/run_000" in failures and "differs from the one planned" in failures
    assert not list((tmp_path / "out").glob("empty/mine/run_*/summary.json"))


def test_resume_refuses_an_edited_controller_and_resumes_an_unchanged_one(tmp_path):
    path = project(tmp_path / "p")
    out = tmp_path / "out"
    assert run_suite(load_suite(path), out, workers=1).ok
    again = run_suite(load_suite(path), out, workers=1, resume=True)
    assert (again.skipped, again.finished) == (2, 0)
    (path.parent / "helper.py").write_text("OFFSET = 3.0\n")
    with pytest.raises(SuiteStateError, match="different suite"):
        run_suite(load_suite(path), out, workers=1, resume=True)


def test_reuse_copies_an_unchanged_controllers_runs_and_never_an_edited_ones(tmp_path):
    path = project(tmp_path / "p")
    donor = tmp_path / "donor"
    assert run_suite(load_suite(path), donor, workers=1).ok
    same = run_suite(load_suite(path), tmp_path / "same", workers=1, reuse=[donor])
    assert (same.reused, same.finished) == (2, 0)
    (path.parent / "helper.py").write_text("OFFSET = 3.0\n")  # a sibling module edited
    edited = run_suite(load_suite(path), tmp_path / "edited", workers=1, reuse=[donor])
    assert (edited.reused, edited.finished) == (0, 2)
    # computed with the edited source (in this very process), not the first import's
    alone = run_suite(load_suite(path), tmp_path / "alone", workers=1)
    assert alone.ok and run_files(tmp_path / "edited") == run_files(tmp_path / "alone")
    assert run_files(tmp_path / "edited") != run_files(tmp_path / "same")


def test_a_cluster_gets_the_controllers_folder_and_a_worker_finds_its_copy(tmp_path):
    path = project(tmp_path / "here" / "proj")
    ref = controller_ref(f"{path.parent / 'mine.py'}:make")
    spec = RunSpec("empty", "mine", "kinematic", 1, 0, 5, controller=ref)
    assert user_module_dirs([spec]) == [str(path.parent)]
    builtin = RunSpec("empty", "braitenberg", "kinematic", 1, 0, 5)
    assert user_module_dirs([builtin]) == []  # antnav's own: nothing to send
    # Another machine: the planned path does not exist, the folder came as a package of its
    # name on sys.path (what py_modules does); the copy's digest is the planned one.
    elsewhere = tmp_path / "worker"
    shutil.copytree(path.parent, elsewhere / "proj")
    (elsewhere / "proj" / "__init__.py").write_text("")
    gone = f"{tmp_path / 'gone' / 'proj' / 'mine.py'}:make"
    sys.path.insert(0, str(elsewhere))
    try:
        assert source_digest(gone) == ref.digest
    finally:
        sys.path.remove(str(elsewhere))


def test_joining_a_cluster_sends_the_folders_as_py_modules(tmp_path, monkeypatch):
    pytest.importorskip("ray")
    import ray

    from antnav.runs import backends

    calls = []
    monkeypatch.setattr(ray, "is_initialized", lambda: False)
    monkeypatch.setattr(ray, "init", lambda **kwargs: calls.append(kwargs))
    monkeypatch.setattr(ray, "shutdown", lambda: None)
    with backends.ray_instance(1, "ray://head:10001", ["/p/proj"]):
        pass
    assert calls[0]["address"] == "ray://head:10001"
    assert calls[0]["runtime_env"] == {"py_modules": ["/p/proj"]}
