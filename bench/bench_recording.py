"""Cost of recording a run: wall time without recording, with --record, with --record-every 10.

The same run (world, system, seed) is stepped by ``run_batch`` in each configuration in
one process. One round runs every configuration once, back to back, in an order that
alternates between rounds (so slow drift of the machine's load falls on all of them); the
overhead of a configuration is its time divided by the unrecorded run's time *of the same
round*, and the figure reported is the median of those paired ratios over ``--repeat``
rounds (with their range), which a busy shared machine disturbs much less than a ratio of
single times. Each time includes the Recorder's begin and end (the final flush and closing
the file). Prints wall and CPU time (medians), the paired ratios, the file sizes, the
number of rounds whose CPU ratio is within the goal (<= 1.3; "reliably" means every round),
and a check that each file holds one sample per recorded iteration and ends at the run's
collision count. Two reference lines time observers
that only read the brain and the pose: with ``brain.write_row`` (what the Recorder does,
the part of the cost that is not the recording layer's) and with a full
``brain.snapshot()`` every iteration (what it did before). Files go to logs/bench-recording/.

    python bench/bench_recording.py                 # 20 000 iterations, empty world, 7 rounds
    python bench/bench_recording.py --iterations 5000 --repeat 9
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from antnav.brain import ROW_BARS, ROW_SCALARS
from antnav.recording import Recorder
from antnav.recording import entities as ent
from antnav.recording.readback import read_recording
from antnav.runs import RunSpec, run_batch

GOAL = 1.3  # issue 13: full-rate recording at most 1.3x the unrecorded run, reliably
ROWS_ONLY, SNAPSHOT_ONLY = 0, -1  # not recordings: observers that only read the brain
CONFIGS = (
    ("no recording", None),
    ("--record", 1),
    ("--record-every 10", 10),
    ("brain rows only (ref.)", ROWS_ONLY),
    ("snapshot only (ref.)", SNAPSHOT_ONLY),
)


class BrainReadsOnly:
    """The part of a recording's cost that is the brain's and the world's: the brain's
    values (by ``write_row``, or by a full snapshot) and the pose at every iteration."""

    def __init__(self, snapshot: bool) -> None:
        self.snapshot = snapshot
        self.scalars, self.bars = np.empty(len(ROW_SCALARS)), np.empty((len(ROW_BARS), 22))

    def begin(self, specs, world_spec, brain):
        pass

    def iteration(self, n, sims, obs, deltas, brain, events):
        if self.snapshot:
            brain.snapshot()
        else:
            brain.write_row(0, self.scalars, self.bars)
        sims[0].pose  # noqa: B018 (a property: its cost is the point)

    def end(self, results):
        pass


def timed_run(spec: RunSpec, every: int | None, path: Path) -> tuple[float, float, object]:
    """Wall and CPU seconds of one run (recorded every ``every`` iterations, or not), its result.

    CPU time is the process's (all threads: rerun writes from its own), which other
    programs on the machine disturb less than the wall time.
    """
    recorder = None
    if every in (ROWS_ONLY, SNAPSHOT_ONLY):
        recorder = BrainReadsOnly(snapshot=every == SNAPSHOT_ONLY)
    elif every is not None:
        recorder = Recorder(path=path, every=every, recording_name=f"bench every {every}")
        recorder.check()
    started, cpu = time.perf_counter(), time.process_time()
    (result,) = run_batch([spec], observer=recorder)
    return time.perf_counter() - started, time.process_time() - cpu, result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--iterations", type=int, default=20_000)
    parser.add_argument("--world", default="empty")
    parser.add_argument("--system", default="system2")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--repeat", type=int, default=7, help="paired rounds (median is kept)")
    parser.add_argument("--out", default="logs/bench-recording", help="where the files go")
    args = parser.parse_args()

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    spec = RunSpec(args.world, args.system, "kinematic", args.seed, 0, args.iterations, {})
    print(
        f"bench_recording: {args.system} in {args.world}, seed {args.seed}, "
        f"{args.iterations} iterations, {args.repeat} paired round(s)"
    )
    walls: dict[str, list[float]] = {label: [] for label, _ in CONFIGS}
    cpus: dict[str, list[float]] = {label: [] for label, _ in CONFIGS}
    results = {}
    for round_ in range(args.repeat):
        order = CONFIGS if round_ % 2 == 0 else CONFIGS[::-1]
        for label, every in order:
            path = out / f"every{every}.rrd"
            wall, cpu, result = timed_run(spec, every, path)
            walls[label].append(wall)
            cpus[label].append(cpu)
            results[label] = result
    base_walls = np.array(walls["no recording"])
    base_cpus = np.array(cpus["no recording"])
    print(
        f"{'configuration':<24} {'wall s':>8} {'ratio':>7} {'range':>13} "
        f"{'cpu s':>7} {'ratio':>7} {'range':>13} {'<=1.3':>6} {'file':>9}  check"
    )
    for label, every in CONFIGS:
        ratios = np.array(walls[label]) / base_walls  # paired: the same round's baseline
        cpu_ratios = np.array(cpus[label]) / base_cpus
        size, check = "-", ""
        if every is not None and every > 0:
            path = out / f"every{every}.rrd"
            size = f"{path.stat().st_size / 1e6:.1f} MB"
            back = read_recording(path, components={"Scalars:scalars"})
            samples = len(back[ent.ROBOT].times)
            expected = -(-args.iterations // every)
            collisions = back[ent.EVENT_COUNTS].scalars(0)[-1]
            reported = results[label].counts["collisions"]
            check = (
                f"{samples} samples (expected {expected}), cumulative collisions "
                f"{collisions:.0f} (run: {reported})"
            )
        print(
            f"{label:<24} {np.median(walls[label]):8.2f} {np.median(ratios):7.3f} "
            f"{f'{ratios.min():.2f}-{ratios.max():.2f}':>13} "
            f"{np.median(cpus[label]):7.2f} {np.median(cpu_ratios):7.3f} "
            f"{f'{cpu_ratios.min():.2f}-{cpu_ratios.max():.2f}':>13} "
            f"{f'{int((cpu_ratios <= GOAL).sum())}/{len(cpu_ratios)}':>6} {size:>9}  {check}"
        )
    spread = {k: f"{min(v):.2f}-{max(v):.2f}" for k, v in walls.items()}
    print(f"wall time range over the rounds: {spread}")
    same = {label: r.counts for label, r in results.items()}
    if len({str(c) for c in same.values()}) != 1:
        raise SystemExit(f"recording changed the run's counts: {same}")
    print(f"counts identical in all configurations: {same['no recording']}")
    print(f"recordings kept in {out}/ (antnav view {out}/every1.rrd)")


if __name__ == "__main__":
    main()
