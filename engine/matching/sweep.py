"""The plane sweep's score: SNCC of the reference with every source warped to height hypotheses.

Shared by GCCC's levels (:mod:`.gccc`) and its least-squares stage (:mod:`.lsm`), which scores the
heights before and after its steps. Shapes: images (H, W) standardized float32 tensors (sources
their own sizes), heights (K, H, W) metres; pixel convention RPC native
(``grid_sample(align_corners=True)``).
"""
from __future__ import annotations

from .box import box_mean


def ncc(ref, warped, window: int):
    """Window NCC of ``ref`` (1, H, W) with every plane of ``warped`` (K, H, W); the windows'
    means by shifted sums (:func:`.box.box_mean`)."""
    mr, mw = box_mean(ref, window), box_mean(warped, window)
    cov = box_mean(ref * warped, window) - mr * mw
    vr = (box_mean(ref * ref, window) - mr * mr).clamp_min(1e-6)
    vw = (box_mean(warped * warped, window) - mw * mw).clamp_min(1e-6)
    return cov / (vr * vw).sqrt()


def sweep(ref, sources, warps, heights, window: int, chunk: int = 8, mode: str = "bilinear", valids=None):
    """SNCC of every plane: ``heights`` (K, H, W) → scores (K, H, W) (−1 where no source sees);
    the sources sampled by ``mode`` ("bilinear" or "bicubic"); ``valids``: per source None or a
    (rows, cols) float tensor, 1 where the source may be used (a source whose pixel there is
    nodata or masked does not count for that hypothesis)."""
    import torch
    import torch.nn.functional as F

    k_all = heights.shape[0]
    out = torch.empty_like(heights, dtype=torch.float32)
    for k0 in range(0, k_all, chunk):
        h = heights[k0:k0 + chunk]
        total = torch.zeros(h.shape, dtype=torch.float32, device=h.device)
        count = torch.zeros_like(total)
        for s, (src, warp) in enumerate(zip(sources, warps)):
            col, row = warp.torch(h)
            rows_s, cols_s = src.shape
            inside = (col >= -0.5) & (col <= cols_s - 0.5) & (row >= -0.5) & (row <= rows_s - 0.5)
            grid = torch.stack([2 * col / max(cols_s - 1, 1) - 1, 2 * row / max(rows_s - 1, 1) - 1], -1)
            warped = F.grid_sample(src[None, None].expand(h.shape[0], 1, rows_s, cols_s), grid,
                                   mode=mode, padding_mode="border", align_corners=True)[:, 0]
            if valids is not None and valids[s] is not None:
                usable = F.grid_sample(valids[s][None, None].expand(h.shape[0], 1, rows_s, cols_s), grid,
                                       mode="nearest", padding_mode="zeros", align_corners=True)[:, 0]
                inside = inside & (usable > 0.5)
            score = ncc(ref[None], warped, window)
            total += torch.where(inside, score, torch.zeros_like(score))
            count += inside.to(torch.float32)
        out[k0:k0 + chunk] = torch.where(count > 0, total / count.clamp_min(1), torch.full_like(total, -1.0))
    return out
