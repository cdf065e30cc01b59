"""The two drive modes (MODEL P §1, R6): turn-then-move with a stop short of walls; wheels."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from antnav.world import Simulation, WorldConfig

# Wall face: the plane x = 2.5 u (centre 3 u, half thickness 0.5 u).
WALL = '<geom name="wall" class="repulsive" pos="0.3 0 0.05" size="0.05 1.5 0.05"/>'
TARGET = '<body name="target" mocap="true" pos="-1.5 1.5 0.05"><geom class="attractive"/></body>'
STARTS = ("0 0 0", "0 0 30", "0 0 -90")


@pytest.fixture
def wall_world(make_world):
    return make_world(WALL + TARGET, starts=STARTS)


def test_kinematic_move_toward_a_wall_stops_0_01_u_short(wall_world):
    """Five full moves of 0.28 u, then the rim would pass x = 2.5: it stops at 2.49."""
    sim = Simulation(wall_world, start=0)
    xs = []
    for _ in range(6):
        obs = sim.sense()
        assert not obs["contact_repulsive"].any() and sim.events == []
        sim.act(0.0)
        xs.append(sim.pose[0])
    np.testing.assert_allclose(xs, [0.28, 0.56, 0.84, 1.12, 1.40, 1.49], atol=1e-7)
    assert sim.pose[0] <= 1.49 + 1e-9  # never closer than 0.01 u
    obs = sim.sense()  # the next iteration senses the contact, dead ahead
    assert np.flatnonzero(obs["contact_repulsive"]).tolist() == [33]
    assert not obs["contact_attractive"].any()
    assert obs["proximity"][33] == pytest.approx(1.0 - 0.01 / 8.0, abs=1e-7)
    assert [(e.kind, e.object, e.iteration) for e in sim.events] == [("collision", "wall", 6)]
    assert (sim.events[0].x, sim.events[0].y) == (sim.pose[0], sim.pose[1])  # the robot centre


def test_one_collision_per_contact_episode_however_long(wall_world):
    sim = Simulation(wall_world, start=0)
    collisions = []
    commands = [0.0] * 6 + [0.0] * 20  # reach the wall, then push against it for 20 iterations
    commands += [15.0] * 12 + [0.0] * 10  # turn away (180°) and leave
    commands += [15.0] * 12 + [0.0] * 20  # turn back and hit it again
    contact_iterations = []
    for delta in commands:
        obs = sim.sense()
        if obs["contact_repulsive"].any():
            contact_iterations.append(sim.iteration)
        collisions += [e.iteration for e in sim.events if e.kind == "collision"]
        sim.act(delta)
    episodes = 1 + sum(1 for a, b in itertools.pairwise(contact_iterations) if b != a + 1)
    assert episodes == 2 and len(contact_iterations) > 30
    assert len(collisions) == 2
    assert collisions[0] == contact_iterations[0]


def test_stop_distance_is_a_parameter(make_world):
    spec = make_world(WALL + TARGET, starts=STARTS)
    sim = Simulation(spec, start=0, config=WorldConfig(stop_short=0.004, contact_margin=0.01))
    for _ in range(8):
        sim.sense()
        sim.act(0.0)
    assert sim.pose[0] == pytest.approx(2.5 - 1.0 - 0.004, abs=1e-7)
    assert sim.sense()["contact_repulsive"][33] == 1.0


def test_oblique_approach_stops_short_and_senses_the_contact_bearing(wall_world):
    """Heading 30°: the disc still stops with its rim 0.01 u from the plane; the contact
    point is straight east, bearing −30°, which is position 22 (θ_22 = −30°)."""
    sim = Simulation(wall_world, start=1)
    for _ in range(10):
        sim.sense()
        sim.act(0.0)
    assert sim.pose[0] == pytest.approx(1.49, abs=1e-7)
    obs = sim.sense()
    assert np.flatnonzero(obs["contact_repulsive"]).tolist() == [22]


def test_stop_short_of_a_round_obstacle_off_the_path(make_world):
    """A cylinder of radius 2 u centred at (6, 1): moving along y = 0 the robot stops when
    the centre distance is 1 + 2 + 0.01 u, at x = 6 − √(3.01² − 1)."""
    body = (
        '<geom name="obstacle_drum" type="cylinder" class="repulsive" pos="0.6 0.1 0.05" '
        'size="0.2 0.05"/>' + TARGET
    )
    sim = Simulation(make_world(body, starts=STARTS), start=0)
    for _ in range(20):
        sim.sense()
        sim.act(0.0)
    x_stop = 6.0 - math.sqrt(3.01**2 - 1.0)
    assert sim.pose[0] == pytest.approx(x_stop, abs=1e-5)
    assert sim.pose[1] == 0.0
    obs = sim.sense()
    bearing = math.degrees(math.atan2(1.0, 6.0 - x_stop))
    assert np.flatnonzero(obs["contact_repulsive"]).tolist() == [round((bearing + 90) / (180 / 66))]


def test_kinematic_turn_is_left_positive_then_move(wall_world):
    sim = Simulation(wall_world, start=2)  # heading −90°, nothing ahead
    sim.sense()
    sim.act(10.0)
    heading = math.radians(-80.0)
    np.testing.assert_allclose(
        sim.pose, [0.28 * math.cos(heading), 0.28 * math.sin(heading), heading], atol=1e-12
    )


def test_turn_is_clipped_to_15_degrees_and_nan_is_an_error(wall_world):
    sim = Simulation(wall_world, start=2)
    sim.sense()
    sim.act(40.0)
    assert math.degrees(sim.pose[2]) == pytest.approx(-75.0)
    sim.act(-100.0)
    assert math.degrees(sim.pose[2]) == pytest.approx(-90.0)
    for bad in (math.nan, math.inf, -math.inf):
        with pytest.raises(ValueError, match="finite"):
            sim.act(bad)
    with pytest.raises(ValueError, match="number of degrees"):
        sim.act("left")
    assert sim.iteration == 2  # refused commands do not count


def unwrapped_turn(poses) -> float:
    return math.degrees(np.unwrap(np.asarray(poses)[:, 2])[-1] - poses[0][2])


def drive(sim, commands):
    poses = [sim.pose]
    for delta in commands:
        sim.sense()
        sim.act(delta)
        poses.append(sim.pose)
    return poses


def test_dynamic_drive_goes_straight_at_v(shipped_worlds):
    """40 iterations straight: 40 × 0.28 = 11.2 u, less a little for starting from rest."""
    sim = Simulation(shipped_worlds["empty"], drive="dynamic", start=0)  # at (0, 0) heading +y
    poses = drive(sim, [0.0] * 40)
    travelled = np.hypot(*(poses[-1][:2] - poses[0][:2]))
    assert 0.95 * 11.2 < travelled <= 11.2 * 1.01
    assert abs(unwrapped_turn(poses)) < 3.0
    assert sim.warnings() == {}


@pytest.mark.parametrize("delta", [15.0, -15.0])
def test_dynamic_drive_turns_left_for_positive_delta(shipped_worlds, delta):
    """Six iterations of δ: about 6δ = ±90° (wheels slip a little)."""
    sim = Simulation(shipped_worlds["empty"], drive="dynamic", start=0)
    turn = unwrapped_turn(drive(sim, [delta] * 6))
    assert turn == pytest.approx(6 * delta, rel=0.2)


def _response(spec, step: float) -> tuple[float, float]:
    """u travelled in 40 straight iterations from rest, then ° turned by 6 × 15° and 10 straight."""
    sim = Simulation(spec, drive="dynamic", start=0, config=WorldConfig(physics_timestep=step))
    straight = drive(sim, [0.0] * 40)
    travelled = float(np.hypot(*(straight[-1][:2] - straight[0][:2])))
    turned = unwrapped_turn(drive(sim, [15.0] * 6 + [0.0] * 10))
    return travelled, turned


@pytest.mark.parametrize(("step", "converged"), [(0.0025, True), (0.01, True), (0.02, False)])
def test_the_wheels_respond_alike_at_converged_physics_steps(shipped_worlds, step, converged):
    """The physics step (MODEL R6, R26) is converged where the drive's response is that of the
    default 0.005 s within 1 % of distance and 3 % of turn: true at half and twice the step;
    at four times it (5 steps an iteration) the wheel servos lag and the turn falls short by
    about a quarter, so 0.02 s is not a valid step whatever the claims say."""
    base_distance, base_turn = _response(shipped_worlds["empty"], 0.005)
    distance, turn = _response(shipped_worlds["empty"], step)
    assert 0.95 * 11.2 < base_distance and base_turn == pytest.approx(90.0, rel=0.1)
    alike = distance == pytest.approx(base_distance, rel=0.01) and turn == pytest.approx(
        base_turn, rel=0.03
    )
    assert alike == converged


def test_dynamic_drive_pushing_a_wall_is_stable_and_does_not_tunnel(shipped_worlds):
    """Straight at the north wall (inner face y = 20 u) for 300 iterations: the robot stays
    outside it, senses it dead ahead, and MuJoCo raises no warning."""
    sim = Simulation(shipped_worlds["empty"], drive="dynamic", start=0)
    collisions = []
    ys = []
    for _ in range(300):
        obs = sim.sense()
        collisions += [e for e in sim.events if e.kind == "collision"]
        sim.act(0.0)
        ys.append(sim.pose[1])
    assert max(ys) < 20.0 - 1.0 + 0.05
    assert ys[-1] > 20.0 - 1.0 - 0.02  # in contact, within the contact margin
    assert obs["contact_repulsive"][30:37].any()
    assert len(collisions) == 1 and collisions[0].object == "wall_north"
    assert sim.warnings() == {}
    up = sim.data.xmat[sim.index.chassis_body].reshape(3, 3)[:, 2]  # the body's z axis
    assert math.degrees(math.acos(min(1.0, up[2]))) < 5.0  # upright


def test_dynamic_robot_pressed_against_a_wall_turns_away(shipped_worlds):
    """Pinned against the north wall, the innate turn (+15° per iteration) must free the robot:
    with a free joint it rolled onto one wheel and turned 17° in 30 iterations."""
    sim = Simulation(shipped_worlds["empty"], drive="dynamic", start=0)  # heading 90°, north
    for _ in range(90):
        sim.sense()
        sim.act(0.0)
    assert sim.sense()["contact_repulsive"].any()
    turned = 0.0
    for _ in range(30):
        before = sim.pose[2]
        sim.sense()
        sim.act(15.0)
        turned += math.remainder(sim.pose[2] - before, math.tau)
    assert math.degrees(turned) > 180.0  # kinematic: 450°
    assert not sim.sense()["contact_repulsive"].any()
    assert sim.warnings() == {}


def _thin_wall(centre_u: float) -> str:
    """A wall 0.02 u thick across the robot's path, its centre at x = ``centre_u``."""
    return (
        f'<geom name="thin" class="repulsive" pos="{centre_u / 10} 0 0.05" '
        'size="0.001 1.5 0.05"/>' + TARGET
    )


