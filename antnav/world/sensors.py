"""The 67-position sensor fan: distance, colour and contact per position (MODEL P §1, R3–R5).

All 67 rays are radial, so one ``mujoco.mj_multiRay`` call from the disc centre casts them;
the distance from the rim is then the hit distance minus r. The robot's own geoms (disc,
wheels, caster) are in geom group 3, which the rays' geom-group mask leaves out, and the
chassis body is excluded too; consumed targets are moved out of the world (antnav.world.events).
"""

from __future__ import annotations

import colorsys
import functools
import math

import mujoco
import numpy as np

from antnav.world.scale import metres, units

N_SENSORS = 67
"""Sensor positions on the front half of the rim (MODEL P §1)."""
BEARINGS_DEG = -90.0 + np.arange(N_SENSORS) * 180.0 / (N_SENSORS - 1)
"""θ_i = −90° + i·180°/66, from the heading, positive to the left (MODEL P §1)."""
BEARINGS_RAD = np.radians(BEARINGS_DEG)
RAY_GEOM_GROUPS = np.array([1, 1, 0, 0, 0, 0], dtype=np.uint8)
"""Groups the rays see: 0 repulsive, 1 attractive; not 2 (floor, visual) nor 3 (robot)."""

_STEP = math.pi / (N_SENSORS - 1)


def colour_code(rgba) -> float:
    """c = 0.2 + 0.8·hue, hue the HSV hue in [0, 1) of an rgba colour (MODEL R4).

    Blue (hue 2/3) gives 0.7333…, yellow (hue 1/6) 0.3333…; c = 0 means 'nothing seen' and is
    never a colour's code.
    """
    hue, _, _ = colorsys.rgb_to_hsv(float(rgba[0]), float(rgba[1]), float(rgba[2]))
    return 0.2 + 0.8 * hue


def contact_position(bearing: float) -> int:
    """Index of the sensor position nearest a contact bearing in radians (MODEL R5).

    The bearing is measured from the heading, positive to the left, any range; bearings
    behind ±90° go to the end positions 0 (right) and 66 (left).
    """
    wrapped = math.remainder(bearing, 2.0 * math.pi)
    clipped = min(max(wrapped, -0.5 * math.pi), 0.5 * math.pi)
    return round((clipped + 0.5 * math.pi) / _STEP)


