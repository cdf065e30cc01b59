"""Worlds: an MJCF file chosen by name or path, validated once, described for drawing (MODEL R9).

The world-file conventions (object classes, floor, start poses) are in
:mod:`antnav.world.mjcf.conventions`.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import mujoco
import numpy as np
from scipy.spatial import ConvexHull

from antnav.world.assembly import build_model
from antnav.world.errors import WorldError, WorldParamError  # noqa: F401 (re-exported)
from antnav.world.families import FAMILIES, FamilyParams, family_params, no_params_error
from antnav.world.mjcf.conventions import ATTRACTIVE, REPULSIVE
from antnav.world.robot import MODELS_DIR
from antnav.world.scale import metres, units
from antnav.world.vocabulary import N_STARTS, is_world_path

WORLDS_DIR = MODELS_DIR / "worlds"


@dataclasses.dataclass(frozen=True, eq=False)
class WorldObject:
    """One repulsive geom or one target (mocap body), for drawing.

    ``footprint`` is the closed top-view outline, (N, 2) in u, world frame (first point
    repeated last); for a target it is the outline at its initial place.
    """

    name: str
    cls: str
    footprint: np.ndarray
    rgba: tuple[float, float, float, float]


@dataclasses.dataclass(frozen=True, eq=False)
class WorldSpec:
    """A validated world (MODEL R9): what runs, figures and recordings need to know of it."""

    name: str
    path: Path | None
    """The MJCF file; None for a family world built in code (MODEL R25)."""
    starts: list[tuple[float, float, float]]
    """(x u, y u, heading degrees) per start pose, three of them (MODEL R9)."""
    objects: list[WorldObject]
    bounds: tuple[float, float, float, float]
    """xmin, xmax, ymin, ymax of all objects, in u."""
    params: FamilyParams | None = None
    """A family world's parameters, every one (MODEL R25); None for a world file."""

    @property
    def source(self) -> Path | FamilyParams:
        """What the model is built from: the family's parameters, else the file."""
        return self.params if self.params is not None else self.path

    @property
    def target_names(self) -> list[str]:
        """Names of the targets (attractive objects) in spec order (MODEL R8)."""
        return [o.name for o in self.objects if o.cls == ATTRACTIVE]


def known_worlds() -> list[str]:
    """Names of the worlds shipped in ``antnav/models/worlds``."""
    return sorted(p.stem for p in WORLDS_DIR.glob("*.xml"))


def resolve_world(world: str | Path) -> Path:
    """The MJCF file of ``world``: a name in ``antnav/models/worlds`` or a path (MODEL R9)."""
    text = str(world)
    if is_world_path(world):
        path = Path(world).expanduser()
        if path.is_dir():
            raise WorldError(f"world file {path} is a directory, not an MJCF file")
        if not path.is_file():
            raise WorldError(f"world file {path} does not exist")
        return path.resolve()
    path = WORLDS_DIR / f"{text}.xml"
    if not path.is_file():
        raise WorldError(
            f"unknown world {text!r}: known worlds are {', '.join(known_worlds())} "
            f"(files in {WORLDS_DIR}); or give the path of an MJCF world file"
        )
    return path


def read_starts(model, path: Path) -> list[tuple[float, float, float]]:
    """The world's start poses from ``<numeric name="start_K">`` as (x u, y u, heading deg)."""
    found: dict[int, np.ndarray] = {}
    for i in range(model.nnumeric):
        name = model.numeric(i).name
        if not name.startswith("start"):
            continue
        suffix = name[len("start_") :]
        if not name.startswith("start_") or not suffix.isdigit() or int(suffix) >= N_STARTS:
            raise WorldError(
                f"{path}: start pose {name!r} is not one of "
                f"{', '.join(f'start_{k}' for k in range(N_STARTS))}"
            )
        found[int(suffix)] = np.asarray(model.numeric(i).data, dtype=float)
    missing = [f"start_{k}" for k in range(N_STARTS) if k not in found]
    if missing:
        raise WorldError(
            f"{path}: missing start pose(s) {', '.join(missing)}: declare "
            f'<custom><numeric name="start_K" data="x y heading"/></custom> for K = '
            f"{', '.join(map(str, range(N_STARTS)))} (x, y in metres, heading in degrees)"
        )
    starts = []
    for k in range(N_STARTS):
        data = found[k]
        if data.shape != (3,) or not np.all(np.isfinite(data)):
            raise WorldError(
                f"{path}: start pose 'start_{k}' must be three finite numbers "
                f'"x y heading" (metres, metres, degrees), got {data.tolist()}'
            )
        starts.append((units(float(data[0])), units(float(data[1])), float(data[2])))
    return starts


