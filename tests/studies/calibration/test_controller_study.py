"""A study searches a controller's params like a brain's constants (target "controllers")."""

from __future__ import annotations

import tomllib

import optuna
import pytest

from antnav.runs.results import read_summary
from antnav.runs.suite import load_suite
from antnav.studies import load_study
from antnav.studies.calibration.search import open_storage, run_study
from antnav.studies.calibration.study import StudyError

STUDY = """
name = "vehicle_fit"
seed = 4
held_out = ["nothing: a test"]

[search]
trials = 3
parallel = 1
startup_trials = 3

[parameters.avoid]
target = "controllers"
key = "avoid_gain_deg"
low = 20.0
high = 90.0

[suites.risky]
world = "risky"
systems = ["braitenberg"]
seed = 11

[stages.screen]
runs = 1
iterations = 200

[[objective.cells]]
suite = "risky"
system = "braitenberg"
metric = "collisions"
paper = 1
paper_iterations = 200
"""


def test_each_trial_runs_the_vehicle_at_its_value_and_best_toml_keeps_it(tmp_path):
    path = tmp_path / "study.toml"
    path.write_text(STUDY)
    out = tmp_path / "out"
    outcome = run_study(load_study(path), out, workers=1, show_progress=False)
    assert outcome.trials_done == 3
    study = optuna.load_study(study_name="vehicle_fit", storage=open_storage(out, None))
    for trial in study.get_trials():
        run = out / "trials" / "screen" / f"{trial.number:04d}" / "risky" / "risky"
        summary = read_summary(run / "braitenberg" / "run_000")
        assert summary["controller"]["params"] == {"avoid_gain_deg": trial.params["avoid"]}
    best = tomllib.loads((out / "best.toml").read_text())
    params = best["controllers"]["braitenberg"]["params"]
    assert params == {"avoid_gain_deg": outcome.best["params"]["avoid"]}
    # best.toml's tables lay over the study's suite as an overlay does
    overlay = tmp_path / "best_vehicle.toml"
    overlay.write_text(
        'world = "risky"\nsystems = ["braitenberg"]\nruns = 1\niterations = 200\n'
        f"[controllers.braitenberg.params]\navoid_gain_deg = {params['avoid_gain_deg']!r}\n"
    )
    ref = load_suite(overlay, check_worlds=False).controllers["braitenberg"]
    assert ref.params == params and ref.reference == "antnav.controllers.braitenberg:vehicle"


def test_a_value_the_controller_refuses_is_named_by_its_parameter_or_its_suite(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(STUDY.replace('key = "avoid_gain_deg"', 'key = "avoid_gain"'))
    with pytest.raises(StudyError) as caught:
        load_study(path)
    assert caught.value.key == "parameters.avoid"
    assert "unexpected keyword argument 'avoid_gain'" in str(caught.value)
    # the suite's own table at fault, the parameter fine: named as the suite's
    own = STUDY.replace("seed = 11\n", "seed = 11\n[suites.risky.controllers.braitenberg]\n"
                        "params = { nonsense = 1 }\n")  # fmt: skip
    path.write_text(own)
    with pytest.raises(StudyError) as caught:
        load_study(path)
    assert caught.value.key == "suites.risky.systems" and "'nonsense'" in str(caught.value)
