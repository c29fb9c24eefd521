"""``reconstruct_dsm``: views with RPCs → height maps → consistency → points → DSM.

Stages (each usable alone): :mod:`..views` (set-up, overlap, reference, height range) →
:mod:`.matchers` and :mod:`.heightmaps` (a matcher per tile, every view as reference) →
:mod:`.consistency` (photometric and geometric filter, fused heights) → :mod:`..fusion`
(points in the output CRS, rasterization: the surface at each cell's centre) → GeoTIFF
(tiled, DEFLATE, nodata, overviews) and a JSON summary, written at the end and atomically:
complete or absent.
"""
from __future__ import annotations

import dataclasses
import json
import os
import time
from typing import Callable, Optional, Sequence

from ..atomic import atomic_write_text
from ..errors import PipelineError
from ..geotiff import gdal_cache_limit
from ..orientation import MODELS as ADJUST_MODELS
from ..orientation import orient_views
from ..progress import Progress
from ..rpc.geodesy import utm_epsg
from ..views import View, ground_sampling_distance, prepare
from .cluster import open_client, parse_scheduler
from .dsm_tiles import dsm_tile_side, height_map_on_map
from .heightmaps import estimate_all, tile_size_for_memory
from .matchers import Matcher, is_auto, make_matcher
from .preflight import preflight
from .settings import FusionSettings, MatcherSettings
from .streamed import MapRasters, block_side, copy_raster, fuse_rasters
from .tiles import MatcherSpec, WorkFolder, run_key, tile_tasks, tiles_to_rasters

#: the DSM cell when none is given, in reference GSDs (5.25 m for ZY-3's 2.1 m)
RESOLUTION_GSD = 2.5


def output_crs(crs: Optional[str], ref: View, heights: tuple[float, float]):
    """The pyproj CRS of the DSM: ``crs`` ("EPSG:32650", WKT, ...), or the UTM zone of the
    reference view's centre at mid height."""
    from pyproj import CRS

    if crs is None:
        lon, lat = ref.rpc.localize((ref.width - 1) / 2, (ref.height - 1) / 2, 0.5 * (heights[0] + heights[1]))
        return CRS.from_epsg(utm_epsg(float(lon), float(lat)))
    try:
        return CRS.from_user_input(crs)
    except Exception as exc:  # pyproj raises CRSError, and TypeError on a non-string
        raise PipelineError(f"unknown CRS {crs!r}") from exc


def write_height_maps(folder: str, views: Sequence[View], rasters: Sequence[dict],
                      progress: Optional[Progress] = None) -> dict[str, list[str]]:
    """Per-view rasters ``<stem>_<kind>.tif`` in image geometry with the view's RPC attached and
    nodata −9999, each written atomically, from the work rasters ``rasters[i]`` ({kind: path,
    NaN = none}). Returns {kind: paths}."""
    os.makedirs(folder, exist_ok=True)
    written: dict[str, list[str]] = {}
    for v, kinds in zip(views, rasters):
        md = v.rpc.to_gdal_metadata()
        stem = os.path.splitext(os.path.basename(v.path))[0]
        for kind, src in kinds.items():
            dst = copy_raster(src, os.path.join(folder, f"{stem}_{kind}.tif"), md, progress=progress)
            written.setdefault(kind, []).append(dst)
    return written


def write_height_maps_on_map(folder: str, views: Sequence[View], heights: Sequence[str], resolution: float,
                             out_crs, max_memory_gb: float, work: str,
                             progress: Optional[Progress] = None) -> list[str]:
    """Each view's height raster on the map, ``<stem>_height_ortho.tif`` in ``folder``: Gaussian
    cells of ``resolution`` metres in ``out_crs``, nodata −9999 (:func:`.dsm_tiles.height_map_on_map`),
    atomically; returns the paths."""
    progress = progress or Progress()
    os.makedirs(folder, exist_ok=True)
    os.makedirs(work, exist_ok=True)
    out = []
    for i, (v, h) in enumerate(zip(views, heights)):
        gsd = ground_sampling_distance(v, v.rpc.height_off)
        side = dsm_tile_side(block_side(max_memory_gb), gsd, resolution)
        stem = os.path.splitext(os.path.basename(v.path))[0]
        progress(i / len(views), f"height map {i + 1} of {len(views)} on the map")
        out.append(height_map_on_map(v, h, os.path.join(folder, f"{stem}_height_ortho.tif"), resolution, out_crs,
                                     -9999.0, side, work, progress.sub(i / len(views), (i + 1) / len(views))))
    return out


def matcher_message(matcher: Matcher, method: Optional[str], gsd: float, model_path: Optional[str]) -> str:
    """The progress line naming the matcher; says so when "auto" left given weights unused."""
    if not is_auto(method):
        return f"matcher {matcher.name}"
    msg = f"matcher {matcher.name} (automatic at {gsd:.2f} m GSD)"
    if model_path and matcher.name != "tcsatmvs":
        msg += f"; the weights {model_path} are not used: choose the method tcsatmvs to use them"
    return msg


