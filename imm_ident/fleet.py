"""Calibration batches on Dask distributed (`imm-ident calibrate --scheduler`, `--jobs N`).

One task per recipe (`batch.MachineTask`: paths and recipe data), submitted to a
scheduler given by its address, or to an in-process `LocalCluster` of single-threaded
worker processes. Every worker warms the simulators' kernels once, when it joins
(`KernelWarmup`, a worker plugin: workers that join later get it too). A task that
raises is retried by the scheduler (`retries`); one that raised every time, or whose
worker died, comes back as that machine's failure. Results are yielded as they
complete. docs/fleet.md says how to start a cluster.

Importing this module imports distributed; `imm_ident.batch` imports it only for
a batch that runs on a cluster.
"""

from __future__ import annotations

import logging
import uuid
from typing import Iterator

from distributed import Client, LocalCluster, as_completed
from distributed.diagnostics.plugin import WorkerPlugin

from imm_ident.batch import MachineResult, MachineTask, _failure, crash_text, run_task
from imm_ident.errors import BadInput

#: how long the client waits for a scheduler to answer [s]
CONNECT_TIMEOUT = 20
#: warm-ups done in this process (one per worker: `warm_kernels` does its work once)
WARMUPS = 0
_WARMED: list[str] = []


def warm_kernels() -> list[str]:
    """Load (or compile, where no cache fits) the simulators' kernels in this process,
    once: `imm_ident.sim.warm_kernels`. Returns what was warmed; a second call in the
    same process does nothing and returns the same."""
    global WARMUPS
    if WARMUPS:
        return _WARMED
    WARMUPS += 1
    from imm_ident.sim import warm_kernels as warm

    warm()
    _WARMED[:] = ["servo", "valve"]
    return _WARMED


class KernelWarmup(WorkerPlugin):
    """Warms the kernels once per worker, when the plugin is set up on it (a batch that
    registers it again on a warm worker costs nothing)."""

    name = "imm-ident-kernel-warmup"

    def setup(self, worker) -> None:
        worker.imm_ident_warmed = warm_kernels()  # noqa: B010 (read back by the tests)


def _client(scheduler: str | None, workers: int) -> tuple[Client, LocalCluster | None]:
    if scheduler is None:
        # single-threaded workers: a fit is single-threaded Python (and distributed's
        # nanny starts each worker with one BLAS thread)
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                               silence_logs=logging.ERROR)
        return Client(cluster), cluster
    try:
        return Client(scheduler, timeout=CONNECT_TIMEOUT), None
    except (OSError, TimeoutError, ValueError) as exc:
        raise BadInput(f"cannot reach the Dask scheduler at {scheduler}: {exc}") from None


def dask_results(tasks: list[MachineTask], *, scheduler: str | None, workers: int, retries: int) -> Iterator[MachineResult]:
    """Run `tasks` on a cluster; yield each machine's result as it completes."""
    if not tasks:
        return
    client, cluster = _client(scheduler, workers)
    try:
        client.register_plugin(KernelWarmup())
        batch = uuid.uuid4().hex[:8]
        futures = {client.submit(run_task, t, key=f"imm-ident-calibrate-{t.machine}-{batch}-{i}", retries=retries,
                                 pure=False): t for i, t in enumerate(tasks)}
        for fut in as_completed(futures):
            task = futures.pop(fut)
            if fut.status == "finished":
                yield fut.result()
            else:  # raised on every attempt, or its worker died
                yield _failure(task, crash_text(fut.exception(), retries + 1), 1)
            fut.release()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
