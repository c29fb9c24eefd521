"""Rasterization of the fused height maps tile by tile of the DSM: memory bounded by one tile.

The DSM's grid (every cell the fused maps can reach) is cut into square tiles. For each tile,
each view's fused raster is read only in the window the tile's ground projects into between
that map's lowest and highest fused height; the window's points go into a
:class:`..fusion.Rasterizer` on the tile grown by the aggregation's reach (one cell for
"gaussian", whose cells take the points within one cell of their centre), so that a cell at a
tile's edge gets the same points as on the whole grid, and into the LAS only when they fall in
the tile itself (each point written once). The tiles go into a work raster of the whole grid;
the DSM is its window of the rows and columns with values, holes filled tile by tile with a
margin of the fill distance (GDAL's fill searches no farther), with overviews.

Grid convention :class:`..fusion.DSMGrid`; pixels RPC native ((0, 0) = centre of the top-left
pixel); heights metres; rasters float32, NaN = none.
"""
from __future__ import annotations

import contextlib
import dataclasses
import os
from typing import Optional, Sequence

import numpy as np

from ..errors import PipelineError
from ..geotiff import blocks, geotiff_writer, read_window
from ..progress import Progress
from ..rpc import RPCModel
from ..rpc.geodesy import utm_epsg
from ..views import View
from .points import iter_points
from .quality import SPREAD_NODATA, CellStats, QualityWork
from .rasterize import GAUSSIAN_RADIUS, DSMGrid, Rasterizer, fill_holes

#: points sampled along each edge of a tile when projecting it into a view
EDGE_POINTS = 9
#: pixels added around a tile's projected window (the RPC's curvature over a tile is far less)
WINDOW_PAD = 2


@dataclasses.dataclass
class TiledDSM:
    """The rasterized grid in a work raster: its path, grid, the points rasterized and the
    window (r0, r1, c0, c1) of the rows and columns holding a value (None: no value)."""

    path: str
    grid: DSMGrid
    points: int
    extent: Optional[tuple[int, int, int, int]]


def dsm_tile_side(block_px: int, gsd: float, resolution: float) -> int:
    """The side (cells, at least 64) of DSM tiles that each read about ``block_px`` x ``block_px``
    pixels of a view of ``gsd`` metres onto cells of ``resolution`` metres."""
    return max(64, int(block_px * gsd / resolution))


def reach_cells(aggregation: str) -> int:
    """How many cells beyond its own a point reaches: one for "gaussian", none otherwise."""
    return int(np.ceil(GAUSSIAN_RADIUS)) if aggregation == "gaussian" else 0


def sub_grid(grid: DSMGrid, r0: int, r1: int, c0: int, c1: int) -> DSMGrid:
    """Rows [r0, r1) and columns [c0, c1) of ``grid`` (indices may lie outside it) as a grid."""
    return DSMGrid(grid.x0 + c0 * grid.resolution, grid.y0 - r0 * grid.resolution, grid.resolution,
                   r1 - r0, c1 - c0)


def tile_window(rpc: RPCModel, tile: DSMGrid, to_geo, z_range: tuple[float, float], width: int,
                height: int) -> Optional[tuple[int, int, int, int]]:
    """The window (r0, r1, c0, c1) of a ``width`` x ``height`` image holding every pixel whose
    point, at a height within ``z_range`` (metres), falls in ``tile``; None when it misses the
    image. ``to_geo``: a pyproj Transformer from the grid's CRS to EPSG:4326 (always_xy)."""
    t = np.linspace(0.0, 1.0, EDGE_POINTS)
    x0, x1 = tile.x0, tile.x0 + tile.cols * tile.resolution
    y1, y0 = tile.y0, tile.y0 - tile.rows * tile.resolution
    xs = np.concatenate([x0 + (x1 - x0) * t, np.full_like(t, x1), x1 - (x1 - x0) * t, np.full_like(t, x0)])
    ys = np.concatenate([np.full_like(t, y1), y1 - (y1 - y0) * t, np.full_like(t, y0), y0 + (y1 - y0) * t])
    lon, lat = (np.asarray(a) for a in to_geo.transform(xs, ys))
    cols, rows = [], []
    for z in z_range:
        c, r = rpc.project(lon, lat, np.full_like(lon, z))
        cols.append(c), rows.append(r)
    c, r = np.concatenate(cols), np.concatenate(rows)
    # pixel (r, c) covers [r - 0.5, r + 0.5): the window's integer rows and columns
    r0 = max(0, int(np.floor(r.min() + 0.5)) - WINDOW_PAD)
    r1 = min(height, int(np.floor(r.max() + 0.5)) + 1 + WINDOW_PAD)
    c0 = max(0, int(np.floor(c.min() + 0.5)) - WINDOW_PAD)
    c1 = min(width, int(np.floor(c.max() + 0.5)) + 1 + WINDOW_PAD)
    return (r0, r1, c0, c1) if r0 < r1 and c0 < c1 else None


