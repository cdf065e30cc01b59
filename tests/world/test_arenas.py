"""World families built in code (MODEL R25): the defaults are today's files, geom for geom;
other values give the geometry the parameters say, measured on the compiled model."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from antnav.world import Simulation, load_world
from antnav.world.assembly import build_model
from antnav.world.families import EmptyParams, RiskyParams, family_params
from antnav.world.worlds import WORLDS_DIR


def _model_arrays(model: mujoco.MjModel) -> dict:
    """Every array and size of a compiled model (geoms, bodies, numerics, names ...)."""
    out = {}
    for name in dir(model):
        if name.startswith("_"):
            continue
        value = getattr(model, name)
        if isinstance(value, np.ndarray | int | float) and not isinstance(value, bool):
            out[name] = value
    return out


@pytest.mark.parametrize("world", ["empty", "risky"])
@pytest.mark.parametrize("drive", ["kinematic", "dynamic"])
def test_the_default_family_compiles_to_the_files_model(world, drive):
    built, _ = build_model(family_params(world), drive)
    shipped, _ = build_model(WORLDS_DIR / f"{world}.xml", drive)
    ours, theirs = _model_arrays(built), _model_arrays(shipped)
    assert ours.keys() == theirs.keys()
    differ = [k for k in ours if not np.array_equal(ours[k], theirs[k], equal_nan=True)]
    assert differ == []
    # and, spelled out, geom by geom
    assert built.ngeom == shipped.ngeom
    for g in range(built.ngeom):
        a, b = built.geom(g), shipped.geom(g)
        assert a.name == b.name
        for field in ("type", "size", "pos", "quat", "rgba", "contype", "conaffinity", "group"):
            assert np.array_equal(getattr(a, field), getattr(b, field)), (a.name, field)


def test_the_default_family_spec_is_the_files_spec():
    for world in ("empty", "risky"):
        built, shipped = load_world(world), load_world(WORLDS_DIR / f"{world}.xml")
        assert built.path is None and built.params == family_params(world)
        assert shipped.params is None
        assert built.starts == shipped.starts
        assert built.bounds == shipped.bounds
        assert [o.name for o in built.objects] == [o.name for o in shipped.objects]
        for a, b in zip(built.objects, shipped.objects, strict=True):
            assert np.array_equal(a.footprint, b.footprint)


def _box(spec, name):
    """(xmin, xmax, ymin, ymax) of an object's footprint, u."""
    ring = next(o.footprint for o in spec.objects if o.name == name)
    return ring[:, 0].min(), ring[:, 0].max(), ring[:, 1].min(), ring[:, 1].max()


def test_empty_at_side_60_has_its_walls_inner_faces_at_30_and_targets_at_15():
    spec = load_world("empty", {"arena_side": 60, "target_side": 1})
    assert _box(spec, "wall_east")[0] == pytest.approx(30.0)
    assert _box(spec, "wall_west")[1] == pytest.approx(-30.0)
    assert _box(spec, "wall_north")[2] == pytest.approx(30.0)
    assert _box(spec, "wall_south")[3] == pytest.approx(-30.0)
    # (∓L/4, ±L/4) = (−15, 15) and (15, −15), 1 u squares
    assert _box(spec, "target_0") == pytest.approx((-15.5, -14.5, 14.5, 15.5))
    assert _box(spec, "target_1") == pytest.approx((14.5, 15.5, -15.5, -14.5))
    # start poses are fractions of L: ±0.3 L = ±18 u
    assert spec.starts == pytest.approx([(0, 0, 90), (-18, -18, 45), (18, 18, -135)])


def test_empty_takes_its_targets_as_fractions_of_the_side():
    spec = load_world("empty", {"arena_side": 50, "targets": [[0.1, -0.2]]})
    assert spec.target_names == ["target_0"]
    assert _box(spec, "target_0") == pytest.approx((4.0, 6.0, -11.0, -9.0))


