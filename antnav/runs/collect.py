"""Read a suite's saved results for the report, checking each run against the suite.

The first of the report's three steps (collect, compute, render): everything the report
and the claims use comes from here, and only from saved files (suite.json, each run's
summary.json, events.csv, trajectory.npz; docs/RUN_FOLDER.md lists what each must hold).
A run whose files are unreadable, incomplete (a summary.json without the keys every run's
has) or do not match suite.json is not used: it becomes a :class:`Skipped` entry naming the
file and the problem, which the report lists and ``antnav report`` prints (exit code 1). A
run folder without a summary.json is a run planned, not done yet. A suite.json that cannot
be read is a :class:`ReportError` (exit code 2).
"""

from __future__ import annotations

import json
import zipfile
import zlib
from dataclasses import dataclass, field, fields
from pathlib import Path

import numpy as np

from antnav.errors import AntnavError
from antnav.paper import infer_claims
from antnav.runs.endings import Cycle, Orbit
from antnav.runs.endings.cache import run_cycle, run_orbit
from antnav.runs.layout import FAILURES, SUITE_JSON, WORLD_JSON, run_dir_of, run_relpath
from antnav.runs.results import (
    ERROR,
    EVENTS,
    SUMMARY,
    SUMMARY_KEYS,
    TRAJECTORY,
    EventTable,
    is_done,
    read_events,
)
from antnav.runs.sessions import read_sessions
from antnav.world.vocabulary import COUNT_KEYS, COUNTS

#: suite.json keys the report reads.
SUITE_KEYS = ("name", "world_labels", "worlds", "systems", "runs", "iterations", "seeds")


class ReportError(AntnavError, ValueError):
    """The directory holds neither a suite's results nor a run's, or its suite.json is
    unreadable; the message names the file."""


@dataclass(frozen=True)
class RunFacts:
    """Where a run sits in its suite and what it counted: its world's label in the suite,
    system, index, seed, start pose, iterations and counts ({"collisions", "captures",
    "monotonies"}). A collected run (:class:`RunData`) and a run's record (the claims')
    both begin with these."""

    world: str
    system: str
    index: int
    seed: int
    start: int
    iterations: int
    counts: dict

    def facts(self) -> dict:
        """These fields by name, counts as ints (to begin another record of this run)."""
        facts = {f.name: getattr(self, f.name) for f in fields(RunFacts)}
        return facts | {"counts": {k: int(v) for k, v in self.counts.items()}}


@dataclass(frozen=True)
class RunData(RunFacts):
    """One finished run, checked against its suite (MODEL §10); its counts are
    summary.json's (equal to the events')."""

    events: EventTable
    path: Path
    summary: dict = field(repr=False, default_factory=dict)
    # verdicts already asked of this run (how it ends), by rule and options
    _endings: dict = field(repr=False, compare=False, default_factory=dict)
    # whether those verdicts are kept beside the run (endings.json); False: never written
    keep_endings: bool = field(default=True, repr=False, compare=False)

    def poses(self) -> np.ndarray:
        """The run's poses (iterations + 1, 3): x u, y u, heading rad (read on demand)."""
        return read_trajectory(self.path, self.iterations)

    def orbit(self) -> Orbit | None:
        """Whether the run ends in a collision orbit (antnav.runs.endings.orbits; None: too
        short to judge), computed once per run and kept beside it (endings.json)."""
        if "orbit" not in self._endings:
            self._endings["orbit"] = run_orbit(
                self.path, self.events, self.iterations, keep=self.keep_endings
            )
        return self._endings["orbit"]

    def cycle(self, **options) -> Cycle:
        """Whether the run ends in a cycle (antnav.runs.endings.cycles.find_cycle with
        ``options``), computed once per run and options and kept beside it."""
        key = ("cycle", *sorted(options.items()))
        if key not in self._endings:
            self._endings[key] = run_cycle(
                self.path, self.poses, self.events, keep=self.keep_endings, **options
            )
        return self._endings[key]


@dataclass(frozen=True)
class Skipped:
    """A run with results that the report does not use, and why."""

    relpath: str
    file: Path
    problem: str

    def __str__(self) -> str:
        return f"{self.file}: {self.problem}"


