"""The constants a sensitivity study varies, and their default ranges (MODEL §8).

The paper claims its constants "can vary over a wide range without degrading the system
performance" (MODEL §10). The default space is every P constant of MODEL §8 that is a
BrainConfig field, each from half to twice its base value (the paper's value, or a
calibration's best value), clipped to the field's valid bounds (BrainConfig field metadata
``lo``/``hi``), rates kept in [0, 1], drawn on a log scale (½× and 2× are as far from the
base; the base is the range's geometric centre when nothing is clipped).

Left out of the default space, with the reason:

- ``n_neurons`` (l = 12): a network size, not a rate or threshold; it sets how many weights
  each column has, so ½× and 2× compare different networks rather than one network's
  constants, and the cost of a run grows with it. A study may still name it (``type =
  "int"`` is handled: a design value is rounded to the nearest integer).
- q = 22 (PI, CI columns): fixed by the sensors (MODEL §2), not a BrainConfig field.
- the bounds e ∈ [0.1, 5] are varied (``e_min``, ``e_max``); λ ∈ [2300, 8000] is λ(0) and
  ``lambda_max``, whose low end is raised to twice λ(0)'s base so that λ(0) ≤ λ_max holds
  everywhere in the space (BrainConfig rejects λ(0) > λ_max; a sample doing so would fail).
"""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path

from antnav.brain.config import BrainConfig
from antnav.studies.space import Parameter
from antnav.toml_file import is_type

RANKING_JSON = "ranking.json"  # a finished study's constants, most influential first

#: The P constants of MODEL §8 (BrainConfig field -> the paper's symbol and where it acts).
P_CONSTANTS: dict[str, str] = {
    # RR (MODEL §4)
    "rr_weight_high": "RR weights U[0, 0.07]",
    "kappa": "κ",
    "phi_e": "φ_e",
    "sigma": "σ",
    "eta_beta": "η_β",
    "beta0": "β0",
    "alpha": "α",
    "beta1": "β1",
    "e0": "e(0)",
    "e_min": "e lower bound",
    "e_max": "e upper bound",
    "beta_init": "β(0)",
    "eta": "η",
    # PI (MODEL §3)
    "pi_weight_high": "PI weights U[0, 1]",
    "theta": "Θ",
    "acceptance": "O",
    "eta_hat": "η̂",
    "phi": "φ",
    "eta_m": "η_m",
    "tau": "τ",
    "epsilon": "ε",
    "gamma": "γ",
    "pi_eta0": "PI η_j(0)",
    "u0": "u_j(0)",
    # CI (MODEL §3, R14)
    "ci_weight_high": "CI weights U[0, 1]",
    "ci_eta0": "CI η_j(0)",
    "ci_m0": "m_j(0)",
    # AR (MODEL §4)
    "eta_prime": "η'",
    # monotony (MODEL §6)
    "lambda0": "λ(0)",
    "lambda_max": "λ upper bound",
    # System 2 (MODEL §7)
    "phi_tilde": "φ̃",
    "phi_hat": "φ̂",
    "alpha1": "α1",
    "alpha2": "α2",
    "alpha3": "α3",
    "theta_tilde": "Θ̃",
    "theta_hat": "Θ̂",
    "beta_theta": "β_Θ",
    "y_a": "ȳ_a",
    "y_b": "ȳ_b",
}

#: P constants of §8 left out of the default space (field -> why; module docstring).
EXCLUDED: dict[str, str] = {
    "n_neurons": "l, a network size (weights per column), not a constant of one network",
}

#: Rates of the paper kept in [0, 1] although BrainConfig only bounds them below: the
#: Hebbian and decay rates η, η' (a rate above 1 overshoots its target every step).
RATES = ("eta", "eta_prime")

#: Joint bounds kept everywhere in the default space: (field, the field it may not fall
#: below, factor of that field's base): λ_max ≥ 2 × λ(0)'s base ≥ λ(0).
JOINT_LOW = {"lambda_max": ("lambda0", 2.0)}


