"""What a sensitivity study measures per sample, and the claim verdicts read from it.

A metric is one number of a sample's saved results (:class:`~antnav.studies.objective.
TrialResults`), one of:

- ``count``: the mean collisions, captures or monotony events over a suite's runs of one
  system (and world), scaled to ``paper_iterations`` when given (MODEL §10, Table I, II);
- ``difference``: the same mean of ``systems[0]`` minus that of ``systems[1]`` (the paper's
  System 1 − System 2 comparisons: Table I collisions 72 − 84 = −12, Table II 445 − 71);
- ``ratio``: the same mean of ``systems[0]`` over that of ``systems[1]`` (a ratio of means,
  as the paper's: Table II's collisions 445 / 71 = 6.27, claim C4); no scaling (it cancels);
- ``c1_fraction``: the fraction of System 0's runs of a suite that end in a cycle, runs
  shorter than ``window`` left out (claim C1; :func:`antnav.runs.endings.cycles.find_cycle`);
- ``term``: a registered claim term of the objective (:data:`antnav.studies.objective.
  CLAIM_TERMS`) with its options, e.g. the engine's ``synthetic_distance`` (tests).

A metric may carry the paper's value (``paper = 6.27``): the report then gives, for every
constant, the metric's mean at each level of its range, beside that value.

A claim verdict is a rule on one metric (``holds = "< 0"``): the claim holds at a sample
when its metric satisfies the comparison. E.g. "Table I: System 2 collides more than
System 1" is ``difference`` of collisions (system1, system2) ``< 0``; C1 is
``c1_fraction >= 0.5`` (most runs of System 0 end in a cycle).
"""

from __future__ import annotations

import math
import operator
from dataclasses import dataclass, field

import numpy as np

from antnav.studies.objective import CLAIM_TERMS, COUNTS, TrialResults

KINDS = ("count", "difference", "ratio", "c1_fraction", "term")
COMPARISONS = {
    "<": operator.lt,
    "<=": operator.le,
    ">": operator.gt,
    ">=": operator.ge,
}


@dataclass(frozen=True)
class Metric:
    """One number measured per sample (see the module docstring for the kinds)."""

    name: str
    kind: str
    suite: str
    systems: tuple[str, ...] = ()  # count: one; difference, ratio: two (first, second)
    metric: str = ""  # collisions | captures | monotonies (count, difference)
    world: str | None = None
    paper_iterations: int | None = None
    window: int = 1000  # c1_fraction
    term: str = ""  # term: a registered claim term
    options: dict = field(default_factory=dict)
    description: str = ""
    paper: float | None = None  # the paper's value of this metric, when it gives one

    def _mean(self, results: TrialResults, system: str) -> float:
        summaries = results.summaries(self.suite, self.world, system)
        if not summaries:
            raise ValueError(f"metric {self.name}: no run of {system} in suite {self.suite!r}")
        counts = np.array([s[self.metric] for s in summaries], dtype=np.float64)
        iterations = results.suite(self.suite).iterations
        scale = 1.0 if self.paper_iterations is None else self.paper_iterations / iterations
        return float(counts.mean() * scale)

    def value(self, results: TrialResults) -> float:
        """The metric of one sample's saved results (counts per run, or a fraction)."""
        if self.kind == "count":
            return self._mean(results, self.systems[0])
        if self.kind == "difference":
            return self._mean(results, self.systems[0]) - self._mean(results, self.systems[1])
        if self.kind == "ratio":
            below = self._mean(results, self.systems[1])
            if below == 0.0:
                raise ValueError(
                    f"metric {self.name}: {self.systems[1]}'s mean {self.metric} is 0, "
                    "the ratio has no value"
                )
            return self._mean(results, self.systems[0]) / below
        if self.kind == "c1_fraction":
            from antnav.runs.endings import find_cycle
            from antnav.runs.results import EVENTS, read_events, read_poses

            found = [
                find_cycle(read_poses(d), read_events(d / EVENTS), window=self.window)
                for d in results.run_dirs(self.suite, self.world, "system0")
            ]
            found = [c for c in found if c.reason != "too short"]
            if not found:
                raise ValueError(
                    f"metric {self.name}: no System 0 run of {self.suite!r} is as long as "
                    f"the window {self.window}"
                )
            return sum(c.cyclic for c in found) / len(found)
        value = float(CLAIM_TERMS[self.term].function(results, self.suite, **self.options))
        if not math.isfinite(value):
            raise ValueError(f"metric {self.name}: term {self.term} gave {value!r}")
        return value


@dataclass(frozen=True)
class ClaimRule:
    """A claim's verdict at one sample: ``metric`` compared with ``threshold``."""

    name: str
    metric: str
    comparison: str
    threshold: float
    description: str = ""

    def holds(self, value: float) -> bool:
        """Whether the claim holds at a sample whose metric is ``value``."""
        return bool(COMPARISONS[self.comparison](value, self.threshold))

    @property
    def rule(self) -> str:
        return f"{self.metric} {self.comparison} {self.threshold:g}"


