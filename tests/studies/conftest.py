"""Tiny study files for the engine's tests: two parameters, a few runs of a few iterations."""

from __future__ import annotations

import pytest

#: A study whose objective is the synthetic distance of the runs' saved config to a known
#: optimum (eta_r = 1.2, sensor_range = 6.5), so it needs no long runs.
SYNTHETIC = """
name = "synthetic"
seed = {seed}
held_out = ["nothing: a test"]

[search]
trials = {trials}
parallel = 2
startup_trials = {startup}
{search_extra}

{parameters}

[suites.probe]
world = "empty"
systems = ["system1"]
seed = 5

[stages.screen]
runs = {runs}
iterations = {iterations}

[[objective.claims]]
name = "synthetic_distance"
suite = "probe"
target = {{ eta_r = 1.2, sensor_range = 6.5 }}
scale = {{ eta_r = 0.19, sensor_range = 0.8 }}
"""


#: The two parameters: one brain override, one world config value.
PARAMETERS = """
[parameters.eta_r]
target = "overrides"
systems = ["system1"]
low = 0.1
high = 2.0

[parameters.sensor_range]
target = "world_config"
low = 4.0
high = 12.0
"""


def synthetic_text(
    trials=8,
    seed=3,
    startup=4,
    runs=1,
    iterations=10,
    search_extra="",
    extra="",
    parameters=PARAMETERS,
) -> str:
    """The synthetic study's text; ``extra`` is appended (more tables)."""
    text = SYNTHETIC.format(
        parameters=parameters,
        trials=trials,
        seed=seed,
        startup=startup,
        runs=runs,
        iterations=iterations,
        search_extra=search_extra,
    )
    return text + extra


@pytest.fixture
def write_study(tmp_path):
    """write_study(text, name="study.toml") -> the file's path."""

    def write(text: str, name: str = "study.toml"):
        path = tmp_path / name
        path.write_text(text)
        return path

    return write
