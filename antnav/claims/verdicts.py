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
from dataclasses import dataclass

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


# --- The verdict words of 2026-12-24 (docs/CLAIMS.md, "Verdict words"; issue 32) -------------
# Committed with the φ test's pre-registration (results/phi/RULE.md), before any run they judge.
# Each row kind has a paper value and a no-effect value; the 95% CI decides among three words.

EXCLUDED = "excluded"
INCONCLUSIVE = "inconclusive"
#: How much wider than the paper's count a count's CI may reach before it cannot tell the
#: paper's value from half or twice it (the no-effect analogue of a count cell).
COUNT_BAND = 2.0


@dataclass(frozen=True)
class Judgement:
    """A verdict word and, for "excluded", how far the paper's value lies from our CI."""

    verdict: str
    how_far: str = ""

    def __str__(self) -> str:
        return f"{self.verdict} ({self.how_far})" if self.how_far else self.verdict


def _fold_distance(paper: float, ci_low: float, ci_high: float) -> str:
    """A positive paper value outside a positive CI, said as a factor of the nearer bound."""
    if paper > ci_high:
        return f"{paper:.3g} is {paper / ci_high:.2g}× the upper bound {ci_high:.3g}"
    return f"the lower bound {ci_low:.3g} is {ci_low / paper:.2g}× {paper:.3g}"


def _side(ci_low: float, ci_high: float, pivot: float, paper: float) -> str:
    """ "same direction" / "reversed" when the whole CI is on one side of the no-effect value."""
    if ci_low > pivot or ci_high < pivot:
        return "same direction" if (ci_low > pivot) == (paper > pivot) else "reversed"
    return ""


def judge_ratio(ci_low: float, ci_high: float, paper_ratio: float) -> Judgement:
    """A ratio between systems or arms (C3, C4, the φ test's A / X rows): **reproduced** when
    the CI holds the paper's ratio and excludes 1 (no effect); **inconclusive** when it holds
    both; **excluded** when it misses the paper's ratio, with how far and, when the CI is on
    one side of 1, whether that is the paper's side ("same direction") or not ("reversed")."""
    if not _finite(ci_low, ci_high, paper_ratio) or ci_low <= 0 or paper_ratio <= 0:
        return Judgement(NOT_MEASURED)
    if ci_low <= paper_ratio <= ci_high:
        return Judgement(INCONCLUSIVE if ci_low <= 1.0 <= ci_high else REPRODUCED)
    far = _fold_distance(paper_ratio, ci_low, ci_high)
    side = _side(ci_low, ci_high, 1.0, paper_ratio)
    return Judgement(EXCLUDED, f"{far}; {side}" if side else far)


def judge_count(n: int, ci_low: float, ci_high: float, paper: float) -> Judgement:
    """A mean count against the paper's (the cells of Tables I and II, C1's captures):
    **reproduced** when the CI holds the paper's value and lies strictly inside half to twice
    it (:data:`COUNT_BAND`); **inconclusive** when it holds the paper's value but reaches
    half or twice it; **excluded** when it misses the paper's value, with how far."""
    if n < 2 or not _finite(ci_low, ci_high, paper) or paper <= 0:
        return Judgement(NOT_MEASURED)
    if ci_low <= paper <= ci_high:
        wide = ci_low <= paper / COUNT_BAND or ci_high >= paper * COUNT_BAND
        return Judgement(INCONCLUSIVE if wide else REPRODUCED)
    if ci_high <= 0:
        return Judgement(EXCLUDED, f"{paper:.3g} is above the upper bound {ci_high:.3g}")
    return Judgement(EXCLUDED, _fold_distance(paper, ci_low, ci_high))


def judge_fraction(n: int, ci_low: float, ci_high: float, most: bool = True) -> Judgement:
    """A fraction of runs the paper says is most (``most``) or few: **reproduced** when the
    whole Wilson interval is on the paper's side of 1/2, **excluded** when it is all on the
    other side (with the bound that misses), **inconclusive** when it holds 1/2."""
    if n == 0 or not _finite(ci_low, ci_high):
        return Judgement(NOT_MEASURED)
    if (ci_low > MAJORITY) if most else (ci_high < MAJORITY):
        return Judgement(REPRODUCED)
    if (ci_high < MAJORITY) if most else (ci_low > MAJORITY):
        bound = f"upper bound {ci_high:.3g} < 1/2" if most else f"lower bound {ci_low:.3g} > 1/2"
        return Judgement(EXCLUDED, bound)
    return Judgement(INCONCLUSIVE)


def judge_difference(ci_low: float, ci_high: float, paper_sign: float) -> Judgement:
    """A paired difference the paper gives a sign for (C5: System 2 − System 1 > 0):
    **reproduced** when the whole CI is on the paper's side of 0, **excluded** ("reversed")
    when it is all on the other side, **inconclusive** when it holds 0."""
    if not _finite(ci_low, ci_high) or paper_sign == 0:
        return Judgement(NOT_MEASURED)
    if (ci_low > 0) if paper_sign > 0 else (ci_high < 0):
        return Judgement(REPRODUCED)
    if (ci_high < 0) if paper_sign > 0 else (ci_low > 0):
        bound = (
            f"upper bound {ci_high:.3g} < 0" if paper_sign > 0 else f"lower bound {ci_low:.3g} > 0"
        )
        return Judgement(EXCLUDED, f"{bound}; reversed")
    return Judgement(INCONCLUSIVE)
