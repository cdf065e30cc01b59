"""Physics conditions (MODEL R26): each changes what it should and nothing else."""

from __future__ import annotations

import math

import numpy as np
import pytest

from antnav.world import Simulation, WorldConfig
from antnav.world.assembly import ROBOT_PREFIX, build_model
from antnav.world.conditions import noisy_turn, run_noise_seed

BLUE = 0.2 + 0.8 * (2.0 / 3.0)
YELLOW = 0.2 + 0.8 * (1.0 / 6.0)
WALL_X5 = '<geom name="wall" class="repulsive" pos="0.55 0 0.05" size="0.05 1.5 0.05"/>'
# a wall touching the robot's front: face at x = 1.01 u, inside the 0.02 u contact margin
WALL_TOUCH = '<geom name="wall" class="repulsive" pos="0.151 0 0.05" size="0.05 1.5 0.05"/>'
FAR_TARGET = (
    '<body name="target" mocap="true" pos="-1.5 1.5 0.05"><geom class="attractive"/></body>'
)
KEYS = ("proximity", "colour", "contact_repulsive", "contact_attractive")


def sensed(spec, config=None, seed=None, drive="kinematic"):
    return Simulation(spec, drive=drive, config=config, seed=seed).sense()


def run(spec, config=None, seed=None, drive="kinematic", n=40, commands_seed=0):
    """Sensed arrays and poses of n iterations of random commands in [−15°, 15°]."""
    sim = Simulation(spec, drive=drive, config=config, seed=seed)
    commands = np.random.default_rng(commands_seed).uniform(-15.0, 15.0, n)
    out = []
    for delta in commands:
        obs = sim.sense()
        out.append(np.concatenate([obs[k] for k in KEYS] + [sim.pose]))
        sim.act(delta)
    return sim, np.array(out)


# -- noise seeds -------------------------------------------------------------------------


def test_zero_noise_with_a_run_seed_is_the_noiseless_run_bit_for_bit(shipped_worlds):
    spec = shipped_worlds["risky"]
    for drive in ("kinematic", "dynamic"):
        _, clean = run(spec, drive=drive, n=30)
        off = WorldConfig(proximity_noise=0.0, colour_misread=0.0, wheel_noise=0.0, noise_seed=7)
        _, zero = run(spec, config=off, seed=12345, drive=drive, n=30)
        assert np.array_equal(clean, zero)


def test_runs_get_independent_noise_from_their_own_seed(make_world):
    spec = make_world(WALL_X5 + FAR_TARGET)
    config = WorldConfig(proximity_noise=0.05)
    a, a_again, b = (sensed(spec, config, seed=s)["proximity"] for s in (1, 1, 2))
    assert np.array_equal(a, a_again) and not np.array_equal(a, b)
    # the run seed picks the noise: seed 1 is not the hand-made Simulation's noise_seed 0 …
    assert not np.array_equal(a, sensed(spec, config)["proximity"])
    # … and noise_seed still selects another realisation for the same run
    other = WorldConfig(proximity_noise=0.05, noise_seed=3)
    assert not np.array_equal(a, sensed(spec, other, seed=1)["proximity"])
    seeds = {run_noise_seed(0, s) for s in range(1000)}
    assert len(seeds) == 1000 and all(0 <= s < 2**63 for s in seeds)
    assert run_noise_seed(5, None) == 5


def test_a_suite_batch_records_each_runs_noise_seed(tmp_path):
    from antnav.runs.batch import run_batch
    from antnav.runs.results import read_summary, write_run
    from antnav.runs.spec import RunSpec

    specs = [
        RunSpec("empty", "system1", "kinematic", seed, 0, 20, world_config={"proximity_noise": 0.1})
        for seed in (3, 4)
    ]
    together = run_batch(specs)
    alone = run_batch(specs[1:])
    # the second run's noise does not depend on its batch
    assert np.array_equal(together[1].poses, alone[0].poses)
    used = []
    for k, result in enumerate(together):
        write_run(tmp_path / str(k), result)
        used.append(read_summary(tmp_path / str(k))["noise_seed_used"])
    sims = [
        Simulation(shipped_world("empty"), config=WorldConfig(proximity_noise=0.1), seed=s)
        for s in (3, 4)
    ]
    assert used == [sim.noise_seed for sim in sims] and used[0] != used[1]


