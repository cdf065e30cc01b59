"""Snapshot and recorder rows: which pathway index becomes which field (MODEL §2–8)."""

from __future__ import annotations

import numpy as np

from antnav.brain.snapshot import ROW_BARS, ROW_SCALARS, StepOutputs, build_snapshot, write_row


def _parts(b=2, q=22):
    # Every source array holds distinct values, so a field read from the wrong one shows.
    winners = np.array([np.full((b, q), 3), np.full((b, q), 7)])
    first = np.array([np.full((b, q), 0.1), np.full((b, q), 0.2)])
    second = np.array([np.full((b, q), 0.3), np.full((b, q), 0.4)])
    activity = np.full((b, q), 0.5)
    values = tuple(np.full(b, v) for v in (1.0, 2.0, 3.0, 4.0, 5.0))
    event = np.array([False, True])
    onset = np.array([[True, False], [False, True]])
    return StepOutputs(winners, first, second, onset, event), activity, values


def test_pathway_zero_is_pi_and_rr_and_onset_columns_are_repulsive_then_attractive():
    weights = np.zeros((2, 22, 12))
    snap = build_snapshot(*_parts(), weights, weights)
    assert np.all(snap.pi_winner == 3) and np.all(snap.ci_winner == 7)
    assert np.all(snap.pi_output == 0.1) and np.all(snap.ci_output == 0.2)
    assert np.all(snap.rr_output == 0.3) and np.all(snap.ar_output == 0.4)
    assert np.all(snap.activity == 0.5)
    assert [snap.beta[0], snap.phi[0], snap.theta[0], snap.lam[0]] == [1.0, 2.0, 3.0, 4.0]
    assert snap.monotony_count.tolist() == [5.0, 5.0]
    assert snap.repulsive_learning.tolist() == [True, False]
    assert snap.attractive_learning.tolist() == [False, True]
    assert snap.monotony_event.tolist() == [False, True]


def test_write_row_follows_the_row_names():
    parts = _parts()
    snap = build_snapshot(*parts, np.zeros((2, 22, 12)), np.zeros((2, 22, 12)))
    for b in range(2):
        scalars, bars = np.full(8, np.nan), np.full((7, 22), np.nan)
        write_row(b, scalars, bars, *parts)
        assert scalars.tolist() == [float(getattr(snap, f)[b]) for f in ROW_SCALARS]
        for k, f in enumerate(ROW_BARS):
            assert np.array_equal(bars[k], getattr(snap, f)[b]), f
