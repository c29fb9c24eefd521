"""LAS point clouds (laspy), written atomically."""
from __future__ import annotations

from typing import Optional

import numpy as np

from ..atomic import atomic_output


def write_las(path: str, x: np.ndarray, y: np.ndarray, z: np.ndarray, wkt: Optional[str] = None) -> None:
    """Write points (metres, in the CRS given by ``wkt``) as LAS 1.4, point format 6, 1 mm scale."""
    import laspy

    header = laspy.LasHeader(point_format=6, version="1.4")
    header.scales = np.array([0.001, 0.001, 0.001])
    header.offsets = np.array([np.floor(np.min(x)), np.floor(np.min(y)), np.floor(np.min(z))])
    if wkt:
        from pyproj import CRS

        header.add_crs(CRS.from_wkt(wkt))
    las = laspy.LasData(header)
    las.x, las.y, las.z = x, y, z
    with atomic_output(path) as tmp:
        las.write(tmp)
