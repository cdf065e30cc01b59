"""Where batches run: worker processes on this machine, or a Ray cluster.

A batch is sent as plain data (its RunSpecs); each worker builds its own worlds
(composer environments cannot be pickled) and brain, and sends back RunResults.
Workers report progress (iterations done per batch) on a queue the driver drains.
Results never depend on the backend: a run's numbers depend only on its spec.
"""

from __future__ import annotations

import concurrent.futures as cf
import multiprocessing
import os
import queue as queue_module
import traceback
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

from antnav.runs.batch import run_batch
from antnav.runs.spec import RunResult, RunSpec

BACKENDS = ("local", "ray")
#: Start method of the local worker processes, set per executor (never globally):
#: "spawn" works everywhere and inherits no MuJoCo state from the driver.
START_METHOD = "spawn"
_POLL_SECONDS = 0.25


@dataclass(frozen=True)
class BatchTask:
    """One lockstep batch to run: its specs and, for a batch of one, a recording path."""

    batch_id: int
    specs: tuple[RunSpec, ...]
    record_path: str | None = None
    recording_name: str = "antnav"


@dataclass
class BatchOutcome:
    """What came back: one result per spec, or the error that stopped the whole batch."""

    batch_id: int
    results: list[RunResult] | None
    error: str | None = None


def execute_batch(task: BatchTask, progress: Callable[[int], None] | None = None) -> BatchOutcome:
    """Run one batch (in a worker); any exception becomes the outcome's error, with traceback."""
    try:
        observer = None
        if task.record_path is not None:
            from antnav.recording import Recorder

            observer = Recorder(
                path=Path(task.record_path), run_index=0, recording_name=task.recording_name
            )
            observer.check()
        results = run_batch(list(task.specs), observer=observer, progress=progress)
        return BatchOutcome(task.batch_id, results)
    except Exception:
        return BatchOutcome(task.batch_id, None, traceback.format_exc(limit=6).strip())


def default_workers() -> int:
    """The number of cores this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


# Local worker processes ---------------------------------------------------------------

_progress_queue = None


def _init_local_worker(progress_queue) -> None:
    global _progress_queue
    _progress_queue = progress_queue


def _local_task(task: BatchTask) -> BatchOutcome:
    def progress(done: int) -> None:
        _progress_queue.put((task.batch_id, done))

    return execute_batch(task, progress)


def run_serial(
    tasks: Sequence[BatchTask], on_progress: Callable[[int, int], None]
) -> Iterator[BatchOutcome]:
    """Run batches one after the other in this process (the local backend with one worker:
    a worker process would only add its start-up time)."""
    for task in tasks:
        yield execute_batch(task, lambda done, task=task: on_progress(task.batch_id, done))


def run_local(
    tasks: Sequence[BatchTask], workers: int, on_progress: Callable[[int, int], None]
) -> Iterator[BatchOutcome]:
    """Run batches on ``workers`` local processes; yields outcomes as batches finish.

    on_progress(batch_id, iterations_done) is called from this (the driver's) thread.
    With one worker the batches run in this process (:func:`run_serial`).
    """
    if not tasks:
        return
    if workers <= 1:
        yield from run_serial(tasks, on_progress)
        return
    context = multiprocessing.get_context(START_METHOD)
    progress_queue = context.Queue()
    executor = cf.ProcessPoolExecutor(
        max_workers=max(1, min(workers, len(tasks))),
        mp_context=context,
        initializer=_init_local_worker,
        initargs=(progress_queue,),
    )
    completed = False
    try:
        futures = {executor.submit(_local_task, task): task for task in tasks}
        pending = set(futures)
        while pending:
            done, pending = cf.wait(pending, timeout=_POLL_SECONDS, return_when=cf.FIRST_COMPLETED)
            _drain(progress_queue, on_progress)
            for future in done:
                task = futures[future]
                try:
                    yield future.result()
                except Exception:  # the worker process died (killed, out of memory, ...)
                    yield BatchOutcome(task.batch_id, None, traceback.format_exc(limit=2).strip())
        _drain(progress_queue, on_progress)
        completed = True
    finally:
        if not completed:
            # Interrupted (Ctrl-C, or the consumer stopped): don't wait for running batches.
            # ProcessPoolExecutor has no public terminate before Python 3.14.
            for process in list(getattr(executor, "_processes", {}).values()):
                process.terminate()
        executor.shutdown(wait=completed, cancel_futures=True)
        progress_queue.close()


def _drain(progress_queue, on_progress) -> None:
    while True:
        try:
            batch_id, done = progress_queue.get_nowait()
        except queue_module.Empty:
            return
        on_progress(batch_id, done)


# Ray ----------------------------------------------------------------------------------


class RayUnavailable(RuntimeError):
    """Ray is not installed (``pip install antnav[ray]``)."""


def check_backend(backend: str) -> None:
    """Raise before anything runs or is written when ``backend`` cannot be used here."""
    if backend not in BACKENDS:
        raise ValueError(f"backend: unknown backend {backend!r}; one of {BACKENDS}")
    if backend == "ray":
        try:
            import ray  # noqa: F401
        except ImportError as error:
            raise RayUnavailable(
                f"--backend ray needs Ray: pip install 'antnav[ray]' ({error})"
            ) from None


def _ray_task(task: BatchTask, progress_queue) -> BatchOutcome:
    def progress(done: int) -> None:
        progress_queue.put_nowait((task.batch_id, done))

    return execute_batch(task, progress)


def run_ray(
    tasks: Sequence[BatchTask],
    workers: int,
    on_progress: Callable[[int, int], None],
    address: str | None = None,
) -> Iterator[BatchOutcome]:
    """Run batches as Ray tasks, one CPU each; yields outcomes as batches finish.

    address: join that cluster; None starts a local Ray instance with ``workers`` CPUs
    (no dashboard) and shuts it down at the end. Cluster nodes need antnav installed.
    """
    try:
        import ray
        from ray.util.queue import Empty, Queue
    except ImportError as error:
        raise RayUnavailable(
            f"--backend ray needs Ray: pip install 'antnav[ray]' ({error})"
        ) from None
    started_here = not ray.is_initialized()
    if started_here:
        if address is None:
            ray.init(
                num_cpus=max(1, workers),
                include_dashboard=False,
                logging_level="warning",
                log_to_driver=False,
            )
        else:
            ray.init(address=address, logging_level="warning", log_to_driver=False)
    try:
        progress_queue = Queue(actor_options={"num_cpus": 0})
        remote = ray.remote(num_cpus=1, max_retries=0)(_ray_task)
        refs = {remote.remote(task, progress_queue): task for task in tasks}
        pending = list(refs)

        def drain():
            while True:
                try:
                    batch_id, done = progress_queue.get_nowait()
                except Empty:
                    return
                on_progress(batch_id, done)

        while pending:
            ready, pending = ray.wait(pending, num_returns=1, timeout=_POLL_SECONDS)
            drain()
            for ref in ready:
                task = refs[ref]
                try:
                    yield ray.get(ref)
                except Exception:  # the task's worker died
                    yield BatchOutcome(task.batch_id, None, traceback.format_exc(limit=2).strip())
        drain()
    finally:
        if started_here:
            ray.shutdown()
