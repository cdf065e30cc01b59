"""What ``antnav demo`` shows, said beside its counts (issue 22, item 14).

The demo is one run of System 2 in the empty world at the reconstruction's defaults: the
setting of the paper's Table I (30 runs of 150 000 iterations). Its counts are printed
beside the table's System 2 means, with the command that runs the same seed at the values
calibrated against Table I (``tasks/table1_calibrated.toml``, calibration study 1).
"""

from __future__ import annotations

from antnav.paper import TABLE_I

#: The run length of Table I's runs (§VI.C).
PAPER_ITERATIONS = 150_000
#: The demo's system and the shipped suite holding its calibrated values.
SYSTEM = "system2"
CALIBRATED_SUITE = "table1_calibrated"


def demo_lines(summary: dict) -> list[str]:
    """Lines printed under the demo's counts: Table I's System 2 means (and the run length
    when it is not the paper's), what the values are, and the command for the calibrated
    values at the same seed and length."""
    paper = TABLE_I[SYSTEM]
    iterations = summary["iterations"]
    length = (
        []
        if iterations == PAPER_ITERATIONS
        else [f"  (this run: {iterations} iterations, the paper's: {PAPER_ITERATIONS})"]
    )
    return [
        f"  paper, Table I, System 2 (mean of 30 runs of {PAPER_ITERATIONS} iterations): "
        f"collisions {paper['collisions']}, captures {paper['captures']}, monotony events "
        f"{paper['monotonies']}",
        *length,
        "  These are the reconstruction's defaults (docs/MODEL.md). The values calibrated "
        "against Table I:",
        f"    antnav run --from {CALIBRATED_SUITE} --system {SYSTEM} --seed {summary['seed']} "
        f"--iterations {iterations}",
    ]
