"""Importing antnav has no side effects on the user's matplotlib: the backend they chose stays.

Each check runs in a fresh interpreter, so nothing this test process imported counts.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

# "svg" is a real, headless backend that antnav itself never selects.
CHECK = """
import sys
import matplotlib
before = matplotlib.rcParams._get("backend")
{body}
after = matplotlib.rcParams._get("backend")
assert before == "svg", before
assert after == before, f"backend changed from {{before!r}} to {{after!r}}"
assert "matplotlib.pyplot" not in sys.modules, "pyplot was imported"
print("ok")
"""


@pytest.fixture(scope="module")
def mpl_config(tmp_path_factory) -> Path:
    """One fresh matplotlib config folder for this module's interpreters: none of the user's
    settings, and the font cache built once (by the first that needs it), not per test."""
    return tmp_path_factory.mktemp("mpl")


def run_isolated(body: str, tmp_path: Path, mpl_config: Path) -> None:
    env = dict(os.environ, MPLBACKEND="svg", MPLCONFIGDIR=str(mpl_config))
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), env.get("PYTHONPATH")]))
    done = subprocess.run(
        [sys.executable, "-c", CHECK.format(body=body)],
        env=env,
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "ok"


@pytest.mark.slow
@pytest.mark.parametrize(
    "modules",
    [
        "antnav",
        "antnav.runs",
        "antnav.cli",
        "antnav.report.figures, antnav.report.render, antnav.runs.schedule",
    ],
)
def test_importing_leaves_the_matplotlib_backend_alone(modules, tmp_path, mpl_config):
    run_isolated(f"import {modules}", tmp_path, mpl_config)


def test_drawing_a_figure_leaves_the_backend_and_pyplot_alone(tmp_path, mpl_config):
    body = f"""
import numpy as np
from pathlib import Path
from antnav.report import figures
from antnav.runs.results import EventTable
events = EventTable(*(np.array(v) for v in ([7], ["monotony"], [0.0], [0.0], [""])))
path = figures.learning_figure(Path({str(tmp_path / "l.png")!r}), events, 10)
assert path.read_bytes()[:8] == b"\\x89PNG\\r\\n\\x1a\\n"
"""
    run_isolated(body, tmp_path, mpl_config)