_CIRCLE = np.linspace(0.0, 2.0 * math.pi, 48, endpoint=False)
_SPHERE = np.array(
    [
        (math.cos(a) * math.cos(b), math.sin(a) * math.cos(b), math.sin(b))
        for a in _CIRCLE[::2]
        for b in np.linspace(-math.pi / 2, math.pi / 2, 13)
    ]
)


def geom_points(model, data, geom_id: int) -> np.ndarray:
    """Points of a geom's surface (M, 3) in metres, world frame, enough for its convex hull."""
    size = model.geom_size[geom_id]
    kind = model.geom_type[geom_id]
    if kind == mujoco.mjtGeom.mjGEOM_BOX:
        signs = np.array([(i, j, k) for i in (-1, 1) for j in (-1, 1) for k in (-1, 1)], float)
        local = signs * size
    elif kind == mujoco.mjtGeom.mjGEOM_CYLINDER:
        ring = np.column_stack([np.cos(_CIRCLE), np.sin(_CIRCLE)]) * size[0]
        local = np.vstack(
            [np.column_stack([ring, np.full(len(ring), z)]) for z in (-size[1], size[1])]
        )
    elif kind == mujoco.mjtGeom.mjGEOM_SPHERE:
        local = _SPHERE * size[0]
    elif kind == mujoco.mjtGeom.mjGEOM_ELLIPSOID:
        local = _SPHERE * size
    elif kind == mujoco.mjtGeom.mjGEOM_CAPSULE:
        ball = _SPHERE * size[0]
        offset = np.array([0.0, 0.0, size[1]])
        local = np.vstack([ball - offset, ball + offset])
    elif kind == mujoco.mjtGeom.mjGEOM_MESH:
        mesh = model.geom_dataid[geom_id]
        start, count = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
        local = model.mesh_vert[start : start + count].astype(float)
    else:
        raise ValueError(f"geom type {mujoco.mjtGeom(kind).name} cannot be an object")
    rotation = data.geom_xmat[geom_id].reshape(3, 3)
    return local @ rotation.T + data.geom_xpos[geom_id]


def outline(points_m: np.ndarray) -> np.ndarray:
    """Closed convex top-view outline (N+1, 2) in u of points given in metres."""
    xy = units(points_m[:, :2])
    hull = ConvexHull(xy)
    ring = xy[hull.vertices]
    return np.vstack([ring, ring[:1]])


