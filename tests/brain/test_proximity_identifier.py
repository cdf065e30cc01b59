"""PI repertoire: eq. (1)-(6) with proud neurons, against hand-computed examples (MODEL §3)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from antnav.brain import BrainConfig
from antnav.brain import proximity_identifier as pi

THETA2 = 0.63**2
O2 = 0.26**2
# Three neurons of one column: w0 proud, w1 and w2 fresh.
W = np.array([[0.5] * 4, [0.2] * 4, [0.9] * 4])
PROUD = np.array([True, False, False])


def winner(x, proud=PROUD, radius2=THETA2):
    d2 = pi.squared_distances(np.asarray(x, float), W)
    return int(pi.select_winner(d2, proud, radius2))


def test_squared_distance_by_hand():
    d2 = pi.squared_distances(np.array([0.3, 0.3, 0.3, 0.3]), W)
    np.testing.assert_allclose(d2, [0.16, 0.04, 1.44])


def test_proud_neuron_within_theta_beats_a_closer_fresh_one():
    # ‖x − w0‖ = 0.4 < Θ = 0.63, although w1 is closer (0.2).
    assert winner([0.3] * 4) == 0
    # Without proud neurons (System 0) the plain argmin wins.
    assert winner([0.3] * 4, proud=np.zeros(3, bool)) == 1


def test_new_pattern_recruits_a_fresh_neuron():
    # ‖x − w0‖ = 1.0 > Θ: P is empty, the argmin over the fresh neurons (w1 at 0.4).
    assert winner([0.0] * 4) == 1
    # ‖x − w0‖ = 0.9 > Θ: w2 at 0.1.
    assert winner([0.95] * 4) == 2


def test_all_proud_and_none_within_theta_falls_back_to_plain_argmin():
    # Distances 1.0, 1.166, 1.281, all > Θ (MODEL R12).
    assert winner([0, 0, 1, 1], proud=np.ones(3, bool)) == 0


def test_learning_acceptance_o_is_narrower_than_theta():
    # w0 at 0.4: inside Θ (it reasons for this pattern), outside O = 0.26, so learning
    # stores the pattern in a fresh neuron (eq. 4: j = j^k(n, O)).
    assert winner([0.3] * 4, radius2=THETA2) == 0
    assert winner([0.3] * 4, radius2=O2) == 1
    # A proud neuron within O learns again: x at 0.2 from w0.
    assert winner([0.4] * 4, radius2=O2) == 0


def eq3_by_loops(d2, proud, radius2):
    """Eq. (3) and R12 written out with Python loops over one column."""
    dist = [math.sqrt(v) for v in d2]
    p = [j for j in range(len(d2)) if proud[j] and dist[j] < math.sqrt(radius2)]
    fresh = [j for j in range(len(d2)) if not proud[j]]
    pool = p or fresh or list(range(len(d2)))
    return min(pool, key=lambda j: (d2[j], j))


def test_ranked_winner_equals_eq3_written_out_on_random_columns():
    rng = np.random.default_rng(1)
    x = rng.random((200, 1, 4))
    w = rng.random((200, 12, 4))
    d2 = pi.squared_distances(x, w)
    proud = rng.random((200, 12)) < rng.random((200, 1))
    proud[:20] = True  # some columns all proud
    got = pi.select_winner(d2, proud, THETA2)
    want = [eq3_by_loops(d2[i], proud[i], THETA2) for i in range(200)]
    assert list(got) == want
    # The neuron axis may sit elsewhere (the brain keeps (l, q) order).
    got_t = pi.select_winner(d2.T, proud.T, THETA2, axis=0)
    assert list(got_t) == want


def test_output_eq1_eq2_by_hand():
    # y = u exp(−‖x − w‖² / φ) = 0.06 · exp(−0.16 / 0.5)
    assert pi.winner_output(0.06, 0.16, 0.5) == pytest.approx(0.06 * 0.726149037, rel=1e-9)


def test_learning_eq4_eq5_by_hand():
    x = np.array([[0.3, 0.3, 0.3, 0.3]])
    w, eta, u = pi.learn(x, np.array([[0.5] * 4]), np.array([0.7]), np.array([0.06]), BrainConfig())
    np.testing.assert_allclose(w, [[0.36] * 4])  # 0.5 + 0.7 (0.3 − 0.5)
    np.testing.assert_allclose(eta, [0.42])  # ε η = 0.6 · 0.7
    np.testing.assert_allclose(u, [0.438])  # 0.06 + 0.7 (0.6 − 0.06)
    # A second learning uses η = 0.42: 0.36 + 0.42 (0.3 − 0.36) = 0.3348, u → 0.5514.
    w, eta, u = pi.learn(x, w, eta, u, BrainConfig())
    np.testing.assert_allclose(w, [[0.3348] * 4])
    np.testing.assert_allclose(eta, [0.252])
    np.testing.assert_allclose(u, [0.5514])


def test_monotony_decay_eq6_by_hand():
    u = np.full((12, 3), 0.5)  # (l, q)
    e = np.array([2.0, 0.1, 20.0])  # e_1 = τ: not above the threshold
    out = pi.monotony_decay(u, e, BrainConfig())
    np.testing.assert_allclose(out[:, 0], 0.5 * (1 - 0.09 * 2.0))  # 0.41
    np.testing.assert_allclose(out[:, 1], 0.5)
    np.testing.assert_allclose(out[:, 2], 0.0)  # factor 1 − 1.8 kept at 0


@pytest.mark.parametrize("runs", [1, 32])
def test_distances_by_component_give_the_bits_of_the_last_axis_form(runs):
    # The brain's (m, l, 2, B, q) layout against the (..., m) form, for a small batch (one
    # pass over all components) and a large one (one component at a time).
    rng = np.random.default_rng(2)
    w = rng.random((4, 12, 2, runs, 22))
    x = rng.random((4, 2, runs, 22))
    got = pi.squared_distances_by_component(x, w, np.empty_like(w), np.empty(w.shape[1:]))
    want = pi.squared_distances(np.moveaxis(x, 0, -1)[None], np.moveaxis(w, 0, -1))
    assert np.array_equal(got, want)
    w[:, 3, 1, 0, 5], x[:, 1, 0, 5] = 0.5, 0.3
    got = pi.squared_distances_by_component(x, w)
    assert got[3, 1, 0, 5] == pytest.approx(0.16)  # 4 · 0.2²


@pytest.mark.parametrize("size", [10, 1408])
def test_first_argmin_is_the_first_minimum_over_the_neuron_axis(size):
    rng = np.random.default_rng(3)
    a = rng.random((12, size))
    assert np.array_equal(pi.first_argmin(a), np.argmin(a, axis=0))
    bits = a.view(np.uint64) + np.uint64(5)
    assert np.array_equal(pi.first_argmin(bits), np.argmin(bits, axis=0))
    # Ties: the minimum held by neurons 4 and 9 of column 0 -> 4; all equal -> 0.
    a[4, 0] = a[9, 0] = -1.0
    a[:, 1] = 2.0
    got = pi.first_argmin(a.reshape(12, 2, size // 2)).reshape(-1)
    assert got[0] == 4 and got[1] == 0
    assert np.array_equal(got, np.argmin(a, axis=0))
