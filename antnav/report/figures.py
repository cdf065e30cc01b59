"""The paper's kinds of figures, drawn from saved results (never by re-running) (MODEL §10).

Visual key (the paper's): repulsive objects blue, attractive objects yellow, the
trajectory black, collisions small green circles, captures red circles (Figs. 1, 5,
7, 9, 11); learning evolution: cumulative collisions blue, captures yellow, monotony
events vertical lines (Figs. 6, 8, 10, 12).

Drawn with matplotlib's object-oriented API (``matplotlib.figure.Figure``, saved by the Agg
canvas), never pyplot: importing this module or drawing a figure leaves the user's
matplotlib backend and pyplot's figure list untouched.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Patch, Polygon

from antnav import colour_key as key
from antnav.claims.statistics import mean_band
from antnav.runs.results import EventTable, atomic_write_bytes

# The paper's key, shared with the recordings (antnav/colour_key.py).
REPULSIVE = key.mpl(key.REPULSIVE)
ATTRACTIVE = key.mpl(key.ATTRACTIVE)
TRAJECTORY = key.mpl(key.TRAJECTORY)
COLLISION = key.mpl(key.COLLISION)
CAPTURE = key.mpl(key.CAPTURE)
MONOTONY = key.mpl(key.MONOTONY)
#: Per system in the per-suite curves: a colour and a dash, so either tells them apart
#: (colours of the Okabe-Ito palette, safe for colour-blind readers). The paper's systems
#: keep theirs in every figure; any other name takes the next of :data:`OTHER_STYLES`.
SYSTEM_STYLES = {
    "system0": ("#009E73", ":"),
    "system1": ("#D55E00", "--"),
    "system2": ("#0072B2", "-"),
}
OTHER_STYLES = (
    ("#CC79A7", "-."),
    ("#E69F00", (0, (5, 1, 1, 1, 1, 1))),
    ("#56B4E9", (0, (1, 1))),
    ("#000000", (0, (4, 2, 1, 2))),
)


def system_styles(systems: list[str]) -> dict[str, tuple]:
    """(colour, dash) of each named system: the paper's systems their own, the others the
    next of OTHER_STYLES in their order (cycling past four)."""
    others = [s for s in systems if s not in SYSTEM_STYLES]
    styles = {s: OTHER_STYLES[k % len(OTHER_STYLES)] for k, s in enumerate(others)}
    return {s: SYSTEM_STYLES.get(s, styles.get(s)) for s in systems}


def save_figure(fig: Figure, path: Path, dpi: int = 120) -> Path:
    """Save a figure as PNG atomically (Agg, whatever the user's backend)."""
    buffer = io.BytesIO()
    FigureCanvasAgg(fig)  # attaches itself: PNG by Agg, whatever the user's backend
    fig.savefig(buffer, format="png", dpi=dpi)
    atomic_write_bytes(Path(path), buffer.getvalue())
    return Path(path)


def draw_world(ax, world: dict) -> None:
    """Draw a world from above: repulsive footprints blue, attractive yellow.

    world: {"bounds": [xmin, xmax, ymin, ymax] u, "objects": [{"name", "cls",
    "footprint": [[x, y], ...] u}, ...]} (see :func:`antnav.runs.drawing.world_drawing`).
    """
    for obj in world["objects"]:
        colour = REPULSIVE if obj["cls"] == "repulsive" else ATTRACTIVE
        polygon = Polygon(
            np.asarray(obj["footprint"], dtype=float),
            closed=True,
            facecolor=colour,
            edgecolor=colour,
            zorder=1,
        )
        ax.add_patch(polygon)
    xmin, xmax, ymin, ymax = world["bounds"]
    margin = 0.02 * max(xmax - xmin, ymax - ymin)
    ax.set_xlim(xmin - margin, xmax + margin)
    ax.set_ylim(ymin - margin, ymax + margin)
    ax.set_aspect("equal")
    ax.set_xlabel("x (u)")
    ax.set_ylabel("y (u)")


def cumulative(events: EventTable, kind: str, grid: np.ndarray) -> np.ndarray:
    """Number of events of ``kind`` at iterations ≤ each grid point."""
    iterations = np.sort(events.iteration[events.of_kind(kind)])
    return np.searchsorted(iterations, grid, side="right")


def learning_figure(
    path: Path, events: EventTable, iterations: int, title: str = "", brain: bool = True
) -> Path:
    """Learning evolution: cumulative collisions (blue) and captures (yellow) against
    iterations, monotony events as vertical lines (paper Figs. 6, 8, 10, 12). ``brain``:
    a run of Systems 0-2, whose key counts its monotony events even when there are none;
    a controller's run names them only when it has some."""
    fig = Figure(figsize=(7.0, 4.0), layout="constrained")
    ax = fig.subplots()
    draw_learning(ax, events, iterations, brain)
    if title:
        ax.set_title(title, fontsize="medium")
    return save_figure(fig, path)


def draw_learning(ax, events: EventTable, iterations: int, brain: bool = True) -> None:
    """Cumulative collisions (blue) and captures (yellow) against iterations 0…N, and a
    vertical line at each monotony event (in the key: for a brain's run, or when any)."""
    grid = np.arange(iterations + 1)
    for n in events.iteration[events.of_kind("monotony")]:
        ax.axvline(n, color=MONOTONY, linewidth=0.8, zorder=1)
    n_monotony = int(events.of_kind("monotony").sum())
    if brain or n_monotony:
        ax.plot([], [], color=MONOTONY, linewidth=0.8, label=f"monotony events ({n_monotony})")
    for kind, colour in (("collision", REPULSIVE), ("capture", ATTRACTIVE)):
        curve = cumulative(events, kind, grid)
        ax.plot(grid, curve, color=colour, linewidth=1.5, label=f"{kind}s ({curve[-1]})", zorder=2)
    ax.set_xlim(0, iterations)
    ax.set_ylim(bottom=0)
    ax.set_xlabel("iteration")
    ax.set_ylabel("cumulative number")
    ax.legend(loc="upper left", fontsize="small")


def suite_curves_figure(
    path: Path,
    curves: dict[str, dict[str, np.ndarray]],
    grid: np.ndarray,
    title: str = "",
) -> Path:
    """Write :func:`draw_suite_curves` as a PNG at ``path``."""
    return save_figure(draw_suite_curves(curves, grid, title), path)


def draw_suite_curves(
    curves: dict[str, dict[str, np.ndarray]], grid: np.ndarray, title: str = ""
) -> Figure:
    """Per suite: each system's mean cumulative collisions (left) and captures (right) over
    its runs, with its 95% percentile-bootstrap band (:func:`antnav.claims.statistics.mean_band`)
    shaded; each system its colour and dash (:func:`system_styles`), any number of systems.

    curves: system name -> {"collision": (runs, len(grid)), "capture": (runs, len(grid))}.
    """
    fig = Figure(figsize=(10.0, 4.6), layout="constrained")
    axes = fig.subplots(1, 2)
    styles = system_styles(list(curves))
    for ax, kind in zip(axes, ("collision", "capture"), strict=True):
        for system, by_kind in curves.items():
            runs = by_kind[kind]
            colour, dash = styles[system]
            mean, low, high = mean_band(runs)
            ax.fill_between(grid, low, high, color=colour, alpha=0.18, linewidth=0)
            ax.plot(
                grid,
                mean,
                color=colour,
                linestyle=dash,
                linewidth=1.6,
                label=f"{system} (mean of {runs.shape[0]} runs)",
            )
        ax.set_xlim(grid[0], grid[-1])
        ax.set_ylim(bottom=0)
        ax.set_xlabel("iteration")
        ax.set_ylabel(f"cumulative {kind}s, mean over runs")
        ax.set_title(f"{kind}s", fontsize="medium")
        handles, _ = ax.get_legend_handles_labels()
        band = Patch(
            facecolor="0.5",
            alpha=0.3,
            label="shaded: 95% interval of the mean\n(percentile bootstrap over runs)",
        )
        ax.legend(handles=[*handles, band], loc="upper left", fontsize="small")
    if title:
        fig.suptitle(title, fontsize="medium")
    return fig
