"""The two halves of the pipeline, for users who inspect or edit height maps in between.

``estimate_height_maps`` writes every view's height and confidence rasters (image geometry,
the view's RPC attached), and the network's σ (Eq. 8); ``fuse_height_maps`` turns such
rasters — edited or not — into a DSM with the same consistency filter and rasterization as
:func:`.reconstruct.reconstruct_dsm`.
"""
from __future__ import annotations

import json
import os
import shutil
from typing import Callable, Optional, Sequence

import numpy as np

from ..atomic import atomic_write_text
from ..errors import PipelineError, RPCError
from ..geotiff import gdal_cache_limit, open_dataset
from ..progress import Progress
from ..rpc import RPCModel
from ..views import View, ground_sampling_distance
from .cluster import open_client, parse_scheduler
from .heightmaps import tile_size_for_memory
from .matchers import GCCCMatcher, is_auto
from .preflight import preflight
from .reconstruct import (
    RESOLUTION_GSD,
    adapt_matcher,
    default_work_folder,
    match_views,
    oriented,
    output_crs,
    prepared_matcher,
    save_adapted,
    write_height_maps_on_map,
)
from .settings import FusionSettings, MatcherSettings
from .streamed import NODATA, MapRasters, fuse_rasters
from .tiles import WorkFolder, tiles_to_rasters

#: the summary ``estimate_height_maps`` writes beside the rasters, read back by ``fuse_height_maps``
SUMMARY_NAME = "heightmaps.json"
#: the photometric threshold of height maps whose matcher is not known: GCCC's
DEFAULT_MIN_CONFIDENCE = GCCCMatcher.min_confidence


def estimate_height_maps(views: Sequence[str], out_folder: str,
                         matcher: MatcherSettings = MatcherSettings(), adjust: str = "shift",
                         reference: Optional[str] = None, height_range=None, max_memory_gb: float = 4.0,
                         adjust_datum: str = "reference",
                         out_adapted_model: Optional[str] = None,
                         scheduler: Optional[str] = None, work_folder: Optional[str] = None,
                         progress: Optional[Callable[[float, str], None]] = None,
                         is_canceled: Optional[Callable[[], bool]] = None,
                         out_height_maps_ortho: Optional[str] = None) -> dict:
    """Height and confidence rasters (and the network's σ) of every view into ``out_folder``,
    with ``heightmaps.json``; returns its content (the paths). Arguments as for
    :func:`.reconstruct.reconstruct_dsm` (the default work folder is ``.work`` in
    ``out_folder``); the rasters carry the views' oriented RPCs. ``out_height_maps_ortho``: each
    height map also on the map (the scene's UTM zone, cells of 2.5 GSDs), optional."""
    progress = Progress.of(progress, is_canceled)
    preflight([("adapted model", out_adapted_model)], [("height maps folder", out_folder),
                                                       ("work folder", work_folder),
                                                       ("height maps on the map folder", out_height_maps_ortho)])
    parse_scheduler(scheduler)
    # a cluster that cannot be reached fails here, before any work; GDAL's block cache counts in the bound
    with open_client(scheduler) as client, gdal_cache_limit(int(max_memory_gb * 1024**3 / 8)):
        return _estimate(views, out_folder, matcher, adjust, reference, height_range, max_memory_gb, adjust_datum,
                         out_adapted_model, client, work_folder, progress, out_height_maps_ortho)


