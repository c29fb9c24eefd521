"""The run as stages with typed data between them.

    views (paths) ──orient──▶ OrientedViews ──estimate──▶ HeightMaps ──fuse──▶ FusedDSM

- :func:`orient`: the views read with their RPCs, the reference first, the height range, and the
  RPCs oriented to each other (tie points, block adjustment; :mod:`..orientation`).
- :func:`estimate`: a matcher (:mod:`.matchers`, adapted to the views where it can be and is
  asked to) gives every view a height map, tile by tile (:mod:`.tiled_matching`), in-process or
  on a dask cluster, into rasters on disk.
- :func:`fuse`: the height maps' median, consistency filter, points and DSM
  (:func:`..fusion.fuse_maps.fuse_rasters`).

Each stage takes the :class:`RunContext` (progress, cancellation, dask client, work folder,
memory bound) and adds its part to the context's :class:`.summary.RunSummary`. The entry points
(:mod:`.run`) are compositions of these stages: ``reconstruct_dsm`` = fuse ∘ estimate ∘ orient,
``estimate_height_maps`` = estimate ∘ orient, ``fuse_height_maps`` = fuse of saved height maps.

Pixel convention RPC native; heights metres above the ellipsoid; rasters float32.
"""
from __future__ import annotations

import dataclasses
import os
import time
from typing import Optional, Sequence

import numpy as np

from ..acquisition import MAX_SPAN, acquisition_time, time_span
from ..errors import PipelineError
from ..extent import Extent
from ..fusion.dsm_raster import output_crs
from ..fusion.fuse_maps import NODATA, FusedDSM, MapRasters, fuse_rasters, write_height_maps_on_map
from ..fusion.settings import FusionSettings
from ..orientation import orient_views
from ..progress import Progress
from ..vertical import horizontal_part
from ..views import View, ground_sampling_distance, prepare_run
from .matchers import ADAPT, WEIGHTS, Matcher, MatcherSpec, is_auto, make_matcher, methods_with
from .settings import MatcherSettings, OrientationSettings, RunSettings
from .summary import RunSummary
from .tile_tasks import WorkFolder, run_key, tile_tasks, tiles_to_rasters
from .tiled_matching import estimate_all, tile_parallelism, tile_size_for_memory

#: the share of :func:`estimate`'s progress the adaptation takes, and where matching starts without one
ADAPT_SHARE, MATCH_START = 0.35 / 0.75, 0.01 / 0.75


@dataclasses.dataclass
class RunContext:
    """What every stage of one run shares: its settings, the dask client (None: in-process), the
    work folder's path and the summary the stages fill."""

    settings: RunSettings
    work_path: str
    client: object = None
    summary: RunSummary = dataclasses.field(default_factory=RunSummary)


@dataclasses.dataclass
class OrientedViews:
    """The views of a run, reference first, with their RPCs as oriented; the height range searched
    (m); the reference's GSD (m, at its RPC's height offset, as delivered: the unit of the DSM's
    default cell); the area of interest the views were cut to (None = their whole overlap); the
    initial DEM in memory (:class:`..dem.LoadedDEM`; None = none)."""

    views: list[View]
    heights: tuple[float, float]
    gsd: float
    extent: Optional[Extent] = None
    dem: object = None


@dataclasses.dataclass
class HeightMaps:
    """Every view's height map on disk (:class:`..fusion.fuse_maps.MapRasters`, in view order,
    reference first), the photometric threshold of their matcher, the range they were searched
    over (m), the reference's GSD (m) and the extent as in :class:`OrientedViews`."""

    maps: list[MapRasters]
    min_confidence: float
    heights: tuple[float, float]
    gsd: float
    extent: Optional[Extent] = None

    @property
    def views(self) -> list[View]:
        return [m.view for m in self.maps]


def choose_matcher(settings: MatcherSettings, gsd: Optional[float] = None) -> Matcher:
    """The matcher of ``settings``; "auto" is resolved for views of ``gsd`` (m) and for a matcher
    adapted to them when ``settings.adapt_iterations`` > 0."""
    return make_matcher(settings.method, settings.device, settings.model_path, settings.gccc, gsd,
                        settings.adapt_iterations > 0, settings.network)


