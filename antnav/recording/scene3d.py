"""The 3D scene of a recording: the world's geoms and the robot's, read from the model.

Everything under ``world3d`` is in metres, MuJoCo's frame (z up); the entity carries one
static scale to the paper's units u (MODEL R1), so the 3D view measures in u like the top
view. The world's geoms (floor, walls, obstacles) are static shapes at their compiled
poses; the targets are boxes recoloured on the timeline like the top view's (MODEL R8);
the robot's geoms are static in the chassis frame, and the chassis frame moves on the
timeline with the body's actual pose (``data.xpos``, ``data.xquat``), so under the dynamic
drive the recording shows the pose MuJoCo integrated.
"""

from __future__ import annotations

import dataclasses
import math

# isort: off
# antnav.world first: it settles MUJOCO_GL, on which MuJoCo's import can fail
# (antnav.world.gl_backend); recording may be imported before anything of the world.
import antnav.world  # noqa: F401
import mujoco

# isort: on
import numpy as np
import rerun as rr

from antnav.recording import entities as ent
from antnav.recording import palette
from antnav.recording.columns import vectors_column
from antnav.world.assembly import CLASS_REPULSIVE
from antnav.world.scale import UNITS_PER_METRE

_PLANE_HALF_THICKNESS_M = 0.001
"""A plane geom (the floor) is drawn as a box this thin, its top at z = 0."""


@dataclasses.dataclass(frozen=True)
class Shape:
    """One geom as rerun draws it: ``kind`` box / cylinder / ellipsoid / capsule, its
    ``size`` (MuJoCo's geom_size, m), pose (``pos`` m, ``quat`` w x y z) in its parent's
    frame, and colour (RGB)."""

    name: str
    kind: str
    size: np.ndarray
    pos: np.ndarray
    quat: np.ndarray
    rgb: tuple[int, int, int]


_KINDS = {  # keyed by int: model.geom_type holds numpy ints, which the enum does not hash as
    int(mujoco.mjtGeom.mjGEOM_BOX): "box",
    int(mujoco.mjtGeom.mjGEOM_PLANE): "box",
    int(mujoco.mjtGeom.mjGEOM_CYLINDER): "cylinder",
    int(mujoco.mjtGeom.mjGEOM_SPHERE): "ellipsoid",
    int(mujoco.mjtGeom.mjGEOM_ELLIPSOID): "ellipsoid",
    int(mujoco.mjtGeom.mjGEOM_CAPSULE): "capsule",
}


def _rgb(rgba) -> tuple[int, int, int]:
    return tuple(round(255 * float(c)) for c in rgba[:3])


def _size(model, g: int) -> np.ndarray:
    size = np.array(model.geom_size[g], dtype=float)
    kind = int(model.geom_type[g])
    if kind == mujoco.mjtGeom.mjGEOM_PLANE:
        return np.array([size[0], size[1], _PLANE_HALF_THICKNESS_M])
    if kind == mujoco.mjtGeom.mjGEOM_SPHERE:
        return np.full(3, size[0])
    return size


def _quat(xmat) -> np.ndarray:
    quat = np.empty(4)
    mujoco.mju_mat2Quat(quat, np.asarray(xmat, dtype=float).reshape(9))
    return quat


def world_shapes(sim) -> tuple[list[Shape], list[Shape], list[Shape]]:
    """(world geoms, targets, robot geoms) of a Simulation's model, as drawn in 3D.

    World geoms and targets in the world frame at the Simulation's current state (targets
    at home); robot geoms in the chassis body's frame. Geoms of a kind rerun cannot draw
    (meshes, height fields) are left out; target shapes are their axis-aligned boxes.
    """
    model, data, index = sim.model, sim.data, sim.index
    mujoco.mj_kinematics(model, data)
    chassis = index.chassis_body
    robot_root = model.body_rootid[chassis]
    c_pos, c_mat = data.xpos[chassis], data.xmat[chassis].reshape(3, 3)
    c_quat_inv = np.empty(4)
    mujoco.mju_negQuat(c_quat_inv, data.xquat[chassis])
    world, targets, robot = [], [], []
    target_of = index.geom_target
    for g in range(model.ngeom):
        kind = _KINDS.get(int(model.geom_type[g]))
        if kind is None:
            continue
        name = model.geom(g).name or f"geom_{g}"
        pos, quat = np.array(data.geom_xpos[g]), _quat(data.geom_xmat[g])
        rgb = _rgb(model.geom_rgba[g])
        if model.body_rootid[model.geom_bodyid[g]] == robot_root:
            local = np.empty(4)
            mujoco.mju_mulQuat(local, c_quat_inv, quat)
            pos = c_mat.T @ (pos - c_pos)
            rgb = palette.ROBOT if g == index.chassis_geom else rgb  # the disc: the key's
            robot.append(Shape(name, kind, _size(model, g), pos, local, rgb))
        elif target_of[g] >= 0:
            # Axis-aligned box of the geom (exact for the box targets of every shipped world).
            centre, half = model.geom_aabb[g, :3], model.geom_aabb[g, 3:]
            centre = pos + data.geom_xmat[g].reshape(3, 3) @ centre
            targets.append(Shape(name, "box", half.copy(), centre, quat, palette.ATTRACTIVE))
        else:
            rgb = palette.REPULSIVE if index.geom_class[g] == CLASS_REPULSIVE else rgb
            world.append(Shape(name, kind, _size(model, g), pos, quat, rgb))
    return world, targets, robot


