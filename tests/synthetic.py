"""Hand-made suite result folders with known answers, written through antnav.runs.results
(the same files a real suite writes: suite.json, summary.json, events.csv, trajectory.npz)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from antnav.runs.layout import SUITE_JSON, WORLD_JSON, run_dir_of
from antnav.runs.results import write_run
from antnav.runs.spec import RunResult, RunSpec, count_events
from antnav.world import Event

#: A drawing with one wall, enough for the figures.
WORLD = {
    "name": "empty",
    "bounds": [-5.0, 5.0, -5.0, 5.0],
    "objects": [
        {
            "name": "wall_north",
            "cls": "repulsive",
            "footprint": [[-5, 4], [5, 4], [5, 5], [-5, 5], [-5, 4]],
        }
    ],
}


def events_at(collisions=(), captures=(), monotonies=()) -> list[Event]:
    """Events at the given iterations, in iteration order."""
    events = [Event(int(i), "collision", 0.0, 0.0, "wall_north") for i in collisions]
    events += [Event(int(i), "capture", 1.0, 1.0, "target_0") for i in captures]
    events += [Event(int(i), "monotony", 0.0, 0.0, "") for i in monotonies]
    return sorted(events, key=lambda e: (e.iteration, e.kind))


def line_poses(iterations: int) -> np.ndarray:
    """A straight line at 0.01 u per iteration (no cycle)."""
    n = iterations + 1
    return np.column_stack([np.linspace(-2, 2, n), np.zeros(n), np.zeros(n)])


def circle_poses(iterations: int, period: float, radius: float = 3.0) -> np.ndarray:
    """A circle traversed counter-clockwise with ``period`` iterations per turn."""
    angle = 2 * np.pi * np.arange(iterations + 1) / period
    heading = np.angle(np.exp(1j * (angle + np.pi / 2)))
    return np.column_stack([radius * np.cos(angle), radius * np.sin(angle), heading])


def suite_json(name, world, systems, runs, iterations, seeds=None, claims=None) -> dict:
    data = {
        "name": name,
        "description": "",
        "source": f"{name}.toml",
        "worlds": [world],
        "world_labels": [world],
        "systems": list(systems),
        "runs": runs,
        "iterations": iterations,
        "drive": "kinematic",
        "starts": None,
        "seeds": list(seeds) if seeds is not None else list(range(1, runs + 1)),
        "record": [],
        "overrides": {},
        "world_config": {},
        "reference": {},
        "reference_source": "",
    }
    if claims is not None:
        data["claims"] = {world: list(claims)}
    return data


def write_suite(out: Path, suite: dict, runs) -> Path:
    """Write suite.json, world.json and every run.

    runs: {(system, index): (events, poses)}; run i gets the suite's seed i and start i mod 3.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    (out / SUITE_JSON).write_text(json.dumps(suite, indent=2))
    label = suite["world_labels"][0]
    (out / label).mkdir(exist_ok=True)
    (out / label / WORLD_JSON).write_text(json.dumps(WORLD))
    for (system, i), (events, poses) in runs.items():
        write_one(out, suite, system, i, events, poses)
    return out


def write_one(out, suite, system, i, events, poses, seed=None, iterations=None) -> Path:
    """Write run i of ``system`` (its seed and iterations can be made to differ from the
    suite's, to test that the report notices)."""
    label = suite["world_labels"][0]
    iterations = suite["iterations"] if iterations is None else iterations
    spec = RunSpec(
        world=suite["worlds"][0],
        system=system,
        drive="kinematic",
        seed=suite["seeds"][i] if seed is None else seed,
        start=i % 3,
        iterations=iterations,
    )
    result = RunResult(
        spec=spec,
        events=list(events),
        poses=np.asarray(poses, dtype=np.float64),
        counts=count_events(events),
        wall_seconds=0.5,
        config={},
        batch_size=1,
    )
    return write_run(run_dir_of(out, label, system, i), result, extra={"run_index": i})


def table_suite(out, name, world, collisions_1, collisions_2, captures=None, iterations=200):
    """A System 1 / System 2 suite whose run i has the given collision counts (and capture
    counts per system, default 10 each), collisions at iterations 1, 2, …"""
    runs = len(collisions_1)
    suite = suite_json(name, world, ("system1", "system2"), runs, iterations)
    captures = captures or ([10] * runs, [10] * runs)
    files = {}
    for system, counts, caps in (
        ("system1", collisions_1, captures[0]),
        ("system2", collisions_2, captures[1]),
    ):
        for i, (k, c) in enumerate(zip(counts, caps, strict=True)):
            events = events_at(collisions=range(1, k + 1), captures=range(1, c + 1))
            files[(system, i)] = (events, line_poses(iterations))
    return write_suite(out, suite, files)
