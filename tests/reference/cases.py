"""The saved reference runs: short runs of every system in every shipped world, both drives.

``python -m tests.reference.cases --write`` ran once, with the code as it was before the
reading switches (MODEL R21-R24) and the world families (R25) existed; the saved file is the
contract that every default stays bit for bit what it was. Regenerating it is only right
when a change of default results is intended, and says so in the CHANGELOG.
"""

from __future__ import annotations

import hashlib
import json
import sys
from pathlib import Path

REFERENCE_FILE = Path(__file__).with_name("reference_runs.json")

#: (name, world, system, drive, seeds, iterations, overrides): lambda0 is lowered in the
#: "quick" cases so that monotony events (and System 2's later adaptation) happen in a short
#: run; the others are the defaults.
CASES = [
    (f"{world}-{system}-{variant}", world, system, "kinematic", (1, 2), 2500, overrides)
    for world in ("empty", "risky", "rich")
    for system in ("system0", "system1", "system2")
    for variant, overrides in (("default", {}), ("quick", {"lambda0": 150.0}))
    if not (system == "system0" and variant == "quick")
] + [
    (f"{world}-system2-dynamic", world, "system2", "dynamic", (3,), 400, {"lambda0": 150.0})
    for world in ("empty", "risky", "rich")
]


def run_case(world, system, drive, seeds, iterations, overrides) -> list[dict]:
    """One lockstep batch of the case; per run its events (exact reprs) and a pose digest."""
    from antnav.runs.batch import run_batch
    from antnav.runs.spec import RunSpec

    specs = [
        RunSpec(world, system, drive, seed, seed % 3, iterations, dict(overrides)) for seed in seeds
    ]
    out = []
    for result in run_batch(specs):
        assert result.ok, result.error
        out.append(
            {
                "seed": result.spec.seed,
                "events": [
                    [e.iteration, e.kind, repr(float(e.x)), repr(float(e.y)), e.object]
                    for e in result.events
                ],
                "poses_sha256": hashlib.sha256(result.poses.tobytes()).hexdigest(),
            }
        )
    return out


def main(argv: list[str]) -> int:
    if argv != ["--write"]:
        print("usage: python -m tests.reference.cases --write", file=sys.stderr)
        return 2
    saved = {name: run_case(*case) for name, *case in CASES}
    REFERENCE_FILE.write_text(json.dumps(saved, indent=1) + "\n")
    for name, runs in saved.items():
        kinds = [e[1] for run in runs for e in run["events"]]
        print(name, {k: kinds.count(k) for k in ("collision", "capture", "monotony")})
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
