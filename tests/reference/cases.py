"""The saved reference runs: short runs of every system in every shipped world, both drives.

``python -m tests.reference.cases --write`` ran once, with the code as it was before the
reading switches (MODEL R21-R24) and the world families (R25) existed; the saved file is the
contract that every default stays bit for bit what it was. Regenerating it is only right
when a change of default results is intended, and says so in the CHANGELOG.

The suite cases (``SUITE_CASES``) run at the values of the committed calibrated and searched
suites (``tasks/*_{calibrated,searched}.toml``: non-default readings, world values and family
geometry), both drives; they were added before the round that packs strangers into one batch,
so that the packed path is held to what the unpacked one gave. ``--write`` only adds cases
the file lacks: a saved case is never rewritten.
"""

from __future__ import annotations

import hashlib
import json
import sys
import tomllib
from pathlib import Path

REFERENCE_FILE = Path(__file__).with_name("reference_runs.json")
TASKS = Path(__file__).resolve().parents[2] / "tasks"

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


def _suite_case(suite: str, system: str, drive: str, variant: str) -> tuple:
    """A case at one committed suite's values for one system (read from its TOML file).

    The "quick" variant lowers lambda0 as CASES do, so that monotony events and System 2's
    adaptation happen within a short run.
    """
    data = tomllib.loads((TASKS / f"{suite}.toml").read_text())
    seeds, iterations = ((5, 6), 2500) if drive == "kinematic" else ((7,), 1200)
    overrides = dict(data.get("overrides", {}).get(system, {}))
    if variant == "quick":
        overrides["lambda0"] = 150.0
    return (
        f"{suite}-{system}-{drive}-{variant}",
        data["world"],
        system,
        drive,
        seeds,
        iterations,
        overrides,
        data.get("world_config", {}),
        data.get("world_params", {}),
    )


#: The committed calibrated and searched suites, every system they run, both drives.
SUITE_CASES = [
    _suite_case(f"{table}_{values}", system, drive, variant)
    for values in ("calibrated", "searched")
    for table, systems in (
        ("cycles", ("system0",)),
        ("table1", ("system1", "system2")),
        ("table2", ("system1", "system2")),
    )
    for system in systems
    for drive in ("kinematic", "dynamic")
    for variant in ("values", "quick")
    if not (variant == "quick" and system == "system0")
]


def case_specs(
    world, system, drive, seeds, iterations, overrides, world_config=None, world_params=None
) -> list:
    """The RunSpecs of a case, one per seed (start = seed mod 3)."""
    from antnav.runs.spec import RunSpec

    return [
        RunSpec(
            world,
            system,
            drive,
            seed,
            seed % 3,
            iterations,
            dict(overrides),
            dict(world_config or {}),
            dict(world_params or {}),
        )
        for seed in seeds
    ]


def digest(result) -> dict:
    """A run's saved form: its seed, events (exact reprs) and a digest of its poses."""
    assert result.ok, result.error
    return {
        "seed": result.spec.seed,
        "events": [
            [e.iteration, e.kind, repr(float(e.x)), repr(float(e.y)), e.object]
            for e in result.events
        ],
        "poses_sha256": hashlib.sha256(result.poses.tobytes()).hexdigest(),
    }


def run_case(*case) -> list[dict]:
    """One lockstep batch of the case; per run its events (exact reprs) and a pose digest."""
    from antnav.runs.batch import run_batch

    return [digest(result) for result in run_batch(case_specs(*case))]


def run_packed(cases: list[tuple]) -> tuple[dict[str, list[dict]], list[list[str]]]:
    """Every run of ``cases`` (named cases), packed: the runs that may share a lockstep batch
    (RunSpec.lockstep_key) are stepped in one, whatever their values. Returns each case's
    runs in :func:`run_case`'s form, and the case names of each packed batch."""
    from antnav.runs.batch import run_batch

    groups: dict[tuple, list[tuple[str | None, object]]] = {}
    for name, *case in cases:
        for spec in case_specs(*case):
            groups.setdefault(spec.lockstep_key(), []).append((name, spec))
    for members in groups.values():
        members.append((None, stranger(members[0][1])))
    out: dict[str, list[dict]] = {name: [] for name, *_ in cases}
    batches = []
    for members in groups.values():
        results = run_batch([spec for _, spec in members])
        for (name, _), result in zip(members, results, strict=True):
            if name is not None:
                out[name].append(digest(result))
        batches.append(sorted({name for name, _ in members if name is not None}))
    return out, batches


def stranger(spec):
    """A run that may share ``spec``'s batch but differs in every kind of value a batch lets
    differ: a brain constant, the sensor range and target-return rule, and (in a family
    world) the arena side."""
    import dataclasses

    overrides = {**spec.overrides, "eta_r": 0.75, "lambda0": 333.0}
    world_config = {**spec.world_config, "sensor_range": 6.5, "single_target_return": 77}
    world_params = dict(spec.world_params)
    if spec.world in ("empty", "risky"):
        world_params["arena_side"] = 47.0
    return dataclasses.replace(
        spec, seed=spec.seed + 40, overrides=overrides, world_config=world_config,
        world_params=world_params,
    )  # fmt: skip


def main(argv: list[str]) -> int:
    if argv != ["--write"]:
        print("usage: python -m tests.reference.cases --write", file=sys.stderr)
        return 2
    saved = json.loads(REFERENCE_FILE.read_text()) if REFERENCE_FILE.exists() else {}
    added = {name: run_case(*case) for name, *case in CASES + SUITE_CASES if name not in saved}
    REFERENCE_FILE.write_text(json.dumps(saved | added, indent=1) + "\n")
    for name, runs in added.items():
        kinds = [e[1] for run in runs for e in run["events"]]
        print(name, {k: kinds.count(k) for k in ("collision", "capture", "monotony")})
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
