"""The keys of a suite file that speak of the paper: the claims it measures (``claims``) and
the paper's values shown beside ours (``[reference]``). Each check takes ``fail(key,
problem)``, which raises the suite's error naming the file and the key."""

from __future__ import annotations

import math

from antnav.paper import CLAIM_IDS, CLAIMS
from antnav.runs.spec import SYSTEMS
from antnav.toml_file import is_type, type_name
from antnav.world.vocabulary import COUNTS

_REFERENCE_KEYS = {"runs": int, "note": str, **dict.fromkeys(COUNTS, (int, float))}


def _claim_list(fail, key, values, systems) -> tuple[str, ...]:
    if not isinstance(values, list):
        fail(key, f"expected a list of claim ids, got {values!r}")
    for j, claim in enumerate(values):
        if claim not in CLAIM_IDS:
            fail(f"{key}[{j}]", f"unknown claim {claim!r}; one of {CLAIM_IDS}")
        if not CLAIMS[claim].fits(systems):
            needs = CLAIMS[claim].systems or CLAIMS[claim].any_of
            word = "all" if CLAIMS[claim].systems else "one"
            fail(
                f"{key}[{j}]",
                f"{claim} needs {word} of the systems {list(needs)}, and this suite runs "
                f"{list(systems)}: list only the claims it measures ({key} = [] for none)",
            )
    if len(set(values)) != len(values):
        fail(key, f"a claim is listed twice: {values}")
    return tuple(values)


def claims_table(fail, value, labels: list[str], systems: list[str]) -> dict[str, tuple[str, ...]]:
    """The paper's claims a suite measures (MODEL §10): world label -> claim ids."""
    if isinstance(value, list):
        ids = _claim_list(fail, "claims", value, systems)
        return {label: ids for label in labels}
    claims = {label: () for label in labels}
    for label, ids in value.items():
        if label not in labels:
            fail(f"claims.{label}", f"not one of this suite's worlds {labels}")
        claims[label] = _claim_list(fail, f"claims.{label}", ids, systems)
    return claims


def _reference_entry(fail, key, table) -> dict:
    if not isinstance(table, dict):
        fail(key, f"expected a table, got {table!r}")
    for name, value in table.items():
        if name not in _REFERENCE_KEYS:
            fail(f"{key}.{name}", f"unknown key (known: {', '.join(_REFERENCE_KEYS)})")
        if not is_type(value, _REFERENCE_KEYS[name]) or (
            isinstance(value, int | float) and not math.isfinite(value)
        ):
            problem = f"expected {type_name(_REFERENCE_KEYS[name])}, got {value!r}"
            fail(f"{key}.{name}", problem)
    return dict(table)


def reference_table(fail, data: dict, labels: list[str], systems: list[str]) -> tuple[dict, str]:
    """The paper's values keyed world label -> system -> metric. A paper system's values
    where the suite does not run that system (an overlay's base gives Table II's System 1,
    the overlay runs System 2 and a controller) are checked, then left out: nothing to set
    them beside."""
    reference: dict[str, dict[str, dict]] = {label: {} for label in labels}
    source = ""
    for key, value in data.items():
        if key == "source":
            if not isinstance(value, str):
                fail("reference.source", f"expected a string, got {value!r}")
            source = value
        elif key in systems or key in SYSTEMS:
            entry = _reference_entry(fail, f"reference.{key}", value)
            if key not in systems:
                continue
            if len(labels) > 1:
                fail(
                    f"reference.{key}",
                    "with several worlds, give [reference.<world>.<system>]",
                )
            reference[labels[0]][key] = entry
        elif key in labels:
            if not isinstance(value, dict):
                fail(f"reference.{key}", f"expected a table, got {value!r}")
            for system, table in value.items():
                if system not in systems and system not in SYSTEMS:
                    fail(
                        f"reference.{key}.{system}",
                        f"not one of this suite's systems ({', '.join(systems)})",
                    )
                entry = _reference_entry(fail, f"reference.{key}.{system}", table)
                if system in systems:
                    reference[key][system] = entry
        else:
            fail(
                f"reference.{key}",
                f"unknown key: expected source, one of this suite's systems "
                f"({', '.join(systems)}) or worlds ({', '.join(labels)})",
            )
    return reference, source
