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

import numpy as np
from matplotlib.colors import LinearSegmentedColormap, LogNorm
from matplotlib.figure import Figure
from matplotlib.path import Path as MplPath
from matplotlib.ticker import NullLocator
from scipy.ndimage import distance_transform_edt

from antnav.report import figures
from antnav.report.markdown import pipe_table
from antnav.report.regions import Regions
from antnav.runs.results import EventTable

__all__ = [
    "RegionRow",
    "collision_map_figure",
    "markdown_regions",
    "region_anchors",
    "region_grid",
    "regions_csv",
    "run_regions",
    "system_rows",
]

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
    lines = []
    for name in names:
        cells = [name]
        for s in systems:
            r = by[(s, name)]
            rate = f"{r.per_1000:.2f}" if r.iterations else "–"
            cells += [f"{r.collisions / r.runs:.1f}", f"{100 * r.time_share:.1f}%", rate]
        lines.append(cells)
    return pipe_table(header, lines)


def region_grid(world: dict, regions: Regions, points: int = 400):
    """The region index on a ``points`` × ``points`` grid over the world's bounds: (x, y,
    labels), each (points, points), x and y in u."""
    xmin, xmax, ymin, ymax = world["bounds"]
    gx, gy = np.meshgrid(
        np.linspace(xmin, xmax, points), np.linspace(ymin, ymax, points), indexing="xy"
    )
    labels = regions.label(np.column_stack([gx.ravel(), gy.ravel()])).reshape(gx.shape)
    return gx, gy, labels


def region_anchors(
    gx, gy, labels, count: int, world: dict | None = None
) -> dict[int, tuple[float, float]]:
    """Per region index present on the grid, its point farthest from any other region and
    from the world's objects (u): where its number is written, inside the region however it
    is shaped and never on a wall or a target."""
    free = np.ones(labels.shape, dtype=bool)
    points = np.column_stack([gx.ravel(), gy.ravel()])
    for obj in (world or {}).get("objects", []):
        outline = MplPath(np.asarray(obj["footprint"], dtype=float))
        free &= ~outline.contains_points(points).reshape(labels.shape)
    anchors = {}
    for k in range(count):
        inside = (labels == k) & free
        if inside.any():
            depth = distance_transform_edt(np.pad(inside, 1))[1:-1, 1:-1]
            row, col = np.unravel_index(np.argmax(depth), depth.shape)
            anchors[k] = (float(gx[row, col]), float(gy[row, col]))
    return anchors


def _count_ticks(top: float) -> list[float]:
    """1, 2, 5, 10, 20, 50, … up to ``top``: readable ticks of a log scale of counts."""
    ticks, decade = [], 1
    while decade <= top:
        ticks += [m * decade for m in (1, 2, 5) if m * decade <= top]
        decade *= 10
    return ticks


def collision_map_figure(
    world: dict,
    regions: Regions | None,
    positions: dict[str, np.ndarray],
    title: str = "",
    columns: int = 3,
) -> Figure:
    """The collision positions of every system (``positions``: system name -> (n, 2) u,
    any names, drawn in that order) as a 2-D histogram of :data:`BIN` squares over the
    world's drawing, ``columns`` panels a row, one colour scale for all (pale to the
    paper's collision green, logarithmic, empty squares blank). Region borders are thin
    grey lines, each region numbered; the key below the panels names the numbers (as in
    regions.csv) and says what the colours count."""
    systems = list(positions)
    columns = max(1, min(columns, len(systems)))
    rows = -(-len(systems) // columns)
    fig = Figure(figsize=(4.6 * columns + 1.2, 4.8 * rows + 0.9), layout="constrained")
    axes = np.atleast_1d(fig.subplots(rows, columns, squeeze=False).ravel())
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
    grid = region_grid(world, regions) if regions is not None else None
    anchors = region_anchors(*grid, len(regions.names), world) if grid is not None else {}
    image = None
    for ax, system in zip(axes, systems, strict=False):
        figures.draw_world(ax, world)
        shown = np.ma.masked_less(counts[system].T, 1)
        image = ax.pcolormesh(edges_x, edges_y, shown, cmap=cmap, norm=norm, zorder=2)
        if grid is not None:
            gx, gy, labels = grid
            ax.contour(
                gx,
                gy,
                labels,
                levels=np.arange(len(regions.names)) + 0.5,
                colors="0.55",
                linewidths=0.5,
                zorder=3,
            )
            for k, (x, y) in anchors.items():
                ax.text(x, y, str(k + 1), color="0.35", fontsize="small", ha="center",
                        va="center", zorder=4)  # fmt: skip
        ax.set_title(f"{system}: {len(positions[system])} collisions", fontsize="medium")
    for ax in axes[len(systems) :]:
        ax.set_axis_off()
    if image is not None:
        bar = fig.colorbar(image, ax=list(axes), shrink=0.8)
        ticks = _count_ticks(norm.vmax)
        bar.set_ticks(ticks, labels=[f"{t:g}" for t in ticks])
        bar.ax.yaxis.set_minor_locator(NullLocator())
        bar.set_label(f"collisions per {BIN:g} × {BIN:g} u² square (log scale; blank: none)")
    if regions is not None:
        names = ", ".join(f"{k + 1} {name}" for k, name in enumerate(regions.names))
        key = f"Grey lines: borders of the regions of regions.csv ({names})."
        fig.text(0.5, 0.0, key, ha="center", va="bottom", fontsize="small", wrap=True)
        fig.get_layout_engine().set(rect=(0, 0.05, 1, 0.95))
    if title:
        fig.suptitle(title, fontsize="medium")
    return fig
