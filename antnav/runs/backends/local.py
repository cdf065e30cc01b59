"""The local backend: worker processes on this machine, kept for a call or a whole study.

Workers report progress (iterations done per batch) on their pipe, which the driver reads;
a worker that dies takes only the batch it held with it.
"""

from __future__ import annotations

import collections
import contextlib
import multiprocessing
import multiprocessing.connection
import os
import signal
import sys
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass

from antnav.runs.backends.batch_task import (
    POLL_SECONDS,
    RETRIES,
    BatchOutcome,
    BatchTask,
    execute_batch,
)

#: Start method of the local worker processes, set per executor (never globally):
#: "spawn" works everywhere and inherits no MuJoCo state from the driver.
START_METHOD = "spawn"


def default_workers() -> int:
    """The number of cores this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def _worker_main(conn, parent_pid: int) -> None:
    """A local worker: runs the batches sent on ``conn`` until told to stop (None).

    Messages back: ("start", batch_id, pid), ("progress", batch_id, done), ("done", outcome).
    The worker ends with its parent (antnav.runs.backends.lifeline), and when the pipe breaks.
    """
    from antnav.runs.backends.lifeline import die_with_parent

    die_with_parent(parent_pid)
    try:
        while True:
            task = conn.recv()
            if task is None:
                return
            conn.send(("start", task.batch_id, os.getpid()))
            outcome = execute_batch(
                task, lambda done, b=task.batch_id: conn.send(("progress", b, done))
            )
            conn.send(("done", outcome))
    except (EOFError, OSError):  # the driver is gone
        return


@dataclass
class _Worker:
    process: multiprocessing.process.BaseProcess
    conn: multiprocessing.connection.Connection
    task: BatchTask | None = None


def _death(process) -> str:
    code = process.exitcode
    if code is not None and code < 0:
        try:
            return f"killed by {signal.Signals(-code).name}"
        except ValueError:
            return f"killed by signal {-code}"
    return f"exit code {code}"


def run_serial(
    tasks: Sequence[BatchTask], on_progress: Callable[[int, int], None]
) -> Iterator[BatchOutcome]:
    """Run batches one after the other in this process (the local backend with one worker:
    a worker process would only add its start-up time)."""
    for task in tasks:
        yield execute_batch(task, lambda done, task=task: on_progress(task.batch_id, done))


def run_local(
    tasks: Sequence[BatchTask],
    workers: int,
    on_progress: Callable[[int, int], None],
    on_start: Callable[[int, int], None] | None = None,
) -> Iterator[BatchOutcome]:
    """Run batches on ``workers`` local processes; yields outcomes as batches finish.

    on_progress(batch_id, iterations_done) and on_start(batch_id, worker_pid) are called
    from this (the driver's) thread. With one worker the batches run in this process
    (:func:`run_serial`). Each worker holds one batch at a time: when a worker process
    dies (killed, out of memory), only the batch it held is affected. It is run again on a
    fresh worker, :data:`RETRIES` time(s); a batch whose workers keep dying is reported
    failed, naming how they died. The other batches go on. Workers end when this process
    does, even by SIGKILL (antnav.runs.backends.lifeline).
    """
    if not tasks:
        return
    if workers <= 1:
        yield from run_serial(tasks, on_progress)
        return
    with LocalWorkers(workers) as pool:
        yield from pool.run(tasks, on_progress, on_start)


class LocalWorkers:
    """Local worker processes kept between calls of :meth:`run` (a context manager).

    A suite uses them for one call (:func:`run_local`); a study keeps them for all its
    trials, so the workers' start-up (spawn, imports, MuJoCo) is paid once.
    """

    def __init__(self, workers: int):
        self.workers = max(1, workers)
        self._context = multiprocessing.get_context(START_METHOD)
        self._pool: list[_Worker] = []

    def __enter__(self) -> LocalWorkers:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def _spawn(self) -> None:
        here, there = self._context.Pipe(duplex=True)
        process = self._context.Process(
            target=_worker_main, args=(there, os.getpid()), name="antnav-worker", daemon=True
        )
        process.start()
        there.close()
        self._pool.append(_Worker(process, here))

    def run(
        self,
        tasks: Sequence[BatchTask],
        on_progress: Callable[[int, int], None],
        on_start: Callable[[int, int], None] | None = None,
    ) -> Iterator[BatchOutcome]:
        """Run ``tasks`` on the workers (see :func:`run_local`); yields outcomes as they end.

        Interrupted (Ctrl-C, or the consumer stops iterating), the running batches are not
        waited for: their workers are terminated and the next call starts fresh ones.
        """
        if not tasks:
            return
        pool = self._pool
        waiting = collections.deque(tasks)
        tries: dict[int, int] = collections.Counter()
        size = max(1, min(self.workers, len(tasks)))
        spawns_left = size + (RETRIES + 1) * len(tasks)  # no endless respawning
        completed = False
        try:
            while len(pool) < size:
                self._spawn()
                spawns_left -= 1
            while waiting or any(w.task is not None for w in pool):
                for worker in pool:
                    if worker.task is None and waiting:
                        task = waiting.popleft()
                        tries[task.batch_id] += 1
                        worker.task = task
                        try:
                            worker.conn.send(task)
                        except OSError:  # died idle: found dead below, the task goes back
                            pass
                handles = [w.conn for w in pool] + [w.process.sentinel for w in pool]
                multiprocessing.connection.wait(handles, timeout=POLL_SECONDS)
                for worker in list(pool):
                    alive = True
                    try:
                        while worker.conn.poll():
                            message = worker.conn.recv()
                            if message[0] == "progress":
                                on_progress(message[1], message[2])
                            elif message[0] == "start":
                                if on_start is not None:
                                    on_start(message[1], message[2])
                            else:
                                worker.task = None
                                yield message[1]
                    except (EOFError, OSError):
                        alive = False
                    if alive and worker.process.is_alive():
                        continue
                    # The worker died: it may still have sent its last messages (read above).
                    pool.remove(worker)
                    worker.process.join()
                    worker.conn.close()
                    task = worker.task
                    if task is not None:
                        if tries[task.batch_id] <= RETRIES:
                            print(
                                f"antnav: the worker running batch {task.batch_id} died "
                                f"({_death(worker.process)}); running it again on a fresh "
                                "worker",
                                file=sys.stderr,
                            )
                            waiting.appendleft(task)
                        else:
                            yield BatchOutcome(
                                task.batch_id,
                                None,
                                f"the worker process running this batch died "
                                f"({_death(worker.process)}), {tries[task.batch_id]} times",
                            )
                    busy = sum(w.task is not None for w in pool)
                    if len(pool) < min(size, busy + len(waiting)) and spawns_left > 0:
                        self._spawn()
                        spawns_left -= 1
                if waiting and not pool:
                    # Workers cannot be started at all: fail what is left, once.
                    while waiting:
                        task = waiting.popleft()
                        yield BatchOutcome(task.batch_id, None, "no worker process could start")
            completed = True
        finally:
            if not completed:
                for worker in pool:
                    worker.process.terminate()
                self._stop()

    def close(self) -> None:
        """Ask the idle workers to stop and wait for them (≤ 10 s each, then kill)."""
        for worker in self._pool:
            with contextlib.suppress(OSError):
                worker.conn.send(None)
        self._stop()

    def _stop(self) -> None:
        for worker in self._pool:
            worker.process.join(timeout=10)
            if worker.process.is_alive():
                worker.process.kill()
                worker.process.join()
            worker.conn.close()
        self._pool.clear()


# Ray ----------------------------------------------------------------------------------
