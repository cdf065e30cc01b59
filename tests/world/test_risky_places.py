"""risky's target places (MODEL R9, R25, issue 21): ``target_places`` takes 2–6 of a fixed
list in order; every place is measured on the compiled model: inside the room, off every
wall, ≥ 1 u from every other target, clear of every start pose, reachable from the start."""

from __future__ import annotations

import itertools
import math

import mujoco
import numpy as np
import pytest
from scipy import ndimage

from antnav.world import load_world
from antnav.world.arenas import build_arena
from antnav.world.assembly import build_model
from antnav.world.drive import place_robot
from antnav.world.errors import WorldParamError
from antnav.world.families import RiskyParams
from antnav.world.mjcf.check import check_world
from antnav.world.scale import metres, units

#: The order the issue asks for, written out here (not read from the code).
PLACES = [
    "target_corner",
    "target_corridor",
    "target_long_wall",
    "target_arm",
    "target_mouth",
    "target_open",
]
NEW = ("target_mouth", "target_open")
ROBOT_RADIUS = 1.0  # u (diameter 2 u, MODEL R1)
START_MARGIN = 0.5  # u between the robot's disc at a start pose and the nearest target
TARGET_GAP = 1.0  # u between two targets

#: Each risky parameter at each end of its range, the others at their defaults (a 6 u gap
#: needs a corridor of at least 6.5 u).
ONE_AT_A_TIME = [
    {"arena_side": 30},
    {"arena_side": 100},
    {"target_side": 0.5},
    {"target_side": 4},
    {"corridor_width": 4.1},
    {"corridor_width": 10},
    {"gap_beside_block": 2.5},
    {"gap_beside_block": 6, "corridor_width": 10},
    {"corner_angle": 30},
    {"corner_angle": 90},
]


def _corners() -> list[dict]:
    """Every corner of the range: L, s, w, angle at both ends, the gap at 2.5 and its top."""
    out = []
    for side, s, w, angle, wide in itertools.product(
        (30, 100), (0.5, 4), (4.1, 10), (30, 90), (False, True)
    ):
        gap = min(6.0, round(w - 0.5, 6)) if wide else 2.5
        out.append(
            {
                "arena_side": side,
                "target_side": s,
                "corridor_width": w,
                "corner_angle": angle,
                "gap_beside_block": gap,
            }
        )
    return out


def _compiled(params: dict):
    spec = load_world("risky", params)
    model, index = build_model(spec.source, "kinematic")
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return spec, model, data, index


def _geom_distance(model, data, a: int, b: int, reach_u: float = 20.0) -> float:
    """Distance between two geoms (u), capped at ``reach_u``; negative when they overlap."""
    return units(mujoco.mj_geomDistance(model, data, a, b, metres(reach_u), None))


def _rectangles(model, data, geoms) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Each box geom's footprint as (centre u, unit x axis, half sizes u) from the model."""
    out = []
    for g in geoms:
        rot = data.geom_xmat[g].reshape(3, 3)
        out.append(
            (
                units(data.geom_xpos[g][:2]),
                rot[:2, 0] / np.linalg.norm(rot[:2, 0]),
                units(model.geom_size[g][:2]),
            )
        )
    return out


def _distance_to_rectangle(xy: np.ndarray, rect) -> np.ndarray:
    """Distance (u) from points (n, 2) to a rotated rectangle (0 inside)."""
    centre, axis, half = rect
    normal = np.array([-axis[1], axis[0]])
    rel = xy - centre
    local = np.abs(np.stack([rel @ axis, rel @ normal], axis=1)) - half
    return np.hypot(*np.maximum(local, 0.0).T)


