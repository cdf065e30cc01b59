"""The parameters a study searches: where each value goes and the range it is drawn from.

A parameter targets one of four places of a suite (MODEL §11: the calibration space):

- ``overrides``: a BrainConfig field (any P or R value, or a switch such as R21, R22),
  for every system of a trial's suites or only the ``systems`` named;
- ``world_config``: a WorldConfig field (R3, R5, R6, R8, R10 values);
- ``world_params``: a world family's parameter (MODEL R25: arena side, target side, ...),
  for every world of a suite or only the ``worlds`` named;
- ``controllers``: a param of a controller's factory (a suite's ``[controllers.NAME]``, or
  the built-in ``braitenberg``), for every controller among a suite's systems or only the
  ``systems`` named.

Its range is ``low``..``high`` (``log`` for a log-uniform draw, ``step`` for a grid), or
``choices`` for a categorical value (switches, readings). Names are checked only through
the suite validation (:func:`antnav.runs.suite.suite_from_data`), so a study accepts exactly
what suite files accept.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

TARGETS = ("overrides", "world_config", "world_params", "controllers")
#: The targets that a ``systems`` list limits.
SYSTEM_TARGETS = ("overrides", "controllers")
KINDS = ("float", "int", "categorical")


@dataclass(frozen=True)
class Parameter:
    """One searched value.

    label: its name in the study (the Optuna parameter name, the study file's table name).
    key: the field it sets in its target (default: the label).
    kind: "float" | "int" | "categorical".
    low, high: bounds (inclusive) of a float or int parameter, in the field's units.
    log: draw log-uniformly (low > 0).
    step: a grid step (float or int parameters; not with log).
    choices: the values of a categorical parameter (strings, booleans or numbers).
    systems: overrides and controllers only: the systems it applies to (None: every system
        of a suite; for controllers, every controller among them).
    worlds: world_params only: the worlds it applies to (None: every world of a suite).
    base: the value at the study's centre, when a design maps unit coordinates onto the
        range (a sensitivity study's constants: :func:`antnav.studies.sensitivity.space.
        constant`); None for a searched value (the sampler draws it).
    clipped: why the range is narrower than asked ("" when it is not).
    """

    label: str
    key: str
    target: str
    kind: str
    low: float | int | None = None
    high: float | int | None = None
    log: bool = False
    step: float | int | None = None
    choices: tuple = ()
    systems: tuple[str, ...] | None = None
    worlds: tuple[str, ...] | None = None
    base: float | int | None = None
    clipped: str = ""

    def value(self, unit: float) -> float | int:
        """The value at ``unit`` ∈ [0, 1] of a float or int range (0 -> low, 1 -> high,
        log-uniformly when ``log``); NaN: the base value (a one-at-a-time design's
        parameters that its sweep does not vary). An int's value is rounded."""
        if math.isnan(float(unit)):
            return round(self.base) if self.kind == "int" else float(self.base)
        unit = min(1.0, max(0.0, float(unit)))
        if self.log:
            x = math.exp(math.log(self.low) + unit * (math.log(self.high) - math.log(self.low)))
        else:
            x = self.low + unit * (self.high - self.low)
        # Exact ends: exp(log(x)) may miss a bound by an ulp, and a bound is a valid value.
        x = self.low if unit == 0.0 else self.high if unit == 1.0 else x
        return round(x) if self.kind == "int" else float(x)

    def centre(self) -> float | int:
        """The value at the middle of the range (the base when nothing was clipped, log)."""
        return self.value(0.5)

    def suggest(self, trial) -> Any:
        """The value of this parameter in an Optuna trial (drawn, or read back)."""
        if self.kind == "categorical":
            return trial.suggest_categorical(self.label, list(self.choices))
        if self.kind == "int":
            return trial.suggest_int(
                self.label, int(self.low), int(self.high), step=int(self.step or 1), log=self.log
            )
        return trial.suggest_float(
            self.label, float(self.low), float(self.high), step=self.step, log=self.log
        )

    def distribution(self):
        """The Optuna distribution (to add a confirmed trial with fixed values)."""
        from optuna.distributions import (
            CategoricalDistribution,
            FloatDistribution,
            IntDistribution,
        )

        if self.kind == "categorical":
            return CategoricalDistribution(list(self.choices))
        if self.kind == "int":
            return IntDistribution(int(self.low), int(self.high), log=self.log, step=self.step or 1)
        return FloatDistribution(float(self.low), float(self.high), log=self.log, step=self.step)

    def probe_values(self) -> list:
        """Values that together reach every corner of the range (checked before anything
        runs): both bounds, or every choice."""
        if self.kind == "categorical":
            return list(self.choices)
        if self.kind == "int":
            return [int(self.low), int(self.high)]
        return [float(self.low), float(self.high)]

    def range_text(self) -> str:
        """The range in words, for study.md."""
        if self.kind == "categorical":
            return "one of " + ", ".join(repr(c) for c in self.choices)
        scale = "log" if self.log else "linear"
        step = f", step {self.step}" if self.step else ""
        return f"[{self.low}, {self.high}] ({self.kind}, {scale}{step})"

    def applies_to(self, system: str | None = None, world: str | None = None) -> bool:
        """Whether this parameter sets a value for ``system`` (overrides) / ``world``."""
        if self.target in SYSTEM_TARGETS and self.systems is not None:
            return system in self.systems
        if self.target == "world_params" and self.worlds is not None:
            return world in self.worlds
        return True


_KEYS = {
    "key": str,
    "target": str,
    "type": str,
    "low": (int, float),
    "high": (int, float),
    "log": bool,
    "step": (int, float),
    "choices": list,
    "systems": list,
    "worlds": list,
}


def parse_parameter(label: str, table: Any, fail) -> Parameter:
    """A Parameter from its study-file table; ``fail(key, problem)`` raises the study's error."""
    where = f"parameters.{label}"
    if not isinstance(table, dict):
        fail(where, f"expected a table, got {table!r}")
    for key, value in table.items():
        if key not in _KEYS:
            fail(f"{where}.{key}", f"unknown key (known: {', '.join(sorted(_KEYS))})")
        expected = _KEYS[key] if isinstance(_KEYS[key], tuple) else (_KEYS[key],)
        if (isinstance(value, bool) and bool not in expected) or not isinstance(value, expected):
            names = "/".join(t.__name__ for t in expected)
            fail(f"{where}.{key}", f"expected {names}, got {value!r}")
    target = table.get("target")
    if target is None:
        fail(f"{where}.target", f"missing (one of {', '.join(TARGETS)})")
    if target not in TARGETS:
        fail(f"{where}.target", f"unknown target {target!r}; one of {', '.join(TARGETS)}")
    kind = table.get("type", "categorical" if "choices" in table else "float")
    if kind not in KINDS:
        fail(f"{where}.type", f"unknown type {kind!r}; one of {', '.join(KINDS)}")
    choices: tuple = ()
    low = high = step = None
    log = bool(table.get("log", False))
    if kind == "categorical":
        for key in ("low", "high", "log", "step"):
            if key in table:
                fail(f"{where}.{key}", "a categorical parameter has choices, not a range")
        choices = tuple(table.get("choices", ()))
        if len(choices) < 2:
            fail(f"{where}.choices", f"give at least two choices, got {list(choices)}")
        for j, choice in enumerate(choices):
            if not isinstance(choice, str | bool | int | float):
                fail(f"{where}.choices[{j}]", f"expected a string, boolean or number: {choice!r}")
        if len(set(map(repr, choices))) != len(choices):
            fail(f"{where}.choices", "a choice is listed twice")
    else:
        if "choices" in table:
            fail(f"{where}.choices", f"a {kind} parameter has low and high, not choices")
        for key in ("low", "high"):
            if key not in table:
                fail(f"{where}.{key}", "missing (required for a range)")
            value = table[key]
            if not math.isfinite(value):
                fail(f"{where}.{key}", f"must be finite, got {value!r}")
            if kind == "int" and not float(value).is_integer():
                fail(f"{where}.{key}", f"an int parameter needs whole bounds, got {value!r}")
        low, high, step = table["low"], table["high"], table.get("step")
        if kind == "int":
            low, high = int(low), int(high)
        if not low < high:
            fail(f"{where}.high", f"must be > low ({low}), got {high}")
        if log and low <= 0:
            fail(f"{where}.low", f"a log range needs low > 0, got {low}")
        if step is not None:
            if log:
                fail(f"{where}.step", "a log range has no step")
            if not step > 0 or (kind == "int" and not float(step).is_integer()):
                fail(f"{where}.step", f"must be a positive {kind}, got {step!r}")
            step = int(step) if kind == "int" else float(step)
    systems = _applies_to(table, where, "systems", target, SYSTEM_TARGETS, fail)
    worlds = _applies_to(table, where, "worlds", target, ("world_params",), fail)
    return Parameter(
        label=label,
        key=table.get("key", label),
        target=target,
        kind=kind,
        low=low,
        high=high,
        log=log,
        step=step,
        choices=choices,
        systems=systems,
        worlds=worlds,
    )


def _applies_to(table: dict, where: str, key: str, target: str, owners: tuple, fail):
    """``systems`` or ``worlds`` (``key``): the names a parameter of a target among
    ``owners`` is limited to, as a tuple; None when the table does not limit it."""
    if key not in table:
        return None
    if target not in owners:
        named = " or ".join(repr(o) for o in owners)
        fail(f"{where}.{key}", f"only a parameter with target = {named} has {key}")
    names = tuple(table[key])
    if not names or not all(isinstance(name, str) for name in names):
        fail(f"{where}.{key}", f"expected a list of {key[:-1]} names, got {table[key]!r}")
    return names
