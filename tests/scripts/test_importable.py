"""Every script of scripts/ imports as a module (no path tricks, no work at import) and has
a main to run it by: ``python -m scripts.NAME``."""

from __future__ import annotations

import importlib
import pkgutil

import pytest

import scripts

MODULES = sorted(
    info.name for info in pkgutil.walk_packages(scripts.__path__, "scripts.") if not info.ispkg
)


def test_the_scripts_are_found():
    assert "scripts.make_calibrated" in MODULES and "scripts.orbits.compare_arms" in MODULES
    assert len(MODULES) == 17


@pytest.mark.parametrize("name", MODULES)
def test_a_script_imports_and_has_a_main(name):
    module = importlib.import_module(name)
    assert callable(module.main) and module.__doc__
