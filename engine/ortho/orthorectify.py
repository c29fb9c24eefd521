"""Orthoimages: a view resampled onto a map grid through its RPC and the surface under it.

Every cell of the output grid (centre (x, y) in the output CRS) takes the height of the surface
there (the DSM, bilinear; or a constant), goes to WGS84 and through the RPC into the image
(``RPCModel.project``: (0, 0) = centre of the top-left pixel), where the image is resampled
(bilinear, cubic spline or nearest; scipy ``map_coordinates``, whose integer coordinates are
pixel centres too). With ``true_ortho`` the cells the surface hides from the view
(:mod:`.visibility`, one sweep a tile) are nodata: a plain warp fills them with the ghost of whatever hides them.
Cells outside the image, over DSM nodata, or touching image nodata are nodata.

Tiled: each output tile reads the DSM window around it (grown by the reach of the lines of sight
over the DSM's relief) and the image window it projects into; memory follows ``max_memory_gb``.
"""
from __future__ import annotations

import dataclasses
import math
from typing import Optional, Union

import numpy as np
from scipy import ndimage

from ..errors import PipelineError
from ..extent import Extent
from ..geotiff import blocks, geotiff_writer, open_dataset
from ..progress import Progress
from ..rpc import RPCModel
from ..rpc.geodesy import ground_sampling_distance, utm_epsg
from ..vertical import check_vertical_datum, to_ellipsoidal
from .surface import Surface
from .visibility import hidden, sight_directions

RESAMPLINGS = ("bilinear", "cubic", "nearest")


@dataclasses.dataclass(frozen=True)
class OrthoSettings:
    """How an orthoimage is made.

    Attributes:
        height: the constant surface height (m, in ``height_datum``) without a DSM; None: the
            RPC's HEIGHT_OFF (ellipsoidal).
        height_datum: the vertical datum of ``height`` ("ellipsoid", "egm96", "egm2008"): a
            geoid height is made ellipsoidal with the undulation at the view's centre (it varies
            by well under a metre over a view).
        resolution: the cell (metres); None: the view's GSD at the scene's height (to the cm).
        crs: the output CRS (EPSG code, "EPSG:…", WKT); None: the DSM's if projected, else the UTM zone.
        resampling: "bilinear", "cubic" (spline) or "nearest".
        true_ortho: the cells the surface hides from the view are nodata.
        max_memory_gb: the bound on a tile's working memory (GiB).
        extent: the area of interest (:class:`..extent.Extent`, any CRS): the output grid covers
            it (within the image's footprint and the DSM); None = the whole footprint.
    """

    height: Optional[float] = None
    resolution: Optional[float] = None
    crs: Union[str, int, None] = None
    resampling: str = "bilinear"
    true_ortho: bool = True
    max_memory_gb: float = 2.0
    extent: Optional[Extent] = None
    height_datum: str = "ellipsoid"

    def __post_init__(self) -> None:
        check_vertical_datum(self.height_datum)
        if self.resampling not in RESAMPLINGS:
            raise PipelineError(f"resampling must be one of {', '.join(RESAMPLINGS)}; got {self.resampling!r}")
        if self.resolution is not None and not self.resolution > 0:
            raise PipelineError(f"RESOLUTION must be positive, got {self.resolution}")
        if not self.max_memory_gb > 0:
            raise PipelineError(f"max_memory_gb must be positive, got {self.max_memory_gb}")


@dataclasses.dataclass
class Orthoimage:
    """What :func:`orthorectify` wrote: the file, its grid (size (cols, rows), GDAL geotransform,
    CRS, cell in metres), bands, the surface used, the settings, the shares (0–1) of cells with a
    value and of cells hidden, and the seconds it took."""

    orthoimage: str
    size: list[int]
    bands: int
    geotransform: list[float]
    crs: str
    resolution_m: float
    surface: str
    resampling: str
    true_ortho: bool
    valid_cells: float
    hidden_cells: float
    seconds: float

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)
_ORDER = {"bilinear": 1, "cubic": 3, "nearest": 0}
#: working bytes per output cell (coordinates, heights, the horizon sweep's grids)
BYTES_PER_CELL = 400