def prepared_matcher(settings: MatcherSettings, views: Sequence[str], reference: Optional[str], height_range,
                     progress: Progress):
    """(matcher, ordered views, (h_lo, h_hi), the reference's GSD in metres at its RPC's height
    offset); ``progress`` gets the line naming the matcher. An explicit method is checked before
    the views are read (bad weights fail fast); "auto" is resolved once the reference view is
    known, for a network adapted to the views when ``settings.adapt_iterations`` > 0."""
    def build(gsd=None):
        return make_matcher(settings.method, settings.device, settings.model_path, settings.gccc, gsd,
                            settings.adapt_iterations > 0)

    matcher = None if is_auto(settings.method) else build()
    ordered, heights = prepare(views, reference, height_range)
    gsd = ground_sampling_distance(ordered[0], ordered[0].rpc.height_off)
    if matcher is None:
        matcher = build(gsd)
    progress(0.0, matcher_message(matcher, settings.method, gsd, settings.model_path))
    return matcher, ordered, heights, gsd


#: what ``adjust`` takes: no orientation, or the correction model of the block adjustment
ADJUSTMENTS = ("none", *ADJUST_MODELS)


def oriented(views: Sequence[View], heights: tuple[float, float], adjust: str,
             progress: Progress, datum: str = "reference") -> tuple[list[View], Optional[dict]]:
    """The views with their RPCs oriented to each other (``adjust`` "shift" or "affine": tie
    points and the block adjustment; ``datum`` "reference": the reference, first, held fixed;
    "mean": the corrections smallest in total) and the orientation's summary; ``adjust``
    "none": the views as they are, and None."""
    if adjust not in ADJUSTMENTS:
        raise PipelineError(f"adjust must be one of {', '.join(ADJUSTMENTS)}; got {adjust!r}")
    if adjust == "none":
        return list(views), None
    o = orient_views(views, heights, adjust, 0, progress=progress, datum=datum)
    return o.views, o.summary()


def adapt_matcher(matcher: Matcher, views: Sequence[View], heights: tuple[float, float], iterations: int,
                  out_model: Optional[str], progress: Progress) -> Optional[dict]:
    """Fine-tune the network matcher on ``views`` for ``iterations`` (0: none) before matching
    (:func:`..network.adapt.adapt_model`). Returns the adaptation's summary, with ``out_model`` as
    "model" when given (:func:`save_adapted` writes it at the end); None when none ran (0
    iterations, or GCCC, which has nothing to adapt — the progress log says so)."""
    if iterations == 0:
        if out_model:
            raise PipelineError(f"an adapted model ({out_model}) was asked for without adaptation "
                                "iterations: set adapt_iterations > 0")
        return None
    if matcher.name != "tcsatmvs":
        progress(0.0, f"adaptation ({iterations} iterations) skipped: it fine-tunes the network and "
                      f"the matcher is {matcher.name} (choose the method tcsatmvs to adapt it)")
        return None
    result = matcher.adapt(views, heights, iterations, progress)
    if result["canceled"]:
        raise InterruptedError("canceled")
    progress(1.0, f"adapted to the views: {result['iterations']} iterations in {result['seconds']:.0f} s, "
                  f"photometric loss {result['loss_before']:.3f} → {result['loss_after']:.3f}")
    return {**result, "model": out_model} if out_model else result


def save_adapted(matcher: Matcher, adaptation: Optional[dict], views: Sequence[View],
                 heights: tuple[float, float]) -> None:
    """Write the adapted weights where ``adaptation`` says (its "model"), once the outputs are
    written (a canceled or failed run leaves none)."""
    if adaptation and adaptation.get("model"):
        from ..network.weights import save_model

        meta = {k: v for k, v in adaptation.items() if k != "model"}
        save_model(matcher.model, adaptation["model"], {"adapted_to": [v.path for v in views],
                                                        "height_range_m": list(heights), **meta})


def default_work_folder(output: str) -> str:
    """The work folder of a run writing ``output`` when none is given: ``.<name>.work`` beside it
    (the same output resumes from it; it is removed once the run succeeds)."""
    output = os.path.abspath(output)
    return os.path.join(os.path.dirname(output), f".{os.path.basename(output)}.work")


