"""RR repertoire: eq. (7)-(10), R15, R16 against hand-computed values (MODEL §4)."""

from __future__ import annotations

import numpy as np
import pytest

from antnav.brain import BrainConfig
from antnav.brain import repulsion_repertoire as rr

C = BrainConfig()


@pytest.mark.parametrize(
    ("s", "y"),
    [(0.0, 0.0), (1.0, 0.0), (1.1, 0.0), (1.5, 0.52), (1.8, 0.91), (1.87, 1.0), (3.0, 1.0)],
)
def test_piecewise_output_eq7(s, y):
    # β = 1.1, α = 1.3: 0 up to β, α (s − β) up to β + 1/α = 1.869, then 1.
    assert rr.output(np.array([s]), 1.1, 1.3)[0] == pytest.approx(y, abs=1e-12)


def test_beta_relaxes_geometrically_to_beta0():
    beta = np.array([2.5])
    beta = rr.relax_beta(beta, C)
    assert beta[0] == pytest.approx(2.49702)  # 2.5 + 0.002 (1.01 − 2.5)
    for _ in range(999):
        beta = rr.relax_beta(beta, C)
    # β0 + (β − β0)(1 − η_β)^n
    assert beta[0] == pytest.approx(1.01 + 1.49 * 0.998**1000, rel=1e-12)


def test_degree_of_activity_growth_decay_and_bounds():
    e = rr.activity_update(np.array([1.0, 1.0, 4.95, 0.10004]), np.array([0.5, 0.0005, 1, 0]), C)
    np.testing.assert_allclose(e, [1.02, 0.9995, 5.0, 0.1])
    # From 1 to the cap 5 at 2 % a step takes ceil(ln 5 / ln 1.02) = 82 steps.
    e, n = np.array([1.0]), 0
    while e[0] < 5.0:
        e, n = rr.activity_update(e, np.array([1.0]), C), n + 1
    assert n == 82
    # And it stays in [0.1, 5] under long decay.
    for _ in range(10000):
        e = rr.activity_update(e, np.array([0.0]), C)
    assert e[0] == 0.1


def test_hebbian_learning_r16():
    w = rr.hebbian(np.array([0.05, 4.9]), np.array([0.425566, 0.6]), C)
    np.testing.assert_allclose(w, [0.05 + 0.8 * 0.425566, 5.0])  # capped at 5


def test_monotony_decay_eq9():
    w = np.full((12, 3), 2.0)
    out = rr.monotony_decay(w, np.array([1.0, 0.05, 2.0]), C)
    np.testing.assert_allclose(out[:, 0], 2.0 * 0.35)  # 1 − 0.65 · 1
    np.testing.assert_allclose(out[:, 1], 2.0)  # e ≤ τ: untouched
    np.testing.assert_allclose(out[:, 2], 0.0)  # 1 − 1.3 kept at 0
