"""The one colour key of every figure, recording and video legend: the paper's (MODEL §10).

The paper's key (§II): "a green semicircle and a black line represent the robot and its
trajectory; and blue and yellow polygons represent repulsive and attractive objects,
respectively. Repulsive contacts (collisions) are marked with small green circles and
attractive contacts with red ones." Its learning-evolution figures (Figs. 6, 8, 10, 12)
draw the cumulative collisions blue, the captures yellow and monotony events as vertical
lines. What the paper does not draw gets a neutral grey.

Colours are 8-bit RGB tuples; :func:`mpl` gives matplotlib's 0–1 floats.
"""

from __future__ import annotations

REPULSIVE = (31, 119, 180)
"""Walls and obstacles: blue (matplotlib's tab:blue)."""
ATTRACTIVE = (255, 215, 0)
"""Active targets: yellow (gold)."""
CONSUMED = (150, 150, 150)
"""A target consumed until another capture (MODEL R8): grey, not in the paper."""
ROBOT = (0, 150, 0)
"""The robot: green."""
TRAJECTORY = (0, 0, 0)
"""Its trajectory: black."""
COLLISION = (0, 128, 0)
"""Collision marks: green circles (matplotlib's "green")."""
CAPTURE = (255, 0, 0)
"""Capture marks: red circles ("red")."""
MONOTONY = (115, 115, 115)
"""Monotony events: grey (vertical lines in the learning evolution)."""

EVENT_MARKS = {"collision": COLLISION, "capture": CAPTURE, "monotony": MONOTONY}
"""Where an event happened, in the world: the paper's marks."""
EVENT_CURVES = {"collision": REPULSIVE, "capture": ATTRACTIVE, "monotony": MONOTONY}
"""Cumulative counts over time: the paper's learning-evolution lines."""

BACKGROUND = (245, 245, 245)
"""Behind the world's views: light, like the paper's figures, so black and yellow show."""


def mpl(rgb: tuple[int, int, int]) -> tuple[float, float, float]:
    """The colour as matplotlib's (r, g, b) floats in [0, 1]."""
    return tuple(c / 255.0 for c in rgb)
