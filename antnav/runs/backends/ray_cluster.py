"""The Ray backend: batches as Ray tasks, on a local instance or a cluster.

A local instance's files and processes go with the suite that started it, even by SIGKILL
(antnav.runs.backends.guardian); its folder is short enough for Ray's socket paths.
"""

from __future__ import annotations

import contextlib
import os
import sys
import traceback
from collections.abc import Callable, Iterator, Sequence

from antnav.errors import AntnavError
from antnav.runs.backends.batch_task import (
    POLL_SECONDS,
    RETRIES,
    BatchOutcome,
    BatchTask,
    execute_batch,
)


class RayUnavailable(AntnavError, RuntimeError):
    """Ray is not installed (``pip install antnav[ray]``), or cannot start a local instance
    here; the message says why."""


#: Ray's longest socket path below its temporary folder,
#: ``/session_<date>_<time>_<µs>_<pid>/sockets/plasma_store``: 62 bytes with a 5-digit pid,
#: 64 with the longest pids (7 digits).
RAY_SOCKET_SUFFIX = 64
#: The longest AF_UNIX socket path Ray accepts (bytes; 108 less the terminating NUL).
AF_UNIX_MAX = 107
#: Where a local Ray instance's folder goes when the user's TMPDIR is too long for it.
SHORT_TEMP_ROOTS = ("/tmp",)
_RAY_FOLDER = "antnav-ray-xxxxxxxx"  # the shape of tempfile.mkdtemp(prefix="antnav-ray-")


def ray_temp_root() -> str:
    """The folder a local Ray instance's temporary folder goes under: TMPDIR when Ray's
    socket paths fit below it (:data:`AF_UNIX_MAX`), else the first short, writable one of
    :data:`SHORT_TEMP_ROOTS` (the instance's folder is removed when it ends, see
    :class:`_RayGuard`); RayUnavailable naming TMPDIR when there is none."""
    import tempfile

    def fits(root: str) -> bool:
        folder = os.path.join(root, _RAY_FOLDER)
        return len(os.fsencode(folder)) + RAY_SOCKET_SUFFIX <= AF_UNIX_MAX

    user = tempfile.gettempdir()
    for root in (user, *SHORT_TEMP_ROOTS):
        if fits(root) and os.path.isdir(root) and os.access(root, os.W_OK | os.X_OK):
            return root
    room = AF_UNIX_MAX - RAY_SOCKET_SUFFIX - len(_RAY_FOLDER) - 1
    raise RayUnavailable(
        f"--backend ray: TMPDIR {user} is too long for Ray's socket paths (at most "
        f"{AF_UNIX_MAX} bytes, so a temporary folder of at most {room} characters) and "
        f"{', '.join(SHORT_TEMP_ROOTS)} cannot be used; set TMPDIR to a short folder"
    )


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
    (no dashboard) and shuts it down at the end. Cluster nodes need antnav installed; the
    folders of the tasks' user controllers travel to them (``runtime_env`` ``py_modules``,
    :func:`antnav.runs.controllers.user_module_dirs`), and each worker checks their digest
    before stepping (a batch whose source differs fails, naming the controller). A local
    instance shares this machine's files, so nothing is sent to it.
    """
    try:
        import ray
        from ray.util.queue import Empty, Queue
    except ImportError as error:
        raise RayUnavailable(
            f"--backend ray needs Ray: pip install 'antnav[ray]' ({error})"
        ) from None
    modules = []
    if address is not None:
        from antnav.runs.controllers import user_module_dirs

        modules = user_module_dirs([spec for task in tasks for spec in task.specs])
    with ray_instance(workers, address, modules):
        yield from _run_ray_tasks(ray, Queue, Empty, tasks, on_progress)


def _run_ray_tasks(ray, Queue, Empty, tasks, on_progress) -> Iterator[BatchOutcome]:
    """The batches as Ray tasks on the initialised instance; outcomes as they finish."""
    progress_queue = Queue(actor_options={"num_cpus": 0})
    # A batch whose worker dies is retried once (RETRIES), as on the local backend.
    remote = ray.remote(num_cpus=1, max_retries=RETRIES)(_ray_task)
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
        ready, pending = ray.wait(pending, num_returns=1, timeout=POLL_SECONDS)
        drain()
        for ref in ready:
            task = refs[ref]
            try:
                yield ray.get(ref)
            except Exception:  # the task's worker died
                yield BatchOutcome(task.batch_id, None, traceback.format_exc(limit=2).strip())
    drain()


@contextlib.contextmanager
def ray_instance(workers: int, address: str | None = None, py_modules: Sequence[str] = ()):
    """Ray, initialised for the ``with`` block: joined at ``address``, or a local instance of
    ``workers`` CPUs (no dashboard) whose files and processes go with it (:class:`_RayGuard`).
    Nothing is done when Ray is already initialised (the caller owns that instance).
    py_modules: local folders (or module files) the cluster's workers import from (the
    job's ``runtime_env``); only with ``address``.
    """
    import ray

    if ray.is_initialized():
        yield
        return
    guard = None
    if address is None:
        guard = _RayGuard()
        try:
            ray.init(
                num_cpus=max(1, workers),
                include_dashboard=False,
                logging_level="warning",
                log_to_driver=False,
                _temp_dir=guard.temp_dir,
            )
        except BaseException:
            guard.close()
            raise
    else:
        runtime_env = {"py_modules": list(py_modules)} if py_modules else None
        ray.init(
            address=address,
            logging_level="warning",
            log_to_driver=False,
            runtime_env=runtime_env,
        )
    try:
        yield
    finally:
        ray.shutdown()
        if guard is not None:
            guard.close()


class _RayGuard:
    """A local Ray instance's temporary folder and guardian (antnav.runs.backends.guardian).

    Every process Ray starts inherits a token in its environment; the guardian kills
    them all and removes the folder when this process ends, even by SIGKILL. The folder
    is short (Ray's socket paths must stay under 108 characters): under TMPDIR, or under
    /tmp when TMPDIR is too long for them (:func:`ray_temp_root`).
    """

    def __init__(self):
        import secrets
        import subprocess
        import tempfile

        from antnav.runs.backends.guardian import TOKEN_VARIABLE

        self.temp_dir = tempfile.mkdtemp(prefix="antnav-ray-", dir=ray_temp_root())
        self.token = secrets.token_hex(8)
        self._variable = TOKEN_VARIABLE
        self._process = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "antnav.runs.backends.guardian",
                self.token,
                str(os.getpid()),
                self.temp_dir,
            ],
            stdin=subprocess.PIPE,
            start_new_session=True,  # a Ctrl-C to the suite's group must not stop it first
            close_fds=True,
        )
        self._previous = {name: os.environ.get(name) for name in (TOKEN_VARIABLE, "RAY_TMPDIR")}
        os.environ[TOKEN_VARIABLE] = self.token
        os.environ["RAY_TMPDIR"] = self.temp_dir  # where Ray puts files outside the session

    def close(self) -> None:
        """Restore the environment, let the guardian sweep, and wait for it (≤ 60 s)."""
        for name, value in self._previous.items():
            if value is None:
                os.environ.pop(name, None)
            else:
                os.environ[name] = value
        with contextlib.suppress(OSError):
            self._process.stdin.close()
        try:
            self._process.wait(timeout=60)
        except Exception:
            self._process.kill()
