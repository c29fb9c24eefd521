"""LAS point clouds (laspy), written chunk by chunk and atomically."""
from __future__ import annotations

import sys

import numpy as np

from ..atomic import atomic_output
from .rasterize import DSMGrid


class LasWriter:
    """LAS 1.4, point format 6, 1 mm scale, in the CRS given by ``wkt``; written into a
    temporary file by :meth:`add` and renamed onto ``path`` by :meth:`close`
    (:meth:`abort` removes it)."""

    def __init__(self, path: str, grid: DSMGrid, wkt: str) -> None:
        import laspy
        from pyproj import CRS

        header = laspy.LasHeader(point_format=6, version="1.4")
        header.scales = np.array([0.001, 0.001, 0.001])
        header.offsets = np.array([np.floor(grid.x0), np.floor(grid.y0 - grid.rows * grid.resolution), 0.0])
        header.add_crs(CRS.from_wkt(wkt))
        self._ctx = atomic_output(path)
        self._tmp = self._ctx.__enter__()
        self._writer = laspy.open(self._tmp, mode="w", header=header)

    def add(self, x: np.ndarray, y: np.ndarray, z: np.ndarray) -> None:
        """Append points (metres)."""
        import laspy

        pts = laspy.ScaleAwarePointRecord.zeros(len(x), header=self._writer.header)
        pts.x, pts.y, pts.z = x, y, z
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
