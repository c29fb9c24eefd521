"""``reconstruct_dsm``: views with RPCs → height maps → consistency → points → DSM.

Stages (each usable alone): :mod:`.views` (set-up, overlap, reference, height
range) → :mod:`.heightmaps` (tiles, GCCC per reference view) →
:mod:`.consistency` (photometric and geometric filter, fused heights) →
:mod:`..fusion` (points in the output CRS, rasterization; max as the paper) →
GeoTIFF (tiled, DEFLATE, nodata, overviews) and a JSON summary, written at
the end and atomically: complete or absent.
"""
from __future__ import annotations

import json
import numbers
import os
import time
from typing import Callable, Optional, Sequence

import numpy as np

from ..geotiff import write_geotiff
from ..matching import GCCCParams, MatcherError, make_matcher
from ..atomic import atomic_write_text
from ..fusion import DSMGrid, Rasterizer, fill_holes, iter_points
from ..fusion.median import nan_median_filter
from ..fusion.las import LasWriter
from ..rpc.geodesy import ground_sampling_distance as rpc_gsd, odd_pixels_spanning, utm_epsg
from .consistency import consistent_heights
from .heightmaps import estimate_all, tile_size_for_memory
from .views import PipelineError, View, prepare



def ground_sampling_distance(view: View, h: float) -> float:
    """Mean ground distance (m) between neighbouring pixels at the image centre, at height h."""
    return rpc_gsd(view.rpc, (view.width - 1) / 2, (view.height - 1) / 2, h)


def median_for_gsd(gsd: float) -> int:
    """The height maps' median size: an odd number of pixels spanning about MEDIAN_GROUND_M on
    the ground (1 = none at ZY-3's 2.1 m; 5 at Pléiades' 0.5 m)."""
    return odd_pixels_spanning(MEDIAN_GROUND_M, gsd)


def _superset_grid(views: Sequence[View], heights, transformer, resolution: float) -> DSMGrid:
    """A grid (aligned on multiples of the resolution) containing every point the maps can give:
    the image outlines at each map's lowest and highest height."""
    xs, ys = [], []
    for v, h in zip(views, heights):
        if not np.isfinite(h).any():
            continue
        for z in (float(np.nanmin(h)), float(np.nanmax(h))):
            ring = v.rpc.footprint(z, points_per_edge=32)
            x, y = transformer.transform(ring[:, 0], ring[:, 1])
            xs.append(np.asarray(x)), ys.append(np.asarray(y))
    if not xs:
        raise PipelineError("no pixel passed the consistency filter: nothing to rasterize "
                            "(check the views' overlap and the height range)")
    x, y = np.concatenate(xs), np.concatenate(ys)
    pad = 2 * resolution
    return DSMGrid.covering(np.array([x.min() - pad, x.max() + pad]),
                            np.array([y.min() - pad, y.max() + pad]), resolution)


def write_height_maps(folder: str, views: Sequence[View], maps, kinds=("height", "confidence")) -> list[str]:
    """Per-view rasters ``<stem>_<kind>.tif`` in image geometry with the view's RPC attached."""
    os.makedirs(folder, exist_ok=True)
    written = []
    for v, arrays in zip(views, maps):
        md = v.rpc.to_gdal_metadata()
        stem = os.path.splitext(os.path.basename(v.path))[0]
        for name, arr in zip(kinds, arrays):
            if arr is None:
                continue
            data = np.where(np.isfinite(arr), arr, -9999.0).astype(np.float32)
            path = os.path.join(folder, f"{stem}_{name}.tif")
            write_geotiff(path, data, rpc=md, nodata=-9999.0)
            written.append(path)
    return written


