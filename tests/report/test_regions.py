"""Regions of the world families (antnav.report.regions) against the built worlds' geometry."""

from __future__ import annotations

import numpy as np
import pytest

from antnav.report.region_report import run_regions, system_rows
from antnav.report.regions import EMPTY_REGIONS, RISKY_REGIONS, regions_of
from antnav.runs.results import EventTable
from antnav.world import load_world
from antnav.world.families import RiskyParams


def random_risky_params(rng) -> dict:
    """World parameters drawn inside their ranges (the gap leaves the block ≥ 0.5 u deep)."""
    width = rng.uniform(4.6, 10.0)
    return {
        "arena_side": rng.uniform(30.0, 100.0),
        "target_side": rng.uniform(0.5, 4.0),
        "corridor_width": width,
        "gap_beside_block": rng.uniform(2.5, min(6.0, width - 0.5)),
        "corner_angle": rng.uniform(30.0, 90.0),
    }


def footprint(world, name) -> np.ndarray:
    return next(np.asarray(o.footprint) for o in world.objects if o.name == name)


def centre(world, name) -> np.ndarray:
    return footprint(world, name)[:-1].mean(axis=0)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_every_pose_is_in_exactly_one_region_and_every_region_is_somewhere(seed):
    rng = np.random.default_rng(seed)
    params = random_risky_params(rng)
    regions = regions_of("risky", params)
    half = params["arena_side"] / 2
    xy = rng.uniform(-half - 3, half + 3, (40_000, 2))  # inside walls and beyond them too
    labels = regions.label(xy)
    assert labels.shape == (len(xy),)
    assert set(np.unique(labels)) == set(range(len(RISKY_REGIONS)))
    # a region is a function of the position: the same pose, the same region, in any batch
    assert np.array_equal(regions.label(xy[::-1])[::-1], labels)
    assert np.array_equal([regions.label(p)[0] for p in xy[:200]], labels[:200])


@pytest.mark.parametrize("seed", [3, 4, 5, 6])
def test_regions_follow_the_built_world(seed):
    rng = np.random.default_rng(seed)
    params = random_risky_params(rng)
    world = load_world("risky", params)
    regions = regions_of("risky", world.params.to_dict())
    name = dict(enumerate(RISKY_REGIONS))

    def region(p):
        return name[int(regions.label(np.asarray(p, dtype=float))[0])]

    assert region(centre(world, "target_corner")) == "corner inside"
    assert region(centre(world, "target_corridor")) in ("corridor", "corridor mouths")
    long_wall = footprint(world, "wall_corridor")
    block = footprint(world, "obstacle_block")
    half = params["arena_side"] / 2
    # the free strip between the block's top and the long wall, at the block's middle
    beside = (block[:, 0].mean(), (block[:, 1].max() + long_wall[:, 1].min()) / 2)
    assert region(beside) == "block gap"
    # mid-corridor, halfway between the block and the west end of the long wall
    west = long_wall[:, 0].min()
    mid = ((west + params["corridor_width"] / 2 + block[:, 0].min() - 2) / 2, -half + 1.5)
    assert region(mid) == "corridor"
    # just beyond each end of the long wall, along the outer wall
    assert region((west - 0.5, -half + 1.5)) == "corridor mouths"
    assert region((long_wall[:, 0].max() + 0.5, -half + 1.5)) == "corridor mouths"
    # 2 u from the 270° arm's outer (east) face, halfway down it
    arm_b = footprint(world, "wall_corner_b")
    assert region((arm_b[:, 0].max() + 1.5, arm_b[:, 1].mean())) == "corner arms"
    assert region((half - 1.5, -half + 1.5)) == "arena corners"
    assert region((-half + 1.5, 0.0)) == "open walls"
    assert region((long_wall[:, 0].mean(), long_wall[:, 1].max() + 1.5)) == "open walls"
    for x, y, _ in world.starts:  # the start poses are on the open floor
        assert region((x, y)) == "open floor"


def test_empty_regions_and_other_worlds():
    regions = regions_of("empty", None)
    assert regions.names == EMPTY_REGIONS
    name = dict(enumerate(EMPTY_REGIONS))
    assert name[int(regions.label((-10.0, 10.0))[0])] == "target surround"  # (−L/4, L/4)
    assert name[int(regions.label((19.0, 19.0))[0])] == "arena corners"
    assert name[int(regions.label((0.0, -18.5))[0])] == "open walls"
    assert name[int(regions.label((0.0, 0.0))[0])] == "open floor"
    assert regions_of("rich", None) is None


def test_a_runs_collisions_and_time_per_region():
    regions = regions_of("risky", RiskyParams().to_dict())
    corridor = (-9.0, -18.0)  # default L = 40: the corridor is y < −14.5, x in (−14, 10)
    floor = (-10.0, 5.0)
    poses = np.array([[*corridor, 0.0]] * 30 + [[*floor, 0.0]] * 70 + [[*floor, 0.0]])
    events = EventTable(
        iteration=np.array([3, 5, 50]),
        kind=np.array(["collision", "collision", "capture"]),
        x=np.array([corridor[0], corridor[0], floor[0]]),
        y=np.array([corridor[1], corridor[1], floor[1]]),
        object=np.array(["wall_south", "wall_south", "target_0"]),
    )
    per_run = run_regions(regions, events, poses)
    k_corridor, k_floor = RISKY_REGIONS.index("corridor"), RISKY_REGIONS.index("open floor")
    assert per_run["collisions"][k_corridor] == 2 and per_run["collisions"].sum() == 2
    assert per_run["iterations"][k_corridor] == 30 and per_run["iterations"][k_floor] == 70
    rows = {r.region: r for r in system_rows(regions, "risky", "system2", [per_run, per_run])}
    assert rows["corridor"].per_1000 == pytest.approx(1000 * 4 / 60)
    assert rows["corridor"].time_share == pytest.approx(0.3)
