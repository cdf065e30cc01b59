"""The recording layer's one error type."""

from __future__ import annotations

from antnav.errors import AntnavError


class RecordingError(AntnavError, RuntimeError):
    """A recording could not be opened, written or finished; the message names the path."""
