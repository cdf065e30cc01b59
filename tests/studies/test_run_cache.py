"""The run cache: one key per distinct run, runs computed once, read back as computed."""

from __future__ import annotations

import pytest

from antnav.runs import RunSpec, run_batch
from antnav.runs.results import read_events, read_summary
from antnav.studies.pool import StudyWorkers
from antnav.studies.run_cache import RunCache, run_key


def spec(**changes):
    values = dict(
        world="empty", system="system1", drive="kinematic", seed=4, start=1, iterations=40
    )
    values.update(changes)
    return RunSpec(**values)


def test_keys():
    base = run_key(spec())
    assert run_key(spec()) == base
    for changed in (
        spec(seed=5),
        spec(start=2),
        spec(iterations=41),
        spec(system="system2"),
        spec(overrides={"eta_r": 0.5}),
        spec(world_config={"sensor_range": 7.0}),
    ):
        assert run_key(changed) != base
    # An override that repeats a default is the same run (the resolved config is keyed).
    assert run_key(spec(overrides={"eta_r": 0.8}, world_config={"sensor_range": 8.0})) == base


def test_runs_are_computed_once_and_read_back(tmp_path):
    cache = RunCache(tmp_path)
    specs = [spec(seed=s) for s in (1, 2, 3)]
    assert cache.ensure([*specs, specs[0]], batch_size=2, pool=StudyWorkers("local", 1)) == {}
    assert (cache.counts.computed, cache.counts.reused) == (3, 0)
    assert cache.ensure(specs, batch_size=2, pool=StudyWorkers("local", 1)) == {}
    assert (cache.counts.computed, cache.counts.reused) == (3, 3)
    assert cache.counts.robot_iterations == 3 * 40
    # What is read back is what the run gives alone.
    (alone,) = run_batch([specs[1]])
    saved = cache.path(run_key(specs[1]))
    summary = read_summary(saved)
    assert {k: summary[k] for k in alone.counts} == alone.counts
    assert list(read_events(saved / "events.csv").iteration) == [e.iteration for e in alone.events]


def test_link_is_relative(tmp_path):
    cache = RunCache(tmp_path / "study")
    key = run_key(spec())
    cache.ensure([spec()], batch_size=1, pool=StudyWorkers("local", 1))
    link = tmp_path / "study" / "trials" / "screen" / "0000" / "s" / "empty" / "system1" / "run_000"
    cache.link(key, link)
    cache.link(key, link)  # again: unchanged
    moved = tmp_path / "moved"
    (tmp_path / "study").rename(moved)
    assert read_summary(moved / link.relative_to(tmp_path / "study"))["seed"] == 4


@pytest.mark.slow
def test_a_kept_pool_gives_the_serial_results(tmp_path):
    """Two calls on one pool of two worker processes: the runs are those of one process."""
    serial, pooled = RunCache(tmp_path / "serial"), RunCache(tmp_path / "pooled")
    first = [spec(seed=s) for s in (1, 2, 3)]
    second = [spec(seed=s, overrides={"eta_r": 0.3}) for s in (1, 2)]
    serial.ensure(first + second, batch_size=2, pool=StudyWorkers("local", 1))
    with StudyWorkers("local", 2) as pool:
        assert pooled.ensure(first, batch_size=2, pool=pool) == {}
        assert pooled.ensure(second, batch_size=2, pool=pool) == {}
    assert pooled.counts.computed == 5
    for one in first + second:
        key = run_key(one)
        a = (serial.path(key) / "events.csv").read_bytes()
        b = (pooled.path(key) / "events.csv").read_bytes()
        assert a == b


@pytest.mark.slow
def test_runs_of_several_trials_are_packed_and_saved_as_computed_alone(tmp_path):
    """Trials of one wave (other constants, sensor range, arena side) share batches of up
    to batch_size; each saved run is the run computed alone (issue 23)."""
    trials = [
        ({"eta_r": 0.5 + k / 10, "delta_t": 1 + k}, {"sensor_range": 6 + k}, {"arena_side": 38 + k})
        for k in range(3)
    ]  # fmt: skip
    specs = [
        spec(system="system2", seed=s, start=s % 3, iterations=300, overrides=o,
             world_config=w, world_params=p)
        for o, w, p in trials
        for s in (1, 2)
    ]  # fmt: skip
    sizes = []

    class Counting(StudyWorkers):
        def run(self, tasks, on_progress):
            sizes.extend(len(task.specs) for task in tasks)
            yield from super().run(tasks, on_progress)

    packed, alone = RunCache(tmp_path / "packed"), RunCache(tmp_path / "alone")
    assert packed.ensure(specs, batch_size=16, pool=Counting("local", 1)) == {}
    assert sizes == [6]  # one batch for the three trials' runs
    assert alone.ensure(specs, batch_size=1, pool=StudyWorkers("local", 1)) == {}
    for one in specs:
        key = run_key(one)
        for name in ("events.csv", "trajectory.npz"):
            a = (packed.path(key) / name).read_bytes()
            assert a == (alone.path(key) / name).read_bytes(), (one, name)
        assert read_summary(packed.path(key))["batch_size"] == 6
