"""The top view's geometry: the world's objects, the robot, its rays (world frame, u)."""

from __future__ import annotations

import numpy as np

#: Robot disc radius r in u (MODEL R2): rays start on its rim.
ROBOT_RADIUS = 1.0
#: Range R of the distance and colour sensors in u (MODEL R3), WorldConfig's default;
#: a ray that hits nothing is drawn this long.
SENSOR_RANGE = 8.0


def sensor_bearings(n_sensors: int) -> np.ndarray:
    """Bearings θ_i in rad of the sensor positions, relative to the heading (MODEL P §1).

    θ_i = −90° + i·180°/(n−1), i = 0…n−1, spread evenly over the front half,
    positive to the left; n = 67 in the paper. For the world's own 67 positions
    this is the world's ``BEARINGS_DEG`` (one source of truth).
    """
    if n_sensors < 2:
        raise ValueError(f"need at least 2 sensor positions, got {n_sensors}")
    from antnav.world import BEARINGS_DEG

    if len(BEARINGS_DEG) == n_sensors:
        return np.deg2rad(np.asarray(BEARINGS_DEG, dtype=np.float64))
    return np.deg2rad(np.linspace(-90.0, 90.0, n_sensors))


def closed_polygon(footprint: np.ndarray) -> np.ndarray:
    """The footprint (N, 2) as a line strip that returns to its first vertex, (N+1, 2) in u."""
    points = np.asarray(footprint, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 2 or len(points) < 2:
        raise ValueError(f"a footprint must be an (N >= 2, 2) array, got shape {points.shape}")
    if np.array_equal(points[0], points[-1]):
        return points
    return np.vstack([points, points[:1]])


def ray_segments(
    pose: np.ndarray,
    distances: np.ndarray,
    bearings: np.ndarray,
    radius: float = ROBOT_RADIUS,
    max_range: float = SENSOR_RANGE,
) -> np.ndarray:
    """The rays as segments (..., n, 2, 2) in u: from the rim point at θ_i to the hit point.

    pose: (..., 3) poses (x u, y u, heading rad). distances: (..., n) hit distances
    d_i in u from the rim (MODEL R3), np.inf (or anything beyond ``max_range``) when
    nothing is hit, in which case the ray is drawn ``max_range`` long. Leading axes
    (several iterations) broadcast.
    """
    pose = np.asarray(pose, dtype=np.float64)
    angles = pose[..., 2:3] + np.asarray(bearings, dtype=np.float64)
    directions = np.stack([np.cos(angles), np.sin(angles)], axis=-1)
    starts = pose[..., None, :2] + radius * directions
    reach = np.minimum(np.asarray(distances, dtype=np.float64), max_range)
    ends = starts + reach[..., None] * directions
    return np.stack([starts, ends], axis=-2)


def heading_vector(pose: np.ndarray, length: float = ROBOT_RADIUS) -> np.ndarray:
    """The heading as a vector (2,) of ``length`` u, for the robot's arrow."""
    return length * np.array([np.cos(pose[2]), np.sin(pose[2])])
