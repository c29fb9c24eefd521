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

import time
from typing import Optional, Sequence

from ..errors import PipelineError
from ..progress import Progress, time_left
from ..views import View
from .matchers import BYTES_PER_TILE_PIXEL, Matcher, MatcherSpec, MatchResult
from .tile_tasks import WorkFolder, assemble, match_tile, source_window, tile_tasks

TILE_HW = (384, 768)

__all__ = ["TILE_HW", "tile_size_for_memory", "source_window", "estimate_height_map", "estimate_all"]


def tile_size_for_memory(max_memory_gb: float, tile_hw=TILE_HW,
                         bytes_per_pixel: float = BYTES_PER_TILE_PIXEL) -> tuple[int, int]:
    """Shrink the tile (halving) until its matching fits in half of ``max_memory_gb`` (the other
    half holds the images, height maps and points)."""
    th, tw = tile_hw
    budget = max_memory_gb * 1024**3 * 0.5
    while th * tw * bytes_per_pixel > budget and th > 64:
        th, tw = th // 2, tw // 2
    return th, tw


def estimate_height_map(ref: View, sources: Sequence[View], heights: tuple[float, float],
                        matcher: Matcher, tile_hw=TILE_HW,
                        progress: Optional[Progress] = None) -> tuple[MatchResult, int]:
    """(the full view's :class:`MatchResult`, number of tiles) of ``ref``, in-process.

    ``matcher``: a :mod:`.matchers` matcher (GCCC or the network), called on every tile."""
    tasks = [t for t in tile_tasks([ref, *sources], heights, tile_hw) if t.view_index == 0]
    result = estimate_all([ref, *sources], heights, matcher, tile_hw, progress, tasks=tasks)
    return result[0], len(tasks)


def estimate_all(views: Sequence[View], heights: tuple[float, float], matcher: Matcher, tile_hw=TILE_HW,
                 progress: Optional[Progress] = None, work: Optional[WorkFolder] = None,
                 client=None, spec: Optional[MatcherSpec] = None, tasks=None,
                 assemble_maps: bool = True) -> Optional[list[MatchResult]]:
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
        for n, task in enumerate(pending):
            progress.check()
            left = time_left(time.perf_counter() - t0, n, len(pending))
            progress((done + n) / len(tasks), f"tile {done + n + 1} of {len(tasks)} (height map {task.view_index + 1} "
                                              f"of {len(views)}){', ' + left if left else ''}")
            arrays = match_tile(task, matcher)
            if work is not None:
                work.save(task, arrays)
            else:
                results[(task.view_index, task.tile_index)] = arrays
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
