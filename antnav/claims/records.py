"""Per-run records: everything the claims and the suite tables need of one run, once.

A :class:`RunRecord` holds a run's identity (world, system, index, seed, start, iterations),
its counts and the per-run quantities each claim reads: C1's and C1b's cycle verdicts
(:func:`antnav.runs.endings.cycles.find_cycle`, System 0's runs), C2's measures after the last
monotony event, C5's last collision, the orbit rule's verdict (:mod:`antnav.runs.endings.orbits`),
and the levelling-off counts of the report. It is extracted from a collected run
(:func:`run_record`, reading its events and, for System 0, its poses) or read back from a
row of runs.csv (:func:`record_from_row`); :func:`record_row` writes that row, so a
record survives the round trip exactly (floats as repr).

A :class:`SuiteRecords` is a suite's records with the suite.json keys the claims and the
tables use (:data:`META_KEYS`). Every claims row (:mod:`antnav.claims.measure`), table.csv
row and comparisons.csv row (:mod:`antnav.report.compute`) is computed from these, so the
same rows come from run folders and from a folder holding runs.csv and suite_meta.json
(:func:`read_runs_folder`).
"""

from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy import stats

from antnav.errors import AntnavError
from antnav.paper import LEVEL_OFF_ITERATION, infer_claims
from antnav.runs.collect import RunData, RunFacts, SuiteData
from antnav.runs.endings import LONG_CYCLE, Cycle, Orbit
from antnav.world.vocabulary import COUNTS

__all__ = [
    "META_KEYS",
    "RECORD_COLUMNS",
    "RUNS_CSV",
    "SUITE_META",
    "AfterMonotony",
    "RunRecord",
    "SuiteRecords",
    "as_records",
    "read_runs_folder",
    "record_from_row",
    "record_row",
    "run_orbit",
    "run_record",
    "suite_meta",
]

RUNS_CSV = "runs.csv"
SUITE_META = "suite_meta.json"
#: suite.json keys the claims and the suite tables read, kept in suite_meta.json beside
#: runs.csv; ``claims`` is None when the suite file names none (then inferred, as
#: antnav.runs.collect does), ``reference`` holds the paper's values of table.csv.
META_KEYS = ("name", "world_labels", "systems", "runs", "iterations", "claims", "reference")
#: Systems whose runs get C1's and C1b's cycle verdicts (the claim is about System 0; the
#: poses are read only for them).
CYCLE_SYSTEMS = ("system0",)
#: C2: cumulative captures after the last monotony event "grow linearly" when there are at
#: least MIN_CAPTURES of them and a least-squares line fits them with R² ≥ MIN_R2.
MIN_CAPTURES = 5
MIN_R2 = 0.95


class RunsFolderError(AntnavError, ValueError):
    """runs.csv or suite_meta.json cannot be read; the message names the file, the row and
    the column."""


@dataclass(frozen=True)
class CycleVerdict:
    """find_cycle's verdict, as a record keeps it: cyclic, its reason, its period
    (iterations; None when not cyclic)."""

    cyclic: bool
    reason: str
    period: int | None


@dataclass(frozen=True)
class AfterMonotony:
    """A run after its last monotony event (C2): the event's iteration m, collisions after
    it, collision rates before and after (per 1000 iterations), captures after it and the R²
    of a straight line through their cumulative count (nan when they do not vary)."""

    last: int
    collisions_after: int
    rate_before: float
    rate_after: float
    captures_after: int
    r2: float

    @property
    def linear(self) -> bool:
        return self.captures_after >= MIN_CAPTURES and self.r2 >= MIN_R2


