"""The surface under points on the map: a DSM raster sampled bilinearly, or one constant height.

A DSM's cell (r, c) holds the height at its centre (GDAL geotransform, north up or not).
The heights given out are metres above the WGS84 ellipsoid, as the RPCs take them: a DSM whose
CRS says it holds geoid heights (a compound CRS with EGM96 or EGM2008 heights, as this plugin
writes with a vertical datum) has the geoid's undulation added (:mod:`..vertical`). Points
outside the DSM or next to one of its nodata cells get NaN: nothing is extrapolated.
"""
from __future__ import annotations

from typing import Optional

import numpy as np
from scipy import ndimage

from ..errors import PipelineError
from ..geoid import geoid_of_crs
from ..geotiff import open_dataset
from ..vertical import UndulationGrid, horizontal_part


class Surface:
    """Heights under points of a CRS. ``dsm``: a raster path (its CRS is required), or None with
    ``height``, a constant (metres)."""

    def __init__(self, dsm: Optional[str] = None, height: Optional[float] = None) -> None:
        from pyproj import CRS

        self.path, self.constant = dsm, None if dsm else float(height if height is not None else np.nan)
        if not dsm:
            if not np.isfinite(self.constant):
                raise PipelineError("a DSM or a constant height is needed")
            self.crs, self.range = None, (self.constant, self.constant)
            return
        ds = open_dataset(dsm, PipelineError, "DSM")
        wkt = ds.GetProjection()
        if not wkt:
            raise PipelineError(f"DSM {dsm}: it has no CRS (a DSM must say in which CRS its cells lie)")
        try:
            crs = CRS.from_wkt(wkt)
        except Exception as exc:  # pyproj.exceptions.CRSError
            raise PipelineError(f"DSM {dsm}: its CRS is unknown to PROJ ({exc})") from None
        try:
            self.datum = geoid_of_crs(crs) or "ellipsoid"
        except PipelineError as exc:
            raise PipelineError(f"DSM {dsm}: {exc}") from None
        self.crs = horizontal_part(crs, self.datum)
        if self.crs.geodetic_crs is None:  # a local or engineering CRS: no datum ties it to the Earth
            raise PipelineError(f"DSM {dsm}: its CRS {self.crs.name!r} has no datum, so its cells cannot "
                                "be placed on the Earth (assign the DSM its real CRS)")
        gt = ds.GetGeoTransform()
        if gt[2] or gt[4]:
            raise PipelineError(f"DSM {dsm}: a rotated geotransform is not supported")
        self.geotransform, self.width, self.height = gt, ds.RasterXSize, ds.RasterYSize
        self._ds = ds  # kept open: a walk or a tile samples the DSM many times
        band = ds.GetRasterBand(1)
        self.nodata = band.GetNoDataValue()
        lo, hi = band.ComputeRasterMinMax(False)  # exact: every cell is read once, block by block
        self.undulation = None
        if self.datum != "ellipsoid":
            self.undulation = UndulationGrid(self.bounds(), self.crs, self.datum)
            lo, hi = lo + float(self.undulation.n.min()), hi + float(self.undulation.n.max())
        self.range = (float(lo), float(hi))

    def bounds(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) of the DSM's cells' outer edges in its CRS."""
        x0, dx, _, y0, _, dy = self.geotransform
        xs, ys = (x0, x0 + dx * self.width), (y0, y0 + dy * self.height)
        return min(xs), min(ys), max(xs), max(ys)

    def sample(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """(N,) float64 heights at points (x, y) of the DSM's CRS (N, any shape): bilinear between
        cell centres, NaN outside or beside nodata; the constant everywhere without a DSM."""
        x, y = np.asarray(x, np.float64), np.asarray(y, np.float64)
        if self.path is None:
            return np.full(x.shape, self.constant)
        x0, dx, _, y0, _, dy = self.geotransform
        col, row = (x - x0) / dx - 0.5, (y - y0) / dy - 0.5  # fractional cell, centres at integers
        out = np.full(x.shape, np.nan)
        ok = (col >= -0.5) & (col <= self.width - 0.5) & (row >= -0.5) & (row <= self.height - 0.5)
        if not ok.any():
            return out
        c0 = max(0, int(np.floor(col[ok].min())))
        r0 = max(0, int(np.floor(row[ok].min())))
        c1 = min(self.width, int(np.floor(col[ok].max())) + 2)
        r1 = min(self.height, int(np.floor(row[ok].max())) + 2)
        win = self.read(r0, r1, c0, c1)
        # a point within half a cell of the edge takes the edge cell ("nearest" beyond it)
        out[ok] = ndimage.map_coordinates(win, [np.clip(row[ok], 0, self.height - 1) - r0,
                                                np.clip(col[ok], 0, self.width - 1) - c0],
                                          order=1, mode="nearest")
        if self.undulation is not None:
            out[ok] += self.undulation(x[ok], y[ok])
        return out

    def read(self, r0: int, r1: int, c0: int, c1: int) -> np.ndarray:
        """Cells [r0, r1) x [c0, c1) as float64, nodata as NaN."""
        a = self._ds.GetRasterBand(1).ReadAsArray(c0, r0, c1 - c0, r1 - r0).astype(np.float64)
        if self.nodata is not None and not np.isnan(self.nodata):
            a[a == self.nodata] = np.nan
        return a
