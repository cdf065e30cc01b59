"""The sensitivity study: which constants move the paper's measures (SALib designs).

- :mod:`~antnav.studies.sensitivity.study`: the study file (TOML), validated at the edge.
- :mod:`~antnav.studies.sensitivity.space`: the constants and their ranges.
- :mod:`~antnav.studies.sensitivity.design`: the SALib design (Morris, Sobol').
- :mod:`~antnav.studies.sensitivity.metrics`: what is measured of each point's runs.
- :mod:`~antnav.studies.sensitivity.analysis`: SALib's analysis of the measures.
- :mod:`~antnav.studies.sensitivity.run`: ``antnav sensitivity``: the design evaluated a
  chunk at a time, resumable.
- :mod:`~antnav.studies.sensitivity.outputs`: sensitivity.md, ranking.json, the figures.
"""