@dataclass(frozen=True)
class RunRecord(RunFacts):
    """One run's per-run quantities (module docstring), after its place and counts
    (:class:`~antnav.runs.collect.RunFacts`).

    cycle, long_cycle: C1's and C1b's verdicts (None for a system not in CYCLE_SYSTEMS).
    last_monotony: iteration of the last monotony event (None: none); collisions_after,
        captures_after: collisions and captures after it; r2: of its cumulative captures.
    last_collision: iteration of the last collision (None: none), for C5's levelling off.
    collisions_last_third: collisions at iterations ≥ 2N/3 (the report's levelling off).
    orbit: the orbit rule's verdict (None: too short to judge); orbit_onset, orbit_period
        (iterations), orbit_collisions: of the orbit, when there is one.
    """

    cycle: CycleVerdict | None = None
    long_cycle: CycleVerdict | None = None
    last_monotony: int | None = None
    collisions_after: int | None = None
    captures_after: int | None = None
    r2: float = math.nan
    last_collision: int | None = None
    collisions_last_third: int = 0
    orbit: bool | None = None
    orbit_onset: int | None = None
    orbit_period: float | None = None
    orbit_collisions: int | None = None

    def after_monotony(self, min_tail: int) -> AfterMonotony | None:
        """C2's measures; None when the run has no monotony event or fewer than
        ``min_tail`` iterations follow its last one."""
        last, n = self.last_monotony, self.iterations
        if last is None or n - last < min_tail:
            return None
        after = self.collisions_after
        before = self.counts["collisions"] - after
        return AfterMonotony(
            last=last,
            collisions_after=after,
            rate_before=1000 * float(before) / max(last, 1),
            rate_after=1000 * after / (n - last),
            captures_after=self.captures_after,
            r2=self.r2,
        )

    def levels_off(self, after: int = LEVEL_OFF_ITERATION) -> bool:
        """C5: no collision after iteration ``after``."""
        return self.last_collision is None or self.last_collision <= after

    @property
    def collisions_after_last_monotony(self) -> float:
        """The report's levelling off: collisions after the last monotony event (nan: none)."""
        return math.nan if self.last_monotony is None else float(self.collisions_after)


# Extraction from a collected run -------------------------------------------------------------


def run_orbit(run: RunData) -> Orbit | None:
    """The orbit rule on a collected run (None: too short to judge): :meth:`RunData.orbit`,
    computed once per run and kept beside it (antnav.runs.endings)."""
    return run.orbit()


def _cycle(found: Cycle) -> CycleVerdict:
    return CycleVerdict(bool(found.cyclic), found.reason, found.period)


def _after_last_monotony(events, n: int, last: int) -> tuple[int, int, float]:
    """Collisions and captures after iteration ``last`` and the R² of a straight line
    through the cumulative captures over iterations last … n (nan when they do not vary)."""
    collisions = events.iteration[events.of_kind("collision")]
    captures = np.sort(events.iteration[events.of_kind("capture")])
    t = np.arange(last, n + 1)
    cumulative = np.searchsorted(captures, t, side="right") - np.searchsorted(
        captures, last, side="right"
    )
    r2 = math.nan
    if np.ptp(cumulative) > 0:
        r2 = float(stats.linregress(t, cumulative).rvalue ** 2)
    return int(np.sum(collisions > last)), int(cumulative[-1]), r2


def collisions_last_third(events, iterations: int) -> int:
    """Collisions at iterations ≥ 2N/3 of a run of N iterations (the report's levelling off)."""
    collisions = events.iteration[events.of_kind("collision")]
    return int(np.sum(collisions >= 2 * iterations / 3))


def after_monotony_of(run: RunData, min_tail: int) -> AfterMonotony | None:
    """C2's measures of one collected run, as its record gives them, without the rest of
    the record (no poses, no orbit rule)."""
    events = run.events
    monotony = events.iteration[events.of_kind("monotony")]
    if len(monotony) == 0:
        return None
    last = int(monotony.max())
    after, captures, r2 = _after_last_monotony(events, run.iterations, last)
    partial = RunRecord(
        **run.facts(),
        last_monotony=last,
        collisions_after=after,
        captures_after=captures,
        r2=r2,
    )
    return partial.after_monotony(min_tail)


def run_record(run: RunData) -> RunRecord:
    """The record of a collected run (reads its poses for System 0's cycle verdicts)."""
    events, n = run.events, run.iterations
    cycle = long_cycle = None
    if run.system in CYCLE_SYSTEMS:
        cycle, long_cycle = _cycle(run.cycle()), _cycle(run.cycle(**LONG_CYCLE))
    monotony = events.iteration[events.of_kind("monotony")]
    collisions = events.iteration[events.of_kind("collision")]
    last = int(monotony.max()) if len(monotony) else None
    after = captures = None
    r2 = math.nan
    if last is not None:
        after, captures, r2 = _after_last_monotony(events, n, last)
    orbit = run_orbit(run)
    ended = orbit is not None and orbit.orbit
    return RunRecord(
        **run.facts(),
        cycle=cycle,
        long_cycle=long_cycle,
        last_monotony=last,
        collisions_after=after,
        captures_after=captures,
        r2=r2,
        last_collision=int(collisions.max()) if len(collisions) else None,
        collisions_last_third=collisions_last_third(events, n),
        orbit=None if orbit is None else bool(orbit.orbit),
        orbit_onset=orbit.onset if ended else None,
        orbit_period=orbit.period if ended else None,
        orbit_collisions=orbit.collisions if ended else None,
    )


