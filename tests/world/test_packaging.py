"""The models are package data (issue 13): found inside the package, declared for the wheel."""

from __future__ import annotations

import fnmatch
import tomllib
from importlib import resources
from pathlib import Path

import antnav
from antnav.world import robot, worlds

REPO = Path(__file__).resolve().parents[2]
PACKAGE = Path(antnav.__file__).parent


def _package_data_globs() -> list[str]:
    pyproject = tomllib.loads((REPO / "pyproject.toml").read_text())
    return pyproject["tool"]["setuptools"]["package-data"]["antnav"]


def test_models_are_found_inside_the_package():
    assert robot.MODELS_DIR == resources.files("antnav") / "models"
    assert robot.MODELS_DIR.is_relative_to(PACKAGE)
    assert robot.ROBOT_XML.is_file()
    assert "rich" in worlds.known_worlds()
    assert worlds.resolve_world("rich").is_relative_to(PACKAGE)


def test_every_model_file_is_declared_package_data():
    globs = _package_data_globs()
    files = [p.relative_to(PACKAGE).as_posix() for p in (PACKAGE / "models").rglob("*.xml")]
    assert "models/robot.xml" in files
    undeclared = [f for f in files if not any(fnmatch.fnmatch(f, g) for g in globs)]
    assert undeclared == []


def test_py_typed_exists_since_it_is_declared():
    assert "py.typed" in _package_data_globs()
    assert (PACKAGE / "py.typed").is_file()


def test_the_old_models_folder_points_to_the_package_and_holds_only_scenes():
    pointer = (REPO / "models" / "README.md").read_text()
    assert "antnav/models/robot.xml" in pointer
    # No source model lives there any more: only the generated scenes (antnav scene).
    scenes = sorted(p.name for p in (REPO / "models").rglob("*.xml"))
    assert scenes == ["empty.xml", "rich.xml", "risky.xml"]
    for name in scenes:
        assert "Generated; do not edit" in (REPO / "models" / name).read_text()[:400]
