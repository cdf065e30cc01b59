"""Workers kept for a whole study: one local process pool (or one Ray instance) for every
batch of every trial, so a study pays the workers' start-up (spawn, imports, MuJoCo) once,
not once per suite of each wave.

The batches and their outcomes are those of :mod:`antnav.runs.backends`; only the pool's
lifetime differs from :func:`antnav.runs.backends.run_local`, which starts a pool per call.
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator, Sequence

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
        self._local: backends.LocalWorkers | None = None
        self._ray: contextlib.ExitStack | None = None

    def __enter__(self) -> StudyWorkers:
        return self

    def __exit__(self, *exc) -> None:
        self.close(completed=exc[0] is None)

    def run(
        self, tasks: Sequence[backends.BatchTask], on_progress: Callable[[int, int], None]
    ) -> Iterator[backends.BatchOutcome]:
        """Yield one outcome per task as batches finish; on_progress(batch_id, iterations).

        A worker that dies costs only its batch (retried once, as in a suite); an
        interrupted call leaves no worker running and the next call starts fresh ones.
        """
        if not tasks:
            return
        if self.backend == "ray":
            if self._ray is None:
                self._ray = contextlib.ExitStack()
                self._ray.enter_context(backends.ray_instance(self.workers, self.address))
            yield from backends.run_ray(tasks, self.workers, on_progress, address=self.address)
            return
        if self.workers <= 1:
            yield from backends.run_serial(tasks, on_progress)
            return
        if self._local is None:
            self._local = backends.LocalWorkers(self.workers)
        yield from self._local.run(tasks, on_progress)

    def close(self, completed: bool = True) -> None:
        """Stop the workers (a Ray instance started here too); ``completed`` is kept for
        callers: an interrupted run has already stopped its local workers."""
        if self._local is not None:
            self._local.close()
            self._local = None
        if self._ray is not None:
            self._ray.close()
            self._ray = None