#: sha256 of the poses of the two noisy suite runs below, as saved before the episode's
#: seed seeded make_env's noise (issue 35): suites seed their runs' noise as they did.
SUITE_NOISE_POSES = {
    "kinematic": "d1be26e3221c43ad9dfe54a5e49030fc19aeeec94974b9bd11c33b273d55bbee",
    "dynamic": "4c88a975fe5ee87c2a60985b823f510fa4f5a8a17e33a51da5fc15d17fb9a38b",
}


@pytest.mark.parametrize("drive", ["kinematic", "dynamic"])
def test_a_suites_noisy_runs_are_what_they_were(drive):
    import hashlib

    from antnav.runs.batch import run_batch
    from antnav.runs.spec import RunSpec

    noise = {"proximity_noise": 0.1, "wheel_noise": 0.15, "colour_misread": 0.3}
    specs = [RunSpec("risky", "system2", drive, s, 0, 60, world_config=noise) for s in (1, 2)]
    poses = b"".join(np.ascontiguousarray(r.poses).tobytes() for r in run_batch(specs))
    assert hashlib.sha256(poses).hexdigest() == SUITE_NOISE_POSES[drive]


def shipped_world(name):
    from antnav.world import load_world

    return load_world(name)


# -- colour misreadings --------------------------------------------------------------------


def test_misreading_at_probability_one_swaps_every_seen_colour_and_nothing_else(make_world):
    spec = make_world(WALL_X5 + FAR_TARGET)
    clean = sensed(spec)
    misread = sensed(spec, WorldConfig(colour_misread=1.0), seed=0)
    seen = clean["colour"] > 0
    assert seen.sum() > 20 and np.all(clean["colour"][seen] == pytest.approx(BLUE))
    # the only other class is the yellow target: every seen wall ray reads yellow
    assert misread["colour"][seen] == pytest.approx(YELLOW)
    assert np.all(misread["colour"][~seen] == 0.0)  # nothing seen stays nothing
    for key in ("proximity", "contact_repulsive", "contact_attractive"):
        assert np.array_equal(misread[key], clean[key])


def test_misreadings_happen_at_their_probability(make_world):
    spec = make_world(WALL_X5 + FAR_TARGET)
    sim = Simulation(spec, config=WorldConfig(colour_misread=0.3), seed=9)
    seen = flipped = 0
    for _ in range(200):
        colour = sim.sense()["colour"]
        seen += int(np.sum(colour > 0))
        flipped += int(np.sum(np.isclose(colour, YELLOW)))
    # binomial: n ≈ 6000, sd of the fraction ≈ 0.006, so ±0.03 is 5 sd
    assert flipped / seen == pytest.approx(0.3, abs=0.03)


# -- dead sensor ---------------------------------------------------------------------------


@pytest.mark.parametrize("position", [12, 33, 54])
def test_a_dead_sensor_reads_zero_at_its_position_only(make_world, position):
    spec = make_world(WALL_TOUCH + FAR_TARGET, starts=("0 0 0", "0 0 90", "0 0 -90"))
    clean = sensed(spec)
    dead = sensed(spec, WorldConfig(dead_sensor=position))
    assert clean["contact_repulsive"][33] == 1.0  # the wall touches the front position
    assert clean["proximity"][position] > 0 and clean["colour"][position] > 0
    others = np.arange(67) != position
    for key in KEYS:
        assert dead[key][position] == 0.0
        assert np.array_equal(dead[key][others], clean[key][others])


