"""Rasterization of 3-D points onto a regular DSM grid (the paper's section 2.5).

Points (UTM easting, northing, height) are binned into cells of ``resolution``
metres; each cell keeps the maximum (as the paper does), the median or the
mean of its points, or ("gaussian") the mean of the points within one cell of its
centre weighted by exp(−d² / 2σ²), σ = half a cell, d the distance to the centre.
A cell value that is not a weighted mean around its centre carries the slope: the
maximum of the points in a cell on a slope s lies up to s · res / 2 above the
surface at the centre, biased upwards and towards the downhill side. Cells with no
point (within one cell, for "gaussian") are NaN (nodata): no interpolation.
Grid convention: GDAL geotransform (x0, res, 0, y0, 0, −res), north up; cell
(r, c) covers [x0 + c·res, x0 + (c+1)·res) × (y0 − (r+1)·res, y0 − r·res].
"""
from __future__ import annotations

import dataclasses
from typing import Optional

import numpy as np

from ..errors import PipelineError

AGGREGATIONS = ("max", "median", "mean", "gaussian")
#: "gaussian": the radius (cells) of the points a cell takes, and the weights' σ (cells)
GAUSSIAN_RADIUS, GAUSSIAN_SIGMA = 1.0, 0.5


@dataclasses.dataclass
class DSMGrid:
    """A north-up grid: origin (x0, y0) of the top-left corner, cell size, shape (rows, cols)."""

    x0: float
    y0: float
    resolution: float
    rows: int
    cols: int

    def geotransform(self) -> tuple[float, ...]:
        return (self.x0, self.resolution, 0.0, self.y0, 0.0, -self.resolution)

    @classmethod
    def covering(cls, x: np.ndarray, y: np.ndarray, resolution: float) -> "DSMGrid":
        """The grid aligned on multiples of ``resolution`` that covers all points."""
        if not resolution > 0:
            raise PipelineError(f"resolution must be positive, got {resolution}")
        x0 = np.floor(np.min(x) / resolution) * resolution
        y0 = (np.floor(np.max(y) / resolution) + 1) * resolution
        cols = int(np.floor((np.max(x) - x0) / resolution)) + 1
        rows = int(np.floor((y0 - np.min(y)) / resolution)) + 1
        return cls(float(x0), float(y0), float(resolution), rows, cols)


def gaussian_splat(grid: DSMGrid, x: np.ndarray, y: np.ndarray, z: np.ndarray,
                   weighted: np.ndarray, weights: np.ndarray) -> None:
    """Add every point to the cells whose centres lie within GAUSSIAN_RADIUS cells of it:
    ``weighted`` += w·z and ``weights`` += w (both flat float64 arrays of the grid's size),
    w = exp(−d² / 2σ²) with d the point's distance to the cell's centre, in cells."""
    fc = (x - grid.x0) / grid.resolution - 0.5   # cell coordinates, cell centres at integers
    fr = (grid.y0 - y) / grid.resolution - 0.5
    c0, r0 = np.rint(fc).astype(np.int64), np.rint(fr).astype(np.int64)
    reach = int(np.ceil(GAUSSIAN_RADIUS))
    for dr in range(-reach, reach + 1):
        for dc in range(-reach, reach + 1):
            c, r = c0 + dc, r0 + dr
            d2 = (fc - c) ** 2 + (fr - r) ** 2
            ok = (d2 <= GAUSSIAN_RADIUS ** 2) & (r >= 0) & (r < grid.rows) & (c >= 0) & (c < grid.cols)
            idx = r[ok] * grid.cols + c[ok]
            w = np.exp(-d2[ok] / (2 * GAUSSIAN_SIGMA ** 2))
            weighted += np.bincount(idx, weights=w * z[ok], minlength=weighted.size)
            weights += np.bincount(idx, weights=w, minlength=weights.size)


def _weighted_mean(weighted: np.ndarray, weights: np.ndarray) -> np.ndarray:
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(weights > 0, weighted / np.where(weights > 0, weights, 1), np.nan)


