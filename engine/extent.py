"""An area of interest on the ground, and the window of each view that it reaches.

A run given an :class:`Extent` reads and matches each view only in the pixel window that the
extent reaches through the view's RPC over the height range searched (as s2p's and CARS's
``roi`` do), plus :data:`WINDOW_MARGIN_PX` pixels; its DSM covers the extent. The window's RPC
is the view's cropped (exact: only the image offsets move), so everything downstream works on it
unchanged. Pixel convention RPC native (integer coordinates at pixel centres).
"""
from __future__ import annotations

import dataclasses
import math
from typing import Sequence

import numpy as np

from .errors import PipelineError

#: pixels added around the window the extent reaches: the orientation's corrections (a few
#: pixels) and the matching windows' halo at the extent's edge
WINDOW_MARGIN_PX = 32
#: points along each edge of the extent where it is projected into the views
EDGE_POINTS = 17


@dataclasses.dataclass(frozen=True)
class Extent:
    """A rectangle ``xmin, ymin, xmax, ymax`` in ``crs`` (anything pyproj reads: "EPSG:32631",
    WKT; default longitude/latitude in degrees, EPSG:4326)."""

    xmin: float
    ymin: float
    xmax: float
    ymax: float
    crs: str = "EPSG:4326"

    def __post_init__(self) -> None:
        vals = (self.xmin, self.ymin, self.xmax, self.ymax)
        if not all(isinstance(v, (int, float, np.floating, np.integer)) and math.isfinite(v) for v in vals):
            raise PipelineError(f"the extent must be four finite numbers xmin, ymin, xmax, ymax; got {vals}")
        if not (self.xmin < self.xmax and self.ymin < self.ymax):
            raise PipelineError(f"the extent {self.xmin:g}, {self.ymin:g}, {self.xmax:g}, {self.ymax:g} is empty: "
                                "xmin must be below xmax and ymin below ymax")
        self.pyproj_crs()

    def pyproj_crs(self):
        from pyproj import CRS

        try:
            return CRS.from_user_input(self.crs)
        except Exception as exc:  # pyproj.exceptions.CRSError
            raise PipelineError(f"the extent's CRS {self.crs!r} is unknown to PROJ ({exc})") from None

    def outline(self, n: int = EDGE_POINTS) -> tuple[np.ndarray, np.ndarray]:
        """(x, y) of ``n`` points per edge and an n × n grid inside, in the extent's CRS: a CRS
        change bends the edges, so corners alone would not bound the rectangle's image."""
        t = np.linspace(0.0, 1.0, n)
        gx, gy = np.meshgrid(self.xmin + (self.xmax - self.xmin) * t, self.ymin + (self.ymax - self.ymin) * t)
        return gx.ravel(), gy.ravel()

    def lonlat(self, n: int = EDGE_POINTS) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`outline` as (longitude, latitude) in degrees."""
        from pyproj import Transformer

        x, y = self.outline(n)
        to_geo = Transformer.from_crs(self.pyproj_crs(), "EPSG:4326", always_xy=True)
        lon, lat = to_geo.transform(x, y)
        lon, lat = np.asarray(lon, float), np.asarray(lat, float)
        if not (np.isfinite(lon).all() and np.isfinite(lat).all()):
            raise PipelineError(f"the extent {self.describe()} does not transform to longitude/latitude")
        return lon, lat

    def bounds_in(self, crs) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) in ``crs`` (pyproj CRS or what it reads) of the extent."""
        from pyproj import Transformer

        t = Transformer.from_crs(self.pyproj_crs(), crs, always_xy=True)
        return tuple(float(v) for v in t.transform_bounds(self.xmin, self.ymin, self.xmax, self.ymax,
                                                          densify_pts=EDGE_POINTS))

    def describe(self) -> str:
        return ", ".join(f"{v:.10g}" for v in (self.xmin, self.ymin, self.xmax, self.ymax)) + f" ({self.crs})"

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