def load_world(world: str | Path, params: Mapping[str, Any] | None = None) -> WorldSpec:
    """Load and validate a world by name or path (MODEL R9, R25).

    ``empty`` and ``risky`` are families built in code from their parameters, ``params``
    overriding the defaults (antnav.world.families; a bad one is a :class:`WorldParamError`,
    a WorldError naming the key); any other name is ``antnav/models/worlds/<name>.xml``, and a path
    is a user's MJCF file; those take no parameters.

    Raises :class:`WorldError` (a ``ValueError``) naming the file and the problem: unknown
    name, missing file, MJCF that does not parse or compile, no targets, no repulsive
    objects, a geom of no class, a target that is not a mocap body or overlaps a repulsive
    object, a moving repulsive object, an object that misses the sensor plane, a malformed
    or overlapping start pose.
    """
    is_family = not isinstance(world, Path) and str(world) in FAMILIES
    if not is_family and params:
        raise no_params_error(world, params)
    family = family_params(str(world), params) if is_family else None
    path = None if is_family else resolve_world(world)
    source = family if family is not None else path
    model, index = build_model(source, drive="kinematic")
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    starts = read_starts(model, source)

    z_sensor = float(data.site_xpos[index.sensor_site][2])
    objects: list[WorldObject] = []
    for geom_id in index.repulsive_geoms:
        name = index.geom_names[geom_id]
        points = _object_points(model, data, geom_id, name, source, z_sensor)
        objects.append(
            WorldObject(name, REPULSIVE, outline(points), tuple(index.geom_rgba[geom_id]))
        )
    for target, name in enumerate(index.target_names):
        geoms = [g for g in index.attractive_geoms if index.geom_target[g] == target]
        points = np.vstack([_object_points(model, data, g, name, source, z_sensor) for g in geoms])
        objects.append(
            WorldObject(name, ATTRACTIVE, outline(points), tuple(index.geom_rgba[geoms[0]]))
        )
    for target_geom in index.attractive_geoms:
        for wall_geom in index.repulsive_geoms:
            if mujoco.mj_geomDistance(model, data, target_geom, wall_geom, 0.01, None) < 0:
                target = index.target_names[index.geom_target[target_geom]]
                wall = index.geom_names[wall_geom]
                if family is not None:
                    raise family.error(
                        family.overlap_key,
                        f"target {target!r} overlaps {wall!r} in {family}",
                    )
                raise WorldError(f"{path}: target {target!r} overlaps repulsive object {wall!r}")
    rings = np.vstack([o.footprint for o in objects])
    bounds = (
        float(rings[:, 0].min()),
        float(rings[:, 0].max()),
        float(rings[:, 1].min()),
        float(rings[:, 1].max()),
    )
    _check_starts(model, data, index, starts, bounds, source)
    _check_starts_off_targets(model, data, index, starts, source, family)
    name = family.family if family is not None else path.stem
    return WorldSpec(name, path, starts, objects, bounds, family)


def _object_points(model, data, geom_id, name, path, z_sensor) -> np.ndarray:
    try:
        points = geom_points(model, data, geom_id)
    except ValueError as error:
        raise WorldError(f"{path}: object {name!r}: {error}") from error
    if not points[:, 2].min() <= z_sensor <= points[:, 2].max():
        raise WorldError(
            f"{path}: object {name!r} spans z = {points[:, 2].min():.3f} .. "
            f"{points[:, 2].max():.3f} m and misses the robot's sensor plane at "
            f"z = {z_sensor:.3f} m: the rays would never see it"
        )
    return points


def _check_starts(model, data, index, starts, bounds, path) -> None:
    """Each start pose lies inside the world and leaves the robot clear of repulsive objects."""
    from antnav.world.drive import place_robot

    xmin, xmax, ymin, ymax = bounds
    for k, (x, y, heading) in enumerate(starts):
        if not (xmin < x < xmax and ymin < y < ymax):
            raise WorldError(
                f"{path}: start pose 'start_{k}' at ({x:g}, {y:g}) u lies outside the world "
                f"bounds x {xmin:g}..{xmax:g}, y {ymin:g}..{ymax:g} u"
            )
        place_robot(model, data, index, metres(x), metres(y), math.radians(heading))
        mujoco.mj_kinematics(model, data)
        mujoco.mj_collision(model, data)
        for c in range(data.ncon):
            contact = data.contact[c]
            other = contact.geom[1] if contact.geom[0] == index.chassis_geom else contact.geom[0]
            if index.geom_class[other] == 1 and contact.dist < 0:
                raise WorldError(
                    f"{path}: start pose 'start_{k}' at ({x:g}, {y:g}) u puts the robot "
                    f"inside repulsive object {index.geom_names[other]!r}"
                )


def _check_starts_off_targets(model, data, index, starts, path, family) -> None:
    """No start pose leaves the robot touching or overlapping a target (a run would begin
    with a capture it did not earn); a family's error names the key a user would change."""
    from antnav.world.drive import place_robot

    for k, (x, y, heading) in enumerate(starts):
        place_robot(model, data, index, metres(x), metres(y), math.radians(heading))
        mujoco.mj_kinematics(model, data)
        for target_geom in index.attractive_geoms:
            gap = mujoco.mj_geomDistance(model, data, index.chassis_geom, target_geom, 0.01, None)
            if gap > 0:
                continue
            target = index.target_names[index.geom_target[target_geom]]
            problem = (
                f"start pose 'start_{k}' at ({x:g}, {y:g}) u puts the robot on target "
                f"{target!r}: a run would start touching it"
            )
            if family is not None:
                raise family.error(family.overlap_key, f"{problem}, in {family}")
            raise WorldError(f"{path}: {problem}")
