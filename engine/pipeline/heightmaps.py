"""Height maps per reference view, tile by tile, with bounded memory.

Every view serves as reference in turn, the others as sources.  The reference
image is cut into tiles (default 384 x 768, 5% overlap, as the paper does for
ZY-3 scenes); each tile reads only the source windows its rays can reach
(the tile's border projected at the lowest and highest height) and uses the
RPCs cropped to those windows.  Overlaps are trimmed so that the tile cores
cover the image exactly once.
"""
from __future__ import annotations

import dataclasses
from typing import Callable, Optional, Sequence

import numpy as np

from ..datasets.whu_tlc import crop_windows
from .views import PipelineError, View

TILE_HW = (384, 768)
#: bytes of working memory per tile pixel (GCCC sweep and network alike, measured, with margin)
BYTES_PER_TILE_PIXEL = 2500


@dataclasses.dataclass
class Tile:
    """A tile of the reference: the window read (r0, c0, h, w) and its core (rows, cols slices)."""

    r0: int
    c0: int
    h: int
    w: int
    core_rows: tuple[int, int]
    core_cols: tuple[int, int]


def cores(starts: Sequence[int], length: int, size: int) -> list[tuple[int, int]]:
    """Core interval of each window: split overlaps at their middle, so cores partition [0, size)."""
    out = []
    for i, s in enumerate(starts):
        lo = 0 if i == 0 else (s + starts[i - 1] + length) // 2
        hi = size if i == len(starts) - 1 else (starts[i + 1] + s + length) // 2
        out.append((lo, hi))
    return out


def make_tiles(width: int, height: int, tile_hw=TILE_HW, overlap: float = 0.05) -> list[Tile]:
    """Tiles covering a width x height image (smaller images are one tile)."""
    th, tw = min(tile_hw[0], height), min(tile_hw[1], width)
    rs = crop_windows(height, th, overlap)
    cs = crop_windows(width, tw, overlap)
    tiles = []
    for r, rc in zip(rs, cores(rs, th, height)):
        for c, cc in zip(cs, cores(cs, tw, width)):
            tiles.append(Tile(r, c, th, tw, rc, cc))
    return tiles


def tile_size_for_memory(max_memory_gb: float, tile_hw=TILE_HW,
                         bytes_per_pixel: float = BYTES_PER_TILE_PIXEL) -> tuple[int, int]:
    """Shrink the tile (halving) until its matching fits in ``max_memory_gb``."""
    th, tw = tile_hw
    budget = max_memory_gb * 1024**3 * 0.5  # the other half: images, height maps, points
    while th * tw * bytes_per_pixel > budget and th > 64:
        th, tw = th // 2, tw // 2
    return th, tw


def border_reach(ref_rpc, src_rpc, col0: float, row0: float, width: int, height: int,
                 heights: tuple[float, float], samples: int = 9) -> tuple[np.ndarray, np.ndarray]:
    """(cols, rows) in the source of a reference window's border (``samples`` points per edge)
    localized at each of ``heights`` (m) and projected: the source pixels its rays reach."""
    t = np.linspace(0.0, 1.0, samples)
    n = np.ones(samples)
    c = np.concatenate([col0 + t * (width - 1), n * (col0 + width - 1.0), col0 + t * (width - 1), n * col0])
    r = np.concatenate([n * row0, row0 + t * (height - 1), n * (row0 + height - 1.0), row0 + t * (height - 1)])
    cols, rows = [], []
    for h in heights:
        lon, lat = ref_rpc.localize(c, r, np.full_like(c, h))
        sc, sr = src_rpc.project(lon, lat, np.full_like(c, h))
        cols.append(sc)
        rows.append(sr)
    return np.concatenate(cols), np.concatenate(rows)


def source_window(ref: View, src: View, tile: Tile, heights: tuple[float, float],
                  margin: int = 48) -> Optional[tuple[int, int, int, int]]:
    """(c0, r0, w, h) of the source pixels the tile's rays reach, or None if none."""
    cols, rows = border_reach(ref.rpc, src.rpc, tile.c0, tile.r0, tile.w, tile.h, heights)
    c0 = int(max(0, np.floor(np.nanmin(cols)) - margin))
    r0 = int(max(0, np.floor(np.nanmin(rows)) - margin))
    c1 = int(min(src.width, np.ceil(np.nanmax(cols)) + margin + 1))
    r1 = int(min(src.height, np.ceil(np.nanmax(rows)) + margin + 1))
    if c1 - c0 < 16 or r1 - r0 < 16:
        return None
    return c0, r0, c1 - c0, r1 - r0


def estimate_height_map(ref: View, sources: Sequence[View], heights: tuple[float, float],
                        matcher, tile_hw=TILE_HW,
                        progress: Optional[Callable[[float], None]] = None,
                        is_canceled: Optional[Callable[[], bool]] = None) -> tuple:
    """(height, confidence, sigma, number of tiles) of ``ref`` (full size, float32, NaN = no
    height); sigma (m, Eq. 8) where the matcher gives one (the network), else None.

    ``matcher``: a callable of :mod:`..matching.matchers` (GCCC or the network), returning
    (height, confidence) or (height, confidence, sigma) per tile."""
    height = np.full((ref.height, ref.width), np.nan, np.float32)
    conf = np.full((ref.height, ref.width), -1.0, np.float32)
    sigma = None
    tiles = make_tiles(ref.width, ref.height, tile_hw)
    for k, tile in enumerate(tiles):
        if is_canceled is not None and is_canceled():
            raise InterruptedError("canceled")
        imgs, rpcs = [], []
        for src in sources:
            win = source_window(ref, src, tile, heights)
            if win is None:
                continue
            c0, r0, w, h = win
            imgs.append(src.read(c0, r0, w, h))
            rpcs.append(src.rpc.crop(c0, r0, w, h))
        if imgs:
            ref_img = ref.read(tile.c0, tile.r0, tile.w, tile.h)
            rpc = ref.rpc.crop(tile.c0, tile.r0, tile.w, tile.h)
            out = matcher(ref_img, rpc, imgs, rpcs, heights)
            (a, b), (c, d) = tile.core_rows, tile.core_cols
            sl = (slice(a - tile.r0, b - tile.r0), slice(c - tile.c0, d - tile.c0))
            height[a:b, c:d] = out[0][sl]
            conf[a:b, c:d] = out[1][sl]
            if len(out) > 2:
                if sigma is None:
                    sigma = np.full((ref.height, ref.width), np.nan, np.float32)
                sigma[a:b, c:d] = out[2][sl]
        if progress is not None:
            progress((k + 1) / len(tiles))
    return height, conf, sigma, len(tiles)


def estimate_all(views: Sequence[View], heights: tuple[float, float], matcher,
                 tile_hw=TILE_HW,
                 progress: Optional[Callable[[float, str], None]] = None,
                 is_canceled: Optional[Callable[[], bool]] = None) -> list[tuple]:
    """(height, confidence, sigma or None) of every view as reference (the others as sources)."""
    if len(views) < 2:
        raise PipelineError("at least two views are needed")
    out = []
    for i, ref in enumerate(views):
        others = [v for j, v in enumerate(views) if j != i]

        def sub(f, i=i):
            if progress is not None:
                progress((i + f) / len(views), f"height map {i + 1}/{len(views)}")
        h, c, s, _ = estimate_height_map(ref, others, heights, matcher, tile_hw, sub, is_canceled)
        out.append((h, c, s))
    return out
