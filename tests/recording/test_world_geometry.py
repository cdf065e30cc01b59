"""A recording draws the world a run actually used: a family world's own geometry (MODEL R25)."""

from __future__ import annotations

import numpy as np

from antnav.recording import Recorder
from antnav.recording import entities as ent
from antnav.recording.readback import read_recording
from antnav.runs.batch import run_batch
from antnav.runs.spec import RunSpec


def test_a_recorded_run_in_a_family_world_draws_its_parameters_geometry(tmp_path):
    path = tmp_path / "run.rrd"
    spec = RunSpec(
        "empty", "system1", "kinematic", 1, 0, 20, {}, {}, {"arena_side": 60, "target_side": 1}
    )
    (result,) = run_batch([spec], observer=Recorder(path=path))
    assert result.ok, result.error
    back = read_recording(path)
    (east,) = back[ent.obstacle_entity("wall_east")].static["LineStrips2D:strips"]
    (north,) = back[ent.obstacle_entity("wall_north")].static["LineStrips2D:strips"]
    # the inner faces of a 60 u arena are at ±L/2 = ±30 u (1 u thick walls)
    assert np.isclose(np.array(east)[:, 0].min(), 30.0)
    assert np.isclose(np.array(north)[:, 1].min(), 30.0)
    assert np.isclose(np.array(north)[:, 0].max(), 31.0)  # it covers the corners
