"""R21 second-layer wiring: the inner product of a neuron reading one or both columns."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from antnav.brain import BrainConfig
from antnav.brain.second_layer import WIRINGS, inner_product


def test_own_wiring_is_eq7s_single_product():
    s = inner_product(np.array([0.5, 0.0]), np.array([0.4, 3.0]))
    np.testing.assert_array_equal(s, [0.2, 0.0])  # 0.5 · 0.4; a silent winner gives 0


def test_both_wiring_adds_the_other_columns_product():
    # RR neuron: PI winner 0.5 through 0.4, CI winner 0.8 through 0.25: 0.2 + 0.2.
    s = inner_product(np.array([0.5]), np.array([0.4]), np.array([0.8]), np.array([0.25]))
    assert s[0] == pytest.approx(0.4)
    # Either order gives the same bits (AR's own term is its CI one; R21 writes PI first).
    a = inner_product(np.array([0.3]), np.array([0.7]), np.array([0.9]), np.array([0.11]))
    b = inner_product(np.array([0.9]), np.array([0.11]), np.array([0.3]), np.array([0.7]))
    assert a[0] == b[0] == pytest.approx(0.21 + 0.099)


def test_the_wirings_are_the_config_choices():
    field = {f.name: f for f in dataclasses.fields(BrainConfig)}["second_layer_wiring"]
    assert field.metadata["choices"] == WIRINGS and field.default == "own"
