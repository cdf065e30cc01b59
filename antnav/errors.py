"""The one base of every error antnav raises for bad input (exit code 2 at the CLI).

Each layer keeps its own class (``SuiteError``, ``WorldError``, ``ConfigError``, …) so a
caller can catch what it expects; every one of them is an :class:`AntnavError`, so a caller
that only wants "the user gave something wrong" catches one class. The message names the
file, the key or the value at fault; so do the attributes, when they are known.
"""

from __future__ import annotations

__all__ = ["AntnavError"]


class AntnavError(Exception):
    """Bad input: a file, a key or a value a user gave is wrong; the message names it.

    path: the file at fault, key: the key, flag or parameter, value: the value, each None
    when it does not apply (a subclass may set them before calling this initializer).
    """

    path = None
    key = None
    value = None

    def __init__(self, message: str = "", *, path=None, key=None, value=None):
        for name, given in (("path", path), ("key", key), ("value", value)):
            if given is not None:
                setattr(self, name, given)
        super().__init__(message)