class SensorArrays:
    """The sensor arrays of B robots, (B, 67) each, shared by a lockstep batch (MODEL R3–R5).

    ``readings`` is (4, B, 67): proximity, colour, repulsive and attractive contact flags, in
    the order of the observation keys. Each robot's :class:`Sensors` casts its rays into its
    row of ``hit_m`` / ``geom_id`` and touches into its contact rows; :meth:`read_hits` then
    turns every row's hits into proximities and colours at once. The mapping is elementwise,
    so a batch gives each robot exactly what it gets alone (a batch of one).
    """

    def __init__(self, batch: int, radius_m: float, cutoff_m: float, colour_table: np.ndarray):
        n = N_SENSORS
        self.batch = batch
        self.hit_m = np.full((batch, n), -1.0)
        """Distance from the disc centre to the hit, m; −1 when the ray hits nothing."""
        self.geom_id = np.full((batch, n), -1, dtype=np.int32)
        self.directions = np.zeros((batch, n, 3))
        # Ray directions as complex numbers e^{i(θ + heading)}: turning the fan by a heading is
        # one multiply by e^{i·heading}, written straight into the x, y columns.
        self.directions_xy = self.directions[:, :, :2].view(np.complex128)[:, :, 0]
        self.turn = np.ones(batch, dtype=np.complex128)
        """e^{i·heading} of each robot whose rays :meth:`point_rays` turns (kinematic)."""
        self.readings = np.zeros((4, batch, n))
        self._p_hit = np.array([-1.0, -0.5, 0.0, radius_m, cutoff_m])
        self._p_value = np.array([0.0, 0.0, 1.0, 1.0, 0.0])
        self._colour_table = colour_table
        self.row_tables: list[np.ndarray] | None = None
        """One colour table per row, for robots on different models (else None: one table)."""
        self._row_groups: list[tuple[np.ndarray, np.ndarray]] | None = None
        self._stacked: tuple[np.ndarray, np.ndarray] | None = None

    def set_row_tables(self, tables: list[np.ndarray]) -> None:
        """One colour table per row (robots on models of their own, MODEL R4)."""
        if len(tables) != self.batch:
            raise ValueError(f"SensorArrays: {len(tables)} colour tables for {self.batch} rows")
        self.row_tables = list(tables)
        self._stacked = None
        if all(len(t) and t[-1] == 0.0 for t in tables):
            # The tables end to end, each row's geom ids offset to its own: one take for the
            # batch. Geom id −1 then reads the entry before the row's table (the previous
            # table's last, or for row 0 the very last): 0 either way, as alone.
            offsets = np.cumsum([0] + [len(t) for t in tables[:-1]])[:, None]
            self._stacked = (np.concatenate(tables), offsets)

    def set_row_geometry(self, geometry) -> None:
        """Each row's (robot radius r, ray cutoff r + R) in m, for robots whose sensor ranges
        differ (MODEL R3): rows of one geometry are mapped together, each as it is alone."""
        geometry = [(float(r), float(cutoff)) for r, cutoff in geometry]
        if len(geometry) != self.batch:
            raise ValueError(f"SensorArrays: {len(geometry)} geometries for {self.batch} rows")
        if len(set(geometry)) == 1:
            self._p_hit = np.array([-1.0, -0.5, 0.0, *geometry[0]])
            self._row_groups = None
            return
        groups: dict[tuple[float, float], list[int]] = {}
        for b, g in enumerate(geometry):
            groups.setdefault(g, []).append(b)
        self._row_groups = [
            (np.array(rows), np.array([-1.0, -0.5, 0.0, *g])) for g, rows in groups.items()
        ]

    def point_rays(self) -> None:
        """Turn every robot's fan of rays by its ``turn`` (MODEL P §1 bearings)."""
        np.multiply(_BASE, self.turn[:, None], out=self.directions_xy)

    def clear_contacts(self) -> None:
        """Zero the contact flags before the robots touch (MODEL R5)."""
        self.readings[2:] = 0.0

    def read_hits(self) -> None:
        """p_i = max(0, 1 − d_i/R) and c_i for every row, from its hits (MODEL R3, R4).

        d_i = hit − r is the distance from the rim; p = 0 and c = 0 when nothing is hit
        within R. c_i is the hit geom's colour code.
        """
        # p(hit) as one piecewise-linear map: a miss (hit = −1) gives 0, a hit inside the disc
        # (0 ≤ hit ≤ r, only when overlapping) gives 1, then 1 − (hit − r)/R down to 0 at r + R.
        if self._row_groups is None:
            p = np.interp(self.hit_m, self._p_hit, self._p_value, left=0.0, right=0.0)
        else:
            # Robots with sensor ranges of their own: the same map, row group by row group
            # (np.interp is elementwise, so a row reads what it reads alone).
            p = np.empty_like(self.hit_m)
            for rows, p_hit in self._row_groups:
                p[rows] = np.interp(self.hit_m[rows], p_hit, self._p_value, left=0.0, right=0.0)
        self.readings[0] = p
        # c = the hit geom's code where p > 0 (ceil(p) is 1 there, else 0); geom id −1 reads
        # the table's last entry, 0.
        colour = self.readings[1]
        if self.row_tables is None:
            self._colour_table.take(self.geom_id, out=colour)
        elif self._stacked is not None:
            table, offsets = self._stacked
            table.take(self.geom_id + offsets, out=colour)
        else:
            for table, geoms, row in zip(self.row_tables, self.geom_id, colour, strict=True):
                table.take(geoms, out=row)
        colour *= np.ceil(p, out=p)


_BASE = np.exp(1j * BEARINGS_RAD)
"""e^{iθ_i} of the 67 bearings."""

NOTHING_NEAR: dict[int, float] = {}
"""``near_repulsive`` of a pose with nothing within reach (never written to)."""


