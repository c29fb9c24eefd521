"""View set-up: images with RPCs, their overlap on the ground, order and height range."""
from __future__ import annotations

import dataclasses
import os
from typing import Optional, Sequence

import numpy as np

from .errors import PipelineError
from .rpc import RPCModel
from .rpc.geodesy import ground_sampling_distance as rpc_gsd

#: the smallest angle (degrees) between two views' lines of sight that gives a stereo base:
#: at 1° a pixel of parallax is about 57 GSDs of height (base-to-height ratio 0.017)
MIN_CONVERGENCE_DEG = 1.0


@dataclasses.dataclass
class View:
    """One image: its path, RPC, size (width, height), viewing zenith at the scene centre, the
    band that is matched (1-based; 0 = the mean of all bands), its mask (a raster in the
    file's geometry, non-zero = do not use; None = none) and the window of the file it is:
    its pixel (0, 0) is the file's (``col0``, ``row0``), ``rpc`` and the size are the window's
    (:meth:`window`; the whole file by default)."""

    path: str
    rpc: RPCModel
    width: int
    height: int
    zenith: float = 0.0
    band: int = 1
    #: the viewing azimuth at the scene centre (degrees clockwise from north), set with the zenith
    azimuth: float = 0.0
    mask: Optional[str] = None
    col0: int = 0
    row0: int = 0

    def window(self, col0: int, row0: int, width: int, height: int) -> "View":
        """The part of this view whose pixel (0, 0) is this one's (``col0``, ``row0``), ``width``
        × ``height`` pixels, with the RPC cropped to it (exact: only the offsets move)."""
        return dataclasses.replace(self, rpc=self.rpc.crop(col0, row0, width, height), width=int(width),
                                   height=int(height), col0=self.col0 + int(col0), row0=self.row0 + int(row0))

    def read_valid(self, col0: int = 0, row0: int = 0, width: Optional[int] = None,
                   height: Optional[int] = None) -> np.ndarray:
        """A window (rows, cols) bool: True where the matched band(s) have data (GDAL's mask of
        each band: its nodata value, an alpha band or a mask band) and the view's mask is zero."""
        from osgeo import gdal

        ds = gdal.Open(self.path)
        w = self.width - col0 if width is None else width
        h = self.height - row0 if height is None else height
        col0, row0 = col0 + self.col0, row0 + self.row0
        ok = np.ones((h, w), dtype=bool)
        for b in (range(1, ds.RasterCount + 1) if self.band == 0 else [self.band]):
            band = ds.GetRasterBand(b)
            if not band.GetMaskFlags() & gdal.GMF_ALL_VALID:
                ok &= band.GetMaskBand().ReadAsArray(col0, row0, w, h) != 0
        if self.mask is not None:
            mask_ds = gdal.Open(self.mask)  # held: a band outlives no dataset
            ok &= mask_ds.GetRasterBand(1).ReadAsArray(col0, row0, w, h) == 0
        return ok

    def read(self, col0: int = 0, row0: int = 0, width: Optional[int] = None,
             height: Optional[int] = None) -> np.ndarray:
        """A window (rows, cols) of the matched band as float32 (clipped to the image)."""
        from osgeo import gdal

        ds = gdal.Open(self.path)
        w = self.width - col0 if width is None else width
        h = self.height - row0 if height is None else height
        col0, row0 = col0 + self.col0, row0 + self.row0
        if self.band == 0:  # a multispectral view matched on its mean
            return np.mean([ds.GetRasterBand(b).ReadAsArray(col0, row0, w, h).astype(np.float32)
                            for b in range(1, ds.RasterCount + 1)], axis=0, dtype=np.float32)
        return ds.GetRasterBand(self.band).ReadAsArray(col0, row0, w, h).astype(np.float32)


def ground_sampling_distance(view: View, h: float) -> float:
    """Mean ground distance (m) between neighbouring pixels at the image centre, at height h."""
    return rpc_gsd(view.rpc, (view.width - 1) / 2, (view.height - 1) / 2, h)


def check_band(band) -> int:
    """``band`` as a whole number ≥ 0 (1-based; 0 = the mean of all bands), else PipelineError."""
    if isinstance(band, bool) or not isinstance(band, (int, np.integer)) or band < 0:
        raise PipelineError(f"band must be a whole number ≥ 1 (or 0: the mean of all bands), got {band!r}")
    return int(band)


def check_mask(mask: str, view: str, size: tuple[int, int]) -> str:
    """``mask`` (a raster of ``size`` (cols, rows), the view's) as given; PipelineError naming the
    mask and the view when it cannot be read or has another size."""
    from osgeo import gdal

    try:
        ds = gdal.Open(str(mask))
    except RuntimeError as exc:
        raise PipelineError(f"{mask}: the mask of {view} cannot be read ({str(exc).strip()})") from exc
    if ds is None:
        raise PipelineError(f"{mask}: the mask of {view} cannot be read")
    if (ds.RasterXSize, ds.RasterYSize) != tuple(size):
        raise PipelineError(f"{mask}: the mask of {view} is {ds.RasterXSize} × {ds.RasterYSize} pixels, the view "
                            f"{size[0]} × {size[1]}: a mask is a raster in its view's geometry")
    return str(mask)


