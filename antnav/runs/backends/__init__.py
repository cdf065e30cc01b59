"""Where batches run: worker processes on this machine (:mod:`.local`), or a Ray cluster
(:mod:`.ray_cluster`).

A batch is sent as plain data (its RunSpecs, :mod:`.batch_task`); each worker builds its
own worlds (composer environments cannot be pickled) and brain, and sends back RunResults.
Workers report progress (iterations done per batch), which the driver drains.
Results never depend on the backend: a run's numbers depend only on its spec.
"""

from __future__ import annotations

from antnav.runs.backends.batch_task import (
    RETRIES,
    BatchOutcome,
    BatchTask,
    execute_batch,
)
from antnav.runs.backends.local import (
    START_METHOD,
    LocalWorkers,
    default_workers,
    run_local,
    run_serial,
)
from antnav.runs.backends.ray_cluster import (
    RayUnavailable,
    ray_instance,
    ray_temp_root,
    run_ray,
)

__all__ = [
    "BACKENDS",
    "RETRIES",
    "START_METHOD",
    "BatchOutcome",
    "BatchTask",
    "LocalWorkers",
    "RayUnavailable",
    "check_backend",
    "default_workers",
    "execute_batch",
    "ray_instance",
    "ray_temp_root",
    "run_local",
    "run_ray",
    "run_serial",
]

BACKENDS = ("local", "ray")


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
        ray_temp_root()  # refused here, before anything is written, not when Ray starts