# A suite's records ----------------------------------------------------------------------------


@dataclass
class SuiteRecords:
    """A suite's records and the suite.json keys the claims and the tables use.

    suite: those keys (:data:`META_KEYS`, ``claims`` None when inferred); runs: (world
    label, system) -> records by run index; missing: relpaths of planned runs without
    results; skipped: (relpath, problem) of runs whose files were unusable.
    """

    path: Path
    suite: dict
    runs: dict
    claims: dict
    claims_inferred: bool
    missing: list = field(default_factory=list)
    skipped: list = field(default_factory=list)

    @property
    def name(self) -> str:
        return self.suite["name"]

    def of(self, world: str, system: str) -> list[RunRecord]:
        """The records of one system in one world."""
        return self.runs.get((world, system), [])


def suite_meta(suite: dict, missing=(), skipped=()) -> dict:
    """suite_meta.json's content: the suite.json keys of :data:`META_KEYS`, the missing
    runs' relpaths and the skipped runs' (relpath, problem)."""
    meta = {key: suite.get(key) for key in META_KEYS}
    meta["reference"] = meta["reference"] or {}
    meta["missing"] = list(missing)
    meta["skipped"] = [list(s) for s in skipped]
    return meta


# id(SuiteData) -> (SuiteData, SuiteRecords): a suite's records are extracted once
_SUITES: dict[int, tuple] = {}


def as_records(suite: SuiteData | SuiteRecords) -> SuiteRecords:
    """A suite's records: the given SuiteRecords, or those of a collected suite (extracted
    once per SuiteData object)."""
    if isinstance(suite, SuiteRecords):
        return suite
    hit = _SUITES.get(id(suite))
    if hit is not None and hit[0] is suite:
        return hit[1]
    meta = suite_meta(suite.suite, suite.missing, [(s.relpath, str(s)) for s in suite.skipped])
    records = SuiteRecords(
        path=suite.path,
        suite=meta,
        runs={key: [run_record(r) for r in runs] for key, runs in suite.runs.items()},
        claims=suite.claims,
        claims_inferred=suite.claims_inferred,
        missing=meta["missing"],
        skipped=meta["skipped"],
    )
    if len(_SUITES) >= 64:
        _SUITES.clear()
    _SUITES[id(suite)] = (suite, records)
    return records


# runs.csv ------------------------------------------------------------------------------------

#: runs.csv's record columns, in order (antnav.report.runs_table adds the regions and the
#: brain state after them). Empty cells: None (no such event, not judged, not a System 0
#: run). levels_off is C5's flag at 80 000 iterations, written for readers; the claims read
#: last_collision (any threshold).
RECORD_COLUMNS = (
    "world",
    "system",
    "run",
    "seed",
    "start",
    "iterations",
    *COUNTS,
    "orbit",
    "orbit_onset",
    "orbit_period",
    "orbit_collisions",
    "cycle",
    "cycle_reason",
    "cycle_period",
    "long_cycle",
    "long_cycle_reason",
    "long_cycle_period",
    "last_monotony",
    "collisions_after_last_monotony",
    "captures_after_last_monotony",
    "r2_after_last_monotony",
    "last_collision",
    "levels_off",
    "collisions_last_third",
)


def _flag(value: bool | None):
    return "" if value is None else int(value)


def record_row(r: RunRecord) -> dict:
    """The runs.csv row of a record (column -> value; None for an empty cell)."""
    row = {
        "world": r.world,
        "system": r.system,
        "run": r.index,
        "seed": r.seed,
        "start": r.start,
        "iterations": r.iterations,
        **{k: r.counts[k] for k in COUNTS},
        "orbit": _flag(r.orbit),
        "orbit_onset": r.orbit_onset,
        "orbit_period": r.orbit_period,
        "orbit_collisions": r.orbit_collisions,
    }
    for name, cycle in (("cycle", r.cycle), ("long_cycle", r.long_cycle)):
        row[name] = "" if cycle is None else int(cycle.cyclic)
        row[f"{name}_reason"] = None if cycle is None else cycle.reason
        row[f"{name}_period"] = None if cycle is None else cycle.period
    row.update(
        {
            "last_monotony": r.last_monotony,
            "collisions_after_last_monotony": r.collisions_after,
            "captures_after_last_monotony": r.captures_after,
            "r2_after_last_monotony": r.r2,
            "last_collision": r.last_collision,
            "levels_off": int(r.levels_off()),
            "collisions_last_third": r.collisions_last_third,
        }
    )
    return row