def test_risky_corridor_gap_and_corner_measured_from_the_model():
    params = {"corridor_width": 8.0, "gap_beside_block": 3.0, "corner_angle": 45.0}
    spec = load_world("risky", params)
    model, _ = build_model(spec.source, "kinematic")
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    outer = _box(spec, "wall_south")[3]
    long_wall = _box(spec, "wall_corridor")
    block = _box(spec, "obstacle_block")
    assert outer == pytest.approx(-20.0)
    assert long_wall[2] - outer == pytest.approx(8.0)  # corridor width
    assert long_wall[2] - block[3] == pytest.approx(3.0)  # gap beside the block
    # the gap measured by MuJoCo between the two geoms, in m
    ids = [model.geom(n).id for n in ("wall_corridor", "obstacle_block")]
    gap_m = mujoco.mj_geomDistance(model, data, ids[0], ids[1], 1.0, None)
    assert gap_m == pytest.approx(0.3, abs=1e-9)

    # corner angle: the angle between the two arms' long axes (their geom frames)
    def axis(name, local):
        return data.geom_xmat[model.geom(name).id].reshape(3, 3) @ np.array(local)

    arm_a = axis("wall_corner_a", [1.0, 0.0, 0.0])  # a box along its x
    arm_b = axis("wall_corner_b", [0.0, 1.0, 0.0])  # a box along its y
    angle = math.degrees(math.acos(abs(float(arm_a @ arm_b))))
    assert angle == pytest.approx(45.0, abs=1e-6)
    # both arms reach the apex (0.3 L, 0.4 L) = (12, 16) u: it lies on both centre lines
    apex_m = np.array([1.2, 1.6, 0.05])
    for name, local in (("wall_corner_a", [1, 0, 0]), ("wall_corner_b", [0, 1, 0])):
        offset = apex_m - data.geom_xpos[model.geom(name).id]
        direction = axis(name, local)
        off_line = offset - (offset @ direction) * direction
        assert np.linalg.norm(off_line) == pytest.approx(0.0, abs=1e-5)


def test_risky_default_angle_is_60_degrees_between_the_arms():
    spec = load_world("risky")
    model, _ = build_model(spec.source, "kinematic")
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    a = data.geom_xmat[model.geom("wall_corner_a").id].reshape(3, 3)[:, 0]
    b = data.geom_xmat[model.geom("wall_corner_b").id].reshape(3, 3)[:, 1]
    assert math.degrees(math.acos(abs(float(a @ b)))) == pytest.approx(60.0, abs=1e-9)


@pytest.mark.parametrize(
    "params",
    [
        {"arena_side": 30, "corner_angle": 30, "corridor_width": 4.1, "gap_beside_block": 2.5},
        {"arena_side": 100, "corner_angle": 90, "corridor_width": 10, "gap_beside_block": 6},
        # (with a 10 u corridor the long-wall target would cover start 1: refused, see
        # tests/world/test_families.py)
        {"arena_side": 30, "target_side": 4, "corridor_width": 7.5, "gap_beside_block": 2.5},
        {"arena_side": 100, "target_side": 0.5, "corner_angle": 30},
    ],
)
def test_risky_extremes_build_with_valid_starts_and_no_overlap(params):
    spec = load_world("risky", params)  # load_world checks starts and target overlaps
    assert len(spec.target_names) == 4 and len(spec.starts) == 3
    side = RiskyParams(**params).arena_side
    assert spec.bounds[1] == pytest.approx(side / 2 + 1.0)


@pytest.mark.parametrize("drive", ["kinematic", "dynamic"])
@pytest.mark.parametrize(
    ("world", "params"),
    [
        ("empty", {"arena_side": 60, "target_side": 1}),
        ("risky", {"arena_side": 30, "corridor_width": 4.1, "corner_angle": 30}),
    ],
)
def test_a_short_run_in_a_non_default_world_raises_no_mujoco_warning(drive, world, params):
    spec = load_world(world, params)
    side = spec.params.arena_side
    sim = Simulation(spec, drive=drive, start=1)
    for n in range(300):
        sim.sense()
        sim.act(15.0 if (n // 40) % 2 else 0.0)
    assert [int(w.number) for w in sim.data.warning] == [0] * len(sim.data.warning)
    x, y, _ = sim.pose
    assert abs(x) < side / 2 and abs(y) < side / 2  # still inside the walls


def test_params_are_frozen_and_hashable():
    a, b = EmptyParams(arena_side=60), EmptyParams(arena_side=60.0)
    assert a == b and hash(a) == hash(b)
    with pytest.raises(AttributeError):
        a.arena_side = 50
