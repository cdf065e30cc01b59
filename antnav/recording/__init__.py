"""Rerun recordings of a run: trajectory, sensors and network state on one timeline.

The layer observes a batch through the runs layer's observer protocol
(``begin`` / ``iteration`` / ``end``) and writes what one run did to a ``.rrd``
file or streams it to a running viewer. It uses the world and the brain only
through their contracts (docs/ARCHITECTURE.md, "Recording contract").
"""

from __future__ import annotations

from antnav.recording.errors import RecordingError
from antnav.recording.recorder import Recorder
from antnav.recording.viewer import open_viewer

__all__ = ["Recorder", "RecordingError", "open_viewer"]
