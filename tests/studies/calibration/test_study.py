"""Study files are validated once: a bad key or value is one StudyError naming the key."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

import pytest

from antnav.studies import StudyError, load_study
from tests.studies.conftest import synthetic_text

ROOT = Path(__file__).resolve().parents[3]


def test_synthetic_study_loads(write_study):
    study = load_study(write_study(synthetic_text()))
    assert study.name == "synthetic"
    assert [p.label for p in study.parameters] == ["eta_r", "sensor_range"]
    eta_r = study.parameters[0]
    assert (eta_r.target, eta_r.systems, eta_r.kind, eta_r.low, eta_r.high) == (
        "overrides",
        ("system1",),
        "float",
        0.1,
        2.0,
    )
    assert study.search.trials == 8 and study.search.parallel == 2
    assert [s.name for s in study.stages] == ["screen"]
    assert study.objective.claims[0].options["target"] == {"eta_r": 1.2, "sensor_range": 6.5}


def _edit(text: str, old: str, new: str) -> str:
    assert old in text
    return text.replace(old, new, 1)


BASE = synthetic_text()
CASES = [
    # (what is wrong, the edit, the key named)
    ("unknown top key", "bogus = 1\n" + BASE, "bogus"),
    ("unknown search key", _edit(BASE, "parallel = 2", "paralel = 2"), "search.paralel"),
    ("zero trials", _edit(BASE, "trials = 8", "trials = 0"), "search.trials"),
    ("unknown sampler", _edit(BASE, "parallel = 2", 'sampler = "cmaes"'), "search.sampler"),
    ("range reversed", _edit(BASE, "high = 2.0", "high = 0.05"), "parameters.eta_r.high"),
    (
        "unknown target",
        _edit(BASE, 'target = "world_config"', 'target = "world"'),
        "parameters.sensor_range.target",
    ),
    (
        "log with low 0",
        _edit(BASE, "low = 0.1\nhigh = 2.0", "low = 0.0\nhigh = 2.0\nlog = true"),
        "parameters.eta_r.low",
    ),
    (
        "unknown brain field",
        _edit(BASE, "[parameters.eta_r]", "[parameters.eta_r]\nkey = 'eta_rr'"),
        "parameters.eta_r",
    ),
    (
        "value the brain rejects",
        _edit(BASE, "low = 0.1\nhigh = 2.0", "low = -1.0\nhigh = 2.0"),
        "parameters.eta_r",
    ),
    ("value the world rejects", _edit(BASE, "low = 4.0", "low = -4.0"), "parameters.sensor_range"),
    (
        "system not in a suite",
        _edit(BASE, 'systems = ["system1"]\nlow', 'systems = ["system2"]\nlow'),
        "parameters.eta_r",
    ),
    ("runs set in a suite", _edit(BASE, "seed = 5", "runs = 5"), "suites.probe.runs"),
    ("unknown world", _edit(BASE, 'world = "empty"', 'world = "moon"'), "suites.probe.world"),
    ("unknown suite key", _edit(BASE, "seed = 5", "sed = 5"), "suites.probe.sed"),
    ("stage without iterations", _edit(BASE, "iterations = 10", ""), "stages.screen.iterations"),
    (
        "first stage with top",
        _edit(BASE, "iterations = 10", "iterations = 10\ntop = 2"),
        "stages.screen.top",
    ),
    (
        "later stage without top",
        BASE + "\n[stages.confirm]\nruns = 2\niterations = 20\n",
        "stages.confirm.top",
    ),
    (
        "unknown claim",
        _edit(BASE, 'name = "synthetic_distance"', 'name = "c9"'),
        "objective.claims[0].name",
    ),
    ("claim option unknown", _edit(BASE, "scale = {", "scales = {"), "objective.claims[0].scales"),
    (
        "cell of an unknown system",
        BASE + '\n[[objective.cells]]\nsuite = "probe"\nsystem = "system2"\nmetric = "captures"\n'
        "paper = 47\n",
        "objective.cells[0].system",
    ),
    (
        "cell of an unknown metric",
        BASE + '\n[[objective.cells]]\nsuite = "probe"\nsystem = "system1"\nmetric = "hits"\n'
        "paper = 47\n",
        "objective.cells[0].metric",
    ),
    ("not TOML", BASE + "\n[[[\n", "(syntax)"),
    (
        "max_top below top",
        BASE + "\n[stages.confirm]\nruns = 2\niterations = 20\ntop = 3\nmax_top = 2\n",
        "stages.confirm.max_top",
    ),
    ("one bootstrap draw", BASE + "\n[noise]\ndraws = 1\n", "noise.draws"),
    ("10**12 bootstrap draws", BASE + "\n[noise]\ndraws = 1_000_000_000_000\n", "noise.draws"),
    ("noise level of 1", BASE + "\n[noise]\ndraws = 10\nlevel = 1.0\n", "noise.level"),
    ("unknown noise key", BASE + "\n[noise]\ndraw = 10\n", "noise.draw"),
]


@pytest.mark.parametrize(("what", "text", "key"), CASES, ids=[c[0] for c in CASES])
def test_bad_study_names_the_key(write_study, what, text, key):
    path = write_study(text)
    with pytest.raises(StudyError) as caught:
        load_study(path)
    assert caught.value.key == key, str(caught.value)
    assert str(path) in str(caught.value)


def test_categorical_and_int_parameters(write_study):
    extra = (
        '\n[parameters.proud]\ntarget = "overrides"\nkey = "proud_from_learning_only"\n'
        "choices = [true, false]\n"
        '\n[parameters.lambda0]\ntarget = "overrides"\ntype = "int"\nlow = 1000\nhigh = 4000\n'
        "step = 100\n"
    )
    study = load_study(write_study(synthetic_text(extra=extra)))
    proud, lam = study.parameters[2], study.parameters[3]
    assert (proud.kind, proud.choices, proud.key) == (
        "categorical",
        (True, False),
        "proud_from_learning_only",
    )
    assert (lam.kind, lam.low, lam.high, lam.step) == ("int", 1000, 4000, 100)
    bad = synthetic_text(extra=extra.replace("choices = [true, false]", "choices = [1, 2]"))
    with pytest.raises(StudyError) as caught:
        load_study(write_study(bad, "bad.toml"))
    assert caught.value.key == "parameters.proud"


# sensitivity_*.toml are `antnav sensitivity` files (tests/studies/test_sensitivity_file.py).
STUDIES = sorted(
    p for p in (ROOT / "tasks" / "studies").glob("*.toml") if not p.stem.startswith("sensitivity")
)


#: Study files that ran before a check that now refuses a corner of their range, and what it
#: refuses (each still loads unchecked; the trials they ran all load, results/studies/<name>).
RAN_BEFORE_A_CHECK = {
    "joint_recovery": "start pose 'start_1' at (0, 0) u puts the robot on target",
}


@pytest.mark.slow
@pytest.mark.parametrize("path", STUDIES, ids=[p.stem for p in STUDIES])
def test_provided_study_files_validate(path):
    """Every study file in tasks/studies validates (those of RAN_BEFORE_A_CHECK unchecked,
    and checked they fail only on that check)."""
    if path.stem in RAN_BEFORE_A_CHECK:
        with pytest.raises(StudyError, match=re.escape(RAN_BEFORE_A_CHECK[path.stem])):
            load_study(path)
        load_study(path, check=False)
        return
    assert tomllib.loads(path.read_text())
    load_study(path)


@pytest.mark.parametrize("command", ["calibrate", "sensitivity"])
def test_a_binary_study_file_exits_2_naming_the_file(tmp_path, capsys, command):
    from antnav.cli import main

    path = tmp_path / "bin.toml"
    path.write_bytes(b"\xff\xfe\x00binary")
    out = tmp_path / "out"
    assert main([command, str(path), "--out", str(out)]) == 2
    assert f"{path}: (file): not a UTF-8 text file" in capsys.readouterr().err
    assert not out.exists()


def test_too_many_bootstrap_draws_are_refused_naming_the_bound(write_study):
    """10**12 draws passed, then the first trial asked for 7 TiB (np.empty(draws)); the
    bound is named, and the largest allowed value loads."""

    def text(draws):
        return BASE + f"\n[noise]\ndraws = {draws}\n"

    with pytest.raises(
        StudyError, match=r"noise\.draws: must be 0 \(off\) or 2\.\.100000 .*got 1000000000000"
    ):
        load_study(write_study(text(10**12)))
    assert load_study(write_study(text(100_000), "most.toml")).noise.draws == 100_000