def _reader(row: dict, where: str):
    def value(column: str, kind, empty=None):
        if column not in row or row[column] is None:
            raise RunsFolderError(f"{where}: {column}: missing")
        text = row[column]
        if text == "":
            return empty
        try:
            if kind is bool:
                if text not in ("0", "1"):
                    raise ValueError(text)
                return text == "1"
            return kind(text)
        except ValueError:
            raise RunsFolderError(
                f"{where}: {column}: expected {kind.__name__}, got {text!r}"
            ) from None

    return value


def _cycle_of(value, name: str) -> CycleVerdict | None:
    cyclic = value(name, bool)
    if cyclic is None:
        return None
    return CycleVerdict(cyclic, value(f"{name}_reason", str, ""), value(f"{name}_period", int))


def record_from_row(row: dict, where: str = RUNS_CSV) -> RunRecord:
    """The record of a runs.csv row (its text cells); RunsFolderError naming ``where``
    (file and line) and the column when a cell is missing or malformed."""
    value = _reader(row, where)
    return RunRecord(
        world=value("world", str, ""),
        system=value("system", str, ""),
        index=value("run", int),
        seed=value("seed", int),
        start=value("start", int),
        iterations=value("iterations", int),
        counts={k: value(k, int) for k in COUNTS},
        cycle=_cycle_of(value, "cycle"),
        long_cycle=_cycle_of(value, "long_cycle"),
        last_monotony=value("last_monotony", int),
        collisions_after=value("collisions_after_last_monotony", int),
        captures_after=value("captures_after_last_monotony", int),
        r2=value("r2_after_last_monotony", float, math.nan),
        last_collision=value("last_collision", int),
        collisions_last_third=value("collisions_last_third", int),
        orbit=value("orbit", bool),
        orbit_onset=value("orbit_onset", int),
        orbit_period=value("orbit_period", float),
        orbit_collisions=value("orbit_collisions", int),
    )


def read_runs_folder(folder: Path) -> SuiteRecords:
    """A suite's records from ``folder``/runs.csv and ``folder``/suite_meta.json (the
    files :func:`antnav.report.runs_table.write_runs_folder` writes); RunsFolderError
    naming the file when one is missing or malformed."""
    folder = Path(folder)
    meta_path, runs_path = folder / SUITE_META, folder / RUNS_CSV
    try:
        meta = json.loads(meta_path.read_text())
    except (OSError, ValueError) as error:
        raise RunsFolderError(f"{meta_path}: cannot read: {error}") from None
    if not isinstance(meta, dict):
        raise RunsFolderError(f"{meta_path}: expected a JSON object")
    for key in (*META_KEYS, "missing", "skipped"):
        if key not in meta:
            raise RunsFolderError(f"{meta_path}: {key}: missing")
    try:
        text = runs_path.read_text()
    except OSError as error:
        raise RunsFolderError(f"{runs_path}: cannot read: {error}") from None
    runs: dict = {
        (label, system): [] for label in meta["world_labels"] for system in meta["systems"]
    }
    for line, row in enumerate(csv.DictReader(text.splitlines()), start=2):
        record = record_from_row(row, f"{runs_path}, line {line}")
        key = (record.world, record.system)
        if key not in runs:
            raise RunsFolderError(
                f"{runs_path}, line {line}: world {record.world!r}, system {record.system!r} "
                f"is not one of {meta_path.name}'s world_labels × systems"
            )
        runs[key].append(record)
    if meta["claims"] is None:
        claims, inferred = infer_claims(meta["world_labels"], meta["systems"]), True
    else:
        claims, inferred = {k: list(v) for k, v in meta["claims"].items()}, False
    return SuiteRecords(
        path=folder,
        suite=meta,
        runs=runs,
        claims=claims,
        claims_inferred=inferred,
        missing=list(meta["missing"]),
        skipped=[tuple(s) for s in meta["skipped"]],
    )
