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
