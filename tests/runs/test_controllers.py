"""Controllers by reference (issue 34): resolving, digests in the key, bad controllers."""

from __future__ import annotations

import textwrap

import numpy as np
import pytest

from antnav.runs.batch import run_batch
from antnav.runs.controllers import (
    ControllerError,
    ControllerFailed,
    controller_ref,
    dry_step,
    resolve_reference,
)
from antnav.runs.identity import run_key
from antnav.runs.spec import ControllerRef, RunSpec
from antnav.runs.suite import SuiteError, load_suite

GOOD = """
import numpy as np
from helper import GAIN

class C:
    def __init__(self, seeds):
        self.n = len(seeds)
    def step(self, observation):
        assert not observation["proximity"].flags.writeable
        return np.full(self.n, GAIN)

def make(batch, seeds, **params):
    return C(seeds)
"""


def write(folder, name, text):
    path = folder / name
    path.write_text(textwrap.dedent(text))
    return path


@pytest.fixture
def user(tmp_path):
    write(tmp_path, "helper.py", "GAIN = 1.0\n")
    write(tmp_path, "mine.py", GOOD)
    return tmp_path


def spec_of(ref, seed=1, system="mine", iterations=5):
    return RunSpec("empty", system, "kinematic", seed, 0, iterations, controller=ref)


def test_a_built_in_system_keeps_its_to_dict_and_a_controller_is_named():
    brain = RunSpec("empty", "system2", "kinematic", 1, 0, 10)
    assert "controller" not in brain.to_dict()
    assert brain.controller is None
    vehicle = RunSpec("empty", "braitenberg", "kinematic", 1, 0, 10)
    assert vehicle.to_dict()["controller"]["reference"].endswith("braitenberg:vehicle")
    assert vehicle.brain_config is None and brain.brain_config.phi_tilde > 0


def test_typed_views_are_built_once_and_stay_out_of_eq_and_hash():
    a = RunSpec("empty", "system1", "kinematic", 1, 0, 10, {"eta_r": 0.5}, {"sensor_range": 6.0})
    b = RunSpec("empty", "system1", "kinematic", 1, 0, 10, {"eta_r": 0.5}, {"sensor_range": 6.0})
    assert a.brain_config is a.brain_config and a.brain_config.eta_r == 0.5
    assert a.world_values.sensor_range == 6.0 and a.geometry.arena_side == 40.0
    assert a == b and hash(a) == hash(b)  # b's views not built yet


def test_a_file_reference_resolves_beside_its_base_and_a_missing_one_is_named(user):
    assert resolve_reference("mine.py:make", user) == f"{user / 'mine.py'}:make"
    with pytest.raises(ControllerError, match="no file"):
        resolve_reference("gone.py:make", user)
    with pytest.raises(ControllerError, match=r"expected 'package\.module:function'"):
        resolve_reference("mine.py", user)


def test_the_key_changes_with_the_controllers_source_its_siblings_and_params(user, tmp_path):
    ref = resolve_reference("mine.py:make", user)
    first = run_key(spec_of(controller_ref(ref)))
    assert run_key(spec_of(controller_ref(ref))) == first
    assert run_key(spec_of(controller_ref(ref, {"version": 2}))) != first
    write(user, "helper.py", "GAIN = 2.0\n")  # a sibling module the factory imports
    assert run_key(spec_of(controller_ref(ref))) != first


def test_the_key_holds_no_folder(user, tmp_path):
    ref = controller_ref(resolve_reference("mine.py:make", user))
    moved = ControllerRef(ref.reference.replace(str(user), "/elsewhere"), ref.params, ref.digest)
    assert run_key(spec_of(ref)) == run_key(spec_of(moved))


def test_a_controller_run_is_the_same_alone_and_packed_with_strangers():
    specs = [RunSpec("empty", "braitenberg", "kinematic", s, s % 3, 400) for s in (3, 4, 5)]
    packed = run_batch(specs)
    alone = run_batch([specs[1]])[0]
    assert np.array_equal(alone.poses, packed[1].poses)
    assert not np.array_equal(packed[0].poses, packed[1].poses)
    # seeds 3 and 6 share start pose 0: the wobble makes them differ
    twin = run_batch([RunSpec("empty", "braitenberg", "kinematic", 6, 0, 400)])[0]
    assert not np.array_equal(twin.poses, packed[0].poses)
    assert packed[0].controller_state["state"].shape == (4, 3)


