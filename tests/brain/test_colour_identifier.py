"""CI repertoire: output and use-decaying learning rate (MODEL R13, R14)."""

from __future__ import annotations

import math

import numpy as np

from antnav.brain import BrainConfig
from antnav.brain import colour_identifier as ci


def test_output_r13_by_hand():
    # The "nothing seen" pattern 0.67 from a yellow prototype (MODEL R13): y ≈ 1e-4 at φ_C.
    d2 = 0.67**2
    assert ci.output(np.array(d2), BrainConfig()) == math.exp(-d2 / 0.05)
    assert ci.output(np.array(d2), BrainConfig(phi_c=0.5)) > 0.4


def test_learning_rate_decays_with_use():
    x = np.ones((1, 4))
    w, eta, m = ci.learn(x, np.zeros((1, 4)), np.array([0.9]), np.array([5.0]))
    np.testing.assert_allclose(w, 0.9)
    np.testing.assert_allclose([eta[0], m[0]], [0.75, 6])  # 0.9 · 5/6
    w, eta, m = ci.learn(x, w, eta, m)
    np.testing.assert_allclose(w, 0.975)  # 0.9 + 0.75 · 0.1
    np.testing.assert_allclose([eta[0], m[0]], [0.75 * 6 / 7, 7])
    # After n uses η = 0.9 · 5 / (5 + n): a harmonic decay.
    for _ in range(98):
        w, eta, m = ci.learn(x, w, eta, m)
    np.testing.assert_allclose(eta, 0.9 * 5 / 105)