def _cells(grid: DSMGrid, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(row, column) of the cell of ``grid`` each point falls in (may lie outside it)."""
    return (np.floor((grid.y0 - y) / grid.resolution).astype(np.int64),
            np.floor((x - grid.x0) / grid.resolution).astype(np.int64))


def superset_grid(views: Sequence[View], ranges: Sequence[Optional[tuple[float, float]]], transformer,
                   resolution: float) -> DSMGrid:
    """A grid (aligned on multiples of the resolution) containing every point the fused maps can
    give: the image outlines at each map's lowest and highest height."""
    xs, ys = [], []
    for v, rng in zip(views, ranges):
        if rng is None:
            continue
        for z in rng:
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


def bounds_grid(bounds: tuple[float, float, float, float], resolution: float) -> DSMGrid:
    """The grid of cells of ``resolution`` (aligned on its multiples) that covers ``bounds``
    (xmin, ymin, xmax, ymax in the DSM's CRS): an area of interest's DSM."""
    xmin, ymin, xmax, ymax = bounds
    x0 = np.floor(xmin / resolution) * resolution
    y0 = np.ceil(ymax / resolution) * resolution
    cols = max(1, int(np.ceil((xmax - x0) / resolution - 1e-9)))
    rows = max(1, int(np.ceil((y0 - ymin) / resolution - 1e-9)))
    return DSMGrid(float(x0), float(y0), float(resolution), rows, cols)


def rasterize_tiles(views: Sequence[View], fused: Sequence[str], ranges: Sequence[Optional[tuple[float, float]]],
                    grid: DSMGrid, out_crs, aggregation: str, side: int, path: str, las=None,
                    progress: Optional[Progress] = None, shift=None, quality: Optional[QualityWork] = None,
                    colours: Optional[Sequence] = None, sigmas: Optional[Sequence[str]] = None) -> TiledDSM:
    """Rasterize the fused rasters ``fused`` (one per view, image geometry; ``ranges`` their
    lowest and highest height, None when empty) onto ``grid`` in ``out_crs``, ``side`` x ``side``
    cells at a time, into the work raster ``path``; every point also goes to ``las`` (a
    :class:`..fusion.las.LasWriter`) once, with its view's ``colours`` (a
    :class:`..fusion.las.ViewColours` per view, or None) and its σ from ``sigmas`` (rasters, or
    None). ``shift``: a callable N(x, y) (m) taken off every height (geoid heights: h − N);
    ``quality``: the points, spread and views of every cell into these work rasters."""
    from pyproj import Transformer

    progress = progress or Progress()
    to_out = Transformer.from_crs("EPSG:4326", out_crs, always_xy=True)
    to_geo = Transformer.from_crs(out_crs, "EPSG:4326", always_xy=True)
    m = reach_cells(aggregation)
    rows_any, cols_any = np.zeros(grid.rows, bool), np.zeros(grid.cols, bool)
    points = 0
    tiles = list(blocks(grid.rows, grid.cols, side))
    with contextlib.ExitStack() as stack:
        write = stack.enter_context(geotiff_writer(path, grid.cols, grid.rows, geotransform=grid.geotransform(),
                                                   wkt=out_crs.to_wkt(), atomic=False))
        if quality is not None:
            q_writers = [stack.enter_context(geotiff_writer(p, grid.cols, grid.rows, atomic=False, dtype=t))
                         for p, t in ((quality.points, np.uint32), (quality.spread, np.float32),
                                      (quality.views, np.uint32))]
        for n, (r0, r1, c0, c1) in enumerate(tiles):
            progress.check()
            progress(n / len(tiles))
            core = sub_grid(grid, r0, r1, c0, c1)
            raster = Rasterizer(sub_grid(grid, r0 - m, r1 + m, c0 - m, c1 + m), aggregation)
            stats = CellStats(core.rows, core.cols) if quality is not None else None
            for i, (v, f, rng) in enumerate(zip(views, fused, ranges)):
                if rng is None:
                    continue
                win = tile_window(v.rpc, raster.grid, to_geo, rng, v.width, v.height)
                if win is None:
                    continue
                block = read_window(f, *win)
                colour = colours[i].window(*win) if las is not None and colours and colours[i] else None
                sigma = read_window(sigmas[i], *win) if las is not None and sigmas else None
                for x, y, z, pr, pc in iter_points(block, v.rpc, to_out, row0=win[0], col0=win[2], pixels=True):
                    progress.check()
                    if shift is not None:
                        z = z - shift(x, y)
                    raster.add(x, y, z)
                    r, c = _cells(core, x, y)
                    own = (r >= 0) & (r < core.rows) & (c >= 0) & (c < core.cols)
                    points += int(own.sum())
                    if stats is not None:
                        stats.add(r[own] * core.cols + c[own], z[own], i)
                    if las is not None and own.any():
                        pr, pc = pr[own], pc[own]
                        las.add(x[own], y[own], z[own], view=i,
                                intensity=None if colour is None else colour[0][pr, pc],
                                rgb=None if colour is None else colour[1][:, pr, pc],
                                sigma=None if sigma is None else sigma[pr, pc])
            if raster.points == 0:
                continue
            dsm, _ = raster.result(crop=False)
            dsm = dsm[m:m + core.rows, m:m + core.cols]
            valid = np.isfinite(dsm)
            rows_any[r0:r1] |= valid.any(axis=1)
            cols_any[c0:c1] |= valid.any(axis=0)
            write(dsm, r0, c0)
            if stats is not None:
                for w, layer in zip(q_writers, stats.layers()):
                    w(layer, r0, c0)
    rows, cols = np.flatnonzero(rows_any), np.flatnonzero(cols_any)
    extent = (int(rows[0]), int(rows[-1]) + 1, int(cols[0]), int(cols[-1]) + 1) if rows.size else None
    return TiledDSM(path, grid, points, extent)


def write_dsm(tiled: TiledDSM, out_dsm: str, wkt: str, nodata: float, side: int, fill_cells: int = 0,
              progress: Optional[Progress] = None, crop: bool = True, quality: Optional[QualityWork] = None,
              quality_out: Optional[dict[str, str]] = None) -> tuple[DSMGrid, float, float]:
    """The DSM at ``out_dsm`` (atomically, with overviews, unit metre): the work raster's window
    of cells with values (``crop``; else the whole grid), holes filled up to ``fill_cells`` cells
    (0 = none) tile by tile; with ``quality`` (the work rasters) and ``quality_out``
    ({layer: path}, :func:`.quality.quality_paths`) the quality layers on the same grid, each
    atomically. Returns (its grid, the share of its cells holding a height, the share filled)."""
    progress = progress or Progress()
    if tiled.extent is None:
        raise PipelineError("no pixel passed the consistency filter: nothing to rasterize "
                            "(check the views' overlap and the height range)")
    e0, e1, f0, f1 = tiled.extent if crop else (0, tiled.grid.rows, 0, tiled.grid.cols)
    grid = sub_grid(tiled.grid, e0, e1, f0, f1)
    valid, filled, m = 0, 0, int(fill_cells)
    tiles = list(blocks(grid.rows, grid.cols, side))
    geo = dict(geotransform=grid.geotransform(), wkt=wkt)
    with contextlib.ExitStack() as stack:
        write = stack.enter_context(geotiff_writer(out_dsm, grid.cols, grid.rows, nodata=nodata, overviews=True,
                                                   unit="metre", description="height", **geo))
        q_write = {}
        if quality is not None and quality_out:
            specs = {"points": (np.uint32, None, None), "spread": (np.float32, SPREAD_NODATA, "metre"),
                     "views": (np.uint32, None, None), "filled": (np.uint8, None, None)}
            for name, (dtype, nd, unit) in specs.items():
                q_write[name] = stack.enter_context(geotiff_writer(quality_out[name], grid.cols, grid.rows, nodata=nd,
                                                                   dtype=dtype, unit=unit, description=name, **geo))
        for n, (r0, r1, c0, c1) in enumerate(tiles):
            progress.check()
            progress(n / len(tiles))
            a0, b0 = max(0, r0 - m), max(0, c0 - m)
            block = read_window(tiled.path, e0 + a0, e0 + min(grid.rows, r1 + m), f0 + b0, f0 + min(grid.cols, c1 + m))
            measured = np.isfinite(block[r0 - a0:r0 - a0 + (r1 - r0), c0 - b0:c0 - b0 + (c1 - c0)])
            if m:
                block = fill_holes(block, m)
            block = block[r0 - a0:r0 - a0 + (r1 - r0), c0 - b0:c0 - b0 + (c1 - c0)]
            has = np.isfinite(block)
            valid += int(has.sum())
            filled += int((has & ~measured).sum())
            write(block, r0, c0)
            if q_write:
                win = (e0 + r0, e0 + r1, f0 + c0, f0 + c1)
                q_write["points"](read_window(quality.points, *win, dtype=np.uint32), r0, c0)
                q_write["spread"](read_window(quality.spread, *win), r0, c0)
                q_write["views"](read_window(quality.views, *win, dtype=np.uint32), r0, c0)
                q_write["filled"]((has & ~measured).astype(np.uint8), r0, c0)
    cells = grid.rows * grid.cols
    return grid, valid / cells, filled / cells


def height_map_on_map(view: View, height: str, out: str, resolution: float, out_crs, nodata: float, side: int,
                      work: str, progress: Optional[Progress] = None) -> str:
    """One view's height raster (image geometry) at ``out`` on a map grid of ``resolution`` metres
    in ``out_crs``: every pixel localized at its own height, Gaussian cells (its
    orthorectification needs no DSM: each pixel carries its height). Returns ``out``."""
    from pyproj import Transformer

    progress = progress or Progress()
    lo, hi = _raster_range(height)
    if lo is None:
        raise PipelineError(f"{height}: the height map holds no height")
    grid = superset_grid([view], [(lo, hi)], Transformer.from_crs("EPSG:4326", out_crs, always_xy=True),
                         resolution)
    tiled = rasterize_tiles([view], [height], [(lo, hi)], grid, out_crs, "gaussian", side,
                            os.path.join(work, "map_grid.tif"), progress=progress.sub(0.0, 0.8))
    try:
        write_dsm(tiled, out, out_crs.to_3d().to_wkt(), nodata, side, progress=progress.sub(0.8, 1.0))
    finally:
        os.unlink(tiled.path)
    return out


def _raster_range(path: str) -> tuple[Optional[float], Optional[float]]:
    """(lowest, highest) value of band 1 (nodata left out), or (None, None) when it has none."""
    from osgeo import gdal

    ds = gdal.Open(path)  # held while its band is used: GDAL frees a band with its dataset
    band = ds.GetRasterBand(1)
    try:
        lo, hi = band.ComputeRasterMinMax(False)
    except RuntimeError:  # every cell nodata
        return None, None
    return (float(lo), float(hi)) if np.isfinite(lo) and np.isfinite(hi) else (None, None)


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
