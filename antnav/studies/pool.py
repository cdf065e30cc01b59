"""Workers kept for a whole study: one local process pool (or one Ray instance) for every
batch of every trial, so a study pays the workers' start-up (spawn, imports, MuJoCo) once,
not once per suite of each wave.

The batches and their outcomes are those of :mod:`antnav.runs.backends`; only the pool's
lifetime differs from :func:`antnav.runs.backends.run_local`, which starts a pool per call.
"""

from __future__ import annotations

import concurrent.futures as cf
import multiprocessing
import traceback
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures.process import BrokenProcessPool

from antnav.runs import backends


class StudyWorkers:
    """Run batches over ``workers`` processes kept until :meth:`close` (a context manager).

    backend "local": one worker runs batches in this process; more start a spawn pool on
    first use. backend "ray": Ray is started once (or joined at ``address``) and shut down
    at :meth:`close` when it was started here.
    """

    def __init__(self, backend: str, workers: int, address: str | None = None):
        backends.check_backend(backend)
        self.backend = backend
        self.workers = max(1, workers)
        self.address = address
        self._executor = None
        self._queue = None
        self._ray_started = False

    def __enter__(self) -> StudyWorkers:
        return self

    def __exit__(self, *exc) -> None:
        self.close(completed=exc[0] is None)

    def run(
        self, tasks: Sequence[backends.BatchTask], on_progress: Callable[[int, int], None]
    ) -> Iterator[backends.BatchOutcome]:
        """Yield one outcome per task as batches finish; on_progress(batch_id, iterations)."""
        if not tasks:
            return
        if self.backend == "ray":
            self._start_ray()
            yield from backends.run_ray(tasks, self.workers, on_progress, address=self.address)
            return
        if self.workers <= 1:
            yield from backends.run_serial(tasks, on_progress)
            return
        executor = self._pool()
        futures = {executor.submit(backends._local_task, task): task for task in tasks}
        pending = set(futures)
        completed = broken = False
        try:
            while pending:
                done, pending = cf.wait(
                    pending, timeout=backends._POLL_SECONDS, return_when=cf.FIRST_COMPLETED
                )
                backends._drain(self._queue, on_progress)
                for future in done:
                    try:
                        yield future.result()
                    except Exception as error:  # a worker died (killed, out of memory, ...)
                        broken = broken or isinstance(error, BrokenProcessPool)
                        text = traceback.format_exc(limit=2).strip()
                        yield backends.BatchOutcome(futures[future].batch_id, None, text)
            backends._drain(self._queue, on_progress)
            completed = True
        finally:
            if not completed or broken:
                # A broken pool runs nothing more: the next call starts a new one.
                self.close(completed=False)

    def _pool(self):
        if self._executor is None:
            context = multiprocessing.get_context(backends.START_METHOD)
            self._queue = context.Queue()
            self._executor = cf.ProcessPoolExecutor(
                max_workers=self.workers,
                mp_context=context,
                initializer=backends._init_local_worker,
                initargs=(self._queue,),
            )
        return self._executor

    def _start_ray(self) -> None:
        import ray

        if not ray.is_initialized():
            if self.address is None:
                ray.init(
                    num_cpus=self.workers,
                    include_dashboard=False,
                    logging_level="warning",
                    log_to_driver=False,
                )
            else:
                ray.init(address=self.address, logging_level="warning", log_to_driver=False)
            self._ray_started = True

    def close(self, completed: bool = True) -> None:
        """Stop the workers; when not ``completed`` (interrupted), without waiting for them."""
        if self._executor is not None:
            if not completed:
                # ProcessPoolExecutor has no public terminate before Python 3.14.
                for process in list(getattr(self._executor, "_processes", {}).values()):
                    process.terminate()
            self._executor.shutdown(wait=completed, cancel_futures=True)
            self._queue.close()
            self._executor = self._queue = None
        if self._ray_started:
            import ray

            ray.shutdown()
            self._ray_started = False
