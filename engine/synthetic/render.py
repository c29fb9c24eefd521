"""Ray casting of the world into a pushbroom view, with true occlusion.

For every image pixel the line of sight is intersected with the world's
height field: a wall hides what is behind it.  Rays are straight lines
between their points at the top and bottom of the world's height range
(exact camera positions on a lattice of pixels, cubic interpolation in
between); the march skips empty space with a block-maximum map and finishes
with bisection, so a hit is found to about 1 cm.

Pixel convention: RPC native, (0, 0) = centre of the top-left pixel.
"""
from __future__ import annotations

import dataclasses
from typing import Callable, Optional

import numpy as np
from pyproj import Transformer
from scipy import ndimage

from ..sensor import PushbroomCamera
from .world import World

BLOCK = 16          # cells per side of the empty-space-skipping blocks
LATTICE = 16        # pixels between exactly computed rays
BISECTIONS = 14
WALL_SLOPE = 3.0    # |∇z| above which a hit lies on a wall (about 72°)


@dataclasses.dataclass
class ViewRender:
    """Per-pixel results of one view (rows, cols): float32 unless stated."""

    radiance: np.ndarray
    height: np.ndarray       # height of the surface point seen, metres (NaN: no hit)
    grid_row: np.ndarray     # world-grid position of that point (cell-centre convention)
    grid_col: np.ndarray
    wall: np.ndarray         # bool: the point lies on a (near) vertical surface


