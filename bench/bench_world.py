"""Speed of the world step against bare MuJoCo, measured in one run on one core.

For each world it times, in turn and ``--repeat`` times (the best of them is kept, since other
programs on a shared machine only ever slow a run down):

- the kinematic world step: ``sim.sense()`` + ``sim.act(δ)`` (sense, events, act; no brain),
  with pre-drawn random commands δ ∈ [−15°, 15°];
- the baseline: bare ``mujoco.mj_forward`` on the same world and robot model with 67
  rangefinder sensors on the rim at the 67 bearings (what a plain MuJoCo sensor model costs);
- the dynamic world step, and its ratio to the same baseline;
- the two MuJoCo calls the kinematic step is built on (``mj_multiRay`` for 67 rays,
  ``mj_collision``), for the record.

Prints iterations per second and the ratio step time / mj_forward time. The project's
targets: kinematic ≥ 30 000 it/s and ≤ 2.5× the bare mj_forward time.

Then, per world and drive, the dm-control Task's step (``env.step``: composer, the fast path's
sense and act, and the MJCF's sensors read from ``physics.data.sensordata``: rangefinders, and
in the dynamic drive the touch sensors after an ``mj_forward``) against the fast path's step
(``sim.sense()`` + ``sim.act(δ)``) on the same commands: the ratio Task / fast path, and the
cost of the sensordata part alone (``compute_sensors``) per step.

    python bench/bench_world.py                  # 20 000 iterations, 3 repeats, all worlds
    python bench/bench_world.py --iterations 5000 --repeat 5 --world risky
    python bench/bench_world.py --task-iterations 1000   # the Task table with fewer steps
"""

from __future__ import annotations

import argparse
import functools
import math
import os
import time

import mujoco
import numpy as np

import antnav
from antnav.world import Simulation, load_world
from antnav.world.assembly import assemble, compile_model
from antnav.world.mjcf_sensors import compute_sensors


def pin_to_one_core() -> str:
    """Run on a single CPU (MuJoCo is single-threaded here anyway); returns which."""
    if hasattr(os, "sched_setaffinity"):
        cpu = min(os.sched_getaffinity(0))
        os.sched_setaffinity(0, {cpu})
        return f"cpu {cpu}"
    return "unpinned"


def rangefinder_model(spec) -> tuple[mujoco.MjModel, mujoco.MjData]:
    """The world with the robot and its 67 rim rangefinders (robot.xml), the touch sensors
    left out: what a plain MuJoCo model of the distance sensors costs."""
    arena, robot = assemble(spec.source, "kinematic")
    for sensor in list(robot.mjcf_model.find_all("sensor")):
        if sensor.tag == "touch":
            sensor.remove()
    model = compile_model(arena, spec.source)
    data = mujoco.MjData(model)
    x, y, heading = spec.starts[0]
    data.qpos[:7] = [x / 10, y / 10, 0.0, math.cos(math.radians(heading) / 2), 0, 0, 0]
    data.qpos[6] = math.sin(math.radians(heading) / 2)
    mujoco.mj_forward(model, data)
    assert model.nsensor == 67 and model.nsensordata == 67
    return model, data


def time_world_step(spec, drive: str, commands: list[float]) -> float:
    """Seconds for len(commands) iterations of sense + act on a fresh Simulation."""
    sim = Simulation(spec, drive=drive, start=0)
    sense, act = sim.sense, sim.act
    started = time.perf_counter()
    for delta in commands:
        sense()
        act(delta)
    return time.perf_counter() - started


def time_task_step(spec, drive: str, commands: list[float]) -> tuple[float, float]:
    """Seconds for len(commands) Task steps, and for the sensordata part of as many senses."""
    env = antnav.make_env(spec, drive=drive, iterations=len(commands) + 1)
    env.reset()
    step = env.step
    started = time.perf_counter()
    for delta in commands:
        step([delta])
    elapsed = time.perf_counter() - started
    sim = env.task.sim
    forces = drive == "dynamic"
    started = time.perf_counter()
    for _ in commands:
        compute_sensors(sim.model, sim.data, forces=False)
        if forces:
            compute_sensors(sim.model, sim.data, forces=True)
    return elapsed, time.perf_counter() - started