@pytest.mark.parametrize(
    "body, problem",
    [
        ("raise ImportError('no such thing')", "does not import: ImportError: no such thing"),
        ("def other(batch, seeds): pass", "has no function 'make'"),
        ("def make(batch, seeds): raise RuntimeError('boom')", "factory raised RuntimeError: boom"),
        (
            "import numpy as np\nclass C:\n    def step(self, o): return np.zeros(3)\n"
            "def make(batch, seeds): return C()",
            r"returned shape \(3,\), expected \(2,\)",
        ),
        (
            "import numpy as np\nclass C:\n    def step(self, o): return np.full(2, np.nan)\n"
            "def make(batch, seeds): return C()",
            "NaN or inf",
        ),
        (
            "import numpy as np\nclass C:\n    def step(self, o): return np.zeros(2)\n"
            "    def state(self): return {'mood': ['calm', 'calm']}\n"
            "def make(batch, seeds): return C()",
            r"state\(\)\['mood'\] is not numbers",
        ),
        (
            "import numpy as np\nclass C:\n    def step(self, o): return np.zeros(2)\n"
            "    def state(self): raise AttributeError('no turns yet')\n"
            "def make(batch, seeds): return C()",
            "state\\(\\) raised AttributeError: no turns yet",
        ),
        (
            "import numpy as np\nclass C:\n    def step(self, o): return np.zeros(2)\n"
            "    def events(self): return 1 / 0\n"
            "def make(batch, seeds): return C()",
            "events\\(\\) raised at iteration 0: ZeroDivisionError",
        ),
        (
            "import numpy as np\nclass C:\n    def step(self, o): return np.zeros(2)\n"
            "    def events(self): return [('tick', np.ones(2, bool))]\n"
            "def make(batch, seeds): return C()",
            r"events\(\) at iteration 0 gave a list, expected a mapping kind -> \(2,\) bool",
        ),
    ],
)
def test_a_bad_controller_fails_its_dry_step_naming_it_and_its_seeds(tmp_path, body, problem):
    write(tmp_path, "bad.py", body + "\n")
    ref = ControllerRef(resolve_reference("bad.py:make", tmp_path), {}, "")
    with pytest.raises(ControllerError, match=problem) as caught:
        ref = controller_ref(ref.reference)
        dry_step(spec_of(ref, system="bad"), [11, 12])
    if "import" not in problem and "no function" not in problem:
        assert "controller 'bad'" in str(caught.value) and "seeds [11, 12]" in str(caught.value)


def test_mid_run_an_exception_fails_the_batch_and_a_nan_fails_its_run(tmp_path):
    write(
        tmp_path,
        "late.py",
        """
        import numpy as np
        class C:
            def __init__(self, seeds): self.seeds, self.n = seeds, 0
            def step(self, o):
                self.n += 1
                d = np.zeros(len(self.seeds))
                if self.n == 3:
                    d[self.seeds.index(8)] = np.inf
                if self.n == 4 and 99 in self.seeds:
                    raise KeyError("late")
                return d
        def make(batch, seeds): return C(list(seeds))
        """,
    )
    ref = controller_ref(resolve_reference("late.py:make", tmp_path))
    results = run_batch([spec_of(ref, 7, "late"), spec_of(ref, 8, "late")])
    assert results[0].ok and results[0].poses.shape == (6, 3)
    assert "iteration 2 (controller)" in results[1].error and "seed 8" in results[1].error
    with pytest.raises(ControllerFailed, match=r"seeds \[99, 8\]: step\(\) raised at iteration 3"):
        run_batch([spec_of(ref, 99, "late"), spec_of(ref, 8, "late")])


