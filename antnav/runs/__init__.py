"""Runs, experiment suites, reports: what a user runs (MODEL §10).

- :mod:`~antnav.runs.spec`: RunSpec (one run) and RunResult (what it produced).
- :mod:`~antnav.runs.batch`: ``run_batch``, B runs stepped in lockstep (MODEL §9).
- :mod:`~antnav.runs.single`: ``run_one``, one run with its files and figures (antnav run).
- :mod:`~antnav.runs.suite`: suite files (TOML), validated at the edge.
- :mod:`~antnav.runs.schedule` and :mod:`~antnav.runs.backends`: batches over local
  worker processes or a Ray cluster; resume.
- :mod:`~antnav.runs.results`: a run's files, written atomically.
- :mod:`~antnav.claims.statistics`, :mod:`~antnav.report.tables`, :mod:`~antnav.report.figures`,
  :mod:`~antnav.report.render`: the paper's tables and figures from saved results
  (:mod:`~antnav.runs.collect` reads and checks them).
- :mod:`~antnav.claims.paper`, :mod:`~antnav.claims.measure`, :mod:`~antnav.claims.verdicts`,
  :mod:`~antnav.claims.table`, :mod:`~antnav.claims.cycles`: the paper's claims C1–C5
  measured on saved suites, with verdicts (docs/CLAIMS.md).
"""

from __future__ import annotations

from antnav.runs.batch import run_batch
from antnav.runs.spec import RunResult, RunSpec
from antnav.runs.suite import Suite, SuiteError, load_suite

__all__ = [
    "RunResult",
    "RunSpec",
    "Suite",
    "SuiteError",
    "load_suite",
    "report",
    "run_batch",
    "run_suite",
]


def __getattr__(name: str):
    # Reports and the scheduler pull in matplotlib and tqdm; workers need neither.
    if name == "report":
        from antnav.report.render import report

        return report
    if name == "run_suite":
        from antnav.runs.schedule import run_suite

        return run_suite
    raise AttributeError(f"module 'antnav.runs' has no attribute {name!r}")