def orient(views: Sequence[str], settings: OrientationSettings, ctx: RunContext,
           progress: Progress) -> OrientedViews:
    """The views read and ordered (the reference first, :func:`..views.prepare`), the height range,
    and the RPCs oriented to each other unless ``settings.adjust`` is "none" (tie points and the
    block adjustment, :func:`..orientation.orient_views`). Adds the views, reference, range and
    orientation to the summary. ``progress``: this stage's share of the run's."""
    t0 = time.perf_counter()
    prepared = prepare_run(views, settings.reference, settings.height_range, settings.band,
                           list(settings.masks) if settings.masks is not None else None, settings.extent,
                           settings.initial_dem, settings.heights_datum)
    ordered, heights = prepared.views, prepared.heights
    gsd = ground_sampling_distance(ordered[0], ordered[0].rpc.height_off)
    s = ctx.summary
    s.reference, s.height_range_m, s.reference_gsd_m = ordered[0].path, list(heights), round(gsd, 4)
    given = settings.height_range or (None, None)
    s.height_range_from = ("initial DEM" if prepared.dem is not None else
                           "given" if given[0] is not None and given[1] is not None else "RPCs")
    s.band = settings.band
    if prepared.dem is not None:
        d = prepared.dem
        s.initial_dem = {"path": d.path, "converted_from": d.geoid or "ellipsoid", "margin_m": d.margin_m}
        kind = d.geoid.upper() + " geoid" if d.geoid else "ellipsoidal"
        progress(0.0, f"initial DEM {os.path.basename(d.path)} ({kind} heights): the range "
                      f"{heights[0]:.1f}–{heights[1]:.1f} m, each tile its own within it")
    if settings.extent is not None:
        s.extent = settings.extent.to_dict()
        progress(0.0, "extent " + settings.extent.describe() + ": windows " + "; ".join(
            f"{os.path.basename(v.path)} {v.width} × {v.height} px at ({v.col0}, {v.row0})" for v in ordered))
    progress(0.0, f"matching band {settings.band}" if settings.band else "matching the mean of each view's bands")
    s.timings_s["setup"] = time.perf_counter() - t0
    acquired = [acquisition_time(v.path) for v in ordered]
    t1 = time.perf_counter()
    tie_heights = None
    if settings.adjust != "none":
        o = orient_views(ordered, heights, settings.adjust, 0, progress=progress, anchor=settings.anchor)
        ordered, s.orientation = o.views, o.summary()
        tie_heights = o.adjustment.tie_heights
    heights = searched_heights(ordered, heights, settings.height_range, prepared.dem, tie_heights, s, progress)
    s.record_views(ordered, windows=settings.extent is not None, height=0.5 * (heights[0] + heights[1]))
    record_times(s, acquired, progress)
    s.timings_s["orientation"] = time.perf_counter() - t1
    return OrientedViews(list(ordered), heights, gsd, settings.extent, prepared.dem)


def searched_heights(views, heights: tuple[float, float], given, dem, tie_heights, summary,
                     progress: Progress) -> tuple[float, float]:
    """The run's height range (m, ellipsoidal): ``heights`` (the given or the RPCs' range, or the
    initial DEM's) unless a bound comes from the RPCs and the tie points narrow it
    (:func:`..orientation.height_range.tie_point_range`; without an orientation the tie points
    are searched for this alone: ``tie_heights`` None). Records the range and its source in
    ``summary``."""
    given = given or (None, None)
    if dem is not None or (given[0] is not None and given[1] is not None):
        return heights
    from ..orientation.height_range import tie_extent, tie_point_range

    if tie_heights is None:
        from ..orientation import find_tie_points

        try:
            tie_heights = find_tie_points(views, heights, progress=progress.sub(0.0, 1.0)).height
        except PipelineError:  # too little texture for tie points: the views are matched over the RPCs' range
            tie_heights = None
    kept = (heights[0] if given[0] is not None else None, heights[1] if given[1] is not None else None)
    narrowed = tie_point_range(tie_heights, heights, kept)
    if narrowed is None:
        progress(1.0, f"heights {heights[0]:.1f}–{heights[1]:.1f} m (the RPCs'; the tie points do not narrow them)")
        return heights
    n, p_lo, p_hi = tie_extent(tie_heights)
    progress(1.0, f"heights {narrowed[0]:.1f}–{narrowed[1]:.1f} m searched: {n} tie points, 98 % of them at "
                  f"{p_lo:.1f}–{p_hi:.1f} m, with a margin (the RPCs' {heights[0]:.1f}–{heights[1]:.1f} m)")
    summary.height_range_m, summary.height_range_from = list(narrowed), "tie points"
    return narrowed