def reached_pixels(rpc, extent: Extent, heights: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
    """(cols, rows) of the extent's :meth:`Extent.outline` projected through ``rpc`` at each of
    ``heights`` (m above the ellipsoid)."""
    lon, lat = extent.lonlat()
    cols, rows = [], []
    for h in heights:
        c, r = rpc.project(lon, lat, np.full_like(lon, float(h)))
        cols.append(np.asarray(c, float)), rows.append(np.asarray(r, float))
    return np.concatenate(cols), np.concatenate(rows)


def extent_window(view, extent: Extent, heights: tuple[float, float],
                  margin: int = WINDOW_MARGIN_PX) -> tuple[int, int, int, int] | None:
    """(col0, row0, width, height) of ``view`` (its full image) that ``extent`` reaches over
    ``heights`` (lowest, highest, m) with ``margin`` pixels around, clipped to the image; None
    when the extent does not reach the image."""
    lo, hi = heights
    c, r = reached_pixels(view.rpc, extent, (lo, 0.5 * (lo + hi), hi))
    ok = np.isfinite(c) & np.isfinite(r)
    if not ok.any():
        return None
    lo_c, hi_c = int(math.floor(c[ok].min())), int(math.ceil(c[ok].max()))
    lo_r, hi_r = int(math.floor(r[ok].min())), int(math.ceil(r[ok].max()))
    if hi_c < 0 or hi_r < 0 or lo_c > view.width - 1 or lo_r > view.height - 1:
        return None  # only the margin would reach the image: the extent itself lies outside it
    c0, r0 = max(0, lo_c - margin), max(0, lo_r - margin)
    c1, r1 = min(view.width, hi_c + margin + 1), min(view.height, hi_r + margin + 1)
    return c0, r0, c1 - c0, r1 - r0


def distance_to_view_m(view, extent: Extent, h: float) -> float:
    """Ground distance (m) between the extent and ``view``'s footprint at height ``h``, in the
    UTM zone of the extent's centre (0 when they overlap)."""
    from osgeo import ogr
    from pyproj import Transformer

    from .rpc.geodesy import utm_epsg

    lon, lat = extent.lonlat(5)
    to_utm = Transformer.from_crs("EPSG:4326", f"EPSG:{utm_epsg(float(lon.mean()), float(lat.mean()))}",
                                  always_xy=True)

    def polygon(xs, ys):
        ring = ogr.Geometry(ogr.wkbLinearRing)
        for x, y in zip(xs, ys):
            ring.AddPoint_2D(float(x), float(y))
        ring.CloseRings()
        poly = ogr.Geometry(ogr.wkbPolygon)
        poly.AddGeometry(ring)
        return poly

    x, y = to_utm.transform(lon, lat)
    ext = polygon(*_hull(np.asarray(x), np.asarray(y)))
    ring = view.rpc.footprint(h, points_per_edge=8)
    fx, fy = to_utm.transform(ring[:, 0], ring[:, 1])
    return float(ext.Distance(polygon(fx, fy)))


def _hull(x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The convex hull (x, y) of points, counter-clockwise (scipy's Qhull)."""
    from scipy.spatial import ConvexHull

    pts = np.stack([x, y], axis=1)
    v = ConvexHull(pts).vertices
    return pts[v, 0], pts[v, 1]


def windowed(views: Sequence, extent: Extent, heights: tuple[float, float]) -> list:
    """Each of ``views`` (:class:`..views.View`, full images) cut to the window ``extent``
    reaches (:func:`extent_window`); :class:`PipelineError` naming a view the extent does not
    reach, and by how far, before any work."""
    out, missed = [], []
    for v in views:
        win = extent_window(v, extent, heights)
        if win is None:
            missed.append((v, distance_to_view_m(v, extent, 0.5 * (heights[0] + heights[1]))))
        else:
            out.append(v.window(*win))
    if missed and len(missed) == len(views):
        v, d = min(missed, key=lambda m: m[1])
        raise PipelineError(f"the extent {extent.describe()} lies outside every view: {_far(d)} from the "
                            f"nearest, {v.path}")
    if missed:
        v, d = missed[0]
        raise PipelineError(f"the extent {extent.describe()} does not reach the view {v.path} "
                            f"({_far(d)} beyond its footprint): give an extent inside every view, or leave "
                            "that view out")
    return out


def _far(d: float) -> str:
    return f"{d / 1000:.2f} km" if d >= 1000 else f"{d:.0f} m"


__all__ = ["Extent", "WINDOW_MARGIN_PX", "extent_window", "windowed", "distance_to_view_m", "reached_pixels"]
