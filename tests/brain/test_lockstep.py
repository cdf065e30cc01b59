"""B runs in lockstep give bit for bit what B single runs give."""

from __future__ import annotations

import numpy as np
import pytest

from antnav.brain import make_brain

from .synthetic import Stream, stack


@pytest.mark.parametrize(
    ("system", "overrides"),
    [
        ("system2", {}),
        ("system2", {"adaptation_compares_match": True, "proud_from_learning_only": False}),
        ("system1", {}),
        ("system0", {}),
        # The other readings of MODEL §11, each switch on; with ȳ_b = 0.3 (< ȳ_a) R24 meets
        # all four outcomes (none, narrow, widen, third) in these runs.
        ("system2", {"second_layer_wiring": "both"}),
        ("system0", {"second_layer_wiring": "both"}),
        ("system1", {"monotony_quiet": "no_contact"}),
        ("system1", {"proud_from_learning_only": False, "proud_literal_complete": True}),
        ("system2", {"adaptation_cases": "as_written", "adaptation_compares_match": True}),
        (
            "system2",
            {"adaptation_cases": "as_written", "adaptation_compares_match": True, "y_b": 0.3},
        ),
        (
            "system2",
            {
                "second_layer_wiring": "both",
                "monotony_quiet": "no_contact",
                "proud_from_learning_only": False,
                "proud_literal_complete": True,
                "adaptation_cases": "as_written",
                "adaptation_compares_match": True,
            },
        ),
    ],
)
def test_batch_equals_single_runs_with_events_at_different_iterations(system, overrides):
    seeds = [3, 1, 4, 1, 5, 9, 2]  # a repeated seed too: runs are independent
    steps = 500

    # Different contact rates and quiet stretches: onsets and monotony events (λ0 = 60)
    # fall on different iterations in every run.
    def streams():
        return [
            Stream(100 + i, contact_rate=0.01 * (i + 1), quiet_after=150 + 40 * i)
            for i in range(len(seeds))
        ]

    overrides = {"lambda0": 60, **overrides}
    batch = make_brain(system, seeds=seeds, **overrides)
    batch_streams = streams()
    deltas, events, learning = [], [], []
    for _ in range(steps):
        deltas.append(batch.step(stack([s.next() for s in batch_streams])))
        snap = batch.snapshot()
        events.append(snap.monotony_event)
        learning.append(snap.repulsive_learning | snap.attractive_learning)
    deltas, events, learning = np.array(deltas), np.array(events), np.array(learning)
    if system != "system0":
        first = [int(np.argmax(events[:, b])) for b in range(len(seeds))]
        assert all(events[:, b].any() for b in range(len(seeds)))
        assert len(set(first)) > 3  # monotony events at different iterations
    assert len({int(np.argmax(learning[:, b])) for b in range(len(seeds))}) > 3

    final = batch.state_arrays()
    for b, (seed, stream) in enumerate(zip(seeds, streams(), strict=True)):
        single = make_brain(system, seeds=[seed], **overrides)
        for n in range(steps):
            delta = single.step(stream.next())
            assert delta[0] == deltas[n, b], (b, n)
        for name, value in single.state_arrays().items():
            assert np.array_equal(value[0], final[name][b]), (b, name)


def test_a_batch_of_several_distance_chunks_equals_single_runs():
    # 19 runs: two full chunks of 8 and a partial one of 3 in the distance pass.
    seeds = list(range(19))
    batch = make_brain("system2", seeds=seeds, lambda0=40)
    streams = [Stream(500 + i, contact_rate=0.03) for i in seeds]
    deltas = [batch.step(stack([s.next() for s in streams])) for _ in range(120)]
    final = batch.state_arrays()
    for b in (0, 8, 15, 16, 18):
        single = make_brain("system2", seeds=[b], lambda0=40)
        stream = Stream(500 + b, contact_rate=0.03)
        for n in range(120):
            assert single.step(stream.next())[0] == deltas[n][b], (b, n)
        for name, value in single.state_arrays().items():
            assert np.array_equal(value[0], final[name][b]), (b, name)


def test_tied_neurons_choose_the_first_in_a_large_batch_as_in_single_runs():
    # CI weights all 0: every CI neuron of a column is equally far, so eq. (3)'s argmin
    # takes neuron 0; a batch of 8 runs uses the matched first-minimum search.
    seeds = list(range(8))
    batch = make_brain("system2", seeds=seeds, ci_weight_high=0.0, lambda0=50)
    streams = [Stream(700 + i, contact_rate=0.05) for i in seeds]
    first = batch.step(stack([s.next() for s in streams]))
    assert (batch.snapshot().ci_winner == 0).all()
    deltas = [first] + [batch.step(stack([s.next() for s in streams])) for _ in range(99)]
    final = batch.state_arrays()
    for b in (0, 5):
        single = make_brain("system2", seeds=[b], ci_weight_high=0.0, lambda0=50)
        stream = Stream(700 + b, contact_rate=0.05)
        for n in range(100):
            assert single.step(stream.next())[0] == deltas[n][b], (b, n)
        for name, value in single.state_arrays().items():
            assert np.array_equal(value[0], final[name][b]), (b, name)


