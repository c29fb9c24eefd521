"""Least-squares matching along the rays: GCCC's last stage (after SAT-PP's MPGC).

SAT-PP ends its matching with multiphoto geometrically constrained least-squares matching
(the SAT-PP seed, "(f) Coarse-to-fine hierarchical strategy": "the least squares matching
methods are finally used to achieve potential sub-pixel accuracy matches"; Baltsavias' MPGC): all
images are matched at once and the geometric constraint ties every source's patch to one point
on the reference pixel's ray, so the only geometric unknown is the height. Here, for every
reference pixel p with a height h from the sweep, each source s is resampled at the projections
q_s(x, h(x)) of the window's pixels x (the window follows the surface as in the sweep), and with
the reference window and the source window standardized (their gain and offset, the radiometric
unknowns, eliminated) the sum over sources and window of

    (ĝ_s(x) − ĝ_0(x))²,   ĝ = (g − μ_W) / σ_W,

is minimized over δh by Gauss–Newton: the derivative of g_s along the ray is
g'_s = ∇g_s · ∂q_s/∂h (image gradients sampled at q_s, the warp's height rate), and

    δh = Σ_s [cov_W(g'_s, g_0) / (σ_s σ_0) − cov_W(g'_s, g_s) / σ_s²] / Σ_s var_W(g'_s) / σ_s²

(the normal equation of the one unknown; the windows' σ held over the step). Each step is
bounded to ``max_step_px`` pixels of parallax; a pixel keeps the sweep's height unless the SNCC
at the refined one (bicubic samples) is at least the sweep's. The affine shaping of full MPGC is
not estimated: the window already follows the surface the sweep found.

Shapes: images (H, W) standardized float32 tensors (sources their own sizes); heights (H, W)
metres; pixel convention RPC native.
"""
from __future__ import annotations

from typing import Optional, Sequence

from .box import box_mean
from .sweep import sweep


def _sample(img, col, row, mode: str):
    """``img`` (h, w) at the float pixels (col, row) (H, W), border-padded."""
    import torch
    import torch.nn.functional as F

    rows, cols = img.shape
    grid = torch.stack([2 * col / max(cols - 1, 1) - 1, 2 * row / max(rows - 1, 1) - 1], -1)[None]
    return F.grid_sample(img[None, None], grid, mode=mode, padding_mode="border", align_corners=True)[0, 0]


def _gradients(img):
    """(∂g/∂col, ∂g/∂row) of ``img`` by central differences (one-sided at the borders)."""
    import torch

    gy, gx = torch.gradient(img)
    return gx, gy


def lsm_refine(ref, sources: Sequence, warps: Sequence, height, window: int, iterations: int,
               max_step_px: float = 0.5, valids: Optional[Sequence] = None):
    """``height`` (H, W, NaN = none) refined by ``iterations`` Gauss–Newton steps of the module's
    least squares; → (height, kept, score): ``kept`` (H, W) bool, the pixels whose refined height
    was taken (the others keep the given one), ``score`` the SNCC at the refined height. ``warps``: the sweep's
    :class:`..rpc.warp.QuadraticWarp` of each source; ``valids``: per source None or its usable
    pixels as a float tensor."""
    import torch

    finite = torch.isfinite(height)
    h0 = torch.where(finite, height, torch.zeros_like(height))
    grads = [_gradients(s) for s in sources]
    mr = box_mean(ref[None], window)[0]
    sr = (box_mean((ref * ref)[None], window)[0] - mr * mr).clamp_min(1e-6).sqrt()
    h = h0.clone()
    for _ in range(iterations):
        num = torch.zeros_like(h)
        den = torch.zeros_like(h)
        rate = torch.zeros_like(h)  # the largest parallax rate (px / m) over the sources
        for s, (src, warp) in enumerate(zip(sources, warps)):
            col, row, dcol, drow = warp.torch_with_rate(h)
            rows_s, cols_s = src.shape
            inside = (col >= 0) & (col <= cols_s - 1) & (row >= 0) & (row <= rows_s - 1)
            if valids is not None and valids[s] is not None:
                inside = inside & (_sample(valids[s], col, row, "nearest") > 0.5)
            g = _sample(src, col, row, "bicubic")
            gp = _sample(grads[s][0], col, row, "bilinear") * dcol + _sample(grads[s][1], col, row, "bilinear") * drow
            stack = torch.stack([g, gp, g * g, gp * g, gp * ref, gp * gp])
            mg, mgp, mgg, mgpg, mgpr, mgpgp = box_mean(stack, window)
            var_g = (mgg - mg * mg).clamp_min(1e-6)
            cov_gp_g, cov_gp_r = mgpg - mgp * mg, mgpr - mgp * mr
            var_gp = (mgpgp - mgp * mgp).clamp_min(0.0)
            ok = box_mean(inside.to(torch.float32)[None], window)[0] > 0.999  # the whole window sees s
            sg = var_g.sqrt()
            num = num + torch.where(ok, cov_gp_r / (sg * sr) - cov_gp_g / var_g, torch.zeros_like(num))
            den = den + torch.where(ok, var_gp / var_g, torch.zeros_like(den))
            rate = torch.maximum(rate, torch.where(ok, torch.hypot(dcol, drow), torch.zeros_like(rate)))
        limit = max_step_px / rate.clamp_min(1e-9)
        step = torch.where(den > 1e-12, num / den.clamp_min(1e-12), torch.zeros_like(num))
        h = h + torch.where(finite & (rate > 0), torch.maximum(torch.minimum(step, limit), -limit),
                            torch.zeros_like(step))
    before = sweep(ref, sources, warps, h0[None], window, mode="bicubic", valids=valids)[0]
    after = sweep(ref, sources, warps, h[None], window, mode="bicubic", valids=valids)[0]
    kept = finite & (after >= before)
    return torch.where(kept, h, height), kept, after
