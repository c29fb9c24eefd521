"""A coarse DEM for the heights searched, as CARS's ``initial_elevation``.

Without one, every tile searches the whole height range (the RPCs' HEIGHT_OFF ± HEIGHT_SCALE,
a kilometre and more, or the user's). With one (Copernicus GLO-30, SRTM, a national DEM: any
raster GDAL reads, in any CRS), the run's range is the DEM's over the area, and each tile
searches the DEM's heights over the tile's footprint widened by :data:`DEFAULT_MARGIN_M`.

Heights: the DEM's are converted to ellipsoidal (WGS84) heights, the pipeline's, with the geoid
of its vertical CRS, or the one the user names (:mod:`.geoid`); a DEM whose file says nothing
about its heights is read as EGM96 geoid heights (SRTM's datum; GLO-30's EGM2008 differs from
it by less than a metre almost everywhere, well within the margin).

Why 50 m of margin (:data:`DEFAULT_MARGIN_M`): the surface searched is a DSM at the views' GSD,
the DEM a surface at 30 m cells. Between them lie (a) the DEM's own error: GLO-30's absolute
vertical accuracy is < 4 m (LE90), SRTM's about 16 m (LE90), more on steep slopes; (b) what a
30 m cell averages away: a tower or a tall tree narrower than a cell stands up to several tens
of metres above the cell's value, and a DEM older than the views misses what was built since;
(c) the geoid models' differences (< 1 m). 50 m holds (a) + (b) for all but the tallest
buildings; a city of towers wants more (the parameter), open country could take less.
"""
from __future__ import annotations

import dataclasses
import math
import os
from typing import Optional

import numpy as np

from .errors import PipelineError
from .geoid import GEOIDS, geoid_of_crs, undulation

#: what ``InitialDEM.heights`` takes: from the file's vertical CRS (EGM96 without one), a geoid, the ellipsoid
VERTICALS = ("auto", "egm96", "egm2008", "ellipsoid")
#: metres added below and above the DEM's heights over a footprint (see the module's text)
DEFAULT_MARGIN_M = 50.0
#: the share of the area the DEM may leave without a value (voids) before it is refused
MAX_MISSING_SHARE = 0.01
#: points a side of the grid over which the area's coverage is checked
COVERAGE_POINTS = 33


@dataclasses.dataclass(frozen=True)
class InitialDEM:
    """A coarse DEM for the heights searched: its path, which heights it holds (:data:`VERTICALS`)
    and the margin (m) added below and above its heights over each footprint."""

    path: str
    heights: str = "auto"
    margin_m: float = DEFAULT_MARGIN_M

    def __post_init__(self) -> None:
        if self.heights not in VERTICALS:
            raise PipelineError(f"the initial DEM's heights must be one of {', '.join(VERTICALS)}; "
                                f"got {self.heights!r}")
        if not (isinstance(self.margin_m, (int, float)) and math.isfinite(self.margin_m) and self.margin_m >= 0):
            raise PipelineError(f"the initial DEM's margin must be a number of metres ≥ 0, got {self.margin_m!r}")
        if not os.path.isfile(str(self.path)) and not str(self.path).startswith("/vsi"):
            raise PipelineError(f"{self.path}: the initial DEM is not a file")