def task_table(names, commands: list[float], repeat: int) -> None:
    """The Task's step against the fast path's, per world and drive (best of ``repeat``)."""
    n = len(commands)
    print(f"\nTask (dm-control, MJCF sensordata) vs fast path: {n} iterations, best of {repeat}")
    print(
        f"{'world':8} {'drive':9} {'fast it/s':>10} {'Task it/s':>10} {'Task/fast':>10} "
        f"{'sensordata µs':>14}"
    )
    for name in names:
        spec = load_world(name)
        for drive in ("kinematic", "dynamic"):
            fast, task, sensordata = [], [], []
            for _ in range(repeat):
                fast.append(time_world_step(spec, drive, commands))
                task_s, sensordata_s = time_task_step(spec, drive, commands)
                task.append(task_s)
                sensordata.append(sensordata_s)
            f, k = min(fast) / n, min(task) / n
            print(
                f"{name:8} {drive:9} {1 / f:10,.0f} {1 / k:10,.0f} {k / f:10.2f} "
                f"{min(sensordata) / n * 1e6:14.1f}"
            )
    print(
        "Task/fast = Task step time / fast path step time, measured in this run; sensordata µs "
        "is compute_sensors per step (mj_sensorPos; dynamic: + mj_forward for the touch sensors)."
    )


def time_calls(function, n: int) -> float:
    started = time.perf_counter()
    for _ in range(n):
        function()
    return time.perf_counter() - started


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--iterations", type=int, default=20_000)
    parser.add_argument("--dynamic-iterations", type=int, default=2_000)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--task-iterations", type=int, default=1_000)
    parser.add_argument("--world", action="append", help="world name (default: all three)")
    args = parser.parse_args()
    where = pin_to_one_core()
    n, nd = args.iterations, args.dynamic_iterations
    rng = np.random.default_rng(0)
    commands = rng.uniform(-15.0, 15.0, n).tolist()
    print(f"bench_world: {n} kinematic / {nd} dynamic iterations, best of {args.repeat}, {where}")
    header = (
        f"{'world':8} {'kinematic it/s':>15} {'mj_forward+67rf it/s':>21} {'ratio':>6} "
        f"{'dynamic it/s':>13} {'dyn ratio':>10} {'multiRay µs':>12} {'collision µs':>13}"
    )
    print(header)
    for name in args.world or ["empty", "risky", "rich"]:
        spec = load_world(name)
        model, data = rangefinder_model(spec)
        sim = Simulation(spec, start=0)
        sim.sense()
        sensors = sim.sensors
        x, y, _ = sim.pose
        z = sim.data.site_xpos[sim.index.sensor_site, 2]
        kinematic, forward, dynamic, rays, collision = [], [], [], [], []
        for _ in range(args.repeat):
            kinematic.append(time_world_step(spec, "kinematic", commands))
            forward.append(time_calls(functools.partial(mujoco.mj_forward, model, data), n))
            dynamic.append(time_world_step(spec, "dynamic", commands[:nd]))
            cast = functools.partial(sensors.cast, x / 10, y / 10, z)
            rays.append(time_calls(cast, n))
            collide = functools.partial(mujoco.mj_collision, sim.model, sim.data)
            collision.append(time_calls(collide, n))
        k, f, dyn = min(kinematic) / n, min(forward) / n, min(dynamic) / nd
        print(
            f"{name:8} {1 / k:15,.0f} {1 / f:21,.0f} {k / f:6.2f} {1 / dyn:13,.0f} "
            f"{dyn / f:10.1f} {min(rays) / n * 1e6:12.1f} {min(collision) / n * 1e6:13.1f}"
        )
    print(
        "ratio = world step time / bare mj_forward time (67 rangefinders); target: "
        "kinematic >= 30,000 it/s and ratio <= 2.5. 'multiRay µs' is the 67-ray cast "
        "(mj_multiRay and the point written; the rays pointed already)."
    )
    names = args.world or ["empty", "risky", "rich"]
    task_table(names, commands[: args.task_iterations], args.repeat)


if __name__ == "__main__":
    main()
