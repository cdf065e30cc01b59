"""The paper's claims that the report computes, and the paper's values (MODEL §10).

One place for the claim identifiers (C1–C5), what each says, which systems and world it
needs, and the numbers the paper gives. Suite files name their claims with these ids
(``claims = ["C3", "C2"]``, validated in :mod:`antnav.runs.suite`); the report
(:mod:`antnav.claims.measure`) measures them. Plain data: no numpy, no scipy.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Claim:
    """One claim of the paper.

    id: "C1" … "C5".
    text: what the paper says, in its words where possible.
    source: where it says it.
    world: the world the paper makes it in (used to infer the claims of a suite whose
        suite.json names none).
    systems: every system the claim needs in a suite.
    any_of: or, the claim needs at least one of these systems (C2: per system).
    """

    id: str
    text: str
    source: str
    world: str
    systems: tuple[str, ...] = ()
    any_of: tuple[str, ...] = ()

    def fits(self, systems) -> bool:
        """Whether a suite with ``systems`` can measure this claim."""
        systems = set(systems)
        if not set(self.systems) <= systems:
            return False
        return not self.any_of or bool(set(self.any_of) & systems)


CLAIMS = {
    c.id: c
    for c in (
        Claim(
            "C1",
            "System 0 ends in an endless cyclic trajectory in the empty world; it captures "
            "both targets only once",
            "§II, Fig. 1 (38 trials × 3000 iterations)",
            "empty",
            systems=("system0",),
        ),
        Claim(
            "C2",
            "after the last monotony event collisions stop and captures grow linearly",
            "§VI.C, Figs. 5–8",
            "empty",
            any_of=("system1", "system2"),
        ),
        Claim(
            "C3",
            "Table I: System 1 against System 2 in the empty world (collisions 72 / 84, "
            "captures 47 / 44)",
            "§VI.C, Table I (30 runs × 150 000 iterations)",
            "empty",
            systems=("system1", "system2"),
        ),
        Claim(
            "C4",
            "Table II: System 1 against System 2 in the risky world (collisions 445 / 71, "
            "captures 317 / 384)",
            "§VI.D, Table II (22 and 18 runs × 150 000 iterations)",
            "risky",
            systems=("system1", "system2"),
        ),
        Claim(
            "C5",
            "in the risky world System 2's collisions level off (none after about 80 000 "
            "iterations), System 1's never",
            "§VI.D, Figs. 10, 12",
            "risky",
            systems=("system1", "system2"),
        ),
    )
}
CLAIM_IDS = tuple(CLAIMS)

#: The paper's means per run (Tables I and II), keyed by the claim that reads them.
TABLE_I = {
    "system1": {"collisions": 72, "captures": 47, "monotonies": 5},
    "system2": {"collisions": 84, "captures": 44, "monotonies": 7},
}
TABLE_II = {
    "system1": {"collisions": 445, "captures": 317},
    "system2": {"collisions": 71, "captures": 384},
}
PAPER_TABLES = {"C3": ("Table I", TABLE_I), "C4": ("Table II", TABLE_II)}
#: §II: "able to capture both attractive objects only once": read as 2 captures per run.
CYCLE_CAPTURES = 2
#: §VI.D, Figs. 8 and 12: "collisions become constant after 80 000 iterations".
LEVEL_OFF_ITERATION = 80_000
#: The paper's run length behind each claim's counts: §II's 38 trials of 3000 iterations
#: (C1's captures), Tables I and II's runs of 150 000 (C3, C4). A count is compared with the
#: paper's only on runs of that length (a count grows with the run).
PAPER_ITERATIONS = {"C1": 3000, "C3": 150_000, "C4": 150_000}
#: A ratio of two systems' counts (C3, C4) needs runs of at least this many iterations:
#: shorter, it measures the first minutes of learning, not the systems.
MIN_RATIO_ITERATIONS = 20_000


def infer_claims(world_labels, systems) -> dict[str, list[str]]:
    """The claims of a suite that names none (a suite.json written before the ``claims``
    key): each claim whose world is one of the suite's world labels and whose systems the
    suite has. World label -> claim ids."""
    return {
        label: [c.id for c in CLAIMS.values() if c.world == label and c.fits(systems)]
        for label in world_labels
    }
