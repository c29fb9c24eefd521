"""The two halves of the pipeline, for users who inspect or edit height maps in between.

``estimate_height_maps`` writes every view's height and confidence rasters (image geometry,
the view's RPC attached), and the network's σ (Eq. 8); ``fuse_height_maps`` turns such
rasters — edited or not — into a DSM with the same consistency filter and rasterization as
:func:`reconstruct_dsm`.
"""
from __future__ import annotations

import json
import os
from typing import Callable, Optional, Sequence

import numpy as np

from ..atomic import atomic_write_text
from ..matching import GCCCParams
from ..rpc import RPCError, RPCModel
from .heightmaps import estimate_all, tile_size_for_memory
from ..rpc.geodesy import utm_epsg
from .reconstruct import (MEDIAN_SIZE, adapt_matcher, fuse_and_write, ground_sampling_distance, is_auto,
                          prepared_matcher, save_adapted, write_height_maps)
from .views import PipelineError, View


def estimate_height_maps(views: Sequence[str], out_folder: str, reference: Optional[str] = None,
                         height_range=None, max_memory_gb: float = 4.0,
                         params: Optional[GCCCParams] = None, device: str = "auto",
                         method: str = "auto", model_path: Optional[str] = None,
                         adapt_iterations: int = 0, out_adapted_model: Optional[str] = None,
                         progress: Optional[Callable[[float, str], None]] = None,
                         is_canceled: Optional[Callable[[], bool]] = None) -> dict:
    """Height and confidence rasters of every view into ``out_folder``; returns their paths.
    ``adapt_iterations``, ``out_adapted_model``: as for :func:`reconstruct_dsm`."""
    report = progress or (lambda f, m: None)
    matcher, ordered, (lo, hi), _ = prepared_matcher(method, device, model_path, params, views, reference,
                                                     height_range, report, adapt_iterations)
    tile_hw = tile_size_for_memory(max_memory_gb, bytes_per_pixel=matcher.bytes_per_tile_pixel)
    adaptation = adapt_matcher(matcher, ordered, (lo, hi), adapt_iterations, out_adapted_model,
                               lambda f, m: report(0.45 * f, m), is_canceled)
    start = 0.0 if adaptation is None else 0.45
    maps = estimate_all(ordered, (lo, hi), matcher, tile_hw,
                        lambda f, m: report(start + (1 - start) * f, m), is_canceled)
    with_sigma = all(m[2] is not None for m in maps)  # the network's σ; GCCC gives none
    per_view = 3 if with_sigma else 2
    paths = write_height_maps(out_folder, ordered, [m[:per_view] for m in maps],
                              ("height", "confidence", "sigma"))
    summary = {"views": [v.path for v in ordered], "reference": ordered[0].path,
               "method": matcher.name, "method_automatic": is_auto(method),
               "min_confidence": matcher.min_confidence, "height_range_m": [lo, hi],
               "adaptation": adaptation, "height_maps": paths[0::per_view],
               "confidences": paths[1::per_view], "sigmas": paths[2::3] if with_sigma else None}
    save_adapted(matcher, adaptation, ordered, (lo, hi))
    atomic_write_text(os.path.join(out_folder, "heightmaps.json"), json.dumps(summary, indent=2))
    return summary


def _read_map(path: str) -> tuple[View, np.ndarray]:
    from osgeo import gdal

    try:
        rpc = RPCModel.from_file(path)
    except RPCError as exc:
        raise PipelineError(f"{exc} (a height map must carry its view's RPC)") from None
    ds = gdal.Open(path)
    band = ds.GetRasterBand(1)
    a = band.ReadAsArray().astype(np.float32)
    nodata = band.GetNoDataValue()
    if nodata is not None:
        a[a == np.float32(nodata)] = np.nan
    return View(path, rpc, ds.RasterXSize, ds.RasterYSize), a


