"""The world layer: MuJoCo robot and worlds, 67-position sensors, two drives, events, Task.

Contract (docs/ARCHITECTURE.md)::

    spec = load_world("empty")              # or a path to an MJCF world file
    sim = Simulation(spec, drive="kinematic", start=0)
    obs = sim.sense()                        # MODEL §9 steps 1-2
    sim.act(delta_deg)                       # MODEL §9 step 4

``antnav.make_env`` builds the reward-free dm-control environment (antnav.world.task).
"""

import os

# No display on the project's machines; must be set before dm_control is first imported.
os.environ.setdefault("MUJOCO_GL", "egl")

from antnav.world.config import WorldConfig
from antnav.world.events import Event
from antnav.world.lockstep import WorldBatch
from antnav.world.sensors import BEARINGS_DEG, N_SENSORS
from antnav.world.simulation import Simulation
from antnav.world.worlds import WorldError, WorldObject, WorldSpec, load_world

__all__ = [
    "BEARINGS_DEG",
    "N_SENSORS",
    "Event",
    "Simulation",
    "WorldBatch",
    "WorldConfig",
    "WorldError",
    "WorldObject",
    "WorldSpec",
    "load_world",
]
