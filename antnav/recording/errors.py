"""The recording layer's one error type."""

from __future__ import annotations


class RecordingError(RuntimeError):
    """A recording could not be opened, written or finished; the message names the path."""
