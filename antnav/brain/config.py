"""The brain's configuration: every paper (P) and reconstructed (R) value, validated once.

One frozen dataclass holds every constant of MODEL §2–8 with the paper's default, one
boolean switch per addition of §8, so System 0, 1 and 2 (and their ablations) are data, not
code, and one switch per other reading of §11 (R21–R24, R27–R31; categorical ones are strings from a
fixed list), whose default is the reading of §2–8. Suite files override fields by name
(:meth:`BrainConfig.from_dict`); the runs layer stores :meth:`BrainConfig.to_dict` in each
run's summary. A batch of B runs takes one config per run and one seed each
(:func:`configs_per_run`, MODEL R10).
"""

from __future__ import annotations

import dataclasses
import math
import sys
from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np

from antnav.brain.second_layer import WIRINGS
from antnav.errors import AntnavError

__all__ = [
    "PRESETS",
    "SYSTEMS",
    "BrainConfig",
    "ConfigError",
    "configs_per_run",
    "preset",
    "seed_list",
]


class ConfigError(AntnavError, ValueError):
    """A brain configuration value or key is invalid; the message names the field.

    ``key``: the offending field (or argument) name, None when no single key is at fault.
    """

    def __init__(self, message: str, key: str | None = None):
        self.key = key
        super().__init__(message)


#: The actuator's Gaussian G divides by 2σ² (MODEL R18): σ must keep 2σ² a normal,
#: finite float, or the kernel is 0/0 (σ → 0) or overflows (σ → ∞).
_WIDTH_MIN = math.sqrt(sys.float_info.min / 2.0)
_WIDTH_MAX = math.sqrt(sys.float_info.max / 2.0)


def _f(default, tag: str, lo=None, hi=None, lo_open=False, meaning: str = ""):
    """A float field with its MODEL tag and bounds (checked in ``__post_init__``)."""
    return dataclasses.field(
        default=default,
        metadata={"tag": tag, "lo": lo, "hi": hi, "lo_open": lo_open, "meaning": meaning},
    )


def _switch(default: bool, tag: str, meaning: str, added_later: bool = False):
    """A boolean field with its MODEL tag; ``added_later``: see :meth:`BrainConfig.key_dict`."""
    metadata = {"tag": tag, "meaning": meaning}
    if added_later:
        metadata["added_later"] = True
    return dataclasses.field(default=default, metadata=metadata)


def _choice(
    default: str, choices: tuple[str, ...], tag: str, meaning: str, added_later: bool = False
):
    """A categorical field: one of ``choices`` (checked in ``__post_init__``)."""
    assert default in choices
    metadata = {"tag": tag, "choices": choices, "meaning": meaning}
    if added_later:
        metadata["added_later"] = True
    return dataclasses.field(default=default, metadata=metadata)


_RATE = {"lo": 0.0, "hi": 1.0}


