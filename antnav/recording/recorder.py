"""The Recorder: one run of a batch, written to a rerun recording on the ``iteration`` timeline.

It is the runs layer's observer (docs/ARCHITECTURE.md): ``begin`` opens the
recording and logs the world as static geometry, ``iteration`` buffers what the
recorded run sensed, did and thought, and ``end`` sends the rest, closes the
file and fails loudly if anything did not reach it. Per-iteration values are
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
from antnav.recording import entities as ent
from antnav.recording import palette
from antnav.recording.blueprint import default_blueprint
from antnav.recording.buffers import ArrayRows, RowBuffer, SampleBuffer
from antnav.recording.columns import (
    bar_chart_column,
    colours_column,
    floats_column,
    line_strips_column,
    scalars_column,
    tensor_column,
    vectors_column,
)
from antnav.recording.errors import RecordingError
from antnav.recording.scene import (
    ROBOT_RADIUS,
    closed_polygon,
    ray_segments,
    sensor_bearings,
)
from antnav.recording.scene3d import (
    body_pose_columns,
    chassis_offset,
    log_static_3d,
    placed_body_poses,
)
from antnav.recording.sinks import (
    DEFAULT_CONNECT_URL,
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

#: Time-series entity -> the BrainSnapshot fields it holds, one series each.
_BRAIN_SERIES = {
    ent.BRAIN_PARAMETERS: ent.BRAIN_PARAMETER_SERIES,
    ent.MONOTONY: ent.MONOTONY_SERIES,
    ent.LEARNING: ent.LEARNING_SERIES,
}
_WEIGHT_FIELDS = tuple(ent.WEIGHTS)


def _run_sensor_range(spec) -> float:
    """R in u of the run ``spec`` (its world_config overrides, MODEL R3)."""
    from antnav.world import WorldConfig

    try:
        return float(WorldConfig.from_dict(spec.world_config).sensor_range)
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
    from antnav.world import Simulation, WorldConfig

    overrides = getattr(spec, "world_config", None) or {}
    return Simulation(world_spec, config=WorldConfig.from_dict(overrides))


#: Time-series entity -> the columns of brain.write_row's scalars it plots.
_SERIES_AT = {e: [ROW_SCALARS.index(f) for f in fields] for e, fields in _BRAIN_SERIES.items()}
#: Bar-chart entity -> the row of brain.write_row's bars it shows.
_BARS_AT = {entity: ROW_BARS.index(field) for field, entity in ent.COLUMN_BARS.items()}


def _positive_int(name: str, value) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
        raise RecordingError(f"Recorder {name} must be a whole number >= 1, got {value!r}")
    return int(value)


class Recorder:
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

    def begin(self, specs, world_spec, brain) -> None:
        """Open the recording, send the blueprint and the world's static geometry.

        specs: the batch's RunSpec (antnav.runs.spec); world_spec: its antnav.world.WorldSpec.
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
        self._ray_range = self.sensor_range or _run_sensor_range(self._spec)
        self._scene_3d = _is_mjcf_world(world_spec) if self.scene_3d is None else self.scene_3d
        self._targets = [o for o in world_spec.objects if o.cls == "attractive"]
        self._target_strips = [closed_polygon(o.footprint) for o in self._targets]
        self._bearings = None
        self._counts = dict.fromkeys(_EVENT_KINDS, 0)  # events sent so far, per kind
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
            blueprint = default_blueprint(world_spec.bounds)
            self._stream = stream = open_stream(self.path, self.connect, blueprint)
            stream.send_recording_name(self.recording_name)
            stream.send_property("run", rr.AnyValues(**self._spec_values()))
            log_static(stream, world_spec, self.robot_radius, _BRAIN_SERIES)
            if self._scene_3d:
                log_static_3d(stream, _shape_source(world_spec, self._spec))
            stream.flush(timeout_sec=30.0)

    def iteration(self, n, sims, obs, deltas, brain, events) -> None:
        """Buffer iteration ``n`` of the recorded run; send the buffers when full.

        Called after the brain stepped and before the robot acts, so the pose,
        the sensor readings and δ all belong to iteration n. This is the hot
        path: a few row copies into preallocated arrays, the arrays are sent as
        columns every ``flush_every`` samples.
        """
        b = self.run_index
        run_events = events[b]
        if run_events:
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
        if n % self.weights_every == 0:
            self._weight_rows.append(n, brain.snapshot())
            if self._weight_rows.full:
                with self._failures("write"):
                    self._send_weights()
        if self._samples.full or time.monotonic() >= self._flush_deadline:
            self.flush()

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
        with self._failures("write"):
            self._send_brain_summary(getattr(result, "brain_state", None))
        with self._failures("finish"):
            counts = {k: int(v) for k, v in result.counts.items()}
            self._stream.send_property("summary", rr.AnyValues(**counts))
            self._stream.flush(timeout_sec=120.0)
            self._stream.disconnect()
        self._stream = None
        if self.path is not None and not (self.path.is_file() and self.path.stat().st_size > 0):
            raise RecordingError(f"recording {self.path} was not written (no file after closing)")
        seen = {_COUNT_KEYS[k]: v for k, v in self._counts.items()}
        for key, value in seen.items():
            if int(result.counts[key]) != value:
                raise RecordingError(
                    f"recording {self.target}: it saw {value} {key} but the run reports "
                    f"{result.counts[key]}"
                )

    # -- buffers and columns ----------------------------------------------------------------

    def _make_buffers(self) -> None:
        cap = self.flush_every
        # at n % every == 0, in the brain's row order (brain.write_row)
        self._samples = SampleBuffer(cap, len(ROW_SCALARS), len(ROW_BARS), N_COLUMNS)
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
            self._stream.flush(timeout_sec=0.0)

    def _send(self, entity: str, times: np.ndarray, columns) -> None:
        self._stream.send_columns(
            entity,
            indexes=[rr.TimeColumn(ent.TIMELINE, sequence=times)],
            columns=columns,
            strict=True,
        )

    def _send_samples(self) -> None:
        k = self._samples.size
        body_pos, body_quat = self._samples.body_pos[:k], self._samples.body_quat[:k]
        times, pose, delta, scalars, bars = self._samples.drain()
        if not k:
            return
        if self._placed:
            placed = placed_body_poses(pose, self._offset)
            self._send(ent.ROBOT3D, times, body_pose_columns(*placed))
        elif self._scene_3d:
            self._send(ent.ROBOT3D, times, body_pose_columns(body_pos, body_quat))
        xy = pose[:, :2]
        positions = [vectors_column(rr.Points2D.descriptor_positions(), xy)]
        self._send(ent.ROBOT, times, positions)
        vectors = self.robot_radius * np.stack([np.cos(pose[:, 2]), np.sin(pose[:, 2])], axis=1)
        self._send(
            ent.HEADING,
            times,
            [
                vectors_column(rr.Arrows2D.descriptor_origins(), xy),
                vectors_column(rr.Arrows2D.descriptor_vectors(), vectors),
            ],
        )
        self._send(ent.TRAJECTORY, times, positions)
        self._send(ent.DELTA, times, [scalars_column(delta[:, None])])
        for entity, at in _SERIES_AT.items():
            self._send(entity, times, [scalars_column(scalars[:, at])])
        for entity, k_bar in _BARS_AT.items():
            self._send(entity, times, [bar_chart_column(bars[:, k_bar])])
        self._sample_times = times

    def _send_brain_summary(self, state) -> None:
        """The run's brain-state summary (RunResult.brain_state), one series per field."""
        if not state or not len(state["iteration"]):
            return
        times = np.asarray(state["iteration"], dtype=np.int64)
        values = np.column_stack(
            [np.asarray(state[f], dtype=np.float64) for f in ent.BRAIN_SUMMARY_SERIES]
        )
        self._send(ent.BRAIN_SUMMARY, times, [scalars_column(values)])

    def _send_counts(self, events) -> None:
        """Cumulative counts at every sampled iteration and every event of this flush."""
        times = self._sample_times
        self._sample_times = np.zeros(0, dtype=np.int64)
        kinds = np.array([e.kind for e in events])
        at = np.array([e.iteration for e in events], dtype=np.int64)
        times = np.union1d(times, at)
        if not len(times):
            return
        totals = np.empty((len(times), len(ent.COUNT_SERIES)))
        for i, kind in enumerate(ent.COUNT_SERIES):
            mine = np.sort(at[kinds == kind]) if len(at) else at
            totals[:, i] = self._counts[kind] + np.searchsorted(mine, times, side="right")
            self._counts[kind] += len(mine)
        self._send(ent.EVENT_COUNTS, times, [scalars_column(totals)])

    def _send_targets(self) -> None:
        times, columns = self._target_rows.drain()
        if not len(times) or not self._targets:
            return
        active = np.array(columns[0], dtype=bool)
        k, m = len(times), len(self._targets)
        colours = np.where(
            active[..., None], np.array(palette.ATTRACTIVE), np.array(palette.CONSUMED)
        ).astype(np.uint8)
        strips = self._target_strips
        if len({len(s) for s in strips}) == 1:  # the same polygon size (boxes): one array
            strips_column = line_strips_column(np.concatenate([strips] * k), m)
        else:
            strips_column = rr.LineStrips2D.columns(strips=strips * k).partition([m] * k)[0]
        colours = colours.reshape(-1, 3)
        self._send(
            ent.TARGETS,
            times,
            [strips_column, colours_column(rr.LineStrips2D.descriptor_colors(), colours, m)],
        )
        if self._scene_3d:
            self._send(
                ent.TARGETS3D, times, [colours_column(rr.Boxes3D.descriptor_colors(), colours, m)]
            )

    def _send_rays(self) -> None:
        times, columns = self._ray_rows.drain()
        if not len(times):
            return
        poses, distances, colour_codes, repulsive, attractive = columns
        contacts = repulsive + attractive
        n_rays = distances.shape[1]
        if self._bearings is None or len(self._bearings) != n_rays:
            self._bearings = sensor_bearings(n_rays)
        segments = ray_segments(
            poses, distances, self._bearings, self.robot_radius, self._ray_range
        ).reshape(-1, 2, 2)
        radii = np.where(contacts > 0, 0.12, 0.03).astype(np.float32).reshape(-1)
        self._send(
            ent.RAYS,
            times,
            [
                line_strips_column(segments, n_rays),
                colours_column(
                    rr.LineStrips2D.descriptor_colors(),
                    palette.ray_colours(colour_codes).reshape(-1, 3),
                    n_rays,
                ),
                floats_column(rr.LineStrips2D.descriptor_radii(), radii, n_rays),
            ],
        )

    def _send_weights(self) -> None:
        times, columns = self._weight_rows.drain()
        if not len(times):
            return
        (snaps,) = columns
        b = self.run_index
        for field in _WEIGHT_FIELDS:
            rows = np.array([getattr(s, field)[b] for s in snaps], dtype=np.float32)
            self._send(ent.WEIGHTS[field], times, [tensor_column(rows, ["column k", "neuron j"])])

    def _send_events(self) -> None:
        events, self._events = self._events, []
        self._send_counts(events)
        if not events:
            return
        times = np.array([e.iteration for e in events], dtype=np.int64)
        self._send(
            ent.EVENT_LOG,
            times,
            rr.TextLog.columns(
                text=[_event_text(e) for e in events],
                level=["WARN" if e.kind == "collision" else "INFO" for e in events],
                color=[palette.EVENT_COLOURS[e.kind] for e in events],
            ),
        )
        for kind in _EVENT_KINDS:
            chosen = [e for e in events if e.kind == kind]
            if not chosen:
                continue
            self._send(
                ent.event_mark_entity(kind),
                np.array([e.iteration for e in chosen], dtype=np.int64),
                rr.Points2D.columns(
                    positions=[(e.x, e.y) for e in chosen],
                    colors=[palette.EVENT_COLOURS[kind]] * len(chosen),
                    radii=[0.5] * len(chosen),
                ),
            )

    def _spec_values(self) -> dict:
        spec = self._spec
        keys = ("world", "system", "drive", "seed", "start", "iterations")
        values = {key: getattr(spec, key) for key in keys}
        values["record_every"] = self.every
        return {k: (v if isinstance(v, (int, float, str)) else str(v)) for k, v in values.items()}

    def _failures(self, stage: str):
        return failures(self.target, stage)


def _event_text(event) -> str:
    where = f"at ({event.x:.2f}, {event.y:.2f})"
    if event.kind == "collision":
        return f"collision with {event.object} {where}"
    if event.kind == "capture":
        return f"capture of {event.object} {where}"
    return f"monotony event {where}"
