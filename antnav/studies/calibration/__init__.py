"""The calibration: Optuna searches for the values that make the paper's tables (MODEL §11).

- :mod:`~antnav.studies.calibration.study`: the study file (TOML), validated at the edge.
- :mod:`~antnav.studies.calibration.search`: Optuna ask/tell over fidelity stages, resume.
- :mod:`~antnav.studies.calibration.outputs`: study.md, best.toml and the figures.
"""
