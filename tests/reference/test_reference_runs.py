"""Every default result stays bit for bit what it was when the reference runs were saved."""

from __future__ import annotations

import json

import pytest

from tests.reference.cases import CASES, REFERENCE_FILE, run_case

SAVED = json.loads(REFERENCE_FILE.read_text())


def test_the_saved_runs_contain_every_kind_of_event():
    kinds = {e[1] for runs in SAVED.values() for run in runs for e in run["events"]}
    assert kinds == {"collision", "capture", "monotony"}


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_run_equals_the_saved_reference(case):
    name, *args = case
    assert run_case(*args) == SAVED[name]
