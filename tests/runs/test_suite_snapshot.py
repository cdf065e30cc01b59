"""Every suite of the snapshot (tests/runs/suite_snapshot.py) resolves as it did before
overlays: the same content for ``--resume`` and the same planned run keys.

The snapshot holds what a folder written then keeps in suite.json; ``--resume`` compares it
through today's rule (:func:`antnav.runs.schedule._comparable`: the paper's reference values,
which change no run, are left out), so the test does too."""

from __future__ import annotations

import json

import pytest

from antnav.runs.schedule import _comparable
from tests.runs.suite_snapshot import SNAPSHOT_FILE, resolved

SNAPSHOT = json.loads(SNAPSHOT_FILE.read_text())


@pytest.mark.parametrize("relpath", sorted(SNAPSHOT))
def test_a_suite_resolves_as_it_did_before_overlays(relpath):
    now = resolved(relpath)
    assert now["suite"] == _comparable(SNAPSHOT[relpath]["suite"])
    assert now["run_keys"] == SNAPSHOT[relpath]["run_keys"]