def _reachable(model, data, index, start_xy, step: float = 0.2) -> dict[str, bool]:
    """Whether the robot's disc can be driven from ``start_xy`` to touch each target.

    A grid of disc centres (``step`` u) clear of every wall by more than the radius, its
    4-connected component holding the start; a target is reached when a cell of it lies
    within the radius + one cell diagonal of the target's footprint.
    """
    walls = _rectangles(model, data, index.repulsive_geoms)
    extent = max(np.abs(r[0]).max() + r[2].max() for r in walls)
    axis = np.arange(-extent, extent + step, step)
    gx, gy = np.meshgrid(axis, axis, indexing="ij")
    xy = np.stack([gx.ravel(), gy.ravel()], axis=1)
    clearance = np.min([_distance_to_rectangle(xy, r) for r in walls], axis=0)
    free = (clearance > ROBOT_RADIUS).reshape(gx.shape)
    labels, _ = ndimage.label(free)
    i, j = (round((v + extent) / step) for v in start_xy)
    component = labels == labels[i, j]
    assert labels[i, j] != 0, "the start cell itself is not free"
    out = {}
    for g in index.attractive_geoms:
        name = index.target_names[index.geom_target[g]]
        (rect,) = _rectangles(model, data, [g])
        near = _distance_to_rectangle(xy, rect).reshape(gx.shape)
        out[name] = bool(np.any(component & (near <= ROBOT_RADIUS + step * math.sqrt(2.0))))
    return out


def _check_places(params: dict) -> None:
    """The geometric facts of the module docstring, for every target of ``params``."""
    spec, model, data, index = _compiled(params)
    side = spec.params.arena_side
    names = [index.target_names[index.geom_target[g]] for g in index.attractive_geoms]
    targets = dict(zip(names, index.attractive_geoms, strict=True))
    assert names == PLACES[: spec.params.target_places]
    for name, g in targets.items():
        centre = units(data.geom_xpos[g][:2])
        half = units(model.geom_size[g][:2])
        assert np.all(np.abs(centre) + half <= side / 2.0 + 1e-9), f"{name} leaves the room"
        for wall in index.repulsive_geoms:
            gap = _geom_distance(model, data, g, wall)
            # the paper's four may stand flush on a wall (the arm target at L = 30, s = 4
            # meets the east wall); the new places keep clear of every wall
            least = 1e-6 if name in NEW else -1e-9
            assert gap > least, f"{name} overlaps {index.geom_names[wall]} ({gap:.3g} u)"
    for (a, ga), (b, gb) in itertools.combinations(targets.items(), 2):
        gap = _geom_distance(model, data, ga, gb)
        assert gap >= TARGET_GAP - 1e-9, f"{a} and {b} are {gap:.3g} u apart"
    for k, (x, y, heading) in enumerate(spec.starts):
        place_robot(model, data, index, metres(x), metres(y), math.radians(heading))
        mujoco.mj_kinematics(model, data)
        for name, g in targets.items():
            gap = _geom_distance(model, data, index.chassis_geom, g)
            assert gap >= START_MARGIN, f"start_{k}'s disc is {gap:.3g} u from {name}"
    x, y, _ = spec.starts[1]
    reached = _reachable(model, data, index, (x, y))
    assert all(reached.values()), f"unreachable: {[n for n, r in reached.items() if not r]}"


@pytest.mark.parametrize("count", [2, 3, 4, 5, 6])
def test_the_count_takes_the_places_in_order_and_moves_none(count):
    spec, model, data, _ = _compiled({"target_places": count})
    assert spec.target_names == PLACES[:count]
    _, full, full_data, _ = _compiled({"target_places": 6})
    for name in PLACES[:count]:  # a place is where it is whatever the count
        assert np.array_equal(data.xpos[model.body(name).id], full_data.xpos[full.body(name).id])


def test_the_default_count_is_the_papers_four_and_the_same_world():
    assert load_world("risky").target_names == PLACES[:4]
    absent = build_arena(RiskyParams()).to_xml_string()
    assert build_arena(RiskyParams(target_places=4)).to_xml_string() == absent


@pytest.mark.slow
@pytest.mark.parametrize(
    "params", ONE_AT_A_TIME, ids=lambda p: ",".join(f"{k}={v}" for k, v in p.items())
)
def test_six_places_at_each_end_of_every_range(params):
    _check_places({**params, "target_places": 6})


