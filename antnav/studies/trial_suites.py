"""A trial's values -> the suites it runs (plain suite data, validated like suite files).

A study names its suites as templates: a suite file's keys without ``runs`` and
``iterations``, which each fidelity stage sets (:class:`Stage`). A trial fills the template
with its values (:mod:`antnav.studies.space`) and the stage's size; the result is ordinary
suite data, checked by :func:`antnav.runs.suite.suite_from_data`, so a trial's suite is
exactly a suite file that ``antnav suite`` could run.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from antnav.runs.checks import suite_world_and_label
from antnav.runs.spec import SYSTEMS
from antnav.runs.suite import Suite, suite_from_data
from antnav.studies.space import SYSTEM_TARGETS, Parameter

#: Suite keys a study's template may not set: the stages and the engine set them.
ENGINE_KEYS = ("name", "runs", "iterations", "seeds", "record", "reference")


@dataclass(frozen=True)
class Stage:
    """One fidelity stage (screening first, then confirmations of the best few).

    runs, iterations: per (world, system) of each suite, unless ``suites`` says otherwise.
    top: for every stage after the first, how many of the previous stage's best trials it
        evaluates (None for the first stage, which evaluates every trial).
    max_top: with ``top``, how far the cut may move down while the next trial is within
        the noise (:func:`antnav.studies.noise.promotion_cut`); None: exactly ``top``.
    seed: base seed of the runs (run i: seed + i; None: the template's seed).
    suites: suite name -> {"runs", "iterations", "seed"} for that suite only.
    """

    name: str
    runs: int
    iterations: int
    top: int | None = None
    seed: int | None = None
    suites: dict = field(default_factory=dict)
    max_top: int | None = None

    def size(self, suite: str) -> tuple[int, int, int | None]:
        """(runs, iterations, seed) of ``suite`` in this stage."""
        own = self.suites.get(suite, {})
        return (
            own.get("runs", self.runs),
            own.get("iterations", self.iterations),
            own.get("seed", self.seed),
        )


def world_entries(template: dict) -> list[str]:
    """The template's world entries as a list (a suite's ``world`` is a name or a list)."""
    world = template.get("world", [])
    return list(world) if isinstance(world, list) else [world]


def world_labels(template: dict, path: Path) -> list[str]:
    """The labels of the template's worlds (names, or MJCF file stems)."""
    return [
        suite_world_and_label(path, w)[1] for w in world_entries(template) if isinstance(w, str)
    ]


def suite_data(
    name: str,
    template: dict,
    stage: Stage,
    parameters: tuple[Parameter, ...],
    values: dict[str, Any],
    path: Path,
) -> dict:
    """The suite data of suite ``name`` in ``stage`` with a trial's ``values``
    (parameter label -> value). Relative MJCF paths are made absolute (beside ``path``)."""
    data = copy.deepcopy(template)
    runs, iterations, seed = stage.size(name)
    data["name"] = name
    data["runs"] = runs
    data["iterations"] = iterations
    if seed is not None:
        data["seed"] = seed
    entries = world_entries(template)
    resolved = [suite_world_and_label(path, w)[0] if isinstance(w, str) else w for w in entries]
    data["world"] = resolved if isinstance(template.get("world"), list) else resolved[0]
    place_values(data, parameters, values, data.get("systems", []), world_labels(template, path))
    return data


def place_values(
    tables: dict, parameters: tuple[Parameter, ...], values: dict, systems, labels
) -> dict:
    """Each parameter's value (``values``: label -> value) laid into suite-file ``tables``
    where its target says, for the suite's ``systems`` and world ``labels``:
    ``[overrides.<system>]``, ``[world_config]``, ``[world_params]`` (per world when there
    are several) and ``[controllers.<name>] params`` (a controller among the systems: any
    system but the paper's). ``tables`` is changed and returned."""
    for parameter in parameters:
        value = values[parameter.label]
        if parameter.target in SYSTEM_TARGETS:
            brains = parameter.target == "overrides"
            for system in systems:
                if (system in SYSTEMS) != brains or not parameter.applies_to(system=system):
                    continue
                if brains:
                    table = tables.setdefault("overrides", {}).setdefault(system, {})
                else:
                    own = tables.setdefault("controllers", {}).setdefault(system, {})
                    table = own.setdefault("params", {})
                table[parameter.key] = value
        elif parameter.target == "world_config":
            tables.setdefault("world_config", {})[parameter.key] = value
        else:  # world_params (MODEL R25): flat for one world, per world for several
            chosen = [w for w in labels if parameter.applies_to(world=w)]
            if len(labels) == 1 and chosen:
                tables.setdefault("world_params", {})[parameter.key] = value
            for label in chosen if len(labels) > 1 else []:
                tables.setdefault("world_params", {}).setdefault(label, {})[parameter.key] = value
    return tables


def applies(parameter: Parameter, template: dict, path: Path) -> bool:
    """Whether ``parameter`` sets any value in a suite made from ``template``."""
    if parameter.target in SYSTEM_TARGETS:
        brains = parameter.target == "overrides"
        return any(
            (s in SYSTEMS) == brains and parameter.applies_to(system=s)
            for s in template.get("systems", [])
        )
    if parameter.target == "world_params":
        return any(parameter.applies_to(world=w) for w in world_labels(template, path))
    return True


def build_suite(data: dict, path: Path, check: bool = True) -> Suite:
    """The validated Suite of suite data (SuiteError names the key; ``path`` in messages)."""
    return suite_from_data(data, path, check_worlds=check, check_brain=check)