@dataclass
class SuiteData:
    """A suite's saved results: its suite.json, its finished runs, what is missing."""

    path: Path
    suite: dict
    runs: dict  # (world label, system) -> list[RunData], by run index
    worlds: dict  # world label -> world.json content ({} when missing)
    sessions: list
    claims: dict  # world label -> claim ids
    claims_inferred: bool  # True when suite.json names no claims (docs/CLAIMS.md)
    missing: list = field(default_factory=list)  # relpaths of planned runs without results
    skipped: list = field(default_factory=list)  # Skipped
    failed: dict = field(default_factory=dict)  # relpath -> its error (a run that failed)

    @property
    def name(self) -> str:
        return self.suite["name"]

    def of(self, world: str, system: str) -> list[RunData]:
        """The usable runs of one system in one world."""
        return self.runs.get((world, system), [])


def read_json(path: Path) -> dict:
    """A JSON object from ``path``; ReportError naming the file otherwise."""
    try:
        data = json.loads(Path(path).read_text())
    except (OSError, ValueError) as error:
        raise ReportError(f"{path}: cannot read: {error}") from None
    if not isinstance(data, dict):
        raise ReportError(f"{path}: expected a JSON object, got {type(data).__name__}")
    return data


def read_suite_json(out_dir: Path) -> dict:
    """suite.json of a suite's output directory, with the keys the report needs checked."""
    path = Path(out_dir) / SUITE_JSON
    suite = read_json(path)
    for key in SUITE_KEYS:
        if key not in suite:
            raise ReportError(f"{path}: {key}: missing")
    if not _is_int(suite["runs"]) or suite["runs"] < 1:
        raise ReportError(f"{path}: runs: expected a positive integer, got {suite['runs']!r}")
    if not _is_int(suite["iterations"]) or suite["iterations"] < 1:
        problem = f"expected a positive integer, got {suite['iterations']!r}"
        raise ReportError(f"{path}: iterations: {problem}")
    seeds = suite["seeds"]
    if not isinstance(seeds, list) or len(seeds) != suite["runs"] or not all(map(_is_int, seeds)):
        raise ReportError(f"{path}: seeds: expected {suite['runs']} integers, got {seeds!r}")
    for key in ("world_labels", "worlds", "systems"):
        if not isinstance(suite[key], list) or not all(isinstance(v, str) for v in suite[key]):
            raise ReportError(f"{path}: {key}: expected a list of strings, got {suite[key]!r}")
    if len(suite["worlds"]) != len(suite["world_labels"]):
        raise ReportError(f"{path}: worlds: does not match world_labels")
    return suite


def read_trajectory(run_dir: Path, iterations: int | None = None) -> np.ndarray:
    """trajectory.npz's poses, checked: shape (iterations + 1, 3), finite. ValueError
    naming the file when it is truncated, corrupt or of another shape."""
    path = Path(run_dir) / TRAJECTORY
    try:
        with np.load(path, allow_pickle=False) as data:
            poses = data["poses"]
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile, zlib.error) as error:
        problem = f"cannot read the poses ({type(error).__name__}: {error})"
        raise ValueError(f"{path}: {problem}") from None
    rows = iterations + 1 if iterations is not None else (poses.shape[0] if poses.ndim else 0)
    expected = (rows, 3)
    if poses.shape != expected:
        raise ValueError(f"{path}: poses have shape {poses.shape}, expected {expected}")
    if not np.all(np.isfinite(poses)):
        raise ValueError(f"{path}: poses are not all finite")
    return poses


def _is_int(value) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _expected(suite: dict, label: str, system: str, index: int) -> dict:
    """What summary.json of run ``index`` must say, from suite.json (MODEL R9, R10)."""
    world = suite["worlds"][suite["world_labels"].index(label)]
    expected = {
        "world": world,
        "system": system,
        "seed": suite["seeds"][index],
        "iterations": suite["iterations"],
    }
    if "drive" in suite:
        expected["drive"] = suite["drive"]
    if suite.get("starts"):
        expected["start"] = suite["starts"][index % len(suite["starts"])]
    if "overrides" in suite:
        expected["overrides"] = suite["overrides"].get(system, {})
    if "world_config" in suite:
        expected["world_config"] = suite["world_config"]
    return expected