def parse_metric(name: str, table, suites: dict, fail) -> Metric:
    """A Metric from the study file's ``[metrics.<name>]`` table (``fail(key, problem)``)."""
    where = f"metrics.{name}"
    keys = {
        "kind": str,
        "suite": str,
        "system": str,
        "systems": list,
        "metric": str,
        "world": str,
        "paper_iterations": int,
        "window": int,
        "term": str,
        "options": dict,
        "description": str,
        "paper": (int, float),
    }
    if not isinstance(table, dict):
        fail(where, f"expected a table, got {table!r}")
    for key, value in table.items():
        if key not in keys:
            fail(f"{where}.{key}", f"unknown key (known: {', '.join(sorted(keys))})")
        if isinstance(value, bool) or not isinstance(value, keys[key]):
            fail(f"{where}.{key}", f"wrong type: {value!r}")
    if "paper" in table and not math.isfinite(table["paper"]):
        fail(f"{where}.paper", f"not a finite number: {table['paper']!r}")
    kind = table.get("kind")
    if kind not in KINDS:
        fail(f"{where}.kind", f"{kind!r}: one of {', '.join(KINDS)}")
    suite = table.get("suite")
    if suite not in suites:
        fail(f"{where}.suite", f"unknown suite {suite!r}; the study's suites: {list(suites)}")
    template = suites[suite]
    have = template.get("systems", [])
    systems: tuple = ()
    if kind == "count":
        if "system" not in table:
            fail(f"{where}.system", "missing (required by a count)")
        systems = (table["system"],)
    elif kind in ("difference", "ratio"):
        systems = tuple(table.get("systems", ()))
        if len(systems) != 2 or len(set(systems)) != 2:
            fail(f"{where}.systems", f"a {kind} needs two systems, got {list(systems)}")
    elif kind == "c1_fraction":
        systems = ("system0",)
    for system in systems:
        if system not in have:
            key = "system" if kind == "count" else "systems"
            fail(f"{where}.{key}", f"{system!r} is not a system of suite {suite!r} ({have})")
    metric = table.get("metric", "")
    if kind in ("count", "difference", "ratio") and metric not in COUNTS:
        fail(f"{where}.metric", f"{metric!r}: one of {', '.join(COUNTS)}")
    if table.get("paper_iterations", 1) <= 0:
        fail(f"{where}.paper_iterations", "must be > 0")
    if table.get("window", 1) <= 0:
        fail(f"{where}.window", "must be > 0")
    term = table.get("term", "")
    if kind == "term":
        if term not in CLAIM_TERMS:
            fail(f"{where}.term", f"unknown term {term!r}; registered: {sorted(CLAIM_TERMS)}")
        entry = CLAIM_TERMS[term]
        for key in table.get("options", {}):
            if key not in entry.options:
                fail(f"{where}.options.{key}", f"unknown option of {term}")
        for key in entry.required:
            if key not in table.get("options", {}):
                fail(f"{where}.options.{key}", f"missing (required by {term})")
    return Metric(
        name=name,
        kind=kind,
        suite=suite,
        systems=systems,
        metric=metric,
        world=table.get("world"),
        paper_iterations=table.get("paper_iterations"),
        window=table.get("window", 1000),
        term=term,
        options=dict(table.get("options", {})),
        description=table.get("description", ""),
        paper=None if "paper" not in table else float(table["paper"]),
    )


def parse_claim(name: str, table, metrics: dict, fail) -> ClaimRule:
    """A ClaimRule from ``[claims.<name>]``: ``metric`` and ``holds = "<op> <number>"``."""
    where = f"claims.{name}"
    if not isinstance(table, dict):
        fail(where, f"expected a table, got {table!r}")
    for key, value in table.items():
        if key not in ("metric", "holds", "description"):
            fail(f"{where}.{key}", "unknown key (known: description, holds, metric)")
        if not isinstance(value, str):
            fail(f"{where}.{key}", f"expected a string, got {value!r}")
    metric = table.get("metric")
    if metric not in metrics:
        fail(f"{where}.metric", f"unknown metric {metric!r}; the study's: {sorted(metrics)}")
    holds = table.get("holds", "")
    parts = holds.split()
    if len(parts) != 2 or parts[0] not in COMPARISONS:
        fail(f"{where}.holds", f"expected '<op> <number>' with op one of {list(COMPARISONS)}")
    try:
        threshold = float(parts[1])
    except ValueError:
        fail(f"{where}.holds", f"not a number: {parts[1]!r}")
    if not math.isfinite(threshold):
        fail(f"{where}.holds", f"not a finite number: {parts[1]!r}")
    return ClaimRule(name, metric, parts[0], threshold, table.get("description", ""))
