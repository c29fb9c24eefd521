"""Putting a DSM and a reference on one grid (GDAL warping, nodata-aware).

The evaluated DSM's grid is the default; the reference's on request.  The
other raster is resampled bilinearly (nodata cells excluded from the kernel),
classes by nearest neighbour.  Heights come back float32 with NaN for nodata.
Vertical datum: what the user says, else what the raster's CRS says (ellipsoidal when it says
nothing); geoid heights get the undulation from PROJ's grids added (:class:`GridUndulation`).
"""
from __future__ import annotations

import dataclasses
from typing import Optional

import numpy as np

from ..errors import EngineError, MetricsError
from ..geoid import geoid_of_crs
from ..geotiff import open_dataset
from ..vertical import UndulationGrid, horizontal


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


def _same_grid(raster: Raster, grid: Grid) -> bool:
    return (raster.grid.width == grid.width and raster.grid.height == grid.height and
            np.allclose(raster.grid.geotransform, grid.geotransform) and raster.grid.wkt == grid.wkt)


def strip_grid(grid: Grid, r0: int, r1: int) -> Grid:
    """Rows [r0, r1) of ``grid`` as a grid."""
    gt = grid.geotransform
    return Grid(grid.width, r1 - r0, (gt[0] + r0 * gt[2], gt[1], gt[2], gt[3] + r0 * gt[5], gt[4], gt[5]), grid.wkt)


def read_on_grid(raster: Raster, grid: Grid, resampling: str = "bilinear", rows: Optional[tuple] = None) -> np.ndarray:
    """The raster's band 1 on ``grid`` (only its rows [r0, r1) where ``rows`` is given), float32
    with NaN for nodata and outside cells. Heights are resampled as they are: GDAL's own vertical
    transformation between two CRSs with heights is switched off (the datums are converted by
    :func:`undulation_on_grid`, once, where the user or the CRS says so)."""
    from osgeo import gdal

    r0, r1 = rows if rows is not None else (0, grid.height)
    if _same_grid(raster, grid):
        ds = gdal.Open(raster.path)
        a = ds.GetRasterBand(1).ReadAsArray(0, r0, grid.width, r1 - r0).astype(np.float32)
        if raster.nodata is not None:
            a[a == np.float32(raster.nodata)] = np.nan
        return a
    part = strip_grid(grid, r0, r1)
    out = gdal.Warp("", raster.path, format="MEM", outputBounds=part.bounds(), width=part.width,
                    height=part.height, dstSRS=grid.wkt, resampleAlg=resampling,
                    srcNodata=raster.nodata, dstNodata=np.nan, outputType=gdal.GDT_Float32,
                    multithread=True, transformerOptions=["STRIP_VERT_CS=YES"])
    if out is None:
        raise MetricsError(f"{raster.path}: could not be resampled onto the evaluation grid")
    return out.GetRasterBand(1).ReadAsArray().astype(np.float32)


def vertical_of(raster: Raster) -> str:
    """The heights a raster's CRS says it holds ("egm96", "egm2008", "ellipsoid"), ellipsoidal
    when it says nothing."""
    from pyproj import CRS

    try:
        return geoid_of_crs(CRS.from_wkt(raster.grid.wkt)) or "ellipsoid"
    except EngineError as exc:
        raise MetricsError(f"{raster.path}: {exc}") from None


def horizontal_crs(grid: Grid):
    """The horizontal part of a grid's CRS (pyproj)."""
    from pyproj import CRS

    return horizontal(CRS.from_wkt(grid.wkt))


class GridUndulation:
    """N (m) of a geoid at the cell centres of a grid's rows, from one :class:`..vertical.UndulationGrid`
    over the whole grid (the same value for a cell whichever rows are asked)."""

    def __init__(self, grid: Grid, model: str) -> None:
        self.grid = grid
        try:
            self.n = UndulationGrid(grid.bounds(), horizontal_crs(grid), model)
        except EngineError as exc:
            raise MetricsError(str(exc)) from None

    def rows(self, r0: int, r1: int) -> np.ndarray:
        gt = self.grid.geotransform
        rr, cc = np.meshgrid(np.arange(r0, r1) + 0.5, np.arange(self.grid.width) + 0.5, indexing="ij")
        x = gt[0] + cc * gt[1] + rr * gt[2]
        y = gt[3] + cc * gt[4] + rr * gt[5]
        return self.n(x.ravel(), y.ravel()).reshape(rr.shape).astype(np.float32)