def tile_side(max_memory_gb: float, bands: int) -> int:
    """The side (cells, a multiple of 256 in [256, 4096]) of output tiles within an eighth of
    ``max_memory_gb``."""
    side = math.sqrt(max_memory_gb * 1024**3 / 8 / (BYTES_PER_CELL + 16 * bands))
    return int(min(4096, max(256, side // 256 * 256)))


def _output_grid(rpc: RPCModel, surface: Surface, to_out, resolution: float,
                 extent: Optional[Extent] = None) -> tuple[float, float, int, int]:
    """(x0, y0, cols, rows) of the grid (aligned on multiples of ``resolution``) covering the
    image's footprint at the surface's lowest and highest height, within the DSM and ``extent``."""
    xs, ys = [], []
    for z in sorted(set(surface.range)):
        ring = rpc.footprint(z, points_per_edge=32)
        x, y = to_out.transform(ring[:, 0], ring[:, 1])
        xs.append(np.asarray(x)), ys.append(np.asarray(y))
    x, y = np.concatenate(xs), np.concatenate(ys)
    xmin, xmax, ymin, ymax = x.min(), x.max(), y.min(), y.max()
    if surface.path is not None:
        b = surface.bounds()
        t = np.linspace(0, 1, 16)  # the DSM's outline, densified: its CRS may differ from the output's
        bx = np.concatenate([b[0] + (b[2] - b[0]) * t, np.full_like(t, b[2]), b[2] - (b[2] - b[0]) * t,
                             np.full_like(t, b[0])])
        by = np.concatenate([np.full_like(t, b[1]), b[1] + (b[3] - b[1]) * t, np.full_like(t, b[3]),
                             b[3] - (b[3] - b[1]) * t])
        dx, dy = surface.to_out.transform(bx, by)
        dx, dy = np.asarray(dx), np.asarray(dy)
        xmin, xmax = max(xmin, dx.min()), min(xmax, dx.max())
        ymin, ymax = max(ymin, dy.min()), min(ymax, dy.max())
        if not (xmin < xmax and ymin < ymax):
            raise PipelineError(f"DSM {surface.path} does not cover the view: the image's footprint and the "
                                f"DSM's extent do not overlap")
    if extent is not None:
        ex0, ey0, ex1, ey1 = extent.bounds_in(to_out.target_crs)
        if not (max(xmin, ex0) < min(xmax, ex1) and max(ymin, ey0) < min(ymax, ey1)):
            gap = math.hypot(max(0.0, ex0 - xmax, xmin - ex1), max(0.0, ey0 - ymax, ymin - ey1))
            raise PipelineError(f"the extent {extent.describe()} lies outside the image's footprint"
                                f"{' within the DSM' if surface.path else ''} ({gap:.0f} m from it)")
        xmin, xmax, ymin, ymax = max(xmin, ex0), min(xmax, ex1), max(ymin, ey0), min(ymax, ey1)
    x0 = math.floor(xmin / resolution) * resolution
    y0 = math.ceil(ymax / resolution) * resolution
    return x0, y0, int(math.ceil((xmax - x0) / resolution)), int(math.ceil((y0 - ymin) / resolution))


def orthorectify(image: str, out: str, dsm: Optional[str] = None, settings: OrthoSettings = OrthoSettings(),
                 rpc: Optional[RPCModel] = None, progress=None) -> Orthoimage:
    """Write the orthoimage of ``image`` (every band, its data type and nodata) to ``out``.

    Args:
        image: a raster with an RPC (or ``rpc``, which overrides it).
        dsm: a DSM raster (heights above the ellipsoid, metres) or None for the constant
            ``settings.height``.
        settings: cell, CRS, resampling, true orthoimage, memory (:class:`OrthoSettings`).
        progress: a :class:`..progress.Progress` or a ``progress(fraction, message)`` callback.
    Returns:
        the :class:`Orthoimage` written: grid, CRS, cells with a value, cells hidden, seconds.
    """
    import time

    from pyproj import CRS, Transformer

    progress = Progress.of(progress)
    height, resolution, crs = settings.height, settings.resolution, settings.crs
    resampling, true_ortho, max_memory_gb = settings.resampling, settings.true_ortho, settings.max_memory_gb
    t0 = time.perf_counter()
    ds = open_dataset(image, PipelineError, "INPUT")
    if rpc is None:
        rpc = RPCModel.from_file(image)
    width, height_px, bands = ds.RasterXSize, ds.RasterYSize, ds.RasterCount
    if height is not None and not dsm and settings.height_datum != "ellipsoid":
        lon_c, lat_c = rpc.localize((width - 1) / 2, (height_px - 1) / 2, float(height))
        height = float(to_ellipsoidal(height, lon_c, lat_c, settings.height_datum))
    surface = Surface(dsm, rpc.height_off if height is None and not dsm else height)
    mid = 0.5 * sum(surface.range)
    lon_c, lat_c = rpc.localize((width - 1) / 2, (height_px - 1) / 2, mid)
    try:
        # default: the DSM's CRS if it is projected, else the UTM zone of the view's centre
        out_crs = CRS.from_user_input(crs) if crs not in (None, "") else (
            surface.crs if surface.crs is not None and surface.crs.is_projected
            else CRS.from_epsg(utm_epsg(float(lon_c), float(lat_c))))
    except Exception as exc:  # pyproj.exceptions.CRSError
        raise PipelineError(f"CRS {crs!r} is unknown to PROJ ({exc})") from None
    if not out_crs.is_projected:
        raise PipelineError(f"CRS {out_crs.to_string()}: an orthoimage needs a projected CRS (metres)")
    to_out = Transformer.from_crs("EPSG:4326", out_crs, always_xy=True)
    from_out = Transformer.from_crs(out_crs, "EPSG:4326", always_xy=True)
    if surface.path is not None:
        surface.to_out = Transformer.from_crs(surface.crs, out_crs, always_xy=True)
        surface.from_out = None if surface.crs == out_crs else Transformer.from_crs(out_crs, surface.crs,
                                                                                      always_xy=True)
    res = float(resolution) if resolution else round(
        ground_sampling_distance(rpc, (width - 1) / 2, (height_px - 1) / 2, mid), 2)
    x0, y0, cols, rows = _output_grid(rpc, surface, to_out, res, settings.extent)
    band1 = ds.GetRasterBand(1)
    dtype = band1.ReadAsArray(0, 0, 1, 1).dtype
    src_nodata = band1.GetNoDataValue()
    nodata = src_nodata if src_nodata is not None else (float("nan") if dtype.kind == "f" else 0.0)
    # the lines of sight's reach over the relief: cells around a tile its rays may cross
    dxs, dys = sight_directions(rpc, from_out, to_out, *(np.asarray(a) for a in to_out.transform(
        np.array([float(lon_c)]), np.array([float(lat_c)]))), np.array([mid]))
    reach = math.hypot(dxs[0], dys[0]) * 1.2 * (surface.range[1] - surface.range[0])
    margin = int(math.ceil(reach / res)) + 2 if true_ortho and surface.path else 0
    side = tile_side(max_memory_gb, bands)
    tiles = list(blocks(rows, cols, side))
    valid = hidden_cells = 0
    gt = (x0, res, 0.0, y0, 0.0, -res)
    with geotiff_writer(out, cols, rows, nodata=nodata, geotransform=gt, wkt=out_crs.to_wkt(), overviews=True,
                        bands=bands, dtype=dtype) as write:
        for n, (r0, r1, c0, c1) in enumerate(tiles):
            progress.check()
            progress(n / len(tiles), f"tile {n + 1} of {len(tiles)}")
            block, v, h = _tile(ds, rpc, surface, to_out, from_out, gt, (r0, r1, c0, c1), margin,
                                resampling, true_ortho, nodata, dtype)
            valid, hidden_cells = valid + v, hidden_cells + h
            write(block, r0, c0)
        progress.check()
        progress(0.99, "overviews")
    progress(1.0, "done")
    return Orthoimage(out, [cols, rows], bands, list(gt), out_crs.to_string(), res,
                      dsm or f"constant {surface.constant} m", resampling, bool(true_ortho), valid / (rows * cols),
                      hidden_cells / (rows * cols), round(time.perf_counter() - t0, 2))


def _surface_grid(surface: Surface, gt, r0: int, r1: int, c0: int, c1: int
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(heights (float64, NaN = none), x, y in the output CRS) at the centres of output cells
    [r0, r1) x [c0, c1)."""
    x0, res, _, y0, _, _ = gt
    cc, rr = np.meshgrid(np.arange(c0, c1) + 0.5, np.arange(r0, r1) + 0.5)
    x, y = x0 + cc * res, y0 - rr * res
    xs, ys = x, y
    if surface.path is not None and surface.from_out is not None:
        xs, ys = (np.asarray(a) for a in surface.from_out.transform(x, y))
    return surface.sample(xs, ys), x, y


def _tile(ds, rpc: RPCModel, surface: Surface, to_out, from_out, gt, window, margin: int, resampling: str,
          true_ortho: bool, nodata: float, dtype) -> tuple[np.ndarray, int, int]:
    """One output tile: ((bands, rows, cols) of ``dtype``, cells with a value, cells hidden)."""
    r0, r1, c0, c1 = window
    x0, res = gt[0], gt[1]
    y0 = gt[3]
    ext, xe, ye = _surface_grid(surface, gt, r0 - margin, r1 + margin, c0 - margin, c1 + margin)
    core = np.s_[margin:margin + r1 - r0, margin:margin + c1 - c0]
    z, x, y = ext[core], xe[core], ye[core]
    lon, lat = (np.asarray(a) for a in from_out.transform(x, y))
    ok = np.isfinite(z)
    col = np.full(z.shape, np.nan)
    row = np.full(z.shape, np.nan)
    if ok.any():
        col[ok], row[ok] = rpc.project(lon[ok], lat[ok], z[ok])
    w, h = ds.RasterXSize, ds.RasterYSize
    ok &= (col >= -0.5) & (col <= w - 0.5) & (row >= -0.5) & (row <= h - 0.5)
    n_hidden = 0
    if true_ortho and surface.path is not None and ok.any():
        idx = np.flatnonzero(ok)
        # the tile's line of sight at its centre: it turns by hundredths of a degree over a tile
        zc = float(np.median(z[ok]))
        dx, dy = sight_directions(rpc, from_out, to_out, np.array([x0 + 0.5 * (c0 + c1) * res]),
                                  np.array([y0 - 0.5 * (r0 + r1) * res]), np.array([zc]))
        er, ec = np.divmod(idx, c1 - c0)
        hid = hidden(ext, er + margin, ec + margin, z.ravel()[idx], float(dx[0]), float(dy[0]), res)
        ok.ravel()[idx[hid]] = False
        n_hidden = int(hid.sum())
    bands = ds.RasterCount
    out = np.full((bands, r1 - r0, c1 - c0), nodata, dtype=dtype)
    if not ok.any():
        return out, 0, n_hidden
    kern = 3 if resampling == "cubic" else 1
    a0 = max(0, int(np.floor(row[ok].min())) - kern)
    b0 = max(0, int(np.floor(col[ok].min())) - kern)
    a1 = min(h, int(np.ceil(row[ok].max())) + kern + 1)
    b1 = min(w, int(np.ceil(col[ok].max())) + kern + 1)
    coords = [np.clip(row[ok], 0, h - 1) - a0, np.clip(col[ok], 0, w - 1) - b0]
    order = _ORDER[resampling]
    src_nodata = ds.GetRasterBand(1).GetNoDataValue()
    info = np.iinfo(dtype) if dtype.kind in "iu" else None
    good = np.ones(int(ok.sum()), bool)
    values = []
    for b in range(bands):
        win = ds.GetRasterBand(b + 1).ReadAsArray(b0, a0, b1 - b0, a1 - a0)
        if src_nodata is not None:
            bad = (win == src_nodata) if not np.isnan(src_nodata) else np.isnan(win)
            if bad.any():  # a cell whose kernel touches image nodata is nodata
                reach = ndimage.map_coordinates(bad.astype(np.float32), coords, order=min(order, 1), mode="nearest")
                good &= reach == 0
                win = np.where(bad, 0, win)
        v = ndimage.map_coordinates(win.astype(np.float64), coords, order=order, mode="nearest")
        if info is not None:
            v = np.clip(np.rint(v), info.min, info.max)
        values.append(v)
    cells = np.flatnonzero(ok)[good]
    for b, v in enumerate(values):
        out[b].ravel()[cells] = v[good].astype(dtype)
    return out, int(cells.size), n_hidden
