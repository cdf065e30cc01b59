"""The robot MJCF's own sensors: 67 rangefinders and the touch zones (MODEL R3, R5).

``antnav/models/robot.xml`` declares, for MuJoCo users, what the fast path
(:mod:`antnav.world.sensors`) computes in one ``mj_multiRay`` call:

- ``range_i`` (i = 0…66): a rangefinder on the site ``rim_i``, on the rim at bearing θ_i at the
  sensor plane, its +z axis outward; it reads d_i, the distance from the rim to the first geom
  (m), with cutoff R (``mjModel.sensor_cutoff``, set from ``WorldConfig.sensor_range`` by
  :func:`antnav.world.assembly.assemble`). MuJoCo clamps a reading to [−R, R]: a miss reads
  −min(1, R) m, a hit beyond R reads R; both are "nothing within R" (MODEL R3).
- ``touch_i`` and ``touch_back_right`` / ``touch_back_left``: touch sensors, the sum of the
  normal forces (N) of the chassis's contacts whose ray (from the contact point along the
  normal, away from the robot) crosses the site's box. ``touch_i``'s box lies just outside the
  rim and spans θ_i ± 90°/66 seen from the centre, so a contact with force at a bearing nearest
  θ_i reads there; the two back boxes (x ≤ 0, y ≤ 0 and y ≥ 0 in the robot frame) catch
  bearings behind ±90°, which MODEL R5 gives to positions 0 and 66 (:data:`TOUCH_POSITIONS`).

A touch sensor sees only contacts that push (MuJoCo sums constraint forces): in the dynamic
drive a repulsive object pressed into the disc; never a target (its −1 m margin keeps it
forceless, antnav.world.assembly), nor a contact within the contact margin that does not
press. The kinematic drive places the robot and integrates nothing, so no contact ever has a
force there: its contacts are geometric (distance ≤ margin, MODEL R5), read from MuJoCo's
contact list, in both drives, by :meth:`antnav.world.sensors.Sensors.touch`.
"""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np

from antnav.world.scale import units
from antnav.world.sensors import N_SENSORS

RANGEFINDER_NAME = "range_{}"
"""Name of position i's rangefinder in the robot MJCF (before the ``robot/`` prefix)."""
RIM_SITE_NAME = "rim_{}"
TOUCH_POSITIONS: tuple[tuple[str, int], ...] = (
    *((f"touch_{i}", i) for i in range(N_SENSORS)),
    ("touch_back_right", 0),
    ("touch_back_left", N_SENSORS - 1),
)
"""Each touch sensor with the sensor position (0…66) it reports (MODEL R5)."""


@dataclasses.dataclass(frozen=True, eq=False)
class MjcfSensors:
    """Where the robot's rangefinders and touch sensors sit in ``sensordata`` (MODEL R3, R5)."""

    range_adr: np.ndarray
    """(67,) sensordata address of range_i."""
    cutoff_m: np.ndarray
    """(67,) R of each rangefinder, m (its ``sensor_cutoff``)."""
    touch_adr: np.ndarray
    """(69,) sensordata address of each touch sensor, in :data:`TOUCH_POSITIONS` order."""
    touch_position: np.ndarray
    """(69,) sensor position each touch sensor reports."""

    @classmethod
    def of(cls, model: mujoco.MjModel, prefix: str = "robot/") -> MjcfSensors:
        """The sensors of a compiled model; ``prefix`` is the robot's name prefix."""
        ranges = [model.sensor(prefix + RANGEFINDER_NAME.format(i)).id for i in range(N_SENSORS)]
        touches = [model.sensor(prefix + name).id for name, _ in TOUCH_POSITIONS]
        return cls(
            range_adr=model.sensor_adr[ranges].copy(),
            cutoff_m=model.sensor_cutoff[ranges].copy(),
            touch_adr=model.sensor_adr[touches].copy(),
            touch_position=np.array([i for _, i in TOUCH_POSITIONS]),
        )

    def distances_m(self, data: mujoco.MjData, hit_m: np.ndarray, radius_m: float) -> np.ndarray:
        """(67,) d_i from the rim, m, read from the rangefinders; inf: nothing within R (R3).

        ``hit_m``: the same rays' hits from the disc centre (antnav.world.sensors, −1 for a
        miss). Where one lies inside the disc (0 ≤ hit < r) an object covers the rim point, and
        d_i = 0 ("touching", MODEL R3); a rangefinder that starts inside a geom would read the
        distance to the geom's far side instead.
        """
        d = data.sensordata[self.range_adr].copy()
        d[(d < 0.0) | (d >= self.cutoff_m)] = np.inf
        d[(hit_m >= 0.0) & (hit_m < radius_m)] = 0.0
        return d

    def proximities(self, data, hit_m, radius_m, out: np.ndarray) -> np.ndarray:
        """p_i = max(0, 1 − d_i/R) from the rangefinders into ``out`` (67,) (MODEL R3)."""
        d = self.distances_m(data, hit_m, radius_m)
        np.subtract(1.0, d / self.cutoff_m, out=out)
        np.maximum(out, 0.0, out=out)
        return out

    def distances_u(self, data, hit_m, radius_m) -> np.ndarray:
        """:meth:`distances_m` in u (MODEL R1)."""
        return units(self.distances_m(data, hit_m, radius_m))

    def touch_flags(self, data: mujoco.MjData) -> np.ndarray:
        """(67,) 1.0 at each position a touch sensor reads a force, else 0 (MODEL R5)."""
        flags = np.zeros(N_SENSORS)
        pressed = data.sensordata[self.touch_adr] > 0.0
        flags[self.touch_position[pressed]] = 1.0
        return flags


def compute_sensors(model: mujoco.MjModel, data: mujoco.MjData, forces: bool) -> None:
    """Evaluate the model's sensors at the current state, even if the sensor stage is off.

    ``forces`` False: the position stage only (the rangefinders), on the bodies and geoms
    where the last ``mj_kinematics`` left them. True: ``mj_forward``, which recomputes those
    from ``qpos`` and ``mocap_pos`` and the contact forces the touch sensors read.
    """
    flags = model.opt.disableflags
    model.opt.disableflags = flags & ~int(mujoco.mjtDisableBit.mjDSBL_SENSOR)
    try:
        if forces:
            mujoco.mj_forward(model, data)
        else:
            mujoco.mj_sensorPos(model, data)
    finally:
        model.opt.disableflags = flags
