"""Colours of the recording: object classes, events, and what a ray sees."""

from __future__ import annotations

import numpy as np
from matplotlib.colors import hsv_to_rgb

REPULSIVE = (70, 110, 230)  # walls and obstacles: blue, as in the paper's figures
ATTRACTIVE = (240, 200, 30)  # active targets: yellow
CONSUMED = (150, 150, 150)  # targets consumed until another capture (MODEL R8): grey
ROBOT = (230, 90, 60)
TRAJECTORY = (230, 90, 60, 110)
NOTHING_SEEN = (90, 90, 90)  # a ray with no hit within range

#: Marks and text-log colours of the three event kinds (MODEL R7, §6).
EVENT_COLOURS = {
    "collision": (220, 40, 40),
    "capture": (40, 180, 70),
    "monotony": (190, 70, 210),
}

OBJECT_CLASS_COLOURS = {"repulsive": REPULSIVE, "attractive": ATTRACTIVE}


def _code_to_rgb(codes: np.ndarray) -> np.ndarray:
    hue = np.clip((codes - 0.2) / 0.8, 0.0, 1.0)
    hsv = np.stack([hue, np.ones_like(hue), np.ones_like(hue)], axis=-1)
    rgb = np.rint(hsv_to_rgb(hsv) * 255.0).astype(np.uint8)
    rgb[codes <= 0.0] = NOTHING_SEEN
    return rgb


#: Colour codes seen are few (one per object colour): remember their RGB.
_SEEN: dict[float, np.ndarray] = {}


def ray_colours(colour_codes: np.ndarray) -> np.ndarray:
    """RGB (uint8, shape (..., 3)) of what each ray sees, from its colour code c_i.

    Inverts the colour sensor's code (MODEL R4): c_i = 0.2 + 0.8·hue, so a ray
    is drawn in the (fully saturated) hue it senses; c_i = 0 (nothing within
    range) is drawn dark grey. Blue walls give blue rays, yellow targets yellow.
    """
    codes = np.asarray(colour_codes, dtype=np.float64)
    values, inverse = np.unique(codes, return_inverse=True)
    if len(values) > 64:  # not a handful of object colours: convert them all
        return _code_to_rgb(codes)
    missing = [v for v in values.tolist() if v not in _SEEN]
    if len(_SEEN) + len(missing) > 4096:  # bounded, whatever the worlds' colours
        _SEEN.clear()
        missing = values.tolist()
    if missing:
        for value, rgb in zip(missing, _code_to_rgb(np.array(missing)), strict=True):
            _SEEN[value] = rgb
    table = np.array([_SEEN[v] for v in values.tolist()], dtype=np.uint8)
    return table[inverse.reshape(codes.shape)]