def _estimate(views, out_folder, matcher, adjust, reference, height_range, max_memory_gb, adjust_datum,
              out_adapted_model, client, work_folder, progress: Progress, out_height_maps_ortho=None) -> dict:
    """:func:`estimate_height_maps` once its outputs are checked and its dask client (or None) is up."""
    m, ordered, heights, _ = prepared_matcher(matcher, views, reference, height_range, progress)
    ordered, orientation = oriented(ordered, heights, adjust, progress.sub(0.0, 0.05), adjust_datum)
    tile_hw = tile_size_for_memory(max_memory_gb, bytes_per_pixel=m.bytes_per_tile_pixel)
    adaptation = adapt_matcher(m, ordered, heights, matcher.adapt_iterations, out_adapted_model,
                               progress.sub(0.05, 0.45))
    work_path = work_folder or os.path.join(out_folder, ".work")
    tasks, work = match_views(ordered, heights, m, matcher, tile_hw, adaptation, client, work_path,
                              progress.sub(0.06 if adaptation is None else 0.45, 1.0))
    progress.check()
    names = [os.path.splitext(os.path.basename(v.path))[0] for v in ordered]
    rasters, _ = tiles_to_rasters(ordered, tasks, work, out_folder, names, nodata=NODATA, with_rpc=True,
                                  progress=progress)
    with_sigma = all("sigma" in r for r in rasters)  # the network's σ; GCCC gives none
    paths = {k: [r[k] for r in rasters] for k in ("height", "confidence")}
    paths["sigma"] = [r["sigma"] for r in rasters] if with_sigma else None
    summary = {"views": [v.path for v in ordered], "reference": ordered[0].path,
               "method": m.name, "method_automatic": is_auto(matcher.method),
               "min_confidence": m.min_confidence, "height_range_m": list(heights),
               "adaptation": adaptation, "orientation": orientation, "height_maps": paths["height"],
               "confidences": paths["confidence"], "sigmas": paths["sigma"] if with_sigma else None}
    if out_height_maps_ortho:
        ref = ordered[0]
        res = RESOLUTION_GSD * ground_sampling_distance(ref, ref.rpc.height_off)
        summary["height_maps_ortho"] = write_height_maps_on_map(
            out_height_maps_ortho, ordered, paths["height"], res, output_crs(None, ref, heights), max_memory_gb,
            os.path.join(work.path, "on_map"), progress)
    save_adapted(m, adaptation, ordered, heights)
    atomic_write_text(os.path.join(out_folder, SUMMARY_NAME), json.dumps(summary, indent=2))
    if not work_folder:
        WorkFolder(work_path).remove()
    return summary


def _map_view(path: str) -> View:
    """The view a raster in image geometry belongs to (its RPC and size)."""
    from osgeo import gdal

    try:
        rpc = RPCModel.from_file(path)
    except RPCError as exc:
        raise PipelineError(f"{exc} (a height map must carry its view's RPC)") from exc
    ds = gdal.Open(path)
    return View(path, rpc, ds.RasterXSize, ds.RasterYSize)


def _raster_size(path: str) -> tuple[int, int]:
    ds = open_dataset(path, PipelineError)
    return ds.RasterXSize, ds.RasterYSize


def _summary_beside(height_maps: Sequence[str]) -> dict:
    """The ``heightmaps.json`` beside the first height map ({} where absent or unreadable)."""
    path = os.path.join(os.path.dirname(os.path.abspath(height_maps[0])), SUMMARY_NAME)
    try:
        with open(path, encoding="utf-8") as f:
            meta = json.load(f)
    except (OSError, ValueError):
        return {}
    return meta if isinstance(meta, dict) else {}


def _listed_sigmas(meta: dict, height_maps: Sequence[str]) -> Optional[list[str]]:
    """The σ rasters ``heightmaps.json`` lists when it lists these very height maps and they exist."""
    listed = meta.get("sigmas")
    same = [os.path.abspath(p) for p in meta.get("height_maps") or []] == [os.path.abspath(p) for p in height_maps]
    return listed if listed and same and all(os.path.exists(p) for p in listed) else None


def _map_rasters(height_maps: Sequence[str], confidences: Optional[Sequence[str]],
                 sigmas: Optional[Sequence[str]], progress: Progress) -> list[MapRasters]:
    """The views of the height maps, with their confidence and σ rasters, sizes checked."""
    out = []
    for k, path in enumerate(height_maps):
        progress.check()
        view = _map_view(path)
        for name, given in (("confidence", confidences), ("sigma", sigmas)):
            if given and _raster_size(given[k]) != (view.width, view.height):
                raise PipelineError(f"{given[k]}: the {name} raster has another size than the height map {path}")
        out.append(MapRasters(view, path, confidences[k] if confidences else None, sigmas[k] if sigmas else None))
    return out


