"""Conditions a physical robot meets, applied on top of the world model (MODEL R26).

Each condition is a :class:`~antnav.world.config.WorldConfig` field whose default leaves the
world exactly as it was (default off):

======================  =======  ==========  ================================================
field                   default  range       effect
======================  =======  ==========  ================================================
``proximity_noise``     0        0 … 0.5     σ of Gaussian noise on hit proximities (R10)
``colour_misread``      0        0 … 1       probability a seen ray's colour code is replaced
``wheel_friction``      1.0      0.05 … 3    μ, sliding friction of the wheels (dynamic)
``robot_mass``          0.4      0.1 … 4     kg, the chassis mass; inertia scales with it
``wheel_noise``         0        0 … 0.5     σ of the relative error of each wheel's speed
``dead_sensor``         −1       −1 … 66     a position reading 0 (proximity, colour, contact)
======================  =======  ==========  ================================================

The sensed-array conditions act after the sensors (noise, then misreadings, then the dead
position, so a dead position reads exactly 0); the actuation condition acts on the command;
the model conditions edit the robot's MJCF before compilation. Random conditions draw from
generators seeded by the run's noise seed (:func:`run_noise_seed`), one stream per condition,
so turning one on never changes another's draws, and the brain's generator is untouched.
"""

from __future__ import annotations

import math

import numpy as np

from antnav.world.errors import WorldConfigError

N_POSITIONS = 67
"""Sensor positions (MODEL P §1); the dead position is an index into them."""

#: Documented ranges, (low, high) inclusive, and the default of each condition.
RANGES = {
    "proximity_noise": (0.0, 0.5),
    "colour_misread": (0.0, 1.0),
    "wheel_friction": (0.05, 3.0),
    "robot_mass": (0.1, 4.0),
    "wheel_noise": (0.0, 0.5),
    "dead_sensor": (-1, N_POSITIONS - 1),
}
DEFAULTS = {
    "proximity_noise": 0.0,
    "colour_misread": 0.0,
    "wheel_friction": 1.0,
    "robot_mass": 0.4,
    "wheel_noise": 0.0,
    "dead_sensor": -1,
}
"""``wheel_friction`` and ``robot_mass`` defaults are the values of ``models/robot.xml``."""

CONDITIONS = tuple(DEFAULTS)
#: Streams of the condition generators (children of the run's noise seed).
_MISREAD_STREAM, _WHEEL_STREAM = 1, 2


def check_condition(name: str, value) -> None:
    """Raise ValueError naming ``name`` unless ``value`` is in its documented range."""
    low, high = RANGES[name]
    if name == "dead_sensor":
        whole = isinstance(value, int) and not isinstance(value, bool)
        if not whole or not low <= value <= high:
            raise WorldConfigError(
                name,
                f"world config: dead_sensor must be an integer position in {low}..{high} "
                f"(−1: none), got {value!r}",
            )
        return
    number = isinstance(value, int | float) and not isinstance(value, bool)
    if not number or not math.isfinite(value) or not low <= value <= high:
        raise WorldConfigError(
            name, f"world config: {name} must be a number in [{low}, {high}], got {value!r}"
        )


def run_noise_seed(noise_seed: int, run_seed: int | None) -> int:
    """The seed of a run's sensor and actuation noise (MODEL R10, R26).

    Without a run seed (a Simulation made by hand) it is ``noise_seed`` itself, as before;
    with one it is a 63-bit integer drawn by ``numpy.random.SeedSequence([noise_seed,
    run_seed])``, so every run of a suite gets independent noise and ``noise_seed`` still
    selects another noise realisation for the same runs.
    """
    if run_seed is None:
        return int(noise_seed)
    state = np.random.SeedSequence([int(noise_seed), int(run_seed)]).generate_state(2, np.uint32)
    return int(state[0]) | (int(state[1] & 0x7FFFFFFF) << 32)


# -- sensed arrays ------------------------------------------------------------------------


def misread_colours(colour, geom_id, geom_class, alternatives, probability, rng) -> None:
    """Replace, in place, each seen colour code with probability p by another class's code.

    ``colour`` (67,) codes c_i (0: nothing seen), ``geom_id`` the ray's hit geom (−1 none),
    ``geom_class`` per geom (1 repulsive, 2 attractive, last entry 0), ``alternatives`` maps a
    class to the array of the other class's colour codes in this world. A misread ray reports
    one of them, drawn uniformly: a wall seen in a target's colour or a target in a wall's.
    Rays that see nothing stay 0 (no object, no colour). Draws 67 uniforms every call.
    """
    flip = rng.random(N_POSITIONS) < probability
    flip &= colour > 0.0
    for i in np.flatnonzero(flip):
        codes = alternatives[int(geom_class[geom_id[i]])]
        colour[i] = codes[rng.integers(len(codes))]


def kill_position(position: int, *arrays) -> None:
    """Zero, in place, position ``position`` of each (67,) array: a dead sensor reads 0."""
    for array in arrays:
        array[position] = 0.0


# -- actuation --------------------------------------------------------------------------


def noisy_wheels(ctrl, actuators, sigma: float, rng) -> None:
    """Multiply each wheel's commanded speed ω by (1 + ε), ε ~ N(0, σ), in place (dynamic).

    Models uneven motors and wheel slip on top of MuJoCo's own traction; the servos'
    ctrlrange still clips.
    """
    left, right = actuators
    eps = rng.normal(0.0, sigma, 2)
    ctrl[left] *= 1.0 + eps[0]
    ctrl[right] *= 1.0 + eps[1]