@dataclasses.dataclass(frozen=True)
class BrainConfig:
    """Every constant and switch of the neural navigation system (MODEL §2–8, §11, P, R11–R24).

    Floats are in the paper's units: proximities and colour codes are in [0, 1], angles in
    degrees, times in iterations. Each field's metadata carries its MODEL tag; bounds are
    checked at construction and a violation raises :class:`ConfigError` naming the field.
    """

    # --- switches: one per addition of §8 (MODEL §8) -------------------------------------
    proud_neurons: bool = _switch(True, "P eq. 3", "PI winners restricted by W^k, Θ")
    proud_from_learning_only: bool = _switch(
        True, "R12b", "only PI learning winners join W^k (else literal)"
    )
    degree_of_activity: bool = _switch(True, "P eq. 8", "e_k grows/decays (else e_k = e0)")
    beta_dynamics: bool = _switch(True, "R15, P eq. 7, 10", "β relaxes to β0, reset to β1")
    monotony: bool = _switch(True, "P §6, eq. 6, 9", "monotony module")
    adaptive_phi_theta: bool = _switch(True, "P eq. 11-12", "System 2's adaptive φ, Θ")
    adaptation_compares_match: bool = _switch(
        False, "R20", "ψ, ν count the match y/u (else the output y)"
    )

    # --- other readings (MODEL §11, R21-R24); each default is the reading above ------------
    second_layer_wiring: str = _choice(
        "own",
        WIRINGS,
        "R21",
        "own: RR neuron k reads PI column k, AR neuron k CI column k; both: each reads both",
    )
    monotony_quiet: str = _choice(
        "no_onset",
        ("no_onset", "no_contact"),
        "R22",
        "what restarts the monotony count: a contact onset, or every iteration in contact",
    )
    proud_literal_complete: bool = _switch(
        False,
        "R23",
        "under literal R12b, PI learning winners join W^k too (else only by reasoning); no "
        "effect when proud_from_learning_only",
    )
    adaptation_cases: str = _choice(
        "otherwise",
        ("otherwise", "as_written"),
        "R24",
        "eq. 11-12's third case: otherwise; or as written (ψ < ψ̄ and ν < ν̄, else φ, Θ unchanged)",
    )

    # --- System 2's parts removed, and other readings of eq. 11-12 (R27-R31) ---------------
    # Added after run keys existed: added_later leaves them out of a run's cache key while
    # they hold their default (COMPAT rule 2; key_dict, antnav.studies.run_cache).
    adaptation_narrow: bool = _switch(
        True,
        "R27",
        "eq. 11-12's narrow case (ψ > ψ̄) can fire; off: ablation 'no narrow'",
        added_later=True,
    )
    adaptation_widen: bool = _switch(
        True,
        "R28",
        "eq. 11-12's widen case (ν > ν̄) can fire; off: ablation 'no widen'",
        added_later=True,
    )
    adaptive_parts: str = _choice(
        "both",
        ("both", "phi_only", "theta_only"),
        "R29",
        "which of φ, Θ adapt (eq. 11, 12); the other stays at φ̂ or Θ̂",
        added_later=True,
    )
    adaptation_columns: str = _choice(
        "all",
        ("all", "seen"),
        "R30",
        "ψ, ν count every column, or only the columns whose distance sensors see something",
        added_later=True,
    )
    adaptation_sum_to: str = _choice(
        "q",
        ("q", "l"),
        "R31",
        "eq. 11's sum runs over the q columns, or literally k = 1 … l (the first l = "
        "n_neurons columns)",
        added_later=True,
    )

    # --- PI repertoire (MODEL §3, P) -------------------------------------------------------
    n_neurons: int = dataclasses.field(
        default=12, metadata={"tag": "P", "lo": 1, "meaning": "l, neurons per column"}
    )
    pi_weight_high: float = _f(1.0, "P", 0.0, 1.0, meaning="PI weights drawn U[0, this]")
    phi: float = _f(0.5, "P eq. 2", 0.0, lo_open=True, meaning="φ, PI width (System 0, 1)")
    theta: float = _f(0.63, "P eq. 3", 0.0, meaning="Θ, proud acceptance radius (System 0, 1)")
    acceptance: float = _f(0.26, "P eq. 4", 0.0, meaning="O, learning acceptance radius")
    pi_eta0: float = _f(0.7, "P eq. 4", **_RATE, meaning="η_j(0), PI learning rate")
    epsilon: float = _f(0.6, "P eq. 4", **_RATE, meaning="ε, PI learning-rate decay")
    eta_hat: float = _f(0.7, "P eq. 5", **_RATE, meaning="η̂, rate of u_j towards γ")
    gamma: float = _f(0.6, "P eq. 5", 0.0, meaning="γ, the value u_j learns towards")
    u0: float = _f(0.06, "P eq. 1", 0.0, meaning="u_j(0), initial activation potential")
    eta_m: float = _f(0.09, "P eq. 6", 0.0, meaning="η_m, monotony decay of u_j")
    tau: float = _f(0.1, "P eq. 6, 9", 0.0, meaning="τ, activity threshold for monotony")

    # --- CI repertoire (MODEL R13, R14) ------------------------------------------------------
    ci_weight_high: float = _f(1.0, "P", 0.0, 1.0, meaning="CI weights drawn U[0, this]")
    phi_c: float = _f(0.05, "R13", 0.0, lo_open=True, meaning="φ_C, CI width")
    ci_eta0: float = _f(0.9, "P, R14", **_RATE, meaning="η_j(0), CI learning rate")
    ci_m0: float = _f(5.0, "P, R14", 0.0, lo_open=True, meaning="m_j(0), CI use count")

    # --- RR repertoire (MODEL §4, P, R15, R16) ---------------------------------------------
    rr_weight_high: float = _f(0.07, "P", 0.0, meaning="RR weights drawn U[0, this]")
    alpha: float = _f(1.3, "P eq. 7", 0.0, lo_open=True, meaning="α, RR (and AR) slope")
    beta_init: float = _f(1.1, "P eq. 7", 0.0, meaning="β(0), RR threshold")
    beta0: float = _f(1.01, "P, R15", 0.0, meaning="β0, value β relaxes to")
    eta_beta: float = _f(0.002, "P, R15", **_RATE, meaning="η_β, β relaxation rate")
    beta1: float = _f(2.5, "P eq. 10", 0.0, meaning="β1, β after a monotony event")
    kappa: float = _f(0.001, "P eq. 8", 0.0, meaning="κ, activity threshold on y^RR")
    phi_e: float = _f(0.02, "P eq. 8", 0.0, meaning="φ_e, growth rate of e_k (paper: φ)")
    sigma: float = _f(0.0005, "P eq. 8", **_RATE, meaning="σ, decay rate of e_k")
    e0: float = _f(1.0, "P eq. 8", 0.0, meaning="e_k(0), initial degree of activity")
    e_min: float = _f(0.1, "P eq. 8", 0.0, meaning="lower bound of e_k")
    e_max: float = _f(5.0, "P eq. 8", 0.0, meaning="upper bound of e_k")
    eta: float = _f(0.65, "P eq. 9", 0.0, meaning="η, monotony decay of RR weights")
    eta_r: float = _f(0.8, "R16", 0.0, meaning="η_R, RR Hebbian rate")
    rr_weight_max: float = _f(5.0, "R16", 0.0, meaning="RR weights kept in [0, this]")

    # --- AR repertoire (MODEL R17) ---------------------------------------------------------
    ar_weight_high: float = _f(0.07, "R17", 0.0, meaning="AR weights drawn U[0, this]")
    beta_a: float = _f(0.2, "R17", 0.0, meaning="β_A, AR threshold")
    eta_prime: float = _f(0.8, "P, R17", 0.0, meaning="η', AR Hebbian rate")
    ar_weight_max: float = _f(5.0, "R17", 0.0, meaning="AR weights kept in [0, this]")

    # --- actuator and innate repertoires (MODEL R18, R19) -----------------------------------
    delta_max: float = _f(15.0, "P, R18", 0.0, lo_open=True, meaning="largest |δ|, degrees")
    actuator_width: float = _f(2.0, "R18", 0.0, lo_open=True, meaning="G's σ, degrees")
    actuator_threshold: float = _f(0.05, "R18", 0.0, meaning="min max h_a to turn")
    innate_delta: float = _f(15.0, "R19", 0.0, meaning="|δ| of the innate override, degrees")

    # --- monotony module (MODEL §6, P) -----------------------------------------------------
    lambda0: float = _f(2300.0, "P §6", 1.0, meaning="λ(0), quiet iterations to an event")
    lambda_growth: float = _f(1.2, "P §6", 1.0, meaning="λ ← λ · this after an event")
    lambda_max: float = _f(8000.0, "P §6", 1.0, meaning="upper bound of λ")

    # --- System 2 (MODEL §7, P eq. 11-12, R20) ---------------------------------------------
    phi_tilde: float = _f(0.007, "P eq. 11", 0.0, lo_open=True, meaning="φ̃, narrow φ")
    phi_hat: float = _f(0.4, "P eq. 11", 0.0, lo_open=True, meaning="φ̂, rest φ; φ(0)")
    alpha1: float = _f(0.9, "P eq. 11", **_RATE, meaning="α1, rate to φ̃ (ψ case)")
    alpha2: float = _f(0.03, "P eq. 11", **_RATE, meaning="α2, rate to φ̂ (ν case)")
    alpha3: float = _f(0.4, "P eq. 11", **_RATE, meaning="α3, rate to φ̂ (other case)")
    theta_tilde: float = _f(0.2, "P eq. 12", 0.0, meaning="Θ̃, narrow Θ")
    theta_hat: float = _f(0.63, "P eq. 12", 0.0, meaning="Θ̂, rest Θ; Θ(0)")
    beta_theta: float = _f(0.08, "P eq. 12", **_RATE, meaning="β_Θ, rate to Θ̂ (ν case)")
    y_a: float = _f(0.55, "P eq. 11", 0.0, meaning="ȳ_a, ψ counts outputs above")
    y_b: float = _f(0.93, "P eq. 11", 0.0, meaning="ȳ_b, ν counts outputs below")
    delta_t: int = dataclasses.field(
        default=10, metadata={"tag": "R20", "lo": 1, "meaning": "δ_T, iterations per adaptation"}
    )
    psi_bar: int = dataclasses.field(
        default=2, metadata={"tag": "R20", "lo": 0, "meaning": "ψ̄, ψ threshold (columns)"}
    )
    nu_bar: int = dataclasses.field(
        default=20, metadata={"tag": "R20", "lo": 0, "meaning": "ν̄, ν threshold (columns)"}
    )

    def __post_init__(self) -> None:
        for fld in dataclasses.fields(self):
            object.__setattr__(self, fld.name, _checked(fld, getattr(self, fld.name)))
        pairs = [
            ("e_min", "e_max"),
            ("lambda0", "lambda_max"),
            ("e_min", "e0"),
            ("e0", "e_max"),
        ]
        for low, high in pairs:
            if getattr(self, low) > getattr(self, high):
                raise ConfigError(
                    f"BrainConfig.{low} = {getattr(self, low)!r} exceeds "
                    f"BrainConfig.{high} = {getattr(self, high)!r}; bounds are reversed",
                    key=low,
                )
        if self.gamma > 1.0:
            # u_j <= γ keeps the PI output a product of two values in [0, 1].
            raise ConfigError(f"BrainConfig.gamma = {self.gamma!r}: must be <= 1", key="gamma")
        if not _WIDTH_MIN <= self.actuator_width <= _WIDTH_MAX:
            raise ConfigError(
                f"BrainConfig.actuator_width = {self.actuator_width!r}: must be in "
                f"[{_WIDTH_MIN:.3g}, {_WIDTH_MAX:.3g}] degrees, so that 2σ² neither underflows "
                "to 0 nor overflows",
                key="actuator_width",
            )

    def to_dict(self) -> dict[str, Any]:
        """Every field by name, as plain Python values (for summary.json)."""
        return dataclasses.asdict(self)

    def key_dict(self) -> dict[str, Any]:
        """:meth:`to_dict` without the fields added after run keys existed while they hold
        their defaults (metadata "added_later"): what a run's cache key covers (COMPAT 2)."""
        out = self.to_dict()
        for fld in dataclasses.fields(self):
            if fld.metadata.get("added_later") and out[fld.name] == fld.default:
                del out[fld.name]
        return out

    @classmethod
    def from_dict(cls, values: dict[str, Any], base: BrainConfig | None = None) -> BrainConfig:
        """Build a config from ``values`` (field name -> value) on top of ``base``.

        Unknown names raise :class:`ConfigError` naming them.
        """
        base = cls() if base is None else base
        return base.replace(**dict(values))

    def replace(self, **overrides: Any) -> BrainConfig:
        """A copy with ``overrides`` (field names) applied and validated."""
        known = {f.name for f in dataclasses.fields(self)}
        unknown = sorted(set(overrides) - known)
        if unknown:
            raise ConfigError(
                f"unknown BrainConfig field(s) {unknown}; known fields: {sorted(known)}",
                key=unknown[0],
            )
        return dataclasses.replace(self, **overrides)