class RayCaster:
    """Casts rays of pixels into a :class:`World` (one instance serves every view)."""

    def __init__(self, world: World, radiance: np.ndarray, slope: np.ndarray) -> None:
        self.world = world
        self.radiance = radiance
        self.slope = slope
        rows, cols = world.shape
        pad_r, pad_c = (-rows) % BLOCK, (-cols) % BLOCK
        padded = np.pad(world.dsm, ((0, pad_r), (0, pad_c)), mode="edge")
        blocks = padded.reshape(padded.shape[0] // BLOCK, BLOCK, -1, BLOCK).max(axis=(1, 3))
        self.block_max = ndimage.maximum_filter(blocks, size=3, mode="nearest")
        lo, hi = world.height_range
        self.h_top, self.h_bot = hi + 1.0, lo - 1.0
        self.to_utm = Transformer.from_crs("EPSG:4326", f"EPSG:{world.epsg}", always_xy=True)

    # ------------------------------------------------------------------ rays
    def _grid(self, lon, lat):
        e, n = self.to_utm.transform(lon, lat)
        return self.world.to_grid(np.asarray(e), np.asarray(n))

    def ray_lattice(self, camera: PushbroomCamera) -> tuple[np.ndarray, ...]:
        """World-grid (row, col) of the rays at h_top and h_bot on a pixel lattice."""
        nr = int(np.ceil((camera.height - 1) / LATTICE)) + 4
        nc = int(np.ceil((camera.width - 1) / LATTICE)) + 4
        rows = (np.arange(nr) - 1.5) * LATTICE
        cols = (np.arange(nc) - 1.5) * LATTICE
        cc, rr = np.meshgrid(cols, rows)
        out = []
        for h in (self.h_top, self.h_bot):
            lon, lat, _ = camera.localize(cc, rr, np.full(cc.shape, h))
            out.extend(self._grid(lon, lat))
        return tuple(np.asarray(a, dtype=np.float64) for a in out)

    @staticmethod
    def _interp(lattice: np.ndarray, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        return ndimage.map_coordinates(lattice, [rows / LATTICE + 1.5, cols / LATTICE + 1.5],
                                       order=3, mode="nearest")

    # ------------------------------------------------------------------ march
    def cast(self, top: np.ndarray, bot: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Heights of the first hits of rays (2, N) between ``top`` and ``bot`` grid points.

        Returns (height, hit): NaN and False where the ray leaves the world's
        height range without a hit.
        """
        dsm = self.world.dsm
        n = top.shape[1]
        span = self.h_top - self.h_bot
        d = (bot - top) / span                      # grid cells per metre of descent
        speed = np.maximum(np.hypot(d[0], d[1]), 1e-9)
        fine = np.minimum(1.4 / speed, 4.0)         # ≤ 1.4 cells horizontally, ≤ 4 m vertically
        coarse = np.minimum(BLOCK / speed, 80.0)    # one block horizontally
        h = np.full(n, self.h_top)
        above = h.copy()                             # last height known to be above the surface
        hit = np.zeros(n, dtype=bool)
        active = np.arange(n)
        nb_r, nb_c = self.block_max.shape
        while active.size:
            ha = h[active]
            pr = top[0, active] + (self.h_top - ha) * d[0, active]
            pc = top[1, active] + (self.h_top - ha) * d[1, active]
            br = np.clip(((pr + 0.5) // BLOCK).astype(np.int64), 0, nb_r - 1)
            bc = np.clip(((pc + 0.5) // BLOCK).astype(np.int64), 0, nb_c - 1)
            ca = coarse[active]
            skip = ha - ca > self.block_max[br, bc]
            test = np.flatnonzero(~skip)
            z = ndimage.map_coordinates(dsm, [pr[test], pc[test]], order=1, mode="nearest")
            landed = np.zeros(active.size, dtype=bool)
            landed[test] = ha[test] <= z
            hit[active[landed]] = True
            # rays tested at the bottom of the range without a hit stop there
            cont = skip | (~landed & (ha > self.h_bot))
            step = np.where(skip, ca, fine[active])
            new_h = np.where(skip, ha - ca, np.maximum(ha - step, self.h_bot))
            above[active] = np.where(landed, above[active], np.where(skip, new_h, ha))
            h[active] = np.where(landed, ha, new_h)
            active = active[cont]
        # bisection between the last height above and the first below the surface
        lo = np.where(hit, h, np.nan)
        hi = np.where(hit, above, np.nan)
        k = np.flatnonzero(hit)
        lo_k, hi_k = lo[k], hi[k]
        for _ in range(BISECTIONS):
            mid = 0.5 * (lo_k + hi_k)
            pr = top[0, k] + (self.h_top - mid) * d[0, k]
            pc = top[1, k] + (self.h_top - mid) * d[1, k]
            z = ndimage.map_coordinates(dsm, [pr, pc], order=1, mode="nearest")
            below = mid <= z
            lo_k = np.where(below, mid, lo_k)
            hi_k = np.where(below, hi_k, mid)
        height = np.full(n, np.nan)
        height[k] = 0.5 * (lo_k + hi_k)
        return height, hit

    def directions(self, lattice: tuple[np.ndarray, ...], rows: np.ndarray,
                   cols: np.ndarray) -> np.ndarray:
        """(2, N) grid cells per metre of descent of the rays at pixels (rows, cols)."""
        tr, tc, br, bc = (self._interp(a, rows, cols) for a in lattice)
        return np.stack([br - tr, bc - tc]) / (self.h_top - self.h_bot)

    def occluded(self, start: np.ndarray, h: np.ndarray, d: np.ndarray,
                 tolerance: float = 0.2) -> np.ndarray:
        """Whether the surface blocks the line of sight from points towards a sensor.

        Args:
            start: (2, N) world-grid (row, col) of surface points; h: (N,) their heights;
            d: (2, N) the sensor's ray direction there (grid cells per metre of descent).
        Returns:
            (N,) bool: True where the surface rises above the ray (by ``tolerance``
            metres) between the point and the top of the world.
        """
        dsm = self.world.dsm
        n = h.size
        speed = np.maximum(np.hypot(d[0], d[1]), 1e-9)
        fine = np.minimum(0.9 / speed, 4.0)
        coarse = np.minimum(BLOCK / speed, 80.0)
        blocked = np.zeros(n, dtype=bool)
        rise = fine.copy()  # the first test is one step above the point
        active = np.arange(n)
        nb_r, nb_c = self.block_max.shape
        while active.size:
            ha = h[active] + rise[active]
            pr = start[0, active] - rise[active] * d[0, active]
            pc = start[1, active] - rise[active] * d[1, active]
            br = np.clip(((pr + 0.5) // BLOCK).astype(np.int64), 0, nb_r - 1)
            bc = np.clip(((pc + 0.5) // BLOCK).astype(np.int64), 0, nb_c - 1)
            clear = ha > self.block_max[br, bc]  # above everything within a block: skip ahead
            z = ndimage.map_coordinates(dsm, [pr, pc], order=1, mode="nearest")
            hit = ~clear & (z > ha + tolerance)
            blocked[active[hit]] = True
            go = ~hit
            step = np.where(clear, coarse[active], fine[active])
            rise[active[go]] += step[go]
            nxt = active[go]
            active = nxt[h[nxt] + rise[nxt] < self.h_top]
        return blocked

    # ------------------------------------------------------------------ render
    def render(self, camera: PushbroomCamera, block_rows: int = 128,
               lattice: Optional[tuple[np.ndarray, ...]] = None,
               progress: Optional[Callable[[float], None]] = None,
               is_canceled: Optional[Callable[[], bool]] = None,
               jitter: Optional[tuple[np.ndarray, np.ndarray]] = None) -> ViewRender:
        """Radiance, seen height and hit positions of every pixel of ``camera``; ``jitter``:
        per row (col, row) pixels by which the line of sight points off the camera's smooth
        one (attitude jitter): pixel (r, c) sees what the camera's (r + drow[r], c + dcol[r]) does."""
        w, hgt = camera.width, camera.height
        lat_top_r, lat_top_c, lat_bot_r, lat_bot_c = lattice or self.ray_lattice(camera)
        out = ViewRender(*(np.empty((hgt, w), np.float32) for _ in range(4)),
                         wall=np.zeros((hgt, w), bool))
        cols = np.arange(w, dtype=np.float64)
        for r0 in range(0, hgt, block_rows):
            if is_canceled is not None and is_canceled():
                raise InterruptedError("canceled")
            r1 = min(hgt, r0 + block_rows)
            rr, cc = np.meshgrid(np.arange(r0, r1, dtype=np.float64), cols, indexing="ij")
            rr, cc = rr.ravel(), cc.ravel()
            if jitter is not None:
                cc = cc + jitter[0][rr.astype(np.int64)]
                rr = rr + jitter[1][rr.astype(np.int64)]
            top = np.stack([self._interp(lat_top_r, rr, cc), self._interp(lat_top_c, rr, cc)])
            bot = np.stack([self._interp(lat_bot_r, rr, cc), self._interp(lat_bot_c, rr, cc)])
            height, hit = self.cast(top, bot)
            t = (self.h_top - np.where(hit, height, self.h_bot)) / (self.h_top - self.h_bot)
            gr = top[0] + t * (bot[0] - top[0])
            gc = top[1] + t * (bot[1] - top[1])
            rad = ndimage.map_coordinates(self.radiance, [gr, gc], order=1, mode="nearest")
            slope = ndimage.map_coordinates(self.slope, [gr, gc], order=1, mode="nearest")
            wall = hit & (slope > WALL_SLOPE)
            rad = np.where(wall, rad * _facade(height, gr, gc, self.world.cell), rad)
            sl = slice(r0, r1)
            shape = (r1 - r0, w)
            out.radiance[sl] = rad.reshape(shape)
            out.height[sl] = height.reshape(shape)
            out.grid_row[sl] = gr.reshape(shape)
            out.grid_col[sl] = gc.reshape(shape)
            out.wall[sl] = wall.reshape(shape)
            if progress is not None:
                progress(r1 / hgt)
        return out


def _facade(h: np.ndarray, gr: np.ndarray, gc: np.ndarray, cell: float) -> np.ndarray:
    """Window rows (3.2 m floors) and columns on walls: texture for oblique views."""
    floor = np.mod(h, 3.2) / 3.2
    along = np.mod((gr + gc) * cell, 3.0) / 3.0
    window = (floor > 0.35) & (floor < 0.75) & (along > 0.2) & (along < 0.7)
    return np.where(window, 0.55, 1.0).astype(np.float32)
