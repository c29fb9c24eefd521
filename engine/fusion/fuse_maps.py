"""Fusion through windows of per-view rasters: memory bounded by blocks, not by the scene.

The height maps (and confidences, σ) are rasters on disk — the work folder's, assembled from the
matching tiles, or a user's edited ones. Each stage reads them block by block:

1. the median (:func:`..fusion.median.nan_median_filter`) of each block with a margin of half the
   window, so that every pixel sees the neighbours it sees in the whole map;
2. the consistency filter (:func:`.consistency.consistent_pixels`) of each block, reading of
   every other view only the window its pixels reproject into;
3. the rasterization, tile by tile of the DSM (:mod:`.dsm_raster`), reading of each fused map
   only the window a tile covers, and the LAS writer.

The blocks' side follows the memory allowed (:func:`block_side`). The result equals that of the
same stages on whole maps in memory: each pixel's computation is its own.

Pixel convention RPC native; heights metres; rasters float32, NaN (or their nodata) = none.
"""
from __future__ import annotations

import concurrent.futures
import contextlib
import dataclasses
import math
import os
from typing import Iterator, Optional, Sequence

import numpy as np
from scipy import ndimage

from ..geotiff import blocks, gdal_cache_limit, geotiff_writer, read_window
from ..progress import Progress
from ..vertical import UndulationGrid, product_crs
from ..views import View, ground_sampling_distance
from .consistency import consistent_pixels
from .dsm_raster import bounds_grid, dsm_tile_side, height_map_on_map, rasterize_tiles, superset_grid, write_dsm
from .las import LasWriter, ViewColours
from .median import nan_median_filter
from .quality import QualityWork, quality_paths
from .rasterize import DSMGrid
from .settings import FusionSettings, median_for_gsd

NODATA = -9999.0
#: working bytes of a block pixel in the consistency filter (float64 temporaries of its rays)
BYTES_PER_BLOCK_PIXEL = 400


@dataclasses.dataclass
class MapRasters:
    """One view's maps on disk: its :class:`..views.View` (RPC, size) and raster paths; no
    confidence raster = confidence 1 everywhere, no σ raster = no uncertainty rescue; the image
    (a :class:`..views.View` of the same geometry) gives the points their colours."""

    view: View
    height: str
    confidence: Optional[str] = None
    sigma: Optional[str] = None
    #: the image the heights were matched in, for the points' colours (None: none known)
    image: Optional[View] = None


@dataclasses.dataclass
class FusedDSM:
    """What :func:`fuse_rasters` made: per view the fused raster, the share of its pixels
    consistent and the share only the rescue kept; the points; the DSM's grid, the share of its
    cells holding a height and the share filled; the median applied; the rescue's settings (None
    when it did not run); the quality layers ({layer: path}, None: not asked); the CRS written."""

    fused: list[str]
    consistent: list[float]
    rescued: list[float]
    points: int
    grid: DSMGrid
    valid_cells: float
    median: int
    uncertainty_rescue: Optional[dict]
    filled_cells: float = 0.0
    quality: Optional[dict] = None
    crs_wkt: str = ""