def _strangers(n: int, system: str, **shared) -> list:
    """``n`` configs of ``system``, each numeric constant of each drawn near its default.

    Every field that may differ within a batch (not antnav.brain.constants.BATCH_WIDE) does
    differ between these configs; the bounds of each field are kept.
    """
    import dataclasses

    from antnav.brain.config import BrainConfig, preset
    from antnav.brain.constants import BATCH_WIDE

    rng = np.random.default_rng(23)
    configs = []
    for _ in range(n):
        values = {}
        for fld in dataclasses.fields(BrainConfig):
            if fld.name in BATCH_WIDE or fld.name in shared:
                continue
            default = fld.default
            hi = fld.metadata.get("hi")
            if fld.type in ("int", int):
                values[fld.name] = int(rng.integers(max(1, default - 8), default + 9))
            elif fld.name == "delta_max":
                values[fld.name] = float(rng.uniform(14.6, 15.4))  # one grid: round() = 15
            else:
                value = default * float(rng.uniform(0.8, 1.2))
                values[fld.name] = min(value, hi) if hi is not None else value
        values["lambda0"] = float(rng.uniform(40.0, 90.0))  # monotony events in 500 steps
        values["gamma"] = min(values["gamma"], 1.0)
        configs.append(preset(system, **values, **shared))
    return configs


@pytest.mark.slow
@pytest.mark.parametrize(
    ("system", "shared"),
    [
        ("system2", {}),
        ("system1", {"second_layer_wiring": "both"}),
        ("system2", {"adaptation_cases": "as_written", "proud_from_learning_only": False}),
    ],
)
def test_a_packed_batch_of_strangers_equals_each_run_alone_and_among_equals(system, shared):
    # Every numeric constant differs from run to run (δ_T, ψ̄, ν̄ included): each run's
    # δ, events and final state are those of the run alone, and of the run in a batch of
    # runs that share its constants.
    from antnav.brain.brain import Brain

    seeds = [3, 1, 4, 1, 5, 9]
    steps = 500
    configs = _strangers(len(seeds), system, **shared)
    assert len({c.delta_t for c in configs}) > 1

    def streams():
        return [
            Stream(300 + i, contact_rate=0.01 * (i + 1), quiet_after=150 + 40 * i)
            for i in range(len(seeds))
        ]

    packed = Brain(configs, seeds)
    assert set(packed._k.varying) >= {"delta_t", "psi_bar", "nu_bar", "alpha", "lambda0"}
    packed_streams = streams()
    deltas, events = [], []
    for _ in range(steps):
        deltas.append(packed.step(stack([s.next() for s in packed_streams])))
        events.append(packed.monotony_event.copy())
    deltas, events = np.array(deltas), np.array(events)
    assert events.any(axis=0).sum() >= 4  # monotony events in most runs
    final = packed.state_arrays()
    for b, (seed, stream) in enumerate(zip(seeds, streams(), strict=True)):
        alone = Brain(configs[b], [seed])
        equals = Brain(configs[b], [seed, 77, 78])
        other = Stream(999, contact_rate=0.05)
        for n in range(steps):
            obs = stream.next()
            assert alone.step(obs)[0] == deltas[n, b], (b, n)
            mates = stack([obs, other.next(), Stream(5, contact_rate=0.0).next()])
            assert equals.step(mates)[0] == deltas[n, b], (b, n)
        for name, value in alone.state_arrays().items():
            assert np.array_equal(value[0], final[name][b]), (b, name)
            assert np.array_equal(equals.state_arrays()[name][0], final[name][b]), (b, name)


def test_runs_of_one_batch_must_share_the_switches_and_readings():
    from antnav.brain.brain import Brain
    from antnav.brain.config import ConfigError, preset

    with pytest.raises(ConfigError, match="second_layer_wiring"):
        Brain([preset("system2"), preset("system2", second_layer_wiring="both")], [1, 2])
    with pytest.raises(ConfigError, match="delta_max"):
        Brain([preset("system2"), preset("system2", delta_max=10.0)], [1, 2])
    with pytest.raises(ConfigError, match="2 BrainConfigs for 3 seeds"):
        Brain([preset("system2")] * 2, [1, 2, 3])
