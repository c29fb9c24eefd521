"""An RPC's bias in image space (Grodecki & Dial 2003; SAT-PP's M_RPC1, M_RPC2).

    col = RPC_col(X) + a0 + a1 c̃ + a2 r̃,    row = RPC_row(X) + b0 + b1 c̃ + b2 r̃      (SAT-PP Eq. 2.1)

with (c̃, r̃) the image coordinates normalised to [−1, 1] over the image: a shift (a0, b0) or an
affine. The orientation estimates it (``..orientation``); the synthetic scenes plant it. Pixel
convention RPC native; sizes (width, height) in pixels.
"""
from __future__ import annotations

import numpy as np


def normalised(col, row, size: tuple[int, int]):
    """(c̃, r̃): image coordinates (col, row) of an image of ``size`` mapped to [−1, 1]."""
    w, h = size
    return (np.asarray(col) - (w - 1) / 2) / max((w - 1) / 2, 1.0), \
        (np.asarray(row) - (h - 1) / 2) / max((h - 1) / 2, 1.0)


def apply_correction(model: str, p: dict, col, row, size: tuple[int, int]):
    """(dcol, drow): Eq. 2.1's correction of image coordinates (col, row) of an image of ``size``
    (width, height) with the parameters ``p`` (pixels; ``model`` "shift" uses a0, b0 only)."""
    dc = p["a0"] + 0.0 * np.asarray(col, dtype=np.float64)
    dr = p["b0"] + 0.0 * np.asarray(row, dtype=np.float64)
    if model == "affine":
        cn, rn = normalised(col, row, size)
        dc = dc + p["a1"] * cn + p["a2"] * rn
        dr = dr + p["b1"] * cn + p["b2"] * rn
    return dc, dr