#: ground extent (m) of the height maps' median before the consistency filter (chosen by eye on
#: the Pléiades triplet at 0.5 m; at 2.1 m GSD it gives 1 = none, which the synthetic benchmarks
#: need: a 5 x 5 median there raised the MAE from 1.79 m to 1.85 m)
MEDIAN_GROUND_M = 2.5
#: None: the size follows the GSD (:func:`median_for_gsd`)
MEDIAN_SIZE = None
#: uncertainty-aware consistency (:func:`.consistency.consistent_heights`, for a matcher that
#: gives σ, the network): a rejected pixel is kept when its own σ is at most this many GSDs
#: (0 = never) and no other view's height h_j lies beyond max(2 m, RESCUE_SIGMA_FACTOR · σ_j)
#: from it (both chosen on the selection scene, seed 1910, README "Uncertainty-aware consistency")
RESCUE_MAX_SIGMA_GSD = 4.0
RESCUE_SIGMA_FACTOR = 1.5


def fuse_and_write(views: Sequence[View], heights, confidences, out_dsm: str, resolution: float, out_crs,
                   aggregation: str = "max", min_views: int = 1, out_points: Optional[str] = None,
                   min_confidence: float = 0.5, report=None, fill: int = 0,
                   median: Optional[int] = MEDIAN_SIZE, sigmas=None) -> dict:
    """Median filter, consistency filter, points in ``out_crs``, rasterization; writes the DSM (and LAS).

    ``sigmas``: None, or the matcher's σ map (m) per view (None entries: the matcher gave none)."""
    from pyproj import Transformer

    report = report or (lambda f, m: None)
    gsd = ground_sampling_distance(views[0], views[0].rpc.height_off)
    if median is None:
        median = median_for_gsd(gsd)
    if median > 1:
        report(0.8, f"{median} x {median} median of the height maps")
        heights = [nan_median_filter(h, median) for h in heights]
    report(0.82, "consistency filter")
    if sigmas is not None and (RESCUE_MAX_SIGMA_GSD <= 0 or any(s is None for s in sigmas)):
        sigmas = None  # no rescue: the plain consistency check
    rescue = None if sigmas is None else {
        "max_own_sigma_m": round(RESCUE_MAX_SIGMA_GSD * gsd, 4), "sigma_factor": RESCUE_SIGMA_FACTOR}
    fused, rescued = consistent_heights(views, heights, confidences, min_confidence=min_confidence,
                                        min_views=min_views, sigmas=sigmas, sigma_factor=RESCUE_SIGMA_FACTOR,
                                        max_own_sigma=RESCUE_MAX_SIGMA_GSD * gsd, return_rescued=True)
    to_out = Transformer.from_crs("EPSG:4326", out_crs, always_xy=True)
    grid = _superset_grid(views, fused, to_out, resolution)
    # rescued points are rasterized with the others (filling only the cells no consistent point
    # reaches was tried: README "Uncertainty-aware consistency")
    raster = Rasterizer(grid, aggregation)
    writer = LasWriter(out_points, grid, out_crs.to_wkt()) if out_points else None
    report(0.9, "rasterizing")
    try:
        for v, h in zip(views, fused):
            for x, y, z in iter_points(h, v.rpc, to_out):
                raster.add(x, y, z)
                if writer is not None:
                    writer.add(x, y, z)
        if raster.points == 0:
            raise PipelineError("no pixel passed the consistency filter: nothing to rasterize "
                                "(check the views' overlap and the height range)")
        dsm, grid = raster.result()
        if fill:
            dsm = fill_holes(dsm, fill)
        wkt = out_crs.to_wkt()
        write_geotiff(out_dsm, np.where(np.isfinite(dsm), dsm, -9999.0).astype(np.float32),
                      geotransform=grid.geotransform(), wkt=wkt, nodata=-9999.0, overviews=True)
        if writer is not None:
            writer.close()
    except BaseException:
        if writer is not None:
            writer.abort()
        raise
    x_size = raster.points
    return {"fused": fused, "rescued": [float(r.mean()) for r in rescued], "points": int(x_size),
            "grid": grid, "dsm": dsm, "median": median,
            "uncertainty_rescue": rescue}


