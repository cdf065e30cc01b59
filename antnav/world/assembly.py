"""One world + the robot = one MJCF model, built the same way for the Task and the fast path.

The world file becomes a composer Arena, the robot a composer Entity attached with a free
joint. Each geom's role then sets its collision bits, margins and geom group, so the compiled
model itself carries the object classes (MODEL R5):

=============  =====  =======  ===========  =================================================
role           group  contype  conaffinity  margin / gap (m)
=============  =====  =======  ===========  =================================================
repulsive      0      2        0            0 / 0: physical contact at touch
attractive     1      4        0            −1 / +1: detected like a wall, never a force
floor, visual  2      1 / 0    0            floor touches the wheels (dynamic drive only)
robot disc     3      0        2 | 4        0 / v + 2·contact margin: near objects are listed
wheels, caster 3      0        1 / 0        floor contact in the dynamic drive only
=============  =====  =======  ===========  =================================================

MuJoCo adds the two geoms' margins and gaps: a pair is listed in ``data.contact`` when its
distance is below margin + gap and pushes only below margin. So the disc's gap lists every
object the next kinematic move could reach (MODEL R6), and a target's −1 m margin keeps its
contacts forceless in the dynamic drive while they are still listed for sensing (MODEL R5).
"""

from __future__ import annotations

import dataclasses
import functools
import re
from pathlib import Path

import mujoco
import numpy as np
from dm_control import composer

from antnav.world.conditions import apply_to_robot
from antnav.world.config import WorldConfig
from antnav.world.families import FamilyParams
from antnav.world.mjcf.conventions import (
    ATTRACTIVE,
    REPULSIVE,
    WorldError,
    classify,
    is_floor,
    read_mjcf,
)
from antnav.world.robot import (
    CHASSIS_BODY,
    CHASSIS_GEOM,
    ROBOT_GEOM_GROUP,
    SENSOR_SITE,
    WHEEL_ACTUATORS,
    WHEEL_JOINTS,
    Robot,
)
from antnav.world.scale import SECONDS_PER_ITERATION, metres
from antnav.world.sensors import colour_code
from antnav.world.vocabulary import check_drive

ROBOT_PREFIX = "robot/"
FLOOR_BIT, REPULSIVE_BIT, ATTRACTIVE_BIT = 1, 2, 4
REPULSIVE_GROUP, ATTRACTIVE_GROUP, OTHER_GROUP = 0, 1, 2
TARGET_MARGIN = -1.0
"""Margin of target geoms in m: with the matching gap, contacts are listed but never push."""

CLASS_NONE, CLASS_REPULSIVE, CLASS_ATTRACTIVE = 0, 1, 2


class WorldArena(composer.Arena):
    """A world file as a composer Arena (MODEL R9); its MJCF tree is the one given."""

    def _build(self, mjcf_root, name: str | None = None) -> None:
        self._mjcf_root = mjcf_root
        if name:
            self._mjcf_root.model = name


def candidate_gap(config: WorldConfig) -> float:
    """Gap of the robot disc in m: objects nearer than this are listed each iteration (MODEL R6).

    It must exceed one move plus the contact margin, so the contacts found at a pose hold every
    object the next move could reach.
    """
    return metres(config.speed + 2.0 * config.contact_margin)


def assemble(path, drive: str, config: WorldConfig | None = None) -> tuple[WorldArena, Robot]:
    """Build the world Arena with the robot attached and every geom's role applied.

    ``path``: a world file, or a family's parameters (``WorldSpec.source``, MODEL R25).
    """
    config = config or WorldConfig()
    check_drive(drive)
    dynamic = drive == "dynamic"
    root = read_mjcf(path)
    classes = classify(root, path)
    if not any(cls == REPULSIVE for _, cls in classes):
        raise WorldError(
            f"{path}: the world has no repulsive objects (walls or obstacles); "
            "the robot needs something to avoid"
        )
    if not any(cls == ATTRACTIVE for _, cls in classes):
        raise WorldError(f"{path}: the world has no targets (attractive objects)")
    if not any(cls is None and is_floor(g) for g, cls in classes):
        raise WorldError(f"{path}: the world has no floor (a geom of type 'plane')")
    for geom, cls in classes:
        if cls == REPULSIVE:
            _set(geom, REPULSIVE_GROUP, REPULSIVE_BIT, 0, 0.0, 0.0)
        elif cls == ATTRACTIVE:
            _set(geom, ATTRACTIVE_GROUP, ATTRACTIVE_BIT, 0, TARGET_MARGIN, -TARGET_MARGIN)
        elif is_floor(geom):
            _set(geom, OTHER_GROUP, FLOOR_BIT if dynamic else 0, 0, 0.0, 0.0)
        else:
            geom.group = OTHER_GROUP

    root.option.timestep = config.physics_timestep if dynamic else SECONDS_PER_ITERATION
    root.option.integrator = "implicitfast"
    if not dynamic:
        # Nothing may move the kinematic robot but the drive, even when composer steps physics.
        root.option.gravity = (0.0, 0.0, 0.0)

    arena = WorldArena(root)
    robot = Robot()
    apply_to_robot(robot.mjcf_model, config, dynamic)  # physics conditions hook (MODEL R26)
    for rangefinder in robot.mjcf_model.find_all("sensor"):
        if rangefinder.tag == "rangefinder":
            rangefinder.cutoff = metres(config.sensor_range)  # R (MODEL R3)
    for geom in robot.mjcf_model.find_all("geom"):
        if geom is robot.disc:
            _set(geom, ROBOT_GEOM_GROUP, 0, REPULSIVE_BIT | ATTRACTIVE_BIT, 0.0, 0.0)
            geom.gap = candidate_gap(config)
        else:
            _set(geom, ROBOT_GEOM_GROUP, 0, FLOOR_BIT if dynamic else 0, 0.0, 0.0)
    if dynamic:
        # Upright: x, y, z and yaw, no roll or pitch. With a free joint the robot pressed
        # against a wall rolls onto one wheel and cannot turn away (a pinned robot, 30
        # iterations of +15° turned it 17°). The paper's robot is planar; z keeps gravity
        # on the wheels, so traction is MuJoCo's.
        frame = arena.attach(robot)
        for name, kind, axis in UPRIGHT_JOINTS:
            frame.add("joint", name=name, type=kind, axis=axis)
    else:
        arena.add_free_entity(robot)
    return arena, robot