def _checked(fld: dataclasses.Field, value: Any) -> Any:
    """``value`` converted to the field's type and checked against its bounds."""
    name = f"BrainConfig.{fld.name}"
    meta = fld.metadata
    if fld.type in ("bool", bool):
        if not isinstance(value, bool):
            raise ConfigError(f"{name} = {value!r}: must be true or false", key=fld.name)
        return value
    if "choices" in meta:
        if not isinstance(value, str) or value not in meta["choices"]:
            allowed = ", ".join(repr(c) for c in meta["choices"])
            raise ConfigError(f"{name} = {value!r}: must be one of {allowed}", key=fld.name)
        return value
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ConfigError(f"{name} = {value!r}: must be a number", key=fld.name)
    if fld.type in ("int", int):
        if isinstance(value, float):
            if not value.is_integer():
                raise ConfigError(f"{name} = {value!r}: must be an integer", key=fld.name)
            value = int(value)
    else:
        value = float(value)
        if not math.isfinite(value):
            raise ConfigError(f"{name} = {value!r}: must be finite", key=fld.name)
    lo, hi = meta.get("lo"), meta.get("hi")
    if lo is not None:
        if meta.get("lo_open") and not value > lo:
            raise ConfigError(f"{name} = {value!r}: must be > {lo}", key=fld.name)
        if value < lo:
            raise ConfigError(f"{name} = {value!r}: must be >= {lo}", key=fld.name)
    if hi is not None and value > hi:
        raise ConfigError(f"{name} = {value!r}: must be <= {hi}", key=fld.name)
    return value


