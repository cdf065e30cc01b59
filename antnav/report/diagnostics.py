"""The report's diagnostics of a suite's world (issue 25): orbits, regions, brain state.

Three sections of report.md, from saved files only: collision orbits (antnav.runs.endings.orbits;
orbits.csv), where collisions happen (antnav.report.regions; regions.csv and the heat map
``<world>_collision_map.png``) and the brain's state summary (brain_state.npz of each run,
antnav.runs.brain_state; runs saved before it are counted as lacking it).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from antnav.brain.adaptation import CASE_NARROW, CASE_NONE, CASE_OTHER, CASE_WIDEN
from antnav.claims.orbit_rows import markdown_orbits, run_orbit
from antnav.report import figures
from antnav.report.region_report import (
    RegionRow,
    collision_map_figure,
    markdown_regions,
    run_regions,
    system_rows,
)
from antnav.report.regions import regions_of
from antnav.runs.brain_state import read_brain_state
from antnav.runs.collect import SuiteData

__all__ = ["WorldDiagnostics", "brain_state_table", "world_diagnostics"]

#: RR output at least this is "saturated" (eq. 7 clips at 1).
SATURATED = 0.999
CASE_NAMES = {CASE_NARROW: "narrow", CASE_WIDEN: "widen", CASE_OTHER: "third", CASE_NONE: "none"}


@dataclass
class WorldDiagnostics:
    """What the diagnostics of one world wrote and computed."""

    markdown: str
    figures: list[Path] = field(default_factory=list)
    regions: list[RegionRow] = field(default_factory=list)
    # (world label, system, run index) -> run_regions of that run: runs.csv's region columns
    run_regions: dict = field(default_factory=dict)


def _states(data: SuiteData, label: str, system: str):
    out = []
    for run in data.of(label, system):
        try:
            state = read_brain_state(run.path)
        except ValueError:
            state = None
        out.append((run, state))
    return out


def brain_state_table(data: SuiteData, label: str) -> str:
    """Per system: runs with a summary, eq. 11-12's cases (System 2), medians of φ, Θ, ψ, ν,
    the fraction of samples with the RR saturated, and the same inside orbits (after onset)."""
    header = (
        "| system | runs with a summary | cases narrow / widen / third / none | median φ | "
        "median Θ | median ψ / ν | RR saturated | in orbits: RR saturated, median δ (°), "
        "PI winner patterns |"
    )
    lines = [header, "|---|---|---|---|---|---|---|---|"]
    for system in data.suite["systems"]:
        states = _states(data, label, system)
        kept = [(r, s) for r, s in states if s is not None and len(s["iteration"])]
        if not kept:
            lines.append(f"| {system} | 0 of {len(states)} | – | – | – | – | – | – |")
            continue
        cat = {k: np.concatenate([s[k] for _, s in kept]) for k in ("phi", "theta", "psi", "nu")}
        case = np.concatenate([s["case"] for _, s in kept])
        rr = np.concatenate([s["rr_max"] for _, s in kept])
        adapted = case != -1
        if adapted.any():
            shares = [np.mean(case[adapted] == c) for c in CASE_NAMES]
            cases = " / ".join(f"{100 * v:.1f}%" for v in shares)
        else:
            cases = "– (no adaptation)"
        inside = []
        for run, s in kept:
            o = run_orbit(run)
            if o is not None and o.orbit:
                after = s["iteration"] >= o.onset
                patterns = len({w.tobytes() for w in s["winners"][after]})
                inside.append((s["rr_max"][after], s["delta"][after], patterns))
        if inside:
            rr_in = np.concatenate([r for r, _, _ in inside])
            delta_in = np.concatenate([d for _, d, _ in inside])
            pats = np.median([p for _, _, p in inside])
            orbit_cell = (
                f"{100 * np.mean(rr_in >= SATURATED):.1f}%, {np.median(delta_in):+.1f}, "
                f"median {pats:g} per run"
            )
        else:
            orbit_cell = "– (no orbit)"
        lines.append(
            f"| {system} | {len(kept)} of {len(states)} | {cases} | "
            f"{np.median(cat['phi']):.3g} | {np.median(cat['theta']):.3g} | "
            f"{np.median(cat['psi']):g} / {np.median(cat['nu']):g} | "
            f"{100 * np.mean(rr >= SATURATED):.1f}% | {orbit_cell} |"
        )
    return "\n".join(lines) + "\n"


def world_diagnostics(data: SuiteData, label: str, figure_dir: Path) -> WorldDiagnostics:
    """The three sections of one world, and its heat map in ``figure_dir``."""
    parts = ["\n### Collision orbits\n\n", 'Rule: docs/CLAIMS.md, "Collision orbits".\n\n']
    parts.append(markdown_orbits(data, label))
    out = WorldDiagnostics("")
    drawing = data.worlds.get(label, {})
    world_name = drawing.get("name") if drawing else None
    regions = regions_of(world_name, drawing.get("params")) if world_name else None
    parts.append("\n### Where collisions happen\n\n")
    if regions is None:
        parts.append("No regions: the world is not a family world (or world.json is missing).\n")
    else:
        positions = {}
        for system in data.suite["systems"]:
            per_run = []
            runs = data.of(label, system)
            for run in runs:
                per_run.append(run_regions(regions, run.events, run.poses()))
                out.run_regions[(label, system, run.index)] = per_run[-1]
            out.regions += system_rows(regions, label, system, per_run)
            xy = [np.zeros((0, 2))]
            for r in runs:
                hit = r.events.of_kind("collision")
                xy.append(np.column_stack([r.events.x[hit], r.events.y[hit]]))
            positions[system] = np.concatenate(xy)
        parts.append(
            "Regions: antnav/report/regions.py (from the world's parameters). Per system: "
            "collisions per run, share of the iterations spent there, collisions per 1000 "
            "iterations spent there (all runs pooled).\n\n"
        )
        parts.append(markdown_regions(out.regions))
        path = figure_dir / f"{label}_collision_map.png"
        figure = collision_map_figure(
            drawing, regions, positions, title=f"{data.name}: collision positions"
        )
        out.figures.append(figures.save_figure(figure, path))
        parts.append(f"\n![collision map](figures/{path.name})\n")
    parts.append("\n### Brain state (summary per run)\n\n")
    parts.append(
        "Sampled every δ_T iterations (System 2) or 100 (Systems 0-1), antnav/runs/"
        "brain_state.py. Cases of eqs. (11)-(12) over System 2's δ_T steps; RR saturated: "
        f"largest RR output ≥ {SATURATED}.\n\n"
    )
    parts.append(brain_state_table(data, label))
    out.markdown = "".join(parts)
    return out
