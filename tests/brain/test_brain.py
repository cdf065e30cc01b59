"""The Brain: interface, input checks, learning on onsets, innate override, switches."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from antnav import make_brain as make_brain_lazy
from antnav.brain import (
    ROW_BARS,
    ROW_SCALARS,
    BrainSnapshot,
    ConfigError,
    ObservationError,
    make_brain,
)

from .synthetic import WALL, Stream, quiet, stack, touching


def test_lazy_package_entry_point_builds_the_same_brain():
    a, b = make_brain_lazy(system="system1", seeds=[3]), make_brain("system1", seeds=[3])
    assert np.array_equal(a.pi_weights, b.pi_weights)


def test_step_returns_degrees_per_run():
    brain = make_brain("system2", batch=3, seeds=[0, 1, 2])
    delta = brain.step(quiet(3))
    assert delta.shape == (3,) and delta.dtype == np.float64
    single = make_brain("system2")
    assert single.step(quiet()).shape == (1,)  # (67,) input, B = 1
    assert single.step(quiet(1)).shape == (1,)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda o: o.pop("colour"), r"needs the key 'colour'"),
        (lambda o: o.update(proximity=np.zeros((2, 66))), r"'proximity'\] has shape \(2, 66\)"),
        (lambda o: o.update(proximity=np.zeros(67)), r"expected \(2, 67\)$"),
        (lambda o: o["proximity"].__setitem__((1, 5), np.nan), r"run 1 position 5 = nan"),
        (lambda o: o["colour"].__setitem__((0, 7), 1.5), r"'colour'\] run 0 position 7 = 1.5"),
        (lambda o: o["proximity"].__setitem__((0, 0), -0.1), r"outside \[0, 1\]"),
        (
            lambda o: o["contact_attractive"].__setitem__((1, 9), 0.5),
            r"'contact_attractive'\] run 1 position 9 = 0.5: not a 0/1 contact flag",
        ),
        (lambda o: o.update(colour=np.full((2, 67), "a")), r"'colour'\] is not numeric"),
    ],
)
def test_bad_observations_raise_a_clear_error(change, message):
    brain = make_brain("system2", batch=2)
    obs = quiet(2)
    change(obs)
    with pytest.raises(ObservationError, match=message):
        brain.step(obs)
    with pytest.raises(ObservationError, match="mapping"):
        brain.step([1, 2, 3])


def test_edge_values_are_accepted():
    brain = make_brain("system2", batch=2)
    obs = quiet(2)
    obs["proximity"][0, :5] = -0.0  # a negative zero is a zero
    obs["proximity"][1, :5] = 1.0
    obs["contact_repulsive"][1, 2] = 1.0
    assert brain.step(obs).shape == (2,)
    assert brain.step({k: v.tolist() for k, v in obs.items()}).shape == (2,)  # nested lists


def test_bad_construction_raises_naming_the_problem():
    with pytest.raises(ConfigError, match=r"unknown BrainConfig field\(s\) \['thetaa'\]"):
        make_brain("system2", thetaa=0.3)
    with pytest.raises(ConfigError, match="batch = 2 but 3 seeds"):
        make_brain("system2", batch=2, seeds=[1, 2, 3])
    with pytest.raises(ConfigError, match=r"seeds\[1\] = -4"):
        make_brain("system2", seeds=[1, -4])
    with pytest.raises(ConfigError, match="batch = 0"):
        make_brain("system2", batch=0)


def test_same_seed_same_run_different_seed_different_weights():
    a, b, c = (make_brain("system2", seeds=[s]) for s in (7, 7, 8))
    assert np.array_equal(a.pi_weights, b.pi_weights)
    assert not np.array_equal(a.pi_weights, c.pi_weights)
    stream = Stream(5)
    for _ in range(300):
        obs = stream.next()
        assert a.step(obs)[0] == b.step(obs)[0]
    for name, value in a.state_arrays().items():
        assert np.array_equal(value, b.state_arrays()[name]), name


def test_initial_weights_in_the_papers_ranges():
    brain = make_brain("system2", batch=4)
    assert 0 <= brain.pi_weights.min() and brain.pi_weights.max() <= 1
    assert 0 <= brain.rr_weights.min() and brain.rr_weights.max() <= 0.07
    assert 0 <= brain.ar_weights.min() and brain.ar_weights.max() <= 0.07
    assert np.all(brain.pi_potential == 0.06) and np.all(brain.pi_rate == 0.7)
    assert np.all(brain.ci_rate == 0.9) and np.all(brain.ci_uses == 5)


def test_snapshot_has_the_contract_fields_and_is_read_only():
    brain = make_brain("system2", batch=2)
    brain.step(quiet(2))
    snap = brain.snapshot()
    shapes = {f.name: getattr(snap, f.name).shape for f in dataclasses.fields(BrainSnapshot)}
    for name in "pi_winner pi_output ci_winner ci_output rr_output ar_output activity".split():
        assert shapes.pop(name) == (2, 22), name
    for name in "rr_weights ar_weights".split():
        assert shapes.pop(name) == (2, 22, 12), name
    assert set(shapes.values()) == {(2,)}
    assert set(shapes) == {
        "beta", "phi", "theta", "lam", "monotony_count",
        "monotony_event", "repulsive_learning", "attractive_learning",
    }  # fmt: skip
    assert snap.pi_winner.dtype.kind == "i" and snap.monotony_event.dtype == bool
    with pytest.raises(ValueError, match="read-only"):
        snap.rr_weights[0, 0, 0] = 1.0
    before = snap.rr_weights.copy()
    brain.step(quiet(2))
    assert np.array_equal(snap.rr_weights, before)  # a copy, not a view


def test_snapshot_weights_follow_learning_and_monotony_events():
    # Snapshots share one weight copy between events: each must still show the weights
    # of its own step, before and after RR learning (an onset) and a monotony event (eq. 9).
    brain = make_brain("system1", seeds=[5], lambda0=3)
    brain.step(quiet())
    first = brain.snapshot()
    brain.step(touching([33]))  # a repulsive onset: RR learns in columns 10 and 11
    learned = brain.snapshot()
    assert np.array_equal(learned.rr_weights, brain.rr_weights)
    changed = np.argwhere(learned.rr_weights[0] != first.rr_weights[0])
    assert sorted(changed[:, 0]) == [10, 11]
    events = 0
    for _ in range(6):  # the contact ends, then three quiet iterations fire the event
        brain.step(quiet())
        snap = brain.snapshot()
        assert np.array_equal(snap.rr_weights, brain.rr_weights)
        events += int(snap.monotony_event[0])
    assert events >= 1
    assert not np.array_equal(snap.rr_weights, learned.rr_weights)


def test_write_row_gives_each_runs_snapshot_values():
    brain = make_brain("system2", batch=3, seeds=[1, 2, 3], lambda0=2)
    with pytest.raises(RuntimeError, match="no step"):
        brain.write_row(0, np.empty(8), np.empty((7, 22)))
    steps = [stack([quiet(), touching([20]), touching([40], "attractive")]), quiet(3), quiet(3)]
    for obs in steps:  # onsets of both classes, then a monotony event (λ = 2)
        brain.step(obs)
        snap = brain.snapshot()
        for b in range(3):
            scalars, bars = np.full(8, np.nan), np.full((7, 22), np.nan, dtype=np.float32)
            brain.write_row(b, scalars, bars)
            assert list(scalars) == [float(getattr(snap, f)[b]) for f in ROW_SCALARS]
            for k, f in enumerate(ROW_BARS):
                assert np.array_equal(bars[k], getattr(snap, f)[b].astype(np.float32)), f
    assert snap.monotony_event.any()  # the rows saw an event too


def test_repulsive_onset_learns_once_in_the_columns_holding_the_contact():
    brain = make_brain("system2", seeds=[11])
    w0, u0, rr0 = brain.pi_weights.copy(), brain.pi_potential.copy(), brain.rr_weights.copy()
    ci0, ar0 = brain.ci_weights.copy(), brain.ar_weights.copy()
    obs = touching([33, 34])  # position 33 is in columns 10 and 11, 34 in column 11
    brain.step(obs)
    assert brain.snapshot().repulsive_learning[0]
    x = obs["proximity"][[30, 31, 32, 33]], obs["proximity"][[33, 34, 35, 36]]
    changed = np.argwhere(np.any(brain.pi_weights != w0, axis=-1)[0])
    assert sorted(changed[:, 0]) == [10, 11]  # one neuron in each
    for (k, j), xk in zip(changed, x, strict=True):
        np.testing.assert_allclose(
            brain.pi_weights[0, k, j], w0[0, k, j] + 0.7 * (xk - w0[0, k, j])
        )
        assert brain.pi_potential[0, k, j] == pytest.approx(0.438)  # 0.06 + 0.7 (0.6 − 0.06)
        assert brain.pi_rate[0, k, j] == pytest.approx(0.42) and brain.proud[0, k, j]
        d2 = float(np.sum((xk - brain.pi_weights[0, k, j]) ** 2))
        y = 0.438 * np.exp(-d2 / 0.4)  # φ(0) = φ̂ = 0.4 in System 2
        assert brain.rr_weights[0, k, j] == pytest.approx(rr0[0, k, j] + 0.8 * y)
    assert np.sum(brain.pi_potential != u0) == 2 and brain.proud.sum() == 2
    assert np.sum(brain.rr_weights != rr0) == 2
    assert np.sum(np.any(brain.ci_weights != ci0, axis=-1)) == 2  # CI learns on any contact
    assert np.array_equal(brain.ar_weights, ar0)  # AR only on attractive contacts
    # The contact lasts: no new onset, no new learning.
    state = brain.state_arrays()
    brain.step(obs)
    assert not brain.snapshot().repulsive_learning[0]
    for name in ("pi_weights", "rr_weights", "ci_weights", "pi_potential"):
        assert np.array_equal(brain.state_arrays()[name], state[name]), name


def test_attractive_onset_teaches_ci_and_ar_only():
    brain = make_brain("system1", seeds=[4])
    before = brain.state_arrays()
    brain.step(touching([61], kind="attractive"))  # position 61: column 20 only
    snap = brain.snapshot()
    assert snap.attractive_learning[0] and not snap.repulsive_learning[0]
    after = brain.state_arrays()
    for name in ("pi_weights", "rr_weights", "pi_potential", "proud"):
        assert np.array_equal(after[name], before[name]), name
    k, j = 20, snap.ci_winner[0, 20]
    x_col = touching([61], "attractive")["colour"][60:64]
    w_old = before["ci_weights"][0, k, j]
    np.testing.assert_allclose(after["ci_weights"][0, k, j], w_old + 0.9 * (x_col - w_old))
    assert np.sum(after["ar_weights"] != before["ar_weights"]) == 1
    # y^CI after the update: the winner moved 90 % of the way to x.
    x = np.zeros(4)
    x[1] = touching([61], "attractive")["colour"][61]  # column 20 holds 60 … 63
    d2 = float(np.sum((x - after["ci_weights"][0, k, j]) ** 2))
    expect = before["ar_weights"][0, k, j] + 0.8 * np.exp(-d2 / 0.05)
    assert after["ar_weights"][0, k, j] == pytest.approx(expect)


def test_innate_override_keeps_its_first_sign_while_the_contact_lasts():
    brain = make_brain("system1", seeds=[2])
    assert brain.step(touching([45, 46]))[0] == -15.0  # left contact: turn right
    assert brain.step(touching([20, 21]))[0] == -15.0  # same episode, now on the right
    assert brain.step(touching([20, 21, 45]))[0] == -15.0
    brain.step(quiet())  # the episode ends
    assert brain.step(touching([20, 21]))[0] == 15.0  # a new episode on the right
    # An attractive contact never overrides (nothing seen: the actuator goes straight).
    fresh = make_brain("system1", seeds=[2])
    obs = touching([45], "attractive")
    obs["proximity"][:] = 0.0
    obs["colour"][:] = 0.0
    assert fresh.step(obs)[0] == 0.0


def test_system0_has_no_proud_set_fixed_beta_and_no_monotony():
    brain = make_brain("system0", seeds=[1], lambda0=50)
    stream = Stream(3, contact_rate=0.05, quiet_after=100)
    for _ in range(400):
        brain.step(stream.next())
        assert not brain.monotony_event[0]
    assert brain.proud.sum() == 0
    snap = brain.snapshot()
    assert snap.beta[0] == 1.1 and np.all(snap.activity == 1.0) and snap.lam[0] == 50
    assert snap.monotony_count[0] == 0
    assert brain.pi_potential.max() > 0.06  # it did learn


def test_system1_monotony_event_eq6_eq9_eq10_by_hand():
    brain = make_brain("system1", seeds=[1], lambda0=50, degree_of_activity=False)  # e ≡ 1
    brain.step(touching([10, 11]))  # an onset at iteration 0: learned RR weights, u
    for _ in range(49):
        brain.step(quiet())
        assert not brain.monotony_event[0]
    assert brain.snapshot().monotony_count[0] == 49
    u, rr = brain.pi_potential.copy(), brain.rr_weights.copy()
    brain.step(quiet())  # the 50th quiet iteration
    snap = brain.snapshot()
    assert brain.monotony_event[0] and snap.monotony_event[0] and snap.monotony_count[0] == 0
    np.testing.assert_allclose(brain.pi_potential, u * 0.91)  # 1 − η_m e = 1 − 0.09
    np.testing.assert_allclose(brain.rr_weights, rr * 0.35)  # 1 − η e = 1 − 0.65
    assert snap.beta[0] == 2.5 and snap.lam[0] == 60.0
    brain.step(quiet())
    assert brain.snapshot().beta[0] == pytest.approx(2.5 + 0.002 * (1.01 - 2.5))


def test_system2_differs_from_system1_only_in_adaptation():
    s1 = make_brain("system1", batch=2, seeds=[5, 6])
    s2_off = make_brain("system2", batch=2, seeds=[5, 6], adaptive_phi_theta=False)
    s2 = make_brain("system2", batch=2, seeds=[5, 6], adaptation_compares_match=True)
    streams = [Stream(1), Stream(2)]
    phis = []
    for _ in range(120):
        obs = stack([s.next() for s in streams])
        assert np.array_equal(s1.step(obs), s2_off.step(obs))
        s2.step(obs)
        phis.append(s2.snapshot().phi.copy())
        assert np.all(s1.snapshot().phi == 0.5) and np.all(s1.snapshot().theta == 0.63)
    for name, value in s1.state_arrays().items():
        assert np.array_equal(value, s2_off.state_arrays()[name]), name
    # φ changes only on iterations n ≡ 0 mod δ_T = 10.
    phis = np.array(phis)
    changed = np.flatnonzero(np.any(phis[1:] != phis[:-1], axis=1)) + 1
    assert len(changed) > 0 and all(n % 10 == 0 for n in changed)


def test_r20_match_switch_sees_what_the_literal_reading_cannot():
    half = quiet()
    half["proximity"][:] = 0.5  # close to some random prototype in every column
    literal = make_brain("system2", seeds=[9])
    match = make_brain("system2", seeds=[9], adaptation_compares_match=True)
    for _ in range(30):
        literal.step(half)
        match.step(half)
    # Outputs are at most u = 0.06 < ȳ_b: ν = 22 > ν̄, the slow case, φ stays at φ̂.
    assert literal.snapshot().phi[0] == 0.4 and literal.snapshot().theta[0] == 0.63
    # Matches exceed ȳ_a in many columns: ψ > ψ̄, φ and Θ narrow.
    assert match.snapshot().phi[0] < 0.05 and match.snapshot().theta[0] == 0.2


def test_r12b_literal_reading_fills_the_proud_set_without_contacts():
    stream = Stream(8, contact_rate=0.0)
    default = make_brain("system1", seeds=[3])
    literal = make_brain("system1", seeds=[3], proud_from_learning_only=False)
    for _ in range(300):
        obs = stream.next()
        default.step(obs)
        literal.step(obs)
    assert default.proud.sum() == 0
    assert literal.proud.sum() > 22 * 6  # most neurons have reasoned once


def test_colour_seen_is_needed_for_attraction():
    brain = make_brain("system1", seeds=[0], ar_weight_high=1.0, beta_a=0.0)
    obs = quiet()
    brain.step(obs)
    assert np.all(brain.snapshot().ar_output == 0)
    obs["colour"][40:44] = WALL
    brain.step(obs)
    seen = np.flatnonzero(brain.snapshot().ar_output[0])
    assert set(seen) <= {13, 14} and len(seen) > 0  # columns holding positions 40-43
