"""The brain: the modular neural network of Antonelo et al. (2006), numpy only (MODEL §2–8).

It sees sensor arrays, never MuJoCo. ``make_brain(system, batch, seeds, **overrides)`` builds
B runs stepped in lockstep; ``brain.step(observation)`` returns δ in degrees for each run.
"""

from antnav.brain.brain import Brain, make_brain
from antnav.brain.config import PRESETS, BrainConfig, ConfigError, preset
from antnav.brain.observation import OBSERVATION_KEYS, ObservationError
from antnav.brain.snapshot import ROW_BARS, ROW_SCALARS, BrainSnapshot

__all__ = [
    "OBSERVATION_KEYS",
    "PRESETS",
    "ROW_BARS",
    "ROW_SCALARS",
    "Brain",
    "BrainConfig",
    "BrainSnapshot",
    "ConfigError",
    "ObservationError",
    "make_brain",
    "preset",
]