@pytest.mark.slow
@pytest.mark.parametrize("params", [{}, *_corners()], ids=lambda p: ",".join(map(str, p.values())))
def test_the_new_places_never_make_a_corner_of_the_range_invalid(params):
    # At some corners the paper's four already do not fit (the corner target on the long
    # wall, the long-wall target on start 1); there six fail with the same key, elsewhere
    # all six targets keep every geometric fact.
    try:
        load_world("risky", params)
    except WorldParamError as four:
        with pytest.raises(WorldParamError) as six:
            load_world("risky", {**params, "target_places": 6})
        assert str(six.value) == str(four).replace("target_places=4", "target_places=6")
        return
    _check_places({**params, "target_places": 6})


def test_the_mouth_and_open_places_measured_from_the_walls():
    # Default world, in u: the long wall spans x -14..10 with faces at y -14 / -13, the
    # outer walls' inner faces are at ±20, the 270° arm ends at (12, 6).
    _, model, data, _ = _compiled({"target_places": 6})

    def box(name):
        g = model.geom(name).id
        c, h = units(data.geom_xpos[g][:2]), units(model.geom_size[g][:2])
        return c - h, c + h  # (x min, y min), (x max, y max)

    (wall_lo, wall_hi), (_south_lo, south_hi) = box("wall_corridor"), box("wall_south")
    (mouth_lo, mouth_hi), (open_lo, open_hi) = box("target_mouth"), box("target_open")
    assert (wall_hi[0], wall_lo[1], wall_hi[1], south_hi[1]) == pytest.approx((10, -14, -13, -20))
    # the mouth: 1 u east of the long wall's east end, centred between the corridor's faces
    assert mouth_lo[0] - wall_hi[0] == pytest.approx(1.0)
    assert (mouth_lo[1] + mouth_hi[1]) / 2 == pytest.approx((wall_lo[1] + south_hi[1]) / 2)
    # the open place: x = 0.35 L = 14, midway between the long wall's top and the arm's end
    arm_lo, _ = box("wall_corner_b")
    assert (open_lo[0] + open_hi[0]) / 2 == pytest.approx(14.0)
    assert (open_lo[1] + open_hi[1]) / 2 == pytest.approx((wall_hi[1] + arm_lo[1]) / 2)
    assert (open_lo[1] + open_hi[1]) / 2 == pytest.approx(-3.5)


@pytest.mark.slow
@pytest.mark.parametrize(
    "params",
    [
        {},
        {"arena_side": 30, "target_side": 4, "corridor_width": 4.1, "corner_angle": 30},
        {"arena_side": 100, "target_side": 0.5, "corridor_width": 10, "corner_angle": 90},
    ],
    ids=["default", "small", "large"],
)
def test_check_world_passes_with_six_places(params):
    check_world(load_world("risky", {**params, "target_places": 6}), iterations=300)


@pytest.mark.parametrize(
    ("value", "problem"),
    [
        (4.5, "expected a whole number 2..6"),
        (4.0, "got 4.0"),
        (True, "got True"),
        ("6", "got '6'"),
        (7, "7 is outside its range 2..6"),
        (1, "1 is outside its range"),
    ],
)
def test_a_bad_count_is_one_error_naming_the_key_and_the_value(value, problem):
    with pytest.raises(WorldParamError) as caught:
        load_world("risky", {"target_places": value})
    assert caught.value.key == "target_places"
    assert str(caught.value).startswith("target_places: ") and problem in str(caught.value)


def test_a_start_pose_on_a_target_is_refused_naming_the_key():
    # empty's start 0 is the centre: a target there would be touched before the first move
    with pytest.raises(WorldParamError) as caught:
        load_world("empty", {"targets": [[0.0, 0.02]]})
    assert caught.value.key == "targets"
    assert "start pose 'start_0'" in str(caught.value)
    assert "'target_0'" in str(caught.value)


