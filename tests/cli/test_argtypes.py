"""Shared argument types: whole numbers with a floor, bad values named."""

import argparse

import pytest

from antnav.cli.common import whole_number


def test_whole_number_accepts_the_floor_and_above():
    assert whole_number(1)("1") == 1
    assert whole_number(0)("0") == 0
    assert whole_number(1)("250") == 250


@pytest.mark.parametrize(
    ("minimum", "text", "shown"),
    [(1, "0", "0"), (0, "-3", "-3"), (1, "x", "'x'"), (1, "2.5", "'2.5'")],
)
def test_whole_number_names_the_bad_value(minimum, text, shown):
    with pytest.raises(argparse.ArgumentTypeError, match=f">= {minimum}, got {shown}"):
        whole_number(minimum)(text)
