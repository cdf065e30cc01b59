"""Constants of some systems only, the ratio metric, the replicated base point and the CPU
ceiling of a sensitivity study (issue 32 item 4: System 2's own constants on Table II)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from antnav.studies.files import StudyError
from antnav.studies.sensitivity.base_point import effect_floor
from antnav.studies.sensitivity.run import run_sensitivity
from antnav.studies.sensitivity.study import load_sensitivity

STUDY = """
name = "s2only"
seed = 4
chunk = 2
{top}

[method]
trajectories = 2
levels = 4

[constants]
set = "none"
systems = {systems}
[constants.theta_hat]
low = 0.3
high = 1.2

[suites.table2]
world = "risky"
systems = ["system1", "system2"]
seed = 7

[size]
runs = 3
iterations = 400

[base_point]
replicates = {replicates}
seed_stride = {stride}

[metrics.ratio]
kind = "ratio"
suite = "table2"
systems = ["system1", "system2"]
metric = "collisions"
paper = {paper}

[metrics.s2]
kind = "count"
suite = "table2"
system = "system2"
metric = "collisions"
"""


def study_file(tmp_path, top="", systems='["system2"]', replicates=2, stride=50, paper="6.27"):
    path = tmp_path / "study.toml"
    path.write_text(
        STUDY.format(top=top, systems=systems, replicates=replicates, stride=stride, paper=paper)
    )
    return path


def summaries(folder: Path, pattern: str = "**/run_*/summary.json") -> list[dict]:
    """Every run's summary.json under ``folder`` (links followed)."""
    return [json.loads(p.read_text()) for p in sorted(folder.glob(pattern))]


def cached(out: Path) -> list[dict]:
    """The summaries of the study's run cache (runs/<key[:2]>/<key>/)."""
    return summaries(out / "runs", "*/*/summary.json")


def mean(values) -> float:
    values = list(values)
    return sum(values) / len(values)


@pytest.mark.slow
def test_system2_constants_leave_system1_one_run_key(tmp_path):
    """2 trajectories × (1 + 1) = 4 samples vary Θ̂ of System 2 only: System 1's 3 runs
    (seeds 7, 8, 9) are computed once for the whole design, and again only on the base
    point's second seed set (seeds 57, 58, 59); each ratio is System 1's mean collisions
    over System 2's, read here from the run folders' own summaries."""
    out = tmp_path / "out"
    outcome = run_sensitivity(load_sensitivity(study_file(tmp_path)), out, workers=1)
    assert len(outcome.records) == 4 and not outcome.failed
    system1 = sorted(s["seed"] for s in cached(out) if s["system"] == "system1")
    assert system1 == [7, 8, 9, 57, 58, 59]
    for row, record in outcome.records.items():
        runs = summaries(out / "samples" / "sample" / f"{row:04d}")
        s1 = mean(s["collisions"] for s in runs if s["system"] == "system1")
        s2 = mean(s["collisions"] for s in runs if s["system"] == "system2")
        assert {s["seed"] for s in runs} == {7, 8, 9}
        assert record["metrics"]["ratio"] == pytest.approx(s1 / s2)
        assert record["metrics"]["s2"] == pytest.approx(s2)
    # the base point: Θ̂ at the paper's 0.63, on seeds 7... and 57...
    assert sorted(outcome.base_records) == [0, 1]
    for k, record in outcome.base_records.items():
        assert record["values"] == {"theta_hat": 0.63} and record["error"] is None
        runs = summaries(out / "samples" / "base" / f"{k:04d}")
        assert sorted({s["seed"] for s in runs}) == [7 + 50 * k, 8 + 50 * k, 9 + 50 * k]
        assert all(s["overrides"]["theta_hat"] == 0.63 for s in runs if s["system"] == "system2")
    text = (out / "sensitivity.md").read_text()
    assert "## Base point (noise floor)" in text and "| `ratio` | 2 |" in text
    assert "## `ratio` toward the paper's 6.27" in text
    # "moved" is measured from the base point on the design's own seeds (replicate 0)
    assert f"(replicate 0: {outcome.base_records[0]['metrics']['ratio']:.4g};" in text
    assert "mean collisions of system1 over system2 in `table2` (the paper: 6.27)" in text


@pytest.mark.slow
def test_a_constant_for_every_system_changes_system1s_runs(tmp_path):
    """Without ``systems``, Θ̂ goes to System 1 too: its runs then differ per level (the
    independent check that the restriction above is what keeps them to one key)."""
    path = study_file(tmp_path, top="", systems='["system1", "system2"]', replicates=2)
    out = tmp_path / "out"
    run_sensitivity(load_sensitivity(path), out, workers=1)
    system1 = [s for s in cached(out) if s["system"] == "system1"]
    assert len({s["overrides"].get("theta_hat") for s in system1}) > 1


@pytest.mark.slow
def test_the_cpu_ceiling_stops_before_any_chunk_and_resume_goes_on(tmp_path):
    """A ceiling of 10⁻⁹ CPU-hours is passed at once: nothing is evaluated and the session
    says so; the same folder resumed without a ceiling (cpu_hours may change) finishes."""
    path = study_file(tmp_path, top="cpu_hours = 1e-9")
    out = tmp_path / "out"
    outcome = run_sensitivity(load_sensitivity(path), out, workers=1)
    assert outcome.stopped_by == "cpu_hours" and not outcome.records
    assert not outcome.base_records
    last = json.loads((out / "sessions.jsonl").read_text().splitlines()[-1])
    assert last["stopped_by"] == "cpu_hours"
    path.write_text(path.read_text().replace("cpu_hours = 1e-9", ""))
    again = run_sensitivity(load_sensitivity(path), out, resume=True, workers=1)
    assert again.stopped_by == "design" and len(again.records) == 4
    assert sorted(again.base_records) == [0, 1]


def test_the_noise_floor_is_sqrt2_sd_over_the_step():
    """p = 4 levels: Δ = 4 / (2 · 3) = 2/3 of the range, so sd 1 gives √2 · 1.5 = 2.1213."""

    class Method:
        levels = 4

    class Study:
        method = Method()

    assert effect_floor(Study(), 1.0) == pytest.approx(2.1213203, rel=1e-7)
    assert math.isnan(effect_floor(Study(), math.nan))


@pytest.mark.parametrize(
    ("change", "key"),
    [
        ({"systems": '["system9"]'}, "constants.systems"),
        ({"systems": "[]"}, "constants.systems"),
        ({"replicates": 1}, "base_point.replicates"),
        ({"stride": 2}, "base_point.seed_stride"),
        ({"paper": "nan"}, "metrics.ratio.paper"),
        ({"top": "cpu_hours = 0"}, "cpu_hours"),
        ({"top": 'cpu_hours = "1"'}, "cpu_hours"),
    ],
)
def test_a_bad_value_is_named(tmp_path, change, key):
    with pytest.raises(StudyError) as caught:
        load_sensitivity(study_file(tmp_path, **change), check=False)
    assert caught.value.key == key and "study.toml" in str(caught.value)


def test_a_ratio_needs_two_systems(tmp_path):
    path = study_file(tmp_path)
    path.write_text(
        path.read_text().replace(
            'kind = "ratio"\nsuite = "table2"\nsystems = ["system1", "system2"]',
            'kind = "ratio"\nsuite = "table2"\nsystems = ["system1"]',
        )
    )
    with pytest.raises(StudyError) as caught:
        load_sensitivity(path, check=False)
    assert caught.value.key == "metrics.ratio.systems" and "two systems" in caught.value.problem
