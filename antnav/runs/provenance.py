"""Where a result came from: antnav's version and commit, the libraries, the CPU (issue 22).

Each run's summary.json holds :func:`provenance` under ``"provenance"``, and each suite's
report, study's study.md and sensitivity study's sensitivity.md say it (:func:`markdown`).
It is never part of a run's cache key (COMPAT rule 2): two machines computing the same run
name the same run. Computed once per process (the git commit costs two short ``git``
calls; library versions are read from their installed metadata, nothing is imported).
"""

from __future__ import annotations

import functools
import os
import platform
import subprocess
from importlib import metadata
from pathlib import Path

from antnav import __version__

UNKNOWN = "unknown"
#: Distributions whose versions are recorded, by the key they are recorded under.
LIBRARIES = {"numpy": "numpy", "mujoco": "mujoco", "dm_control": "dm-control"}
#: Seconds a git call may take before the commit is "unknown".
GIT_TIMEOUT = 5.0


def _git(root: Path, *args: str) -> str | None:
    """``git -C root ARGS`` output, None if git is missing, fails or hangs.

    With ``GIT_OPTIONAL_LOCKS=0``: ``git status`` would otherwise refresh the checkout's
    index, taking ``.git/index.lock`` and rewriting ``.git/index``, so every run would
    write into the checkout (and fight a user's own git command for the lock)."""
    try:
        done = subprocess.run(
            ["git", "-C", str(root), *args],
            capture_output=True,
            text=True,
            timeout=GIT_TIMEOUT,
            stdin=subprocess.DEVNULL,
            env={**os.environ, "GIT_OPTIONAL_LOCKS": "0"},
        )
    except (OSError, subprocess.SubprocessError):
        return None
    return done.stdout.strip() if done.returncode == 0 else None


def git_state(package: Path | None = None) -> tuple[str, bool | None]:
    """(commit, dirty) of the checkout antnav runs from; ("unknown", None) when it does not
    run from a git checkout of its own (a wheel install, no git, an unreadable repository).

    package: the ``antnav`` package folder (default this one). Its parent must be the top
    of the checkout, so a wheel installed inside some other repository's tree names none.
    dirty: tracked files differ from the commit (untracked files do not count).
    """
    package = Path(package) if package is not None else Path(__file__).resolve().parents[1]
    root = package.parent
    if not (root / "pyproject.toml").is_file() or not (root / ".git").exists():
        return UNKNOWN, None
    top = _git(root, "rev-parse", "--show-toplevel")
    if top is None or Path(top).resolve() != root.resolve():
        return UNKNOWN, None
    commit = _git(root, "rev-parse", "HEAD")
    if not commit:
        return UNKNOWN, None
    status = _git(root, "status", "--porcelain", "--untracked-files=no")
    return commit, None if status is None else bool(status)


def cpu_model() -> str:
    """The CPU's model name (Linux: /proc/cpuinfo), else what the platform says."""
    try:
        for line in Path("/proc/cpuinfo").read_text(errors="replace").splitlines():
            key, _, value = line.partition(":")
            if key.strip() in ("model name", "Hardware", "Processor") and value.strip():
                return " ".join(value.split())
    except OSError:
        pass
    return platform.processor() or platform.machine() or UNKNOWN


def _version(distribution: str) -> str:
    try:
        return metadata.version(distribution)
    except metadata.PackageNotFoundError:
        return UNKNOWN


@functools.cache
def provenance() -> dict:
    """This process's provenance (computed once): antnav's version, git commit and dirty
    flag, the Python, numpy, MuJoCo and dm_control versions, and the CPU model."""
    commit, dirty = git_state()
    return {
        "antnav": __version__,
        "git_commit": commit,
        "git_dirty": dirty,
        "python": platform.python_version(),
        **{key: _version(name) for key, name in LIBRARIES.items()},
        "cpu": cpu_model(),
    }


def provenance_line(record: dict | None) -> str:
    """One line of a provenance record, e.g. "antnav 0.1.0 (commit 0264fe8, clean), Python
    3.11.2, numpy 2.4.6, MuJoCo 4.0.1, dm_control 1.0.52, CPU ..."."""
    if not record:
        return "not recorded"
    commit = record.get("git_commit", UNKNOWN)
    dirty = record.get("git_dirty")
    state = (
        ""
        if commit == UNKNOWN
        else (", dirty" if dirty else ", clean" if dirty is not None else "")
    )
    short = commit if commit == UNKNOWN else commit[:12]
    return (
        f"antnav {record.get('antnav', UNKNOWN)} (commit {short}{state}), Python "
        f"{record.get('python', UNKNOWN)}, numpy {record.get('numpy', UNKNOWN)}, MuJoCo "
        f"{record.get('mujoco', UNKNOWN)}, dm_control {record.get('dm_control', UNKNOWN)}, "
        f"CPU {record.get('cpu', UNKNOWN)}"
    )


def section_lines(records: list[dict | None] | None = None, what: str = "runs") -> list[str]:
    """A report's provenance section as lines: a heading, each distinct record of
    ``records`` (the runs' summaries or a study's sessions; None for those written before
    antnav recorded it) with its count, then this process's (the one writing the report)."""
    lines = ["## Provenance", ""]
    if records is not None:
        counts: dict[str, int] = {}
        for record in records:
            text = provenance_line(record)
            counts[text] = counts.get(text, 0) + 1
        for text, count in sorted(counts.items(), key=lambda item: -item[1]):
            lines.append(f"- {count} {what}: {text}")
    lines.append(f"- this report: {provenance_line(provenance())}")
    return lines


def markdown(records: list[dict | None] | None = None, what: str = "runs") -> str:
    """:func:`section_lines` as a Markdown block (a blank line before it)."""
    return "\n" + "\n".join(section_lines(records, what)) + "\n"
