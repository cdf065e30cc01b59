"""Sensitivity study files: each bad key or value is one StudyError naming it; the
provided files load."""

from __future__ import annotations

from pathlib import Path

import pytest

from antnav.studies import StudyError
from antnav.studies.sensitivity.study import load_sensitivity
from tests.studies.sensitivity.test_run import CONSTANTS, SYNTHETIC

ROOT = Path(__file__).resolve().parents[3]


def text(constants=CONSTANTS) -> str:
    return SYNTHETIC.format(seed=1, trajectories=4, chunk=2, iterations=10, constants=constants)


@pytest.mark.parametrize(
    ("old", "new", "key"),
    [
        ('name = "synth"', 'name = "synth"\nbogus = 1', "bogus"),
        ("levels = 4", "levels = 3", "method.levels"),
        ("levels = 4", 'levels = 4\nname = "fast"', "method.name"),
        ("trajectories = 4", "trajectories = 1", "method.trajectories"),
        ('set = "none"', 'set = "Q"', "constants.set"),
        ('set = "none"', 'set = "none"\nfactors = [2.0, 0.5]', "constants.factors"),
        ('set = "none"', 'set = "none"\nexclude = ["nope"]', "constants.exclude"),
        ("high = 1.6", "high = 0.3", "constants.eta_r.high"),
        ("low = 0.1\n", "low = -0.1\n", "constants.beta_a.low"),
        ("[constants.beta_a]", "[constants.monotony]\n[constants.beta_a]", "constants.monotony"),
        ("[constants.beta_a]", "[constants.no_such]\n[constants.beta_a]", "constants.no_such"),
        ("iterations = 10", "iterations = 0", "size.iterations"),
        ('system = "system1"', 'system = "system2"', "metrics.collisions.system"),
        ('metric = "collisions"\n', 'metric = "bumps"\n', "metrics.collisions.metric"),
        ('kind = "count"', 'kind = "quotient"', "metrics.collisions.kind"),
        ('holds = "<= 0.2"', 'holds = "about 0.2"', "claims.near.holds"),
        ('metric = "synth"', 'metric = "nope"', "claims.near.metric"),
        ('world = "empty"', 'world = "nowhere"', "suites.probe.world"),
    ],
)
def test_a_bad_key_is_named(tmp_path, old, new, key):
    source = text()
    assert old in source
    path = tmp_path / "bad.toml"
    path.write_text(source.replace(old, new, 1))
    with pytest.raises(StudyError) as caught:
        load_sensitivity(path)
    assert caught.value.key == key, caught.value
    assert str(path) in str(caught.value)


def test_top_of_needs_a_finished_study(tmp_path):
    path = tmp_path / "top.toml"
    path.write_text(text().replace('set = "none"', 'set = "P"\ntop_of = "nowhere"\ntop = 2'))
    with pytest.raises(StudyError, match="ranking") as caught:
        load_sensitivity(path)
    assert caught.value.key == "constants.top_of"
    (tmp_path / "nowhere").mkdir()
    (tmp_path / "nowhere" / "ranking.json").write_text(
        '{"complete": true, "constants": ["zzz", "beta_a", "phi", "eta_r"]}'
    )
    study = load_sensitivity(path)
    assert [c.label for c in study.constants] == ["beta_a", "phi"]  # the file's, best first


def test_a_best_toml_sets_the_base(tmp_path):
    (tmp_path / "best.toml").write_text(
        "[overrides.system1]\nkappa = 0.004\nactuator_width = 3.0\n"
        "[world_config]\nsensor_range = 9.0\n"
    )
    path = tmp_path / "based.toml"
    source = text().replace('name = "synth"', 'name = "synth"\nbase = "best.toml"')
    path.write_text(source.replace('set = "none"', 'set = "P"'))
    study = load_sensitivity(path)
    kappa = next(c for c in study.constants if c.label == "kappa")
    assert (kappa.base, kappa.low, kappa.high) == (0.004, 0.002, 0.008)
    suite = study.suites["probe"]
    assert suite["overrides"]["system1"]["actuator_width"] == 3.0  # fixed at the best value
    assert suite["world_config"]["sensor_range"] == 9.0


def test_the_provided_study_files_load():
    table2 = load_sensitivity(ROOT / "tasks" / "studies" / "sensitivity_table2_system2.toml")
    assert len(table2.constants) == 10 and table2.replicates == 4 and table2.cpu_hours == 2.5
    assert {c.systems for c in table2.constants} == {("system2",)}
    for name in ("sensitivity_p", "sensitivity_pilot"):
        study = load_sensitivity(ROOT / "tasks" / "studies" / f"{name}.toml")
        assert len(study.constants) == 40
    for name in ("sensitivity_p_sobol", "sensitivity_p_oat"):
        try:
            study = load_sensitivity(ROOT / "tasks" / "studies" / f"{name}.toml")
        except StudyError as error:  # until stage 1 has finished in results/sensitivity_p
            assert error.key == "constants.top_of"
        else:
            assert len(study.constants) == 5
