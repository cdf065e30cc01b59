"""A study's batches at a suite's speed: packed lockstep batches, in one process (issue 23).

Robot-iterations per CPU-second (``time.process_time`` of this process, one thread) of

- **(a) suite**: one lockstep batch of 16 runs of one configuration (B = 16);
- **(b) unpacked**: 32 runs of 8 configurations (brain constants, sensor range and arena
  side differ; 4 runs each), scheduled as the study engine did before issue 23: one batch
  per configuration, 8 batches of 4;
- **(c) packed**: the same 32 runs in 2 batches of 16 (``plan_batches`` today),

System 2, kinematic drive, ``--iterations`` (2 000) per run, in the risky world at the
calibrated values of tasks/studies/table2_search.toml (``--world empty`` for Table I's).
Each figure is the best of ``--repeat`` (3) interleaved repeats; the set-up of a batch (world
compilation, weights) counts, as it does in a study. It prints ``packed/suite R`` and
``packed/unpacked R`` (the issue's goals: >= 0.9 and >= 1.3), then the per-robot-iteration
split of (a) and (c) into world (``WorldBatch.sense`` / ``.act``), brain (``Brain.step``) and
bookkeeping (the rest: set-up, poses, events, the loop), timed in one more run by wrappers,
and the peak RSS of the process. It also checks, for the record, that (b) and (c) gave the
same events and poses run for run. Not a test: nothing is asserted.

    python bench/bench_study.py [--iterations 2000] [--repeat 3] [--world risky]
"""

from __future__ import annotations

import argparse
import resource
import time

import numpy as np

from antnav.runs.batch import run_batch
from antnav.runs.spec import RunSpec

#: tasks/studies/table2_search.toml's calibrated values (study 1's best).
BASE_OVERRIDES = {
    "eta_r": 0.8544887141672732,
    "rr_weight_max": 7.586034645911953,
    "beta_a": 0.6891113878469811,
    "actuator_width": 1.555293717394088,
    "actuator_threshold": 0.016156689262255164,
}
BASE_WORLD = {"sensor_range": 17.841674820921305}


def configurations(n: int = 8) -> list[tuple[dict, dict, dict]]:
    """``n`` (overrides, world config, world params) that differ in brain constants (δ_T,
    ψ̄, ν̄, α, η_R, λ(0), G's σ), sensor range and arena side, as a study's trials do."""
    rng = np.random.default_rng(23)
    out = []
    for _ in range(n):
        overrides = dict(BASE_OVERRIDES)
        overrides.update(
            delta_t=int(rng.integers(1, 40)),
            psi_bar=int(rng.integers(0, 10)),
            nu_bar=int(rng.integers(10, 22)),
            alpha=float(rng.uniform(1.0, 1.6)),
            eta_r=float(rng.uniform(0.6, 1.0)),
            lambda0=float(rng.uniform(1500.0, 3000.0)),
            actuator_width=float(rng.uniform(1.3, 2.2)),
        )
        world = {"sensor_range": float(rng.uniform(6.0, 18.0))}
        params = {"arena_side": float(rng.uniform(40.0, 56.0))}
        out.append((overrides, world, params))
    return out


def suite_specs(world: str, iterations: int, batch: int = 16) -> list[RunSpec]:
    return [
        RunSpec(
            world, "system2", "kinematic", 5000 + s, s % 3, iterations, BASE_OVERRIDES, BASE_WORLD
        )
        for s in range(batch)
    ]


def study_specs(world: str, iterations: int) -> list[list[RunSpec]]:
    """8 configurations of 4 runs: one list per configuration."""
    groups = []
    for k, (overrides, config, params) in enumerate(configurations()):
        if world != "risky":
            params = {"arena_side": params["arena_side"]}
        groups.append(
            [
                RunSpec(
                    world,
                    "system2",
                    "kinematic",
                    100 * k + i,
                    i % 3,
                    iterations,
                    overrides,
                    config,
                    params,
                )
                for i in range(4)
            ]
        )
    return groups


def cpu_of(batches: list[list[RunSpec]]) -> tuple[float, list]:
    """CPU seconds of running ``batches`` one after another, and their results."""
    started = time.process_time()
    results = [run_batch(batch) for batch in batches]
    return time.process_time() - started, results


