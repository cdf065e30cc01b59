"""Studies: searches over the model's unknowns, each trial a set of suites (MODEL §11).

One concept per module:

- :mod:`~antnav.studies.calibration.study`: the study file (TOML), validated at the edge.
- :mod:`~antnav.studies.space`: the parameters searched and their ranges.
- :mod:`~antnav.studies.trial_suites`: a trial's values -> the suites it runs.
- :mod:`~antnav.studies.run_cache`: a content-addressed store of runs, never recomputed.
- :mod:`~antnav.studies.objective`: cells of the paper's tables and claim terms.
- :mod:`~antnav.studies.calibration.search`: Optuna ask/tell over fidelity stages, resume, budgets.
- :mod:`~antnav.studies.calibration.outputs`: study.md, best.toml and the figures.
- :mod:`~antnav.studies.toml_text`: writing the TOML files the engine makes.
- :mod:`~antnav.studies.sensitivity.run` (issue 10): ``antnav sensitivity``, SALib designs on
  the same engine, with :mod:`~antnav.studies.sensitivity.study` (the study file),
  :mod:`~antnav.studies.sensitivity.space` (the constants and ranges),
  :mod:`~antnav.studies.sensitivity.design`, :mod:`~antnav.studies.sensitivity.metrics`,
  :mod:`~antnav.studies.sensitivity.analysis` and :mod:`~antnav.studies.sensitivity.outputs`.

``antnav calibrate STUDY.toml`` (docs/STUDIES.md) runs one; ``antnav sensitivity`` reuses
the trial, cache and engine modules.
"""

from __future__ import annotations

from antnav.studies.calibration.study import Study, load_study
from antnav.studies.files import StudyError

__all__ = ["Study", "StudyError", "load_study"]
