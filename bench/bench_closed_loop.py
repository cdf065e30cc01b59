"""Cost of the closed loop against MuJoCo's floor, measured in one process (issue 11).

A lockstep batch of B = 16 robots (Table I's batches), System 2, kinematic drive, one world
(default ``empty``). It reports, per robot-iteration:

- **loop**: one iteration of ``run_batch`` (sense, events, brain, act, bookkeeping), timed
  between two of its progress calls, so the set-up (world compilation, brain weights) is out;
- **floor**: ``mj_kinematics`` + ``mj_collision`` + one ``mj_multiRay`` of 67 rays, the MuJoCo
  calls a kinematic iteration is built on, replayed on the poses the loop visited (each robot
  on its own MjData, directions precomputed so only the MuJoCo calls and the pose write are
  timed);
- **ratio** loop / floor (the issue's goal: <= 2);
- the **split**: world = the world's part of the loop replayed alone on the loop's commands
  (it must reproduce the loop's observations bit for bit, and does), brain = ``Brain.step``
  replayed alone on the loop's observations (it must reproduce the loop's δ), bookkeeping =
  loop - world - brain (poses, event lists, the loop itself).

Then the dynamic drive: robot-iterations per second of a B = 16 ``run_batch``; where this
code steps the batch's physics on threads (``run_batch(..., threads=)``), one thread and
two threads are both measured, in this process.

Every figure is the best of ``--repeat`` interleaved repeats (other programs on a shared
machine only ever slow a repeat down). Not a test: nothing is asserted but the replays'
equality. The code before a change is measured by running this same file on a copy of it:

    python bench/bench_closed_loop.py                       # this code
    git archive <rev> antnav models | tar -x -C /some/dir   # an older code ...
    PYTHONPATH=/some/dir python bench/bench_closed_loop.py  # ... with the same bench
"""

from __future__ import annotations

import argparse
import inspect
import math
import time

import mujoco
import numpy as np

from antnav.brain import make_brain
from antnav.runs.batch import run_batch
from antnav.runs.spec import RunSpec
from antnav.world import BEARINGS_DEG, Simulation, load_world
from antnav.world.sensors import RAY_GEOM_GROUPS

KEYS = ("proximity", "colour", "contact_repulsive", "contact_attractive")


def specs_for(world: str, system: str, drive: str, batch: int, iterations: int):
    return [RunSpec(world, system, drive, seed, seed % 3, iterations, {}) for seed in range(batch)]


class Tape:
    """A run_batch observer that keeps every iteration's observations and δ."""

    def __init__(self, iterations: int, batch: int):
        self.obs = np.zeros((iterations, 4, batch, 67))
        self.deltas = np.zeros((iterations, batch))

    def begin(self, specs, world_spec, brain) -> None:
        pass

    def iteration(self, n, sims, obs, deltas, brain, events) -> None:
        for i, key in enumerate(KEYS):
            self.obs[n, i] = obs[key]
        self.deltas[n] = deltas

    def end(self, results) -> None:
        pass


def time_loop(specs, **kwargs) -> float:
    """Seconds per iteration of run_batch, between its first and its last progress call."""
    stamps: list[tuple[int, float]] = []
    run_batch(specs, progress=lambda n: stamps.append((n, time.perf_counter())), **kwargs)
    (n0, t0), (n1, t1) = stamps[0], stamps[-1]
    return (t1 - t0) / (n1 - n0)


def time_floor(world: str, poses: np.ndarray, starts: list[int]) -> float:
    """Seconds per robot-iteration of kinematics + collision + 67-ray multiRay on ``poses``."""
    spec = load_world(world)
    sims = [Simulation(spec, start=s) for s in starts]
    model = sims[0].model
    index = sims[0].index
    a = index.qpos_adr
    base = np.exp(1j * np.radians(BEARINGS_DEG))
    jobs = []
    for b, sim in enumerate(sims):
        data = sim.data
        cutoff = sim.sensors.cutoff_m
        z = sim._sensor_z
        geom = np.zeros(67, dtype=np.int32)
        hit = np.zeros(67)
        for x_u, y_u, heading in poses[b]:
            qpos = np.array([x_u / 10, y_u / 10, 0, math.cos(heading / 2), 0, 0, 0])
            qpos[6] = math.sin(heading / 2)
            turned = base * complex(math.cos(heading), math.sin(heading))
            vec = np.zeros((67, 3))
            vec[:, 0], vec[:, 1] = turned.real, turned.imag
            point = np.array([x_u / 10, y_u / 10, z])
            jobs.append((data, data.qpos[a : a + 7], qpos, point, vec.reshape(-1), geom, hit))
    chassis = int(index.chassis_body)
    kinematics, collision, multi_ray = mujoco.mj_kinematics, mujoco.mj_collision, mujoco.mj_multiRay
    started = time.perf_counter()
    for data, qpos_view, qpos, point, vec, geom, hit in jobs:
        qpos_view[...] = qpos
        kinematics(model, data)
        collision(model, data)
        multi_ray(model, data, point, vec, RAY_GEOM_GROUPS, 1, chassis, geom, hit, None, 67, cutoff)
    return (time.perf_counter() - started) / len(jobs)


