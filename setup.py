"""Build step of antnav's wheel: the suite files ship with the package (issue 22, item 13).

The top-level ``tasks/`` folder is the suites' source of truth (the project's layout); a
wheel carries a copy of its suite files as ``antnav/suites/`` (``tasks/*.toml`` and
``tasks/physics/*.toml``; study files name results of the checkout, so they stay out). An
editable install or a checkout reads ``tasks/`` itself (:mod:`antnav.runs.packaged_suites`).
Everything else of the build is declared in pyproject.toml.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent
SUITE_GLOBS = ("*.toml", "physics/*.toml")


class BuildWithSuites(build_py):
    """build_py, then the suite files of tasks/ copied into the built package."""

    def run(self) -> None:
        super().run()
        if getattr(self, "editable_mode", False):  # an editable install reads tasks/ itself
            return
        target = Path(self.build_lib) / "antnav" / "suites"
        for pattern in SUITE_GLOBS:
            for source in sorted((HERE / "tasks").glob(pattern)):
                destination = target / source.relative_to(HERE / "tasks")
                destination.parent.mkdir(parents=True, exist_ok=True)
                shutil.copyfile(source, destination)


setup(cmdclass={"build_py": BuildWithSuites})
