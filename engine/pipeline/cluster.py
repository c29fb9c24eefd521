"""Scale-out on ``dask.distributed``: a local cluster of worker processes, or an existing one.

``scheduler``: None or "" runs in-process; "local" starts a ``LocalCluster`` with a worker
process per core, "local:N" with N; any other string is the address of a running scheduler
("tcp://host:8786"; a Slurm or PBS cluster through dask-jobqueue is one). Each worker runs
one task at a time with the cores shared out between workers (PyTorch's threads), loads the
matcher once (:func:`.tile_tasks.cached_matcher`) and writes its tiles to the work folder, which must
lie on storage every worker sees.

Inside QGIS ``sys.executable`` is QGIS itself: the local workers are started with the
interpreter of QGIS's Python (:func:`..requirements.python_executable`). Every worker imports
the plugin as ``tcsatmvs``: local ones through the preload :mod:`.worker_setup`; for the workers
of an existing cluster, start them with ``dask worker <address> --preload
<plugin folder>/engine/pipeline/worker_setup.py`` (the same plugin version and packages as the
client).
"""
from __future__ import annotations

import contextlib
import multiprocessing
import os
import sys
import time
from typing import Iterator, Optional, Sequence

from ..errors import PipelineError
from ..progress import Progress, time_left
from ..requirements import python_executable, require
from .matchers import MatcherSpec
from .tile_tasks import TileTask, WorkFolder, run_tile_task

WORKER_SETUP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "worker_setup.py")
PLUGIN_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(WORKER_SETUP)))
#: distributed starts its workers with MALLOC_TRIM_THRESHOLD_=65536, which also fixes glibc's mmap
#: threshold at 128 KiB: every numpy temporary over it is then a fresh mapping whose pages fault
#: in, and the RPC arithmetic of a tile (monomials, Newton steps, warps) ran 5–10 × slower in a
#: worker (a GCCC tile 1.31 s against 0.46 s in-process); unset, the workers allocate as any process
KEEP_MALLOC = "distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_"
#: how long to wait for an existing scheduler, seconds
CONNECT_TIMEOUT_S = 20


def parse_scheduler(scheduler: Optional[str]) -> Optional[tuple[str, Optional[int]]]:
    """None (in-process), ("local", N or None for a worker per core) or ("address", None)."""
    if scheduler is None or not str(scheduler).strip():
        return None
    s = str(scheduler).strip()
    if s == "local":
        return "local", None
    if s.startswith("local:"):
        n = s[len("local:"):]
        if not n.isdigit() or int(n) < 1:
            raise PipelineError(f"scheduler {scheduler!r}: 'local:N' needs a whole number of workers N ≥ 1")
        return "local", int(n)
    if "://" not in s and ":" not in s:
        raise PipelineError(f"scheduler {scheduler!r}: give 'local', 'local:N' or a scheduler address "
                            "such as tcp://host:8786")
    return "address", None


@contextlib.contextmanager
def open_client(scheduler: Optional[str]) -> Iterator:
    """A ``distributed.Client`` for ``scheduler`` (None: yields None); a local cluster started here
    is shut down on leaving."""
    kind = parse_scheduler(scheduler)
    if kind is None:
        yield None
        return
    require("distributed", "matching on a dask cluster (SCHEDULER)")
    from distributed import Client, LocalCluster

    if kind[0] == "address":
        try:
            client = Client(scheduler, timeout=CONNECT_TIMEOUT_S)
        except (OSError, TimeoutError) as exc:
            raise PipelineError(f"cannot reach the dask scheduler at {scheduler} ({exc})") from None
        try:
            yield client
        finally:
            client.close()
        return
    n = kind[1] or max(1, os.cpu_count() or 1)
    exe = python_executable()
    if os.path.abspath(exe) != os.path.abspath(sys.executable or ""):
        multiprocessing.set_executable(exe)  # inside QGIS: real Python workers, not QGIS again
    # each task (a tile) runs on one thread, as in-process: a worker of k cores runs k tiles side by side
    threads = max(1, (os.cpu_count() or 1) // n)
    env = {"OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1", "TCSATMVS_PLUGIN_ROOT": PLUGIN_ROOT}
    import dask

    with dask.config.set({KEEP_MALLOC: None}), \
            LocalCluster(n_workers=n, threads_per_worker=threads, processes=True, dashboard_address=None,
                         preload=[WORKER_SETUP], env=env, silence_logs=40) as cluster, Client(cluster) as client:
        yield client


def run_on_cluster(client, tasks: Sequence[TileTask], spec: MatcherSpec, work: WorkFolder,
                   progress: Progress, done: int = 0, total: Optional[int] = None) -> None:
    """Run ``tasks`` as futures of ``client`` (their tiles land in ``work``); progress counts
    completed tasks; a cancellation cancels the futures and raises InterruptedError; a task's
    error is raised here (the first one)."""
    from distributed import as_completed

    total = total or len(tasks)
    futures = [client.submit(run_tile_task, t, spec, work.path, pure=False,
                             key=f"tcsatmvs-tile-{work.key[:12]}-v{t.view_index}-t{t.tile_index}")
               for t in tasks]
    t0 = time.perf_counter()
    try:
        for n, future in enumerate(as_completed(futures), start=1):
            future.result()  # re-raises a worker's error
            progress.check()
            left = time_left(time.perf_counter() - t0, n, len(futures))
            progress((done + n) / total, f"{done + n} of {total} tiles matched on the cluster"
                                         f"{', ' + left if left else ''}")
        progress.check()
    except BaseException:
        client.cancel(futures)
        raise
