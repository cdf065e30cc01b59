"""One run at a suite's values: ``antnav run --from SUITE --system S`` (issue 22, item 12).

The suite file is read and validated by the suite loader (:func:`antnav.runs.suite.load_suite`,
one validation); this module picks out what a single run of one of its systems takes from
it: the system's brain overrides (or, for a controller, its [controllers] table's factory
and params), the world config, the world and its family geometry
(MODEL R25), the drive, the run length and run 0's seed. Flags given beside ``--from``
override these values (the command line merges them); the start pose is chosen as
``antnav run`` chooses it (``--start``, default 0), not by the suite's rotation.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from antnav.runs.spec import RunSpec
from antnav.runs.suite import Suite, SuiteError


@dataclass(frozen=True)
class SuiteRunValues:
    """What one run of a system takes from a suite: ``spec``, the suite's run 0 of it in one
    world (its brain overrides, world config, geometry, drive, length and seed; start pose
    0, ``antnav run``'s default), and ``label``, the world's name in the suite."""

    spec: RunSpec
    label: str


def _the_only(suite: Suite, key: str, listed, flag: str) -> None:
    """SuiteError unless the suite lists just one value under ``key`` (none was chosen with
    ``flag``)."""
    if len(listed) != 1:
        raise SuiteError(suite.path, key, f"lists {', '.join(listed)}: choose one with {flag}")


def suite_run_values(suite: Suite, system: str | None, world: str | None) -> SuiteRunValues:
    """The values of one run of ``system`` in ``world`` of ``suite``.

    system: one of the suite's systems (a controller among them: its reference and params
        go with the run); None is allowed when the suite has just one.
    world: one of the suite's worlds (its label or its entry), None when it has just one;
        another world is run with the suite's brain and world config but none of its
        geometry (the suite's world parameters belong to its own worlds).
    Raises :class:`SuiteError` naming the suite file and the key (``systems``, ``world``).
    """
    if system is None:
        _the_only(suite, "systems", suite.systems, "--system")
        system = suite.systems[0]
    elif system not in suite.systems:
        raise SuiteError(
            suite.path,
            "systems",
            f"has no {system} (--system {system}); it lists {', '.join(suite.systems)}",
        )
    if world is None:
        _the_only(suite, "world", suite.world_labels, "--world")
        index = 0
    else:
        matches = [
            j
            for j, (entry, label) in enumerate(zip(suite.worlds, suite.world_labels, strict=True))
            if world in (entry, label)
        ]
        index = matches[0] if matches else None
    if index is None:
        label, params, world_value = world, {}, world
    else:
        label = suite.world_labels[index]
        params, world_value = suite.world_params.get(label, {}), suite.worlds[index]
    spec = RunSpec(
        world=world_value,
        system=system,
        drive=suite.drive,
        seed=suite.seeds[0],
        start=0,
        iterations=suite.iterations,
        overrides=suite.overrides.get(system, {}),
        world_config=suite.world_config,
        world_params=params,
        controller=suite.controllers.get(system),
    )
    return SuiteRunValues(spec, label)


def merge_run_flags(
    suite_text: str,
    flags: dict,
    overrides: dict,
    world_config: dict,
    world_params: dict,
) -> SuiteRunValues:
    """``antnav run --from SUITE_TEXT``'s values: the suite's (:func:`suite_run_values`),
    each overridden by the flag given beside ``--from``.

    suite_text: a suite file or a shipped suite's name (:mod:`antnav.runs.packaged_suites`).
    flags: ``system``, ``world``, ``drive``, ``iterations``, ``seed`` as given (None: not
    given). overrides, world_config, world_params: ``--set``, ``--world-set`` and
    ``--world-param`` pairs, merged key by key over the suite's.
    Raises :class:`SuiteError` (a bad suite file, a system or world it lacks).
    """
    from antnav.runs.packaged_suites import resolve_suite
    from antnav.runs.suite import load_suite

    suite = load_suite(resolve_suite(suite_text))
    base = suite_run_values(suite, flags.get("system"), flags.get("world"))
    if base.spec.controller is not None and overrides:
        given = " ".join(f"--set {k}={v}" for k, v in overrides.items())
        raise SuiteError(
            suite.path,
            f"controllers.{base.spec.system}",
            f"a controller has no brain config ({given}); give its params with --controller-set",
        )
    given = {k: flags[k] for k in ("drive", "iterations", "seed") if flags.get(k) is not None}
    spec = dataclasses.replace(
        base.spec,
        **given,
        overrides={**base.spec.overrides, **overrides},
        world_config={**base.spec.world_config, **world_config},
        world_params={**base.spec.world_params, **world_params},
    )
    return SuiteRunValues(spec, base.label)
