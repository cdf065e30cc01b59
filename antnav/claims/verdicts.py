"""The rules that turn the report's numbers into a verdict on each of the paper's claims.

Fixed here, written in docs/CLAIMS.md; numbers in, one of :data:`VERDICTS` out (MODEL §10).

- A ratio between systems (C3, C4): "reproduced" when the paper's ratio lies in our 95% CI;
  else "direction only" when our ratio is on the paper's side of 1 and the seed-paired test
  gives p < :data:`ALPHA`; "reversed" when it is on the other side at p < ALPHA; else "not
  reproduced". No CI (fewer than two pairs, a zero mean): "not measured".
- A fraction of runs that should be most of them (C1, C2, C5 System 2) or few of them (C5
  System 1): "reproduced" when the whole 95% Wilson interval is on the paper's side of 1/2.
- A mean with a paper value (the table cells, C1's captures): "reproduced" when the paper's
  value lies in our 95% CI.
- Run length: a mean compared with the paper's count needs runs of the paper's length
  (:data:`~antnav.paper.PAPER_ITERATIONS`), a ratio at least
  :data:`~antnav.paper.MIN_RATIO_ITERATIONS` iterations; else "not measured"
  with the reason (:func:`run_length_problem`).
- A change the paper gives a direction for (C2: fewer collisions after the last monotony
  event than before; C5: System 2 levels off more often than System 1), when the fraction
  rule is not met: "direction only" / "reversed" at p < ALPHA as for ratios.
"""

from __future__ import annotations

import math

REPRODUCED = "reproduced"
DIRECTION_ONLY = "direction only"
NOT_REPRODUCED = "not reproduced"
REVERSED = "reversed"
NOT_MEASURED = "not measured"
VERDICTS = (REPRODUCED, DIRECTION_ONLY, NOT_REPRODUCED, REVERSED, NOT_MEASURED)

#: Significance level of "direction only" and "reversed".
ALPHA = 0.01
#: A fraction of runs is "most runs" when its whole interval is above this.
MAJORITY = 0.5


def _finite(*values) -> bool:
    return all(v is not None and math.isfinite(v) for v in values)


def direction(sign: float, paper_sign: float, p: float | None) -> str:
    """Direction rule: ``sign`` of our effect and ``paper_sign`` of the paper's (> 0, < 0),
    and the test's p-value. "direction only", "reversed" or "not reproduced"."""
    if not _finite(p) or p >= ALPHA or sign == 0 or paper_sign == 0:
        return NOT_REPRODUCED
    return DIRECTION_ONLY if (sign > 0) == (paper_sign > 0) else REVERSED


def ratio_verdict(
    ratio: float, ci_low: float, ci_high: float, p: float | None, paper_ratio: float
) -> str:
    """C3, C4: our ratio of means a / b with its CI and seed-paired p, against the paper's."""
    if not _finite(ratio, ci_low, ci_high, paper_ratio) or ratio <= 0 or paper_ratio <= 0:
        return NOT_MEASURED
    if ci_low <= paper_ratio <= ci_high:
        return REPRODUCED
    return direction(math.log(ratio), math.log(paper_ratio), p)


def fraction_verdict(n: int, ci_low: float, ci_high: float, most: bool = True) -> str:
    """A fraction of ``n`` runs with its Wilson interval: the paper says most runs (``most``)
    or few runs (``most=False``) do it."""
    if n == 0 or not _finite(ci_low, ci_high):
        return NOT_MEASURED
    if (ci_low > MAJORITY) if most else (ci_high < MAJORITY):
        return REPRODUCED
    return NOT_REPRODUCED


def fraction_or_direction(
    n: int, ci_low: float, ci_high: float, sign: float, paper_sign: float, p: float | None
) -> str:
    """The fraction rule, else the direction rule on a paired change (C2, C5)."""
    verdict = fraction_verdict(n, ci_low, ci_high)
    if verdict != NOT_REPRODUCED:
        return verdict
    return direction(sign, paper_sign, p)


SHORTER = "runs shorter than the paper's"
LONGER = "runs longer than the paper's"


def run_length_problem(iterations: int, paper: int, at_least: bool = False) -> str:
    """Why runs of ``iterations`` cannot be compared with the paper's runs of ``paper``
    iterations ("" when they can): they must be as long (``at_least``: at least as long)."""
    if iterations < paper:
        return f"{SHORTER}: {iterations} < {paper} iterations"
    if iterations > paper and not at_least:
        return f"{LONGER}: {iterations} > {paper} iterations"
    return ""


def contains_verdict(n: int, ci_low: float, ci_high: float, paper: float) -> str:
    """A mean with its CI against the paper's value (the table cells)."""
    if n < 2 or not _finite(ci_low, ci_high, paper):
        return NOT_MEASURED
    return REPRODUCED if ci_low <= paper <= ci_high else NOT_REPRODUCED
