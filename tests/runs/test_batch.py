"""Lockstep batches against the real world and brain: a run's result does not depend on
the batch it is in, and the events and poses a batch reports are the world's."""

from __future__ import annotations

import math

import numpy as np
import pytest

import antnav.world
from antnav.runs import RunSpec, run_batch
from antnav.world import load_world

#: Long enough for collisions, captures and, with λ(0) lowered to 100 quiet iterations,
#: monotony events in every run; and for runs 0 and 1 (same start, seeds 0 and 3) to part
#: (System 2's runs of the empty world do at iteration 954), so a mix-up shows.
N = 1200
LAMBDA0 = 100.0


def spec(seed, start, system="system2", iterations=N, **overrides):
    return RunSpec("empty", system, "kinematic", seed, start, iterations, overrides)


@pytest.fixture(scope="module")
def batch():
    specs = [spec(0, 0, lambda0=LAMBDA0), spec(3, 0, lambda0=LAMBDA0), spec(7, 2, lambda0=LAMBDA0)]
    return specs, run_batch(specs)


def test_the_batch_holds_every_kind_of_event_and_runs_that_differ(batch):
    # The comparisons below are only worth something if the runs have events of every kind
    # and cannot be mistaken for one another.
    _, results = batch
    for result in results:
        assert result.counts["collisions"] >= 3 and result.counts["monotonies"] >= 1
    assert sum(r.counts["captures"] for r in results) >= 3
    assert not np.array_equal(results[0].poses, results[1].poses)
    assert results[0].events != results[1].events


def same_run(a, b):
    assert a.events == b.events
    np.testing.assert_array_equal(a.poses, b.poses)
    assert a.counts == b.counts


def test_lockstep_equals_one_at_a_time(batch):
    specs, results = batch
    for s, result in zip(specs, results, strict=True):
        (alone,) = run_batch([s])
        same_run(result, alone)


def test_batch_order_does_not_matter(batch):
    specs, results = batch
    reversed_results = run_batch(specs[::-1])
    for result, other in zip(results, reversed_results[::-1], strict=True):
        same_run(result, other)


def test_poses_start_at_the_worlds_start_pose_and_move_at_constant_speed(batch):
    specs, results = batch
    starts = load_world("empty").starts
    for s, result in zip(specs, results, strict=True):
        x, y, heading = starts[s.start]
        assert result.poses.shape == (N + 1, 3)
        np.testing.assert_allclose(result.poses[0], [x, y, math.radians(heading)], atol=1e-9)
        steps = np.hypot(*np.diff(result.poses[:, :2], axis=0).T)
        # v = 0.28 u per iteration (MODEL P), shorter only when stopped short of a wall (R6)
        assert np.all(steps <= 0.28 + 1e-6) and np.median(steps) == pytest.approx(0.28, abs=1e-6)


def test_counts_are_the_events_by_kind(batch):
    _, results = batch
    for result in results:
        kinds = [e.kind for e in result.events]
        assert result.counts == {
            "collisions": kinds.count("collision"),
            "captures": kinds.count("capture"),
            "monotonies": kinds.count("monotony"),
        }
        iterations = [e.iteration for e in result.events]
        assert iterations == sorted(iterations) and all(0 <= n < N for n in iterations)
        assert result.error is None and result.batch_size == 3
        assert result.config["brain"]["proud_neurons"] is True  # system2's full config is kept
        assert result.config["brain"]["lambda0"] == LAMBDA0
        assert result.config["world"]["speed"] == 0.28


def test_monotony_events_are_reported_at_the_robots_pose():
    # λ(0) = 40 quiet iterations: a monotony event must fire within the first 40 + 1
    # iterations unless a contact onset comes first (MODEL P §6).
    (result,) = run_batch([spec(3, 0, iterations=300, lambda0=40.0)])
    monotony = [e for e in result.events if e.kind == "monotony"]
    assert monotony, "λ(0) = 40 over 300 iterations must give a monotony event"
    for event in monotony:
        np.testing.assert_array_equal([event.x, event.y], result.poses[event.iteration, :2])
        assert event.object == ""
    first_onset = min(
        (e.iteration for e in result.events if e.kind != "monotony"), default=math.inf
    )
    assert monotony[0].iteration <= max(40, first_onset + 40)


