"""Rerun recordings of a run: trajectory, sensors and network state on one timeline.

The layer observes a batch through the runs layer's observer protocol
(``begin`` / ``iteration`` / ``end``) and writes what one run did to a ``.rrd``
file or streams it to a running viewer. It uses the world and the brain only
through their contracts (docs/ARCHITECTURE.md, "Recording contract").

    antnav run --iterations 20000 --seed 0 --record          # writes DIR/run.rrd
    antnav run ... --record-every 10                         # thinner, smaller file
    antnav run ... --connect                                 # stream to a running `rerun`
    antnav view DIR            # or FILE.rrd; --web serves the web viewer instead

What the viewer shows (the default blueprint, saved in the file), on the
``iteration`` timeline:

- left, two top views of the world (+y up, u): "World now", with the walls and
  obstacles in blue, the targets in yellow (grey while consumed), the robot as
  a green disc with its heading, and its 67 rays every 10·N iterations (N of
  ``--record-every``), each drawn in the colour it senses (blue wall, yellow
  target, dark grey for nothing within range, thicker where the position
  touches something); "Path and events so far", the trajectory (black) up to
  the time cursor with a mark where each collision (green), capture (red) and
  monotony event (grey) happened: the paper's key, :mod:`antnav.colour_key`;
- middle, time series: cumulative collisions (blue), captures (yellow) and
  monotony events (grey);
  β, φ and Θ; λ and the monotony count; the learning flags and δ; and the event
  log, one text entry per event ("collision with wall_north at (0.00, 18.99)");
- right, the network per column k (22 bars each): PI and CI winners and
  outputs, RR and AR outputs, the degree of activity e_k; below, the RR and AR
  weights (22 × 12 tensors), recorded at a slower rate.

rerun's analytics stay off (see :mod:`antnav.recording.analytics`), and the
recording goes only to the file or address given.
"""

from __future__ import annotations

from antnav.recording.errors import RecordingError
from antnav.recording.recorder import Recorder
from antnav.recording.viewer import open_viewer

__all__ = ["Recorder", "RecordingError", "open_viewer"]
