"""Height maps per reference view, tile by tile, with bounded memory, in-process or on a cluster.

Every view serves as reference in turn, the others as sources. The reference image is cut
into tiles (default 384 x 768, 5 % overlap, as the paper does for ZY-3 scenes); each tile reads
only the source windows its rays can reach (the tile's border projected at the lowest and
highest height) and uses the RPCs cropped to those windows. Overlaps are trimmed so that the
tile cores cover the image exactly once. Each (view, tile) is a task (:mod:`.tile_tasks`): run here
one after the other, or as ``dask.distributed`` tasks (:mod:`.cluster`); with a work folder the
finished tiles are kept on disk and a resumed run reuses them.

Shapes: height maps (rows, cols) float32 of the full view, NaN = no height; pixel convention
RPC native.
"""
from __future__ import annotations

import contextlib
import itertools
import os
import time
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait
from typing import Iterator, Optional, Sequence

from ..errors import PipelineError
from ..progress import Progress, time_left
from ..views import View
from .matchers import BYTES_PER_TILE_PIXEL, Matcher, MatcherSpec, MatchResult
from .tile_tasks import WorkFolder, assemble, match_tile, source_window, tile_tasks

TILE_HW = (384, 768)

__all__ = ["TILE_HW", "tile_size_for_memory", "tile_parallelism", "one_torch_thread", "match_tiles", "source_window",
           "estimate_height_map", "estimate_all"]


def tile_size_for_memory(max_memory_gb: float, tile_hw=TILE_HW,
                         bytes_per_pixel: float = BYTES_PER_TILE_PIXEL) -> tuple[int, int]:
    """Shrink the tile (halving) until its matching fits in half of ``max_memory_gb`` (the other
    half holds the images, height maps and points)."""
    th, tw = tile_hw
    budget = max_memory_gb * 1024**3 * 0.5
    while th * tw * bytes_per_pixel > budget and th > 64:
        th, tw = th // 2, tw // 2
    return th, tw