def is_auto(method: Optional[str]) -> bool:
    """True for the method that is chosen from the views ("auto", "" or None)."""
    return method in (None, "", "auto")


def pipeline_matcher(method: str, device: str, model_path: Optional[str], params: Optional[GCCCParams],
                     gsd: Optional[float] = None, adapted: bool = False):
    """The matcher for ``method``; an unknown method, device or bad weights → PipelineError.

    "auto" chooses by the reference view's ground sampling distance ``gsd`` (m) and whether the
    network is to be ``adapted`` to the views (:func:`..matching.default_method`)."""
    try:
        return make_matcher(method, device, model_path, params, gsd, adapted)
    except MatcherError as exc:
        raise PipelineError(str(exc)) from None


def matcher_message(matcher, method: Optional[str], gsd: float, model_path: Optional[str]) -> str:
    """The progress line naming the matcher; says so when "auto" left given weights unused."""
    if not is_auto(method):
        return f"matcher {matcher.name}"
    msg = f"matcher {matcher.name} (automatic at {gsd:.2f} m GSD)"
    if model_path and matcher.name != "tcsatmvs":
        msg += f"; the weights {model_path} are not used: choose the method tcsatmvs to use them"
    return msg


def prepared_matcher(method: str, device: str, model_path: Optional[str], params: Optional[GCCCParams],
                     views: Sequence[str], reference: Optional[str], height_range,
                     report: Callable[[float, str], None], adapt_iterations=0):
    """(matcher, ordered views, (h_lo, h_hi), the reference's GSD in metres at its RPC's height
    offset); ``report`` gets the line naming the matcher. An explicit method is checked before the
    views are read (bad weights fail fast); "auto" is resolved once the reference view is known,
    for a network adapted to the views when ``adapt_iterations`` is above 0."""
    adapted = adaptation_iterations(adapt_iterations) > 0
    matcher = None if is_auto(method) else pipeline_matcher(method, device, model_path, params)
    ordered, heights = prepare(views, reference, height_range)
    gsd = ground_sampling_distance(ordered[0], ordered[0].rpc.height_off)
    if matcher is None:
        matcher = pipeline_matcher(method, device, model_path, params, gsd, adapted)
    report(0.0, matcher_message(matcher, method, gsd, model_path))
    return matcher, ordered, heights, gsd


def adaptation_iterations(iterations) -> int:
    """``adapt_iterations`` as an int (a whole number ≥ 0, numpy integers included), else PipelineError."""
    if isinstance(iterations, bool) or not isinstance(iterations, numbers.Integral) or iterations < 0:
        raise PipelineError(f"adapt_iterations must be a whole number ≥ 0, got {iterations!r}")
    return int(iterations)


def adapt_matcher(matcher, views: Sequence, heights: tuple[float, float], iterations: int,
                  out_model: Optional[str], report: Callable[[float, str], None],
                  is_canceled: Optional[Callable[[], bool]] = None) -> Optional[dict]:
    """Fine-tune the network matcher on ``views`` for ``iterations`` (0: none) before matching
    (:func:`..network.adapt.adapt_model`); ``report`` gets fractions in [0, 1] of the adaptation.
    Returns the adaptation's summary, with ``out_model`` as "model" when given (:func:`save_adapted`
    writes it at the end); None when none ran (0 iterations, or GCCC, which has nothing to adapt —
    the report says so)."""
    iterations = adaptation_iterations(iterations)
    if iterations == 0:
        if out_model:
            raise PipelineError(f"an adapted model ({out_model}) was asked for without adaptation "
                                "iterations: set adapt_iterations > 0")
        return None
    if matcher.name != "tcsatmvs":
        report(0.0, f"adaptation ({iterations} iterations) skipped: it fine-tunes the network and "
                    f"the matcher is {matcher.name} (choose the method tcsatmvs to adapt it)")
        return None
    from ..network.adapt import AdaptationError

    try:
        result = matcher.adapt(views, heights, iterations, report, is_canceled)
    except AdaptationError as exc:
        raise PipelineError(str(exc)) from None
    if result["canceled"]:
        raise InterruptedError("canceled")
    report(1.0, f"adapted to the views: {result['iterations']} iterations in {result['seconds']:.0f} s, "
                f"photometric loss {result['loss_before']:.3f} → {result['loss_after']:.3f}")
    return {**result, "model": out_model} if out_model else result