def _cell_index(grid: DSMGrid, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(flat index of the cell each point falls in, mask of the points inside the grid)."""
    c = np.floor((x - grid.x0) / grid.resolution).astype(np.int64)
    r = np.floor((grid.y0 - y) / grid.resolution).astype(np.int64)
    inside = (r >= 0) & (r < grid.rows) & (c >= 0) & (c < grid.cols)
    return r[inside] * grid.cols + c[inside], inside


def _median_cells(grid: DSMGrid, x: np.ndarray, y: np.ndarray, z: np.ndarray) -> np.ndarray:
    """The median of the points in every cell (flat float64, NaN where none): sort by cell then
    height, take the middle of each run (the mean of the two middle ones for an even count)."""
    idx, inside = _cell_index(grid, x, y)
    z = z[inside]
    out = np.full(grid.rows * grid.cols, np.nan)
    if idx.size == 0:
        return out
    order = np.lexsort((z, idx))
    idx_s, z_s = idx[order], z[order]
    starts = np.flatnonzero(np.r_[True, idx_s[1:] != idx_s[:-1]])
    ends = np.r_[starts[1:], idx_s.size]
    lo, hi = (starts + ends - 1) // 2, (starts + ends) // 2
    out[idx_s[starts]] = 0.5 * (z_s[lo] + z_s[hi])
    return out


def rasterize(x: np.ndarray, y: np.ndarray, z: np.ndarray, resolution: float,
              aggregation: str = "max", grid: Optional[DSMGrid] = None) -> tuple[np.ndarray, DSMGrid]:
    """Bin points into a DSM (one :class:`Rasterizer` pass over all the points).

    Args:
        x, y: (N,) easting and northing in metres; z: (N,) heights in metres.
        resolution: cell size in metres; aggregation: "max", "median", "mean" or "gaussian".
        grid: a given grid (points outside it are dropped), else one covering the points.
    Returns:
        ((rows, cols) float32 DSM with NaN where no point fell, the grid).
    """
    if aggregation not in AGGREGATIONS:
        raise PipelineError(f"aggregation must be one of {', '.join(AGGREGATIONS)}; got {aggregation!r}")
    x, y, z = (np.asarray(v, dtype=np.float64).ravel() for v in (x, y, z))
    ok = np.isfinite(x) & np.isfinite(y) & np.isfinite(z)
    x, y, z = x[ok], y[ok], z[ok]
    if x.size == 0:
        raise PipelineError("no valid point to rasterize")
    raster = Rasterizer(grid or DSMGrid.covering(x, y, resolution), aggregation)
    raster.add(x, y, z)
    return raster.result(crop=False)


class Rasterizer:
    """Incremental rasterization on a fixed grid: add points in chunks, bounded memory.

    "max", "mean" and "gaussian" keep one or two float64 grids; "median" keeps the points (it
    needs them all).
    """

    def __init__(self, grid: DSMGrid, aggregation: str = "max") -> None:
        if aggregation not in AGGREGATIONS:
            raise PipelineError(f"aggregation must be one of {', '.join(AGGREGATIONS)}; got {aggregation!r}")
        self.grid, self.aggregation = grid, aggregation
        n = grid.rows * grid.cols
        self.points = 0
        if aggregation == "max":
            self.acc = np.full(n, np.nan)
        elif aggregation == "mean":
            self.acc, self.count = np.zeros(n), np.zeros(n, np.int64)
        elif aggregation == "gaussian":
            self.acc, self.weights = np.zeros(n), np.zeros(n)
        else:
            self.chunks: list[tuple[np.ndarray, ...]] = []

    def add(self, x: np.ndarray, y: np.ndarray, z: np.ndarray) -> None:
        x, y, z = (np.asarray(v, dtype=np.float64).ravel() for v in (x, y, z))
        ok = np.isfinite(x) & np.isfinite(y) & np.isfinite(z)
        x, y, z = x[ok], y[ok], z[ok]
        self.points += x.size
        if self.aggregation == "median":
            self.chunks.append((x, y, z))
            return
        if self.aggregation == "gaussian":
            gaussian_splat(self.grid, x, y, z, self.acc, self.weights)
            return
        idx, inside = _cell_index(self.grid, x, y)
        if self.aggregation == "max":
            np.fmax.at(self.acc, idx, z[inside])
        else:
            self.acc += np.bincount(idx, weights=z[inside], minlength=self.acc.size)
            self.count += np.bincount(idx, minlength=self.acc.size)

    def result(self, crop: bool = True) -> tuple[np.ndarray, DSMGrid]:
        """The DSM (float32, NaN = no point) and its grid, cropped to the cells with points."""
        g = self.grid
        if self.aggregation == "median":
            if self.points == 0:
                raise PipelineError("no valid point to rasterize")
            x, y, z = (np.concatenate(v) for v in zip(*self.chunks))
            dsm = _median_cells(g, x, y, z).reshape(g.rows, g.cols).astype(np.float32)
        elif self.aggregation == "max":
            dsm = self.acc.reshape(g.rows, g.cols).astype(np.float32)
        elif self.aggregation == "gaussian":
            dsm = _weighted_mean(self.acc, self.weights).reshape(g.rows, g.cols).astype(np.float32)
        else:
            with np.errstate(invalid="ignore", divide="ignore"):
                dsm = np.where(self.count > 0, self.acc / np.maximum(self.count, 1), np.nan)
            dsm = dsm.reshape(g.rows, g.cols).astype(np.float32)
        if not crop:
            return dsm, g
        rows = np.flatnonzero(np.isfinite(dsm).any(axis=1))
        cols = np.flatnonzero(np.isfinite(dsm).any(axis=0))
        if rows.size == 0:
            raise PipelineError("no valid point to rasterize")
        r0, r1, c0, c1 = rows[0], rows[-1] + 1, cols[0], cols[-1] + 1
        sub = DSMGrid(float(g.x0 + c0 * g.resolution), float(g.y0 - r0 * g.resolution), g.resolution,
                      int(r1 - r0), int(c1 - c0))
        return np.ascontiguousarray(dsm[r0:r1, c0:c1]), sub


def fill_holes(dsm: np.ndarray, max_distance: int = 10) -> np.ndarray:
    """Fill nodata cells by inverse-distance interpolation (GDAL FillNodata), up to
    ``max_distance`` cells from valid ones; only on request: a DSM is not interpolated otherwise."""
    from osgeo import gdal

    mem = gdal.GetDriverByName("MEM").Create("", dsm.shape[1], dsm.shape[0], 1, gdal.GDT_Float32)
    band = mem.GetRasterBand(1)
    band.SetNoDataValue(-9999.0)
    band.WriteArray(np.where(np.isfinite(dsm), dsm, -9999.0).astype(np.float32))
    gdal.FillNodata(band, None, maxSearchDist=int(max_distance), smoothingIterations=0)
    out = band.ReadAsArray().astype(np.float32)
    out[out == -9999.0] = np.nan
    return out
