"""The other readings of MODEL §11 as switches (R21-R24), in the brain, by hand.

Each switch: the equations it changes, checked against hand-computed values, and a case where
it changes behaviour. (R24's equations: tests/brain/test_adaptation.py; R21's inner product:
tests/brain/test_second_layer.py; batch == single runs: tests/brain/test_lockstep.py.)
"""

from __future__ import annotations

import numpy as np
import pytest

from antnav.brain import make_brain

from .synthetic import Stream, quiet, touching

BOTH = {"second_layer_wiring": "both"}


def fire_of(s, beta):
    """eq. (7) by hand: 0 up to β, 1.3 (s − β) up to β + 1/1.3, then 1."""
    return np.clip(1.3 * (s - beta), 0.0, 1.0)


# --- R21 second-layer wiring -------------------------------------------------------------------


def test_r21_extra_weights_are_drawn_after_the_defaults_in_their_ranges():
    own = make_brain("system2", seeds=[3, 8])
    both = make_brain("system2", seeds=[3, 8], rr_weight_high=0.07, **BOTH)
    for name in ("pi_weights", "ci_weights", "rr_weights", "ar_weights"):
        assert np.array_equal(getattr(own, name), getattr(both, name)), name
    assert own.rr_ci_weights is None and own.ar_pi_weights is None
    assert "rr_ci_weights" not in own.state_arrays()
    for name in ("rr_ci_weights", "ar_pi_weights"):
        w = getattr(both, name)
        assert w.shape == (2, 22, 12) and 0 <= w.min() and w.max() <= 0.07
        assert not np.array_equal(w, both.rr_weights)
    wide = make_brain("system2", seeds=[3], rr_weight_high=2.0, ar_weight_high=0.5, **BOTH)
    assert 1.0 < wide.rr_ci_weights.max() <= 2.0 and 0.25 < wide.ar_pi_weights.max() <= 0.5


def test_r21_rr_and_ar_read_both_columns_by_hand():
    # All first-layer weights 0: every winner is neuron 0 (ties), and with input 0 its
    # output is u0 exp(0) = 0.06 (PI) and exp(0) = 1 (CI), exactly.
    kw = dict(pi_weight_high=0.0, ci_weight_high=0.0, rr_weight_high=5.0, ar_weight_high=5.0)
    both = make_brain("system2", seeds=[2], **kw, **BOTH)
    own = make_brain("system2", seeds=[2], **kw)
    obs = quiet()
    obs["colour"][40] = 0.01  # column 13 (positions 39-42) sees a faint colour
    both.step(obs)
    own.step(obs)
    snap = both.snapshot()
    assert np.all(snap.pi_winner == 0) and np.all(snap.ci_winner == 0)
    rr_pi, rr_ci = both.rr_weights[0, :, 0], both.rr_ci_weights[0, :, 0]
    s_rr = 0.06 * rr_pi + 1.0 * rr_ci
    np.testing.assert_allclose(snap.rr_output[0], fire_of(s_rr, 1.1), rtol=1e-12)
    assert snap.rr_output[0].max() > 0  # the CI term alone crosses β
    # Own wiring: s = 0.06 · w <= 0.3 < β = 1.1, RR silent.
    assert np.all(own.snapshot().rr_output == 0)
    # AR: only column 13 sees colour (R17's gate stays); its CI winner's output is
    # exp(−0.01² / 0.05).
    y_ci = np.exp(-(0.01**2) / 0.05)
    s_ar = y_ci * both.ar_weights[0, 13, 0] + 0.06 * both.ar_pi_weights[0, 13, 0]
    assert snap.ar_output[0, 13] == pytest.approx(fire_of(s_ar, 0.2), rel=1e-12)
    assert np.count_nonzero(snap.ar_output[0]) == (1 if s_ar > 0.2 else 0)


def test_r21_repulsive_onset_teaches_both_of_rrs_weight_sets():
    own = make_brain("system2", seeds=[11])
    both = make_brain("system2", seeds=[11], **BOTH)
    before = both.state_arrays()
    obs = touching([33])  # position 33: columns 10 (30-33) and 11 (33-36)
    own.step(obs)
    both.step(obs)
    snap = both.snapshot()
    after = both.state_arrays()
    # The own weights learn exactly as with the own wiring (R16).
    assert np.array_equal(after["rr_weights"], own.rr_weights)
    changed = np.argwhere(after["rr_ci_weights"][0] != before["rr_ci_weights"][0])
    assert [tuple(kj) for kj in changed] == [(k, snap.ci_winner[0, k]) for k in (10, 11)]
    for k, j in changed:
        x = obs["colour"][3 * k : 3 * k + 4]
        d2 = float(np.sum((x - after["ci_weights"][0, k, j]) ** 2))  # after the CI update
        expect = before["rr_ci_weights"][0, k, j] + 0.8 * np.exp(-d2 / 0.05)
        assert after["rr_ci_weights"][0, k, j] == pytest.approx(expect, rel=1e-12)
    assert np.array_equal(after["ar_pi_weights"], before["ar_pi_weights"])


