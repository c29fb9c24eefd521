"""Height maps in image geometry to 3-D points (RPC localization, then a projected CRS)."""
from __future__ import annotations

from typing import Iterator, Optional

import numpy as np

from ..rpc import RPCModel


def iter_points(height: np.ndarray, rpc: RPCModel, transformer, valid: Optional[np.ndarray] = None,
                chunk: int = 1 << 21, row0: int = 0,
                col0: int = 0, pixels: bool = False) -> Iterator[tuple[np.ndarray, ...]]:
    """Yield (x, y, z) chunks for the valid pixels of a height map (``pixels``: (x, y, z, row,
    column), the rows and columns those of ``height``).

    Args:
        height: (rows, cols) heights in metres (NaN or ``valid`` False where invalid), RPC
            pixel convention ((0, 0) = centre of the top-left pixel).
        rpc: the height map's RPC; transformer: pyproj Transformer from EPSG:4326 (always_xy).
        row0, col0: where ``height`` lies in the RPC's image (a window of a larger map).
    """
    ok = np.isfinite(height) if valid is None else (valid & np.isfinite(height))
    rows, cols = np.nonzero(ok)
    for s0 in range(0, rows.size, chunk):
        r, c = rows[s0:s0 + chunk], cols[s0:s0 + chunk]
        z = height[r, c].astype(np.float64)
        lon, lat = rpc.localize((c + col0).astype(np.float64), (r + row0).astype(np.float64), z)
        x, y = transformer.transform(lon, lat)
        yield (np.asarray(x), np.asarray(y), z, r, c) if pixels else (np.asarray(x), np.asarray(y), z)


def heightmap_to_points(height: np.ndarray, rpc: RPCModel, epsg: int,
                        valid: Optional[np.ndarray] = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(x, y, z): easting, northing (m) in EPSG ``epsg`` and height (m) of every valid pixel."""
    from pyproj import Transformer

    t = Transformer.from_crs("EPSG:4326", f"EPSG:{epsg}", always_xy=True)
    parts = list(iter_points(height, rpc, t, valid))
    if not parts:
        return np.empty(0), np.empty(0), np.empty(0)
    return tuple(np.concatenate(a) for a in zip(*parts))