def record_times(s, acquired, progress: Progress) -> None:
    """Each view's acquisition time (and its source) into the summary ``s``, a progress line
    naming them, and a warning when they span more than :data:`..acquisition.MAX_SPAN`."""
    for record, (when, source) in zip(s.views, acquired):
        if when is not None:
            record.acquired = when.isoformat().replace("+00:00", "Z")
            record.acquired_from = source
    known = [(r.path, r.acquired) for r in s.views if r.acquired]
    if known:
        progress(0.0, "acquired: " + "; ".join(f"{os.path.basename(p)} {t}" for p, t in known))
    span = time_span([when for when, _ in acquired])
    if span is not None and span > MAX_SPAN:
        progress(0.0, f"warning: the views were acquired {span.total_seconds() / 86400:.1f} days apart: the ground "
                      "may have changed between them (vegetation, construction, water, snow), which the matching "
                      "cannot tell from relief")


def orient_and_choose(views: Sequence[str], orientation: OrientationSettings, settings: MatcherSettings,
                      ctx: RunContext, progress: Progress) -> tuple[OrientedViews, Matcher]:
    """:func:`orient` and the matcher of ``settings``: an explicit method is built before the views
    are read (bad weights fail fast), "auto" once the reference's GSD is known; ``progress`` (the
    orientation's share) gets the line naming it."""
    matcher = None if is_auto(settings.method) else choose_matcher(settings)
    oriented = orient(views, orientation, ctx, progress)
    matcher = matcher or choose_matcher(settings, oriented.gsd)
    ctx.summary.method_reason = matcher_message(matcher, settings, oriented.gsd)
    progress(0.0, ctx.summary.method_reason)
    return oriented, matcher


def matcher_message(matcher: Matcher, settings: MatcherSettings, gsd: float) -> str:
    """The progress line naming the matcher; says so when "auto" left given weights unused."""
    if not is_auto(settings.method):
        return f"matcher {matcher.name}"
    msg = f"matcher {matcher.name} (automatic at {gsd:.2f} m GSD)"
    if settings.model_path and WEIGHTS not in matcher.capabilities:
        msg += (f"; the weights {settings.model_path} are not used: choose the method "
                f"{' or '.join(methods_with(WEIGHTS))} to use them")
    return msg


def adapt(matcher: Matcher, oriented: OrientedViews, iterations: int, out_model: Optional[str],
          progress: Progress) -> Optional[dict]:
    """Fine-tune ``matcher`` on the views for ``iterations`` (0: none) before matching, where it
    can adapt (:data:`.matchers.ADAPT`). Returns the adaptation's summary, with ``out_model`` as
    "model" when given (:func:`save_adapted` writes it at the end); None when none ran (0
    iterations, or a matcher that cannot adapt — the progress log says so)."""
    if iterations == 0:
        if out_model:
            raise PipelineError(f"an adapted model ({out_model}) was asked for without adaptation "
                                "iterations: set adapt_iterations > 0")
        return None
    if ADAPT not in matcher.capabilities:
        progress(0.0, f"adaptation ({iterations} iterations) skipped: the matcher {matcher.name} has "
                      f"nothing to adapt (choose the method {' or '.join(methods_with(ADAPT))} to adapt it)")
        return None
    result = matcher.adapt(oriented.views, oriented.heights, iterations, progress)
    if result["canceled"]:
        raise InterruptedError("canceled")
    progress(1.0, f"adapted to the views: {result['iterations']} iterations in {result['seconds']:.0f} s, "
                  f"photometric loss {result['loss_before']:.3f} → {result['loss_after']:.3f}")
    return {**result, "model": out_model} if out_model else result


def save_adapted(matcher: Matcher, adaptation: Optional[dict], oriented: OrientedViews) -> None:
    """Write the adapted weights where ``adaptation`` says (its "model"), once the outputs are
    written (a canceled or failed run leaves none)."""
    if adaptation and adaptation.get("model"):
        meta = {k: v for k, v in adaptation.items() if k != "model"}
        matcher.save_weights(adaptation["model"], {"adapted_to": [v.path for v in oriented.views],
                                                   "height_range_m": list(oriented.heights), **meta})