def match_views(views: Sequence[View], heights: tuple[float, float], matcher: Matcher, settings: MatcherSettings,
                tile_hw, adaptation: Optional[dict], client, work_path: str,
                progress: Progress) -> tuple[list, WorkFolder]:
    """(tasks, work folder): every view's tiles matched into the work folder ``work_path`` (the tiles of an
    interrupted run of the same views, range, matcher and adaptation are reused), in-process or
    (``client``: a ``distributed.Client`` of :func:`.cluster.open_client`) on a dask cluster. A
    network adapted here is saved into the work folder for the workers to load."""
    spec = MatcherSpec(matcher.name, settings.device, settings.model_path, settings.gccc)
    key = run_key(views, heights, spec, tile_hw, {"adapt_iterations": settings.adapt_iterations if adaptation else 0})
    work = WorkFolder(work_path, key)
    work.open()
    if client is not None:
        if adaptation is not None:
            from ..network.weights import save_model

            adapted = os.path.join(work.path, "adapted.pt")
            save_model(matcher.model, adapted)
            spec = dataclasses.replace(spec, model_path=adapted)
        progress(0.0, f"matching on the dask cluster {client.scheduler.address} "
                      f"({len(client.scheduler_info().get('workers', {}))} workers)")
    tasks = tile_tasks(views, heights, tile_hw)
    estimate_all(views, heights, matcher, tile_hw, progress, work=work, client=client, spec=spec, tasks=tasks,
                 assemble_maps=False)
    return tasks, work


def reconstruct_dsm(
    views: Sequence[str],
    out_dsm: str,
    matcher: MatcherSettings = MatcherSettings(),
    fusion: FusionSettings = FusionSettings(),
    adjust: str = "shift",
    reference: Optional[str] = None,
    adjust_datum: str = "reference",
    height_range: Optional[tuple[Optional[float], Optional[float]]] = None,
    resolution: Optional[float] = None,
    crs: Optional[str] = None,
    max_memory_gb: float = 4.0,
    out_height_maps: Optional[str] = None,
    out_points: Optional[str] = None,
    out_height_maps_ortho: Optional[str] = None,
    out_adapted_model: Optional[str] = None,
    scheduler: Optional[str] = None,
    work_folder: Optional[str] = None,
    progress: Optional[Callable[[float, str], None]] = None,
    is_canceled: Optional[Callable[[], bool]] = None,
) -> dict:
    """Reconstruct a DSM from two or more views with RPCs and write it to ``out_dsm``.

    Args:
        views: image paths (each with an RPC GDAL can read, or a sidecar beside it).
        out_dsm: GeoTIFF to write; a JSON summary is written beside it (``.json``).
        matcher: which matcher, device, weights and adaptation (:class:`.settings.MatcherSettings`;
            default: "auto", the better matcher for the reference view's GSD).
        fusion: consistency filter and rasterization (:class:`.settings.FusionSettings`).
        adjust: orient the views to each other before matching ("shift", the default, or
            "affine": tie points and a block adjustment of the RPCs in image space, the
            reference held fixed; "none": the RPCs as delivered), as s2p and CARS do.
        reference: the view whose geometry leads (default: the most nadir); every view
            serves as reference in turn for the height maps.
        adjust_datum: what holds the oriented block: "reference" (the reference view fixed)
            or "mean" (every view corrected, the corrections smallest in total: the views'
            average pointing: with independent pointing errors of like size, 1/√n as far off
            from the ground on average as one view held fixed).
        height_range: (min, max) metres, either may be None (then the RPCs' intersection).
        resolution: DSM cell in metres (default 2.5 × the reference's GSD at HEIGHT_OFF).
        crs: output CRS ("EPSG:32650", ...; default the UTM zone of the scene centre).
        max_memory_gb: bound for the tile size.
        out_height_maps: folder for per-view height, confidence, σ (the network's) and fused
            rasters (image geometry, RPC attached), optional.
        out_points: LAS file of the fused points, optional.
        out_height_maps_ortho: folder for each view's height map on the DSM's grid
            (``<stem>_height_ortho.tif``: its pixels at their own heights), optional.
        out_adapted_model: with ``matcher.adapt_iterations`` > 0, write the adapted weights
            there (.pt), to match more of the same scene with them (``model_path``).
        scheduler: where the tiles are matched: None in-process; "local" or "local:N" a
            ``dask.distributed`` LocalCluster of a worker process per core or of N; else the
            address of a running scheduler ("tcp://host:8786") (:mod:`.cluster`).
        work_folder: where finished tiles are kept (on storage every worker sees); a run killed
            midway and started again with the same folder reuses them. Default
            :func:`default_work_folder` of ``out_dsm``, removed once the run succeeds.
        progress: ``progress(fraction 0–1, message)``; is_canceled: ``is_canceled() → bool``
            (a cancellation raises InterruptedError and leaves no output).
    Returns:
        the JSON summary (views, reference, height range, tiles, points, completeness, timings).
    """
    progress = Progress.of(progress, is_canceled)
    if max_memory_gb <= 0:
        raise PipelineError(f"max_memory_gb must be positive, got {max_memory_gb}")
    preflight([("DSM", out_dsm), ("point cloud", out_points), ("adapted model", out_adapted_model)],
              [("height maps folder", out_height_maps), ("work folder", work_folder),
               ("height maps on the map folder", out_height_maps_ortho)], resolution=resolution)
    parse_scheduler(scheduler)
    # a cluster that cannot be reached fails here, before any work; GDAL's block cache counts in the bound
    with open_client(scheduler) as client, gdal_cache_limit(int(max_memory_gb * 1024**3 / 8)):
        return _reconstruct(views, out_dsm, matcher, fusion, adjust, reference, adjust_datum, height_range,
                            resolution, crs, max_memory_gb, out_height_maps, out_points, out_adapted_model,
                            scheduler, client, work_folder, progress, out_height_maps_ortho)