@dataclasses.dataclass
class LoadedDEM:
    """A window of the DEM in memory as ellipsoidal heights (m, NaN = none) with its geotransform
    and the transformer from longitude/latitude into its CRS; ``geoid``: the model its heights
    were converted from (None: ellipsoidal already)."""

    path: str
    heights: np.ndarray
    geotransform: tuple
    to_dem: object
    margin_m: float
    geoid: Optional[str]

    def pixels(self, lon, lat) -> tuple[np.ndarray, np.ndarray]:
        """(col, row) floats of (lon, lat) in this window's cells (0 at the window's left edge)."""
        x, y = self.to_dem.transform(np.asarray(lon, float), np.asarray(lat, float))
        gt = self.geotransform
        det = gt[1] * gt[5] - gt[2] * gt[4]
        dx, dy = np.asarray(x) - gt[0], np.asarray(y) - gt[3]
        return (gt[5] * dx - gt[2] * dy) / det, (-gt[4] * dx + gt[1] * dy) / det

    def values(self, lon, lat) -> np.ndarray:
        """The DEM's height (nearest cell; NaN outside or void) at each (lon, lat)."""
        c, r = self.pixels(lon, lat)
        c, r = np.floor(c).astype(np.int64), np.floor(r).astype(np.int64)
        ok = (c >= 0) & (r >= 0) & (c < self.heights.shape[1]) & (r < self.heights.shape[0])
        out = np.full(c.shape, np.nan)
        out[ok] = self.heights[r[ok], c[ok]]
        return out

    def range_over(self, lon, lat) -> Optional[tuple[float, float]]:
        """(lowest − margin, highest + margin) m of the DEM's cells within the bounding box of the
        points (lon, lat), one cell around; None where it holds no value there."""
        c, r = self.pixels(lon, lat)
        c0, c1 = max(0, int(np.floor(np.min(c))) - 1), min(self.heights.shape[1], int(np.ceil(np.max(c))) + 2)
        r0, r1 = max(0, int(np.floor(np.min(r))) - 1), min(self.heights.shape[0], int(np.ceil(np.max(r))) + 2)
        if c1 <= c0 or r1 <= r0:
            return None
        block = self.heights[r0:r1, c0:c1]
        if not np.isfinite(block).any():
            return None
        return float(np.nanmin(block)) - self.margin_m, float(np.nanmax(block)) + self.margin_m


def _open(path: str):
    from osgeo import gdal

    gdal.UseExceptions()
    try:
        ds = gdal.Open(str(path))
    except RuntimeError as exc:
        raise PipelineError(f"{path}: the initial DEM cannot be read ({str(exc).strip()})") from None
    if ds is None or ds.RasterCount < 1:
        raise PipelineError(f"{path}: the initial DEM cannot be read")
    if not ds.GetProjection():
        raise PipelineError(f"{path}: the initial DEM has no CRS: it must be georeferenced")
    return ds


def _geoid_for(dem: InitialDEM, crs) -> Optional[str]:
    """The geoid its heights are converted from (None: ellipsoidal), from ``dem.heights`` or the CRS."""
    if dem.heights == "ellipsoid":
        return None
    if dem.heights in GEOIDS:
        return dem.heights
    found = geoid_of_crs(crs)
    return None if found == "ellipsoid" else (found or "egm96")


def load_dem(dem: InitialDEM, lon: np.ndarray, lat: np.ndarray) -> LoadedDEM:
    """The window of ``dem`` that covers the points (lon, lat) (degrees; two cells around) in
    memory as ellipsoidal heights (:class:`LoadedDEM`). PipelineError when the file cannot be
    read, has no CRS, or does not reach the points at all."""
    from pyproj import CRS, Transformer

    ds = _open(dem.path)
    crs = CRS.from_wkt(ds.GetProjection())
    horizontal = crs.sub_crs_list[0] if crs.is_compound else crs
    if len(horizontal.axis_info) == 3:
        horizontal = horizontal.to_2d()
    geoid = _geoid_for(dem, crs)
    to_dem = Transformer.from_crs("EPSG:4326", horizontal, always_xy=True)
    full = LoadedDEM(dem.path, np.empty((ds.RasterYSize, ds.RasterXSize)), ds.GetGeoTransform(), to_dem,
                     float(dem.margin_m), geoid)
    c, r = full.pixels(lon, lat)
    c0, c1 = max(0, int(np.floor(np.nanmin(c))) - 2), min(ds.RasterXSize, int(np.ceil(np.nanmax(c))) + 3)
    r0, r1 = max(0, int(np.floor(np.nanmin(r))) - 2), min(ds.RasterYSize, int(np.ceil(np.nanmax(r))) + 3)
    if c1 <= c0 or r1 <= r0:
        raise PipelineError(f"{dem.path}: the initial DEM does not reach the views at all (it covers "
                            f"{_bounds_text(ds, to_dem)}; the views lie at longitude "
                            f"{np.min(lon):.4f}–{np.max(lon):.4f}, latitude {np.min(lat):.4f}–{np.max(lat):.4f})")
    band = ds.GetRasterBand(1)
    a = band.ReadAsArray(c0, r0, c1 - c0, r1 - r0).astype(np.float64)
    valid = band.GetMaskBand().ReadAsArray(c0, r0, c1 - c0, r1 - r0) != 0
    a[~valid | ~np.isfinite(a)] = np.nan
    gt = ds.GetGeoTransform()
    wgt = (gt[0] + c0 * gt[1] + r0 * gt[2], gt[1], gt[2], gt[3] + c0 * gt[4] + r0 * gt[5], gt[4], gt[5])
    if geoid is not None and np.isfinite(a).any():
        a += _undulation_grid(a.shape, wgt, horizontal, geoid)
    return LoadedDEM(dem.path, a, wgt, to_dem, float(dem.margin_m), geoid)