def block_side(max_memory_gb: float) -> int:
    """The side (pixels, a multiple of 256 in [256, 4096]) of a square block whose consistency
    temporaries take an eighth of ``max_memory_gb``."""
    side = math.sqrt(max_memory_gb * 1024**3 / 8 / BYTES_PER_BLOCK_PIXEL)
    return int(min(4096, max(256, side // 256 * 256)))


def raster_sampler(paths: Sequence[Optional[str]]):
    """A :data:`.consistency.Sampler` of rasters: reads the window the pixels fall in (a pixel's
    margin around them) and takes the nearest value, as :func:`.consistency.array_sampler` does on
    the whole map."""
    def sample(j, rows, cols):
        r0, c0 = int(np.floor(rows.min())) - 1, int(np.floor(cols.min())) - 1
        r0, c0 = max(0, r0), max(0, c0)
        win = read_window(paths[j], r0, int(np.ceil(rows.max())) + 2, c0, int(np.ceil(cols.max())) + 2)
        return ndimage.map_coordinates(win, [rows - r0, cols - c0], order=0, mode="nearest")
    return sample


def median_rasters(maps: Sequence[MapRasters], size: int, work: str, side: int,
                   progress: Progress) -> list[str]:
    """Each view's height raster through a ``size`` x ``size`` NaN-aware median, block by block
    (a margin of size // 2 around each), into ``work``; returns the paths."""
    m = size // 2
    out = []
    for i, mr in enumerate(maps):
        v = mr.view
        path = os.path.join(work, f"median_v{i}.tif")
        with geotiff_writer(path, v.width, v.height, atomic=False) as write:
            for r0, r1, c0, c1 in blocks(v.height, v.width, side):
                progress.check()
                a0, b0 = max(0, r0 - m), max(0, c0 - m)
                block = read_window(mr.height, a0, r1 + m, b0, c1 + m)
                med = nan_median_filter(block, size)
                write(med[r0 - a0:r0 - a0 + (r1 - r0), c0 - b0:c0 - b0 + (c1 - c0)], r0, c0)
            progress((i + 1) / len(maps))
        out.append(path)
    return out


@dataclasses.dataclass(frozen=True)
class BlockJob:
    """The consistency filter of one block (r0, r1, c0, c1) of view ``i``: everything a worker
    needs (views with their RPCs, raster paths, thresholds), nothing open."""

    i: int
    block: tuple[int, int, int, int]
    views: tuple[View, ...]
    heights: tuple[str, ...]
    confidence: Optional[str]
    sigmas: Optional[tuple[str, ...]]
    min_confidence: float
    fusion: FusionSettings
    max_own_sigma: float


def fuse_block(job: BlockJob) -> tuple[np.ndarray, int, int, float, float]:
    """(the block's fused heights (NaN = rejected), pixels kept, pixels only the rescue kept,
    lowest and highest fused height (inf, −inf without any))."""
    views = job.views
    r0, r1, c0, c1 = job.block
    h = read_window(job.heights[job.i], r0, r1, c0, c1)
    c = read_window(job.confidence, r0, r1, c0, c1) if job.confidence else np.ones_like(h)
    ok = np.isfinite(h) & (c >= job.min_confidence)  # photometric filter
    fused = np.full(h.shape, np.nan, np.float32)
    rr, cc = np.nonzero(ok)
    if rr.size == 0:
        return fused, 0, 0, np.inf, -np.inf
    rescue = job.sigmas is not None
    own = read_window(job.sigmas[job.i], r0, r1, c0, c1)[rr, cc] if rescue else None
    value, keep, saved = consistent_pixels(job.i, views, rr + r0, cc + c0, h[rr, cc].astype(np.float64), own,
                                           raster_sampler(job.heights),
                                           raster_sampler(job.sigmas) if rescue else None, job.fusion,
                                           job.max_own_sigma)
    fused[rr[keep], cc[keep]] = value[keep].astype(np.float32)
    if not keep.any():
        return fused, 0, 0, np.inf, -np.inf
    fk = fused[rr[keep], cc[keep]]
    return fused, int(keep.sum()), int(saved.sum()), float(fk.min()), float(fk.max())


def fusion_threads() -> int:
    """Blocks fused side by side in-process: one a core."""
    return max(1, os.cpu_count() or 1)


def consistency_side(maps: Sequence[MapRasters], side: int, client) -> int:
    """The consistency blocks' side: in-process, ``side`` shared by the blocks that run side by
    side (the memory bound holds for all of them) and halved (down to 256) until there are two
    blocks a thread, so that the threads end together; on a cluster, ``side``. The blocks do not
    change the result (each pixel is filtered alone)."""
    if client is not None:
        return side
    threads = fusion_threads()
    if threads <= 1:
        return side
    s = max(256, int(side / math.sqrt(threads)) // 256 * 256)
    while s > 256 and sum(1 for m in maps for _ in blocks(m.view.height, m.view.width, s)) < 2 * threads:
        s //= 2
    return s


def run_block_task(job: BlockJob, path: str) -> tuple[int, int, float, float]:
    """What a worker runs: :func:`fuse_block`, its array saved to ``path`` (.npy, atomically)."""
    fused, kept, saved, lo, hi = fuse_block(job)
    tmp = f"{path[:-4]}.tmp-{os.getpid()}.npy"
    np.save(tmp, fused)
    os.replace(tmp, path)
    return kept, saved, lo, hi


def _run_blocks(jobs: Sequence[BlockJob], client, work: str, progress: Progress) -> Iterator:
    """(job, (fused array, kept, saved, lo, hi)) of every job as it is done, in-process or as the
    tasks of ``client`` (their arrays through ``work``/blocks; a cancellation cancels them)."""
    if client is None:
        # the blocks side by side (numpy releases the GIL in its arithmetic), yielded in order
        threads = min(fusion_threads(), len(jobs))
        pool = concurrent.futures.ThreadPoolExecutor(threads) if threads > 1 else None
        results = pool.map(fuse_block, jobs) if pool else map(fuse_block, jobs)
        try:
            for n, (job, out) in enumerate(zip(jobs, results)):
                progress.check()
                progress(n / max(len(jobs), 1))
                yield job, out
        finally:
            if pool:
                pool.shutdown(cancel_futures=True)
        return
    from distributed import as_completed

    folder = os.path.join(work, "blocks")
    os.makedirs(folder, exist_ok=True)
    paths = [os.path.join(folder, f"v{j.i}_r{j.block[0]}_c{j.block[2]}.npy") for j in jobs]
    futures = [client.submit(run_block_task, j, p, pure=False) for j, p in zip(jobs, paths)]
    index = {f.key: k for k, f in enumerate(futures)}
    try:
        for n, future in enumerate(as_completed(futures), start=1):
            kept, saved, lo, hi = future.result()
            progress.check()
            progress(n / len(futures), f"{n} of {len(futures)} fusion blocks on the cluster")
            k = index[future.key]
            fused = np.load(paths[k])
            os.unlink(paths[k])
            yield jobs[k], (fused, kept, saved, lo, hi)
    except BaseException:
        client.cancel(futures)
        raise


def fuse_rasters(maps: Sequence[MapRasters], out_dsm: str, resolution: float, out_crs, min_confidence: float,
                 work: str, fusion: FusionSettings = FusionSettings(), out_points: Optional[str] = None,
                 max_memory_gb: float = 4.0, progress: Optional[Progress] = None,
                 side: Optional[int] = None, client=None, bounds: Optional[tuple] = None,
                 out_quality: Optional[str] = None) -> FusedDSM:
    """Median, consistency filter, points in ``out_crs``, rasterization, block by block (of
    ``side`` pixels; None = :func:`block_side` of ``max_memory_gb``); writes the DSM (and the
    LAS) atomically, and the intermediate rasters into the folder ``work`` (on storage every
    worker sees where ``client``, a ``distributed.Client``, runs the consistency blocks as its
    tasks). The uncertainty rescue runs when every view has a σ raster (the network's). GDAL's
    block cache is held to an eighth of ``max_memory_gb`` meanwhile. ``bounds``: (xmin, ymin,
    xmax, ymax) in ``out_crs`` that the DSM covers exactly (an area of interest; nodata where no
    point falls); None: the cells the points reach. Heights and the products' CRS are in
    ``fusion.vertical_datum`` (``out_crs`` is the horizontal CRS); ``out_quality``: a folder for
    the quality layers (:mod:`.quality`)."""
    with gdal_cache_limit(int(max_memory_gb * 1024**3 / 8)):
        return _fuse_rasters(maps, out_dsm, resolution, out_crs, min_confidence, work, fusion, out_points,
                             max_memory_gb, progress or Progress(), side, client, bounds, out_quality)


def _fuse_rasters(maps, out_dsm, resolution, out_crs, min_confidence, work, fusion, out_points, max_memory_gb,
                  progress: Progress, side, client, bounds, out_quality) -> FusedDSM:
    from pyproj import Transformer

    views = [m.view for m in maps]
    os.makedirs(work, exist_ok=True)
    side = block_side(max_memory_gb) if side is None else int(side)
    gsd = ground_sampling_distance(views[0], views[0].rpc.height_off)
    median = median_for_gsd(gsd) if fusion.median_size is None else fusion.median_size
    heights = [m.height for m in maps]
    if median > 1:
        progress(0.0, f"{median} x {median} median of the height maps")
        heights = median_rasters(maps, median, work, side, progress.sub(0.0, 0.1))
    progress.check()
    progress(0.1, "consistency filter")
    max_own_sigma = fusion.rescue_max_sigma_gsd * gsd
    rescue_on = max_own_sigma > 0 and all(m.sigma for m in maps)
    rescue = {"max_own_sigma_m": round(fusion.rescue_max_sigma_gsd * gsd, 4),
              "sigma_factor": fusion.rescue_sigma_factor} if rescue_on else None
    stage = progress.sub(0.1, 0.5)
    sigmas = tuple(m.sigma for m in maps) if rescue_on else None
    side_c = consistency_side(maps, side, client)
    jobs = [BlockJob(i, b, tuple(views), tuple(heights), mr.confidence, sigmas, float(min_confidence), fusion,
                     float(max_own_sigma))
            for i, mr in enumerate(maps) for b in blocks(mr.view.height, mr.view.width, side_c)]
    fused_paths = [os.path.join(work, f"fused_v{i}.tif") for i in range(len(views))]
    kept, saved, lo, hi = ([0] * len(views), [0] * len(views), [np.inf] * len(views), [-np.inf] * len(views))
    with contextlib.ExitStack() as stack:
        writers = [stack.enter_context(geotiff_writer(p, v.width, v.height, atomic=False))
                   for p, v in zip(fused_paths, views)]
        for job, (fused, k, sv, blo, bhi) in _run_blocks(jobs, client, work, stage):
            progress.check()
            i = job.i
            writers[i](fused, job.block[0], job.block[2])  # each block written as it comes: no whole map held
            kept[i], saved[i], lo[i], hi[i] = kept[i] + k, saved[i] + sv, min(lo[i], blo), max(hi[i], bhi)
    sizes = [v.width * v.height for v in views]
    consistent = [k / n for k, n in zip(kept, sizes)]
    rescued = [sv / n for sv, n in zip(saved, sizes)]
    ranges = [(a, b) if k else None for k, a, b in zip(kept, lo, hi)]
    to_out = Transformer.from_crs("EPSG:4326", out_crs, always_xy=True)
    grid = superset_grid(views, ranges, to_out, resolution) if bounds is None else bounds_grid(bounds, resolution)
    # rescued points are rasterized with the others (docs/pipeline.md: filling only the cells no
    # consistent point reaches was measured and did worse)
    datum = fusion.vertical_datum
    wkt = product_crs(out_crs, datum).to_wkt()
    shift = None
    if datum != "ellipsoid":
        g = grid
        pad = 4 * resolution
        shift = UndulationGrid((g.x0 - pad, g.y0 - g.rows * g.resolution - pad, g.x0 + g.cols * g.resolution + pad,
                                g.y0 + pad), out_crs, datum)
    colours = [ViewColours(m.image) if m.image is not None else None for m in maps] if out_points else None
    point_sigmas = [m.sigma for m in maps] if out_points and all(m.sigma for m in maps) else None
    writer = LasWriter(out_points, grid, wkt, sigma=point_sigmas is not None) if out_points else None
    quality = QualityWork.in_folder(work) if out_quality else None
    quality_out = quality_paths(out_quality, out_dsm) if out_quality else None
    progress(0.5, "rasterizing")
    tile = dsm_tile_side(side, gsd, resolution)
    try:
        tiled = rasterize_tiles(views, fused_paths, ranges, grid, out_crs, fusion.aggregation, tile,
                                os.path.join(work, "dsm_grid.tif"), writer, progress.sub(0.5, 0.9), shift=shift,
                                quality=quality, colours=colours, sigmas=point_sigmas)
        progress(0.9, "writing the DSM")
        if out_quality:
            os.makedirs(out_quality, exist_ok=True)
        grid, valid, filled = write_dsm(tiled, out_dsm, wkt, NODATA, tile, fusion.fill_holes_cells,
                                        progress.sub(0.9, 0.97), crop=bounds is None, quality=quality,
                                        quality_out=quality_out)
        progress.check()
        if writer is not None:
            writer.close()
    except BaseException:
        if writer is not None:
            writer.abort()
        raise
    return FusedDSM(fused_paths, consistent, rescued, tiled.points, grid, valid, median, rescue, filled,
                    quality_out, wkt)


def copy_raster(src: str, dst: str, rpc: dict, side: int = 2048, progress: Optional[Progress] = None) -> str:
    """``src`` (float32, NaN = none) as a GeoTIFF in image geometry with ``rpc`` attached and
    nodata −9999, block by block and atomically; returns ``dst``."""
    from osgeo import gdal

    ds = gdal.Open(src)
    width, height = ds.RasterXSize, ds.RasterYSize
    ds = None
    with geotiff_writer(dst, width, height, rpc=rpc, nodata=NODATA) as write:
        for r0, r1, c0, c1 in blocks(height, width, side):
            if progress is not None:
                progress.check()
            write(read_window(src, r0, r1, c0, c1), r0, c0)
    return dst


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
    cells of ``resolution`` metres in ``out_crs``, nodata −9999 (:func:`.dsm_raster.height_map_on_map`),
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
                                     NODATA, side, work, progress.sub(i / len(views), (i + 1) / len(views))))
    return out
