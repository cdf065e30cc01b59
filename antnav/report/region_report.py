"""Per-region collisions and time of a suite's runs, and the collision heat map (issue 25).

Per run and region (antnav.report.regions): collisions (the collision events' positions),
iterations spent (the saved poses, row n the pose sensed at iteration n) and collisions per
1000 iterations spent there. Per system: their sums over the runs (regions.csv), and a heat
map of the collision positions over the world's drawing, the systems side by side, in the
paper's key (walls blue, targets yellow, collisions green).
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.colors import LinearSegmentedColormap, LogNorm
from matplotlib.figure import Figure

from antnav.report import figures
from antnav.report.regions import Regions
from antnav.runs.results import EventTable

__all__ = ["RegionRow", "heat_map", "markdown_regions", "regions_csv", "run_regions", "system_rows"]

#: Heat map bins, u.
BIN = 1.0


@dataclass(frozen=True)
class RegionRow:
    """One system's totals in one region over its runs."""

    world: str
    system: str
    region: str
    runs: int
    collisions: int
    iterations: int
    total_iterations: int

    @property
    def per_1000(self) -> float:
        """Collisions per 1000 iterations spent in the region (nan when never there)."""
        return 1000.0 * self.collisions / self.iterations if self.iterations else float("nan")

    @property
    def time_share(self) -> float:
        return self.iterations / self.total_iterations if self.total_iterations else float("nan")


def run_regions(regions: Regions, events: EventTable, poses: np.ndarray) -> dict[str, np.ndarray]:
    """One run: {"collisions", "iterations"}, each (len(regions.names),) int64."""
    k = len(regions.names)
    hit = events.of_kind("collision")
    where = regions.label(np.column_stack([events.x[hit], events.y[hit]]))
    spent = regions.label(poses[:-1, :2])  # row n: the pose sensed at iteration n
    return {
        "collisions": np.bincount(where, minlength=k).astype(np.int64),
        "iterations": np.bincount(spent, minlength=k).astype(np.int64),
    }


def system_rows(regions: Regions, world: str, system: str, per_run: list[dict]) -> list[RegionRow]:
    """Totals over a system's runs (``per_run``: :func:`run_regions` of each)."""
    if not per_run:
        return []
    collisions = np.sum([r["collisions"] for r in per_run], axis=0)
    iterations = np.sum([r["iterations"] for r in per_run], axis=0)
    total = int(iterations.sum())
    return [
        RegionRow(world, system, name, len(per_run), int(c), int(i), total)
        for name, c, i in zip(regions.names, collisions, iterations, strict=True)
    ]


def regions_csv(rows: list[RegionRow]) -> str:
    """regions.csv: one line per world, system and region."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(
        (
            "world",
            "system",
            "region",
            "runs",
            "collisions",
            "collisions_per_run",
            "iterations",
            "time_share",
            "collisions_per_1000_iterations",
        )
    )
    for r in rows:
        writer.writerow(
            (
                r.world,
                r.system,
                r.region,
                r.runs,
                r.collisions,
                repr(r.collisions / r.runs),
                r.iterations,
                repr(r.time_share),
                "" if not r.iterations else repr(r.per_1000),
            )
        )
    return buffer.getvalue()


def markdown_regions(rows: list[RegionRow]) -> str:
    """The regions table: per region, each system's collisions per run, share of time and
    collisions per 1000 iterations spent there."""
    systems = list(dict.fromkeys(r.system for r in rows))
    names = list(dict.fromkeys(r.region for r in rows))
    by = {(r.system, r.region): r for r in rows}
    header = ["region"]
    for s in systems:
        header += [f"{s} collisions/run", f"{s} time", f"{s} per 1000 it"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for name in names:
        cells = [name]
        for s in systems:
            r = by[(s, name)]
            rate = f"{r.per_1000:.2f}" if r.iterations else "–"
            cells += [f"{r.collisions / r.runs:.1f}", f"{100 * r.time_share:.1f}%", rate]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def heat_map(
    path: Path,
    world: dict,
    regions: Regions | None,
    positions: dict[str, np.ndarray],
    title: str = "",
) -> Path:
    """The collision positions of each system (``positions``: system -> (n, 2) u) as a 2-D
    histogram over the world's drawing, side by side, one colour scale (pale to the paper's
    collision green, logarithmic); region borders thin grey."""
    systems = list(positions)
    fig = Figure(figsize=(5.2 * len(systems), 5.4), layout="constrained")
    axes = np.atleast_1d(fig.subplots(1, len(systems)))
    xmin, xmax, ymin, ymax = world["bounds"]
    edges_x = np.arange(xmin, xmax + BIN, BIN)
    edges_y = np.arange(ymin, ymax + BIN, BIN)
    counts = {
        s: np.histogram2d(p[:, 0], p[:, 1], bins=(edges_x, edges_y))[0]
        for s, p in positions.items()
    }
    top = max([c.max() for c in counts.values()] + [1.0])
    cmap = LinearSegmentedColormap.from_list("collisions", [(0.8, 0.94, 0.8), figures.COLLISION])
    cmap = cmap.with_extremes(bad=(1.0, 1.0, 1.0, 0.0))
    norm = LogNorm(vmin=1, vmax=max(top, 2.0))
    image = None
    for ax, system in zip(axes, systems, strict=True):
        figures.draw_world(ax, world)
        shown = np.ma.masked_less(counts[system].T, 1)
        image = ax.pcolormesh(edges_x, edges_y, shown, cmap=cmap, norm=norm, zorder=2)
        if regions is not None:
            gx, gy = np.meshgrid(
                np.linspace(xmin, xmax, 400), np.linspace(ymin, ymax, 400), indexing="xy"
            )
            labels = regions.label(np.column_stack([gx.ravel(), gy.ravel()])).reshape(gx.shape)
            ax.contour(
                gx,
                gy,
                labels,
                levels=np.arange(len(regions.names)) + 0.5,
                colors="0.55",
                linewidths=0.4,
                zorder=3,
            )
        ax.set_title(f"{system}: {len(positions[system])} collisions", fontsize="medium")
    if image is not None:
        fig.colorbar(image, ax=list(axes), shrink=0.8, label=f"collisions per {BIN:g} u²")
    if title:
        fig.suptitle(title, fontsize="medium")
    return figures.save_figure(fig, path)
