"""Provenance of every result, never in the run cache key (issue 22, item 17)."""

from __future__ import annotations

import json
import platform
import shutil
import subprocess
from pathlib import Path

import pytest

from antnav.cli import main
from antnav.runs import provenance as prov

needs_git = pytest.mark.skipif(shutil.which("git") is None, reason="git is not installed")


def _git(root: Path, *args: str) -> str:
    return subprocess.run(
        ["git", "-C", str(root), *args], check=True, capture_output=True, text=True
    ).stdout.strip()


def _checkout(tmp_path: Path) -> Path:
    """A git checkout laid out as antnav's: pyproject.toml beside the package folder."""
    root = tmp_path / "checkout"
    (root / "antnav").mkdir(parents=True)
    (root / "pyproject.toml").write_text("[project]\nname = 'antnav'\n")
    (root / "antnav" / "__init__.py").write_text("")
    _git(tmp_path, "init", "-q", str(root))
    _git(root, "add", ".")
    _git(root, "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "first")
    return root


@needs_git
def test_git_state_of_a_checkout_and_its_dirty_flag(tmp_path):
    root = _checkout(tmp_path)
    head = _git(root, "rev-parse", "HEAD")
    assert prov.git_state(root / "antnav") == (head, False)
    (root / "logs").mkdir()
    (root / "logs" / "run.txt").write_text("untracked files do not count")
    assert prov.git_state(root / "antnav") == (head, False)
    (root / "pyproject.toml").write_text("[project]\nname = 'changed'\n")
    assert prov.git_state(root / "antnav") == (head, True)


@needs_git
def test_a_package_inside_another_repository_is_no_checkout(tmp_path):
    # a wheel installed into a venv that lies inside someone's repository
    root = _checkout(tmp_path)
    site = root / "venv" / "site-packages"
    (site / "antnav").mkdir(parents=True)
    (site / "pyproject.toml").write_text("")  # even with a pyproject.toml beside it
    assert prov.git_state(site / "antnav") == ("unknown", None)
    (site / ".git").mkdir()  # a broken .git folder: git fails, no traceback
    assert prov.git_state(site / "antnav") == ("unknown", None)


def test_no_checkout_or_no_git_is_unknown(tmp_path, monkeypatch):
    (tmp_path / "antnav").mkdir()
    assert prov.git_state(tmp_path / "antnav") == ("unknown", None)
    # antnav's own checkout, with no git on PATH
    monkeypatch.setenv("PATH", str(tmp_path))
    assert prov.git_state() == ("unknown", None)


def test_provenance_is_computed_once_per_process(monkeypatch):
    prov.provenance.cache_clear()
    calls = []
    monkeypatch.setattr(prov, "git_state", lambda: calls.append(1) or ("abc", False))
    first, second = prov.provenance(), prov.provenance()
    assert first is second and calls == [1]
    assert (first["git_commit"], first["git_dirty"]) == ("abc", False)
    prov.provenance.cache_clear()


def test_provenance_names_the_versions_in_use():
    import dm_control
    import mujoco
    import numpy

    import antnav

    record = prov.provenance()
    assert record["antnav"] == antnav.__version__
    assert record["python"] == platform.python_version()
    assert record["numpy"] == numpy.__version__
    assert record["mujoco"] == mujoco.__version__
    assert record["dm_control"] == getattr(dm_control, "__version__", record["dm_control"])
    assert record["cpu"] and record["cpu"] != "unknown"
    assert set(record) == {
        *("antnav", "git_commit", "git_dirty", "python"),
        *("numpy", "mujoco", "dm_control", "cpu"),
    }


def test_provenance_line_says_the_commit_and_whether_it_was_dirty():
    record = {**prov.provenance(), "git_commit": "0123456789abcdef", "git_dirty": True}
    assert "(commit 0123456789ab, dirty)" in prov.provenance_line(record)
    assert "(commit 0123456789ab, clean)" in prov.provenance_line({**record, "git_dirty": False})
    assert "(commit unknown)" in prov.provenance_line({**record, "git_commit": "unknown"})
    assert prov.provenance_line(None) == "not recorded"


SUITE = """name = "tiny"
world = "empty"
systems = ["system1"]
runs = 2
iterations = 20
"""


def test_runs_and_suite_reports_record_it_and_the_cache_key_ignores_it(tmp_path, monkeypatch):
    from antnav.runs.suite import load_suite
    from antnav.studies.run_cache import run_key

    suite_file = tmp_path / "tiny.toml"
    suite_file.write_text(SUITE)
    out = tmp_path / "suite"
    assert (
        main(["suite", str(suite_file), "--out", str(out), "--workers", "1", "--no-progress"]) == 0
    )
    summaries = [json.loads(p.read_text()) for p in sorted(out.rglob("summary.json"))]
    assert len(summaries) == 2
    assert all(s["provenance"] == prov.provenance() for s in summaries)
    session = json.loads((out / "sessions.jsonl").read_text().splitlines()[-1])
    assert session["provenance"] == prov.provenance()
    text = (out / "report.md").read_text()
    assert "## Provenance" in text
    assert f"- 2 runs: {prov.provenance_line(prov.provenance())}" in text
    # another machine, another commit: the same runs by key (COMPAT rule 2)
    spec = load_suite(suite_file).planned_runs()[0].spec
    key = run_key(spec)
    prov.provenance.cache_clear()
    monkeypatch.setattr(prov, "git_state", lambda: ("f" * 40, True))
    monkeypatch.setattr(prov, "cpu_model", lambda: "another CPU")
    assert prov.provenance()["cpu"] == "another CPU"
    assert run_key(spec) == key
    prov.provenance.cache_clear()


def test_a_report_of_runs_without_provenance_says_so(tmp_path):
    text = prov.markdown([None, None, prov.provenance()])
    assert "- 2 runs: not recorded" in text
    assert f"- 1 runs: {prov.provenance_line(prov.provenance())}" in text


@needs_git
def test_git_state_writes_nothing_into_the_checkouts_git_folder(tmp_path):
    """`git status` refreshes a stale index (a tracked file touched, its content the same)
    by taking .git/index.lock and rewriting .git/index; the provenance's must not."""
    import os

    root = _checkout(tmp_path)
    index = root / ".git" / "index"
    later = index.stat().st_mtime_ns + 10**10  # 10 s on: the index's stat data are stale
    os.utime(root / "pyproject.toml", ns=(later, later))
    before = (index.read_bytes(), index.stat().st_mtime_ns)
    assert prov.git_state(root / "antnav")[1] is False
    assert (index.read_bytes(), index.stat().st_mtime_ns) == before
    assert not (root / ".git" / "index.lock").exists()
