"""The condition a suite ran under (its drive and world values, MODEL R26), the suites
grouped by it, and the baseline each condition is compared with in the physics table."""

from __future__ import annotations

from dataclasses import dataclass

from antnav.runs.collect import SuiteData

__all__ = ["Condition", "baseline_among", "condition_of", "conditions", "wants_physics_table"]


@dataclass(frozen=True)
class Condition:
    """A drive with world-config changes (and any brain or geometry overrides, kept apart)."""

    drive: str
    changes: tuple  # sorted (key, value) of the world config
    other: str  # repr of overrides and world_params ("" when none)

    @property
    def label(self) -> str:
        parts = [self.drive] + [f"{k}={v!r}" for k, v in self.changes]
        return ", ".join(parts) + (f" ({self.other})" if self.other else "")

    @property
    def baselines(self) -> tuple[Condition, ...]:
        """What this condition is compared with, in order of preference (the first present
        among the suites): the same drive without the change; for the dynamic drive, then
        the kinematic drive with the same world config (a calibrated suite and its twin on
        wheels share a config that is no physics condition: the drives are what differs).
        None for the kinematic drive without change, the reference."""
        if self.drive == "dynamic" and not self.changes:
            return (Condition("kinematic", (), self.other),)
        if not self.changes:
            return ()
        own = Condition(self.drive, (), self.other)
        if self.drive == "dynamic":
            return own, Condition("kinematic", self.changes, self.other)
        return (own,)

    @property
    def baseline(self) -> Condition | None:
        """The preferred baseline (None: the kinematic drive, the reference)."""
        return self.baselines[0] if self.baselines else None


def baseline_among(condition: Condition, grouped) -> Condition | None:
    """The first of ``condition``'s :attr:`~Condition.baselines` among ``grouped``, or None."""
    return next((b for b in condition.baselines if b in grouped), None)


def condition_of(suite: SuiteData) -> Condition:
    """The condition of a suite, from its suite.json."""
    s = suite.suite
    changes = tuple(sorted((k, v) for k, v in (s.get("world_config") or {}).items()))
    other = []
    for key in ("overrides", "world_params"):
        if s.get(key):
            other.append(f"{key} {s[key]!r}")
    return Condition(str(s.get("drive", "kinematic")), changes, "; ".join(other))


def conditions(suites: list[SuiteData]) -> dict[Condition, list[SuiteData]]:
    """The suites grouped by condition: unchanged kinematic, unchanged dynamic, then the
    other conditions by label."""
    grouped: dict[Condition, list[SuiteData]] = {}
    for suite in suites:
        grouped.setdefault(condition_of(suite), []).append(suite)

    def order(c: Condition):
        # the references first: kinematic, then dynamic, then the conditions by label
        return (bool(c.changes), c.drive != "kinematic", c.other, c.label)

    return {c: grouped[c] for c in sorted(grouped, key=order)}


def wants_physics_table(suites: list[SuiteData]) -> bool:
    """True when one of the suites' conditions has its baseline among them (a drive or a
    world-config change against the same runs without it): the report then writes
    physics.md. Suites that differ only in brain overrides or world parameters (e.g. a
    calibration's cycles and Table I suites, each with its systems' overrides) are not
    physics conditions of each other, nor is a calibrated suite (its own world config and
    overrides) of the defaults' suite: no condition there has a baseline to be set beside."""
    grouped = conditions(suites)
    return any(baseline_among(c, grouped) is not None for c in grouped)
