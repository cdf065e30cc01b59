"""Suite files: every invalid case is one error naming the file and the key; the plan of
runs follows the paper (start i mod 3, visible seeds) and batches keep workers busy."""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest

from antnav.runs.suite import SuiteError, load_suite, plan_batches

VALID = """
name = "tiny"
world = "empty"
systems = ["system1", "system2"]
runs = 5
iterations = 20
seed = 100

[overrides.system2]
phi_tilde = 0.01

[reference]
source = "Table I"
[reference.system1]
collisions = 72
captures = 47
monotonies = 5
runs = 30
"""


def write(tmp_path, text, name="suite.toml"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


def load(tmp_path, text):
    return load_suite(write(tmp_path, text), check_worlds=False)


def test_valid_suite_plans_runs_like_the_paper(tmp_path):
    suite = load(tmp_path, VALID)
    planned = suite.planned_runs()
    assert len(planned) == 10
    system1 = [p for p in planned if p.spec.system == "system1"]
    assert [p.spec.start for p in system1] == [0, 1, 2, 0, 1]  # run i starts at pose i mod 3
    assert [p.spec.seed for p in system1] == [100, 101, 102, 103, 104]
    system2 = [p for p in planned if p.spec.system == "system2"]
    # seed-paired: run i of each system has the same seed and start
    assert [p.spec.seed for p in system2] == [p.spec.seed for p in system1]
    assert system2[0].spec.overrides == {"phi_tilde": 0.01} and system1[0].spec.overrides == {}
    assert system2[3].relpath == "empty/system2/run_003"
    assert suite.reference["empty"]["system1"]["collisions"] == 72
    assert suite.reference_source == "Table I"


def test_reading_switches_are_overridable_by_name(tmp_path):
    suite = load(
        tmp_path,
        """
        world = "empty"
        systems = ["system1", "system2"]
        runs = 2
        iterations = 5

        [overrides.system1]
        second_layer_wiring = "both"
        monotony_quiet = "no_contact"

        [overrides.system2]
        proud_from_learning_only = false
        proud_literal_complete = true
        adaptation_cases = "as_written"
        """,
    )
    by_system = {p.spec.system: p.spec.overrides for p in suite.planned_runs()}
    assert by_system["system1"] == {"monotony_quiet": "no_contact", "second_layer_wiring": "both"}
    assert by_system["system2"]["adaptation_cases"] == "as_written"


def test_listed_starts_and_seeds(tmp_path):
    suite = load(
        tmp_path,
        """
        world = "empty"
        systems = ["system0"]
        runs = 3
        iterations = 5
        starts = [2, 0]
        seeds = [7, 3, 9]
        """,
    )
    specs = [p.spec for p in suite.planned_runs()]
    assert [(s.start, s.seed) for s in specs] == [(2, 7), (0, 3), (2, 9)]


BAD = [
    ("bogus = 1", "bogus", "unknown key"),
    ('runs = "30"', "runs", "expected an integer"),
    ("runs = 0", "runs", "must be > 0"),
    ("runs = -3", "runs", "must be > 0"),
    ("iterations = 0", "iterations", "must be > 0"),
    ("iterations = 1.5", "iterations", "expected an integer"),
    ("runs = true", "runs", "expected an integer"),
    ('systems = ["system9"]', "systems[0]", "unknown system"),
    ('systems = "system1"', "systems", "expected a list"),
    ('drive = "hover"', "drive", "unknown drive"),
    ("starts = [0, 3]", "starts[1]", "start poses"),
    ("seeds = [1, 2]", "seeds", "lists 2 seeds"),
    ("record = [9]", "record[0]", ">= runs"),
    ("batch_size = 0", "batch_size", "must be > 0"),
    ("[overrides.system0]\nphi = 1.0", "overrides.system0", "not one of this suite"),
    ("[overrides.system1]\nno_such_field = 1.0", "overrides.system1.no_such_field", "unknown"),
    ('[overrides.system1]\nphi = "wide"', "overrides.system1.phi", "must be a number"),
    (
        '[overrides.system1]\nmonotony_quiet = "never"',
        "overrides.system1.monotony_quiet",
        "must be one of 'no_onset', 'no_contact'",
    ),
    (
        "[overrides.system1]\nsecond_layer_wiring = 2",
        "overrides.system1.second_layer_wiring",
        "one of",
    ),
    ("[reference.system1]\ncollisions = 'many'", "reference.system1.collisions", "expected"),
    ("[world_config]\nbogus = 1", "world_config.bogus", "unknown world config key"),
    ("[world_config]\nspeed = -1.0", "world_config.speed", "positive"),
    ("[reference.system1]\nspeed = 3", "reference.system1.speed", "unknown key"),
    ("[reference.sytem2]\nruns = 3", "reference.sytem2", "systems (system1, system2)"),
    ("[reference.system0]\ncollisions = 'x'", "reference.system0.collisions", "expected"),
]


def _with(line: str) -> str:
    key = line.split("=")[0].strip()
    lines = [
        'world = "empty"',
        'systems = ["system1", "system2"]',
        "runs = 4",
        "iterations = 10",
    ]
    lines = [x for x in lines if x.split("=")[0].strip() != key]
    return "\n".join([*lines, line]) + "\n"


@pytest.mark.parametrize(("line", "key", "problem"), BAD)
def test_bad_suite_names_file_and_key(tmp_path, line, key, problem):
    path = write(tmp_path, _with(line))
    with pytest.raises(SuiteError) as caught:
        load_suite(path, check_worlds=False)
    assert caught.value.key == key
    assert str(caught.value).startswith(f"{path}: {key}: ")
    assert problem in str(caught.value)


def test_an_overlay_running_other_systems_keeps_the_paper_values_of_its_own(tmp_path):
    # table2 gives System 1's and System 2's values; this overlay runs System 2 and the
    # vehicle: System 1's values are checked, then left out (nothing to set them beside)
    path = write(
        tmp_path,
        """
        extends = "table2"
        systems = ["system2", "braitenberg"]
        claims = []
        runs = 2
        """,
        name="mine.toml",
    )
    suite = load_suite(path, check_worlds=False)
    assert set(suite.reference["risky"]) == {"system2"}
    assert suite.reference["risky"]["system2"]["collisions"] == 71
    claimed = path.read_text().replace("claims = []\n", "")
    path.write_text(claimed)  # table2's claims C4, C5 need System 1: named, with the way out
    with pytest.raises(
        SuiteError,
        match=r"claims\[0\]: C4 needs all of the systems .*"
        r"this suite runs \['system2', 'braitenberg'\].*claims = \[\] for none",
    ):
        load_suite(path, check_worlds=False)


def test_missing_required_key(tmp_path):
    with pytest.raises(SuiteError, match=r": iterations: missing"):
        load(tmp_path, 'world = "empty"\nsystems = ["system1"]\nruns = 2\n')


def test_syntax_error_and_missing_file(tmp_path):
    with pytest.raises(SuiteError, match=r"\(syntax\)"):
        load(tmp_path, "runs = = 3")
    with pytest.raises(SuiteError, match=r"\(file\)"):
        load_suite(tmp_path / "nowhere.toml")


def test_unknown_world_is_named(tmp_path):
    path = write(tmp_path, _with('world = "atlantis"'))
    with pytest.raises(SuiteError, match=r": world: unknown or invalid world 'atlantis'"):
        load_suite(path)


def test_world_path_is_relative_to_the_suite_file(tmp_path):
    suite = load(tmp_path, _with('world = "worlds/arena.xml"'))
    assert suite.worlds == (str(tmp_path / "worlds" / "arena.xml"),)
    assert suite.world_labels == ("arena",)


def _runs(tmp_path, runs, systems=("system1",), record=()):
    text = (
        f'world = "empty"\nsystems = {list(systems)!r}\nruns = {runs}\niterations = 10\n'
        f"record = {list(record)!r}\n"
    ).replace("'", '"')
    return load(tmp_path, text).planned_runs()


def test_batches_are_balanced_over_workers(tmp_path):
    planned = _runs(tmp_path, 30, systems=("system1", "system2"))
    batches = plan_batches(planned, batch_size=16, workers=2)
    assert sorted(len(b) for b in batches) == [15, 15, 15, 15]
    assert sorted(r.index for b in batches for r in b if r.spec.system == "system1") == list(
        range(30)
    )
    # a batch never mixes systems
    assert all(len({r.spec.system for r in b}) == 1 for b in batches)


def test_batch_count_rounds_up_to_a_multiple_of_workers(tmp_path):
    batches = plan_batches(_runs(tmp_path, 38, systems=("system0",)), batch_size=16, workers=2)
    assert len(batches) == 4 and sorted(len(b) for b in batches) == [9, 9, 10, 10]
    single = plan_batches(_runs(tmp_path, 1), batch_size=16, workers=2)
    assert [len(b) for b in single] == [1]  # cannot split one run


def test_runs_of_different_values_are_packed_and_readings_are_not(tmp_path):
    # 8 configurations of 4 runs (constants, sensor range, arena side differ): 32 runs in
    # 2 batches of 16, not 8 of 4 (issue 23). A batch-wide reading (R21) stays apart.
    from antnav.runs.spec import RunSpec
    from antnav.runs.suite import PlannedRun

    def run(k, i, **overrides):
        spec = RunSpec(
            "risky", "system2", "kinematic", 100 * k + i, i % 3, 10,
            {"alpha": 1.0 + 0.1 * k, "delta_t": 1 + k, **overrides},
            {"sensor_range": 6.0 + k}, {"arena_side": 40.0 + k},
        )  # fmt: skip
        return PlannedRun(spec=spec, world_label="risky", index=i, relpath=f"{k}/{i}")

    planned = [run(k, i) for k in range(8) for i in range(4)]
    batches = plan_batches(planned, batch_size=16, workers=2)
    assert [len(b) for b in batches] == [16, 16]
    assert sorted(r.relpath for b in batches for r in b) == sorted(r.relpath for r in planned)
    both = [run(k, i, second_layer_wiring="both") for k in range(2) for i in range(4)]
    batches = plan_batches(planned + both, batch_size=16, workers=2)
    # 32 + 8 runs: 2 + 1 batches, and one cut more so that 2 workers end together
    assert sorted(len(b) for b in batches) == [8, 10, 11, 11]
    assert all(len({r.spec.overrides.get("second_layer_wiring") for r in b}) == 1 for b in batches)
    # no worker idles at the end: 3 workers cut the 32 runs into 3 batches
    assert sorted(len(b) for b in plan_batches(planned, 16, 3)) == [10, 11, 11]


def test_recorded_runs_are_batches_of_one(tmp_path):
    batches = plan_batches(_runs(tmp_path, 6, record=(0, 4)), batch_size=16, workers=1)
    recorded = [b for b in batches if b[0].record]
    assert [[r.index for r in b] for b in recorded] == [[0], [4]]
    rest = [r.index for b in batches if not b[0].record for r in b]
    assert sorted(rest) == [1, 2, 3, 5]


@pytest.mark.parametrize(
    "path", sorted((Path(__file__).parents[2] / "tasks").glob("*.toml")), ids=lambda p: p.name
)
def test_every_provided_suite_file_is_valid(path):
    # The files users run must pass the same validation, worlds and brain configs included.
    suite = load_suite(path)
    assert suite.runs > 0 and suite.iterations > 0 and suite.systems


#: [world_params] problems (MODEL R25): (suite lines, key named, a word of the problem)
BAD_WORLD_PARAMS = [
    ('world = "empty"\n[world_params]\narena_side = 20', "world_params.arena_side", "range"),
    ('world = "empty"\n[world_params]\narena_side = nan', "world_params.arena_side", "finite"),
    ('world = "empty"\n[world_params]\narena_side = "big"', "world_params.arena_side", "number"),
    ('world = "empty"\n[world_params]\nbogus = 1', "world_params.bogus", "unknown parameter"),
    ('world = "empty"\n[world_params]\nsensor_range = 6', "world_params.sensor_range", "config"),
    (
        'world = "empty"\n[world_params]\ntargets = [[0.6, 0.0]]',
        "world_params.targets[0]",
        "range",
    ),
    ('world = "rich"\n[world_params]\narena_side = 50', "world_params.arena_side", "no world"),
    (
        'world = ["empty", "risky"]\n[world_params]\narena_side = 50',
        "world_params.arena_side",
        "give [world_params.<world>]",
    ),
    (
        'world = ["empty", "risky"]\n[world_params.risky]\ncorner_angle = 20',
        "world_params.risky.corner_angle",
        "range 30..90",
    ),
    (
        'world = ["empty", "risky"]\n[world_params.empty]\ncorner_angle = 45',
        "world_params.empty.corner_angle",
        "unknown parameter of world 'empty'",
    ),
    (
        'world = ["empty", "rich"]\n[world_params.rich]\narena_side = 50',
        "world_params.rich.arena_side",
        "takes no world parameters",
    ),
]


@pytest.mark.parametrize("check_worlds", [False, True])
@pytest.mark.parametrize(("lines", "key", "problem"), BAD_WORLD_PARAMS)
def test_bad_world_params_name_the_key(tmp_path, lines, key, problem, check_worlds):
    head = 'systems = ["system1"]\nruns = 2\niterations = 10\n'
    path = write(tmp_path, head + lines + "\n")
    with pytest.raises(SuiteError) as caught:
        load_suite(path, check_worlds=check_worlds)
    assert caught.value.key == key
    assert problem in caught.value.problem


def test_world_params_reach_every_run_of_their_world(tmp_path):
    text = """
    world = ["empty", "risky", "rich"]
    systems = ["system1"]
    runs = 2
    iterations = 10
    [world_params.empty]
    arena_side = 60.0
    target_side = 1.0
    [world_params.risky]
    corner_angle = 45.0
    """
    suite = load_suite(write(tmp_path, text))
    by_world = {p.spec.world: p.spec.world_params for p in suite.planned_runs()}
    assert by_world == {
        "empty": {"arena_side": 60.0, "target_side": 1.0},
        "risky": {"corner_angle": 45.0},
        "rich": {},
    }
    assert suite.to_dict()["world_params"]["risky"] == {"corner_angle": 45.0}
    one = load(tmp_path, _with("[world_params]\narena_side = 50"))
    assert {p.spec.world_params["arena_side"] for p in one.planned_runs()} == {50}
    # a suite without world_params writes suite.json as before (old folders still resume)
    assert "world_params" not in load(tmp_path, VALID).to_dict()


def test_world_params_are_part_of_the_batch_key(tmp_path):
    from antnav.runs.spec import RunSpec

    a = RunSpec("empty", "system1", "kinematic", 1, 0, 10, {}, {}, {"arena_side": 60})
    b = RunSpec("empty", "system1", "kinematic", 1, 0, 10, {}, {}, {})
    assert a.batch_key() != b.batch_key() and hash(a) != hash(b)
    assert a.to_dict()["world_params"] == {"arena_side": 60}


def test_claims_key(tmp_path):
    assert load(tmp_path, VALID).claims is None
    assert "claims" not in load(tmp_path, VALID).to_dict()  # not given: the report infers
    suite = load(tmp_path, 'claims = ["C3", "C2"]\n' + VALID)
    assert suite.claims == {"empty": ("C3", "C2")}
    assert suite.to_dict()["claims"] == {"empty": ["C3", "C2"]}
    two = VALID.replace('world = "empty"', 'world = ["empty", "risky"]').split("[reference]")[0]
    suite = load(tmp_path, 'claims = { risky = ["C4"] }\n' + two)
    assert suite.claims == {"empty": (), "risky": ("C4",)}


@pytest.mark.parametrize(
    "line, key, problem",
    [
        ('claims = ["C9"]', "claims[0]", "unknown claim 'C9'"),
        ('claims = ["C1"]', "claims[0]", "C1 needs all of the systems ['system0']"),
        ('claims = ["C3", "C3"]', "claims", "listed twice"),
        ('claims = "C3"', "claims", "expected a list or a table"),
        ('claims = { moon = ["C3"] }', "claims.moon", "not one of this suite's worlds"),
        ('claims = { empty = "C3" }', "claims.empty", "expected a list of claim ids"),
    ],
)
def test_bad_claims_name_the_key(tmp_path, line, key, problem):
    with pytest.raises(SuiteError) as error:
        load(tmp_path, line + "\n" + VALID)
    assert error.value.key == key and problem in error.value.problem


def test_provided_suites_name_their_claims():
    tasks = Path(__file__).resolve().parents[2] / "tasks"
    expected = {
        "cycles": ("C1",),
        "table1": ("C2", "C3"),
        "table1_dynamic": ("C2", "C3"),
        "table2": ("C4", "C5"),
        "table2_match": ("C4", "C5"),
        "table2_literal": ("C4", "C5"),
    }
    for name, claims in expected.items():
        suite = load_suite(tasks / f"{name}.toml", check_worlds=False, check_brain=False)
        assert set(suite.claims.values()) == {claims}, name


@pytest.mark.slow
def test_a_users_world_file_passes_the_model_test_before_the_suite_is_valid(tmp_path):
    """As `antnav run --world PATH` (MODEL R9): a decoration on the sensor plane, which the
    MJCF's rangefinders would see and the rays would not, makes the suite file bad."""
    from tests.world.conftest import RUG, VASE, WALL_AND_TARGET, world_xml

    (tmp_path / "rug.xml").write_text(world_xml(WALL_AND_TARGET + RUG))
    (tmp_path / "vase.xml").write_text(world_xml(WALL_AND_TARGET + VASE))
    suite = 'world = "{}"\nsystems = ["system1"]\nruns = 1\niterations = 10\n'
    assert load_suite(write(tmp_path, suite.format("rug.xml"))).world_labels == ("rug",)
    path = write(tmp_path, suite.format("vase.xml"), name="bad.toml")
    with pytest.raises(SuiteError) as caught:
        load_suite(path)
    assert caught.value.key == "world"
    assert str(caught.value).startswith(f"{path}: world: world file {tmp_path / 'vase.xml'}")
    assert "visual geom 'vase' crosses the robot's sensor plane" in str(caught.value)
