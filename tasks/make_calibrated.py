"""Write the calibrated suites (`tasks/*_calibrated.toml`) from a calibration's best.toml.

    python tasks/make_calibrated.py results/studies/table1_fit/best.toml

Study 2 of the calibration (docs/REPRODUCTION.md): `cycles`, Table I and Table II at the
fitted values, on seeds that neither the screening (1001...) nor the confirmation (1...) of
the fit used. Every value comes from best.toml, nothing is set here: the fitted non-P values
(R16-R18, R21, R22) are the same for every system, so the fitted `system1` overrides apply
to System 1 and System 2 alike and the `system0` ones to System 0; the fitted world
parameters (the empty world's family) give the arena and target sides of `risky` too, with
its corridor, gap and corner at their defaults (MODEL R25); the world config (sensor range,
target return rule) is the same for every world.
"""

from __future__ import annotations

import sys
import tomllib
from pathlib import Path

from antnav.studies.toml_text import dumps

HERE = Path(__file__).resolve().parent
SEED = 2001  # unused by the fit: screening 1001..., confirmation 1...
WORLD_KEYS = ("arena_side", "target_side")  # the world parameters both families share

SUITES = {
    "cycles_calibrated": dict(
        world="empty", systems=["system0"], runs=38, iterations=3000, batch_size=19,
        claims=["C1"], reference="cycles.toml",
    ),
    "table1_calibrated": dict(
        world="empty", systems=["system1", "system2"], runs=30, iterations=150000,
        batch_size=16, claims=["C2", "C3"], reference="table1.toml",
    ),
    "table2_calibrated": dict(
        world="risky", systems=["system1", "system2"], runs=30, iterations=150000,
        batch_size=16, claims=["C4", "C5"], reference="table2.toml",
    ),
}  # fmt: skip


def suite(name: str, spec: dict, best: dict, source: Path) -> str:
    """The TOML text of one calibrated suite."""
    overrides = best.get("overrides", {})
    fitted = overrides.get("system1", {})
    data = {
        "name": name,
        "description": (
            f"{spec['reference'].removesuffix('.toml')} at the values of {source} "
            f"(calibration study 1), seeds from {SEED}, never used by the fit."
        ),
        "world": spec["world"],
        "systems": spec["systems"],
        "runs": spec["runs"],
        "iterations": spec["iterations"],
        "drive": "kinematic",
        "seed": SEED,
        "batch_size": spec["batch_size"],
        "claims": spec["claims"],
        "overrides": {system: dict(overrides.get(system, fitted)) for system in spec["systems"]},
    }
    if best.get("world_config"):
        data["world_config"] = dict(best["world_config"])
    params = {k: v for k, v in best.get("world_params", {}).items() if k in WORLD_KEYS}
    if params:
        data["world_params"] = params
    reference = tomllib.loads((HERE / spec["reference"]).read_text()).get("reference")
    if reference:
        data["reference"] = reference
    header = f"Written by tasks/make_calibrated.py from {source}; do not edit by hand."
    return dumps(data, header)


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    source = Path(argv[0])
    best = tomllib.loads(source.read_text())
    for name, spec in SUITES.items():
        path = HERE / f"{name}.toml"
        path.write_text(suite(name, spec, best, source))
        print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
