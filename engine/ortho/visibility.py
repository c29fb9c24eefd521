"""Which surface cells a view sees: a march along each cell's line of sight towards the sensor.

The line of sight from a ground point towards the satellite is straight over the few hundred
metres of a scene's relief; ``d`` (metres of horizontal displacement per metre of height
gained) gives it, from the RPC (:func:`sight_directions`). A cell is hidden when the surface
rises above its ray, by more than ``TOLERANCE_M``, anywhere between the cell and the highest
height of the surface: the surface is sampled bilinearly every half cell along the ray, and
stretches of ray above the highest height of the blocks around them are skipped whole.

Grid convention: (rows, cols) arrays north up, cell size ``res`` metres; row grows southwards.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage

#: metres by which the surface must rise above a ray to hide its cell (bilinear sampling of a
#: curved surface stays well within it; a wall or a roof edge is metres above)
TOLERANCE_M = 0.2
#: cells of a side of the blocks whose maximum lets a ray skip them
BLOCK = 16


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


def hidden(surface: np.ndarray, rows: np.ndarray, cols: np.ndarray, z: np.ndarray, dx: np.ndarray,
           dy: np.ndarray, res: float, tolerance: float = TOLERANCE_M) -> np.ndarray:
    """Whether ``surface`` hides each point from the sensor.

    Args:
        surface: (R, C) heights (metres, NaN = unknown, never hiding) around the points.
        rows, cols: (N,) the points' positions in ``surface`` (cells, centres at integers).
        z: (N,) their heights (metres); dx, dy: (N,) their line of sight (:func:`sight_directions`).
        res: the cell size (metres).
    Returns:
        (N,) bool.
    """
    filled = np.where(np.isfinite(surface), surface, -np.inf)
    top = float(filled.max()) if np.isfinite(filled.max()) else -np.inf
    nb_r, nb_c = -(-surface.shape[0] // BLOCK), -(-surface.shape[1] // BLOCK)
    pad = np.full((nb_r * BLOCK, nb_c * BLOCK), -np.inf)
    pad[:surface.shape[0], :surface.shape[1]] = filled
    # the highest height within a block of each block: a ray above it at one point is above the
    # surface for the next BLOCK cells along the ground (the ray only rises)
    block_max = ndimage.maximum_filter(pad.reshape(nb_r, BLOCK, nb_c, BLOCK).max(axis=(1, 3)), size=3,
                                       mode="nearest")
    # cells per metre of height gained, in (row, col); row grows southwards
    vr, vc = -dy / res, dx / res
    speed = np.maximum(np.hypot(vr, vc), 1e-9)
    fine = 0.5 / speed                        # half a cell along the ground
    coarse = np.maximum(fine, BLOCK / speed)
    out = np.zeros(z.shape, bool)
    rise = fine.copy()
    active = np.flatnonzero(np.isfinite(z) & (z + rise < top))
    surface0 = np.where(np.isfinite(surface), surface, np.nan)
    while active.size:
        t = rise[active]
        pr, pc = rows[active] + t * vr[active], cols[active] + t * vc[active]
        inside = (pr >= 0) & (pr <= surface.shape[0] - 1) & (pc >= 0) & (pc <= surface.shape[1] - 1)
        ha = z[active] + t
        br = np.clip((pr + 0.5) // BLOCK, 0, nb_r - 1).astype(np.int64)
        bc = np.clip((pc + 0.5) // BLOCK, 0, nb_c - 1).astype(np.int64)
        clear = ha > block_max[br, bc] + tolerance
        near = np.flatnonzero(inside & ~clear)   # only rays below a block's top sample the surface
        s = ndimage.map_coordinates(surface0, [pr[near], pc[near]], order=1, mode="nearest")
        hit = np.zeros(active.size, bool)
        hit[near] = s > ha[near] + tolerance      # NaN compares False: a hole never hides
        out[active[hit]] = True
        step = np.where(clear, coarse[active], fine[active])
        rise[active] += step
        keep = ~hit & inside & (z[active] + rise[active] < top)
        active = active[keep]
    return out
