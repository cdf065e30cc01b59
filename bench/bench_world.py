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

    python bench/bench_world.py                  # 20 000 iterations, 3 repeats, all worlds
    python bench/bench_world.py --iterations 5000 --repeat 5 --world risky
"""

from __future__ import annotations

import argparse
import functools
import math
import os
import time

import mujoco
import numpy as np

from antnav.world import BEARINGS_DEG, Simulation, load_world
from antnav.world.assembly import assemble, compile_model
from antnav.world.robot import SENSOR_SITE


def pin_to_one_core() -> str:
    """Run on a single CPU (MuJoCo is single-threaded here anyway); returns which."""
    if hasattr(os, "sched_setaffinity"):
        cpu = min(os.sched_getaffinity(0))
        os.sched_setaffinity(0, {cpu})
        return f"cpu {cpu}"
    return "unpinned"


def rangefinder_model(spec) -> tuple[mujoco.MjModel, mujoco.MjData]:
    """The world with the robot, plus 67 rangefinders on the rim at the sensor bearings."""
    arena, robot = assemble(spec.path, "kinematic")
    r = robot.radius_m
    z = robot.mjcf_model.find("site", SENSOR_SITE).pos[2]
    for i, bearing in enumerate(np.radians(BEARINGS_DEG)):
        c, s = math.cos(bearing), math.sin(bearing)
        site = robot.chassis.add(
            "site", name=f"rim_{i}", pos=[r * c, r * s, z], zaxis=[c, s, 0.0], size=[0.002]
        )
        robot.mjcf_model.sensor.add("rangefinder", name=f"range_{i}", site=site, cutoff=0.8)
    model = compile_model(arena, spec.path)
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


if __name__ == "__main__":
    main()
