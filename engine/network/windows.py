"""Source windows of a training sample: the source pixels a reference window's rays reach.

Shared by the labelled crops (:mod:`.train`) and the unlabelled real windows (:mod:`.selfsup`).
Pixel convention RPC native; windows (c0, r0, w, h) in source pixels.
"""
from __future__ import annotations

import numpy as np

from ..pipeline.heightmaps import border_reach


def reach_window(rpc_ref, rpc_src, r0: int, c0: int, h: int, w: int, heights: tuple[float, float],
                 src_hw: tuple[int, int], margin: int = 16) -> tuple[int, int, int, int]:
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
