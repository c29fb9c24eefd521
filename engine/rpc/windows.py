"""Window geometry through RPCs: tiles of an image and the source pixels a window's rays reach.

Shared by the pipeline's tiling, the WHU-TLC exporter and the network's training samples.
Pixel convention RPC native ((0, 0) = centre of the top-left pixel); windows are
(c0, r0, w, h) in pixels unless a docstring says otherwise; heights in metres.
"""
from __future__ import annotations

import dataclasses
from typing import Sequence

import numpy as np

from .model import RPCModel


def crop_windows(size: int, crop: int, overlap: float) -> list[int]:
    """Start offsets covering [0, size) with crops of ``crop`` pixels overlapping by ``overlap``
    (a share of ``crop``); the last crop ends at ``size``. ValueError when ``size < crop``."""
    if size < crop:
        raise ValueError(f"image side of {size} px is smaller than the crop ({crop} px)")
    stride = max(1, int(round(crop * (1.0 - overlap))))
    starts = list(range(0, size - crop + 1, stride))
    if starts[-1] != size - crop:
        starts.append(size - crop)
    return starts


@dataclasses.dataclass
class Tile:
    """A tile of an image: the window read (r0, c0, h, w) and its core (rows, cols intervals)."""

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


def balanced_windows(size: int, longest: int, overlap: float) -> tuple[int, list[int]]:
    """(length, starts) of the fewest windows of at most ``longest`` pixels covering [0, size)
    that overlap by at least ``overlap`` × ``longest`` pixels, all of one length and spread
    evenly: a 1,028-px side in windows of up to 768 px is two of 533 px, not two of 768 that
    overlap by 508 (the work of a tile grows with its area, the overlap is done twice)."""
    if size <= longest:
        return size, [0]
    o = max(1, int(round(overlap * longest)))
    n = -(-(size - o) // (longest - o))  # windows needed
    length = min(longest, -(-(size + (n - 1) * o) // n))
    step = (size - length) / (n - 1)
    return length, [int(round(i * step)) for i in range(n)]


def make_tiles(width: int, height: int, tile_hw: tuple[int, int], overlap: float = 0.05) -> list[Tile]:
    """Tiles of at most ``tile_hw`` (rows, cols), as few as cover a width x height image with an
    overlap of at least ``overlap`` of ``tile_hw``, all of one size and spread evenly
    (:func:`balanced_windows`); an image smaller than a tile is one tile."""
    th, rs = balanced_windows(height, tile_hw[0], overlap)
    tw, cs = balanced_windows(width, tile_hw[1], overlap)
    tiles = []
    for r, rc in zip(rs, cores(rs, th, height)):
        for c, cc in zip(cs, cores(cs, tw, width)):
            tiles.append(Tile(r, c, th, tw, rc, cc))
    return tiles


def border_reach(ref_rpc: RPCModel, src_rpc: RPCModel, col0: float, row0: float, width: int, height: int,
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


def reach_window(rpc_ref: RPCModel, rpc_src: RPCModel, r0: int, c0: int, h: int, w: int,
                 heights: tuple[float, float], src_hw: tuple[int, int],
                 margin: int = 16) -> tuple[int, int, int, int]:
    """(c0, r0, w, h) of the source pixels reachable from the reference window (r0, c0, h, w)
    over ``heights`` (m), plus ``margin`` pixels, clipped to the source (rows, cols) ``src_hw``
    and never empty (a training sample always has all its views)."""
    cols, rows = border_reach(rpc_ref, rpc_src, c0, r0, w, h, heights, samples=5)
    H, W = src_hw
    a = int(np.clip(np.floor(np.nanmin(cols)) - margin, 0, W - 1))
    b = int(np.clip(np.ceil(np.nanmax(cols)) + margin + 1, a + 1, W))
    c = int(np.clip(np.floor(np.nanmin(rows)) - margin, 0, H - 1))
    d = int(np.clip(np.ceil(np.nanmax(rows)) + margin + 1, c + 1, H))
    return a, c, b - a, d - c
