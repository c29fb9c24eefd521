"""Height maps in image geometry to 3-D points (RPC localization, then UTM)."""
from __future__ import annotations

from typing import Optional

import numpy as np

from ..rpc import RPCModel


def heightmap_to_points(height: np.ndarray, rpc: RPCModel, epsg: int,
                        valid: Optional[np.ndarray] = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(x, y, z): UTM easting, northing (m) and height (m) of every valid pixel.

    Args:
        height: (rows, cols) heights in metres (NaN or ``valid`` False where invalid), RPC
            pixel convention ((0, 0) = centre of the top-left pixel).
        rpc: the height map's RPC; epsg: the projected CRS of the output.
    """
    from pyproj import Transformer

    ok = np.isfinite(height) if valid is None else (valid & np.isfinite(height))
    rows, cols = np.nonzero(ok)
    z = height[rows, cols].astype(np.float64)
    lon, lat = rpc.localize(cols.astype(np.float64), rows.astype(np.float64), z)
    x, y = Transformer.from_crs("EPSG:4326", f"EPSG:{epsg}", always_xy=True).transform(lon, lat)
    return np.asarray(x), np.asarray(y), z
