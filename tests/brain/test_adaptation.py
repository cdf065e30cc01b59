"""System 2: the three cases of eq. (11)-(12), by hand (MODEL §7)."""

from __future__ import annotations

import numpy as np
import pytest

from antnav.brain import BrainConfig
from antnav.brain.adaptation import CASE_NARROW, CASE_NONE, CASE_OTHER, CASE_WIDEN, adapt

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


# --- R24: the cases as written (MODEL §11) ----------------------------------------------------

WRITTEN = BrainConfig(adaptation_cases="as_written")


def run_written(v, phi, theta, config=WRITTEN):
    p, t, case = adapt(np.array([phi]), np.array([theta]), np.array([v]), config)
    return p[0], t[0], case[0]


def test_as_written_no_case_holds_at_the_thresholds_and_nothing_changes():
    # ψ = ψ̄ = 2, ν = ν̄ = 20: not ψ > ψ̄, not ν > ν̄, not (ψ < ψ̄ and ν < ν̄).
    phi, theta, case = run_written(values(2, 0, 20), phi=0.1, theta=0.2)
    assert case == CASE_NONE
    assert phi == 0.1 and theta == 0.2  # the same values, not approximately
    # The default reading takes the third case here (test_otherwise_resets_theta...).
    assert run(values(2, 0, 20), phi=0.1, theta=0.2)[2] == CASE_OTHER


def test_as_written_third_case_needs_both_strict_inequalities():
    # With ȳ_a < ȳ_b every value counts in ψ or ν, so ψ + ν >= 22 and the third case needs
    # ν̄ > 21: with ν̄ = 22, ψ = 1 < 2 and ν = 21 < 22 give it.
    config = BrainConfig(adaptation_cases="as_written", nu_bar=22)
    phi, theta, case = run_written(values(1, 0, 21), phi=0.1, theta=0.2, config=config)
    assert case == CASE_OTHER
    assert phi == pytest.approx(0.22)  # 0.1 + 0.4 (0.4 − 0.1)
    assert theta == 0.63
    # ψ = 0, ν = 22 = ν̄: no case (the default would reset Θ to Θ̂).
    phi, theta, case = run_written(values(0, 0, 22), phi=0.1, theta=0.2, config=config)
    assert (case, phi, theta) == (CASE_NONE, 0.1, 0.2)


def test_as_written_keeps_the_first_two_cases_and_their_priority():
    phi, theta, case = run_written(values(0, 3, 19), phi=0.4, theta=0.63)  # ψ = 3, ν = 22
    assert case == CASE_NARROW and phi == pytest.approx(0.0463) and theta == 0.2
    phi, theta, case = run_written(values(0, 2, 20), phi=0.1, theta=0.2)  # ψ = 2, ν = 22
    assert case == CASE_WIDEN
    assert phi == pytest.approx(0.109) and theta == pytest.approx(0.2344)


def test_as_written_with_default_thresholds_never_reaches_the_third_case():
    rng = np.random.default_rng(1)
    v = rng.uniform(0.0, 1.0, (20000, 22)) ** rng.uniform(0.05, 20.0, (20000, 1))
    _, _, case = adapt(np.full(20000, 0.4), np.full(20000, 0.63), v, WRITTEN)
    assert CASE_OTHER not in set(case)  # ψ < 2 and ν < 20 would need ψ + ν < 22
    assert {CASE_NARROW, CASE_WIDEN, CASE_NONE} <= set(case)
