"""A run's endings computed once and kept beside it: ``endings.json`` in the run's folder.

Each verdict is stored with what it was computed from: the rule's version
(:data:`~antnav.runs.endings.orbits.ORBIT_RULE`, :data:`~antnav.runs.endings.cycles.
CYCLE_RULE`), the rule's options (a cycle's window and tolerances) and the SHA-256 of the
data files it read (events.csv; and trajectory.npz for a cycle). A verdict whose version,
options or data differ is stale and computed again, as is one that is absent or
unreadable; a folder that cannot be written (read only), or that the caller keeps
unwritten (``keep=False``: ``antnav report --out`` writes nothing into the folders it
reads), is computed every time and left as it is. The verdicts are the rules' own, read
back bit for bit (JSON floats round-trip).
"""

from __future__ import annotations

import contextlib
import dataclasses
import hashlib
import json
from collections.abc import Callable
from pathlib import Path

import numpy as np

from antnav.atomic import atomic_write_text
from antnav.runs.endings.cycles import CYCLE_RULE, Cycle, find_cycle
from antnav.runs.endings.orbits import ORBIT_RULE, Orbit, find_orbit
from antnav.runs.results import EVENTS, TRAJECTORY, EventTable

#: The file beside a run's summary that keeps its verdicts.
ENDINGS_JSON = "endings.json"


def _digest(run_dir: Path, names: tuple[str, ...]) -> str | None:
    """SHA-256 of the data files ``names`` of ``run_dir``, or None when one is missing."""
    digest = hashlib.sha256()
    for name in names:
        try:
            digest.update((Path(run_dir) / name).read_bytes())
        except OSError:
            return None
    return digest.hexdigest()


def _read(run_dir: Path) -> dict:
    try:
        stored = json.loads((Path(run_dir) / ENDINGS_JSON).read_text())
    except (OSError, ValueError):
        return {}
    return stored if isinstance(stored, dict) else {}


def _cached(run_dir: Path, entry: str, stamp: dict, compute: Callable[[], dict | None], keep: bool):
    """The verdict (as a dict, or None) stored under ``entry`` with this ``stamp``, else
    ``compute()``d and, when ``keep``, stored; no cache when a data file is missing
    (``stamp["data"]``)."""
    if stamp["data"] is None:
        return compute()
    stored = _read(run_dir)
    hit = stored.get(entry)
    if isinstance(hit, dict) and hit.get("stamp") == stamp:
        return hit.get("verdict")
    verdict = compute()
    if not keep:
        return verdict
    stored[entry] = {"stamp": stamp, "verdict": verdict}
    with contextlib.suppress(OSError):  # a folder we may not write: no cache, same verdict
        text = json.dumps(stored, indent=1, sort_keys=True) + "\n"
        atomic_write_text(Path(run_dir) / ENDINGS_JSON, text)
    return verdict


def run_orbit(
    run_dir: Path, events: EventTable, iterations: int, keep: bool = True
) -> Orbit | None:
    """:func:`~antnav.runs.endings.orbits.find_orbit` on the run of ``run_dir`` (its
    ``events``, ``iterations`` long), computed once and kept in its endings.json (``keep``
    False: read from it, never written)."""
    stamp = {"rule": ORBIT_RULE, "iterations": iterations, "data": _digest(run_dir, (EVENTS,))}

    def compute():
        verdict = find_orbit(events, iterations)
        return None if verdict is None else verdict.to_dict()

    found = _cached(run_dir, "orbit", stamp, compute, keep)
    return None if found is None else Orbit(**found)


def run_cycle(
    run_dir: Path,
    poses: Callable[[], np.ndarray],
    events: EventTable,
    *,
    keep: bool = True,
    **options,
) -> Cycle:
    """:func:`~antnav.runs.endings.cycles.find_cycle` on the run of ``run_dir`` with
    ``options`` (its window and tolerances), computed once per set of options and kept in
    its endings.json (``keep`` as for :func:`run_orbit`). poses: reads the run's poses,
    called only when not cached."""
    data = _digest(run_dir, (EVENTS, TRAJECTORY))
    stamp = {"rule": CYCLE_RULE, "options": dict(sorted(options.items())), "data": data}
    key = "cycle " + json.dumps(stamp["options"], sort_keys=True)

    def compute():
        return dataclasses.asdict(find_cycle(poses(), events, **options))

    return Cycle(**_cached(run_dir, key, stamp, compute, keep))
