"""antnav: modular neural network and classical reinforcement for robot navigation.

A reproduction of Antonelo, Baerveldt, Rognvaldsson and Figueiredo (IJCNN 2006)
under MuJoCo physics. Two layers that never mix:

- ``antnav.world``: the physical world (MuJoCo, dm-control Task), sensors,
  drive modes and events.
- ``antnav.brain``: the neural controller (numpy only); it sees sensor arrays.

``antnav.runs`` (runs, suites, reports) and ``antnav.recording`` (rerun) sit on
top of both.
"""

from __future__ import annotations

__version__ = "0.1.0"

__all__ = ["__version__", "make_brain", "make_env"]


def make_env(*args, **kwargs):
    """Build the reward-free dm-control environment; see :func:`antnav.world.task.make_env`."""
    from antnav.world.task import make_env as _make_env

    return _make_env(*args, **kwargs)


def make_brain(*args, **kwargs):
    """Build a batched brain; see :func:`antnav.brain.make_brain`."""
    from antnav.brain import make_brain as _make_brain

    return _make_brain(*args, **kwargs)
