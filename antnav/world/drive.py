"""The two drive modes, one sensor model (MODEL R6).

- kinematic (the paper's robot): turn by δ, then move v along the heading; a move that would
  overlap a repulsive object stops ``stop_short`` u before it, found with MuJoCo's signed
  geom distance. No integration.
- dynamic: δ becomes the wheel speeds of a differential drive and MuJoCo integrates
  contacts, friction and inertia for SECONDS_PER_ITERATION / physics_timestep steps.
"""

from __future__ import annotations

import math
import numbers

import mujoco
import numpy as np

from antnav.world.scale import SECONDS_PER_ITERATION, metres

_TOLERANCE_M = 1e-9
"""A blocked move ends within this of the stop distance (MODEL R6)."""


def clip_turn(delta_deg, max_turn_deg: float) -> float:
    """δ in degrees clipped to [−max, +max] (MODEL P §1).

    δ must be a real number: a bool, a complex number or a string raises ValueError (float()
    would read True as 1° and drop an imaginary part), as do NaN and ±inf.
    """
    kind = type(delta_deg)
    if kind is not float and kind is not np.float64:  # the common cases, checked first
        if isinstance(delta_deg, bool | np.bool_) or not isinstance(delta_deg, numbers.Real):
            raise ValueError(f"turn δ must be a real number of degrees, got {delta_deg!r}")
    value = float(delta_deg)
    if -max_turn_deg <= value <= max_turn_deg:  # NaN fails this test too
        return value
    if not math.isfinite(value):
        raise ValueError(f"turn δ must be finite, got {value!r} degrees")
    return max_turn_deg if value > 0 else -max_turn_deg


def place_robot(model, data, index, x_m: float, y_m: float, heading: float) -> None:
    """Set the robot's joints to (x, y) m on the floor, heading rad, at rest."""
    a = index.qpos_adr
    if index.upright:
        data.qpos[a : a + 4] = (x_m, y_m, 0.0, heading)
        data.qvel[index.qvel_adr : index.qvel_adr + 4] = 0.0
    else:
        set_pose(data.qpos, a, x_m, y_m, heading)
        data.qvel[index.qvel_adr : index.qvel_adr + 6] = 0.0


def set_pose(qpos, a: int, x_m: float, y_m: float, heading: float) -> None:
    """Write (x, y) m on the floor, heading rad into a free joint's qpos starting at ``a``."""
    qpos[a] = x_m
    qpos[a + 1] = y_m
    qpos[a + 2] = 0.0
    qpos[a + 3] = math.cos(0.5 * heading)
    qpos[a + 4] = 0.0
    qpos[a + 5] = 0.0
    qpos[a + 6] = math.sin(0.5 * heading)


def robot_pose(data, index) -> tuple[float, float, float]:
    """(x m, y m, heading rad in (−π, π]) of the robot from its joints."""
    qpos = data.qpos
    a = index.qpos_adr
    if index.upright:
        return float(qpos[a]), float(qpos[a + 1]), math.remainder(float(qpos[a + 3]), math.tau)
    w, qx, qy, qz = qpos[a + 3], qpos[a + 4], qpos[a + 5], qpos[a + 6]
    heading = math.atan2(2.0 * (w * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))
    return float(qpos[a]), float(qpos[a + 1]), heading


class KinematicDrive:
    """Turn δ, then move v; stop ``stop_short`` u short of a repulsive object (MODEL R6).

    The move is checked at its end: if the disc would overlap (signed distance < 0) any
    repulsive geom listed near it, it moves instead to the first point where that distance is
    ``stop_short``, found by regula falsi on ``mujoco.mj_geomDistance`` (distance to a convex
    geom along a straight translation is convex, so the root is unique). Mid-move, the swept
    stadium exceeds the two end discs by at most r − √(r² − v²/4) ≈ 0.0098 u; a corner may
    graze that sliver unseen.
    """

    def __init__(self, model, data, index, speed_u: float, stop_short_u: float, gap_m: float):
        self.model = model
        self.data = data
        self.index = index
        self.step_m = metres(speed_u)
        self.stop_m = metres(stop_short_u)
        self.gap_m = gap_m
        self._disc = index.chassis_geom
        self._disc_xpos = data.geom_xpos[index.chassis_geom]

    def _distance(self, geom: int, x: float, y: float) -> float:
        xpos = self._disc_xpos
        xpos[0] = x
        xpos[1] = y
        return mujoco.mj_geomDistance(self.model, self.data, self._disc, geom, self.gap_m, None)

    def move(self, x: float, y: float, heading: float, near) -> tuple[float, float]:
        """New (x, y) in m after moving v along ``heading`` from (x, y) (MODEL R6).

        ``near`` maps the repulsive geoms found within the disc's gap at (x, y) to their
        distance in m; the disc geom's world position must be the one at (x, y) (true after a
        sense). A geom at least v away cannot be reached: a translation by s changes the
        distance by at most s.
        """
        ux, uy = math.cos(heading), math.sin(heading)
        step = self.step_m
        allowed = step
        for geom, distance in near.items():
            if distance >= step:
                continue
            end = self._distance(geom, x + step * ux, y + step * uy) - self.stop_m
            if end + self.stop_m >= 0.0:
                continue
            start = self._distance(geom, x, y) - self.stop_m
            if start <= 0.0:
                allowed = 0.0
                break
            allowed = min(allowed, self._first_stop(geom, x, y, ux, uy, start, end))
        self._disc_xpos[0] = x
        self._disc_xpos[1] = y
        return x + allowed * ux, y + allowed * uy

    def _first_stop(self, geom, x, y, ux, uy, f_a, f_b) -> float:
        """Largest s in [0, v] with distance(s) ≥ stop, by the Illinois regula falsi."""
        a, b = 0.0, self.step_m
        side = 0
        for _ in range(60):
            s = (a * f_b - b * f_a) / (f_b - f_a)
            f_s = self._distance(geom, x + s * ux, y + s * uy) - self.stop_m
            if f_s >= 0.0:
                a, f_a = s, f_s
                if f_s < _TOLERANCE_M:
                    break
                if side == 1:
                    f_b *= 0.5
                side = 1
            else:
                b, f_b = s, f_s
                if side == -1:
                    f_a *= 0.5
                side = -1
            if b - a < _TOLERANCE_M:
                break
        return a


class DynamicDrive:
    """Differential drive: δ and v become wheel angular velocities (MODEL R6).

    Over one iteration of T = SECONDS_PER_ITERATION s the robot is asked for forward speed
    v/T and turn rate δ/T: ω_R,L = (v/T ± (δ/T)·b) / ρ, with b the half track and ρ the wheel
    radius. Unlike the kinematic drive it turns and moves at once (an arc, not turn-then-move).
    """

    def __init__(self, model, data, index, speed_u: float, substeps: int):
        self.model = model
        self.data = data
        self.index = index
        self.speed_mps = metres(speed_u) / SECONDS_PER_ITERATION
        self.substeps = substeps
        self._left, self._right = index.wheel_actuators

    def command(self, delta_deg: float) -> None:
        """Set the wheel velocity servos for one iteration of turn δ degrees (MODEL R6)."""
        turn_rate = math.radians(delta_deg) / SECONDS_PER_ITERATION
        spin = turn_rate * self.index.half_track_m
        rho = self.index.wheel_radius_m
        self.data.ctrl[self._left] = (self.speed_mps - spin) / rho
        self.data.ctrl[self._right] = (self.speed_mps + spin) / rho

    def integrate(self) -> None:
        """Let MuJoCo integrate one iteration (``substeps`` physics steps)."""
        mujoco.mj_step(self.model, self.data, self.substeps)
