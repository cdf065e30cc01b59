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
from matplotlib.patches import Polygon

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
#: Colours of systems in the per-suite curves (the metric's colour is the paper's key).
SYSTEM_STYLES = {"system0": ":", "system1": "--", "system2": "-"}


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


def trajectory_figure(
    path: Path,
    world: dict,
    poses: np.ndarray,
    events: EventTable,
    title: str = "",
    last: int | None = None,
) -> Path:
    """The world from above with the trajectory and its collisions and captures
    (paper Figs. 1, 5, 7, 9, 11).

    last: draw only the last ``last`` iterations (the paper shows the learned behaviour);
    None draws the whole run.
    """
    fig = Figure(figsize=(6.0, 6.0), layout="constrained")
    ax = fig.subplots()
    draw_world(ax, world)
    first = 0 if last is None else max(0, len(poses) - 1 - last)
    draw_trajectory(ax, poses, events, first)
    span = f"iterations {first}–{len(poses) - 1}"
    ax.set_title(f"{title}\n{span}" if title else span, fontsize="medium")
    return save_figure(fig, path)


def draw_trajectory(ax, poses: np.ndarray, events: EventTable, first: int = 0) -> None:
    """The trajectory from iteration ``first`` (black), its collisions (small green
    circles) and captures (red circles)."""
    shown = poses[first:]
    ax.plot(shown[:, 0], shown[:, 1], color=TRAJECTORY, linewidth=0.4, zorder=2)
    keep = events.iteration >= first
    for kind, colour, size in (("collision", COLLISION, 16), ("capture", CAPTURE, 40)):
        mask = keep & events.of_kind(kind)
        ax.scatter(
            events.x[mask],
            events.y[mask],
            s=size,
            facecolors="none",
            edgecolors=colour,
            linewidths=1.0,
            zorder=3,
            label=f"{kind}s ({int(mask.sum())})",
        )
    ax.legend(loc="upper right", fontsize="small", framealpha=0.8)


def cumulative(events: EventTable, kind: str, grid: np.ndarray) -> np.ndarray:
    """Number of events of ``kind`` at iterations ≤ each grid point."""
    iterations = np.sort(events.iteration[events.of_kind(kind)])
    return np.searchsorted(iterations, grid, side="right")


def learning_figure(path: Path, events: EventTable, iterations: int, title: str = "") -> Path:
    """Learning evolution: cumulative collisions (blue) and captures (yellow) against
    iterations, monotony events as vertical lines (paper Figs. 6, 8, 10, 12)."""
    fig = Figure(figsize=(7.0, 4.0), layout="constrained")
    ax = fig.subplots()
    draw_learning(ax, events, iterations)
    if title:
        ax.set_title(title, fontsize="medium")
    return save_figure(fig, path)


def draw_learning(ax, events: EventTable, iterations: int) -> None:
    """Cumulative collisions (blue) and captures (yellow) against iterations 0…N, and a
    vertical line at each monotony event."""
    grid = np.arange(iterations + 1)
    for n in events.iteration[events.of_kind("monotony")]:
        ax.axvline(n, color=MONOTONY, linewidth=0.8, zorder=1)
    n_monotony = int(events.of_kind("monotony").sum())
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
    """Per suite: each system's mean cumulative collisions (left, blue) and captures
    (right, yellow) over its runs, with a 95% bootstrap band; line style tells the
    systems apart.

    curves: system -> {"collision": (runs, len(grid)), "capture": (runs, len(grid))}.
    """
    fig = Figure(figsize=(10.0, 4.2), layout="constrained")
    axes = fig.subplots(1, 2)
    for ax, (kind, colour) in zip(
        axes, (("collision", REPULSIVE), ("capture", ATTRACTIVE)), strict=True
    ):
        for system, by_kind in curves.items():
            runs = by_kind[kind]
            mean, low, high = mean_band(runs)
            ax.fill_between(grid, low, high, color=colour, alpha=0.2, linewidth=0)
            ax.plot(
                grid,
                mean,
                color=colour,
                linestyle=SYSTEM_STYLES.get(system, "-."),
                linewidth=1.6,
                label=f"{system} (mean of {runs.shape[0]} runs)",
            )
        ax.set_xlim(grid[0], grid[-1])
        ax.set_ylim(bottom=0)
        ax.set_xlabel("iteration")
        ax.set_ylabel(f"cumulative {kind}s (mean, 95% band)")
        ax.legend(loc="upper left", fontsize="small")
    if title:
        fig.suptitle(title, fontsize="medium")
    return save_figure(fig, path)