def constant(
    name: str,
    low: float,
    high: float,
    base: float,
    log: bool = True,
    kind: str = "float",
    clipped: str = "",
    systems: tuple[str, ...] | None = None,
) -> Parameter:
    """One varied BrainConfig field as a study :class:`~antnav.studies.space.Parameter`:
    an override of every system of the study's suites (or of ``systems`` only: e.g. System
    2's own constants, so System 1's runs keep one run key and are computed once), its range
    ``low``..``high`` (in the field's units, drawn log-uniformly unless ``log`` is False)
    around ``base`` (the paper's value, or a calibration's); ``kind`` "float" or "int"
    (rounded); ``clipped``: why the range is narrower than asked ("" when it is not)."""
    return Parameter(
        label=name,
        key=name,
        target="overrides",
        kind=kind,
        low=low,
        high=high,
        log=log,
        base=base,
        clipped=clipped,
        systems=systems,
    )


def field_bounds(name: str) -> tuple[float | None, float | None, bool]:
    """(lo, hi, lo_open) of a BrainConfig field from its metadata; rates of :data:`RATES`
    and γ (u_j ≤ γ ≤ 1, BrainConfig) get hi = 1."""
    meta = {f.name: f for f in dataclasses.fields(BrainConfig)}[name].metadata
    lo, hi = meta.get("lo"), meta.get("hi")
    if name in RATES or name == "gamma":
        hi = 1.0 if hi is None else min(hi, 1.0)
    return lo, hi, bool(meta.get("lo_open"))


def field_kind(name: str) -> str:
    """ "int", "float", or "other" (a switch or a categorical reading) of a BrainConfig field."""
    fields = {f.name: f for f in dataclasses.fields(BrainConfig)}
    kind = fields[name].type
    if kind in ("int", int):
        return "int"
    if kind in ("float", float):
        return "float"
    return "other"


def default_range(name: str, base: float, factors=(0.5, 2.0), bases=None) -> tuple:
    """(low, high, why clipped) of field ``name``: base × factors, clipped to its bounds.

    bases: every constant's base (for the joint bounds of :data:`JOINT_LOW`).
    """
    low, high = base * factors[0], base * factors[1]
    lo, hi, _open = field_bounds(name)
    why = []
    if lo is not None and low < lo:
        low, why = lo, [*why, f"low clipped to the bound {lo}"]
    if hi is not None and high > hi:
        high, why = hi, [*why, f"high clipped to the bound {hi}"]
    if name in JOINT_LOW and bases and JOINT_LOW[name][0] in bases:
        other, factor = JOINT_LOW[name]
        floor = factor * bases[other]
        if low < floor:
            low, why = floor, [*why, f"low raised to {factor:g} × {other}'s base ({floor:g})"]
    return low, high, "; ".join(why)


def base_values(overrides: dict | None = None) -> dict[str, float]:
    """The base value of every P constant: BrainConfig's default (the paper's value), or
    ``overrides[field]`` (a calibration's best value)."""
    defaults = BrainConfig()
    overrides = overrides or {}
    return {name: overrides.get(name, getattr(defaults, name)) for name in P_CONSTANTS}


_CONSTANTS_KEYS = {
    "set": str,
    "factors": list,
    "log": bool,
    "exclude": list,
    "only": list,
    "top_of": str,
    "top": int,
    "systems": list,
}
_CONSTANT_KEYS = {"low": (int, float), "high": (int, float), "log": bool}