def check_run(
    run_dir: Path, suite: dict, label: str, system: str, index: int, keep_endings: bool = True
) -> RunData:
    """Read one finished run and check it against suite.json; ValueError naming the file
    and the problem when it cannot be used. ``keep_endings``: as :func:`collect_suite`."""
    run_dir = Path(run_dir)
    summary = read_json(run_dir / SUMMARY)  # ReportError is a ValueError
    path = run_dir / SUMMARY
    for key, want in _expected(suite, label, system, index).items():
        if key not in summary:
            raise ValueError(f"{path}: {key}: missing")
        if summary[key] != want:
            raise ValueError(
                f"{path}: {key} is {summary[key]!r}, the suite's {SUITE_JSON} says {want!r} "
                "(a run of another suite?)"
            )
    events = _check_contents(run_dir, summary)
    return RunData(
        world=label,
        system=system,
        index=index,
        seed=summary["seed"],
        start=summary["start"],
        iterations=summary["iterations"],
        counts={key: summary[key] for key in COUNTS},
        events=events,
        path=run_dir,
        summary=summary,
        keep_endings=keep_endings,
    )


def check_run_contents(run_dir: Path) -> dict:
    """A finished run's files checked on their own, with no suite to match: its summary's
    start and counts whole numbers ≥ 0, its counts those of events.csv, its events within
    its iterations, its trajectory.npz readable and of its length. Returns the summary;
    ValueError naming the file and the problem otherwise."""
    run_dir = Path(run_dir)
    summary = read_json(run_dir / SUMMARY)  # ReportError is a ValueError
    if not _is_int(summary.get("iterations")) or summary["iterations"] < 1:
        problem = f"expected a positive integer, got {summary.get('iterations')!r}"
        raise ValueError(f"{run_dir / SUMMARY}: iterations: {problem}")
    _check_contents(run_dir, summary)
    return summary


def _check_contents(run_dir: Path, summary: dict) -> EventTable:
    path = run_dir / SUMMARY
    for key in ("start", *COUNTS):
        value = summary.get(key)
        if not _is_int(value) or value < 0:
            raise ValueError(f"{path}: {key}: expected a whole number >= 0, got {value!r}")
    events = read_events(run_dir / EVENTS)
    own = summary.get("counts") or {}  # a controller's own event kinds (issue 34)
    for kind in sorted(set(events.kind.tolist()) - set(COUNT_KEYS)):
        n = int(np.sum(events.of_kind(kind)))
        if kind not in own:
            raise ValueError(
                f"{run_dir / EVENTS}: bad event row: kind {kind!r} is neither the world's, the "
                f"brain's nor one of the run's own counts ({SUMMARY} counts)"
            )
        if own[kind] != n:
            raise ValueError(f"{path}: counts.{kind} is {own[kind]}, but {EVENTS} has {n}")
    for kind, key in COUNT_KEYS.items():
        n = int(np.sum(events.of_kind(kind)))
        if n != summary[key]:
            problem = f"{key} is {summary[key]}, but {EVENTS} has {n} {kind} events"
            raise ValueError(f"{path}: {problem}")
    last = summary["iterations"]
    if len(events) and (events.iteration.min() < 0 or events.iteration.max() > last):
        raise ValueError(f"{run_dir / EVENTS}: an event iteration is outside 0…{last}")
    read_trajectory(run_dir, summary["iterations"])
    return events


def unfinished_problem(run_dir: Path) -> str | None:
    """Why a run folder that holds a summary.json is not a finished run (``is_done``
    false), naming the file and what it lacks: an unreadable summary, the summary keys
    missing (``SUMMARY_KEYS``), a missing events.csv or trajectory.npz. None when the folder
    is done, or has no summary.json at all: a run planned but not finished (a writer puts
    summary.json last, so a killed one leaves none), which the suite computes again."""
    run_dir = Path(run_dir)
    path = run_dir / SUMMARY
    if not path.exists() and not path.is_symlink():
        return None
    try:
        summary = read_json(path)
    except ReportError as error:
        return str(error)
    missing = [key for key in SUMMARY_KEYS if key not in summary]
    if missing:
        return f"{path}: missing keys {', '.join(missing)} (every run's summary has them)"
    for name in (EVENTS, TRAJECTORY):
        if not (run_dir / name).is_file():
            return f"{run_dir / name}: missing (written before {SUMMARY})"
    return None