def load_views(paths: Sequence[str], band: int = 1, masks: Optional[Sequence[Optional[str]]] = None) -> list[View]:
    """Open every view and its RPC (an RPCError names a file without one), each to be matched
    on ``band`` (1-based; 0 = the mean of its bands): PipelineError naming a view without it;
    ``masks``: one per view in ``paths``' order (None = none), each checked (:func:`check_mask`)."""
    from osgeo import gdal

    gdal.UseExceptions()
    band = check_band(band)
    if masks is not None and len(masks) != len(paths):
        raise PipelineError(f"{len(masks)} mask(s) for {len(paths)} views: give one per view, in the views' order")
    if len(paths) < 2:
        raise PipelineError(f"at least two views are needed, got {len(paths)}")
    seen: dict[str, str] = {}
    for p in paths:
        real = os.path.realpath(str(p))
        if real in seen:
            raise PipelineError(f"{p} is given twice (as {seen[real]} and {p}): each view once")
        seen[real] = str(p)
    views = []
    for k, p in enumerate(paths):
        rpc = RPCModel.from_file(str(p))
        ds = gdal.Open(str(p))
        if band > ds.RasterCount:
            raise PipelineError(f"{p}: band {band} asked for, but it has {ds.RasterCount} band(s) "
                                f"(1–{ds.RasterCount}, or 0 for their mean)")
        mask = masks[k] if masks is not None else None
        if mask:
            mask = check_mask(mask, str(p), (ds.RasterXSize, ds.RasterYSize))
        view = View(str(p), rpc, ds.RasterXSize, ds.RasterYSize, band=band, mask=mask or None)
        for other in views:
            if (other.width, other.height) == (view.width, view.height) and \
                    other.rpc.to_gdal_metadata() == rpc.to_gdal_metadata():
                raise PipelineError(f"{other.path} and {p} have the same size and the same RPC: the same "
                                    "image given twice (each view once)")
        views.append(view)
    return views


def line_of_sight(view: View, lon: float, lat: float, h: float) -> np.ndarray:
    """(3,) unit vector (east, north, up) from the ground point towards the view's satellite."""
    zen, az = (np.radians(float(a)) for a in view.rpc.incidence_angles(lon, lat, h))
    return np.array([np.sin(zen) * np.sin(az), np.sin(zen) * np.cos(az), np.cos(zen)])


def check_stereo_base(views: Sequence[View], lon: float, lat: float, h: float,
                      min_deg: float = MIN_CONVERGENCE_DEG) -> None:
    """Raise :class:`PipelineError` naming a view whose line of sight at the ground point is
    within ``min_deg`` degrees of every other view's: it has no stereo base to match with."""
    rays = [line_of_sight(v, lon, lat, h) for v in views]
    for i, v in enumerate(views):
        best = max(np.degrees(np.arccos(np.clip(rays[i] @ rays[j], -1.0, 1.0)))
                   for j in range(len(views)) if j != i)
        if best < min_deg:
            raise PipelineError(
                f"{v.path} has no stereo base with the other views: at the scene centre its line of "
                f"sight is within {best:.2f}° of every other view's (at least {min_deg:g}° of convergence "
                "is needed; heights come from the parallax between different viewing directions)")


def footprint_polygon(view: View, h: float):
    """The view's ground outline at height ``h`` as an OGR polygon (lon, lat)."""
    from osgeo import ogr

    ring = ogr.Geometry(ogr.wkbLinearRing)
    for lon, lat in view.rpc.footprint(h, points_per_edge=8):
        ring.AddPoint_2D(float(lon), float(lat))
    poly = ogr.Geometry(ogr.wkbPolygon)
    poly.AddGeometry(ring)
    return poly


def height_range(views: Sequence[View], given: Optional[tuple[float, float]] = None) -> tuple[float, float]:
    """HEIGHT_OFF ± HEIGHT_SCALE intersected over views, unless ``given``."""
    if given is not None and given[0] is not None and given[1] is not None:
        lo, hi = float(given[0]), float(given[1])
    else:
        lo = max(v.rpc.height_range[0] for v in views)
        hi = min(v.rpc.height_range[1] for v in views)
        if given is not None:
            lo = float(given[0]) if given[0] is not None else lo
            hi = float(given[1]) if given[1] is not None else hi
    if not hi > lo:
        if given is not None and given[0] is not None and given[1] is not None:
            raise PipelineError(f"the minimum height ({lo:g} m) must be below the maximum height ({hi:g} m)")
        raise PipelineError(f"the height range [{lo:.1f}, {hi:.1f}] m is empty (the views' RPCs, "
                            "HEIGHT_OFF ± HEIGHT_SCALE, share no heights: give the range)")
    return lo, hi


