"""One run under both drives, overlaid: where the wheels take the robot elsewhere (MODEL R26).

Drawn from saved files only (each run's trajectory.npz and events.csv, the suite's
world.json), with matplotlib's object-oriented API (a ``Figure`` of its own, no pyplot
state). The kinematic trajectory is black with collisions as green circles, the dynamic one
orange with collisions as green crosses; the start is a white square.
"""

from __future__ import annotations

import io
from pathlib import Path

from matplotlib.figure import Figure

from antnav.report.figures import COLLISION, draw_world
from antnav.runs.collect import RunData, SuiteData
from antnav.runs.results import atomic_write_bytes

DRIVES_PNG = "drives_trajectory.png"
#: Iterations drawn from the start: enough to see the two paths part, few enough to read.
FIGURE_ITERATIONS = 3000
STYLES = {"kinematic": ("black", "o"), "dynamic": ("tab:orange", "x")}


def matching_runs(kinematic: list[SuiteData], dynamic: list[SuiteData]):
    """The first run of the kinematic suites with a twin (world, system, seed, start,
    iterations) in the dynamic suites, System 0 first; (kinematic run, dynamic run, world
    drawing) or None."""
    twins = {}
    for suite in dynamic:
        for (world, system), runs in suite.runs.items():
            for r in runs:
                twins.setdefault((world, system, r.seed, r.start, r.iterations), r)
    candidates = []
    for suite in kinematic:
        for (world, system), runs in suite.runs.items():
            for r in runs:
                twin = twins.get((world, system, r.seed, r.start, r.iterations))
                if twin is not None:
                    candidates.append(
                        (system != "system0", r.index, r, twin, suite.worlds.get(world))
                    )
    if not candidates:
        return None
    _, _, kin, dyn, world = min(candidates, key=lambda c: (c[0], c[1]))
    return kin, dyn, world


def _draw(ax, run: RunData, drive: str, iterations: int) -> int:
    colour, marker = STYLES[drive]
    poses = run.poses()[: iterations + 1]
    ax.plot(poses[:, 0], poses[:, 1], color=colour, linewidth=0.6, zorder=2, label=drive)
    events = run.events
    hit = events.of_kind("collision") & (events.iteration < iterations)
    # circles hollow, crosses plain: both in the paper's collision green
    hollow = {"facecolors": "none", "edgecolors": COLLISION}
    style = hollow if marker == "o" else {"color": COLLISION}
    ax.scatter(
        events.x[hit],
        events.y[hit],
        s=28,
        marker=marker,
        linewidths=1.0,
        zorder=3,
        label=f"{drive} collisions ({int(hit.sum())})",
        **style,
    )
    return int(hit.sum())


def drives_figure(
    path: Path, kin: RunData, dyn: RunData, world: dict | None, iterations: int = FIGURE_ITERATIONS
) -> Path:
    """Write the overlay of one run (same seed and start) under both drives as a PNG."""
    shown = min(iterations, kin.iterations, dyn.iterations)
    fig = Figure(figsize=(8.4, 6.4), layout="constrained")
    ax = fig.add_subplot()
    if world:
        draw_world(ax, world)
    _draw(ax, kin, "kinematic", shown)
    _draw(ax, dyn, "dynamic", shown)
    start = kin.poses()[0]
    ax.scatter(
        [start[0]],
        [start[1]],
        marker="s",
        s=40,
        color="white",
        edgecolors="black",
        zorder=4,
        label="start",
    )
    ax.set_title(
        f"{kin.system}, seed {kin.seed}, start {kin.start}: first {shown} iterations, "
        "kinematic vs dynamic",
        fontsize=9,
    )
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=7)  # off the walls
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=120)
    atomic_write_bytes(Path(path), buffer.getvalue())
    return Path(path)


def write_drives_figure(kinematic, dynamic, out_dir: Path) -> list[Path]:
    """The overlay into ``out_dir`` when the two sets of suites share a run; [] otherwise."""
    found = matching_runs(kinematic, dynamic)
    if found is None:
        return []
    kin, dyn, world = found
    return [drives_figure(Path(out_dir) / DRIVES_PNG, kin, dyn, world)]
