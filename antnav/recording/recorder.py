"""The Recorder: one run of a batch, written to a rerun recording on the ``iteration`` timeline.

It is the runs layer's observer (docs/ARCHITECTURE.md): ``begin`` opens the
recording and logs the world as static geometry, ``iteration`` buffers what the
recorded run sensed, did and thought, and ``end`` sends the rest, closes the
file and fails loudly if anything did not reach it. A run steered by a controller
without a brain (issue 34, antnav.controllers) gets the world, rays, events and
counts (its own event kinds among them) and its ``state()`` channels on the
timeline in place of the brain's panels. Per-iteration values are
held in preallocated buffers and sent as columns (``rr.send_columns``) every
``flush_every`` recorded iterations, so memory stays bounded and a crash leaves
a readable file holding everything up to the last flush.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import rerun as rr

from antnav.brain import ROW_BARS, ROW_SCALARS
from antnav.brain.columns import N_COLUMNS
from antnav.controllers import StateError, read_state
from antnav.recording import entities as ent
from antnav.recording import palette
from antnav.recording.blueprint import default_blueprint
from antnav.recording.buffers import ArrayRows, RowBuffer, SampleBuffer
from antnav.recording.errors import RecordingError
from antnav.recording.scene import (
    ROBOT_RADIUS,
    closed_polygon,
)
from antnav.recording.scene3d import (
    chassis_offset,
    log_static_3d,
)
from antnav.recording.sending import BRAIN_SERIES, ColumnSender
from antnav.recording.sinks import (
    DEFAULT_CONNECT_URL,
    bounded,
    check_path,
    check_viewer,
    failures,
    grpc_address,
    open_stream,
)
from antnav.recording.static import log_static
from antnav.world.vocabulary import COUNT_KEYS as _COUNT_KEYS
from antnav.world.vocabulary import EVENT_KINDS as _EVENT_KINDS

__all__ = ["DEFAULT_CONNECT_URL", "Recorder"]


def _run_sensor_range(spec) -> float:
    """R in u of the run ``spec`` (its world config's typed view, MODEL R3)."""
    try:
        return float(spec.world_values.sensor_range)
    except ValueError as err:
        raise RecordingError(f"recording: the run's world_config: {err}") from None


def _is_mjcf_world(world_spec) -> bool:
    """Whether the world's MuJoCo model can be built, which the 3D scene is drawn from: a
    family world (MODEL R25) or a world file that exists."""
    from antnav.world import WorldSpec

    if not isinstance(world_spec, WorldSpec):
        return False
    return world_spec.params is not None or (
        world_spec.path is not None and Path(world_spec.path).is_file()
    )


def _shape_source(world_spec, spec):
    """A Simulation of the recorded run's world, whose model the 3D scene is read from."""
    from antnav.world import Simulation

    return Simulation(world_spec, config=spec.world_values)


def _positive_int(name: str, value) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
        raise RecordingError(f"Recorder {name} must be a whole number >= 1, got {value!r}")
    return int(value)


class Recorder(ColumnSender):
    """Records run ``run_index`` of the batch it observes (the observer protocol).

    path: the ``.rrd`` file to write (its directory is created), or None.
    connect: a running viewer's gRPC address to stream to, or None; at least one
        of ``path`` and ``connect`` is needed, and both may be given.
    every: record the per-iteration data (pose, trajectory, time series, network
        panels) at iterations n with n % every == 0; events and the cumulative
        counts are recorded at every iteration that has an event, whatever ``every``.
        ``ray_every`` and ``weights_every`` must be multiples of it.
    run_index: which run of the batch to record.
    recording_name: the name the viewer shows.
    ray_every: draw the 67 rays every this many iterations (default 10 · every).
    weights_every: record the RR and AR weights every this many iterations
        (default 500 · every).
    flush_every: send the buffers as columns after this many recorded iterations
        (the memory bound, and what a crash can lose at most)...
    flush_seconds: ...or when this many seconds of wall time passed since the last
        send, so a viewer fed by ``connect`` stays current.
    robot_radius: r in u, to draw the disc and start the rays on its rim (MODEL R2).
    sensor_range: R in u, the length of a ray that hits nothing (MODEL R3); by
        default the recorded run's own (its spec's ``world_config``, else
        WorldConfig's default).
    scene_3d: also record the 3D scene (the world's geoms, the targets, the robot's
        geoms at its body's actual pose; antnav/recording/scene3d.py).
        By default, whenever the world's model can be built (a family world, or a world
        file that exists); the sims must then be Simulations (their ``data`` and ``index``).

    Raises RecordingError (naming the file, address or value) on bad arguments,
    from ``check()`` when the file cannot be written or no viewer listens, and
    from ``iteration``/``end`` when a write fails, so a run whose recording
    failed never looks finished.
    """

    def __init__(
        self,
        path: Path | str | None = None,
        connect: str | None = None,
        every: int = 1,
        run_index: int = 0,
        recording_name: str = "antnav run",
        *,
        ray_every: int | None = None,
        weights_every: int | None = None,
        flush_every: int = 5000,
        flush_seconds: float = 2.0,
        robot_radius: float = ROBOT_RADIUS,
        sensor_range: float | None = None,
        scene_3d: bool | None = None,
    ) -> None:
        if path is None and connect is None:
            raise RecordingError("Recorder needs a path to write or a viewer to connect to")
        self.path = None if path is None else Path(path)
        self.connect = connect
        self.every = _positive_int("every", every)
        if isinstance(run_index, bool) or not isinstance(run_index, (int, np.integer)):
            raise RecordingError(f"Recorder run_index must be a whole number, got {run_index!r}")
        if run_index < 0:
            raise RecordingError(f"Recorder run_index must be >= 0, got {run_index}")
        self.run_index = int(run_index)
        self.recording_name = str(recording_name)
        self.ray_every = _positive_int(
            "ray_every", 10 * self.every if ray_every is None else ray_every
        )
        self.weights_every = _positive_int(
            "weights_every", 500 * self.every if weights_every is None else weights_every
        )
        for name in ("ray_every", "weights_every"):
            if getattr(self, name) % self.every:
                raise RecordingError(
                    f"Recorder {name} ({getattr(self, name)}) must be a multiple of every "
                    f"({self.every}): rays and weights are drawn at recorded iterations"
                )
        self.flush_every = _positive_int("flush_every", flush_every)
        if not (isinstance(flush_seconds, (int, float)) and flush_seconds > 0):
            raise RecordingError(f"Recorder flush_seconds must be > 0, got {flush_seconds!r}")
        self.flush_seconds = float(flush_seconds)
        self.robot_radius = float(robot_radius)
        self.sensor_range = None if sensor_range is None else float(sensor_range)
        self.scene_3d = scene_3d
        if connect is not None:
            grpc_address(connect)
        self._stream: rr.RecordingStream | None = None

    # -- where the recording goes ---------------------------------------------------------

    @property
    def target(self) -> str:
        """Where the recording goes, for messages: the file and/or the viewer address."""
        parts = [str(self.path)] if self.path is not None else []
        if self.connect is not None:
            parts.append(f"viewer at {self.connect}")
        return " and ".join(parts)

    def check(self) -> None:
        """Raise RecordingError unless the recording can go where it was asked to.

        Creates the file's directory, proves the file can be opened for writing
        (without leaving a file behind that was not there), and, with ``connect``,
        that something listens at the address. Called before any run starts.
        """
        if self.path is not None:
            check_path(self.path)
        if self.connect is not None:
            check_viewer(self.connect)

    # -- the observer protocol ------------------------------------------------------------

    def begin(self, specs, world_spec, controller) -> None:
        """Open the recording, send the blueprint and the world's static geometry.

        specs: the batch's RunSpec (antnav.runs.spec); world_spec: its antnav.world.WorldSpec;
        controller: what steps the batch (the Brain for Systems 0-2, else the controller
        the spec names, whose ``state()`` is recorded in place of the brain's panels).
        """
        if self._stream is not None:
            raise RecordingError(f"recording {self.target}: begin() called twice")
        if self.run_index >= len(specs):
            raise RecordingError(
                f"Recorder run_index {self.run_index} is outside the batch of {len(specs)} runs"
            )
        self.check()
        self._spec = specs[self.run_index]
        self._batch = len(specs)
        # A run whose spec names a controller has no brain: no brain panels (issue 34).
        self._brain = getattr(self._spec, "controller", None) is None
        self._has_state = not self._brain and callable(getattr(controller, "state", None))
        self._count_kinds = _EVENT_KINDS if self._brain else ent.WORLD_COUNT_SERIES
        self._own_kinds: list[str] = []  # a controller's event kinds, as they first happen
        self._ray_range = self.sensor_range or _run_sensor_range(self._spec)
        self._scene_3d = _is_mjcf_world(world_spec) if self.scene_3d is None else self.scene_3d
        self._targets = [o for o in world_spec.objects if o.cls == "attractive"]
        self._target_strips = [closed_polygon(o.footprint) for o in self._targets]
        self._bearings = None
        self._counts = dict.fromkeys(self._count_kinds, 0)  # events sent so far, per kind
        self._sample_times = np.zeros(0, dtype=np.int64)
        self._target_state = None
        self._events: list = []
        self._body_data = self._body_views = None  # the chassis pose's views in sim.data
        # The kinematic drive places the robot by its planar pose, so its body pose follows
        # from the pose (computed at each flush); the dynamic drive's is MuJoCo's, copied.
        self._placed = self._scene_3d and self._spec.drive == "kinematic"
        self._offset = None  # the chassis in the robot's frame (placed_body_poses)
        self._flush_deadline = time.monotonic() + self.flush_seconds
        self._make_buffers()
        with self._failures("open"):
            blueprint = default_blueprint(world_spec.bounds, brain=self._brain)
            self._stream = stream = bounded(
                self.target, "open", open_stream, self.path, self.connect, blueprint
            )
            stream.send_recording_name(self.recording_name)
            stream.send_property("run", rr.AnyValues(**self._spec_values()))
            series = BRAIN_SERIES if self._brain else {}
            log_static(stream, world_spec, self.robot_radius, series, self._count_kinds)
            if self._scene_3d:
                log_static_3d(stream, _shape_source(world_spec, self._spec))
            bounded(self.target, "open", stream.flush, timeout_sec=30.0)

    def iteration(self, n, sims, obs, deltas, controller, events) -> None:
        """Buffer iteration ``n`` of the recorded run; send the buffers when full.

        Called after the controller (the brain) stepped and before the robot acts, so the
        pose, the sensor readings and δ all belong to iteration n. This is the hot
        path: a few row copies into preallocated arrays, the arrays are sent as
        columns every ``flush_every`` samples.
        """
        b = self.run_index
        run_events = events[b]
        brain = controller if self._brain else None  # whose rows the samples hold
        if run_events:
            if not self._brain:
                self._note_kinds(run_events)
            self._events.extend(run_events)
            # Captures change targets' states (consumed, or another one back).
            if any(e.kind == "capture" for e in run_events):
                self._look_at_targets(n, sims[b])
            if len(self._events) >= self.flush_every:
                self.flush()
        if n % self.every:
            return
        sim = sims[b]
        pose = sim.pose_u()  # a tuple: np.array of it (sim.pose) costs ~1 µs an iteration
        if self._placed:
            if self._offset is None:
                # current_data: a kinematic sense may skip placing the bodies (sense_world)
                data = sim.current_data()
                chassis = sim.index.chassis_body
                self._offset = chassis_offset(pose, data.xpos[chassis], data.xquat[chassis])
            self._samples.append(n, pose, deltas[b], brain, b)
        elif self._scene_3d:
            data = sim.current_data()
            if data is not self._body_data:
                self._body_data = data
                chassis = sim.index.chassis_body
                self._body_views = (data.xpos[chassis], data.xquat[chassis])
            self._samples.append(n, pose, deltas[b], brain, b, *self._body_views)
        else:
            self._samples.append(n, pose, deltas[b], brain, b)
        if self._has_state:
            self._state_rows.append(n, self._state_row(controller, n))
        if n % self.ray_every == 0:
            self._ray_rows.append(
                n,
                pose,
                sim.distances,
                obs["colour"][b],
                obs["contact_repulsive"][b],
                obs["contact_attractive"][b],
            )
            # A lone target comes back without an event (MODEL R8): look now and then.
            self._look_at_targets(n, sim)
            if self._ray_rows.full:
                with self._failures("write"):
                    self._send_rays()
        if brain is not None and n % self.weights_every == 0:
            self._weight_rows.append(n, brain.snapshot())
            if self._weight_rows.full:
                with self._failures("write"):
                    self._send_weights()
        if self._samples.full or time.monotonic() >= self._flush_deadline:
            self.flush()

    def _state_row(self, controller, n: int) -> np.ndarray:
        """Row ``run_index`` of the controller's ``state()`` as (k,) floats; names its k
        series the first time."""
        try:
            table, names = read_state(controller, controller.state(), self._batch)
        except StateError as error:
            raise RecordingError(
                f"recording {self.target}: controller {self._spec.system!r} at iteration "
                f"{n}: {error}"
            ) from None
        row = table[self.run_index]
        if self._state_names is None:
            self._state_names = names
            with self._failures("write"):
                self._stream.log(
                    ent.CONTROLLER_STATE,
                    rr.SeriesLines(names=list(self._state_names)),
                    static=True,
                )
        return row

    def _note_kinds(self, events) -> None:
        """Register a controller's own event kinds met for the first time: each gets its
        cumulative count's series (styled once)."""
        for event in events:
            kind = event.kind
            if kind in self._counts:
                continue
            self._counts[kind] = 0
            self._own_kinds.append(kind)
            with self._failures("write"):
                self._stream.log(
                    ent.count_entity(kind),
                    rr.SeriesLines(names=[f"{kind} events"], colors=[palette.CONTROLLER_EVENT]),
                    static=True,
                )

    def _look_at_targets(self, n: int, sim) -> None:
        active = np.asarray(sim.target_active, dtype=bool)
        state = active.tobytes()  # cheaper to compare than arrays, every K iterations
        if state != self._target_state:
            self._target_rows.append(n, active.copy())
            self._target_state = state
            if self._target_rows.full:
                with self._failures("write"):
                    self._send_targets()

    def end(self, results) -> None:
        """Send what is buffered, close the recording, and raise if any of it failed.

        Also records the run's summary counts as a property, and raises when they
        disagree with the events the recording saw (it would be showing another run).
        """
        if self._stream is None:
            raise RecordingError(f"recording {self.target}: end() without begin()")
        result = results[self.run_index]
        self.flush()
        if self._brain:
            with self._failures("write"):
                self._send_brain_summary(getattr(result, "brain_state", None))
        with self._failures("finish"):
            counts = {k: int(v) for k, v in result.counts.items()}
            self._stream.send_property("summary", rr.AnyValues(**counts))
            bounded(self.target, "finish", self._stream.flush, timeout_sec=120.0)
            bounded(self.target, "finish", self._stream.disconnect)
        self._stream = None
        if self.path is not None and not (self.path.is_file() and self.path.stat().st_size > 0):
            raise RecordingError(f"recording {self.path} was not written (no file after closing)")
        seen = {_COUNT_KEYS.get(k, k): v for k, v in self._counts.items()}
        for key, value in seen.items():
            if int(result.counts.get(key, 0)) != value:
                raise RecordingError(
                    f"recording {self.target}: it saw {value} {key} but the run reports "
                    f"{result.counts[key]}"
                )

    # -- buffers and columns ----------------------------------------------------------------

    def _make_buffers(self) -> None:
        cap = self.flush_every
        # at n % every == 0, in the brain's row order (brain.write_row); a controller's
        # state() rows beside them (their width is known at the first sample)
        brain = self._brain
        self._samples = SampleBuffer(
            cap, len(ROW_SCALARS) if brain else 0, len(ROW_BARS) if brain else 0, N_COLUMNS
        )
        self._state_rows = ArrayRows(cap)
        self._state_names = None
        self._target_rows = RowBuffer(cap)  # (active flags,) when they change
        # Rays and weights come at their own rates: size their buffers to fill about
        # when the samples do, so one flush sends most of them.
        self._ray_rows = ArrayRows(max(1, cap * self.every // self.ray_every))
        self._weight_rows = RowBuffer(max(1, cap * self.every // self.weights_every))

    def flush(self) -> None:
        """Send every buffered row as columns, now; RecordingError if the sink failed."""
        if self._stream is None:
            raise RecordingError(f"recording {self.target}: flush() outside begin()..end()")
        self._flush_deadline = time.monotonic() + self.flush_seconds
        with self._failures("write"):
            self._send_samples()
            self._send_events()  # and the cumulative counts, at the samples' iterations too
            self._send_targets()
            self._send_rays()
            self._send_weights()
            # Starts the write without waiting; an earlier write's failure surfaces here.
            bounded(self.target, "write", self._stream.flush, timeout_sec=0.0)

    def _spec_values(self) -> dict:
        spec = self._spec
        keys = ("world", "system", "drive", "seed", "start", "iterations")
        values = {key: getattr(spec, key) for key in keys}
        values["record_every"] = self.every
        controller = getattr(spec, "controller", None)
        if controller is not None:  # the controller by its reference and params
            import json

            values["controller"] = controller.reference
            values["controller_params"] = json.dumps(controller.params, sort_keys=True)
        return {k: (v if isinstance(v, (int, float, str)) else str(v)) for k, v in values.items()}

    def _failures(self, stage: str):
        return failures(self.target, stage)
