"""What a study leaves: best.toml ready for a suite, study.md, figures, suite layouts."""

from __future__ import annotations

import tomllib

import pytest

from antnav.runs.suite import suite_from_data
from antnav.studies import load_study
from antnav.studies.calibration.outputs import best_tables
from antnav.studies.calibration.search import run_study
from tests.studies.conftest import synthetic_text


def run(path, out, **kwargs):
    return run_study(load_study(path), out, workers=1, show_progress=False, **kwargs)


@pytest.mark.slow
def test_outputs(write_study, tmp_path):
    path = write_study(synthetic_text(trials=6))
    out = tmp_path / "out"
    outcome = run(path, out)
    best = tomllib.loads((out / "best.toml").read_text())
    assert best == {
        "overrides": {"system1": {"eta_r": outcome.best["params"]["eta_r"]}},
        "world_config": {"sensor_range": outcome.best["params"]["sensor_range"]},
    }
    text = (out / "study.md").read_text()
    for heading in ("## Fitted and held out", "## Best", "## Parameter importance", "## Cost"):
        assert heading in text
    assert "nothing: a test" in text and "trials/hour" in text and "robot-iterations/s" in text
    # provenance (issue 22): the session's, and the report writer's
    assert "## Provenance" in text and "- 1 sessions: antnav " in text
    assert "- this report: antnav " in text
    assert (out / "figures" / "history.png").stat().st_size > 1000
    # Each trial's suite is in the usual layout: `antnav report` reads it.
    from antnav.report.render import report

    files = report(out / "trials" / "screen" / "0000" / "probe")
    assert files.markdown.is_file()


def test_best_tables_place_each_value(write_study, tmp_path):
    parameters = """
[parameters.eta_r]
target = "overrides"
low = 0.1
high = 2.0

[parameters.beta_a]
target = "overrides"
systems = ["system2"]
low = 0.1
high = 1.0

[parameters.sensor_range]
target = "world_config"
low = 4.0
high = 12.0
"""
    extra = '\n[suites.other]\nworld = "empty"\nsystems = ["system1", "system2"]\n'
    study = load_study(write_study(synthetic_text(parameters=parameters, extra=extra)))
    tables = best_tables(study, {"eta_r": 0.5, "beta_a": 0.3, "sensor_range": 7.0})
    assert tables == {
        "overrides": {"system1": {"eta_r": 0.5}, "system2": {"eta_r": 0.5, "beta_a": 0.3}},
        "world_config": {"sensor_range": 7.0},
    }
    # Ready for a suite file: a suite with these tables validates.
    suite = {"world": "empty", "systems": ["system1", "system2"], "runs": 1, "iterations": 5}
    built = suite_from_data({**suite, **tables}, tmp_path / "s.toml")
    assert built.overrides["system2"] == {"eta_r": 0.5, "beta_a": 0.3}
