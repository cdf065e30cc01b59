"""The world layer's input errors: each names the file or the parameter (MODEL R9, R25)."""

from __future__ import annotations

from antnav.errors import AntnavError


class WorldError(AntnavError, ValueError):
    """A world that cannot be used; the message names the file and the problem."""


class WorldParamError(WorldError):
    """A bad world parameter (MODEL R25); ``key`` is the parameter, the message says why."""

    def __init__(self, world: str, key: str, problem: str):
        self.world = world
        self.key = key
        self.problem = problem
        super().__init__(f"{key}: {problem}")


class WorldConfigError(AntnavError, ValueError):
    """A world config value or key is invalid; ``key`` names the field (MODEL §10)."""

    def __init__(self, key: str, message: str):
        self.key = key
        super().__init__(message)