def fuse_height_maps(height_maps: Sequence[str], out_dsm: str, confidences: Optional[Sequence[str]] = None,
                     resolution: Optional[float] = None, crs: Optional[str] = None,
                     aggregation: str = "max", min_views: int = 1, out_points: Optional[str] = None,
                     min_confidence: Optional[float] = None, median_size: Optional[int] = MEDIAN_SIZE,
                     progress: Optional[Callable[[float, str], None]] = None,
                     sigmas: Optional[Sequence[str]] = None) -> dict:
    """DSM from per-view height rasters (each with its RPC); confidences optional (then all 1);
    σ rasters (m, the network's) optional: with them the consistency filter is the
    uncertainty-aware one of :func:`reconstruct_dsm`.

    ``min_confidence`` defaults to the matcher's, read from the ``heightmaps.json`` that
    :func:`estimate_height_maps` wrote beside the first height map (0.5 without one), and
    ``sigmas`` to the σ rasters it lists when it lists these very height maps."""
    from pyproj import CRS

    if len(height_maps) < 2:
        raise PipelineError(f"at least two height maps are needed, got {len(height_maps)}")
    if confidences is not None and len(confidences) != len(height_maps):
        raise PipelineError(f"{len(confidences)} confidence rasters for {len(height_maps)} height maps")
    if sigmas is not None and len(sigmas) != len(height_maps):
        raise PipelineError(f"{len(sigmas)} sigma rasters for {len(height_maps)} height maps")
    meta = {}
    meta_path = os.path.join(os.path.dirname(os.path.abspath(height_maps[0])), "heightmaps.json")
    if os.path.exists(meta_path):
        try:
            meta = json.loads(open(meta_path).read())
        except ValueError:
            meta = {}
    if not isinstance(meta, dict):
        meta = {}
    if min_confidence is None:
        try:
            min_confidence = float(meta.get("min_confidence", 0.5))
        except (ValueError, TypeError):
            min_confidence = 0.5
    listed = meta.get("sigmas")
    if sigmas is None and listed and [os.path.abspath(p) for p in meta.get("height_maps") or []] == \
            [os.path.abspath(p) for p in height_maps] and all(os.path.exists(p) for p in listed):
        sigmas = listed
    loaded = [_read_map(p) for p in height_maps]
    views = [v for v, _ in loaded]
    heights = [h for _, h in loaded]
    confs = [_read_map(p)[1] for p in confidences] if confidences else [np.ones_like(h) for h in heights]
    sig = [_read_map(p)[1] for p in sigmas] if sigmas else None
    for k, (p, h, c) in enumerate(zip(height_maps, heights, confs)):
        if c.shape != h.shape:
            raise PipelineError(f"{p}: the confidence raster has another size than the height map")
        if sig is not None and sig[k].shape != h.shape:
            raise PipelineError(f"{sigmas[k]}: the sigma raster has another size than the height map {p}")
    ref = views[0]
    mid = float(np.nanmedian(heights[0])) if np.isfinite(heights[0]).any() else ref.rpc.height_off
    lon, lat = ref.rpc.localize((ref.width - 1) / 2, (ref.height - 1) / 2, mid)
    out_crs = CRS.from_user_input(crs) if crs else CRS.from_epsg(utm_epsg(float(lon), float(lat)))
    res = float(resolution) if resolution else 2.5 * ground_sampling_distance(ref, ref.rpc.height_off)
    fusion = fuse_and_write(views, heights, confs, out_dsm, res, out_crs, aggregation, min_views,
                            out_points, min_confidence, progress, median=median_size, sigmas=sig)
    summary = {"height_maps": list(height_maps), "points": fusion["points"], "crs": out_crs.to_string(),
               "resolution_m": res, "aggregation": aggregation,
               "uncertainty_rescue": fusion["uncertainty_rescue"], "dsm": out_dsm,
               "dsm_valid_cells": float(np.isfinite(fusion["dsm"]).mean())}
    atomic_write_text(os.path.splitext(out_dsm)[0] + ".json", json.dumps(summary, indent=2))
    return summary
