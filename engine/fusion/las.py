"""LAS point clouds (laspy), written atomically."""
from __future__ import annotations

import os
import tempfile
from typing import Optional

import numpy as np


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
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=".tmp-", suffix=".las")
    os.close(fd)
    try:
        las.write(tmp)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