#: The dynamic robot's joints, in qpos order: slide x, y, z (m), hinge z (yaw, rad) (MODEL R6).
UPRIGHT_JOINTS = (
    ("x", "slide", (1, 0, 0)),
    ("y", "slide", (0, 1, 0)),
    ("z", "slide", (0, 0, 1)),
    ("yaw", "hinge", (0, 0, 1)),
)


def _set(geom, group, contype, conaffinity, margin, gap) -> None:
    geom.group = group
    geom.contype = contype
    geom.conaffinity = conaffinity
    geom.margin = margin
    geom.gap = gap


def compile_model(arena: WorldArena, path) -> mujoco.MjModel:
    """Compile the assembled MJCF exactly as composer does; a failure names the world file."""
    root = arena.mjcf_model
    try:
        return mujoco.MjModel.from_xml_string(root.to_xml_string(), root.get_assets())
    except ValueError as error:
        message = re.sub(r"\s+", " ", str(error)).strip()
        raise WorldError(f"{path}: the MJCF does not compile: {message}") from error


@dataclasses.dataclass(frozen=True, eq=False)
class ModelIndex:
    """Ids and per-geom tables of a compiled world model, computed once (MODEL R3–R8)."""

    chassis_geom: int
    chassis_body: int
    qpos_adr: int
    """Start of the robot's joints in qpos: x, y, z, then the quaternion w, x, y, z (free
    joint, kinematic) or the yaw (upright joints, dynamic: ``upright``)."""
    qvel_adr: int
    upright: bool
    """True for the dynamic robot's upright joints (no roll or pitch), False for a free joint."""
    sensor_site: int
    radius_m: float
    """r, the disc radius in metres (MODEL R2)."""
    geom_class: np.ndarray
    """(ngeom + 1,) int8: 0 none, 1 repulsive, 2 attractive; the extra last entry is for
    'no geom' (ray misses report geom id −1)."""
    colour_table: np.ndarray
    """(ngeom + 1,) colour code c = 0.2 + 0.8·hue per geom, 0 for 'no geom' (MODEL R4)."""
    geom_target: np.ndarray
    """(ngeom + 1,) index of the target a geom belongs to, −1 for none (MODEL R8)."""
    geom_names: list[str]
    geom_rgba: np.ndarray
    repulsive_geoms: np.ndarray
    attractive_geoms: np.ndarray
    target_names: list[str]
    target_mocap: np.ndarray
    """mocap id of each target, in target order (MODEL R8)."""
    wheel_actuators: tuple[int, int]
    wheel_radius_m: float
    half_track_m: float


