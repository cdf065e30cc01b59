"""The package's entry points: real functions with real signatures and a working manual."""

from __future__ import annotations

import doctest
import inspect
import json
import subprocess
import sys

import pytest

import antnav


def test_entry_points_are_the_real_functions_with_their_signatures():
    from antnav.brain.brain import make_brain
    from antnav.world.task import make_env

    assert antnav.make_env is make_env
    assert antnav.make_brain is make_brain
    assert list(inspect.signature(antnav.make_env).parameters) == [
        "world", "drive", "iterations", "seed", "start", "config", "world_params", "overrides",
    ]  # fmt: skip
    assert list(inspect.signature(antnav.make_brain).parameters) == [
        "system", "batch", "seeds", "overrides",
    ]  # fmt: skip
    assert {"make_env", "make_brain", "make_gym_env"} <= set(dir(antnav))


@pytest.mark.parametrize("name", ["make_env", "make_brain"])
def test_help_shows_a_manual_with_units_returns_and_an_example(name):
    doc = inspect.getdoc(getattr(antnav, name))
    for section in ("Arguments:", "Returns:", "Example:", ">>>", "degrees"):
        assert section in doc, section


@pytest.mark.parametrize("name", ["make_env", "make_brain", "make_gym_env"])
def test_the_manuals_examples_run(name):
    function = getattr(antnav, name)
    (test,) = doctest.DocTestFinder().find(function, name, globs={})
    assert test.examples
    result = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS).run(test)
    assert result.failed == 0


def test_unknown_attribute_is_an_attribute_error():
    with pytest.raises(AttributeError, match="make_world"):
        antnav.make_world  # noqa: B018


def test_importing_antnav_loads_neither_physics_nor_numpy():
    code = (
        "import json, sys, antnav; print(json.dumps(sorted(m for m in sys.modules "
        "if m.split('.')[0] in ('mujoco', 'dm_control', 'numpy', 'antnav'))))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert json.loads(out.stdout) == ["antnav", "antnav.gym_registration"]


@pytest.mark.slow
def test_help_of_antnav_without_gymnasium_is_the_manual():
    """help(antnav) in the base install (Gymnasium blocked): the whole module's manual, the
    entry points included, and make_gym_env saying what it needs; calling it names the extra."""
    code = (
        "import sys, pydoc; sys.modules['gymnasium'] = None; import antnav\n"
        "print(pydoc.render_doc(antnav, renderer=pydoc.plaintext))\n"
        "try:\n"
        "    antnav.make_gym_env('empty')\n"
        "except ImportError as error:\n"
        "    print('CALL:', error)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    text = " ".join(out.stdout.split())  # pydoc wraps lines
    for name in ("make_env(", "make_brain(", "make_gym_env(", "AntnavError"):
        assert name in text, name
    assert "Gymnasium is not installed (``pip install 'antnav[gym]'``)" in text
    assert "CALL: antnav's Gymnasium environment needs Gymnasium: pip install 'antnav[gym]'" in text
