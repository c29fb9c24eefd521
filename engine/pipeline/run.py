"""The pipeline's entry points, each a composition of the stages of :mod:`.stages`:

    reconstruct_dsm      = fuse ∘ estimate ∘ orient     views → DSM (and its optional products)
    estimate_height_maps = estimate ∘ orient            views → height maps in a folder
    fuse_height_maps     = fuse ∘ read_height_maps      height maps (edited or not) → DSM

Each checks its outputs and packages before any work (:func:`.preflight.preflight`), opens the
dask client its :class:`.settings.RunSettings` asks for, holds GDAL's block cache within the
memory bound, writes its outputs atomically (complete or absent), writes its
:class:`.summary.RunSummary` as JSON and returns it. ``progress`` is a
:class:`..progress.Progress` (a report callback and ``is_canceled``) or a bare
``progress(fraction 0–1, message)`` callback; a cancellation raises ``InterruptedError`` and
leaves no output.
"""
from __future__ import annotations

import contextlib
import os
import shutil
from typing import Optional, Sequence, Union

from ..atomic import atomic_write_text
from ..fusion.fuse_maps import write_height_maps
from ..geotiff import gdal_cache_limit
from ..progress import Progress, ReportFn, RunLog
from .cluster import open_client, parse_scheduler
from .preflight import preflight
from .run_report import write_run_report
from .saved_maps import SUMMARY_NAME, read_height_maps
from .settings import FusionSettings, MatcherSettings, OrientationSettings, Outputs, RunSettings
from .stages import RunContext, estimate, fuse, maps_on_map, orient_and_choose, save_adapted
from .summary import RunSummary, ViewRecord
from .tile_tasks import WorkFolder

ProgressLike = Union[Progress, ReportFn, None]


def default_work_folder(output: str) -> str:
    """The work folder of a run writing ``output`` when none is given: ``.<name>.work`` beside it
    (the same output resumes from it; it is removed once the run succeeds)."""
    output = os.path.abspath(output)
    return os.path.join(os.path.dirname(output), f".{os.path.basename(output)}.work")


@contextlib.contextmanager
def _running(run: RunSettings, work_path: str):
    """The :class:`.stages.RunContext` of a run: its dask client up (a cluster that cannot be
    reached fails here, before any work) and GDAL's block cache within the memory bound. Once the
    run succeeds its work folder is removed, unless the user gave it (``run.work_folder``); a
    failed or canceled run keeps it, to resume from."""
    parse_scheduler(run.scheduler)
    with open_client(run.scheduler) as client, gdal_cache_limit(run.cache_bytes):
        yield RunContext(run, work_path, client)
    if not run.work_folder:
        WorkFolder(work_path).remove()


def summary_path(out_dsm: str, outputs: Outputs) -> str:
    """Where a DSM run's JSON summary goes: ``outputs.summary``, else ``<DSM stem>.json`` beside it."""
    return outputs.summary or os.path.splitext(out_dsm)[0] + ".json"


def report_path(out_dsm: str, outputs: Outputs) -> str:
    """Where a DSM run's HTML report goes: ``outputs.report``, else ``<DSM stem>_report.html``."""
    return outputs.report or os.path.splitext(out_dsm)[0] + "_report.html"


def _finish(summary: RunSummary, out_dsm: str, outputs: Outputs, log: RunLog, command: Optional[str]) -> None:
    """The summary (with the peak memory) and the report with its log, each atomically."""
    summary.peak_memory_mb = peak_memory_mb()
    atomic_write_text(summary_path(out_dsm, outputs), summary.to_json())
    write_run_report(summary, report_path(out_dsm, outputs), command, log.text())


def peak_memory_mb() -> dict:
    """{"process": the largest resident memory of this process (MB), "workers": of its finished
    child processes, where any}."""
    import resource

    own = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # kB on Linux
    children = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    return {"process": round(own, 1), **({"workers": round(children, 1)} if children else {})}


def reconstruct_dsm(views: Sequence[str], out_dsm: str, matcher: MatcherSettings = MatcherSettings(),
                    fusion: FusionSettings = FusionSettings(), orientation: OrientationSettings = OrientationSettings(),
                    run: RunSettings = RunSettings(), outputs: Outputs = Outputs(),
                    progress: ProgressLike = None) -> RunSummary:
    """Reconstruct a DSM from two or more views with RPCs and write it to ``out_dsm`` (GeoTIFF,
    tiled, DEFLATE, nodata −9999, overviews), its summary (``.json``) and its HTML report with
    the run's log beside it (:func:`summary_path`, :func:`report_path`).

    Args:
        views: image paths (each with an RPC GDAL can read, or a sidecar beside it).
        out_dsm: the GeoTIFF to write.
        matcher: which matcher, device, weights and adaptation (default "auto": the better matcher
            for the reference view's GSD).
        fusion: consistency filter, aggregation, cell and CRS of the DSM.
        orientation: the reference, the height range and the orientation of the RPCs.
        run: memory bound, scheduler, work folder, the command recorded in the report.
        outputs: the optional products (points, height maps, height maps on the map, adapted weights).
        progress: a :class:`..progress.Progress` or a ``progress(fraction, message)`` callback.
    Returns:
        the run's :class:`.summary.RunSummary` (views, reference, height range, matcher, points,
        completeness, timings).
    """
    log = RunLog(Progress.of(progress))
    progress = log.progress()
    preflight([("DSM", out_dsm), ("point cloud", outputs.points), ("adapted model", outputs.adapted_model),
               ("summary", outputs.summary), ("report", outputs.report)],
              [("height maps folder", outputs.height_maps), ("work folder", run.work_folder),
               ("height maps on the map folder", outputs.height_maps_ortho), ("quality folder", outputs.quality)])
    work_path = run.work_folder or default_work_folder(out_dsm)
    with _running(run, work_path) as ctx:
        oriented, m = orient_and_choose(views, orientation, matcher, ctx, progress.sub(0.0, 0.05))
        maps = estimate(oriented, m, matcher, ctx, progress.sub(0.05, 0.8),
                        out_adapted_model=outputs.adapted_model)
        fused = fuse(maps, out_dsm, fusion, ctx, progress.sub(0.8, 0.97), outputs.points, outputs.quality)
        if outputs.height_maps:
            kinds = [{"height": mr.height, "confidence": mr.confidence, **({"sigma": mr.sigma} if mr.sigma else {}),
                      "fused": f} for mr, f in zip(maps.maps, fused.fused)]
            write_height_maps(outputs.height_maps, maps.views, kinds, progress)
        if outputs.height_maps_ortho:
            maps_on_map(maps, outputs.height_maps_ortho, fusion, ctx, progress.sub(0.97, 0.99))
        save_adapted(m, ctx.summary.adaptation, oriented)
        progress(1.0, "done")
        _finish(ctx.summary, out_dsm, outputs, log, run.command)
    return ctx.summary