def _reconstruct(views, out_dsm, matcher, fusion, adjust, reference, adjust_datum, height_range, resolution, crs,
                 max_memory_gb, out_height_maps, out_points, out_adapted_model, scheduler, client, work_folder,
                 progress: Progress, out_height_maps_ortho=None) -> dict:
    """:func:`reconstruct_dsm` once its outputs are checked and its dask client (or None) is up."""
    t0 = time.perf_counter()
    m, ordered, heights, gsd = prepared_matcher(matcher, views, reference, height_range, progress)
    out_crs = output_crs(crs, ordered[0], heights)
    res = float(resolution) if resolution else RESOLUTION_GSD * gsd
    tile_hw = tile_size_for_memory(max_memory_gb, bytes_per_pixel=m.bytes_per_tile_pixel)
    timings = {"setup": time.perf_counter() - t0}

    t1 = time.perf_counter()
    ordered, orientation = oriented(ordered, heights, adjust, progress.sub(0.0, 0.05), adjust_datum)
    timings["orientation"] = time.perf_counter() - t1

    t1 = time.perf_counter()
    adaptation = adapt_matcher(m, ordered, heights, matcher.adapt_iterations, out_adapted_model,
                               progress.sub(0.05, 0.4))
    timings["adaptation"] = time.perf_counter() - t1

    t1 = time.perf_counter()
    work_path = work_folder or default_work_folder(out_dsm)
    tasks, work = match_views(ordered, heights, m, matcher, tile_hw, adaptation, client, work_path,
                              progress.sub(0.06 if adaptation is None else 0.4, 0.8))
    timings["height_maps"] = time.perf_counter() - t1
    progress.check()

    t2 = time.perf_counter()
    min_confidence = m.min_confidence if fusion.min_confidence is None else fusion.min_confidence
    rasters, valid = tiles_to_rasters(ordered, tasks, work, os.path.join(work.path, "maps"), progress=progress)
    maps = [MapRasters(v, r["height"], r["confidence"], r.get("sigma")) for v, r in zip(ordered, rasters)]
    fused = fuse_rasters(maps, out_dsm, res, out_crs, min_confidence, os.path.join(work.path, "fusion"), fusion,
                         out_points, max_memory_gb, progress.sub(0.8, 0.97), client=client)
    if out_height_maps:
        write_height_maps(out_height_maps, ordered, [
            {**r, "fused": f} for r, f in zip(rasters, fused.fused)], progress)
    if out_height_maps_ortho:
        write_height_maps_on_map(out_height_maps_ortho, ordered, [r["height"] for r in rasters], res, out_crs,
                                 max_memory_gb, os.path.join(work.path, "on_map"), progress.sub(0.97, 0.99))
    timings["fusion"] = time.perf_counter() - t2
    summary = {
        "views": [{"path": v.path, "zenith_deg": round(v.zenith, 4), "size": [v.width, v.height],
                   "height_map_valid": share_valid, "consistent": share_kept, "rescued": share}
                  for v, share_valid, share_kept, share in zip(ordered, valid, fused.consistent, fused.rescued)],
        "reference": ordered[0].path, "method": m.name, "method_automatic": is_auto(matcher.method),
        "reference_gsd_m": round(gsd, 4), "device": m.device,
        "min_confidence": min_confidence, "height_range_m": list(heights),
        "adaptation": adaptation, "orientation": orientation,
        "tile_size": list(tile_hw), "scheduler": scheduler or None, "points": fused.points, "crs": out_crs.to_string(),
        "resolution_m": res, "aggregation": fusion.aggregation, "median_size": fused.median,
        "uncertainty_rescue": fused.uncertainty_rescue, "dsm": out_dsm,
        "dsm_size": [fused.grid.cols, fused.grid.rows], "dsm_valid_cells": fused.valid_cells,
        "timings_s": timings,
    }
    save_adapted(m, adaptation, ordered, heights)
    atomic_write_text(os.path.splitext(out_dsm)[0] + ".json", json.dumps(summary, indent=2))
    if not work_folder:
        WorkFolder(work_path).remove()
    progress(1.0, "done")
    return summary
