"""Write the fresh-seed check of calibration study 3 (`tasks/*_searched.toml`).

    python tasks/make_searched.py results/studies/table1_fit/best.toml \
        results/studies/table2_search/best.toml

Study 3 (table2_search) searched System 2's readings and unknowns and the risky world's
geometry on top of study 1's values; its best.toml holds only what it searched. These suites
are `cycles`, Table I and Table II at study 1's values with study 3's on top, on seeds that no
study or suite used (4001...): Table II asks whether the search's result holds on new runs,
Table I and `cycles` whether their claims survive the readings found. The readings searched
for System 1 too (R12b, R23, R21) are readings of the model, so System 0 takes them as well
(only R21 acts on it: it has no proud neurons); R20, R24, δ_T, ψ̄, ν̄ are System 2's; the risky
world's corridor, gap and corner do not apply to the empty world. Every value comes from the
two best.toml files, nothing is set here.
"""

from __future__ import annotations

import sys
import tomllib
from pathlib import Path

from antnav.studies.toml_text import dumps

HERE = Path(__file__).resolve().parent
SEED = 4001  # unused elsewhere: screening 1001... / 3001..., confirmations 1... / 3101..., 2001...
EMPTY_KEYS = ("arena_side", "target_side")  # the world parameters the empty family takes

SUITES = {
    "cycles_searched": dict(
        world="empty", systems=["system0"], runs=38, iterations=3000, batch_size=19,
        claims=["C1"], reference="cycles.toml",
    ),
    "table1_searched": dict(
        world="empty", systems=["system1", "system2"], runs=30, iterations=150000,
        batch_size=16, claims=["C2", "C3"], reference="table1.toml",
    ),
    "table2_searched": dict(
        world="risky", systems=["system1", "system2"], runs=30, iterations=150000,
        batch_size=16, claims=["C4", "C5"], reference="table2.toml",
    ),
}  # fmt: skip
SYSTEMS = ["system0", "system1", "system2"]


def merged(base: dict, searched: dict) -> dict:
    """Study 1's tables with study 3's values on top (per system, per table)."""
    out: dict = {"overrides": {}, "world_config": {}, "world_params": {}}
    fitted = base.get("overrides", {}).get("system1", {})
    found = searched.get("overrides", {})
    for system in SYSTEMS:
        # System 0 was not searched: it takes the readings searched for System 1 (model-wide)
        mine = found.get(system, found.get("system1", {}) if system == "system0" else {})
        out["overrides"][system] = {**base.get("overrides", {}).get(system, fitted), **mine}
    for table in ("world_config", "world_params"):
        out[table] = {**base.get(table, {}), **searched.get(table, {})}
    return out


def suite(name: str, spec: dict, values: dict, sources: list[Path]) -> str:
    """The TOML text of one suite."""
    params = values["world_params"]
    if spec["world"] == "empty":
        params = {k: v for k, v in params.items() if k in EMPTY_KEYS}
    data = {
        "name": name,
        "description": (
            f"{spec['reference'].removesuffix('.toml')} at the values of "
            f"{' + '.join(map(str, sources))} (calibration studies 1 and 3), seeds from "
            f"{SEED}, never used by a study."
        ),
        "world": spec["world"],
        "systems": spec["systems"],
        "runs": spec["runs"],
        "iterations": spec["iterations"],
        "drive": "kinematic",
        "seed": SEED,
        "batch_size": spec["batch_size"],
        "claims": spec["claims"],
        "overrides": {s: values["overrides"][s] for s in spec["systems"]},
        "world_config": values["world_config"],
        "world_params": params,
    }
    reference = tomllib.loads((HERE / spec["reference"]).read_text()).get("reference")
    if reference:
        data["reference"] = reference
    sources_text = " and ".join(map(str, sources))
    header = f"Written by tasks/make_searched.py from {sources_text}; do not edit by hand."
    return dumps(data, header)


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    sources = [Path(a) for a in argv]
    base, searched = (tomllib.loads(p.read_text()) for p in sources)
    values = merged(base, searched)
    for name, spec in SUITES.items():
        path = HERE / f"{name}.toml"
        path.write_text(suite(name, spec, values, sources))
        print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