def _undulation_grid(shape, gt, crs, geoid: str) -> np.ndarray:
    """N (m) at every cell centre of a window (the geoid varies over tens of kilometres: it is
    computed on a grid of at most 64 × 64 cells and interpolated)."""
    from pyproj import Transformer
    from scipy.ndimage import map_coordinates

    rows, cols = shape
    nr, nc = min(rows, 64), min(cols, 64)
    rr, cc = np.meshgrid(np.linspace(0, rows - 1, nr), np.linspace(0, cols - 1, nc), indexing="ij")
    x = gt[0] + (cc + 0.5) * gt[1] + (rr + 0.5) * gt[2]
    y = gt[3] + (cc + 0.5) * gt[4] + (rr + 0.5) * gt[5]
    lon, lat = Transformer.from_crs(crs, "EPSG:4326", always_xy=True).transform(x, y)
    n = undulation(lon, lat, geoid)
    if (nr, nc) == (rows, cols):
        return n
    gr, gc = np.meshgrid(np.arange(rows) * (nr - 1) / max(rows - 1, 1), np.arange(cols) * (nc - 1) / max(cols - 1, 1),
                         indexing="ij")
    return map_coordinates(n, [gr, gc], order=1, mode="nearest")


def _bounds_text(ds, to_dem) -> str:
    from pyproj import Transformer

    gt = ds.GetGeoTransform()
    xs = [gt[0], gt[0] + ds.RasterXSize * gt[1]]
    ys = [gt[3], gt[3] + ds.RasterYSize * gt[5]]
    back = Transformer.from_crs(to_dem.target_crs, "EPSG:4326", always_xy=True)
    lon, lat = back.transform([xs[0], xs[1], xs[0], xs[1]], [ys[0], ys[0], ys[1], ys[1]])
    return f"longitude {min(lon):.4f}–{max(lon):.4f}, latitude {min(lat):.4f}–{max(lat):.4f}"


def check_coverage(dem: LoadedDEM, lon: np.ndarray, lat: np.ndarray, what: str) -> None:
    """PipelineError naming the part of the area (points (lon, lat) on a grid over it) where the
    DEM has no value, when more than :data:`MAX_MISSING_SHARE` of it lacks one."""
    v = dem.values(lon, lat)
    missing = ~np.isfinite(v)
    if missing.mean() <= MAX_MISSING_SHARE:
        return
    ml, mb = np.asarray(lon)[missing], np.asarray(lat)[missing]
    raise PipelineError(f"{dem.path}: the initial DEM does not cover {what}: it has no height over "
                        f"{100 * missing.mean():.0f} % of it, at longitude {ml.min():.4f}–{ml.max():.4f}, "
                        f"latitude {mb.min():.4f}–{mb.max():.4f}")


def area_grid(lon: np.ndarray, lat: np.ndarray, polygon=None, n: int = COVERAGE_POINTS):
    """(lon, lat) of an n × n grid over the bounding box of the points, kept inside ``polygon``
    (an OGR polygon in lon/lat) where one is given: the area whose coverage is checked."""
    gl, gb = np.meshgrid(np.linspace(np.min(lon), np.max(lon), n), np.linspace(np.min(lat), np.max(lat), n))
    gl, gb = gl.ravel(), gb.ravel()
    if polygon is None:
        return gl, gb
    from osgeo import ogr

    keep = np.array([polygon.Contains(ogr.CreateGeometryFromWkt(f"POINT ({a} {b})")) for a, b in zip(gl, gb)])
    return (gl[keep], gb[keep]) if keep.any() else (gl, gb)


__all__ = ["InitialDEM", "LoadedDEM", "VERTICALS", "DEFAULT_MARGIN_M", "load_dem", "check_coverage", "area_grid"]
