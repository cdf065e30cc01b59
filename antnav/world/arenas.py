"""The MJCF of a world family, built in code with dm_control.mjcf (MODEL R25, R9).

As dm_control's locomotion arenas do, each builder makes an ``mjcf.RootElement`` and adds
its default classes, geoms and bodies through the element API; the result goes through the
same assembly as a world file (antnav.world.assembly). At the defaults the elements, names,
classes, order and numbers are those of ``models/worlds/empty.xml`` and ``risky.xml``, so
the compiled model is theirs geom for geom (tests/world/test_arenas.py).

Geometry is computed in u (MODEL R1) and written in metres. Where today's file holds a
rounded value of a trigonometric position (risky's 210° arm, the corner target), the builder
starts from the file's number and adds the exact displacement the parameters cause, so the
default stays the file's to the last bit and any other value is exact up to that rounding
(< 3·10⁻⁵ u).
"""

from __future__ import annotations

import math

from dm_control import mjcf

from antnav.world.families import (
    BLOCK_WIDTH,
    RISKY_PLACES,
    WALL_THICKNESS,
    EmptyParams,
    FamilyParams,
    RiskyParams,
)
from antnav.world.scale import metres

REPULSIVE_RGBA = (0.1, 0.2, 0.9, 1.0)
TARGET_RGBA = (0.95, 0.85, 0.1, 1.0)
HALF_HEIGHT_M = 0.05
"""Half height of walls and targets, and the height of their centres, m: they cross the
sensor plane at z = 0.05 m."""
FLOOR_MARGIN = 5.0
"""The floor reaches this far beyond the walls' inner faces, u."""


def _m(*values_u: float) -> list[float]:
    return [metres(v) for v in values_u]


def _root(name: str, target_side: float) -> tuple[mjcf.RootElement, object, object]:
    """Root with the two default classes of every shipped world (MODEL R5)."""
    root = mjcf.RootElement(model=name)
    repulsive = root.default.add("default", dclass="repulsive")
    repulsive.geom.type = "box"
    repulsive.geom.rgba = REPULSIVE_RGBA
    attractive = root.default.add("default", dclass="attractive")
    attractive.geom.type = "box"
    half = target_side / 2.0
    attractive.geom.size = [metres(half), metres(half), HALF_HEIGHT_M]
    attractive.geom.rgba = TARGET_RGBA
    return root, repulsive, attractive


def _starts(root, poses_u: list[tuple[float, float, float]]) -> None:
    """Three start poses (x u, y u, heading degrees) as ``start_K`` numerics (MODEL R9)."""
    for k, (x, y, heading) in enumerate(poses_u):
        root.custom.add("numeric", name=f"start_{k}", data=[metres(x), metres(y), heading])


def _room(root, repulsive, side: float):
    """Light, floor and the four outer walls whose inner faces are at ±L/2 (u)."""
    half = side / 2.0
    root.worldbody.add("light", name="sun", pos=[0, 0, 5], dir=[0, 0, -1], directional=True)
    floor = metres(half + FLOOR_MARGIN)
    root.worldbody.add(
        "geom",
        name="floor",
        type="plane",
        size=[floor, floor, 0.1],
        rgba=(0.85, 0.85, 0.85, 1.0),
    )
    walls = root.worldbody.add("body", name="walls", childclass=repulsive)
    t = WALL_THICKNESS
    centre = half + t / 2.0
    # North and south walls cover the corners; east and west fit between them.
    for name, pos, size in (
        ("wall_north", (0.0, centre), (half + t, t / 2.0)),
        ("wall_south", (0.0, -centre), (half + t, t / 2.0)),
        ("wall_east", (centre, 0.0), (t / 2.0, half)),
        ("wall_west", (-centre, 0.0), (t / 2.0, half)),
    ):
        walls.add(
            "geom",
            name=name,
            pos=[*_m(*pos), HALF_HEIGHT_M],
            size=[*_m(*size), HALF_HEIGHT_M],
        )
    return walls