def test_r21_attractive_onset_teaches_both_of_ars_weight_sets():
    both = make_brain("system1", seeds=[4], **BOTH)
    before = both.state_arrays()
    both.step(touching([61], kind="attractive"))  # position 61: column 20 only
    snap = both.snapshot()
    after = both.state_arrays()
    assert np.sum(after["ar_weights"] != before["ar_weights"]) == 1  # R17 as today
    changed = np.argwhere(after["ar_pi_weights"][0] != before["ar_pi_weights"][0])
    j = snap.pi_winner[0, 20]
    assert [tuple(kj) for kj in changed] == [(20, j)]
    # The PI does not learn on an attractive contact: its reasoning winner's output.
    expect = before["ar_pi_weights"][0, 20, j] + 0.8 * snap.pi_output[0, 20]
    assert after["ar_pi_weights"][0, 20, j] == pytest.approx(expect, rel=1e-12)
    assert np.array_equal(after["rr_ci_weights"], before["rr_ci_weights"])
    for name in ("pi_weights", "rr_weights", "pi_potential"):
        assert np.array_equal(after[name], before[name]), name


def test_r21_crossed_weights_are_capped_like_their_repertoires():
    both = make_brain(
        "system1", seeds=[4], rr_weight_high=4.9, rr_weight_max=5.0, ar_weight_max=0.5, **BOTH
    )
    for n in range(40):  # alternate repulsive and attractive onsets on the same columns
        both.step(
            touching([33], "repulsive" if n % 4 == 0 else "attractive") if n % 2 == 0 else quiet()
        )
    assert both.rr_ci_weights.max() <= 5.0 and both.ar_pi_weights.max() <= 0.5
    assert both.ar_pi_weights.max() == 0.5  # reached the cap


def test_r21_monotony_event_decays_all_of_rrs_weights():
    both = make_brain("system1", seeds=[1], lambda0=50, degree_of_activity=False, **BOTH)
    both.step(touching([10, 11]))
    for _ in range(49):
        both.step(quiet())
    rr_ci, ar_pi = both.rr_ci_weights.copy(), both.ar_pi_weights.copy()
    both.step(quiet())  # the 50th quiet iteration: eq. (9) with e ≡ 1
    assert both.monotony_event[0]
    np.testing.assert_allclose(both.rr_ci_weights, rr_ci * 0.35, rtol=1e-15)  # 1 − η e
    assert np.array_equal(both.ar_pi_weights, ar_pi)  # eq. (9) is the RR's only


def test_r21_both_changes_the_behaviour():
    own = make_brain("system2", seeds=[6])
    both = make_brain("system2", seeds=[6], **BOTH)
    stream = Stream(21, contact_rate=0.05)
    deltas = []
    for _ in range(400):
        obs = stream.next()
        deltas.append((own.step(obs)[0], both.step(obs)[0]))
    deltas = np.array(deltas)
    assert np.any(deltas[:, 0] != deltas[:, 1])


# --- R22 what counts as quiet for monotony ---------------------------------------------------


def run_contact(monotony_quiet, contact=60, after=20, kind="repulsive"):
    brain = make_brain("system1", seeds=[0], lambda0=10, monotony_quiet=monotony_quiet)
    events, counts = [], []
    for n in range(contact + after):
        brain.step(touching([33], kind) if n < contact else quiet())  # one long episode
        if brain.monotony_event[0]:
            events.append(n)
        counts.append(int(brain.snapshot().monotony_count[0]))
    return events, counts


def test_r22_default_counts_iterations_inside_a_contact_as_quiet():
    events, counts = run_contact("no_onset")
    # Onset at 0; λ = 10, 12, 14.4, 17.28: events where n − last reset >= λ.
    assert events[:4] == [10, 22, 37, 55]
    assert counts[:4] == [0, 1, 2, 3]


def test_r22_no_contact_restarts_the_count_on_every_contact_iteration():
    events, counts = run_contact("no_contact")
    assert counts[:60] == [0] * 60
    assert events == [69]  # the last contact at 59, then 10 quiet iterations
    assert counts[60:63] == [1, 2, 3]
    # Attractive contacts count as contact too.
    events, counts = run_contact("no_contact", contact=30, after=5, kind="attractive")
    assert events == [] and counts[:30] == [0] * 30