def _problem_file(run_dir: Path, message: str) -> Path:
    for name in (SUMMARY, EVENTS, TRAJECTORY):
        if str(run_dir / name) in message:
            return run_dir / name
    return run_dir


def read_failures(out_dir: Path) -> dict[str, str]:
    """The runs failures.txt lists (relpath -> error, the last session's), {} without it."""
    path = Path(out_dir) / FAILURES
    if not path.is_file():
        return {}
    failures: dict[str, str] = {}
    relpath = None
    for line in path.read_text(encoding="utf-8").splitlines():
        if line and not line.startswith(" "):
            relpath = line.strip()
            failures[relpath] = ""
        elif relpath is not None:
            text = line[4:] if line.startswith("    ") else line.strip()
            failures[relpath] = f"{failures[relpath]}\n{text}" if failures[relpath] else text
    return failures


def _failure(run_dir: Path, relpath: str, failures: dict[str, str]) -> str | None:
    """Why a run that is not done failed (failures.txt, else its error.txt), or None when
    it did not fail (it was never run)."""
    if relpath in failures:
        return failures[relpath]
    error = run_dir / ERROR
    return error.read_text(encoding="utf-8", errors="replace").strip() if error.is_file() else None


def collect_suite(out_dir: Path, keep_endings: bool = True) -> SuiteData:
    """Every run of a suite's output directory, checked (see the module docstring).
    ``keep_endings`` False: how each run ends is computed when asked but never written
    beside it (a reader that must leave the folder as it found it)."""
    out_dir = Path(out_dir)
    suite = read_suite_json(out_dir)
    if suite.get("claims") is None:
        claims, inferred = infer_claims(suite["world_labels"], suite["systems"]), True
    else:
        claims, inferred = {k: list(v) for k, v in suite["claims"].items()}, False
    data = SuiteData(
        path=out_dir,
        suite=suite,
        runs={},
        worlds={},
        sessions=read_sessions(out_dir),
        claims=claims,
        claims_inferred=inferred,
    )
    failures = read_failures(out_dir)
    for label in suite["world_labels"]:
        world_json = out_dir / label / WORLD_JSON
        data.worlds[label] = read_json(world_json) if world_json.is_file() else {}
        for system in suite["systems"]:
            runs = []
            for i in range(suite["runs"]):
                run_dir = run_dir_of(out_dir, label, system, i)
                relpath = run_relpath(label, system, i)
                if not is_done(run_dir):
                    error = _failure(run_dir, relpath, failures)
                    problem = None if error is not None else unfinished_problem(run_dir)
                    if error is not None:
                        data.failed[relpath] = error
                    elif problem is None:
                        data.missing.append(relpath)
                    else:  # results there, but not a run's: named, not taken for planned
                        data.skipped.append(
                            Skipped(relpath, _problem_file(run_dir, problem), problem)
                        )
                    continue
                try:
                    runs.append(check_run(run_dir, suite, label, system, i, keep_endings))
                except ValueError as error:
                    message = str(error)
                    data.skipped.append(Skipped(relpath, _problem_file(run_dir, message), message))
            data.runs[(label, system)] = runs
    return data


def pairs(runs_a: list[RunData], runs_b: list[RunData]) -> list[tuple[RunData, RunData]]:
    """Seed-matched pairs: runs of two systems with the same seed and start (MODEL R10), in
    seed order; runs without a partner are left out."""
    by_key = {(r.seed, r.start): r for r in runs_b}
    matched = [(a, by_key[(a.seed, a.start)]) for a in runs_a if (a.seed, a.start) in by_key]
    return sorted(matched, key=lambda pair: pair[0].seed)