def _target(root, attractive, name: str, x_m: float, y_m: float) -> None:
    """One target: a mocap body holding one geom of class attractive (MODEL R8)."""
    body = root.worldbody.add(
        "body", name=name, mocap=True, pos=[x_m, y_m, HALF_HEIGHT_M], childclass=attractive
    )
    body.add("geom", name=name)


def empty_arena(params: EmptyParams) -> mjcf.RootElement:
    """`empty` (paper Fig. 1): walls and the targets at their fractions of L (MODEL R25)."""
    side = params.arena_side
    root, repulsive, attractive = _root("empty", params.target_side)
    third = 3 * side / 10
    _starts(root, [(0.0, 0.0, 90.0), (-third, -third, 45.0), (third, third, -135.0)])
    _room(root, repulsive, side)
    for k, (fx, fy) in enumerate(params.targets):
        _target(root, attractive, f"target_{k}", metres(fx * side), metres(fy * side))
    return root


#: risky's corner at the defaults, as today's file writes it (m): the 210° arm's centre and
#: the corner target's centre (rounded there to 5 and 4 decimals).
_FILE_ARM_A_M = (0.78864, 1.3625)
_FILE_CORNER_TARGET_M = (0.95, 1.1670)


def corner_layout(params: RiskyParams) -> dict[str, tuple[float, float]]:
    """Exact corner geometry in u: apex, the free arm's centre, the corner target's centre."""
    side, t = params.arena_side, WALL_THICKNESS
    apex = (3 * side / 10, 2 * side / 5)
    arm = side / 4
    toward = math.radians(270.0 - params.corner_angle)
    along = (arm - t / 2.0) / 2.0  # the arm runs from t/2 beyond the apex to arm from it
    arm_a = (apex[0] + along * math.cos(toward), apex[1] + along * math.sin(toward))
    half_angle = math.radians(params.corner_angle / 2.0)
    # As far from each arm's centre line as today: half the wall, the target's reach, and
    # today's clearance 2 − √2 u (2.5 u at target side 2).
    reach = t / 2.0 + params.target_side / math.sqrt(2.0) + (2.0 - math.sqrt(2.0))
    bisector = math.radians(270.0 - params.corner_angle / 2.0)
    distance = reach / math.sin(half_angle)
    target = (apex[0] + distance * math.cos(bisector), apex[1] + distance * math.sin(bisector))
    return {"apex": apex, "arm_a": arm_a, "corner_target": target}


def _anchored(file_m: tuple[float, float], now_u, default_u) -> tuple[float, float]:
    """The file's value plus the displacement from the defaults (see the module docstring)."""
    return tuple(f + metres(n - d) for f, n, d in zip(file_m, now_u, default_u, strict=True))


def risky_arena(params: RiskyParams) -> mjcf.RootElement:
    """`risky` (paper Fig. 2): the room, the corridor, the corner and 2–6 targets (R25)."""
    side, t, s = params.arena_side, WALL_THICKNESS, params.target_side
    width, gap = params.corridor_width, params.gap_beside_block
    half = side / 2.0
    root, repulsive, attractive = _root("risky", s)
    corner_start = 3 * side / 8
    _starts(
        root, [(-side / 4, side / 8, 0.0), (0.0, 0.0, 90.0), (-corner_start, corner_start, -45.0)]
    )
    walls = _room(root, repulsive, side)

    # corridor: the long wall's south face is `width` from the outer wall's inner face
    west, east = -7 * side / 20, side / 4
    walls.add(
        "geom",
        name="wall_corridor",
        pos=[*_m((west + east) / 2.0, -half + width + t / 2.0), HALF_HEIGHT_M],
        size=[*_m((east - west) / 2.0, t / 2.0), HALF_HEIGHT_M],
    )
    # the block stands on the outer wall (from its middle) and leaves `gap` to the long wall
    bottom, top = -half - t / 2.0, -half + width - gap
    walls.add(
        "geom",
        name="obstacle_block",
        pos=[*_m(-3 * side / 40, (bottom + top) / 2.0), HALF_HEIGHT_M],
        size=[*_m(BLOCK_WIDTH / 2.0, (top - bottom) / 2.0), HALF_HEIGHT_M],
    )
    # corner: arm a toward 270° − angle (a box along x turned by 90° − angle), arm b toward 270°
    corner, default = corner_layout(params), corner_layout(RiskyParams())
    apex, arm = corner["apex"], side / 4
    arm_a = _anchored(_FILE_ARM_A_M, corner["arm_a"], default["arm_a"])
    walls.add(
        "geom",
        name="wall_corner_a",
        pos=[*arm_a, HALF_HEIGHT_M],
        size=[*_m((arm + t / 2.0) / 2.0, t / 2.0), HALF_HEIGHT_M],
        euler=[0, 0, 90.0 - params.corner_angle],
    )
    walls.add(
        "geom",
        name="wall_corner_b",
        pos=[*_m(apex[0], (apex[1] + t / 2.0 + apex[1] - arm) / 2.0), HALF_HEIGHT_M],
        size=[*_m(t / 2.0, (arm + t / 2.0) / 2.0), HALF_HEIGHT_M],
    )

    for name, centre_m in risky_places(params).items():
        _target(root, attractive, name, *centre_m)
    return root


