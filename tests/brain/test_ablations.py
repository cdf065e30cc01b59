"""System 2's parts removed and other readings of eq. (11)-(12): switches R27-R31."""

from __future__ import annotations

import numpy as np
import pytest

from antnav.brain import make_brain
from antnav.brain.adaptation import CASE_NARROW, CASE_OTHER, CASE_WIDEN, adapt, counts
from antnav.brain.config import ConfigError, preset
from antnav.runs.identity import resolved_config, run_key
from antnav.runs.spec import RunSpec

NEW = ("adaptation_narrow", "adaptation_widen", "adaptive_parts", "adaptation_columns")
NEW += ("adaptation_sum_to",)


def values_row(above: int, below_only: int, q: int = 22) -> np.ndarray:
    """One run's winner values: ``above`` columns at 0.9 (> ȳ_a 0.55 and < ȳ_b 0.93: in
    both counts), then ``below_only`` at 0.1 (in ν only), the rest at 0.95 (in ψ only)."""
    row = np.full(q, 0.95)
    row[:above] = 0.9
    row[above : above + below_only] = 0.1
    return row[None]


def test_run_keys_at_the_defaults_are_those_from_before_the_switches():
    # computed at commit 073a00b, before R27-R31 existed
    spec = RunSpec("risky", "system2", "kinematic", 7001, 0, 150000, {"psi_bar": 7})
    assert run_key(spec) == "866bd0e6f340481394f246a0a6d2428217700480a1780c636efc4790dde0f26e"
    spec = RunSpec("empty", "system1", "kinematic", 3, 1, 1000, {})
    assert run_key(spec) == "08c92534eda71801751b4c752b7aa7ab78408bf1ea4f5b2cd57622a170fefce3"
    explicit = RunSpec("empty", "system1", "kinematic", 3, 1, 1000, {"adaptation_widen": True})
    assert run_key(explicit) == run_key(spec)
    assert not set(NEW) & set(resolved_config(spec)["brain"])
    for override in (
        {"adaptation_narrow": False},
        {"adaptation_widen": False},
        {"adaptive_parts": "phi_only"},
        {"adaptation_columns": "seen"},
        {"adaptation_sum_to": "l"},
    ):
        changed = RunSpec("empty", "system1", "kinematic", 3, 1, 1000, override)
        assert run_key(changed) != run_key(spec)
        assert set(override) <= set(resolved_config(changed)["brain"])


def test_no_narrow_falls_to_widen_and_no_widen_to_the_third_case():
    c = preset("system2")  # ψ̄ = 2, ν̄ = 20
    phi, theta = np.array([0.4]), np.array([0.63])
    busy = np.full((1, 22), 0.9)  # ψ = 22 > 2, ν = 22 > 20
    assert adapt(phi, theta, busy, c)[2][0] == CASE_NARROW
    phi2, theta2, case = adapt(phi, theta, busy, c.replace(adaptation_narrow=False))
    assert theta2[0] == pytest.approx(0.63)  # Θ + β_Θ (Θ̂ − Θ) with Θ = Θ̂
    assert case[0] == CASE_WIDEN
    assert phi2[0] == pytest.approx(0.4)  # φ̂ − φ = 0: widen moves nothing here
    off = c.replace(adaptation_narrow=False, adaptation_widen=False)
    assert adapt(phi, theta, busy, off)[2][0] == CASE_OTHER
    phi3, theta3, case = adapt(np.array([0.1]), np.array([0.3]), busy, off)
    assert phi3[0] == pytest.approx(0.1 + 0.4 * (0.4 - 0.1))  # α3 (φ̂ − φ)
    assert theta3[0] == pytest.approx(0.63)  # Θ̂
    quiet = values_row(0, 22)  # ψ = 0, ν = 22
    assert adapt(phi, theta, quiet, c.replace(adaptation_widen=False))[2][0] == CASE_OTHER


def test_phi_only_and_theta_only():
    c = preset("system2")
    phi, theta = np.array([0.4]), np.array([0.63])
    busy = np.full((1, 22), 0.9)
    phi1, theta1, _ = adapt(phi, theta, busy, c.replace(adaptive_parts="phi_only"))
    assert phi1[0] == pytest.approx(0.4 + 0.9 * (0.007 - 0.4)) and theta1[0] == 0.63
    phi2, theta2, _ = adapt(phi, theta, busy, c.replace(adaptive_parts="theta_only"))
    assert phi2[0] == 0.4 and theta2[0] == pytest.approx(0.2)  # Θ̃
    with pytest.raises(ConfigError, match="adaptive_parts"):
        preset("system2", adaptive_parts="neither")


def test_counts_over_seen_columns_and_over_the_first_l():
    c = preset("system2")
    values = values_row(5, 10)  # ψ = 5 + 7 (the 0.9s, 0.95s); ν = 5 + 10 (the 0.9s, 0.1s)
    assert [int(v[0]) for v in counts(values, c)] == [12, 15]
    seen = np.zeros((1, 22), dtype=bool)
    seen[0, 3:8] = True  # two of the 0.9s, three of the 0.1s
    assert [int(v[0]) for v in counts(values, c.replace(adaptation_columns="seen"), seen)] == [2, 5]
    first = c.replace(adaptation_sum_to="l")  # l = 12: columns 0-11
    assert [int(v[0]) for v in counts(values, first)] == [5, 12]
    assert [int(v[0]) for v in counts(values, first.replace(n_neurons=4))] == [4, 4]


def test_each_switch_changes_a_system2_run_and_system1_ignores_them():
    rng = np.random.default_rng(3)
    observations = []
    for _ in range(200):
        seen = rng.random((2, 67)) < 0.4
        observations.append(
            {
                "proximity": rng.random((2, 67)) * seen,
                "colour": 0.7 * seen,
                "contact_repulsive": np.zeros((2, 67)),
                "contact_attractive": np.zeros((2, 67)),
            }
        )

    def phis(system, **overrides):
        brain = make_brain(system, seeds=[1, 2], adaptation_compares_match=True, **overrides)
        out = []
        for obs in observations:
            brain.step(obs)
            out.append(brain.snapshot().phi.copy())
        return np.array(out)

    base = phis("system2")
    for override in (
        {"adaptation_narrow": False},
        {"adaptive_parts": "theta_only"},
        {"adaptation_columns": "seen"},
        {"adaptation_sum_to": "l"},
    ):
        assert not np.array_equal(phis("system2", **override), base), override
    assert np.array_equal(phis("system1", adaptation_narrow=False), phis("system1"))
