"""Vertical datums of the products: WGS84 ellipsoidal heights or geoid (EGM96, EGM2008) heights.

The pipeline works in ellipsoidal heights (the RPCs' heights, EPSG:4979). A product in geoid
heights H = h − N (:mod:`.geoid`, N through PROJ) carries a compound CRS (the map CRS + EPSG:5773
"EGM96 height" or EPSG:3855 "EGM2008 height"); one in ellipsoidal heights carries the map CRS
made 3-D (its third axis "ellipsoidal height", as EPSG:4979's): either says in the file which
heights it holds, and GDAL and QGIS read both from a GeoTIFF. Heights the user types
(a search range, control points, an orthoimage's constant height) are in the same datum.

A product's undulations are taken from a grid of nodes :data:`NODE_SPACING_M` apart over its
area and interpolated bilinearly (:class:`UndulationGrid`): PROJ's own grids are 15′ (EGM96)
and 2.5′ (EGM2008) bilinear cells, so the geoid's slope changes only at their nodes, 4.6 km
apart or more; between nodes 100 m apart the interpolation is within a few millimetres of
PROJ's value (tested against ``gdaltransform``).
"""
from __future__ import annotations

from typing import Optional

import numpy as np

from .errors import PipelineError
from .geoid import GEOIDS, geoid_of_crs, undulation

#: the vertical datums a product or a typed height can be in
VERTICAL_DATUMS = ("ellipsoid", "egm96", "egm2008")
#: spacing (m) of the nodes of a product's undulation grid
NODE_SPACING_M = 100.0


def check_vertical_datum(datum) -> str:
    """``datum`` when it is one of :data:`VERTICAL_DATUMS`, else a PipelineError naming them."""
    if datum not in VERTICAL_DATUMS:
        raise PipelineError(f"the vertical datum must be one of {', '.join(VERTICAL_DATUMS)}; got {datum!r}")
    return datum


def describe(datum: str) -> str:
    """A phrase for messages and reports: "WGS84 ellipsoidal heights", "EGM96 geoid heights"."""
    return "WGS84 ellipsoidal heights" if datum == "ellipsoid" else f"{datum.upper()} geoid heights"


def horizontal_part(crs, datum: str):
    """The horizontal part of a user's DSM CRS (a pyproj CRS); a vertical part it has must agree
    with ``datum`` (PipelineError naming both otherwise)."""
    said = geoid_of_crs(crs) if (crs.is_compound or len(crs.axis_info) == 3) else None
    if said is not None and said != datum:
        raise PipelineError(f"the DSM's CRS {crs.name!r} holds {describe(said)} but the vertical datum asked is "
                            f"{describe(datum)}: give the map CRS alone, or the same datum")
    return horizontal(crs)


def horizontal(crs):
    """The horizontal part of a pyproj CRS: a compound CRS's first, a 3-D CRS demoted, else itself."""
    if crs.is_compound:
        return crs.sub_crs_list[0]
    return to_2d(crs) if len(crs.axis_info) == 3 else crs


def to_2d(crs):
    """A 3-D CRS's horizontal part (pyproj; PROJ's demotion through GDAL, as pyproj 3.4 has none)."""
    from osgeo import osr
    from pyproj import CRS

    srs = osr.SpatialReference()
    srs.ImportFromWkt(crs.to_wkt())
    srs.DemoteTo2D()
    return CRS.from_wkt(srs.ExportToWkt(["FORMAT=WKT2_2019"]))


def product_crs(horizontal, datum: str):
    """The CRS a product in ``datum`` carries (pyproj): ``horizontal`` (a 2-D map CRS) made 3-D
    with ellipsoidal heights, or compound with the geoid's vertical CRS."""
    from pyproj import CRS
    from pyproj.crs import CompoundCRS

    check_vertical_datum(datum)
    if datum == "ellipsoid":
        return horizontal.to_3d()
    code = GEOIDS[datum][0]
    vertical = CRS.from_epsg(code)
    return CompoundCRS(f"{horizontal.name} + {vertical.name}", [horizontal, vertical])


def to_ellipsoidal(h, lon, lat, datum: str) -> np.ndarray:
    """Heights ``h`` (m) in ``datum`` at (lon, lat) degrees as WGS84 ellipsoidal heights: h + N."""
    h = np.asarray(h, np.float64)
    if check_vertical_datum(datum) == "ellipsoid":
        return h
    return h + undulation(lon, lat, datum)


def range_to_ellipsoidal(bounds, lon, lat, datum: str) -> Optional[tuple]:
    """A (min, max) range of heights in ``datum`` (either may be None) valid over the points
    (lon, lat) as ellipsoidal heights: min + the lowest N there, max + the highest."""
    if bounds is None or check_vertical_datum(datum) == "ellipsoid":
        return bounds
    n = undulation(lon, lat, datum)
    lo, hi = bounds
    return (None if lo is None else float(lo) + float(n.min()), None if hi is None else float(hi) + float(n.max()))


class UndulationGrid:
    """N (m) of a geoid over a box of a projected CRS, on nodes :data:`NODE_SPACING_M` apart,
    interpolated bilinearly (clamped at the box's edge)."""

    def __init__(self, bounds: tuple[float, float, float, float], crs, datum: str) -> None:
        from pyproj import Transformer

        check_vertical_datum(datum)
        xmin, ymin, xmax, ymax = bounds
        nx = max(2, int(np.ceil((xmax - xmin) / NODE_SPACING_M)) + 1)
        ny = max(2, int(np.ceil((ymax - ymin) / NODE_SPACING_M)) + 1)
        self.xs, self.ys = np.linspace(xmin, xmax, nx), np.linspace(ymin, ymax, ny)
        gx, gy = np.meshgrid(self.xs, self.ys)
        lon, lat = Transformer.from_crs(crs, "EPSG:4326", always_xy=True).transform(gx, gy)
        self.n = undulation(np.asarray(lon), np.asarray(lat), datum)

    def __call__(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """N (m) at the points (x, y) of the box's CRS."""
        from scipy import ndimage

        fc = (np.asarray(x, np.float64) - self.xs[0]) / (self.xs[1] - self.xs[0])
        fr = (np.asarray(y, np.float64) - self.ys[0]) / (self.ys[1] - self.ys[0])
        return ndimage.map_coordinates(self.n, [fr, fc], order=1, mode="nearest")


__all__ = ["VERTICAL_DATUMS", "check_vertical_datum", "describe", "horizontal_part", "horizontal", "to_2d",
           "product_crs", "to_ellipsoidal", "range_to_ellipsoidal", "UndulationGrid"]