def tile_parallelism(max_memory_gb: float, tile_hw: tuple[int, int], bytes_per_pixel: float,
                     cores: Optional[int] = None) -> int:
    """How many tiles in-process matching runs at once: a core each, as many as half of
    ``max_memory_gb`` holds (the tile's size is :func:`tile_size_for_memory`'s, whatever this)."""
    cores = cores or os.cpu_count() or 1
    fits = int(max_memory_gb * 1024**3 * 0.5 // (tile_hw[0] * tile_hw[1] * bytes_per_pixel))
    return max(1, min(cores, fits))


@contextlib.contextmanager
def one_torch_thread() -> Iterator[None]:
    """torch's intra-op threads set to one inside the block (then restored): a tile's sums then
    round the same way whatever the machine, the number of tiles at once or the worker that runs
    it (oneDNN's convolutions, the network's features, split their sums by the thread count)."""
    try:
        import torch
    except ImportError:
        yield
        return
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        yield
    finally:
        torch.set_num_threads(before)


def match_tiles(tasks: Sequence, matcher: Matcher, parallel: int, progress: Progress) -> Iterator[tuple]:
    """(task, arrays) of every task as it is matched (:func:`.tile_tasks.match_tile`), ``parallel``
    at a time on threads of this process, each tile on one torch thread (torch, numpy and GDAL
    release the GIL in their work). A cancellation is asked as each tile finishes: the finished
    ones are given, the running ones finish unused, none starts, InterruptedError is raised."""
    with one_torch_thread():
        if parallel <= 1 or len(tasks) <= 1:
            for task in tasks:
                progress.check()
                yield task, match_tile(task, matcher)
            return
        with ThreadPoolExecutor(max_workers=parallel, thread_name_prefix="tcsatmvs-tile") as pool:
            queue = iter(tasks)
            running = {}
            try:
                for task in itertools.islice(queue, parallel):
                    running[pool.submit(match_tile, task, matcher)] = task
                while running:
                    ready, _ = wait(running, return_when=FIRST_COMPLETED)
                    for future in ready:
                        task = running.pop(future)
                        yield task, future.result()  # a tile's error is raised here; a finished tile is kept
                        progress.check()
                        nxt = next(queue, None)
                        if nxt is not None:
                            running[pool.submit(match_tile, nxt, matcher)] = nxt
            finally:
                for future in running:
                    future.cancel()


def estimate_height_map(ref: View, sources: Sequence[View], heights: tuple[float, float],
                        matcher: Matcher, tile_hw=TILE_HW,
                        progress: Optional[Progress] = None, max_memory_gb: float = 4.0) -> tuple[MatchResult, int]:
    """(the full view's :class:`MatchResult`, number of tiles) of ``ref``, in-process, tiles side by
    side within ``max_memory_gb`` (:func:`tile_parallelism`).

    ``matcher``: a :mod:`.matchers` matcher (GCCC or the network), called on every tile."""
    tasks = [t for t in tile_tasks([ref, *sources], heights, tile_hw) if t.view_index == 0]
    parallel = tile_parallelism(max_memory_gb, tile_hw, getattr(matcher, "bytes_per_tile_pixel", BYTES_PER_TILE_PIXEL))
    result = estimate_all([ref, *sources], heights, matcher, tile_hw, progress, tasks=tasks, parallel=parallel)
    return result[0], len(tasks)


def estimate_all(views: Sequence[View], heights: tuple[float, float], matcher: Matcher, tile_hw=TILE_HW,
                 progress: Optional[Progress] = None, work: Optional[WorkFolder] = None,
                 client=None, spec: Optional[MatcherSpec] = None, tasks=None,
                 assemble_maps: bool = True, parallel: int = 1) -> Optional[list[MatchResult]]:
    """The :class:`MatchResult` of every view as reference (the others as sources).

    Args:
        matcher: the matcher tiles are run with in-process.
        work: keep each finished tile in this work folder (opened by the caller), and reuse the
            tiles already there.
        client: a ``distributed.Client``: the tiles not yet in ``work`` run as its tasks, with
            the matcher ``spec`` builds on each worker (``work`` is then required: the workers
            write the tiles there). None: in-process.
        tasks: only these tasks (:func:`.tile_tasks.tile_tasks`); the result then has an entry per
            view with tasks, in view order.
        assemble_maps: False: leave the tiles in ``work`` (:func:`.tile_tasks.tiles_to_rasters` makes
            rasters of them) and return None, holding no whole map in memory.
        parallel: in-process, how many tiles are matched at once (:func:`match_tiles`; each on
            one torch thread, so the result does not depend on it).
    """
    if len(views) < 2:
        raise PipelineError("at least two views are needed")
    progress = progress or Progress()
    tasks = tile_tasks(views, heights, tile_hw) if tasks is None else list(tasks)
    pending = [t for t in tasks if work is None or not work.done(t)]
    done = len(tasks) - len(pending)
    if done:
        progress(done / len(tasks), f"{done} of {len(tasks)} tiles reused from {work.path}")
    results: dict[tuple[int, int], Optional[dict]] = {}
    if client is not None:
        from .cluster import run_on_cluster

        if work is None or spec is None:
            raise PipelineError("matching on a cluster needs a work folder and a matcher spec")
        run_on_cluster(client, pending, spec, work, progress, done, len(tasks))
    else:
        t0 = time.perf_counter()
        if pending:
            progress(done / len(tasks), f"tile {done + 1} of {len(tasks)} (height map {pending[0].view_index + 1} "
                                        f"of {len(views)}), {parallel} at a time")
        for n, (task, arrays) in enumerate(match_tiles(pending, matcher, parallel, progress), start=1):
            if work is not None:
                work.save(task, arrays)
            else:
                results[(task.view_index, task.tile_index)] = arrays
            left = time_left(time.perf_counter() - t0, n, len(pending))
            progress((done + n) / len(tasks), f"tile {done + n} of {len(tasks)} matched (height map "
                                              f"{task.view_index + 1} of {len(views)}){', ' + left if left else ''}")
        progress(1.0)
    progress.check()
    if not assemble_maps:
        if work is None:
            raise PipelineError("tiles left unassembled need a work folder")
        return None
    out = []
    for i, v in enumerate(views):
        mine = [t for t in tasks if t.view_index == i]
        if not mine:
            continue
        arrays = [results[(t.view_index, t.tile_index)] if (t.view_index, t.tile_index) in results
                  else work.load(t) for t in mine]
        out.append(assemble(v, mine, arrays))
    return out