def test_a_suite_names_a_controller_beside_system2(user):
    suite_file = write(
        user,
        "s.toml",
        """
        world = "empty"
        systems = ["system2", "mine", "braitenberg"]
        runs = 2
        iterations = 10
        [controllers.mine]
        factory = "mine.py:make"
        params = { version = 1 }
        """,
    )
    suite = load_suite(suite_file)
    runs = suite.planned_runs()
    assert [r.spec.system for r in runs] == ["system2"] * 2 + ["mine"] * 2 + ["braitenberg"] * 2
    assert runs[2].spec.controller.params == {"version": 1}
    assert [r.spec.seed for r in runs[2:4]] == [r.spec.seed for r in runs[:2]]
    assert suite.to_dict()["controllers"]["mine"]["reference"] == f"{user / 'mine.py'}:make"


@pytest.mark.parametrize(
    "table, key, problem",
    [
        ('[controllers.mine]\nfactory = "nope.py:make"', "controllers.mine.factory", "no file"),
        ("[controllers.mine]\nparams = {}", "controllers.mine", "factory"),
        ('[controllers.system1]\nfactory = "mine.py:make"', "controllers.system1", "paper system"),
        ('[controllers.other]\nfactory = "mine.py:make"', "systems[1]", "unknown system 'mine'"),
        (
            '[controllers.mine]\nfactory = "mine.py:make"\n[overrides.mine]\nphi = 1',
            "overrides.mine",
            "no brain config",
        ),
    ],
)
def test_a_bad_controller_table_is_named(user, table, key, problem):
    text = 'world = "empty"\nsystems = ["system2", "mine"]\nruns = 1\niterations = 5\n' + table
    suite_file = write(user, "bad.toml", text)
    with pytest.raises(SuiteError, match=problem) as caught:
        load_suite(suite_file)
    assert key in str(caught.value)


def test_a_suite_with_a_factory_that_raises_fails_at_load(user):
    write(user, "boom.py", "def make(batch, seeds): raise ValueError('no')\n")
    text = 'world = "empty"\nsystems = ["boom"]\nruns = 1\niterations = 5\n'
    text += '[controllers.boom]\nfactory = "boom.py:make"\n'
    with pytest.raises(
        SuiteError, match=r"controllers.boom.*seeds \[1\].*factory raised ValueError"
    ):
        load_suite(write(user, "boom.toml", text))


def test_named_state_channels_are_kept_with_the_run(tmp_path):
    write(
        tmp_path,
        "moody.py",
        """
        import numpy as np
        class C:
            def __init__(self, seeds): self.seeds, self.n = np.asarray(seeds, float), 0
            def step(self, o):
                self.n += 1
                return np.zeros(len(self.seeds))
            def state(self): return {"steps": np.full(len(self.seeds), self.n), "seed": self.seeds}
        def make(batch, seeds): return C(seeds)
        """,
    )
    ref = controller_ref(resolve_reference("moody.py:make", tmp_path))
    (result,) = run_batch([spec_of(ref, 4, "moody", iterations=250)])
    state = result.controller_state
    assert state["names"].tolist() == ["steps", "seed"]
    # sampled every 100 iterations, after iteration n's step: n + 1 steps taken
    assert state["iteration"].tolist() == [0, 100, 200]
    assert state["state"].tolist() == [[1.0, 4.0], [101.0, 4.0], [201.0, 4.0]]


def test_state_channels_that_change_mid_run_fail_the_batch(tmp_path):
    write(
        tmp_path,
        "fickle.py",
        """
        import numpy as np
        class C:
            def __init__(self, batch): self.batch, self.n = batch, 0
            def step(self, o):
                self.n += 1
                return np.zeros(self.batch)
            def state(self):
                return {"early" if self.n < 50 else "late": np.zeros(self.batch)}
        def make(batch, seeds): return C(batch)
        """,
    )
    ref = controller_ref(resolve_reference("fickle.py:make", tmp_path))
    with pytest.raises(ControllerFailed, match=r"\['late'\], not \['early'\]"):
        run_batch([spec_of(ref, 4, "fickle", iterations=150)])