def constants_table(
    path: Path, table: dict, bases: dict, suites: dict, fail
) -> tuple[Parameter, ...]:
    """The constants of a study file's ``[constants]`` table (its keys: the module docstring
    of :mod:`antnav.studies.sensitivity.study`), each with its range around its base in
    ``bases``, for the systems it names among ``suites``' (default: every system);
    ``fail(key, problem)`` raises, naming the key."""
    own = {k: v for k, v in table.items() if isinstance(v, dict)}
    settings = {k: v for k, v in table.items() if not isinstance(v, dict)}
    for key, value in settings.items():
        if key not in _CONSTANTS_KEYS:
            fail(
                f"constants.{key}",
                "unknown key (known: "
                f"{', '.join(sorted(_CONSTANTS_KEYS))}, or a [constants.<field>] table)",
            )
        if not is_type(value, _CONSTANTS_KEYS[key]):
            fail(f"constants.{key}", f"wrong type: {value!r}")
    which = settings.get("set", "P")
    if which not in ("P", "none"):
        fail("constants.set", f"{which!r}: 'P' (every P constant of MODEL §8) or 'none'")
    factors = settings.get("factors", [0.5, 2.0])
    if (
        len(factors) != 2
        or not all(is_type(f, (int, float)) and math.isfinite(f) and f > 0 for f in factors)
        or not factors[0] < factors[1]
    ):
        fail(
            "constants.factors", f"expected [low factor, high factor], 0 < low < high: {factors!r}"
        )
    log = settings.get("log", True)
    systems = None
    if "systems" in settings:
        have = {s for t in suites.values() for s in t.get("systems", [])}
        systems = tuple(settings["systems"])
        for system in systems:
            if not isinstance(system, str) or system not in have:
                fail(
                    "constants.systems",
                    f"{system!r} is not a system of the study's suites ({sorted(have)})",
                )
        if not systems or len(set(systems)) != len(systems):
            fail("constants.systems", f"expected distinct system names, got {list(systems)}")
    fields = {f for f in BrainConfig.__dataclass_fields__}
    for key in ("exclude", "only"):
        for name in settings.get(key, []):
            if name not in fields:
                fail(f"constants.{key}", f"{name!r} is not a BrainConfig field")
    names = list(P_CONSTANTS) if which == "P" else []
    names += [n for n in own if n not in names]
    names = [n for n in names if n not in settings.get("exclude", [])]
    if "only" in settings:
        names = [n for n in names if n in settings["only"]]
    if "top_of" in settings or "top" in settings:
        if "top_of" not in settings or "top" not in settings:
            fail("constants.top_of", "top_of and top go together")
        if settings["top"] <= 0:
            fail("constants.top", f"must be > 0, got {settings['top']}")
        ranking_path = (path.parent / settings["top_of"]) / RANKING_JSON
        try:
            stored = json.loads(ranking_path.read_text())
            ranking, complete = stored["constants"], stored["complete"]
        except (OSError, ValueError, KeyError) as error:
            fail("constants.top_of", f"{ranking_path}: no finished study's ranking ({error})")
        if not complete:
            fail("constants.top_of", f"{ranking_path}: that study is not finished (--resume it)")
        names = [n for n in ranking if n in names][: settings["top"]]
    constants = []
    for name in names:
        where = f"constants.{name}"
        if name not in fields:
            fail(where, "not a BrainConfig field")
        kind = field_kind(name)
        if kind == "other":
            fail(where, "a switch or reading, not a number: vary it in a calibration")
        entry = own.get(name, {})
        for key, value in entry.items():
            if key not in _CONSTANT_KEYS:
                fail(f"{where}.{key}", f"unknown key (known: {', '.join(sorted(_CONSTANT_KEYS))})")
            if not is_type(value, _CONSTANT_KEYS[key]) or not math.isfinite(value):
                fail(f"{where}.{key}", f"wrong type: {value!r}")
        base = bases.get(name, getattr(BrainConfig(), name))
        low, high, why = default_range(name, float(base), tuple(factors), bases)
        low, high = entry.get("low", low), entry.get("high", high)
        if "low" in entry or "high" in entry:
            why = "set in the study file"
        if not low < high:
            fail(f"{where}.high", f"must be > low ({low}), got {high}")
        lo, hi, lo_open = field_bounds(name)
        if lo is not None and (low < lo or (lo_open and low <= lo)):
            fail(f"{where}.low", f"{low} is outside the field's bounds (lo {lo})")
        if hi is not None and high > hi:
            fail(f"{where}.high", f"{high} is outside the field's bounds (hi {hi})")
        scale = entry.get("log", log)
        if scale and low <= 0:
            fail(f"{where}.low", f"a log range needs low > 0, got {low}")
        constants.append(constant(name, low, high, base, scale, kind, why, systems))
    if not constants:
        fail("constants", "names no constant")
    return tuple(constants)
