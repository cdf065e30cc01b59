"""The rules from numbers to verdicts (docs/CLAIMS.md), every branch."""

from __future__ import annotations

import math

from antnav.claims.verdicts import (
    DIRECTION_ONLY,
    NOT_MEASURED,
    NOT_REPRODUCED,
    REPRODUCED,
    REVERSED,
    contains_verdict,
    fraction_or_direction,
    fraction_verdict,
    ratio_verdict,
)

NAN = math.nan


def test_ratio_verdicts():
    paper = 72 / 84  # 0.857: System 1 collides less than System 2
    assert ratio_verdict(0.8, 0.7, 0.9, 0.5, paper) == REPRODUCED  # in the CI, whatever p
    assert ratio_verdict(0.5, 0.4, 0.6, 0.001, paper) == DIRECTION_ONLY  # below 1, p < 0.01
    assert ratio_verdict(0.5, 0.4, 0.6, 0.02, paper) == NOT_REPRODUCED  # p not small enough
    assert ratio_verdict(1.8, 1.5, 2.1, 0.001, paper) == REVERSED  # above 1, p < 0.01
    assert ratio_verdict(1.8, 1.5, 2.1, NAN, paper) == NOT_REPRODUCED
    assert ratio_verdict(0.5, NAN, NAN, 0.001, paper) == NOT_MEASURED
    assert ratio_verdict(math.inf, NAN, NAN, 0.001, paper) == NOT_MEASURED
    # Table II's 445 / 71: System 1 collides more
    assert ratio_verdict(0.56, 0.4, 0.7, 1e-4, 445 / 71) == REVERSED
    assert ratio_verdict(3.0, 2.5, 3.5, 1e-4, 445 / 71) == DIRECTION_ONLY
    assert ratio_verdict(1.0, 1.0, 1.0, 0.001, paper) == NOT_REPRODUCED  # no direction


def test_fraction_verdicts():
    # most runs: the whole interval above 1/2
    assert fraction_verdict(10, 0.6, 0.95) == REPRODUCED
    assert fraction_verdict(10, 0.45, 0.95) == NOT_REPRODUCED
    assert fraction_verdict(0, NAN, NAN) == NOT_MEASURED
    # few runs: the whole interval below 1/2
    assert fraction_verdict(10, 0.0, 0.3, most=False) == REPRODUCED
    assert fraction_verdict(10, 0.1, 0.55, most=False) == NOT_REPRODUCED


def test_fraction_or_direction():
    # the paper's direction is a decrease (sign -1)
    assert fraction_or_direction(10, 0.6, 0.9, +1.0, -1.0, 0.5) == REPRODUCED
    assert fraction_or_direction(10, 0.0, 0.3, -2.0, -1.0, 0.001) == DIRECTION_ONLY
    assert fraction_or_direction(10, 0.0, 0.3, +2.0, -1.0, 0.001) == REVERSED
    assert fraction_or_direction(10, 0.0, 0.3, -2.0, -1.0, 0.2) == NOT_REPRODUCED
    assert fraction_or_direction(0, NAN, NAN, NAN, -1.0, NAN) == NOT_MEASURED


def test_contains_verdict():
    assert contains_verdict(30, 60.0, 80.0, 72) == REPRODUCED
    assert contains_verdict(30, 80.0, 90.0, 72) == NOT_REPRODUCED
    assert contains_verdict(1, NAN, NAN, 72) == NOT_MEASURED
