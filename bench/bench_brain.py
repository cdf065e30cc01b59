"""Brain step cost per robot-iteration, System 2, on one core.

Prints µs per robot-iteration at B = 1 and B = 32 against the project's targets (60 µs and
8 µs), with two baselines measured in the same run: the same 32 robots stepped as 32
single-run brains (what batching saves) and the cost of one trivial numpy call (the unit
that dominates at B = 1). Timings are CPU time of this process (others' load on a shared
machine inflates wall time), best of many short repeats.

    python bench/bench_brain.py [--repeats N]
"""

from __future__ import annotations

import os

# One core, one BLAS thread: the figures are per core. Set before numpy loads BLAS.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import platform  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from antnav.brain import make_brain  # noqa: E402

WALL, TARGET = 0.2 + 0.8 * (2 / 3), 0.2 + 0.8 * (1 / 6)
# Contact onsets per robot-iteration: the paper's highest rate (Table II, System 1: 445
# collisions + 317 captures in 150 000 iterations, 0.5 %).
CONTACT_RATE = 0.005


def observations(batch: int, count: int, seed: int = 0) -> list[dict[str, np.ndarray]]:
    """Synthetic input: 35 % of positions see something (a real run in the empty world sees
    42 %), 80 % of it wall-coloured; repulsive contacts at CONTACT_RATE per robot."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(count):
        seen = rng.random((batch, 67)) < 0.35
        obs = {
            "proximity": rng.random((batch, 67)) * seen,
            "colour": np.where(rng.random((batch, 67)) < 0.8, WALL, TARGET) * seen,
            "contact_repulsive": np.zeros((batch, 67)),
            "contact_attractive": np.zeros((batch, 67)),
        }
        touch = rng.random(batch) < CONTACT_RATE
        obs["contact_repulsive"][touch, 30:33] = 1.0
        obs["proximity"][touch, 30:33] = 1.0
        out.append(obs)
    return out


def cost(step, feeds, repeats: int, per: int) -> float:
    """Best CPU µs per call of step(feed) over ``repeats`` passes through ``feeds``, / per."""
    for feed in feeds:  # warm up
        step(feed)
    best = float("inf")
    for _ in range(repeats):
        t0 = time.process_time()
        for feed in feeds:
            step(feed)
        best = min(best, (time.process_time() - t0) / len(feeds))
    return best * 1e6 / per


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=40, help="passes over 50 inputs")
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[-1]})

    r = args.repeats
    obs1 = observations(1, 50)
    obs32 = observations(32, 50)
    b1 = cost(make_brain("system2", batch=1).step, obs1, r, 1)
    b32 = cost(make_brain("system2", batch=32, seeds=list(range(32))).step, obs32, r // 2, 32)

    singles = [make_brain("system2", seeds=[s]) for s in range(32)]
    split = [[{k: v[i] for k, v in o.items()} for i in range(32)] for o in obs32]

    def step_singles(per_run):
        for brain, o in zip(singles, per_run, strict=True):
            brain.step(o)

    s32 = cost(step_singles, split, max(2, r // 8), 32)
    a, b = np.zeros(22), np.ones(22)
    call = cost(lambda _: np.add(a, b), range(1000), r, 1)
    sys0 = cost(make_brain("system0", batch=1).step, obs1, r, 1)
    sys1 = cost(make_brain("system1", batch=1).step, obs1, r, 1)

    print(f"antnav brain bench: numpy {np.__version__}, Python {platform.python_version()}, "
          f"{platform.machine()}, one core, CPU time")  # fmt: skip
    print(f"  system2  B=1   {b1:7.1f} µs per robot-iteration   (target <= 60)  "
          f"{'OK' if b1 <= 60 else 'OVER'}")  # fmt: skip
    print(f"  system2  B=32  {b32:7.2f} µs per robot-iteration   (target <= 8)   "
          f"{'OK' if b32 <= 8 else 'OVER'}")  # fmt: skip
    print(f"  baseline: 32 single-run brains {s32:7.1f} µs per robot-iteration; "
          f"batching gains x{s32 / b32:.1f}")  # fmt: skip
    print(f"  baseline: one numpy call (add, 22 floats) {call:5.2f} µs; "
          f"B=1 step = {b1 / call:.0f} such calls")  # fmt: skip
    print(f"  system0 B=1 {sys0:6.1f} µs, system1 B=1 {sys1:6.1f} µs (x{sys0 / b1:.2f}, "
          f"x{sys1 / b1:.2f} of system2)")  # fmt: skip


if __name__ == "__main__":
    main()
