"""Long-run health: 150 000 iterations leave every weight and parameter finite and in bounds."""

from __future__ import annotations

import numpy as np
import pytest

from antnav.brain import make_brain

from .synthetic import TARGET, WALL

STEPS = 150_000
B = 2


def pools(rng):
    """Cheap synthetic input: 64 contact-free observations and 32 with contacts, (B, 67)."""
    free, touch = [], []
    for i in range(96):
        seen = rng.random((B, 67)) < 0.4
        obs = {
            "proximity": rng.random((B, 67)) * seen,
            "colour": np.where(rng.random((B, 67)) < 0.5, WALL, TARGET) * seen,
            "contact_repulsive": np.zeros((B, 67)),
            "contact_attractive": np.zeros((B, 67)),
        }
        if i >= 64:
            for b in range(B):
                start = rng.integers(0, 64)
                where = slice(start, start + rng.integers(1, 4))
                kind = "repulsive" if rng.random() < 0.6 else "attractive"
                obs["proximity"][b, where] = 1.0
                obs["colour"][b, where] = WALL if kind == "repulsive" else TARGET
                obs[f"contact_{kind}"][b, where] = 1.0
            touch.append(obs)
        else:
            free.append(obs)
    return free, touch


def schedule(rng):
    """Pool indices per iteration: busy stretches with contacts, quiet ones of up to 9000."""
    idx = rng.integers(0, 64, STEPS)
    n = 0
    while n < STEPS:
        busy = min(int(rng.integers(500, 4000)), STEPS - n)
        hits = n + np.flatnonzero(rng.random(busy) < 0.02)
        idx[hits] = 64 + rng.integers(0, 32, len(hits))
        n += busy + int(rng.integers(2000, 9000))  # then a quiet stretch
    return idx


@pytest.mark.slow  # about a minute: CI runs it, `pytest -m "not slow"` skips it
def test_150000_iterations_stay_finite_and_bounded():
    rng = np.random.default_rng(2006)
    free, touch = pools(rng)
    pool = free + touch
    idx = schedule(rng)
    brain = make_brain("system2", seeds=[1, 2], adaptation_compares_match=True)
    events = learned = 0
    lo_delta, hi_delta = 0.0, 0.0
    phi_lo, theta_lo = 1.0, 1.0
    for n in range(STEPS):
        delta = brain.step(pool[idx[n]])
        lo_delta, hi_delta = min(lo_delta, delta.min()), max(hi_delta, delta.max())
        events += int(brain.monotony_event.sum())
        if idx[n] >= 64:
            learned += 1
        if n % 10 == 0:
            snap = brain.snapshot()
            phi_lo, theta_lo = min(phi_lo, snap.phi.min()), min(theta_lo, snap.theta.min())
    s = brain.state_arrays()
    for name, value in s.items():
        assert np.all(np.isfinite(value)), name
    assert -15 <= lo_delta and hi_delta <= 15 and lo_delta < 0 < hi_delta
    assert 0 <= s["pi_weights"].min() and s["pi_weights"].max() <= 1
    assert 0 <= s["ci_weights"].min() and s["ci_weights"].max() <= 1
    assert 0 <= s["rr_weights"].min() and s["rr_weights"].max() <= 5
    assert 0 <= s["ar_weights"].min() and s["ar_weights"].max() <= 5
    assert 0 <= s["pi_potential"].min() and s["pi_potential"].max() <= 0.6
    assert 0 < s["pi_rate"].min() and s["pi_rate"].max() <= 0.7
    assert 0 < s["ci_rate"].min() and s["ci_rate"].max() <= 0.9 and s["ci_uses"].min() >= 5
    assert 0.1 <= s["activity"].min() and s["activity"].max() <= 5
    assert np.all((1.01 <= s["beta"]) & (s["beta"] <= 2.5))
    assert np.all((0.007 <= s["phi"]) & (s["phi"] <= 0.4))
    assert np.all((0.2 <= s["theta"]) & (s["theta"] <= 0.63))
    assert np.all(s["lam"] == 8000)  # enough monotony events to reach the cap
    # The run exercised what it checks: events, learning, narrowing of φ and Θ.
    assert events >= 2 * 7 and learned > 500
    assert phi_lo < 0.1 and theta_lo == 0.2
    assert s["proud"].sum() > 22 and s["rr_weights"].max() > 0.07