def test_a_dead_contact_sensor_still_lets_the_world_count_the_collision(make_world):
    spec = make_world(WALL_TOUCH + FAR_TARGET)
    sim = Simulation(spec, config=WorldConfig(dead_sensor=33))
    obs = sim.sense()
    assert obs["contact_repulsive"].sum() == 0.0
    assert [e.kind for e in sim.events] == ["collision"]


# -- wheel-speed noise ---------------------------------------------------------------------


def test_kinematic_wheel_noise_turns_by_the_wheel_error_and_keeps_the_step(make_world):
    # a wall 100 u ahead: 300 moves of 0.28 u never reach it
    spec = make_world(
        FAR_TARGET + '<geom name="w" class="repulsive" pos="10.05 0 0.05" size="0.05 15 0.05"/>'
    )
    sim = Simulation(spec, config=WorldConfig(wheel_noise=0.1), seed=1)
    turns = []
    for _ in range(300):
        sim.sense()
        before = sim.pose
        sim.act(0.0)
        after = sim.pose
        assert math.hypot(*(after[:2] - before[:2])) == pytest.approx(0.28)
        turns.append(math.remainder(after[2] - before[2], math.tau))
    # θ' − θ = v(ε_R − ε_L)/(2b) at θ = 0: sd = 0.28 · 0.1 · √2 / (2 · 0.75) = 0.02640 rad
    assert np.std(turns) == pytest.approx(0.02640, rel=0.15)
    assert abs(np.mean(turns)) < 0.006


def test_noisy_turn_with_equal_wheel_errors_keeps_the_turn():
    class Equal:
        def normal(self, mean, sd, n):
            return np.array([0.2, 0.2])

    # ε_L = ε_R = ε: θ' = θ + [(v + θb) − (v − θb)]ε/(2b) = θ(1 + ε)
    assert noisy_turn(10.0, 0.1, 0.28, 0.75, Equal()) == pytest.approx(12.0)


def test_dynamic_wheel_noise_perturbs_the_wheel_commands(shipped_worlds):
    spec = shipped_worlds["empty"]
    clean = Simulation(spec, drive="dynamic")
    noisy = Simulation(spec, drive="dynamic", config=WorldConfig(wheel_noise=0.2), seed=3)
    for sim in (clean, noisy):
        sim.sense()
        sim.act(5.0)
    assert not np.array_equal(clean.data.ctrl, noisy.data.ctrl)
    ratio = noisy.data.ctrl / clean.data.ctrl
    assert np.all(np.abs(ratio - 1.0) < 1.0) and not np.allclose(ratio, 1.0)


# -- model conditions ----------------------------------------------------------------------


def _geom_and_body_arrays(model):
    names = [n for n in dir(model) if n.startswith(("geom_", "body_", "dof_", "jnt_"))]
    return {n: np.array(getattr(model, n)) for n in names if not callable(getattr(model, n))}


def test_defaults_leave_the_robot_file_values(shipped_worlds):
    model, _ = build_model(shipped_worlds["empty"].source, "dynamic", WorldConfig())
    wheel = model.geom(ROBOT_PREFIX + "left_wheel").id
    chassis = model.body(ROBOT_PREFIX + "chassis").id
    assert model.geom_friction[wheel][0] == 1.0 and model.geom_priority[wheel] == 0
    assert model.body_mass[chassis] == pytest.approx(0.4)  # models/robot.xml


def test_friction_and_mass_change_their_arrays_only(shipped_worlds):
    source = shipped_worlds["empty"].source
    base = _geom_and_body_arrays(build_model(source, "dynamic", WorldConfig())[0])
    model, _ = build_model(source, "dynamic", WorldConfig(wheel_friction=0.3, robot_mass=0.8))
    changed = _geom_and_body_arrays(model)
    wheels = [model.geom(ROBOT_PREFIX + w).id for w in ("left_wheel", "right_wheel")]
    chassis = model.body(ROBOT_PREFIX + "chassis").id
    assert np.all(model.geom_friction[wheels, 0] == 0.3)
    assert np.all(model.geom_priority[wheels] == 2)
    assert model.body_mass[chassis] == pytest.approx(0.8)
    assert model.body_inertia[chassis] == pytest.approx(2.0 * base["body_inertia"][chassis])
    differ = {n for n in base if not np.array_equal(base[n], changed[n])}
    # subtree mass and the inverse weights follow the mass; nothing else moves
    assert differ <= {
        "geom_friction",
        "geom_priority",
        "body_mass",
        "body_inertia",
        "body_subtreemass",
        "body_invweight0",
        "dof_invweight0",
        "dof_M0",
    }
    assert {"geom_friction", "geom_priority", "body_mass", "body_inertia"} <= differ


