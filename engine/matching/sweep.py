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


#: how the sources' NCC of one hypothesis are combined: "mean" (SNCC, SAT-PP) or "soft" (weighted
#: by softmax(NCC / SOFT_TEMPERATURE) over the sources that see it: where the pairs disagree, as
#: where a building hides the ground from one view, the better one leads; where they agree, all count)
COMBINATIONS = ("mean", "soft")
SOFT_TEMPERATURE = 0.1


def sweep(ref, sources, warps, heights, window: int, chunk: int = 8, mode: str = "bilinear", valids=None,
          combine: str = "mean"):
    """SNCC of every plane: ``heights`` (K, H, W) → scores (K, H, W) (−1 where no source sees);
    the sources sampled by ``mode`` ("bilinear" or "bicubic"); ``valids``: per source None or a
    (rows, cols) float tensor, 1 where the source may be used (a source whose pixel there is
    nodata or masked does not count for that hypothesis); ``combine``: :data:`COMBINATIONS`."""
    import torch
    import torch.nn.functional as F

    if combine not in COMBINATIONS:
        raise ValueError(f"the sources' combination must be one of {', '.join(COMBINATIONS)}; got {combine!r}")

    k_all = heights.shape[0]
    out = torch.empty_like(heights, dtype=torch.float32)
    for k0 in range(0, k_all, chunk):
        h = heights[k0:k0 + chunk]
        total = torch.zeros(h.shape, dtype=torch.float32, device=h.device)
        count = torch.zeros_like(total)
        if combine == "soft":
            peak = torch.full_like(total, -1.0)  # the best score so far (a stable softmax) …
            weights = torch.zeros_like(total)   # … and the sum of exp((score − peak) / T)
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
            if combine == "mean":
                total += torch.where(inside, score, torch.zeros_like(score))
            else:  # running softmax-weighted sum, rescaled whenever the peak rises
                new_peak = torch.where(inside, torch.maximum(peak, score), peak)
                rescale = torch.exp((peak - new_peak) / SOFT_TEMPERATURE)
                w = torch.where(inside, torch.exp((score - new_peak) / SOFT_TEMPERATURE), torch.zeros_like(score))
                total = total * rescale + w * score
                weights = weights * rescale + w
                peak = new_peak
            count += inside.to(torch.float32)
        norm = count if combine == "mean" else weights
        out[k0:k0 + chunk] = torch.where(count > 0, total / norm.clamp_min(1e-30), torch.full_like(total, -1.0))
    return out
