"""claims.md and claims.csv: the paper's claims with our numbers and a verdict (MODEL §10).

The render step of the claims (docs/CLAIMS.md gives the rules behind the verdicts).
"""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path

from antnav.runs.claims import ClaimRow
from antnav.runs.collect import SuiteData
from antnav.runs.results import atomic_write_text
from antnav.runs.verdicts import VERDICTS

CLAIMS_MD = "claims.md"
CLAIMS_CSV = "claims.csv"
CSV_COLUMNS = (
    "claim",
    "suite",
    "world",
    "systems",
    "measure",
    "n",
    "statistic",
    "ci_low",
    "ci_high",
    "test",
    "p_value",
    "paper",
    "paper_value",
    "ratio_to_paper",
    "ratio_ci_low",
    "ratio_ci_high",
    "verdict",
    "note",
)


def _g(value: float | None, digits: int = 3) -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "–"
    if math.isinf(value):
        return "∞" if value > 0 else "−∞"
    return f"{value:.{digits}g}"


def _p(value: float | None) -> str:
    if value is None or math.isnan(value):
        return "–"
    return f"{value:.2g}" if value >= 1e-4 else f"{value:.1e}"


def _ci(low: float, high: float) -> str:
    if math.isnan(low) or math.isnan(high):
        return "–"
    return f"[{_g(low)}, {_g(high)}]"


def claims_markdown(rows: list[ClaimRow], suites: list[SuiteData]) -> str:
    """The claims table, then where each suite's claims came from and what was left out."""
    lines = [
        "# The paper's claims, computed\n",
        "Antonelo et al., IJCNN 2006. One row per claim, suite, world and measure; verdicts "
        "by the rules of docs/CLAIMS.md (95% intervals, significance at p < 0.01).\n",
    ]
    header = [
        "claim",
        "suite / world",
        "systems",
        "measure",
        "n",
        "ours [95% CI]",
        "test: p",
        "paper",
        "ours / paper [95% CI]",
        "verdict",
    ]
    lines += ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        ratio = (
            f"{_g(r.ratio_to_paper)} {_ci(r.ratio_low, r.ratio_high)}"
            if not math.isnan(r.ratio_to_paper)
            else "–"
        )
        test = f"{r.test}: {_p(r.p)}" if r.test else "–"
        cells = [
            r.claim,
            f"{r.suite} / {r.world}",
            r.systems,
            r.measure + (f" ({r.note})" if r.note else ""),
            str(r.n),
            f"{_g(r.statistic)} {_ci(r.ci_low, r.ci_high)}".replace("– –", "–"),
            test,
            r.paper,
            ratio,
            f"**{r.verdict}**" + (f" ({r.why_not})" if r.why_not else ""),
        ]
        lines.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    counts = {v: sum(r.verdict == v for r in rows) for v in VERDICTS}
    lines.append("\nVerdicts: " + ", ".join(f"{v} {n}" for v, n in counts.items() if n) + ".\n")
    lines.append("## Suites\n")
    for suite in suites:
        how = "inferred from its world and systems" if suite.claims_inferred else "its suite file"
        named = "; ".join(
            f"{world}: {', '.join(ids) if ids else 'none'}" for world, ids in suite.claims.items()
        )
        used = sum(len(v) for v in suite.runs.values())
        lines.append(
            f"- `{suite.name}` ({suite.path}): claims {named} ({how}); {used} runs used, "
            f"{len(suite.missing)} missing, {len(suite.skipped)} skipped."
        )
        for skipped in suite.skipped:
            lines.append(f"  - skipped {skipped.relpath}: {skipped}")
    return "\n".join(lines) + "\n"


def _csv_value(value) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return "" if math.isnan(value) else repr(value)
    return str(value)


def claims_csv(rows: list[ClaimRow]) -> str:
    """One line per row of :func:`claims_markdown`, full precision."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(CSV_COLUMNS)
    for r in rows:
        values = (
            r.claim,
            r.suite,
            r.world,
            r.systems,
            r.measure,
            r.n,
            r.statistic,
            r.ci_low,
            r.ci_high,
            r.test,
            r.p,
            r.paper,
            r.paper_value,
            r.ratio_to_paper,
            r.ratio_low,
            r.ratio_high,
            r.verdict,
            "; ".join(filter(None, (r.why_not, r.note))),
        )
        writer.writerow([_csv_value(v) for v in values])
    return buffer.getvalue()


def write_claims(rows: list[ClaimRow], suites: list[SuiteData], out_dir: Path) -> list[Path]:
    """Write claims.md and claims.csv into ``out_dir``; returns their paths."""
    out_dir = Path(out_dir)
    md, table = out_dir / CLAIMS_MD, out_dir / CLAIMS_CSV
    atomic_write_text(md, claims_markdown(rows, suites))
    atomic_write_text(table, claims_csv(rows))
    return [md, table]
