"""AR repertoire: output needs colour seen, Hebbian learning (MODEL R17)."""

from __future__ import annotations

import numpy as np

from antnav.brain import BrainConfig
from antnav.brain import attraction_repertoire as ar

C = BrainConfig()


def test_output_by_hand():
    s = np.array([0.1, 0.5, 1.2, 0.5])
    seen = np.array([True, True, True, False])
    # clip(1.3 (s − 0.2), 0, 1), and 0 where nothing is seen.
    np.testing.assert_allclose(ar.output(s, seen, C), [0.0, 0.39, 1.0, 0.0])


def test_hebbian_by_hand():
    w = ar.hebbian(np.array([0.05, 4.5]), np.array([0.9, 0.9]), C)
    np.testing.assert_allclose(w, [0.77, 5.0])  # 0.05 + 0.8 · 0.9; capped at 5


def test_sees_colour_per_column():
    colour = np.zeros((2, 67))
    colour[0, 3] = 0.3333  # position 3: columns 0 and 1
    colour[1, 64] = 1e-300  # tiny but not zero: column 21
    seen = ar.sees_colour(colour)
    assert list(np.flatnonzero(seen[0])) == [0, 1]
    assert list(np.flatnonzero(seen[1])) == [21]
