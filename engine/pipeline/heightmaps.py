"""Height maps per reference view, tile by tile, with bounded memory.

Every view serves as reference in turn, the others as sources. The reference image is cut
into tiles (default 384 x 768, 5 % overlap, as the paper does for ZY-3 scenes); each tile reads
only the source windows its rays can reach (the tile's border projected at the lowest and
highest height) and uses the RPCs cropped to those windows. Overlaps are trimmed so that the
tile cores cover the image exactly once.

Shapes: height maps (rows, cols) float32 of the full view, NaN = no height; pixel convention
RPC native.
"""
from __future__ import annotations

from typing import Optional, Sequence

import numpy as np

from ..errors import PipelineError
from ..progress import Progress
from ..rpc.windows import border_reach, make_tiles
from ..views import View
from .matchers import BYTES_PER_TILE_PIXEL, Matcher, MatchResult

TILE_HW = (384, 768)
#: source pixels read beyond what a tile's border rays reach (the matchers' windows)
SOURCE_MARGIN_PX = 48


def tile_size_for_memory(max_memory_gb: float, tile_hw=TILE_HW,
                         bytes_per_pixel: float = BYTES_PER_TILE_PIXEL) -> tuple[int, int]:
    """Shrink the tile (halving) until its matching fits in half of ``max_memory_gb`` (the other
    half holds the images, height maps and points)."""
    th, tw = tile_hw
    budget = max_memory_gb * 1024**3 * 0.5
    while th * tw * bytes_per_pixel > budget and th > 64:
        th, tw = th // 2, tw // 2
    return th, tw


def source_window(ref: View, src: View, tile, heights: tuple[float, float],
                  margin: int = SOURCE_MARGIN_PX) -> Optional[tuple[int, int, int, int]]:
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
                        matcher: Matcher, tile_hw=TILE_HW,
                        progress: Optional[Progress] = None) -> tuple[MatchResult, int]:
    """(the full view's :class:`MatchResult`, number of tiles) of ``ref``.

    ``matcher``: a :mod:`.matchers` matcher (GCCC or the network), called on every tile."""
    progress = progress or Progress()
    full = (ref.height, ref.width)
    result = MatchResult(np.full(full, np.nan, np.float32), np.full(full, -1.0, np.float32))
    tiles = make_tiles(ref.width, ref.height, tile_hw)
    for k, tile in enumerate(tiles):
        progress.check()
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
            result.height[a:b, c:d] = out.height[sl]
            result.confidence[a:b, c:d] = out.confidence[sl]
            if out.sigma is not None:
                if result.sigma is None:
                    result.sigma = np.full(full, np.nan, np.float32)
                result.sigma[a:b, c:d] = out.sigma[sl]
        progress((k + 1) / len(tiles))
    return result, len(tiles)


def estimate_all(views: Sequence[View], heights: tuple[float, float], matcher: Matcher, tile_hw=TILE_HW,
                 progress: Optional[Progress] = None) -> list[MatchResult]:
    """The :class:`MatchResult` of every view as reference (the others as sources)."""
    if len(views) < 2:
        raise PipelineError("at least two views are needed")
    progress = progress or Progress()
    out = []
    for i, ref in enumerate(views):
        others = [v for j, v in enumerate(views) if j != i]
        stage = progress.sub(i / len(views), (i + 1) / len(views), f"height map {i + 1}/{len(views)}")
        out.append(estimate_height_map(ref, others, heights, matcher, tile_hw, stage)[0])
    return out