def estimate(oriented: OrientedViews, matcher: Matcher, settings: MatcherSettings, ctx: RunContext,
             progress: Progress, maps_folder: Optional[str] = None,
             out_adapted_model: Optional[str] = None) -> HeightMaps:
    """Every view's height map (each view the reference in turn, the others its sources), tile by
    tile into the work folder (the tiles of an interrupted run of the same views, range, matcher
    and adaptation are reused), in-process or on the context's dask cluster; the matcher first
    adapted to the views when ``settings.adapt_iterations`` > 0 (the adapted weights saved into
    the work folder for the workers, and to ``out_adapted_model`` by :func:`save_adapted`).

    The maps are assembled as rasters: work rasters (NaN = none) in the work folder, or, with
    ``maps_folder``, ``<view stem>_<kind>.tif`` there with nodata −9999 and the view's RPC, each
    written atomically. Adds the matcher, adaptation, tiling and maps to the summary.
    ``progress``: this stage's share of the run's (the adaptation takes its first :data:`ADAPT_SHARE`)."""
    s, views, heights = ctx.summary, oriented.views, oriented.heights
    tile_hw = tile_size_for_memory(ctx.settings.max_memory_gb, bytes_per_pixel=matcher.bytes_per_tile_pixel)
    s.method, s.method_automatic, s.device = matcher.name, is_auto(settings.method), matcher.device
    s.min_confidence, s.tile_size, s.scheduler = matcher.min_confidence, list(tile_hw), ctx.settings.scheduler or None

    t0 = time.perf_counter()
    s.adaptation = adapt(matcher, oriented, settings.adapt_iterations, out_adapted_model,
                         progress.sub(0.0, ADAPT_SHARE))
    s.timings_s["adaptation"] = time.perf_counter() - t0

    t1 = time.perf_counter()
    spec = MatcherSpec(matcher.name, settings.device, settings.model_path, settings.gccc, settings.network)
    tasks = tile_tasks(views, heights, tile_hw, oriented.dem)
    key = run_key(views, heights, spec, tile_hw,
                  {"adapt_iterations": settings.adapt_iterations if s.adaptation else 0,
                   "tile_heights": [t.heights for t in tasks] if oriented.dem is not None else None})
    if oriented.dem is not None:
        spans = [t.heights[1] - t.heights[0] for t in tasks]
        s.initial_dem["tile_range_m"] = {"mean": round(float(np.mean(spans)), 1), "max": round(float(max(spans)), 1)}
    work = WorkFolder(ctx.work_path, key)
    work.open()
    client = ctx.client
    if client is not None:
        if s.adaptation is not None:
            adapted = os.path.join(work.path, "adapted.pt")
            matcher.save_weights(adapted)
            spec = dataclasses.replace(spec, model_path=adapted)
        progress(0.0, f"matching on the dask cluster {client.scheduler.address} "
                      f"({len(client.scheduler_info().get('workers', {}))} workers)")
    matching = progress.sub(MATCH_START if s.adaptation is None else ADAPT_SHARE, 1.0)
    parallel = tile_parallelism(ctx.settings.max_memory_gb, tile_hw, matcher.bytes_per_tile_pixel)
    if client is None:
        s.tiles_at_once = parallel
    estimate_all(views, heights, matcher, tile_hw, matching, work=work, client=client, spec=spec, tasks=tasks,
                 assemble_maps=False, parallel=parallel)
    progress.check()

    if maps_folder is None:
        rasters, valid = tiles_to_rasters(views, tasks, work, os.path.join(work.path, "maps"), progress=progress)
    else:
        names = [os.path.splitext(os.path.basename(v.path))[0] for v in views]
        rasters, valid = tiles_to_rasters(views, tasks, work, maps_folder, names, nodata=NODATA, with_rpc=True,
                                          progress=progress)
        with_sigma = all("sigma" in r for r in rasters)
        s.height_maps = [r["height"] for r in rasters]
        s.confidences = [r["confidence"] for r in rasters]
        s.sigmas = [r["sigma"] for r in rasters] if with_sigma else None
    for record, share in zip(s.views, valid):
        record.height_map_valid = share
    s.timings_s["height_maps"] = time.perf_counter() - t1
    maps = [MapRasters(v, r["height"], r["confidence"], r.get("sigma"), image=v) for v, r in zip(views, rasters)]
    return HeightMaps(maps, matcher.min_confidence, heights, oriented.gsd, oriented.extent)