def _xyzw(quat_wxyz) -> rr.Quaternion:
    w, x, y, z = (float(v) for v in quat_wxyz)
    return rr.Quaternion(xyzw=[x, y, z, w])


def _log_shape(stream, entity: str, shape: Shape) -> None:
    """A static transform (the geom's pose) and the shape centred in it."""
    stream.log(
        entity,
        rr.Transform3D(translation=shape.pos, quaternion=_xyzw(shape.quat)),
        static=True,
    )
    size, colour = shape.size, [shape.rgb]
    if shape.kind == "box":
        archetype = rr.Boxes3D(half_sizes=[size], colors=colour, fill_mode="solid")
    elif shape.kind == "cylinder":
        archetype = rr.Cylinders3D(
            lengths=[2 * size[1]], radii=[size[0]], colors=colour, fill_mode="solid"
        )
    elif shape.kind == "ellipsoid":
        archetype = rr.Ellipsoids3D(half_sizes=[size], colors=colour, fill_mode="solid")
    else:  # capsule: rerun's runs from z = 0 to z = length, MuJoCo's is centred
        archetype = rr.Capsules3D(
            lengths=[2 * size[1]], radii=[size[0]], translations=[[0, 0, -size[1]]], colors=colour
        )
    stream.log(entity, archetype, static=True)


def log_static_3d(stream, sim) -> list[Shape]:
    """Log the 3D world once: its geoms, the targets' boxes (colours on the timeline) and
    the robot's geoms in its body frame. Returns the targets, in target order."""
    world, targets, robot = world_shapes(sim)
    stream.log(ent.WORLD3D, rr.Transform3D(scale=[UNITS_PER_METRE] * 3), static=True)
    stream.log(ent.WORLD3D, rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
    for shape in world:
        _log_shape(stream, ent.shape_entity(ent.GEOMS3D, shape.name), shape)
    for shape in robot:
        _log_shape(stream, ent.shape_entity(ent.ROBOT3D, shape.name), shape)
    if targets:
        stream.log(
            ent.TARGETS3D,
            rr.Boxes3D(
                half_sizes=[t.size for t in targets],
                centers=[t.pos for t in targets],
                quaternions=[_xyzw(t.quat) for t in targets],
                fill_mode="solid",
                labels=[t.name for t in targets],
            ),
            static=True,
        )
    return targets


def body_pose_columns(pos: np.ndarray, quat_wxyz: np.ndarray):
    """Transform3D columns of the robot's body pose, (k, 3) m and (k, 4) w x y z."""
    xyzw = np.concatenate([quat_wxyz[:, 1:], quat_wxyz[:, :1]], axis=1)
    return [
        vectors_column(rr.Transform3D.descriptor_translation(), pos),
        vectors_column(rr.Transform3D.descriptor_quaternion(), xyzw),
    ]


def chassis_offset(pose_u, body_pos, body_quat) -> tuple[np.ndarray, np.ndarray]:
    """The chassis body's pose in the robot's planar frame: (3,) m and (4,) w x y z, from one
    placed pose (x u, y u, heading rad) and the body's world pose there (MuJoCo's xpos,
    xquat). Constant under the kinematic drive, which places the robot by its planar pose."""
    x, y, heading = (float(v) for v in pose_u)
    c, s = math.cos(heading), math.sin(heading)
    d = np.asarray(body_pos, dtype=np.float64) - (x / UNITS_PER_METRE, y / UNITS_PER_METRE, 0.0)
    local = np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1], d[2]])
    # The yaw's inverse (w, 0, 0, −z) times the body's quaternion.
    w, z = math.cos(0.5 * heading), -math.sin(0.5 * heading)
    return local, _yaw_times(w, z, np.asarray(body_quat, dtype=np.float64)[None])[0]


def placed_body_poses(poses_u: np.ndarray, offset) -> tuple[np.ndarray, np.ndarray]:
    """The chassis' world poses, (k, 3) m and (k, 4) w x y z, of a robot placed at each
    planar pose of ``poses_u`` (k, 3) (x u, y u, heading rad) with the chassis ``offset``
    of :func:`chassis_offset`: what ``mj_kinematics`` computes for the kinematic drive, up
    to rounding, without calling it every iteration."""
    local, quat = offset
    heading = poses_u[:, 2]
    c, s = np.cos(heading), np.sin(heading)
    pos = np.empty((len(poses_u), 3))
    pos[:, 0] = poses_u[:, 0] / UNITS_PER_METRE + c * local[0] - s * local[1]
    pos[:, 1] = poses_u[:, 1] / UNITS_PER_METRE + s * local[0] + c * local[1]
    pos[:, 2] = local[2]
    return pos, _yaw_times(np.cos(0.5 * heading), np.sin(0.5 * heading), quat[None])


def _yaw_times(w1, z1, q2: np.ndarray) -> np.ndarray:
    """(w1 + z1 k) ⊗ q2 for yaw quaternions (w1, 0, 0, z1) and q2 (k or 1, 4) w x y z."""
    w2, x2, y2, z2 = q2[:, 0], q2[:, 1], q2[:, 2], q2[:, 3]
    return np.stack(
        [w1 * w2 - z1 * z2, w1 * x2 - z1 * y2, w1 * y2 + z1 * x2, w1 * z2 + z1 * w2], axis=1
    )
