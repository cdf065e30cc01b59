"""Where collisions happen: each world family cut into named regions (issue 25).

A partition of the plane, derived from the family's own parameters (MODEL R25; so it follows
``--world-param`` and a suite's ``[world_params]``) with the same formulas the world is built
from (antnav.world.arenas): every position gets exactly one region, the first of
:data:`RISKY_REGIONS` (or :data:`EMPTY_REGIONS`) whose test it passes, the last one
("open floor") catching the rest. Lengths in u; the robot's radius is 1 u.

risky (paper Fig. 2):

- corner inside: within L/4 of the corner's apex (0.3 L, 0.4 L) and between its two arms'
  directions (270° − corner_angle and 270°): the wedge the corner target sits in;
- corner arms: within :data:`NEAR` of either arm's centre line (apex to L/4 along it);
- block gap: beside the block (its 2 u width plus the robot's radius each side), south of
  the long wall's centre line;
- corridor mouths: within corridor_width / 2 of either end of the long wall (x), south of
  its centre line: the ends, half inside the corridor, half beyond;
- corridor: the rest between the long wall's ends, south of its centre line;
- arena corners: within :data:`CORNER` of two outer walls' inner faces;
- open walls: within NEAR of an outer wall's inner face or of the long wall's north face;
- open floor: everything else.

empty (paper Fig. 1): target surround (within NEAR of a target's edge), arena corners, open
walls, open floor.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from antnav.world.families import BLOCK_WIDTH, WALL_THICKNESS, EmptyParams, RiskyParams

__all__ = [
    "CORNER",
    "EMPTY_REGIONS",
    "NEAR",
    "RISKY_REGIONS",
    "ROBOT_RADIUS",
    "Regions",
    "regions_of",
]

ROBOT_RADIUS = 1.0
"""u (the robot's diameter is 2 u, MODEL R1)."""
NEAR = 3.0
"""u: a robot centre this close to a wall's face is within 2 u of touching it."""
CORNER = 5.0
"""u: an arena corner reaches this far along both walls."""

RISKY_REGIONS = (
    "corner inside",
    "corner arms",
    "block gap",
    "corridor mouths",
    "corridor",
    "arena corners",
    "open walls",
    "open floor",
)
EMPTY_REGIONS = ("target surround", "arena corners", "open walls", "open floor")


def _segment_distance(xy: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance (u) from each point of ``xy`` (n, 2) to the segment a–b."""
    ab = b - a
    t = np.clip(((xy - a) @ ab) / float(ab @ ab), 0.0, 1.0)
    return np.hypot(*(xy - (a + t[:, None] * ab)).T)


@dataclass(frozen=True)
class Regions:
    """A world family's partition into named regions (module docstring)."""

    family: str
    names: tuple[str, ...]
    params: object  # RiskyParams | EmptyParams

    def label(self, xy) -> np.ndarray:
        """The region index (into ``names``) of each position, (n,) int8; xy (n, 2) u."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        tests = self._risky(xy) if self.family == "risky" else self._empty(xy)
        out = np.full(len(xy), len(self.names) - 1, dtype=np.int8)
        done = np.zeros(len(xy), dtype=bool)
        for k, mask in enumerate(tests):
            here = mask & ~done
            out[here] = k
            done |= here
        return out

    def _outer(self, xy) -> tuple[np.ndarray, np.ndarray]:
        half = self.params.arena_side / 2.0
        ax, ay = np.abs(xy[:, 0]), np.abs(xy[:, 1])
        corners = (ax >= half - CORNER) & (ay >= half - CORNER)
        walls = (ax >= half - NEAR) | (ay >= half - NEAR)
        return corners, walls

    def _risky(self, xy) -> list[np.ndarray]:
        p, t = self.params, WALL_THICKNESS
        side, half = p.arena_side, p.arena_side / 2.0
        x, y = xy[:, 0], xy[:, 1]
        # corner (antnav.world.arenas.corner_layout): apex, two arms L/4 long
        apex = np.array([3 * side / 10, 2 * side / 5])
        arm = side / 4
        dirs = [math.radians(270.0 - p.corner_angle), math.radians(270.0)]
        ends = [apex + arm * np.array([math.cos(d), math.sin(d)]) for d in dirs]
        rel = xy - apex
        angle = np.degrees(np.arctan2(rel[:, 1], rel[:, 0])) % 360.0
        inside = (
            (np.hypot(rel[:, 0], rel[:, 1]) <= arm)
            & (angle > 270.0 - p.corner_angle)
            & (angle < 270.0)
        )
        arms = (
            np.minimum(_segment_distance(xy, apex, ends[0]), _segment_distance(xy, apex, ends[1]))
            <= NEAR
        )
        # corridor (antnav.world.arenas.risky_arena): long wall from −0.35 L to 0.25 L
        west, east = -7 * side / 20, side / 4
        centre_line = -half + p.corridor_width + t / 2.0
        south = y < centre_line
        block = -3 * side / 40
        reach = BLOCK_WIDTH / 2.0 + ROBOT_RADIUS
        gap = south & (np.abs(x - block) <= reach)
        mouth_reach = p.corridor_width / 2.0
        mouths = south & ((np.abs(x - west) <= mouth_reach) | (np.abs(x - east) <= mouth_reach))
        corridor = south & (x >= west) & (x <= east)
        corners, walls = self._outer(xy)
        north_face = centre_line + t / 2.0
        long_wall = (x >= west) & (x <= east) & (y >= centre_line) & (y <= north_face + NEAR)
        return [inside, arms, gap, mouths, corridor, corners, walls | long_wall]

    def _empty(self, xy) -> list[np.ndarray]:
        p = self.params
        side = p.arena_side
        reach = p.target_side / 2.0 + NEAR
        near_target = np.zeros(len(xy), dtype=bool)
        for fx, fy in p.targets:
            dx, dy = np.abs(xy[:, 0] - fx * side), np.abs(xy[:, 1] - fy * side)
            near_target |= (dx <= reach) & (dy <= reach)
        corners, walls = self._outer(xy)
        return [near_target, corners, walls]


def regions_of(world: str, params: dict | None) -> Regions | None:
    """The regions of a family world (``world`` "risky" or "empty", ``params`` its
    parameters as in world.json or a suite's ``[world_params]``); None for any other world
    (``rich``, an MJCF file: no geometry to derive them from)."""
    if world == "risky":
        return Regions("risky", RISKY_REGIONS, RiskyParams.from_dict(params or {}))
    if world == "empty":
        return Regions("empty", EMPTY_REGIONS, EmptyParams.from_dict(params or {}))
    return None