def fuse(maps: HeightMaps, out_dsm: str, fusion: FusionSettings, ctx: RunContext, progress: Progress,
         out_points: Optional[str] = None, out_quality: Optional[str] = None) -> FusedDSM:
    """The DSM of the height maps into ``out_dsm`` (their points into ``out_points``, LAS or LAZ,
    the quality layers into the folder ``out_quality``):
    the median, the consistency filter (the uncertainty rescue where every map has a σ), points in
    the DSM's CRS (``fusion.crs``, default the UTM zone of the scene centre) and the rasterization
    at ``fusion.resolution`` (default :data:`..fusion.settings.RESOLUTION_GSD` GSDs), block by
    block within the memory bound, the consistency blocks on the context's dask cluster where
    there is one. Adds the fusion to the summary. ``progress``: this stage's share of the run's."""
    t0 = time.perf_counter()
    s = ctx.summary
    min_confidence = maps.min_confidence if fusion.min_confidence is None else fusion.min_confidence
    out_crs, res = dsm_grid(maps, fusion)
    bounds = maps.extent.bounds_in(out_crs) if maps.extent is not None else None
    fused = fuse_rasters(maps.maps, out_dsm, res, out_crs, min_confidence, os.path.join(ctx.work_path, "fusion"),
                         fusion, out_points, ctx.settings.max_memory_gb, progress, client=ctx.client, bounds=bounds,
                         out_quality=out_quality)
    for record, kept, saved in zip(s.views, fused.consistent, fused.rescued):
        record.consistent, record.rescued = kept, saved
    s.min_confidence, s.points, s.crs, s.resolution_m = min_confidence, fused.points, out_crs.to_string(), res
    s.aggregation, s.median_size, s.uncertainty_rescue = fusion.aggregation, fused.median, fused.uncertainty_rescue
    s.dsm, s.dsm_size, s.dsm_valid_cells = out_dsm, [fused.grid.cols, fused.grid.rows], fused.valid_cells
    s.dsm_filled_cells, s.vertical_datum, s.quality = fused.filled_cells, fusion.vertical_datum, fused.quality
    s.crs_name, s.point_cloud = _crs_name(fused.crs_wkt), out_points
    _add_fusion_time(s, t0)
    return fused


def maps_on_map(maps: HeightMaps, folder: str, fusion: FusionSettings, ctx: RunContext,
                progress: Progress) -> list[str]:
    """Each view's height map on the DSM's grid (cells of ``fusion.resolution`` in ``fusion.crs``,
    defaults as :func:`fuse`), ``<stem>_height_ortho.tif`` in ``folder``; adds them to the summary."""
    t0 = time.perf_counter()
    out_crs, res = dsm_grid(maps, fusion)
    ctx.summary.height_maps_ortho = write_height_maps_on_map(
        folder, maps.views, [m.height for m in maps.maps], res, out_crs,
        ctx.settings.max_memory_gb, os.path.join(ctx.work_path, "on_map"), progress)
    _add_fusion_time(ctx.summary, t0)
    return ctx.summary.height_maps_ortho


def dsm_grid(maps: HeightMaps, fusion: FusionSettings):
    """(pyproj CRS, cell in metres) of the DSM of ``maps``: ``fusion.crs`` or the UTM zone of the
    reference's centre, ``fusion.resolution`` or :data:`..fusion.settings.RESOLUTION_GSD` GSDs."""
    crs = horizontal_part(output_crs(fusion.crs, maps.maps[0].view, maps.heights), fusion.vertical_datum)
    return crs, fusion.cell(maps.gsd)


def _crs_name(wkt: str) -> Optional[str]:
    from pyproj import CRS

    return CRS.from_wkt(wkt).name if wkt else None


def _add_fusion_time(summary: RunSummary, t0: float) -> None:
    summary.timings_s["fusion"] = summary.timings_s.get("fusion", 0.0) + time.perf_counter() - t0


__all__ = ["RunContext", "OrientedViews", "HeightMaps", "orient", "choose_matcher", "orient_and_choose", "estimate",
           "fuse", "maps_on_map", "dsm_grid", "save_adapted"]
