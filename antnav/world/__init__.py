"""The world layer: MuJoCo robot and worlds, 67-position sensors, two drives, events, Task.

Contract (docs/ARCHITECTURE.md)::

    spec = load_world("empty")              # or a path to an MJCF world file
    sim = Simulation(spec, drive="kinematic", start=0)
    obs = sim.sense()                        # MODEL §9 steps 1-2
    sim.act(delta_deg)                       # MODEL §9 step 4

``antnav.make_env`` builds the reward-free dm-control environment (antnav.world.task).
"""

import importlib

from antnav.world import gl_backend

# Before MuJoCo or dm_control is first imported: they refuse to load on a MUJOCO_GL they do
# not know, and only rendering needs it (antnav.world.gl_backend).
gl_backend.settle()

# Where each name lives. Loaded on first use, so the plain-data modules (vocabulary, errors)
# can be imported without MuJoCo, as the runs layer and the CLI do.
_LAZY = {
    "BEARINGS_DEG": "antnav.world.sensors",
    "N_SENSORS": "antnav.world.sensors",
    "Event": "antnav.world.events",
    "Simulation": "antnav.world.simulation",
    "WorldBatch": "antnav.world.lockstep",
    "WorldConfig": "antnav.world.config",
    "WorldError": "antnav.world.worlds",
    "WorldObject": "antnav.world.worlds",
    "WorldSpec": "antnav.world.worlds",
    "load_world": "antnav.world.worlds",
}

__all__ = sorted(_LAZY)


def __getattr__(name: str):
    if name in _LAZY:
        value = getattr(importlib.import_module(_LAZY[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'antnav.world' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))
