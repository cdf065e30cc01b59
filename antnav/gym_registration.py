"""``gymnasium.make("antnav/Navigation-v0")`` once antnav is imported (issue 22, item 15).

Registering costs nothing at ``import antnav``: Gymnasium (which loads numpy) is not
imported for it. If Gymnasium is already imported, the id is registered at once; if it is
installed but not yet imported, a one-shot import hook registers the id right after
Gymnasium's own import finishes; if it is not installed, nothing happens. The entry point
is a string, so MuJoCo and the world are loaded only by ``gymnasium.make``.
"""

from __future__ import annotations

import importlib.abc
import importlib.util
import sys

ENV_ID = "antnav/Navigation-v0"
ENTRY_POINT = "antnav.world.gym_env:NavigationEnv"
#: Steps per episode, the environment's default ``iterations`` (0.1 s of simulated time
#: each). gymnasium.make(ENV_ID, iterations=N) needs max_episode_steps=N too, since
#: Gymnasium's TimeLimit truncates at the registered length.
MAX_EPISODE_STEPS = 1000


def register() -> None:
    """Register :data:`ENV_ID` with Gymnasium (imported here), once."""
    import gymnasium

    if ENV_ID not in gymnasium.registry:
        gymnasium.register(
            id=ENV_ID,
            entry_point=ENTRY_POINT,
            max_episode_steps=MAX_EPISODE_STEPS,
        )


class _RegisterAfterImport(importlib.abc.MetaPathFinder):
    """Finds nothing itself: wraps Gymnasium's loader so that :func:`register` runs once its
    module has been executed, then steps out of ``sys.meta_path``."""

    def find_spec(self, name, path=None, target=None):
        if name != "gymnasium":
            return None
        sys.meta_path.remove(self)
        spec = importlib.util.find_spec(name)
        if spec is None or spec.loader is None:
            return spec
        spec.loader = _Loader(spec.loader)
        return spec


class _Loader(importlib.abc.Loader):
    def __init__(self, loader):
        self._loader = loader

    def create_module(self, spec):
        return self._loader.create_module(spec)

    def exec_module(self, module):
        self._loader.exec_module(module)
        register()

    def __getattr__(self, name):  # get_resource_reader, is_package, ...: the real loader's
        return getattr(self._loader, name)


def register_when_available() -> None:
    """Register now if Gymnasium is imported, after its import if it is only installed,
    never if it is absent. Called by ``import antnav``."""
    if "gymnasium" in sys.modules:
        if sys.modules["gymnasium"] is not None:  # None: its import is blocked
            register()
        return
    try:
        installed = importlib.util.find_spec("gymnasium") is not None
    except (ImportError, ValueError):  # a broken install: make_gym_env will say so
        installed = False
    if installed and not any(isinstance(f, _RegisterAfterImport) for f in sys.meta_path):
        sys.meta_path.insert(0, _RegisterAfterImport())
