"""Putting a DSM and a reference on one grid (GDAL warping, nodata-aware).

The evaluated DSM's grid is the default; the reference's on request.  The
other raster is resampled bilinearly (nodata cells excluded from the kernel),
classes by nearest neighbour.  Heights come back float32 with NaN for nodata.
Vertical datum: ellipsoidal unless a raster is flagged as EGM96 / EGM2008
heights; then the geoid undulation from PROJ's grids is added.
"""
from __future__ import annotations

import dataclasses
from typing import Optional

import numpy as np

from ..errors import MetricsError
from ..geotiff import open_dataset

GEOIDS = {"egm96": "EPSG:5773", "egm2008": "EPSG:3855"}


@dataclasses.dataclass
class Grid:
    """A raster grid: size, GDAL geotransform and CRS (WKT)."""

    width: int
    height: int
    geotransform: tuple
    wkt: str

    @property
    def cell(self) -> tuple[float, float]:
        return abs(self.geotransform[1]), abs(self.geotransform[5])

    def bounds(self) -> tuple[float, float, float, float]:
        gt = self.geotransform
        xs = (gt[0], gt[0] + gt[1] * self.width)
        ys = (gt[3], gt[3] + gt[5] * self.height)
        return min(xs), min(ys), max(xs), max(ys)


@dataclasses.dataclass
class Raster:
    """A raster read for evaluation: its grid, path and nodata."""

    path: str
    grid: Grid
    nodata: Optional[float]
    crs_name: str


def open_raster(path: str) -> Raster:
    from osgeo import osr

    ds = open_dataset(path, MetricsError)
    wkt = ds.GetProjection()
    if not wkt:
        raise MetricsError(f"{path}: the raster has no CRS (georeference it first)")
    srs = osr.SpatialReference(wkt=wkt)
    if srs.IsGeographic() == 0 and srs.IsProjected() == 0:
        raise MetricsError(f"{path}: unknown CRS")
    gt = ds.GetGeoTransform(can_return_null=True)
    if gt is None:
        raise MetricsError(f"{path}: the raster has no geotransform (a DSM must be on a map grid)")
    band = ds.GetRasterBand(1)
    return Raster(path, Grid(ds.RasterXSize, ds.RasterYSize, tuple(gt), wkt), band.GetNoDataValue(),
                  srs.GetName() or "unnamed CRS")


def read_on_grid(raster: Raster, grid: Grid, resampling: str = "bilinear") -> np.ndarray:
    """The raster's band 1 on ``grid``, float32 with NaN for nodata and outside cells."""
    from osgeo import gdal

    same = (raster.grid.width == grid.width and raster.grid.height == grid.height and
            np.allclose(raster.grid.geotransform, grid.geotransform) and raster.grid.wkt == grid.wkt)
    if same:
        ds = gdal.Open(raster.path)
        a = ds.GetRasterBand(1).ReadAsArray().astype(np.float32)
        if raster.nodata is not None:
            a[a == np.float32(raster.nodata)] = np.nan
        return a
    b = grid.bounds()
    out = gdal.Warp("", raster.path, format="MEM", outputBounds=b, width=grid.width,
                    height=grid.height, dstSRS=grid.wkt, resampleAlg=resampling,
                    srcNodata=raster.nodata, dstNodata=np.nan, outputType=gdal.GDT_Float32,
                    multithread=True)
    if out is None:
        raise MetricsError(f"{raster.path}: could not be resampled onto the evaluation grid")
    a = out.GetRasterBand(1).ReadAsArray().astype(np.float32)
    return a


def geoid_to_ellipsoid(heights: np.ndarray, grid: Grid, model: str) -> np.ndarray:
    """Add the geoid undulation N (``model`` = egm96 / egm2008) to geoid heights."""
    from osgeo import osr
    from pyproj import CRS, Transformer
    from pyproj.exceptions import ProjError
    from pyproj.transformer import TransformerGroup

    if model not in GEOIDS:
        raise MetricsError(f"unknown geoid {model!r}; use one of {', '.join(GEOIDS)}")
    rows, cols = heights.shape
    gt = grid.geotransform
    step = max(1, min(rows, cols) // 200)  # N varies slowly: a coarse lattice, then bilinear
    r = np.arange(0, rows + step, step, dtype=np.float64).clip(max=rows - 1)
    c = np.arange(0, cols + step, step, dtype=np.float64).clip(max=cols - 1)
    cc, rr = np.meshgrid(c, r)
    x = gt[0] + (cc + 0.5) * gt[1] + (rr + 0.5) * gt[2]
    y = gt[3] + (cc + 0.5) * gt[4] + (rr + 0.5) * gt[5]
    srs = osr.SpatialReference(wkt=grid.wkt)
    horizontal = CRS.from_wkt(srs.ExportToWkt())
    to_geo = Transformer.from_crs(horizontal, "EPSG:4326", always_xy=True)
    lon, lat = to_geo.transform(x, y)
    missing = MetricsError(f"the {model.upper()} geoid grid is not available to PROJ; install "
                           "the proj-data package (or the grid) or enable PROJ_NETWORK")
    group = TransformerGroup(f"EPSG:4326+{GEOIDS[model].split(':')[1]}", "EPSG:4979", always_xy=True)
    if not group.transformers or not group.best_available:
        raise missing
    try:
        _, _, n = group.transformers[0].transform(lon, lat, np.zeros_like(lon), errcheck=True)
    except ProjError as exc:
        raise missing from exc
    if not np.all(np.isfinite(n)):
        raise missing
    from scipy import ndimage

    full_r = np.arange(rows, dtype=np.float64) / step
    full_c = np.arange(cols, dtype=np.float64) / step
    fr, fc = np.meshgrid(full_r, full_c, indexing="ij")
    und = ndimage.map_coordinates(np.asarray(n), [fr, fc], order=1, mode="nearest")
    return (heights + und).astype(np.float32)