def test_system0_never_has_a_monotony_event():
    (result,) = run_batch([spec(3, 0, system="system0", iterations=300, lambda0=40.0)])
    assert result.counts["monotonies"] == 0


class CountingObserver:
    def __init__(self):
        self.begun = self.ended = 0
        self.iterations = []
        self.events = None

    def begin(self, specs, world_spec, brain):
        self.begun += 1
        self.events = [[] for _ in specs]
        assert world_spec.name == "empty"

    def iteration(self, n, sims, obs, deltas, brain, events):
        self.iterations.append(n)
        assert obs["proximity"].shape == (len(sims), 67) and deltas.shape == (len(sims),)
        for b, new in enumerate(events):
            self.events[b].extend(new)

    def end(self, results):
        self.ended += 1


def test_observer_sees_every_iteration_and_every_event(batch):
    specs, results = batch
    observer = CountingObserver()
    observed = run_batch(specs[:2], observer=observer)
    assert observer.begun == observer.ended == 1
    assert observer.iterations == list(range(N))
    assert observer.events == [r.events for r in observed]
    for a, b in zip(observed, results[:2], strict=True):
        same_run(a, b)  # observing changes nothing


def test_a_failing_run_ends_alone(batch, monkeypatch):
    specs, results = batch
    real = antnav.world.Simulation

    class Failing(real):
        def act(self, delta):
            if self._failing and self.iteration == 50:
                raise RuntimeError("motor on fire")
            super().act(delta)

    def build(world_spec, drive, start, config, seed=None):
        sim = Failing(world_spec, drive=drive, start=start, config=config, seed=seed)
        sim._failing = start == 2
        return sim

    monkeypatch.setattr(antnav.world, "Simulation", build)
    out = run_batch(specs)
    assert "motor on fire" in out[2].error and "iteration 50" in out[2].error
    same_run(out[0], results[0])
    same_run(out[1], results[1])


def test_specs_of_a_batch_must_match():
    with pytest.raises(ValueError, match="differs from spec 0"):
        run_batch([spec(1, 0), spec(2, 0, system="system1")])
    with pytest.raises(ValueError, match="differs from spec 0"):  # a reading (R21)
        run_batch([spec(1, 0), spec(2, 0, second_layer_wiring="both")])
    with pytest.raises(ValueError, match="differs from spec 0"):
        run_batch([spec(1, 0), spec(2, 0, iterations=N + 1)])
    with pytest.raises(ValueError, match="no run specs"):
        run_batch([])


def test_bad_spec_values_are_named():
    with pytest.raises(ValueError, match=r"RunSpec\.system"):
        RunSpec("empty", "system7", "kinematic", 1, 0, 10, {})
    with pytest.raises(ValueError, match=r"RunSpec\.iterations"):
        RunSpec("empty", "system1", "kinematic", 1, 0, 0, {})
    with pytest.raises(ValueError, match=r"RunSpec\.start"):
        run_batch([spec(1, 7)])


def test_a_batch_larger_than_any_internal_chunk_equals_its_runs_alone():
    # Table I steps batches of 15: B must not matter, whatever B is (11: prime, > 8).
    specs = [spec(seed, seed % 3, iterations=400, lambda0=LAMBDA0) for seed in range(11)]
    results = run_batch(specs)
    assert all(r.error is None for r in results), results[0].error
    for b in (0, 7, 8, 10):  # the runs compared have collisions and a monotony event...
        assert results[b].counts["collisions"] and results[b].counts["monotonies"]
    assert results[7].counts["captures"] and results[8].counts["captures"]  # ...and captures
    for b in (0, 7, 8, 10):
        (alone,) = run_batch([specs[b]])
        same_run(results[b], alone)


def test_dynamic_results_do_not_depend_on_the_physics_threads():
    specs = [
        RunSpec("risky", "system2", "dynamic", seed, seed % 3, 60, {"lambda0": 20.0})
        for seed in range(3)
    ]
    one, two = run_batch(specs, threads=1), run_batch(specs, threads=2)
    for a, b in zip(one, two, strict=True):
        assert a.error is None and b.error is None
        same_run(a, b)
    assert any(r.events for r in one)  # something happened to compare


