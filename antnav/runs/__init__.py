"""Runs: executing them and their results on disk (MODEL §9–10).

- :mod:`~antnav.runs.spec`: RunSpec (one run) and RunResult (what it produced).
- :mod:`~antnav.runs.batch`: ``run_batch``, B runs stepped in lockstep (MODEL §9).
- :mod:`~antnav.runs.single`: ``run_one``, one run with its files (antnav run).
- :mod:`~antnav.runs.suite`: suite files (TOML), validated at the edge.
- :mod:`~antnav.runs.schedule` and :mod:`~antnav.runs.backends`: batches over local
  worker processes or a Ray cluster; resume.
- :mod:`~antnav.runs.results`, :mod:`~antnav.runs.layout`: a run's files, written
  atomically, and where they are; :mod:`~antnav.runs.collect` reads and checks them.

What reads the results without running anything is above this package: the report
(:mod:`antnav.report`) and the paper's claims (:mod:`antnav.claims`).
"""

from __future__ import annotations

import warnings

from antnav.runs.batch import run_batch
from antnav.runs.spec import RunResult, RunSpec
from antnav.runs.suite import Suite, SuiteError, load_suite

__all__ = [
    "RunResult",
    "RunSpec",
    "Suite",
    "SuiteError",
    "load_suite",
    "run_batch",
    "run_suite",
]


def __getattr__(name: str):
    # The scheduler pulls in tqdm; workers need it not.
    if name == "run_suite":
        from antnav.runs.schedule import run_suite

        return run_suite
    if name == "report":
        # Deprecated alias, kept until 0.2: the report is a layer above runs, which never
        # imports it but here, the one exception pyproject's layers contract declares.
        warnings.warn(
            "antnav.runs.report is deprecated; use antnav.report.report",
            DeprecationWarning,
            stacklevel=2,
        )
        from antnav.report.render import report

        return report
    raise AttributeError(f"module 'antnav.runs' has no attribute {name!r}")
