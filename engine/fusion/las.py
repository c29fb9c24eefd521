"""LAS / LAZ point clouds (laspy; LAZ through its ``lazrs`` backend), written chunk by chunk and
atomically.

Point format 7 (LAS 1.4): x, y, z at 1 mm, the view's intensity, RGB and the view's index in
``point_source_id``; extra bytes ``view`` (uint8, the same index, in the run's view order) and,
where the height maps have one, ``sigma`` (float32, the height's σ in metres). Colours are those
of the view a point was matched in, at its pixel: its red, green and blue bands where GDAL's
colour interpretation names them, else its matched band as grey; scaled to 16 bits from the
band's bit depth (NBITS, else its data type). The header's WKT is the product's CRS, vertical
part included (:mod:`..vertical`).
"""
from __future__ import annotations

import os
import sys
from typing import Optional

import numpy as np

from ..atomic import atomic_output
from ..errors import PipelineError
from .rasterize import DSMGrid

#: the point cloud formats, by the file name's extension
POINT_FORMATS = (".las", ".laz")


def check_points_path(path: str, what: str = "point cloud") -> None:
    """A point cloud's name must end in .las or .laz, and LAZ needs laspy's lazrs backend: both
    checked before any work (PipelineError naming the file and the package)."""
    ext = os.path.splitext(path)[1].lower()
    if ext not in POINT_FORMATS:
        raise PipelineError(f"the {what} {path} must end in .las or .laz (LAS, or LAS compressed as LAZ)")
    if ext == ".laz":
        import laspy

        if not laspy.LazBackend.detect_available():
            from ..requirements import install_command

            raise PipelineError(f"the {what} {path} is LAZ, which needs laspy's lazrs backend: install it with "
                                f"{install_command('lazrs')} (or name the file .las)")


class ViewColours:
    """A view's colours and intensity at its pixels: 16-bit RGB from its red, green and blue
    bands (GDAL colour interpretation), else its matched band as grey."""

    def __init__(self, view) -> None:
        from osgeo import gdal

        self.view = view
        ds = gdal.Open(view.path)
        interp = {ds.GetRasterBand(b).GetColorInterpretation(): b for b in range(1, ds.RasterCount + 1)}
        rgb = [interp.get(c) for c in (gdal.GCI_RedBand, gdal.GCI_GreenBand, gdal.GCI_BlueBand)]
        self.rgb_bands = rgb if all(rgb) else None
        band = ds.GetRasterBand(view.band or 1)
        bits = band.GetMetadataItem("NBITS", "IMAGE_STRUCTURE")
        depth = int(bits) if bits else gdal.GetDataTypeSize(band.DataType)  # bits
        self.scale = 65535.0 / (2.0 ** min(depth, 16) - 1.0)

    def window(self, r0: int, r1: int, c0: int, c1: int) -> tuple[np.ndarray, np.ndarray]:
        """(intensity (rows, cols) uint16, RGB (3, rows, cols) uint16) of a window of the view."""
        from osgeo import gdal

        v = self.view
        grey = v.read(c0, r0, c1 - c0, r1 - r0)
        intensity = self._u16(grey)
        if self.rgb_bands is None:
            return intensity, np.broadcast_to(intensity, (3, *intensity.shape))
        ds = gdal.Open(v.path)
        rgb = np.stack([self._u16(ds.GetRasterBand(b).ReadAsArray(v.col0 + c0, v.row0 + r0, c1 - c0, r1 - r0))
                        for b in self.rgb_bands])
        return intensity, rgb

    def _u16(self, a: np.ndarray) -> np.ndarray:
        return np.clip(np.nan_to_num(a.astype(np.float64) * self.scale), 0, 65535).astype(np.uint16)


class LasWriter:
    """LAS 1.4, point format 7, 1 mm scale, in the CRS given by ``wkt``, LAZ when ``path`` ends in
    .laz; written into a temporary file by :meth:`add` and renamed onto ``path`` by :meth:`close`
    (:meth:`abort` removes it). ``sigma``: the points carry the ``sigma`` extra bytes."""

    def __init__(self, path: str, grid: DSMGrid, wkt: str, sigma: bool = False) -> None:
        import laspy
        from pyproj import CRS

        check_points_path(path)
        header = laspy.LasHeader(point_format=7, version="1.4")
        header.scales = np.array([0.001, 0.001, 0.001])
        header.offsets = np.array([np.floor(grid.x0), np.floor(grid.y0 - grid.rows * grid.resolution), 0.0])
        header.add_extra_dims([laspy.ExtraBytesParams("view", np.uint8, "view index (run order)")]
                              + ([laspy.ExtraBytesParams("sigma", np.float32, "height sigma (m)")] if sigma else []))
        header.add_crs(CRS.from_wkt(wkt))
        self.sigma = sigma
        self._ctx = atomic_output(path)
        self._tmp = self._ctx.__enter__()
        self._writer = laspy.open(self._tmp, mode="w", header=header,
                                  do_compress=path.lower().endswith(".laz"))

    def add(self, x: np.ndarray, y: np.ndarray, z: np.ndarray, view: int = 0,
            intensity: Optional[np.ndarray] = None, rgb: Optional[np.ndarray] = None,
            sigma: Optional[np.ndarray] = None) -> None:
        """Append points: (x, y, z) metres, of view ``view``, with their intensity (N,) and RGB
        (3, N) uint16 and σ (N,) metres where given (0 and NaN otherwise)."""
        import laspy

        pts = laspy.ScaleAwarePointRecord.zeros(len(x), header=self._writer.header)
        pts.x, pts.y, pts.z = x, y, z
        pts.point_source_id = np.full(len(x), view, np.uint16)
        pts["view"] = np.full(len(x), view, np.uint8)
        if intensity is not None:
            pts.intensity = intensity
        if rgb is not None:
            pts.red, pts.green, pts.blue = rgb
        if self.sigma:
            pts["sigma"] = np.full(len(x), np.nan, np.float32) if sigma is None else sigma.astype(np.float32)
        self._writer.write_points(pts)

    def close(self) -> None:
        self._writer.close()
        self._ctx.__exit__(None, None, None)

    def abort(self) -> None:
        """Remove the partial file (call from an ``except`` block)."""
        try:
            self._writer.close()
        finally:
            self._ctx.__exit__(*sys.exc_info())
