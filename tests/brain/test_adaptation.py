"""System 2: the three cases of eq. (11)-(12), by hand (MODEL §7)."""

from __future__ import annotations

import numpy as np
import pytest

from antnav.brain import BrainConfig
from antnav.brain.adaptation import CASE_NARROW, CASE_OTHER, CASE_WIDEN, adapt

C = BrainConfig()  # ȳ_a = 0.55, ȳ_b = 0.93, ψ̄ = 2, ν̄ = 20


def values(high: int, mid: int, low: int) -> np.ndarray:
    """22 winner values: ``high`` at 0.95 (ψ only), ``mid`` at 0.7 (ψ and ν), ``low`` at 0.3."""
    assert high + mid + low == 22
    return np.array([0.95] * high + [0.7] * mid + [0.3] * low)


def run(v, phi, theta):
    p, t, case = adapt(np.array([phi]), np.array([theta]), np.array([v]), C)
    return p[0], t[0], case[0]


def test_psi_case_narrows_phi_and_theta_and_has_priority():
    phi, theta, case = run(values(0, 3, 19), phi=0.4, theta=0.63)  # ψ = 3, ν = 22
    assert case == CASE_NARROW
    assert phi == pytest.approx(0.0463)  # 0.4 + 0.9 (0.007 − 0.4)
    assert theta == 0.2


def test_nu_case_widens_slowly():
    phi, theta, case = run(values(0, 2, 20), phi=0.1, theta=0.2)  # ψ = 2, ν = 22
    assert case == CASE_WIDEN
    assert phi == pytest.approx(0.109)  # 0.1 + 0.03 (0.4 − 0.1)
    assert theta == pytest.approx(0.2344)  # 0.2 + 0.08 (0.63 − 0.2)


def test_otherwise_resets_theta_and_moves_phi_fast():
    phi, theta, case = run(values(2, 0, 20), phi=0.1, theta=0.2)  # ψ = 2, ν = 20
    assert case == CASE_OTHER
    assert phi == pytest.approx(0.22)  # 0.1 + 0.4 (0.4 − 0.1)
    assert theta == 0.63


def test_runs_adapt_independently():
    v = np.stack([values(0, 22, 0), values(0, 0, 22), values(22, 0, 0)])
    _, _, case = adapt(np.full(3, 0.4), np.full(3, 0.63), v, C)
    assert list(case) == [CASE_NARROW, CASE_WIDEN, CASE_NARROW]


def test_literal_reading_never_reaches_the_third_case():
    # PI outputs are u · match <= γ = 0.6 < ȳ_b = 0.93, so ν = 22 > ν̄ always (MODEL R20).
    rng = np.random.default_rng(0)
    outputs = rng.uniform(0.0, 0.6, (5000, 22))
    outputs[:2500] *= rng.random((2500, 22)) < 0.1  # mostly silent columns too
    _, _, case = adapt(np.full(5000, 0.4), np.full(5000, 0.63), outputs, C)
    assert set(case) == {CASE_NARROW, CASE_WIDEN}
