"""The robot MJCF's sensors against the fast path's at many random poses (MODEL R3, R5).

The test (tests/world/mjcf/test_sensors.py) compares 400 poses per world and drive; this
runs the same comparison at 3000 (or ``--poses``), pose by pose (an assertion stops it at
the first pose where they differ), and prints per world and drive the largest distance
difference and how many poses touched, pushed or covered a rim point.

    python bench/check_mjcf_sensors.py              # 3000 poses, every world and drive
    python bench/check_mjcf_sensors.py --poses 10000 --world risky
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))  # the checkout's tests/

from tests.world.mjcf.test_sensors import compare_over_random_poses


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--poses", type=int, default=3000, help="poses per world and drive")
    parser.add_argument("--world", action="append", help="a world (repeatable; default all)")
    args = parser.parse_args()
    for world in args.world or ["empty", "risky", "rich"]:
        for drive in ("kinematic", "dynamic"):
            started = time.perf_counter()
            found = compare_over_random_poses(world, drive, args.poses)
            print(
                f"{world} {drive}: {found['compared']} poses, largest |Δd| "
                f"{found['worst']:.3g} u (limit 1e-9); {found['touching']} in contact, "
                f"{found['with_force']} pushing, {found['covered']} with a covered rim point; "
                f"{time.perf_counter() - started:.1f} s",
                flush=True,
            )


if __name__ == "__main__":
    main()
