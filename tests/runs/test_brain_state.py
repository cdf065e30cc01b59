"""The brain's state summary of a run (antnav.runs.brain_state, issue 25)."""

from __future__ import annotations

import numpy as np
import pytest

from antnav.brain import adaptation, make_brain
from antnav.brain.config import preset
from antnav.runs.batch import run_batch
from antnav.runs.brain_state import (
    BRAIN_STATE,
    EVERY_FIXED,
    BrainStateLog,
    read_brain_state,
    write_brain_state,
)
from antnav.runs.spec import RunSpec


def specs(system, iterations=600):
    return [RunSpec("risky", system, "kinematic", seed, 1, iterations) for seed in (5, 6)]


def test_the_summary_changes_no_event_nor_pose():
    with_state = run_batch(specs("system2"))
    without = run_batch(specs("system2"), brain_state=False)
    for a, b in zip(with_state, without, strict=True):
        assert a.events == b.events
        assert np.array_equal(a.poses, b.poses)
        assert b.brain_state is None and a.brain_state is not None


def test_samples_every_delta_t_for_system2_and_every_100_otherwise():
    delta_t = preset("system2").delta_t
    (two, _) = run_batch(specs("system2", 601))
    assert np.array_equal(two.brain_state["iteration"], np.arange(0, 601, delta_t))
    (one, _) = run_batch(specs("system1", 601))
    assert np.array_equal(one.brain_state["iteration"], [0, 100, 200, 300, 400, 500, 600])
    assert EVERY_FIXED == 100
    assert np.all(one.brain_state["case"] == -1)  # System 1 never adapts


def test_a_run_in_a_packed_batch_is_sampled_at_its_own_delta_t_as_alone():
    # δ_T 7 and 10 in one batch (sampled every gcd = 1 iteration): each run keeps its own
    # samples, bit for bit those it has alone
    packed = [
        RunSpec("risky", "system2", "kinematic", 5, 1, 301, {"delta_t": 7}),
        RunSpec("risky", "system2", "kinematic", 6, 1, 301, {"delta_t": 10}),
    ]
    together = run_batch(packed)
    for spec, run in zip(packed, together, strict=True):
        (alone,) = run_batch([spec])
        k = spec.overrides["delta_t"]
        assert np.array_equal(run.brain_state["iteration"], np.arange(0, 301, k))
        assert run.brain_state.keys() == alone.brain_state.keys()
        for key, value in alone.brain_state.items():
            assert np.array_equal(run.brain_state[key], value, equal_nan=True), key


def test_the_case_follows_eqs_11_12_and_phi_theta_are_the_brains():
    config = preset("system2")
    (run, _) = run_batch(specs("system2", 3000))
    s = run.brain_state
    narrow = s["psi"] > config.psi_bar
    widen = ~narrow & (s["nu"] > config.nu_bar)
    assert np.array_equal(s["case"] == adaptation.CASE_NARROW, narrow)
    assert np.array_equal(s["case"] == adaptation.CASE_WIDEN, widen)
    # φ stays between φ̃ and φ̂ (eq. 11 moves it toward one of them)
    low, high = sorted((config.phi_tilde, config.phi_hat))
    assert np.all((s["phi"] >= low - 1e-12) & (s["phi"] <= high + 1e-12))
    assert np.all((s["rr_max"] >= 0) & (s["rr_max"] <= 1))
    assert np.all(s["winners"] < config.n_neurons)
    # the largest per-column RR output is rr_max (float16 rounding)
    assert np.allclose(s["rr_out"].max(axis=1), s["rr_max"], atol=1e-3)


def test_a_sample_reads_the_state_the_snapshot_shows():
    brain = make_brain("system2", seeds=[1, 2])
    log = BrainStateLog(brain, 50)
    rng = np.random.default_rng(0)
    for n in range(50):
        obs = {
            "proximity": rng.uniform(0, 1, (2, 67)),
            "colour": np.zeros((2, 67)),
            "contact_repulsive": np.zeros((2, 67)),
            "contact_attractive": np.zeros((2, 67)),
        }
        deltas = brain.step(obs)
        if n % log.every == 0:
            log.sample(n, deltas)
            snap = brain.snapshot()
            i = int(log.rows[0]) - 1  # both runs share δ_T: one row count
            assert np.array_equal(log.data["phi"][i], snap.phi)
            assert np.array_equal(log.data["theta"][i], snap.theta)
            assert np.array_equal(log.data["delta"][i], deltas.astype(np.float32))


def test_write_read_and_a_missing_or_bad_file(tmp_path):
    (run, _) = run_batch(specs("system1", 300))
    write_brain_state(tmp_path, run.brain_state)
    back = read_brain_state(tmp_path)
    for key, value in run.brain_state.items():
        assert np.array_equal(back[key], value)
    assert read_brain_state(tmp_path / "nowhere") is None
    (tmp_path / BRAIN_STATE).write_bytes(b"not a zip")
    with pytest.raises(ValueError, match=BRAIN_STATE):
        read_brain_state(tmp_path)