class Split:
    """CPU time inside the world's and the brain's calls of run_batch, by wrappers."""

    def __init__(self):
        from antnav.brain.brain import Brain
        from antnav.world.lockstep import WorldBatch

        self.world = self.brain = 0.0
        self._patched = []
        for owner, name, slot in (
            (WorldBatch, "sense", "world"),
            (WorldBatch, "act", "world"),
            (Brain, "step", "brain"),
        ):
            self._wrap(owner, name, slot)

    def _wrap(self, owner, name, slot):
        original = getattr(owner, name)
        split = self

        def timed(*args, **kwargs):
            t = time.process_time()
            try:
                return original(*args, **kwargs)
            finally:
                setattr(split, slot, getattr(split, slot) + time.process_time() - t)

        setattr(owner, name, timed)
        self._patched.append((owner, name, original))

    def restore(self):
        for owner, name, original in self._patched:
            setattr(owner, name, original)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--iterations", type=int, default=2000)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--world", default="risky", choices=("risky", "empty"))
    args = parser.parse_args()
    n = args.iterations
    suite = [suite_specs(args.world, n)]
    groups = study_specs(args.world, n)
    every = [spec for group in groups for spec in group]
    unpacked = groups  # 8 batches of 4, as the engine scheduled them before
    from antnav.runs.suite import PlannedRun, plan_batches

    planned = [
        PlannedRun(spec=s, world_label=s.world, index=i, relpath=str(i))
        for i, s in enumerate(every)
    ]
    packed = [[run.spec for run in batch] for batch in plan_batches(planned, 16, 1)]
    print(
        f"world {args.world}, System 2, kinematic, {n} iterations per run; "
        f"(a) {len(suite)} batch of {len(suite[0])}; (b) {len(unpacked)} batches of "
        f"{sorted({len(b) for b in unpacked})}; (c) {len(packed)} batches of "
        f"{sorted({len(b) for b in packed})}"
    )
    run_batch(suite_specs(args.world, 50, 2))  # imports, first compilation

    best = {"suite": 0.0, "unpacked": 0.0, "packed": 0.0}
    kept = {}
    for r in range(args.repeat):
        for name, batches in (("suite", suite), ("unpacked", unpacked), ("packed", packed)):
            cpu, results = cpu_of(batches)
            robot_iterations = sum(len(b) for b in batches) * n
            rate = robot_iterations / cpu
            best[name] = max(best[name], rate)
            kept[name] = results
            print(f"  repeat {r + 1} {name:9s} {rate:9.0f} robot-iterations per CPU-second")
    for name, rate in best.items():
        print(f"{name:9s} {rate:9.0f} robot-iterations per CPU-second ({1e6 / rate:.1f} µs each)")
    print(f"packed/suite {best['packed'] / best['suite']:.3f}")
    print(f"packed/unpacked {best['packed'] / best['unpacked']:.3f}")

    # Same bytes: each run's events and poses, unpacked and packed.
    by_spec = {}
    for results in kept["unpacked"]:
        for result in results:
            by_spec[result.spec] = result
    same = all(
        result.events == by_spec[result.spec].events
        and np.array_equal(result.poses, by_spec[result.spec].poses, equal_nan=True)
        for results in kept["packed"]
        for result in results
    )
    print(f"packed runs equal to unpacked runs (events, poses): {same}")

    for name, batches in (("suite", suite), ("packed", packed)):
        split = Split()
        try:
            cpu, _ = cpu_of(batches)
        finally:
            split.restore()
        count = sum(len(b) for b in batches) * n
        rest = cpu - split.world - split.brain
        print(
            f"split {name:7s} per robot-iteration: world {1e6 * split.world / count:.2f} µs, "
            f"brain {1e6 * split.brain / count:.2f} µs, bookkeeping {1e6 * rest / count:.2f} µs "
            f"(total {1e6 * cpu / count:.2f} µs, with the wrappers)"
        )
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    print(f"peak RSS {peak:.0f} MB")


if __name__ == "__main__":
    main()