def test_kinematic_model_ignores_friction_and_mass(shipped_worlds):
    source = shipped_worlds["empty"].source
    base = _geom_and_body_arrays(build_model(source, "kinematic", WorldConfig())[0])
    other = build_model(source, "kinematic", WorldConfig(wheel_friction=0.3, robot_mass=2.0))[0]
    changed = _geom_and_body_arrays(other)
    assert all(np.array_equal(base[n], changed[n]) for n in base)


def test_a_heavier_robot_accelerates_slower(shipped_worlds):
    spec = shipped_worlds["empty"]
    moved = []
    for mass in (0.4, 4.0):
        sim = Simulation(spec, drive="dynamic", config=WorldConfig(robot_mass=mass))
        start = sim.pose
        sim.sense()
        sim.act(0.0)
        moved.append(math.hypot(*(sim.pose[:2] - start[:2])))
    assert 0.0 < moved[1] < moved[0]  # same wheel torque limit, ten times the mass


# -- validation and health -----------------------------------------------------------------


@pytest.mark.parametrize(
    ("values", "problem"),
    [
        ({"colour_misread": 1.5}, r"colour_misread must be a number in \[0.0, 1.0\]"),
        ({"colour_misread": "often"}, "colour_misread must be a real number"),
        ({"wheel_friction": 0.0}, "wheel_friction must be a number in"),
        ({"robot_mass": float("nan")}, "robot_mass must be a number in"),
        ({"wheel_noise": -0.1}, "wheel_noise must be a number in"),
        ({"dead_sensor": 67}, "dead_sensor must be an integer position in -1..66"),
        ({"dead_sensor": 3.0}, "dead_sensor must be an integer"),
        ({"noise_seed": -1}, r"noise_seed must be an integer in \[0, 2\*\*63\)"),
    ],
)
def test_bad_condition_values_name_the_key(values, problem):
    with pytest.raises(ValueError, match=problem):
        WorldConfig.from_dict(values)


CONDITIONS = [  # the strong strengths of tasks/physics/
    {"proximity_noise": 0.15},
    {"colour_misread": 0.2},
    {"wheel_friction": 0.15},
    {"robot_mass": 0.8},
    {"robot_mass": 1.6},  # pinned at its first wall (MODEL R26), still healthy
    {"wheel_noise": 0.15},
    {"dead_sensor": 33},
    {"physics_timestep": 0.0025},
    {"physics_timestep": 0.01},  # the larger steps the convergence test decides on
    {"physics_timestep": 0.02},
]


@pytest.mark.slow
@pytest.mark.parametrize(
    "values", CONDITIONS, ids=lambda v: f"{next(iter(v))}={next(iter(v.values()))}"
)
def test_dynamic_run_under_each_condition_raises_no_mujoco_warning(shipped_worlds, values):
    spec = shipped_worlds["risky"]
    sim = Simulation(spec, drive="dynamic", start=1, config=WorldConfig(**values), seed=1)
    commands = np.random.default_rng(0).uniform(-20.0, 20.0, 2000)
    poses = []
    for delta in commands:
        sim.sense()
        poses.append(sim.pose)
        sim.act(delta)
    assert sim.warnings() == {}
    poses = np.array(poses)
    assert np.all(np.isfinite(poses))
    assert np.abs(poses[:, :2]).max() < 20.0 - 1.0 + 0.05  # no tunnelling out of the walls
