"""Geometric consistency across per-view height maps (paper section 2.5; MVSNet fusion).

A pixel p of view i with height h is reprojected into view j (localize through
i's RPC at h, project through j's); j's height there, h_j, is localized back
through j and projected into i.  p is consistent with j when the round trip
lands within ``max_reprojection_px`` of p and |h_j − h| is below
``max_height_diff`` metres.  Pixels consistent with at least ``min_views``
other views are kept; their fused height is the mean of h and the consistent
h_j.  Pixel convention RPC native.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np
from scipy import ndimage

from .views import View


def consistent_heights(views: Sequence[View], heights: Sequence[np.ndarray], confidences: Sequence[np.ndarray],
                       min_confidence: float = 0.5, max_reprojection_px: float = 1.0,
                       max_height_diff: float = 2.0, min_views: int = 1,
                       chunk: int = 1 << 20) -> list[np.ndarray]:
    """Filtered, fused height map of every view (float32, NaN where rejected)."""
    out = []
    for i, (vi, hi, ci) in enumerate(zip(views, heights, confidences)):
        fused = np.full(hi.shape, np.nan, np.float32)
        flat_h, flat_c = hi.reshape(-1), ci.reshape(-1)
        for s0 in range(0, flat_h.size, chunk):  # pixel chunks: bounded memory on large scenes
            part = slice(s0, s0 + chunk)
            ok = np.isfinite(flat_h[part]) & (flat_c[part] >= min_confidence)  # photometric filter
            idx = s0 + np.flatnonzero(ok)
            if idx.size == 0:
                continue
            rows, cols = np.divmod(idx, hi.shape[1])
            h = flat_h[idx].astype(np.float64)
            c = cols.astype(np.float64)
            r = rows.astype(np.float64)
            lon, lat = vi.rpc.localize(c, r, h)
            total, count = h.copy(), np.zeros(h.size, np.int32)
            for j, (vj, hj) in enumerate(zip(views, heights)):
                if j == i:
                    continue
                cj, rj = vj.rpc.project(lon, lat, h)
                inside = (cj >= 0) & (cj <= vj.width - 1) & (rj >= 0) & (rj <= vj.height - 1)
                hq = np.full(h.size, np.nan)
                hq[inside] = ndimage.map_coordinates(hj, [rj[inside], cj[inside]], order=0, mode="nearest")
                good = np.isfinite(hq)
                back_c = np.full(h.size, np.nan)
                back_r = np.full(h.size, np.nan)
                if good.any():
                    lo2, la2 = vj.rpc.localize(cj[good], rj[good], hq[good])
                    back_c[good], back_r[good] = vi.rpc.project(lo2, la2, hq[good])
                err = np.hypot(back_c - c, back_r - r)
                agree = good & (err < max_reprojection_px) & (np.abs(hq - h) < max_height_diff)
                total[agree] += hq[agree]
                count[agree] += 1
            keep = count >= min_views
            fused.reshape(-1)[idx[keep]] = (total[keep] / (count[keep] + 1)).astype(np.float32)
        out.append(fused)
    return out