# --- R23 proud neurons, literal reading, complete ---------------------------------------------


def proud_set_growth(complete: bool):
    """Per step: the proud set before and after, the reasoning and the learning winners."""
    brain = make_brain(
        "system1", seeds=[7], proud_from_learning_only=False, proud_literal_complete=complete
    )
    stream = Stream(31, contact_rate=0.2)
    steps = []
    for _ in range(300):
        proud, rate = brain.proud[0].copy(), brain.pi_rate[0].copy()
        delta = brain.step(stream.next())[0]
        winners = np.zeros_like(proud)
        winners[np.arange(22), brain.snapshot().pi_winner[0]] = True
        learners = brain.pi_rate[0] != rate  # η_j ← ε η_j for each learning winner
        steps.append((proud, brain.proud[0].copy(), winners, learners, delta))
    return steps


@pytest.mark.parametrize("complete", [False, True])
def test_r23_who_joins_the_proud_set(complete):
    outsiders = 0
    for before, after, winners, learners, _ in proud_set_growth(complete):
        expect = before | winners | (learners if complete else False)
        assert np.array_equal(after, expect)
        outsiders += int(np.sum(learners & ~winners & ~before))
    assert outsiders > 0  # learning winners that were neither proud nor reasoning winners


def test_r23_changes_the_behaviour():
    # The same contact again and again: a learning winner that joined W^k early is proud,
    # not fresh, at the next onset, so eq. (3) can choose differently (seed 2: the PI winners
    # differ; seeds 1 and 8: the RR learns on other neurons).
    changed = []
    for seed in range(10):
        literal, complete = (
            make_brain("system1", seeds=[seed], proud_from_learning_only=False, **extra)
            for extra in ({}, {"proud_literal_complete": True})
        )
        winners_differ = False
        for n in range(40):
            obs = touching([33]) if n % 2 else quiet()
            literal.step(obs)
            complete.step(obs)
            assert np.all(literal.proud <= complete.proud)  # W^k only grows sooner
            winners_differ |= np.any(literal.snapshot().pi_winner != complete.snapshot().pi_winner)
        if winners_differ or np.any(literal.rr_weights != complete.rr_weights):
            changed.append(seed)
    assert changed == [1, 2, 8]


def test_r23_has_no_effect_under_the_default_r12b_reading():
    a = make_brain("system1", seeds=[7])
    b = make_brain("system1", seeds=[7], proud_literal_complete=True)
    stream = Stream(31, contact_rate=0.2)
    for _ in range(200):
        obs = stream.next()
        assert a.step(obs)[0] == b.step(obs)[0]
    for name, value in a.state_arrays().items():
        assert np.array_equal(value, b.state_arrays()[name]), name


# --- R24 adaptation cases as written ----------------------------------------------------------


def zero_columns(*columns):
    """Proximity 1 everywhere but 0 in ``columns``: with PI weights 0, exactly those
    columns match exp(0) = 1; every other has ‖x‖² >= 1, a match below exp(−1/0.4)."""
    obs = quiet()
    obs["proximity"][:] = 1.0
    for k in columns:
        obs["proximity"][3 * k : 3 * k + 4] = 0.0
    return obs


@pytest.mark.parametrize("cases", ["otherwise", "as_written"])
def test_r24_no_case_holding_leaves_phi_and_theta_in_the_brain(cases):
    brain = make_brain(
        "system2", seeds=[0], pi_weight_high=0.0, adaptation_compares_match=True,
        adaptation_cases=cases,
    )  # fmt: skip
    brain.step(zero_columns(0, 10, 21))  # n = 0: ψ = 3 > ψ̄: narrow
    narrow_phi = 0.4 + 0.9 * (0.007 - 0.4)
    assert brain.snapshot().phi[0] == pytest.approx(narrow_phi)
    assert brain.snapshot().theta[0] == 0.2
    for _ in range(10):  # n = 1 … 10: ψ = 2 = ψ̄, ν = 20 = ν̄; adaptation at n = 10
        brain.step(zero_columns(0, 21))
    snap = brain.snapshot()
    if cases == "otherwise":
        assert snap.phi[0] == pytest.approx(narrow_phi + 0.4 * (0.4 - narrow_phi))
        assert snap.theta[0] == 0.63
    else:
        assert snap.phi[0] == pytest.approx(narrow_phi) and snap.theta[0] == 0.2
