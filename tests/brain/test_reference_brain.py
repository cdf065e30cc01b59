"""The brain's modules are the code that runs: a reference brain built only from them
(reference_brain.py, one run, unbatched, the paper's equations one by one) equals the fused,
batched ``Brain.step`` bit for bit over a long synthetic stream."""

from __future__ import annotations

import numpy as np
import pytest

from antnav.brain import make_brain, preset

from .reference_brain import ReferenceBrain
from .synthetic import WALL, Stream

STEPS = 4000
LAMBDA0 = 60  # λ(0) lowered from 2300 so that quiet stretches end in monotony events


class Scenes:
    """Stretches of 500 iterations, busy then quiet. Busy: random scenes with contact
    episodes of both classes (:class:`synthetic.Stream`) and, now and then, the same wide
    wall touched again (positions 21-45), so PI neurons learn it well, their outputs pass
    ȳ_a and System 2 narrows φ and Θ (eq. 11-12). Quiet: no contact, monotony events."""

    def __init__(self, seed: int):
        self.stream = Stream(seed, contact_rate=0.03)
        self.rng = np.random.default_rng(seed + 1)
        self.familiar = 0
        self.n = 0

    def next(self) -> dict[str, np.ndarray]:
        busy = (self.n // 500) % 2 == 0
        self.stream.rate = 0.03 if busy else 0.0
        obs = self.stream.next()
        if self.familiar == 0 and busy and self.rng.random() < 0.02:
            self.familiar = 4
        if self.familiar:
            self.familiar -= 1
            for value in obs.values():
                value[:] = 0.0
            obs["proximity"][21:46] = 1.0
            obs["colour"][21:46] = WALL
            obs["contact_repulsive"][21:46] = 1.0
        self.n += 1
        return obs


SNAPSHOT_FIELDS = (
    "pi_winner pi_output ci_winner ci_output rr_output ar_output activity beta phi theta lam "
    "monotony_count monotony_event repulsive_learning attractive_learning"
).split()


@pytest.mark.parametrize(
    ("system", "overrides"),
    [
        ("system0", {}),
        ("system1", {}),
        ("system2", {}),
        ("system2", {"adaptation_compares_match": True, "proud_from_learning_only": False}),
    ],
)
def test_the_reference_brain_equals_brain_step_bit_for_bit(system, overrides):
    overrides = {"lambda0": LAMBDA0, **overrides}
    brain = make_brain(system, seeds=[7], **overrides)
    reference = ReferenceBrain(preset(system, **overrides), seed=7)
    scenes = Scenes(11)
    seen = dict.fromkeys(("repulsive", "attractive", "monotony", "narrow", "widen", "innate"), 0)
    for n in range(STEPS):
        obs = scenes.next()
        delta = brain.step(obs)[0]
        assert delta == reference.step(obs), n
        snap = brain.snapshot()
        for name in SNAPSHOT_FIELDS:
            assert np.array_equal(getattr(snap, name)[0], reference.last[name]), (n, name)
        last = reference.last
        seen["repulsive"] += last["repulsive_learning"]
        seen["attractive"] += last["attractive_learning"]
        seen["monotony"] += last["monotony_event"]
        seen["innate"] += bool(obs["contact_repulsive"].any()) and delta != 0.0
        if n and n % 10 == 0 and system == "system2":
            seen["narrow"] += last["theta"] == preset(system).theta_tilde
            seen["widen"] += last["theta"] != preset(system).theta_tilde
    final = brain.state_arrays()
    for name, value in reference.state_arrays().items():
        assert np.array_equal(final[name][0], value), name

    # The stream exercised what is compared: learning on both classes, the innate turn,
    # monotony events (Systems 1, 2), proud neurons, and both of System 2's φ, Θ cases.
    assert seen["repulsive"] > 50 and seen["attractive"] > 20 and seen["innate"] > 50
    if system == "system0":
        assert seen["monotony"] == 0 and not final["proud"].any()
    else:
        assert seen["monotony"] >= 5 and final["proud"].any()
    if system == "system2":
        assert seen["narrow"] >= 5 and seen["widen"] >= 5, seen