def test_a_run_failing_to_sense_ends_alone(batch, monkeypatch):
    specs, results = batch
    real = antnav.world.Simulation

    class Blind(real):
        def sense_world(self):
            if self.start == 2 and self.iteration == 40:
                raise RuntimeError("lens cracked")
            super().sense_world()

    monkeypatch.setattr(antnav.world, "Simulation", Blind)
    out = run_batch(specs)
    assert "lens cracked" in out[2].error and "iteration 40 (sense)" in out[2].error
    assert np.isnan(out[2].poses[40:]).all() and not np.isnan(out[2].poses[:40]).any()
    assert out[2].events == [e for e in results[2].events if e.iteration < 40]
    same_run(out[0], results[0])
    same_run(out[1], results[1])


CONDITIONS = {  # every sensed and actuation condition of MODEL R26, and the model ones
    "proximity_noise": 0.1,
    "colour_misread": 0.3,
    "dead_sensor": 33,
    "wheel_noise": 0.15,
    "wheel_friction": 0.5,
    "robot_mass": 0.8,
}


@pytest.mark.parametrize(("drive", "n"), [("kinematic", 600), ("dynamic", 120)])
def test_under_every_condition_a_run_is_the_same_in_any_batch(drive, n):
    specs = [
        RunSpec("risky", "system2", drive, seed, seed % 3, n, {"lambda0": 20.0}, CONDITIONS)
        for seed in (1, 4, 5)
    ]
    results = run_batch(specs)
    for s, result in zip(specs, results, strict=True):
        assert result.error is None
        (alone,) = run_batch([s])
        same_run(result, alone)
    clean = run_batch([RunSpec("risky", "system2", drive, 1, 1, n, {"lambda0": 20.0})])
    assert not np.array_equal(clean[0].poses, results[0].poses)  # the conditions act
    assert any(r.events for r in results)


#: Strangers of one family (issue 23): constants (δ_T, ψ̄, ν̄ among them), sensor range,
#: target-return rule and geometry (arena side, target size, the corridor) all differ.
STRANGERS = [
    ({"lambda0": 80.0}, {}, {}),
    (
        {"lambda0": 40.0, "delta_t": 3, "psi_bar": 5, "nu_bar": 12, "alpha": 1.1, "eta_r": 0.9},
        {"sensor_range": 5.0, "target_return": "iterations", "target_return_after": 80},
        {"arena_side": 32.0, "target_side": 2.6, "corridor_width": 7.0},
    ),
    (
        {"lambda0": 60.0, "actuator_width": 1.5, "actuator_threshold": 0.02, "phi_hat": 0.3},
        {"sensor_range": 12.0, "single_target_return": 90},
        {"arena_side": 48.0, "gap_beside_block": 3.0, "corner_angle": 40.0},
    ),
    (
        {"lambda0": 100.0, "delta_t": 7, "beta_a": 0.5, "acceptance": 0.3, "delta_max": 14.8},
        {"sensor_range": 9.5},
        {"target_side": 1.6, "corridor_width": 5.0},
    ),
]


@pytest.mark.slow
@pytest.mark.parametrize(("drive", "n"), [("kinematic", 1500), ("dynamic", 120)])
def test_a_run_is_the_same_alone_among_equals_and_among_strangers(drive, n):
    def stranger(seed, start, k):
        overrides, world_config, world_params = STRANGERS[k]
        return RunSpec(
            "risky", "system2", drive, seed, start, n, overrides, world_config, world_params
        )

    packed = [stranger(seed, seed % 3, k) for k, seed in enumerate((2, 5, 8, 11))]
    results = run_batch(packed, threads=2)
    assert all(r.error is None for r in results), [r.error for r in results]
    if drive == "kinematic":  # events of every kind to compare, in runs that differ
        assert all(r.counts["collisions"] and r.counts["monotonies"] for r in results)
        assert sum(r.counts["captures"] for r in results) >= 2
    for k, (s, result) in enumerate(zip(packed, results, strict=True)):
        (alone,) = run_batch([s])
        same_run(result, alone)
        assert result.config == alone.config
        assert result.config["world"]["sensor_range"] == STRANGERS[k][1].get("sensor_range", 8.0)
        equals = [s, stranger(s.seed + 100, (s.start + 1) % 3, k)]
        same_run(run_batch(equals)[0], result)
