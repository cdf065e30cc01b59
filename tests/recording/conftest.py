"""Fixtures of the recording tests: rerun in strict mode, and rerun's home state watched."""

from __future__ import annotations

from pathlib import Path

import pytest
import rerun as rr

#: Where rerun's analytics would leave traces (config, queued events), see
#: antnav/recording/analytics.py. The recording layer must never create them.
RERUN_HOME_PATHS = (
    Path.home() / ".config" / "rerun",
    Path.home() / ".local" / "share" / "rerun",
)


def _home_state():
    state = {}
    for root in RERUN_HOME_PATHS:
        files = sorted(root.rglob("*")) if root.exists() else []
        state[str(root)] = [(str(f), f.stat().st_mtime_ns) for f in files if f.is_file()]
        state[str(root) + " exists"] = root.exists()
    return state


@pytest.fixture(autouse=True)
def strict_rerun():
    """A logging error raises instead of being dropped with a warning."""
    before = rr.strict_mode()
    rr.set_strict_mode(True)
    yield
    rr.set_strict_mode(before)


@pytest.fixture(autouse=True, scope="session")
def rerun_home_untouched():
    """Fails the session if a recording test wrote anything to rerun's home directories."""
    before = _home_state()
    yield
    after = _home_state()
    assert after == before, f"rerun's home state changed during the recording tests: {after}"