def estimate_height_maps(views: Sequence[str], out_folder: str, matcher: MatcherSettings = MatcherSettings(),
                         orientation: OrientationSettings = OrientationSettings(), run: RunSettings = RunSettings(),
                         outputs: Outputs = Outputs(), progress: ProgressLike = None) -> RunSummary:
    """Height and confidence rasters (and the network's σ) of every view into ``out_folder``
    (image geometry, the views' oriented RPCs attached, nodata −9999), with ``heightmaps.json``
    (the summary); returns the summary (``height_maps``, ``confidences``, ``sigmas``). Settings
    as for :func:`reconstruct_dsm` (the default work folder is ``.work`` in ``out_folder``);
    ``outputs.height_maps_ortho``: each height map also on the map (the scene's UTM zone, cells of
    :data:`..fusion.settings.RESOLUTION_GSD` GSDs); ``outputs.adapted_model``: the adapted weights."""
    progress = Progress.of(progress)
    preflight([("adapted model", outputs.adapted_model)],
              [("height maps folder", out_folder), ("work folder", run.work_folder),
               ("height maps on the map folder", outputs.height_maps_ortho)])
    work_path = run.work_folder or os.path.join(out_folder, ".work")
    with _running(run, work_path) as ctx:
        oriented, m = orient_and_choose(views, orientation, matcher, ctx, progress.sub(0.0, 0.05))
        maps = estimate(oriented, m, matcher, ctx, progress.sub(0.05, 1.0), maps_folder=out_folder,
                        out_adapted_model=outputs.adapted_model)
        if outputs.height_maps_ortho:
            maps_on_map(maps, outputs.height_maps_ortho, FusionSettings(), ctx, progress)
        save_adapted(m, ctx.summary.adaptation, oriented)
        atomic_write_text(os.path.join(out_folder, SUMMARY_NAME), ctx.summary.to_json())
    return ctx.summary


def fuse_height_maps(height_maps: Sequence[str], out_dsm: str, confidences: Optional[Sequence[str]] = None,
                     sigmas: Optional[Sequence[str]] = None, fusion: FusionSettings = FusionSettings(),
                     run: RunSettings = RunSettings(), outputs: Outputs = Outputs(),
                     progress: ProgressLike = None) -> RunSummary:
    """A DSM from per-view height rasters (each with its RPC), as :func:`reconstruct_dsm` fuses
    its own; confidences optional (then all 1); σ rasters (m, the network's) optional: with them the
    consistency filter is the uncertainty-aware one.

    ``fusion.min_confidence`` defaults to the matcher's, read from the ``heightmaps.json`` that
    :func:`estimate_height_maps` wrote beside the first height map (GCCC's without one), and
    ``sigmas`` to the σ rasters it lists when it lists these very height maps. ``outputs.points``:
    a LAS or LAZ of the fused points (coloured from the views ``heightmaps.json`` names, where they
    are found); ``outputs.quality``: the quality layers. The rasters are read block by block within
    ``run.max_memory_gb``
    (the consistency blocks on ``run.scheduler``'s cluster where one is given); the intermediates
    are kept in ``run.work_folder`` (default a folder beside ``out_dsm``, removed at the end)."""
    log = RunLog(Progress.of(progress))
    progress = log.progress()
    preflight([("DSM", out_dsm), ("point cloud", outputs.points), ("summary", outputs.summary),
               ("report", outputs.report)],
              [("work folder", run.work_folder), ("quality folder", outputs.quality)], torch=False)
    maps = read_height_maps(height_maps, confidences, sigmas, fusion.min_confidence, progress)
    work_path = run.work_folder or default_work_folder(out_dsm)
    try:
        with _running(run, work_path) as ctx:
            ctx.summary.height_maps = list(height_maps)
            ctx.summary.views = [ViewRecord(m.height, size=[m.view.width, m.view.height]) for m in maps.maps]
            fuse(maps, out_dsm, fusion, ctx, progress, outputs.points, outputs.quality)
            progress(1.0, "done")
            _finish(ctx.summary, out_dsm, outputs, log, run.command)
    except BaseException:  # a fusion has no tiles to resume from: its intermediates go whatever happens
        if not run.work_folder:
            shutil.rmtree(work_path, ignore_errors=True)
        raise
    return ctx.summary


__all__ = ["reconstruct_dsm", "estimate_height_maps", "fuse_height_maps", "default_work_folder", "summary_path",
           "report_path"]
