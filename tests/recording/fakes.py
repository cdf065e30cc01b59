"""A scripted batch for the Recorder, without MuJoCo: a robot driving a known path in a
square world, with known events and a brain snapshot of known values.

The data the recorder is handed are the real classes (RunSpec, RunResult, WorldSpec,
WorldObject, Event, BrainSnapshot); only the simulation and the brain are scripted stand-ins
(FakeSim, FakeBrain), shaped as docs/ARCHITECTURE.md says.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from antnav.brain import ROW_BARS, ROW_SCALARS, BrainSnapshot
from antnav.runs.spec import RunResult, RunSpec, count_events
from antnav.world import Event, WorldObject, WorldSpec

N_SENSORS = 67
Q, L = 22, 12


def square(cx, cy, half):
    """A closed square footprint (first point repeated last, as WorldObject says), u."""
    corners = [(cx - half, cy - half), (cx + half, cy - half), (cx + half, cy + half)]
    return np.array([*corners, (cx - half, cy + half), (cx - half, cy - half)])


WALL = np.array([[-20, 19.5], [20, 19.5], [20, 20], [-20, 20], [-20, 19.5]])
BLUE, YELLOW = (0.0, 0.0, 1.0, 1.0), (1.0, 1.0, 0.0, 1.0)


def fake_world() -> WorldSpec:
    """A 40 u square world: a north wall, a block and two targets."""
    return WorldSpec(
        name="fake",
        path=Path("fake.xml"),
        starts=[(0.0, 0.0, 0.0)] * 3,
        objects=[
            WorldObject("wall_north", "repulsive", WALL, BLUE),
            WorldObject("block", "repulsive", square(5.0, 5.0, 1.0), BLUE),
            WorldObject("target_a", "attractive", square(-10.0, 10.0, 1.0), YELLOW),
            WorldObject("target_b", "attractive", square(10.0, -10.0, 1.0), YELLOW),
        ],
        bounds=(-20.0, 20.0, -20.0, 20.0),
    )


def run_spec(seed=0, iterations=100, world_config=None) -> RunSpec:
    """A System 2 run of the fake world."""
    return RunSpec("fake", "system2", "kinematic", seed, 0, iterations, {}, world_config or {})


def run_result(spec: RunSpec, events=()) -> RunResult:
    """What run_batch would return for ``spec`` with these events (poses not recorded)."""
    events = list(events)
    poses = np.zeros((spec.iterations + 1, 3))
    return RunResult(spec, events, poses, count_events(events), wall_seconds=1.0, config={})


class FakeSim:
    """Drives along +x at 0.28 u per iteration from (x0, 0), heading 0; sees nothing but a wall
    straight ahead at a distance of 3 u on the middle ray."""

    def __init__(self, x0=0.0):
        self.x0 = x0
        self.iteration = 0
        self.target_active = np.array([True, True])
        self.target_names = ["target_a", "target_b"]

    @property
    def pose(self):
        return np.array(self.pose_u())

    def pose_u(self):
        return (self.x0 + 0.28 * self.iteration, 0.0, 0.0)

    @property
    def distances(self):
        d = np.full(N_SENSORS, np.inf)
        d[33] = 3.0
        return d


class FakeBrain:
    """β(n) = 1.1 + n/1000 + b for run b (runs told apart); PI winner of column k = k mod 12."""

    def __init__(self, batch):
        self.batch = batch
        self.n = 0
        self.snapshots = 0
        self.rows = 0

    def write_row(self, b, scalars, bars):
        self.rows += 1
        snap = self._state()
        scalars[:] = [getattr(snap, f)[b] for f in ROW_SCALARS]
        bars[:] = [getattr(snap, f)[b] for f in ROW_BARS]

    def snapshot(self):
        self.snapshots += 1
        return self._state()

    def _state(self):
        B, n = self.batch, self.n
        rows = np.arange(B, dtype=float)[:, None]
        cols = np.tile(np.arange(Q) % L, (B, 1))
        per_col = rows + np.tile(np.linspace(0, 1, Q), (B, 1))
        return BrainSnapshot(
            pi_winner=cols,
            pi_output=per_col * 0.5,
            ci_winner=(cols + 1) % L,
            ci_output=per_col * 0.25,
            rr_output=per_col * 0.1,
            ar_output=per_col * 0.2,
            activity=np.ones((B, Q)) + rows,
            beta=1.1 + n / 1000 + rows[:, 0],
            phi=np.full(B, 0.4),
            theta=np.full(B, 0.63),
            lam=np.full(B, 2300.0),
            monotony_count=np.full(B, n),
            monotony_event=np.zeros(B, bool),
            repulsive_learning=np.zeros(B, bool),
            attractive_learning=np.zeros(B, bool),
            rr_weights=np.full((B, Q, L), 0.05) + rows[:, :, None],
            ar_weights=np.full((B, Q, L), 0.03) + rows[:, :, None],
        )


def scripted_events(n, b):
    """Run b's events at iteration n: a collision every 7th iteration, a capture every 30th
    (run 1 has none), a monotony event at 50."""
    out = []
    if n % 7 == 3:
        out.append(Event(n, "collision", 0.28 * n, 0.0, "wall_north"))
    if b == 0 and n % 30 == 29:
        out.append(Event(n, "capture", 0.28 * n, 0.0, "target_a"))
    if n == 50:
        out.append(Event(n, "monotony", 0.28 * n, 0.0, ""))
    return out


def obs_of(batch):
    """Sensor arrays (B, 67): the middle ray sees a blue wall 3 u away, the rest nothing."""
    obs = {
        "proximity": np.zeros((batch, N_SENSORS)),
        "colour": np.zeros((batch, N_SENSORS)),
        "contact_repulsive": np.zeros((batch, N_SENSORS)),
        "contact_attractive": np.zeros((batch, N_SENSORS)),
    }
    obs["proximity"][:, 33] = 1 - 3.0 / 8.0
    obs["colour"][:, 33] = 0.2 + 0.8 * 2 / 3
    return obs


def drive(recorder, iterations=100, batch=2, on_brain=None):
    """Step a fake batch through the observer protocol as run_batch does; the results."""
    specs = [run_spec(seed=b, iterations=iterations) for b in range(batch)]
    sims = [FakeSim(x0=float(b)) for b in range(batch)]
    brain = FakeBrain(batch)
    if on_brain is not None:
        on_brain(brain)
    world = fake_world()
    recorder.begin(specs, world, brain)
    all_events = [[] for _ in range(batch)]
    for n in range(iterations):
        brain.n = n
        obs = obs_of(batch)
        new = [scripted_events(n, b) for b in range(batch)]
        for b in range(batch):
            all_events[b].extend(new[b])
            if any(e.kind == "capture" for e in new[b]):
                sims[b].target_active = np.array([False, True])
            elif n % 30 == 10:
                sims[b].target_active = np.array([True, True])
        recorder.iteration(n, sims, obs, np.full(batch, 1.5), brain, new)
        for sim in sims:
            sim.iteration += 1
    results = [run_result(spec, events) for spec, events in zip(specs, all_events, strict=True)]
    recorder.end(results)
    return results