def noisy_turn(delta_deg: float, sigma: float, step_u: float, half_track_u: float, rng) -> float:
    """The turn, degrees, a kinematic robot makes when its wheel speeds err by (1 + ε).

    Wheels asked for v ± θ·b per iteration (θ = δ in rad, b the half track) travel
    (v ± θ·b)(1 + ε_R,L), ε ~ N(0, σ), which turns the robot by
    θ' = θ + [(v + θb)ε_R − (v − θb)ε_L] / (2b). Only the turn changes: the step stays v,
    because the contacts listed at a pose cover one move of v (MODEL R6), and the turn is not
    clipped again (the error is the robot's, not a command).
    """
    theta = math.radians(delta_deg)
    eps_l, eps_r = rng.normal(0.0, sigma, 2)
    v, b = step_u, half_track_u
    theta += ((v + theta * b) * eps_r - (v - theta * b) * eps_l) / (2.0 * b)
    return math.degrees(theta)


# -- the model ----------------------------------------------------------------------------


def set_wheel_friction(robot_mjcf, mu: float) -> None:
    """Give both wheel geoms sliding friction μ and priority over the floor.

    MuJoCo takes the larger friction of a contact's two geoms unless one has the higher
    priority; priority 2 (the caster has 1) makes μ the wheel–floor friction whatever the
    floor's, so values below the floor's 1 take effect too.
    """
    for name in ("left_wheel", "right_wheel"):
        geom = robot_mjcf.find("geom", name)
        geom.friction = (mu, 0.005, 0.0001)
        geom.priority = 2


def set_robot_mass(robot_mjcf, mass_kg: float) -> None:
    """Set the chassis mass to ``mass_kg``; its inertia scales by the same factor (same shape)."""
    inertial = robot_mjcf.find("body", "chassis").inertial
    factor = mass_kg / float(inertial.mass)
    inertial.mass = mass_kg
    inertial.diaginertia = tuple(float(v) * factor for v in inertial.diaginertia)


def apply_to_robot(robot_mjcf, config, dynamic: bool) -> None:
    """Edit the robot's MJCF for the model conditions (dynamic drive only; defaults: nothing).

    The kinematic robot has no dynamics: friction and mass do not act on it.
    """
    if not dynamic:
        return
    if config.wheel_friction != DEFAULTS["wheel_friction"]:
        set_wheel_friction(robot_mjcf, config.wheel_friction)
    if config.robot_mass != DEFAULTS["robot_mass"]:
        set_robot_mass(robot_mjcf, config.robot_mass)


# -- one Simulation's conditions --------------------------------------------------------


class Conditions:
    """The sensed-array and actuation conditions of one Simulation (MODEL R26)."""

    def __init__(self, config, index, drive: str, seed: int):
        self.misread = float(config.colour_misread)
        self.dead = int(config.dead_sensor)
        self.wheel_sigma = float(config.wheel_noise)
        self.dynamic = drive == "dynamic"
        self.seed = seed
        self._misread_rng = np.random.default_rng([seed, _MISREAD_STREAM])
        self._wheel_rng = np.random.default_rng([seed, _WHEEL_STREAM])
        self._geom_class = index.geom_class
        self._alternatives = _alternatives(index)
        self._actuators = index.wheel_actuators
        self._step_u = config.speed
        self._half_track_u = index.half_track_m * 10.0  # 1 u = 0.1 m (MODEL R1)

    def sensed(self, sensors) -> None:
        """Apply misreadings and the dead position to the arrays the sensors just left."""
        if self.misread > 0.0:
            misread_colours(
                sensors.colour,
                sensors.geom_id,
                self._geom_class,
                self._alternatives,
                self.misread,
                self._misread_rng,
            )
        if self.dead >= 0:
            kill_position(
                self.dead,
                sensors.proximity,
                sensors.colour,
                sensors.contact_repulsive,
                sensors.contact_attractive,
            )

    def turn(self, delta_deg: float) -> float:
        """The kinematic turn after wheel-speed noise (identity when it is off)."""
        if self.dynamic or self.wheel_sigma == 0.0:
            return delta_deg
        return noisy_turn(
            delta_deg, self.wheel_sigma, self._step_u, self._half_track_u, self._wheel_rng
        )

    def wheels(self, data) -> None:
        """Perturb the dynamic drive's wheel commands in ``data.ctrl`` (identity when off)."""
        if self.dynamic and self.wheel_sigma > 0.0:
            noisy_wheels(data.ctrl, self._actuators, self.wheel_sigma, self._wheel_rng)


def _alternatives(index) -> dict[int, np.ndarray]:
    """Class → the distinct colour codes of the other class's geoms in this world."""
    codes = {}
    for cls, geoms in ((1, index.repulsive_geoms), (2, index.attractive_geoms)):
        codes[cls] = np.unique(index.colour_table[geoms])
    return {1: codes[2], 2: codes[1]}


def for_simulation(config, index, drive: str, seed: int) -> Conditions | None:
    """The Simulation's conditions, or None when every sensed/actuation condition is off."""
    off = config.colour_misread == 0.0 and config.dead_sensor < 0 and config.wheel_noise == 0.0
    return None if off else Conditions(config, index, drive, seed)
