"""BrainConfig: the paper's defaults, validation naming the field, presets (MODEL §8)."""

from __future__ import annotations

import dataclasses

import pytest

from antnav.brain import PRESETS, BrainConfig, ConfigError, preset


def test_defaults_are_the_papers_values():
    c = BrainConfig()
    # MODEL §8, "Paper values (P)", copied by hand.
    assert (c.n_neurons, c.kappa, c.phi_e, c.sigma, c.eta_beta) == (12, 0.001, 0.02, 0.0005, 0.002)
    assert (c.beta0, c.alpha, c.beta1, c.e0, c.e_min, c.e_max) == (1.01, 1.3, 2.5, 1.0, 0.1, 5.0)
    assert (c.beta_init, c.eta, c.theta, c.acceptance, c.eta_hat) == (1.1, 0.65, 0.63, 0.26, 0.7)
    assert (c.phi, c.eta_m, c.tau, c.epsilon, c.gamma, c.pi_eta0, c.u0) == (
        0.5, 0.09, 0.1, 0.6, 0.6, 0.7, 0.06,
    )  # fmt: skip
    assert (c.ci_eta0, c.ci_m0, c.eta_prime, c.lambda0, c.lambda_max) == (0.9, 5, 0.8, 2300, 8000)
    assert (c.phi_tilde, c.phi_hat, c.alpha1, c.alpha2, c.alpha3) == (0.007, 0.4, 0.9, 0.03, 0.4)
    assert (c.theta_tilde, c.theta_hat, c.beta_theta, c.y_a, c.y_b) == (0.2, 0.63, 0.08, 0.55, 0.93)
    assert (c.rr_weight_high, c.pi_weight_high, c.ci_weight_high) == (0.07, 1.0, 1.0)
    # Reconstructions (R13-R20).
    assert (c.phi_c, c.eta_r, c.rr_weight_max, c.beta_a, c.ar_weight_max) == (0.05, 0.8, 5, 0.2, 5)
    assert (c.delta_t, c.psi_bar, c.nu_bar, c.actuator_width, c.actuator_threshold) == (
        10, 2, 20, 2.0, 0.05,
    )  # fmt: skip
    assert c.proud_from_learning_only and not c.adaptation_compares_match
    # Other readings (MODEL §11): every default is the reading of §2-8.
    assert (c.second_layer_wiring, c.monotony_quiet, c.adaptation_cases) == (
        "own", "no_onset", "otherwise",
    )  # fmt: skip
    assert c.proud_literal_complete is False


def test_every_field_carries_its_model_tag():
    for f in dataclasses.fields(BrainConfig):
        assert f.metadata.get("tag"), f.name
        assert f.metadata.get("meaning"), f.name


@pytest.mark.parametrize(
    ("field", "value", "words"),
    [
        ("eta_r", -0.1, ">= 0"),
        ("sigma", -1e-9, ">= 0"),
        ("n_neurons", 0, ">= 1"),
        ("theta", -0.01, ">= 0"),
        ("phi", 0.0, "> 0"),
        ("epsilon", 1.5, "<= 1"),
        ("delta_t", 2.5, "integer"),
        ("monotony", 1, "true or false"),
        ("alpha", "fast", "number"),
        ("beta0", float("nan"), "finite"),
        ("second_layer_wiring", "crossed", "one of 'own', 'both'"),
        ("monotony_quiet", "never", "one of 'no_onset', 'no_contact'"),
        ("adaptation_cases", "strict", "one of 'otherwise', 'as_written'"),
        ("adaptation_cases", True, "one of"),
        ("second_layer_wiring", 1, "one of"),
        ("proud_literal_complete", "yes", "true or false"),
    ],
)
def test_bad_values_raise_naming_the_field(field, value, words):
    with pytest.raises(ConfigError, match=rf"BrainConfig\.{field} = .*{words}"):
        BrainConfig(**{field: value})


def test_reversed_bounds_raise_naming_both_fields():
    with pytest.raises(ConfigError, match=r"lambda0 = 9000.0 exceeds BrainConfig\.lambda_max"):
        BrainConfig(lambda0=9000)
    with pytest.raises(ConfigError, match=r"e_min = 6.0 exceeds BrainConfig\.e_max"):
        BrainConfig(e_min=6.0)


def test_unknown_field_is_named():
    with pytest.raises(ConfigError, match=r"unknown BrainConfig field\(s\) \['thetta'\]"):
        BrainConfig().replace(thetta=0.5)
    with pytest.raises(ConfigError, match="unknown system 'system3'"):
        preset("system3")


def test_round_trip_through_a_plain_dict():
    c = preset("system1", theta=0.5, lambda0=2000)
    d = c.to_dict()
    assert d["theta"] == 0.5 and d["adaptive_phi_theta"] is False
    assert BrainConfig.from_dict(d) == c
    # Integers (as TOML gives them) become floats for float fields.
    assert BrainConfig.from_dict({"lambda0": 2000}).lambda0 == 2000.0
    assert isinstance(BrainConfig.from_dict({"lambda0": 2000}).lambda0, float)


def test_presets_switch_exactly_the_additions_of_section_8():
    s0, s1, s2 = PRESETS["system0"], PRESETS["system1"], PRESETS["system2"]
    additions = ("proud_neurons", "degree_of_activity", "beta_dynamics", "monotony")
    assert not any(getattr(s0, a) for a in additions) and not s0.adaptive_phi_theta
    assert all(getattr(s1, a) for a in additions) and not s1.adaptive_phi_theta
    diff = {k for k, v in s2.to_dict().items() if s1.to_dict()[k] != v}
    assert diff == {"adaptive_phi_theta"}
    with pytest.raises(dataclasses.FrozenInstanceError):
        s2.theta = 0.1


def test_reading_switches_carry_their_model_tags_and_choices():
    fields = {f.name: f for f in dataclasses.fields(BrainConfig)}
    tags = {
        "second_layer_wiring": "R21",
        "monotony_quiet": "R22",
        "proud_literal_complete": "R23",
        "adaptation_cases": "R24",
    }
    for name, tag in tags.items():
        assert fields[name].metadata["tag"] == tag
    assert fields["monotony_quiet"].metadata["choices"] == ("no_onset", "no_contact")
    assert fields["adaptation_cases"].metadata["choices"] == ("otherwise", "as_written")
    c = preset("system1", second_layer_wiring="both", monotony_quiet="no_contact")
    assert BrainConfig.from_dict(c.to_dict()) == c  # strings survive summary.json