@dataclasses.dataclass
class PreparedViews:
    """What :func:`prepare_run` gives: the views (reference first; windows of their files where an
    extent cut them), the height range (m) and the initial DEM loaded over them (None: none)."""

    views: list[View]
    heights: tuple[float, float]
    dem: object = None


def common_footprint(views: Sequence[View], h: float):
    """The views' common ground outline at height ``h`` (an OGR polygon, lon/lat); PipelineError
    naming a view that does not overlap the others."""
    common = footprint_polygon(views[0], h)
    for v in views:
        inter = common.Intersection(footprint_polygon(v, h))
        if inter is None or inter.IsEmpty() or inter.GetArea() <= 0:
            raise PipelineError(f"{v.path} does not overlap the other views on the ground")
        common = inter
    return common


def dem_heights(views: Sequence[View], dem, heights: tuple[float, float], given, extent=None):
    """(the loaded DEM, the run's height range): the DEM (:class:`.dem.InitialDEM`) read over the
    views' footprints, checked to cover the area (``extent``'s, else the views' common footprint),
    and its heights over that area with its margin as the range, unless ``given`` sets both ends."""
    from .dem import area_grid, check_coverage, load_dem

    lo, hi = heights
    lons, lats = [], []
    for v in views:
        for z in (lo, hi):
            ring = v.rpc.footprint(z, points_per_edge=8)
            lons.append(ring[:, 0]), lats.append(ring[:, 1])
    loaded = load_dem(dem, np.concatenate(lons), np.concatenate(lats))
    if extent is not None:
        area, what = extent.lonlat(), f"the extent {extent.describe()}"
    else:
        poly = common_footprint(views, 0.5 * (lo + hi))
        env = poly.GetEnvelope()
        area, what = area_grid(np.array(env[:2]), np.array(env[2:]), poly), "the views' common footprint"
    check_coverage(loaded, *area, what)
    found = loaded.range_over(*area)
    return loaded, tuple(f if g is None else float(g) for g, f in zip(given or (None, None), found))


def prepare_run(paths: Sequence[str], reference: Optional[str] = None,
                heights: Optional[tuple[float, float]] = None, band: int = 1,
                masks: Optional[Sequence[Optional[str]]] = None, extent=None, dem=None,
                heights_datum: str = "ellipsoid") -> PreparedViews:
    """Views ordered reference first (the most nadir by default) and the height range, each
    view matched on ``band`` with its mask of ``masks`` (in ``paths``' order; :func:`load_views`);
    with ``dem`` (:class:`.dem.InitialDEM`) the range is the DEM's over the area with its margin
    (:func:`dem_heights`; a bound given in ``heights`` stays); with ``extent``
    (:class:`.extent.Extent`) each view cut to the window the extent reaches over the range
    (:func:`.extent.windowed`). ``heights_datum``: the vertical datum of ``heights``
    (:data:`.vertical.VERTICAL_DATUMS`); geoid heights become ellipsoidal ones valid over the
    views' footprints (:func:`.vertical.range_to_ellipsoidal`).

    Raises :class:`PipelineError` when views do not overlap on the ground, the extent misses one
    or the DEM does not cover the area.
    """
    views = load_views(paths, band, masks)
    if heights is not None and heights_datum != "ellipsoid":
        from .vertical import range_to_ellipsoidal

        rings = np.concatenate([v.rpc.footprint(v.rpc.height_off, points_per_edge=4) for v in views])
        heights = range_to_ellipsoidal(tuple(heights), rings[:, 0], rings[:, 1], heights_datum)
    lo, hi = height_range(views, heights)
    loaded = None
    if dem is not None:
        loaded, (lo, hi) = dem_heights(views, dem, (lo, hi), heights, extent)
        lo, hi = height_range(views, (lo, hi))
    if extent is not None:
        from .extent import windowed

        views = windowed(views, extent, (lo, hi))
    mid = 0.5 * (lo + hi)
    centre = common_footprint(views, mid).Centroid()
    for v in views:
        zen, az = v.rpc.incidence_angles(centre.GetX(), centre.GetY(), mid)
        v.zenith, v.azimuth = float(zen), float(az)
    check_stereo_base(views, centre.GetX(), centre.GetY(), mid)
    if reference is not None:
        ref = [v for v in views if v.path == str(reference)]
        if not ref:
            raise PipelineError(f"the reference {reference} is not one of the views")
        ref_view = ref[0]
    else:
        ref_view = min(views, key=lambda v: v.zenith)
    ordered = [ref_view] + [v for v in views if v is not ref_view]
    return PreparedViews(ordered, (lo, hi), loaded)


def prepare(paths: Sequence[str], reference: Optional[str] = None,
            heights: Optional[tuple[float, float]] = None, band: int = 1,
            masks: Optional[Sequence[Optional[str]]] = None, extent=None) -> tuple[list[View], tuple[float, float]]:
    """(views, height range) of :func:`prepare_run` without a DEM."""
    p = prepare_run(paths, reference, heights, band, masks, extent)
    return p.views, p.heights