@pytest.mark.parametrize("offset", np.linspace(0.0, 2.0, 9))
def test_the_fastest_allowed_move_cannot_pass_a_thin_wall(make_world, offset):
    """v = 2r (MAX_SPEED_U) wherever the wall falls in a move: the centre's path lies in the
    start and end discs, so the end disc overlaps any wall it would cross (MODEL R6)."""
    from antnav.world.config import MAX_SPEED_U

    centre = 3.0 + offset  # the wall's near face is 2.99 + offset u ahead of the centre
    sim = Simulation(
        make_world(_thin_wall(centre), starts=STARTS), config=WorldConfig(speed=MAX_SPEED_U)
    )
    for _ in range(6):
        sim.sense()
        sim.act(0.0)
        assert sim.pose[0] + 1.0 <= centre - 0.01, "the disc crossed the wall's near face"
    assert sim.pose[0] == pytest.approx(centre - 0.01 - 1.0 - 0.01, abs=1e-6)


def test_a_move_longer_than_the_diameter_would_jump_a_thin_wall(make_world):
    """Why speeds above 2r are refused: with the check at the end of the move only, a 2.6 u
    move from 0.5 u before a 0.02 u wall ends with the whole disc beyond it."""
    from antnav.world.scale import metres

    with pytest.raises(ValueError, match="speed"):
        WorldConfig(speed=2.6)
    sim = Simulation(make_world(_thin_wall(1.51), starts=STARTS), config=WorldConfig(speed=2.0))
    sim._kinematic.step_m = metres(2.6)  # what validation refuses, forced on the drive
    sim.sense()
    sim.act(0.0)
    assert sim.pose[0] - 1.0 > 1.52  # the disc's back is past the wall's far face: tunnelled
