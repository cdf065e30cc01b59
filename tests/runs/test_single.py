"""One run on its own (antnav run / demo): files and the summary, figures by the report; a
failing run."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from antnav.report.render import report
from antnav.runs import RunSpec, run_batch, single
from antnav.runs.layout import WORLD_JSON
from antnav.runs.results import ERROR, SUMMARY
from antnav.world import load_world

SPEC = RunSpec("empty", "system1", "kinematic", 3, 1, 600, {})  # collisions and captures


@pytest.mark.slow
def test_run_one_writes_the_run_and_its_world_and_the_report_draws_it(tmp_path):
    summary = single.run_one(SPEC, load_world("empty"), tmp_path)
    assert json.loads((tmp_path / SUMMARY).read_text()) == summary
    (alone,) = run_batch([SPEC])  # the same spec, run without the files around it
    assert alone.counts["collisions"] > 0 and alone.counts["captures"] > 0
    for kind, count in alone.counts.items():
        assert summary[kind] == count, kind
    assert summary["iterations"] == 600 and summary["seed"] == 3 and summary["start"] == 1
    assert json.loads((tmp_path / WORLD_JSON).read_text())["name"] == "empty"
    assert not list(tmp_path.glob("*.png"))  # figures are the report's
    report(tmp_path)
    assert {p.name for p in tmp_path.glob("*.png")} == {"trajectory.png", "learning.png"}
    assert not (tmp_path / ERROR).exists()


def test_a_failed_run_keeps_its_error_and_draws_nothing(tmp_path, monkeypatch):
    (good,) = run_batch([SPEC])
    failed = dataclasses.replace(good, poses=np.zeros((1, 3)), error="FloatingPointError: boom")
    monkeypatch.setattr(single, "run_batch", lambda specs, observer=None, **_: [failed])
    with pytest.raises(single.RunFailed, match="boom") as info:
        single.run_one(SPEC, load_world("empty"), tmp_path)
    assert str(tmp_path / ERROR) in str(info.value)
    assert (tmp_path / ERROR).read_text() == "FloatingPointError: boom"
    assert not (tmp_path / SUMMARY).exists() and not (tmp_path / WORLD_JSON).exists()
    assert not list(tmp_path.glob("*.png"))
