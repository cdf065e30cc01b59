"""Every default result stays bit for bit what it was when the reference runs were saved."""

from __future__ import annotations

import json

import pytest

from tests.reference.cases import CASES, REFERENCE_FILE, SUITE_CASES, run_case, run_packed

SAVED = json.loads(REFERENCE_FILE.read_text())


def test_the_saved_runs_contain_every_kind_of_event():
    kinds = {e[1] for runs in SAVED.values() for run in runs for e in run["events"]}
    assert kinds == {"collision", "capture", "monotony"}


@pytest.mark.slow
@pytest.mark.parametrize("case", CASES + SUITE_CASES, ids=[c[0] for c in CASES + SUITE_CASES])
def test_run_equals_the_saved_reference(case):
    name, *args = case
    assert run_case(*args) == SAVED[name]


def test_the_suite_cases_cover_non_default_values_and_both_drives():
    drives = {case[3] for case in SUITE_CASES}
    assert drives == {"kinematic", "dynamic"}
    # every suite case runs at some world value and geometry the defaults do not have
    assert all(case[7] and case[8] for case in SUITE_CASES)


@pytest.mark.slow
@pytest.mark.parametrize("drive", ["kinematic", "dynamic"])
def test_suite_cases_packed_with_strangers_equal_their_saved_runs(drive):
    # The suite cases saved before packing existed (each a batch of its own), now packed:
    # the cases that may share a batch (a suite's values and quick variants: other λ(0)) in
    # one, with a stranger run of another sensor range, target-return rule, arena side and
    # constants (cases.stranger); every saved run comes out the same (issue 23).
    cases = [case for case in SUITE_CASES if case[3] == drive]
    packed, batches = run_packed(cases)
    for name, runs in packed.items():
        assert runs == SAVED[name], name
    assert max(len(names) for names in batches) >= 2  # cases of other constants together
