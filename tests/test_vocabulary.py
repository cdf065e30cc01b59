"""The names and constants the layers share: each defined once, and equal across layers.

The brain may not import the world, so it keeps its own copies of what it reads of it; these
tests are what keeps the two equal.
"""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np

from antnav.brain import OBSERVATION_KEYS as BRAIN_KEYS
from antnav.brain import PRESETS
from antnav.brain.columns import N_SENSORS as BRAIN_N_SENSORS
from antnav.brain.columns import SENSOR_BEARINGS_DEG
from antnav.runs import spec
from antnav.world import BEARINGS_DEG, N_SENSORS, Simulation, load_world
from antnav.world import vocabulary as world


def test_the_brain_reads_exactly_what_the_world_senses():
    assert BRAIN_KEYS == world.OBSERVATION_KEYS
    observed = Simulation(load_world("empty"), start=0).sense()
    assert set(world.OBSERVATION_KEYS) <= set(observed)
    for key in world.OBSERVATION_KEYS:
        assert np.shape(observed[key]) == (N_SENSORS,), key


def test_sensor_bearings_agree_across_layers():
    # Both are θ_i = −90° + i·180°/66 (MODEL P §1), rounded in a different order: equal to
    # far below a sensor's spacing (2.7°), and the ends and the middle exactly.
    assert BRAIN_N_SENSORS == N_SENSORS == 67
    np.testing.assert_allclose(SENSOR_BEARINGS_DEG, BEARINGS_DEG, rtol=0, atol=1e-12)
    for i, bearing in ((0, -90.0), (33, 0.0), (66, 90.0)):
        assert SENSOR_BEARINGS_DEG[i] == BEARINGS_DEG[i] == bearing


def test_runs_use_the_owning_layers_names():
    assert spec.SYSTEMS == tuple(PRESETS) == ("system0", "system1", "system2")
    assert spec.DRIVES is world.DRIVES == ("kinematic", "dynamic")


def test_every_event_kind_has_one_count():
    assert tuple(world.COUNT_KEYS) == world.EVENT_KINDS
    assert world.COUNTS == tuple(world.COUNT_KEYS.values())
    assert sorted(world.COUNT_KEYS.values()) == ["captures", "collisions", "monotonies"]


def test_world_paths_and_start_indices():
    assert world.is_world_path("my/world") and world.is_world_path("arena.xml")
    assert not world.is_world_path("risky")
    assert world.start_problem(2, 3) is None and world.start_problem(np.int64(0), 3) is None
    for bad in (3, -1, 1.0, "0"):
        assert "has 3 start poses (0…2)" in world.start_problem(bad, 3), bad


def test_the_vocabulary_loads_no_physics():
    code = (
        "import json, sys; import antnav.world.vocabulary; print(json.dumps(sorted(m for m "
        "in sys.modules if m.split('.')[0] in ('mujoco', 'dm_control', 'numpy'))))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert json.loads(out.stdout) == []