def _typical_height(path: str, fallback: float) -> float:
    """The median height of a raster read at about 512 x 512 (nearest), ``fallback`` if none."""
    from osgeo import gdal

    ds = gdal.Open(path)
    band = ds.GetRasterBand(1)
    w, h = min(512, ds.RasterXSize), min(512, ds.RasterYSize)
    a = band.ReadAsArray(0, 0, ds.RasterXSize, ds.RasterYSize, buf_xsize=w, buf_ysize=h).astype(np.float32)
    nodata = band.GetNoDataValue()
    if nodata is not None and not np.isnan(nodata):
        a[a == np.float32(nodata)] = np.nan
    return float(np.nanmedian(a)) if np.isfinite(a).any() else fallback


def fuse_height_maps(height_maps: Sequence[str], out_dsm: str, confidences: Optional[Sequence[str]] = None,
                     sigmas: Optional[Sequence[str]] = None, fusion: FusionSettings = FusionSettings(),
                     resolution: Optional[float] = None, crs: Optional[str] = None,
                     out_points: Optional[str] = None, max_memory_gb: float = 4.0,
                     progress: Optional[Callable[[float, str], None]] = None,
                     is_canceled: Optional[Callable[[], bool]] = None) -> dict:
    """DSM from per-view height rasters (each with its RPC); confidences optional (then all 1);
    σ rasters (m, the network's) optional: with them the consistency filter is the
    uncertainty-aware one of :func:`.reconstruct.reconstruct_dsm`.

    ``fusion.min_confidence`` defaults to the matcher's, read from the ``heightmaps.json`` that
    :func:`estimate_height_maps` wrote beside the first height map (0.5 without one), and
    ``sigmas`` to the σ rasters it lists when it lists these very height maps. The rasters are
    read block by block (blocks sized by ``max_memory_gb``), the intermediates kept in a work
    folder beside ``out_dsm`` and removed at the end."""
    if len(height_maps) < 2:
        raise PipelineError(f"at least two height maps are needed, got {len(height_maps)}")
    for name, given in (("confidence", confidences), ("sigma", sigmas)):
        if given is not None and len(given) != len(height_maps):
            raise PipelineError(f"{len(given)} {name} rasters for {len(height_maps)} height maps")
    progress = Progress.of(progress, is_canceled)
    preflight([("DSM", out_dsm), ("point cloud", out_points)], torch=False, resolution=resolution)
    meta = _summary_beside(height_maps)
    min_confidence = fusion.min_confidence
    if min_confidence is None:
        try:
            min_confidence = float(meta.get("min_confidence", DEFAULT_MIN_CONFIDENCE))
        except (ValueError, TypeError):
            min_confidence = DEFAULT_MIN_CONFIDENCE
    if sigmas is None:
        sigmas = _listed_sigmas(meta, height_maps)
    maps = _map_rasters(height_maps, confidences, sigmas, progress)
    ref = maps[0].view
    mid = _typical_height(height_maps[0], ref.rpc.height_off)
    out_crs = output_crs(crs, ref, (mid, mid))
    res = float(resolution) if resolution else RESOLUTION_GSD * ground_sampling_distance(ref, ref.rpc.height_off)
    work = default_work_folder(out_dsm)
    try:
        fused = fuse_rasters(maps, out_dsm, res, out_crs, min_confidence, work, fusion, out_points,
                             max_memory_gb, progress)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    summary = {"height_maps": list(height_maps), "points": fused.points, "crs": out_crs.to_string(),
               "resolution_m": res, "aggregation": fusion.aggregation,
               "uncertainty_rescue": fused.uncertainty_rescue, "dsm": out_dsm,
               "dsm_valid_cells": fused.valid_cells}
    atomic_write_text(os.path.splitext(out_dsm)[0] + ".json", json.dumps(summary, indent=2))
    progress(1.0, "done")
    return summary


__all__ = ["estimate_height_maps", "fuse_height_maps"]