_SYSTEM0_OFF = dict(
    proud_neurons=False,
    degree_of_activity=False,
    beta_dynamics=False,
    monotony=False,
    adaptive_phi_theta=False,
)

PRESETS: dict[str, BrainConfig] = {
    # The [7] baseline: plain winner-take-all PI, fixed β, no monotony (MODEL §8).
    "system0": BrainConfig(**_SYSTEM0_OFF),
    # Proud neurons, degree of activity, β dynamics, monotony module (MODEL §8).
    "system1": BrainConfig(adaptive_phi_theta=False),
    # System 1 plus adaptive φ and Θ (MODEL §8).
    "system2": BrainConfig(),
}

SYSTEMS = tuple(PRESETS)
"""The paper's systems by name, ("system0", "system1", "system2") (MODEL §8)."""


def preset(system: str, **overrides: Any) -> BrainConfig:
    """The preset ``system`` ('system0' | 'system1' | 'system2') with ``overrides`` (MODEL §8)."""
    if system not in PRESETS:
        raise ConfigError(
            f"unknown system {system!r}; known systems: {sorted(PRESETS)}", key="system"
        )
    return PRESETS[system].replace(**overrides)


def configs_per_run(
    config: BrainConfig | Sequence[BrainConfig], seeds: Sequence[int]
) -> tuple[list[BrainConfig], list]:
    """One BrainConfig per run (``config`` for all, or one each) and the runs' seeds, checked
    (ConfigError naming the key; MODEL R10)."""
    configs = None
    if not isinstance(config, BrainConfig):
        if isinstance(config, str | bytes) or not isinstance(config, Sequence):
            raise ConfigError(
                f"config must be a BrainConfig (or one per run), got {type(config).__name__}",
                key="config",
            )
        configs = list(config)
    seeds = seed_list(seeds)
    if not seeds:
        raise ConfigError("seeds: need at least one seed (one per run)", key="seeds")
    for i, s in enumerate(seeds):
        if isinstance(s, bool) or not isinstance(s, int | np.integer) or s < 0:
            raise ConfigError(f"seeds[{i}] = {s!r}: must be a non-negative integer", key="seeds")
    if configs is None:
        configs = [config] * len(seeds)
    elif len(configs) != len(seeds):
        raise ConfigError(
            f"config: {len(configs)} BrainConfigs for {len(seeds)} seeds; need one per run",
            key="config",
        )
    return configs, seeds


def seed_list(seeds: Sequence[int]) -> list:
    """``seeds`` as a list, or ConfigError when it is not a sequence of seeds (MODEL R10)."""
    if isinstance(seeds, str | bytes) or not isinstance(seeds, Iterable):
        raise ConfigError(
            f"seeds = {seeds!r}: must be a sequence of non-negative integers, one per run "
            f"(e.g. seeds=[{seeds!r}] for one run)",
            key="seeds",
        )
    return list(seeds)