def index_model(model: mujoco.MjModel, path) -> ModelIndex:
    """Tables of a compiled world model; checks targets are mocap bodies and walls are static."""
    ngeom = model.ngeom
    chassis_body = model.body(ROBOT_PREFIX + CHASSIS_BODY).id
    chassis_geom = model.geom(ROBOT_PREFIX + CHASSIS_GEOM).id
    frame = model.body(ROBOT_PREFIX).id
    joint = model.body_jntadr[frame]
    names = []
    for g in range(ngeom):
        name = model.geom(g).name
        if not name:
            body = model.body(model.geom_bodyid[g]).name or "world"
            name = f"{body}:geom{g}"
        names.append(name)
    rgba = np.array(model.geom_rgba, dtype=float)
    for g in range(ngeom):
        if model.geom_matid[g] >= 0:
            rgba[g] = model.mat_rgba[model.geom_matid[g]]
    group = model.geom_group
    geom_class = np.zeros(ngeom + 1, dtype=np.int8)
    geom_class[:ngeom][group == REPULSIVE_GROUP] = CLASS_REPULSIVE
    geom_class[:ngeom][group == ATTRACTIVE_GROUP] = CLASS_ATTRACTIVE
    colour = np.zeros(ngeom + 1)
    for g in range(ngeom):
        colour[g] = colour_code(rgba[g])

    repulsive = np.flatnonzero(geom_class[:ngeom] == CLASS_REPULSIVE)
    attractive = np.flatnonzero(geom_class[:ngeom] == CLASS_ATTRACTIVE)
    for g in repulsive:
        body = model.geom_bodyid[g]
        if model.body_weldid[body] != 0 or model.body_mocapid[body] >= 0:
            raise WorldError(
                f"{path}: repulsive object {names[g]!r} is not static: walls and obstacles "
                "must not move (put them in the worldbody or in bodies without joints)"
            )
    geom_target = np.full(ngeom + 1, -1, dtype=np.int64)
    target_bodies: list[int] = []
    for g in attractive:
        body = model.geom_bodyid[g]
        if model.body_mocapid[body] < 0:
            raise WorldError(
                f"{path}: target geom {names[g]!r} is not in a mocap body: each target must "
                'be a <body mocap="true"> (MODEL R8)'
            )
        if body not in target_bodies:
            target_bodies.append(body)
        geom_target[g] = target_bodies.index(body)
    target_names = [model.body(b).name or f"target{k}" for k, b in enumerate(target_bodies)]
    wheel_geom = model.geom(ROBOT_PREFIX + WHEEL_JOINTS[0]).id
    return ModelIndex(
        chassis_geom=chassis_geom,
        chassis_body=chassis_body,
        qpos_adr=int(model.jnt_qposadr[joint]),
        qvel_adr=int(model.jnt_dofadr[joint]),
        upright=model.jnt_type[joint] != mujoco.mjtJoint.mjJNT_FREE,
        sensor_site=model.site(ROBOT_PREFIX + SENSOR_SITE).id,
        radius_m=float(model.geom_size[chassis_geom][0]),
        geom_class=geom_class,
        colour_table=colour,
        geom_target=geom_target,
        geom_names=names,
        geom_rgba=rgba,
        repulsive_geoms=repulsive,
        attractive_geoms=attractive,
        target_names=target_names,
        target_mocap=np.array([model.body_mocapid[b] for b in target_bodies]),
        wheel_actuators=tuple(model.actuator(ROBOT_PREFIX + a).id for a in WHEEL_ACTUATORS),
        wheel_radius_m=float(model.geom_size[wheel_geom][0]),
        half_track_m=float(abs(model.body_pos[model.geom_bodyid[wheel_geom]][1])),
    )


def build_model(
    path, drive: str, config: WorldConfig | None = None
) -> tuple[mujoco.MjModel, ModelIndex]:
    """Assemble and compile a world with the robot: the fast path's model (raw MuJoCo).

    ``path``: a world file, or a family's parameters (``WorldSpec.source``, MODEL R25).
    Compiled models are cached per (file and its modification time, or parameters; drive,
    config) and shared: MuJoCo never writes to an MjModel while simulating, and each
    Simulation has its own MjData, so runs of a batch pay for one compilation.
    """
    config = config or WorldConfig()
    if isinstance(path, FamilyParams):
        return _build_family_cached(path, drive, config)
    path = Path(path)
    try:
        stamp = path.stat().st_mtime_ns
    except OSError as error:
        raise WorldError(f"world file {path} does not exist") from error
    return _build_model_cached(str(path), stamp, drive, config)


def without_sensor_stage(model: mujoco.MjModel) -> mujoco.MjModel:
    """``model`` with MuJoCo's sensor stage disabled: the fast path's model (MODEL R3, R5).

    The fast path casts the 67 rays itself (antnav.world.sensors); the MJCF's rangefinders and
    touch sensors would only cost time in every ``mj_step`` of the dynamic drive. Sensors never
    act on the state, so the physics is the same with or without them.
    """
    model.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_SENSOR)
    return model


# 64: a packed batch of 16 runs, each with a geometry and world config of its own, holds up
# to 32 models (load_world's and its Simulation's); fewer would recompile every batch.
@functools.lru_cache(maxsize=64)
def _build_family_cached(params: FamilyParams, drive: str, config: WorldConfig):
    arena, _ = assemble(params, drive, config)
    model = without_sensor_stage(compile_model(arena, params))
    return model, index_model(model, params)


@functools.lru_cache(maxsize=64)
def _build_model_cached(path: str, stamp: int, drive: str, config: WorldConfig):
    arena, _ = assemble(Path(path), drive, config)
    model = without_sensor_stage(compile_model(arena, Path(path)))
    return model, index_model(model, Path(path))