def risky_places(params: RiskyParams) -> dict[str, tuple[float, float]]:
    """The centres (m) of risky's targets: the first ``target_places`` of RISKY_PLACES.

    In u, with L the arena side, w the corridor width, s the target side, t = 1 u the wall:

    - ``target_corner``: on the corner's bisector, 0.5 + s/√2 + (2 − √2) u from each arm's
      centre line (:func:`corner_layout`; at the defaults the file's rounded value);
    - ``target_corridor``: (−L/5, −L/2 + w/2), mid-corridor;
    - ``target_long_wall``: (0, −L/2 + w + t + 1 + s/2), 1 u north of the long wall;
    - ``target_arm``: (0.3 L + t/2 + 1.5 + s/2, 0.4 L − 0.7 · L/4), 1.5 u east of the 270°
      arm at 0.7 of its length;
    - ``target_mouth``: (L/4 + 1 + s/2, −L/2 + w/2), on the corridor's centre line 1 u east
      of the long wall's east end (x = L/4): the corridor's east mouth;
    - ``target_open``: (0.35 L, (−L/2 + w + t + 0.15 L) / 2), open floor in the south-east:
      midway in y between the long wall's north face and the 270° arm's south end (0.15 L),
      east of the long wall's end and of the corner target (whose east edge stays west of
      0.3 L − 1 u), 0.15 L from the east wall's inner face (at the defaults (14, −3.5), 6 u
      from the east wall, 9.5 u below the arm's end).
    """
    side, t, s = params.arena_side, WALL_THICKNESS, params.target_side
    width, half = params.corridor_width, params.arena_side / 2.0
    corner, default = corner_layout(params), corner_layout(RiskyParams())
    apex, arm = corner["apex"], side / 4
    corridor_y = -half + width / 2.0
    centres_u = {
        "target_corridor": (-side / 5, corridor_y),
        "target_long_wall": (0.0, -half + width + t + 1.0 + s / 2.0),
        "target_arm": (apex[0] + t / 2.0 + 1.5 + s / 2.0, apex[1] - 7 * arm / 10),
        "target_mouth": (side / 4 + 1.0 + s / 2.0, corridor_y),
        "target_open": (7 * side / 20, (-half + width + t + 3 * side / 20) / 2.0),
    }
    places = {}
    for name in RISKY_PLACES[: params.target_places]:
        if name == "target_corner":
            corner_m = corner["corner_target"], default["corner_target"]
            places[name] = _anchored(_FILE_CORNER_TARGET_M, *corner_m)
        else:
            places[name] = tuple(_m(*centres_u[name]))
    return places


def build_arena(params: FamilyParams) -> mjcf.RootElement:
    """The MJCF tree of a family world from its parameters (MODEL R25)."""
    if isinstance(params, EmptyParams):
        return empty_arena(params)
    if isinstance(params, RiskyParams):
        return risky_arena(params)
    raise TypeError(f"no arena builder for {type(params).__name__}")
