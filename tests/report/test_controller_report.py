"""The report of a suite with the built-in braitenberg and a user's controller beside
System 2, one of whose runs failed mid-run (issue 34)."""

from __future__ import annotations

import pytest

from antnav.cli import main

# Fails the run of seed 6 (run 1) at its 11th step with a NaN δ; the other runs go on.
NANNY = """
import numpy as np

def make(batch, seeds):
    seeds = np.asarray(seeds)

    class Nanny:
        n = 0

        def step(self, observation):
            self.n += 1
            delta = np.full(batch, 2.0)
            if self.n > 10:
                delta[seeds == 6] = np.nan
            return delta

    return Nanny()
"""

SUITE = """
name = "mixed"
world = "empty"
systems = ["system2", "nanny", "braitenberg"]
runs = 3
iterations = 30
seed = 5

[controllers.nanny]
factory = "nanny.py:make"
"""


@pytest.fixture(scope="module")
def suite_out(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("mixed")
    (tmp / "nanny.py").write_text(NANNY)
    (tmp / "s.toml").write_text(SUITE)
    out = tmp / "out"
    code = main(["suite", str(tmp / "s.toml"), "--out", str(out), "--workers", "1"])
    assert code != 0  # a run failed
    return out


def test_the_tables_hold_every_system(suite_out):
    report = (suite_out / "report.md").read_text()
    assert "| system2 | 3 |" in report and "| braitenberg | 3 |" in report
    assert "| nanny | 2/3 |" in report  # two of its three runs have results
    for pair in ("system2 / nanny", "system2 / braitenberg", "nanny / braitenberg"):
        assert pair in report


@pytest.mark.slow
def test_the_failed_run_is_listed_as_failed_with_its_error(suite_out, capsys):
    report = (suite_out / "report.md").read_text()
    assert "Failed runs (1), errors in failures.txt:" in report
    (line,) = [s for s in report.splitlines() if s.startswith("- empty/nanny/run_001: ")]
    assert "seed 6" in line and "NaN or inf" in line
    assert "Missing runs" not in report  # failed is not "not run yet"
    capsys.readouterr()
    assert main(["report", str(suite_out)]) == 1
    err = capsys.readouterr().err
    assert "1 runs failed" in err and "empty/nanny/run_001" in err