def save_adapted(matcher, adaptation: Optional[dict], views: Sequence, heights: tuple[float, float]) -> None:
    """Write the adapted weights where ``adaptation`` says (its "model"), once the outputs are
    written (a canceled or failed run leaves none)."""
    if adaptation and adaptation.get("model"):
        from ..network import save_model

        meta = {k: v for k, v in adaptation.items() if k != "model"}
        save_model(matcher.model, adaptation["model"], {"adapted_to": [v.path for v in views],
                                                        "height_range_m": list(heights), **meta})


def reconstruct_dsm(
    views: Sequence[str],
    out_dsm: str,
    method: str = "auto",
    reference: Optional[str] = None,
    height_range: Optional[tuple[Optional[float], Optional[float]]] = None,
    resolution: Optional[float] = None,
    crs: Optional[str] = None,
    max_memory_gb: float = 4.0,
    out_height_maps: Optional[str] = None,
    out_points: Optional[str] = None,
    aggregation: str = "max",
    min_views: int = 1,
    fill_holes_cells: int = 0,
    median_size: Optional[int] = MEDIAN_SIZE,
    params: Optional[GCCCParams] = None,
    device: str = "auto",
    model_path: Optional[str] = None,
    adapt_iterations: int = 0,
    out_adapted_model: Optional[str] = None,
    progress: Optional[Callable[[float, str], None]] = None,
    is_canceled: Optional[Callable[[], bool]] = None,
) -> dict:
    """Reconstruct a DSM from two or more views with RPCs and write it to ``out_dsm``.

    Args:
        views: image paths (each with an RPC GDAL can read, or a sidecar beside it).
        out_dsm: GeoTIFF to write; a JSON summary is written beside it (``.json``).
        method: "gccc" (classical, no weights), "tcsatmvs" (the network; ``model_path``
            its weights, default the shipped ``models/tcsatmvs_synthetic.pt``) or "auto"
            (the default: the network where the shipped weights' card recommends it for the
            reference view's ground sampling distance, else GCCC; ``model_path`` is used when
            the network is chosen).
        device: "auto" (CUDA when torch sees a GPU), "cpu" or "cuda".
        reference: the view whose geometry leads (default: the most nadir); every view
            serves as reference in turn for the height maps.
        height_range: (min, max) metres, either may be None (then the RPCs' intersection).
        resolution: DSM cell in metres (default 2.5 × the reference's GSD at HEIGHT_OFF).
        crs: output CRS ("EPSG:32650", ...; default the UTM zone of the scene centre).
        max_memory_gb: bound for the tile size.
        out_height_maps: folder for per-view height and confidence rasters (image geometry,
            RPC attached), optional.
        out_points: LAS file of the fused points, optional.
        aggregation: "max" (as the paper), "median" or "mean"; min_views: how many other
            views a pixel must agree with; fill_holes_cells: interpolate nodata cells up to this
            many cells from valid ones (0, the default: no interpolation); median_size: a
            NaN-aware k x k median of the height maps before the consistency filter (default:
            about 2.5 m on the ground, :func:`median_for_gsd`; 1 = none).
        adapt_iterations: fine-tune the network on these views, self-supervised, for this many
            iterations before matching (0, the default: none; 300 take about 8 min on a 2-core
            CPU; the network only); out_adapted_model: write the adapted weights there (.pt),
            optional, to match more of the same scene with them (``model_path``).
    Returns:
        the JSON summary (views, reference, height range, tiles, points, completeness, timings).
    """
    from pyproj import CRS

    report = progress or (lambda f, m: None)
    if max_memory_gb <= 0:
        raise PipelineError(f"max_memory_gb must be positive, got {max_memory_gb}")
    t0 = time.perf_counter()
    matcher, ordered, (h_lo, h_hi), gsd = prepared_matcher(method, device, model_path, params, views,
                                                           reference, height_range, report, adapt_iterations)
    ref = ordered[0]
    lon_c, lat_c = ref.rpc.localize((ref.width - 1) / 2, (ref.height - 1) / 2, 0.5 * (h_lo + h_hi))
    if crs is None:
        out_crs = CRS.from_epsg(utm_epsg(float(lon_c), float(lat_c)))
    else:
        try:
            out_crs = CRS.from_user_input(crs)
        except Exception:
            raise PipelineError(f"unknown CRS {crs!r}") from None
    res = float(resolution) if resolution else 2.5 * gsd
    tile_hw = tile_size_for_memory(max_memory_gb, bytes_per_pixel=matcher.bytes_per_tile_pixel)
    timings = {"setup": time.perf_counter() - t0}

    t1 = time.perf_counter()
    adaptation = adapt_matcher(matcher, ordered, (h_lo, h_hi), adapt_iterations, out_adapted_model,
                               lambda f, m: report(0.02 + 0.38 * f, m), is_canceled)
    start = 0.05 if adaptation is None else 0.4
    timings["adaptation"] = time.perf_counter() - t1

    t1 = time.perf_counter()
    maps = estimate_all(ordered, (h_lo, h_hi), matcher, tile_hw,
                        lambda f, m: report(start + (0.8 - start) * f, m), is_canceled)
    timings["height_maps"] = time.perf_counter() - t1
    if is_canceled is not None and is_canceled():
        raise InterruptedError("canceled")

    t2 = time.perf_counter()
    fusion = fuse_and_write(ordered, [m[0] for m in maps], [m[1] for m in maps], out_dsm, res, out_crs,
                            aggregation, min_views, out_points, min_confidence=matcher.min_confidence,
                            report=report, fill=fill_holes_cells, median=median_size,
                            sigmas=[m[2] for m in maps])
    fused, x_size, grid, dsm = fusion["fused"], fusion["points"], fusion["grid"], fusion["dsm"]
    median_size = fusion["median"]
    if out_height_maps:
        write_height_maps(out_height_maps, ordered, [(h, c, s, f) for (h, c, s), f in zip(maps, fused)],
                          kinds=("height", "confidence", "sigma", "fused"))
    timings["fusion"] = time.perf_counter() - t2
    summary = {
        "views": [{"path": v.path, "zenith_deg": round(v.zenith, 4), "size": [v.width, v.height],
                   "height_map_valid": float(np.isfinite(m[0]).mean()),
                   "consistent": float(np.isfinite(f).mean()), "rescued": r}
                  for v, m, f, r in zip(ordered, maps, fused, fusion["rescued"])],
        "reference": ref.path, "method": matcher.name, "method_automatic": is_auto(method),
        "reference_gsd_m": round(gsd, 4), "device": matcher.device,
        "min_confidence": matcher.min_confidence, "height_range_m": [h_lo, h_hi],
        "adaptation": adaptation,
        "tile_size": list(tile_hw), "points": int(x_size), "crs": out_crs.to_string(),
        "resolution_m": res, "aggregation": aggregation, "median_size": median_size,
        "uncertainty_rescue": fusion["uncertainty_rescue"], "dsm": out_dsm,
        "dsm_size": [grid.cols, grid.rows], "dsm_valid_cells": float(np.isfinite(dsm).mean()),
        "timings_s": timings,
    }
    save_adapted(matcher, adaptation, ordered, (h_lo, h_hi))
    atomic_write_text(os.path.splitext(out_dsm)[0] + ".json", json.dumps(summary, indent=2))
    report(1.0, "done")
    return summary