def time_brain(system: str, seeds: list[int], tape: Tape) -> float:
    """Seconds per iteration of Brain.step replayed on the tape's observations."""
    brain = make_brain(system=system, batch=len(seeds), seeds=seeds)
    steps = [{key: tape.obs[n, i] for i, key in enumerate(KEYS)} for n in range(len(tape.obs))]
    step = brain.step
    out = np.zeros_like(tape.deltas)
    started = time.perf_counter()
    for n, obs in enumerate(steps):
        out[n] = step(obs)
    elapsed = time.perf_counter() - started
    assert np.array_equal(out, tape.deltas), "the brain replay differs from the loop"
    return elapsed / len(steps)


def time_world(world: str, specs, tape: Tape) -> float:
    """Seconds per iteration of the world's part of the loop, replayed on the tape's δ."""
    spec = load_world(world)
    sims = [Simulation(spec, drive=s.drive, start=s.start) for s in specs]
    n_iter, batch = tape.deltas.shape
    commands = tape.deltas.tolist()
    seen = np.zeros((n_iter, 4, batch, 67))
    try:
        from antnav.world import WorldBatch  # this code's batched world, if it has one
    except ImportError:
        WorldBatch = None
    if WorldBatch is not None:
        world_batch = WorldBatch(sims)
        obs = world_batch.observation
        sense, act = world_batch.sense, world_batch.act
        started = time.perf_counter()
        for n, deltas in enumerate(commands):
            sense()
            seen[n] = obs  # (4, B, 67)
            act(deltas)
        elapsed = time.perf_counter() - started
    else:
        obs = {key: np.zeros((batch, 67)) for key in KEYS}
        rows = [{key: obs[key][b] for key in KEYS} for b in range(batch)]
        started = time.perf_counter()
        for n, deltas in enumerate(commands):
            for b, sim in enumerate(sims):
                sim.sense(out=rows[b])
            for i, key in enumerate(KEYS):
                seen[n, i] = obs[key]
            for b, sim in enumerate(sims):
                sim.act(deltas[b])
        elapsed = time.perf_counter() - started
    assert np.array_equal(seen, tape.obs), "the world replay differs from the loop"
    return elapsed / n_iter


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--world", default="empty")
    parser.add_argument("--system", default="system2")
    parser.add_argument("--batch", type=int, default=16)
    parser.add_argument("--iterations", type=int, default=2000)
    parser.add_argument("--dynamic-iterations", type=int, default=200)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    B, N = args.batch, args.iterations
    specs = specs_for(args.world, args.system, "kinematic", B, N)
    run_batch(specs_for(args.world, args.system, "kinematic", 1, 10))  # warm-up, caches

    tape = Tape(N, B)
    results = run_batch(specs, observer=tape)
    poses = np.stack([r.poses[:N] for r in results])  # the pose sensed at each iteration
    seeds = [s.seed for s in specs]
    loop, floor, world, brain = [], [], [], []
    for _ in range(args.repeat):
        loop.append(time_loop(specs) / B)
        floor.append(time_floor(args.world, poses, [s.start for s in specs]))
        world.append(time_world(args.world, specs, tape) / B)
        brain.append(time_brain(args.system, seeds, tape) / B)
    lp, fl, wo, br = (min(v) * 1e6 for v in (loop, floor, world, brain))
    book = lp - wo - br
    print(
        f"bench_closed_loop: {args.world}, {args.system}, kinematic, B = {B}, {N} iterations, "
        f"best of {args.repeat}; µs per robot-iteration"
    )
    print(f"  floor (kinematics + collision + 67-ray multiRay): {fl:6.2f}")
    print(f"  loop (run_batch iteration):                        {lp:6.2f}")
    print(f"  ratio loop / floor:                                {lp / fl:6.2f}   (goal <= 2)")
    print(
        f"  split: world {wo:.2f} ({wo / lp:.0%}), brain {br:.2f} ({br / lp:.0%}), "
        f"bookkeeping {book:.2f} ({book / lp:.0%})"
    )
    print(f"  world / floor {wo / fl:.2f}, brain / floor {br / fl:.2f}")

    dyn = specs_for(args.world, args.system, "dynamic", B, args.dynamic_iterations)
    threaded = "threads" in inspect.signature(run_batch).parameters
    variants = {"default": {}}
    if threaded:
        variants = {"threads=1": {"threads": 1}, "threads=2": {"threads": 2}}
    rates = {name: [] for name in variants}
    for _ in range(args.repeat):
        for name, kwargs in variants.items():
            rates[name].append(1.0 / (time_loop(dyn, **kwargs) / B))
    text = ", ".join(f"{name} {max(r):,.0f}" for name, r in rates.items())
    print(f"  dynamic, B = {B}, {args.dynamic_iterations} iterations: robot-iterations/s: {text}")


if __name__ == "__main__":
    main()
