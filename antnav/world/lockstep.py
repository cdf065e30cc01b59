"""B robots of one world sensed and moved together: the lockstep batch's world (MODEL §9).

Each robot keeps its own Simulation (MjData, pose, events); the batch gives their sensors
rows of shared (B, 67) arrays, so that after each robot's MuJoCo calls one numpy pass maps
every ray hit to its proximity and colour (MODEL R3, R4), and one multiply points every
kinematic robot's rays. The mapping is elementwise: each robot senses exactly what it senses
alone. In the dynamic drive the batch's physics can be stepped on threads
(``mujoco.batch.Batch``, bit-identical to stepping each MjData in turn).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import mujoco
import numpy as np
from mujoco import batch as mujoco_batch

from antnav.world.simulation import Simulation
from antnav.world.vocabulary import OBSERVATION_KEYS

_STATE = mujoco.mjtState.mjSTATE_INTEGRATION


class WorldBatch:
    """The world side of B lockstep runs: ``sense`` all, then ``act`` all (MODEL §9).

    Args:
        sims: Simulations of one drive, usually of one world family; they may differ in
            world config (sensor range, target-return rule, ...) and geometry (arena side,
            target size, the risky world's corridor), each robot on its MjData of its own
            model then (one colour table and one sensor range per row); from now on they
            sense only through this batch.
        threads: dynamic drive only: step the B MjData on this many threads (the caller's
            included), when they share one model; 1 steps them in turn on the caller's
            thread, as a lone Simulation does.

    ``observation`` is the (4, B, 67) array of the readings (MODEL R3–R5) in the order of
    the observation keys, ``rows`` the same as a mapping of (B, 67) views; both are
    rewritten by every ``sense``.
    """

    def __init__(self, sims: Sequence[Simulation], threads: int = 1):
        self.sims = list(sims)
        if not self.sims:
            raise ValueError("WorldBatch: no Simulations given")
        first = self.sims[0]
        for b, sim in enumerate(self.sims):
            if sim.drive != first.drive:
                raise ValueError(
                    f"WorldBatch: Simulation {b} drives {sim.drive}, not {first.drive}"
                )
        if not isinstance(threads, int) or isinstance(threads, bool) or threads < 1:
            raise ValueError(f"WorldBatch: threads must be a positive integer, got {threads!r}")
        shared = all(sim.model is first.model for sim in self.sims)
        self.arrays = first.sensors.own_arrays(len(self.sims))
        # Robots may differ in sensor range (MODEL R3): each row is mapped with its own.
        self.arrays.set_row_geometry([(s.sensors.radius_m, s.sensors.cutoff_m) for s in self.sims])
        if not shared:
            # Robots on models of their own (e.g. worlds drawn per run): one table per row.
            self.arrays.set_row_tables([sim.index.colour_table for sim in self.sims])
        for b, sim in enumerate(self.sims):
            sim.sensors.bind(self.arrays, b)
            sim.sensors.set_heading(sim._heading)
        self.observation = self.arrays.readings
        self.rows = {key: self.observation[i] for i, key in enumerate(OBSERVATION_KEYS)}
        # Robots whose readings get noise or conditions after read_hits (MODEL R10, R26).
        self._conditioned = [
            sim for sim in self.sims if sim.sensors.noise is not None or sim._conditions is not None
        ]
        self._physics = None
        if first.drive == "dynamic" and threads > 1 and shared:
            # One model for all: mujoco.batch.Batch steps them (else each steps alone).
            self._physics = _ThreadedPhysics(self.sims, threads)

    def sense(
        self,
        alive: Sequence[int] | None = None,
        on_error: Callable[[int], None] | None = None,
    ) -> dict[str, np.ndarray]:
        """Every robot in ``alive`` (default: all) senses and finds its events (MODEL §9).

        Each robot's MuJoCo calls (:meth:`Simulation.sense_world`), then one
        :meth:`SensorArrays.read_hits` for the batch, then each robot's noise and physics
        conditions on its own generators (:meth:`Simulation.condition_readings`, MODEL R10,
        R26): the same steps, in the same order per robot, as a lone :meth:`Simulation.sense`.

        A robot whose sensing raises is passed to ``on_error`` (called inside the ``except``,
        so the traceback is at hand), or the error propagates when none is given. Rows of
        robots not in ``alive``, or whose sensing raised, read 0. Returns ``rows``.
        """
        sims = self.sims
        arrays = self.arrays
        arrays.clear_contacts()
        arrays.point_rays()
        sensed = range(len(sims)) if alive is None else alive
        failed = []
        for b in sensed:
            try:
                sims[b].sense_world()
            except Exception:
                if on_error is None:
                    raise
                failed.append(b)
                on_error(b)
        arrays.read_hits()
        for sim in self._conditioned:
            sim.condition_readings()
        if failed or len(sensed) < len(sims):
            live = np.zeros(len(sims), dtype=bool)
            live[list(sensed)] = True
            live[failed] = False
            self.observation[:, ~live] = 0.0
        return self.rows

    def act(
        self,
        deltas: Sequence[float],
        alive: Sequence[int] | None = None,
        on_error: Callable[[int], None] | None = None,
    ) -> None:
        """Every robot in ``alive`` (default: all) acts on its δ (degrees) (MODEL §9 step 4).

        Errors as in :meth:`sense`. With threaded physics the dynamic robots' wheel commands
        are set first, then all of them are stepped together.
        """
        sims = self.sims
        physics = self._physics
        commanded = []
        for b in range(len(sims)) if alive is None else alive:
            try:
                if physics is None:
                    sims[b].act(deltas[b])
                else:
                    sims[b].command(deltas[b])
                    commanded.append(b)
            except Exception:
                if on_error is None:
                    raise
                on_error(b)
        if commanded:
            physics.step(commanded)

    def poses(self) -> list[tuple[float, float, float]]:
        """Every robot's :meth:`Simulation.pose_u` (x u, y u, heading rad)."""
        return [sim.pose_u() for sim in self.sims]


class _ThreadedPhysics:
    """Steps the dynamic robots' MjData on threads: state in, ``substeps`` mj_steps, state out.

    ``mujoco.batch.Batch`` keeps each simulation as its integration state (mjSTATE_INTEGRATION:
    time, qpos, qvel, actuator state, warm start, controls, mocap poses, ...), which is all
    ``mj_step`` depends on, and its results are bit-identical to a loop over one MjData per
    simulation at any thread count. The Simulations keep
    their own MjData for sensing: the state is copied into the batch before the step and back
    after it.
    """

    def __init__(self, sims: Sequence[Simulation], threads: int):
        self.sims = list(sims)
        self.model = self.sims[0].model
        self.substeps = self.sims[0].config.substeps
        self.batch = mujoco_batch.Batch(self.model, len(self.sims), nthread=threads)
        self.state = self.batch.state
        self._seen = np.zeros(self.batch.warning.shape[:2], dtype=np.int64)

    def step(self, ids: Sequence[int]) -> None:
        """``substeps`` mj_steps of the robots ``ids`` (MODEL R6)."""
        model, state, sims = self.model, self.state, self.sims
        for b in ids:
            mujoco.mj_getState(model, sims[b].data, state[b], _STATE)
        self.batch.step(np.asarray(ids), nstep=self.substeps)
        for b in ids:
            mujoco.mj_setState(model, sims[b].data, state[b], _STATE)
        counts = self.batch.warning[:, :, 1]  # mjWarningStat: lastinfo, number
        if counts.any():
            # Carry MuJoCo's warnings over to each robot's own MjData (Simulation.warnings).
            for b, i in zip(*np.nonzero(counts != self._seen), strict=True):
                now = int(counts[b, i])
                rise = now - self._seen[b, i] if now >= self._seen[b, i] else now
                sims[b].data.warning[i].number += int(rise)
                self._seen[b, i] = now
