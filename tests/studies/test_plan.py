"""One study plan under both drivers (issue 33): a calibration is a plan with a search, an
objective and its noise, a sensitivity study a plan with a method and its metrics, and the
study folders written before still resume (their stored state is what the files give)."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import pytest

from antnav.studies import Study, load_study
from antnav.studies.plan import StudyPlan
from antnav.studies.sensitivity.study import SensitivityStudy, load_sensitivity
from antnav.studies.space import Parameter

ROOT = Path(__file__).resolve().parents[2]
PLAN = {"path", "name", "description", "seed", "suites", "stages", "parameters", "batch_size",
        "data"}  # fmt: skip


def own_fields(kind) -> set[str]:
    return {f.name for f in dataclasses.fields(kind)} - PLAN


def test_both_drivers_share_the_plan_and_add_only_their_own_parts():
    assert {f.name for f in dataclasses.fields(StudyPlan)} == PLAN
    assert own_fields(Study) == {"search", "objective", "held_out", "noise"}
    assert own_fields(SensitivityStudy) == {
        "method", "metrics", "claims", "base_source", "chunk", "comparable", "cpu_hours",
        "replicates",
    }  # fmt: skip


def test_a_sensitivity_study_is_a_plan_not_a_calibration():
    study = load_sensitivity(ROOT / "tasks" / "studies" / "sensitivity_p.toml", check=False)
    assert isinstance(study, StudyPlan) and not isinstance(study, Study)
    assert len(study.stages) == 1 and study.batch_size == study.data.get("batch_size", 16)
    # its constants are study parameters: overrides of every system, each with its base
    assert all(isinstance(c, Parameter) and c.target == "overrides" for c in study.constants)
    kappa = next(c for c in study.constants if c.label == "kappa")
    assert kappa.low < kappa.base < kappa.high and kappa.log


def test_a_calibrations_batch_size_is_its_plans():
    study = load_study(ROOT / "tasks" / "studies" / "smoke.toml", check=False)
    assert study.batch_size == study.data.get("search", {}).get("batch_size", 16)
    assert not hasattr(study.search, "batch_size")


#: The committed study folders (results/studies/NAME) and the state --resume compares.
FOLDERS = [
    ("joint_recovery", "study.json"),
    ("joint_stage1", "study.json"),
    ("table1_fit", "study.json"),
    ("table2_search", "study.json"),
    ("sensitivity_p", "sensitivity.json"),
    ("sensitivity_p_oat", "sensitivity.json"),
]


@pytest.mark.parametrize(("name", "state"), FOLDERS)
def test_a_study_folder_written_before_still_resumes(name, state):
    path = ROOT / "tasks" / "studies" / f"{name}.toml"
    stored = json.loads((ROOT / "results" / "studies" / name / state).read_text())["study"]
    if state == "study.json":
        now = json.loads(json.dumps(load_study(path, check=False).comparable()))
    else:
        now = load_sensitivity(path, check=False).comparable
    assert now == stored
