"""NaN-aware median filtering of height maps (image geometry), in row chunks.

A matcher without a smoothness term leaves pixel-level noise on the height
maps (at 0.5 m on a small base-to-height ratio, a tenth of a pixel of
parallax is half a metre); a k x k median removes it while keeping steps such
as building walls (a median does not blur an edge).  NaN (no height) is left
out of each window; a pixel keeps a value only where it had one and more than
half of its window is valid.  With an even number of valid values the lower
middle one is taken (as torch's ``nanmedian``): the result is always a height
some pixel had, never the mean of two sides of an edge.
"""
from __future__ import annotations

import numpy as np


def nan_median_filter(a: np.ndarray, size: int = 3, rows_per_chunk: int = 256) -> np.ndarray:
    """(rows, cols) float32 → the same, k x k NaN-aware median (size odd ≥ 1; 1 = copy).

    numpy alone: each chunk's windows (a strided view, k·k values a pixel) are sorted, NaN last,
    and the value at (n − 1) // 2 of a pixel's n valid ones taken; a 2048² map with a 5 x 5
    window takes under a second on one core.
    """
    if size < 1 or size % 2 == 0:
        raise ValueError(f"median size must be odd and ≥ 1, got {size}")
    a = np.asarray(a, dtype=np.float32)
    if size == 1:
        return a.copy()
    r = size // 2
    out = np.full(a.shape, np.nan, np.float32)
    padded = np.pad(a, r, mode="constant", constant_values=np.nan)
    rows, cols = a.shape
    need = size * size // 2 + 1
    for r0 in range(0, rows, rows_per_chunk):
        r1 = min(rows, r0 + rows_per_chunk)
        win = np.lib.stride_tricks.sliding_window_view(padded[r0:r1 + 2 * r], (size, size))
        win = win.reshape(r1 - r0, cols, size * size)
        count = np.isfinite(win).sum(axis=-1)
        ordered = np.sort(win, axis=-1)  # NaN sorts last
        med = np.take_along_axis(ordered, (np.maximum(count - 1, 0) // 2)[..., None], axis=-1)[..., 0]
        keep = np.isfinite(a[r0:r1]) & (count >= need)
        out[r0:r1] = np.where(keep, med, np.nan)
    return out
