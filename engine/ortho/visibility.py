"""Which surface cells a view sees: the horizon of each cell along its line of sight, in one sweep.

The line of sight from a ground point towards the satellite is straight over the few hundred
metres of a scene's relief, and over a tile its direction turns by hundredths of a degree:
``(dx, dy)``, metres of horizontal displacement per metre of height gained, from the RPC
(:func:`sight_directions`). A cell is hidden when the surface rises above its ray, by more than
``TOLERANCE_M``, anywhere towards the sensor. With H(p) = max over t > 0 of S(p + t·u) − t·k (u
the ray's horizontal direction, k the metres it rises per cell), a cell is hidden when
H(p) > z(p) + tolerance, and H follows from its neighbour one grid line further along the ray:
H(p) = max(S(q), H(q)) − k·|q − p|, q where the ray crosses the next grid line. Sweeping the
lines from the side facing the sensor gives every cell's H in one pass over the grid; between
cells of a grid line S and H are linear, as bilinear sampling of the DSM is along a grid line.

Grid convention: (rows, cols) arrays north up, cell size ``res`` metres; row grows southwards.
"""
from __future__ import annotations

import numpy as np

#: metres by which the surface must rise above a ray to hide its cell (the sampling of a curved
#: surface stays well within it; a wall or a roof edge is metres above)
TOLERANCE_M = 0.2
#: the height of no surface (a DSM hole never hides)
_NONE = -1e12


def sight_directions(rpc, to_geo, from_geo, x: np.ndarray, y: np.ndarray, z: np.ndarray,
                     rise: float = 100.0) -> tuple[np.ndarray, np.ndarray]:
    """(dx, dy): metres east and north (in the map's CRS) that the line of sight from the ground
    points (x, y, z) towards the sensor moves per metre of height, from the RPC: the point's
    pixel localized ``rise`` metres higher. ``to_geo``/``from_geo``: pyproj Transformers between
    the map's CRS and EPSG:4326 (always_xy)."""
    lon, lat = (np.asarray(a) for a in to_geo.transform(x, y))
    col, row = rpc.project(lon, lat, z)
    lon2, lat2 = rpc.localize(col, row, z + rise)
    x2, y2 = (np.asarray(a) for a in from_geo.transform(lon2, lat2))
    return (x2 - x) / rise, (y2 - y) / rise


def hidden(surface: np.ndarray, rows: np.ndarray, cols: np.ndarray, z: np.ndarray, dx: float, dy: float,
           res: float, tolerance: float = TOLERANCE_M) -> np.ndarray:
    """Whether ``surface`` hides each point from the sensor.

    Args:
        surface: (R, C) heights (metres, NaN = unknown, never hiding) around the points, wide
            enough to hold their rays up to the surface's highest height.
        rows, cols: (N,) integer positions of the points in ``surface``.
        z: (N,) their heights (metres); dx, dy: the line of sight of them all
            (:func:`sight_directions`); res: the cell size (metres).
    Returns:
        (N,) bool.
    """
    s = np.where(np.isfinite(surface), surface, _NONE)
    vr, vc = -dy / res, dx / res  # cells per metre of height gained, (row, col); row grows southwards
    if abs(vr) > abs(vc):         # sweep along the ray's main axis: work on the transpose
        s, vr, vc, rows, cols = s.T, vc, vr, cols, rows
    n, m = s.shape
    if abs(vc) < 1e-12:           # a vertical line of sight: nothing is hidden
        return np.zeros(np.shape(z), bool)
    step = 1 if vc > 0 else -1
    shift = vr / abs(vc)          # rows the ray moves from one column to the next
    rise = np.hypot(1.0, shift) / np.hypot(vr, vc)  # metres it rises meanwhile
    horizon = np.full((n, m), _NONE)
    index = np.arange(n, dtype=np.float64)
    at = index + shift
    for j in (range(m - 2, -1, -1) if step > 0 else range(1, m)):
        ahead = np.maximum(s[:, j + step], horizon[:, j + step])
        horizon[:, j] = np.interp(at, index, ahead, left=_NONE, right=_NONE) - rise
    return horizon[rows, cols] > np.asarray(z) + tolerance