class Sensors:
    """The sensors of one robot: rays (MODEL R3, R4) and contacts (MODEL R5).

    Its arrays are its row ``b`` of a :class:`SensorArrays` (its own batch of one unless
    :meth:`bind` gives it a row of a lockstep batch's): ``cast`` fills the ray hits, ``touch``
    sets the contact flags (the caller zeroes them first), and the batch's
    :meth:`SensorArrays.read_hits` maps hits to proximity and colour. They work on any
    (MjModel, MjData) pair built by antnav.world.assembly, so the dm-control Task and the fast
    Simulation share them.
    """

    def __init__(self, index, sensor_range_u: float, contact_margin_u: float, noise=None):
        self.index = index
        self.range_m = metres(sensor_range_u)
        self.radius_m = index.radius_m
        self.margin_m = metres(contact_margin_u)
        self.cutoff_m = self.radius_m + self.range_m
        self.noise = noise  # (sigma, np.random.Generator) or None: MODEL R10
        self._point = np.zeros(3)
        self._model_data = None
        self._chassis_body = int(index.chassis_body)
        self._geom_class = index.geom_class.tolist()
        self._geom_target = index.geom_target.tolist()
        self.near_repulsive: dict[int, float] = NOTHING_NEAR
        """Repulsive geoms listed by the last ``touch`` with their distance in m: every one the
        next move could reach (MODEL R6)."""
        self.touched_targets: list[int] = []
        self.touched = False
        """True once ``touch`` set a contact flag (a lone robot then clears its rows)."""
        self.repulsive_object: int = -1
        """Nearest repulsive geom in contact at the last ``touch``, −1 for none (MODEL R7)."""
        self.bind(self.own_arrays(1), 0)

    def own_arrays(self, batch: int) -> SensorArrays:
        """New :class:`SensorArrays` for ``batch`` robots with this robot's sensor geometry."""
        return SensorArrays(batch, self.radius_m, self.cutoff_m, self.index.colour_table)

    def bind(self, arrays: SensorArrays, b: int) -> None:
        """Sense into row ``b`` of ``arrays`` from now on."""
        self.arrays = arrays
        self.row = b
        self.hit_m = arrays.hit_m[b]
        self.geom_id = arrays.geom_id[b]
        self.turn = arrays.turn[b : b + 1]
        """(1,) view of e^{i·heading}, the robot's entry in ``arrays.turn``."""
        self._directions_xy = arrays.directions_xy[b]
        self._directions = arrays.directions[b].reshape(-1)
        self.proximity, self.colour, self.contact_repulsive, self.contact_attractive = (
            arrays.readings[:, b]
        )
        self._rays()

    def set_heading(self, heading: float) -> None:
        """The heading (rad) the batch's :meth:`SensorArrays.point_rays` turns the rays to."""
        self.turn[0] = complex(math.cos(heading), math.sin(heading))

    def clear_contacts(self) -> None:
        """Zero this robot's contact flags (MODEL R5)."""
        self.contact_repulsive[:] = 0.0
        self.contact_attractive[:] = 0.0

    def point_rays(self, heading: float) -> None:
        """Turn this robot's rays to ``heading`` (rad) now, without the batch."""
        np.multiply(_BASE, complex(math.cos(heading), math.sin(heading)), out=self._directions_xy)

    def attach(self, model, data) -> None:
        """Cast into ``data`` of ``model`` from now on (the robot's MjData)."""
        self._model_data = (model, data)
        self._rays()

    def _rays(self) -> None:
        if getattr(self, "_model_data", None) is None:
            return
        model, data = self._model_data
        # Every argument but the point's values is fixed: one call with all of them bound.
        self._multi_ray = functools.partial(
            mujoco.mj_multiRay,
            model,
            data,
            self._point,
            self._directions,
            RAY_GEOM_GROUPS,
            1,
            self._chassis_body,
            self.geom_id,
            self.hit_m,
            None,
            N_SENSORS,
            self.cutoff_m,
        )

    def cast(self, x: float, y: float, z: float) -> None:
        """Cast the 67 rays from the disc centre (x, y, z m), pointed already (MODEL R3, R4).

        Fills ``hit_m`` and ``geom_id``: one ``mj_multiRay``, radial rays, cutoff r + R.
        """
        point = self._point
        point[0] = x
        point[1] = y
        point[2] = z
        self._multi_ray()

    def add_noise(self) -> None:
        """Gaussian noise on the proximities of rays that see something, clipped (MODEL R10)."""
        sigma, rng = self.noise
        p = self.proximity
        seen = p > 0.0
        p[seen] += rng.normal(0.0, sigma, N_SENSORS)[seen]
        np.clip(p, 0.0, 1.0, out=p)

    def touch(self, data, x: float, y: float, heading: float) -> None:
        """Contact flags per position from the contacts listed in ``data`` (MODEL R5).

        Sets flags in the contact rows, which the caller has zeroed. A contact is a listed
        disc-object pair with distance ≤ the contact margin; its point's
        bearing picks the position (:func:`contact_position`), its geom's class the array.
        Also lists the repulsive geoms within the disc's gap (``near_repulsive``, MODEL R6),
        the nearest repulsive geom touched and the targets touched (MODEL R7).
        """
        self.touched_targets = []
        self.repulsive_object = -1
        near = self.near_repulsive = {}
        ncon = data.ncon
        if ncon == 0:
            return
        # A handful of contacts at most: plain Python beats numpy on arrays this small.
        contact = data.contact
        chassis = self.index.chassis_geom
        geom_class = self._geom_class
        margin = self.margin_m
        touching = []
        pairs = zip(contact.geom.tolist(), contact.dist.tolist(), strict=True)
        for k, ((g1, g2), dist) in enumerate(pairs):
            if g1 == chassis:
                other = g2
            elif g2 == chassis:
                other = g1
            else:
                continue
            cls = geom_class[other]
            if cls == 1 and dist < near.get(other, math.inf):
                near[other] = dist
            if cls and dist <= margin:
                touching.append((k, other, cls, dist))
        if not touching:
            return
        pos = contact.pos
        nearest = math.inf
        self.touched = True
        for k, other, cls, dist in touching:
            bearing = math.atan2(pos[k, 1] - y, pos[k, 0] - x) - heading
            i = contact_position(bearing)
            if cls == 1:
                self.contact_repulsive[i] = 1.0
                if dist < nearest:
                    nearest = dist
                    self.repulsive_object = other
            else:
                self.contact_attractive[i] = 1.0
                target = self._geom_target[other]
                if target not in self.touched_targets:
                    self.touched_targets.append(target)
        self.touched_targets.sort()

    def distances_u(self) -> np.ndarray:
        """(67,) distances from the rim to the hits, u; inf when nothing is within R (MODEL R3)."""
        d = units(self.hit_m - self.radius_m)
        d[(self.geom_id < 0) | (d >= units(self.range_m))] = np.inf
        return np.maximum(d, 0.0)