def test_a_suite_and_a_study_int_parameter_give_the_count_as_an_int(tmp_path):
    # The two ways a count reaches the world besides --world-param: a suite's
    # [world_params] table, and a study parameter of type "int" (Optuna's suggest_int,
    # and the value read back from its storage on resume).
    import optuna

    from antnav.runs.suite import load_suite
    from antnav.studies.space import Parameter

    path = tmp_path / "six.toml"
    path.write_text(
        'world = "risky"\nsystems = ["system1"]\nruns = 1\niterations = 20\n'
        "[world_params]\ntarget_places = 6\n"
    )
    (params,) = load_suite(path).world_params.values()
    assert params == {"target_places": 6} and type(params["target_places"]) is int
    assert load_world("risky", params).target_names == PLACES
    parameter = Parameter("target_places", "target_places", "world_params", "int", 2, 6)
    value = parameter.suggest(optuna.trial.FixedTrial({"target_places": 6}))
    distribution = parameter.distribution()
    stored = distribution.to_external_repr(distribution.to_internal_repr(value))
    assert type(value) is int and type(stored) is int and stored == 6
    assert load_world("risky", {"target_places": stored}).target_names == PLACES


def test_the_run_key_of_a_default_risky_run_is_unchanged_and_six_places_is_another_run():
    from antnav.runs.spec import RunSpec
    from antnav.studies.run_cache import run_key

    # the key computed at commit 073a00b (tests/brain/test_ablations.py), before this key
    spec = RunSpec("risky", "system2", "kinematic", 7001, 0, 150000, {"psi_bar": 7})
    assert run_key(spec) == "866bd0e6f340481394f246a0a6d2428217700480a1780c636efc4790dde0f26e"
    args = ("risky", "system2", "kinematic", 7001, 0, 150000, {"psi_bar": 7})
    six = RunSpec(*args, world_params={"target_places": 6})
    assert run_key(six) != run_key(spec)


def test_antnav_run_takes_the_count_and_refuses_a_bad_one(tmp_path, capsys):
    import json

    from antnav.cli import main

    out = tmp_path / "six"
    args = ["run", "--world", "risky", "--iterations", "40", "--seed", "1"]
    assert main([*args, "--world-param", "target_places=6", "--out", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["world_params"] == {"target_places": 6}
    assert summary["config"]["world_params"]["target_places"] == 6
    world = json.loads((out / "world.json").read_text())
    assert [o["name"] for o in world["objects"] if o["cls"] == "attractive"] == PLACES
    for value, message in [
        ("4.5", "--world-param target_places: expected a whole number 2..6, got 4.5"),
        ("7", "--world-param target_places: 7 is outside its range 2..6"),
    ]:
        bad = tmp_path / f"bad{value}"
        assert main([*args, "--world-param", f"target_places={value}", "--out", str(bad)]) == 2
        assert message in capsys.readouterr().err
        assert not bad.exists()


@pytest.mark.slow
def test_runs_of_different_counts_packed_in_one_batch_are_the_runs_alone():
    # A study packs trials of different layouts into one lockstep batch (issue 23): each
    # robot has its own model then, with 2, 4 or 6 targets, and must run as it runs alone.
    from antnav.runs.batch import run_batch
    from antnav.runs.spec import RunSpec

    def spec(seed, count):
        return RunSpec(
            "risky", "system1", "kinematic", seed, seed % 3, 1500, {}, {}, {"target_places": count}
        )

    packed = [spec(seed, count) for seed, count in ((2, 2), (5, 4), (8, 6))]
    results = run_batch(packed)
    assert all(r.error is None for r in results), [r.error for r in results]
    for s, result in zip(packed, results, strict=True):
        (alone,) = run_batch([s])
        assert result.events == alone.events
        assert np.array_equal(result.poses, alone.poses)
        assert result.config["world_params"]["target_places"] == s.world_params["target_places"]
    captured = {e.object for r in results for e in r.events if e.kind == "capture"}
    assert captured, "no capture to compare"
