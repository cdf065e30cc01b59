"""Ray colours invert the colour sensor's code (MODEL R4)."""

from __future__ import annotations

import numpy as np

from antnav.recording import palette


def test_blue_and_yellow_codes_give_blue_and_yellow_rays():
    blue = 0.2 + 0.8 * (2 / 3)  # hue 2/3
    yellow = 0.2 + 0.8 * (1 / 6)  # hue 1/6
    rgb = palette.ray_colours(np.array([blue, yellow]))
    assert rgb.dtype == np.uint8
    assert rgb.tolist() == [[0, 0, 255], [255, 255, 0]]


def test_nothing_seen_is_grey():
    rgb = palette.ray_colours(np.array([0.0, 0.2]))
    assert tuple(rgb[0]) == palette.NOTHING_SEEN
    assert rgb[1].tolist() == [255, 0, 0]  # code 0.2 is hue 0: red, something was seen


def test_colours_keep_the_batch_shape():
    assert palette.ray_colours(np.zeros((4, 67))).shape == (4, 67, 3)


def test_many_distinct_codes_give_the_same_colours_as_few():
    codes = np.linspace(0.0, 1.0, 500)
    many = palette.ray_colours(codes)
    few = np.concatenate([palette.ray_colours(codes[i : i + 10]) for i in range(0, 500, 10)])
    assert np.array_equal(many, few)
