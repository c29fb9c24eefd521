"""GCCC: geometrically constrained cross-correlation (SAT-PP, Zhang & Gruen), in torch.

Multi-image matching guided from object space (the SAT-PP seed, "Automatic
Generation of DSMs" (a) and (f)): for every reference pixel and height
hypothesis the pixel is localized through the reference RPC and projected into
all source views; windows are compared by normalised cross-correlation and the
scores of all sources are averaged (SNCC) — all images are matched at once, no
stereo pair is processed alone.  Coarse to fine over an image pyramid: the
coarsest level sweeps the whole height range, every finer level searches a
narrow band around the upsampled coarser result; a parabola through the best
score and its neighbours refines the height below the plane spacing; the best
SNCC is the confidence. Optionally (``lsm_iterations``, off by default: docs/mpgc.md) least-squares
steps along the rays end it, as SAT-PP's matching ends (:mod:`.lsm`).

Shapes: images (rows, cols) float32; heights in metres (ellipsoidal); pixel
convention RPC native ((0, 0) = centre of the top-left pixel).
"""
from __future__ import annotations

import dataclasses
from typing import Callable, Optional, Sequence

import numpy as np

from ..rpc import RPCModel
from ..rpc.geodesy import ground_sampling_distance, odd_pixels_spanning
from ..rpc.warp import QuadraticWarp
from .sweep import COMBINATIONS, sweep

#: ground extent (m) of GCCC's automatic correlation window, and its smallest size in pixels: 5 px
#: from Pléiades' 0.5 m to ZY-3's 2.1 m (7 px at 0.3 m). With the semi-global aggregation a 5-px
#: window is more precise than a 9-px one at 0.5 m, on realistic scenes against the truth and on the
#: real triplet (docs/precision.md)
WINDOW_GROUND_M = 2.5
#: the same for GCCC's heights as the refining network's proposal (``..pipeline.proposals``): the
#: window its stage 2 was trained on (9 px at 0.5 m, 5 px from 1 m); a narrower one there moves the
#: default matcher's DSM off the peers on the real triplet (docs/precision.md)
PROPOSAL_WINDOW_GROUND_M = 4.5
#: how the views' NCC are combined for a proposal (``sweep.COMBINATIONS``): softly, the view that
#: sees leading where they disagree; the default matcher's DSM is 1.5–2.8 % closer to the truth on
#: three of the four tuning scenes (1.0 % further on the fourth) and its own noise on the real
#: triplet 0.274 m against 0.295 m with the mean (docs/precision.md, "The soft combination …").
#: GCCC's own heights keep the mean: there the soft one's gain is mixed
PROPOSAL_PAIR_COMBINATION = "soft"
MIN_WINDOW = 5


def window_for_gsd(gsd: float, ground_m: float = WINDOW_GROUND_M) -> int:
    """Odd correlation window (pixels) spanning about ``ground_m`` metres at ``gsd`` metres a
    pixel, at least MIN_WINDOW."""
    return odd_pixels_spanning(ground_m, gsd, MIN_WINDOW)


@dataclasses.dataclass
class GCCCParams:
    """Matching parameters (defaults tuned on synthetic scenes of other seeds than the tests';
    docs/pipeline.md, "GCCC matcher")."""

    levels: int = 3            # pyramid levels (factor 2 between them)
    planes: int = 64           # height hypotheses at the coarsest level (at least; see max_step_px)
    #: more coarsest-level planes where the range needs them, so that neighbouring planes are at
    #: most this many pixels of parallax apart there (up to max_planes; None = exactly ``planes``):
    #: planes further apart alias over a kilometre-wide RPC range
    max_step_px: Optional[float] = 1.0
    max_planes: int = 512
    fine_planes: int = 15      # hypotheses per pixel at the finer levels
    window: Optional[int] = None  # correlation window (pixels, odd); None: from the GSD (window_for_gsd)
    #: the ground extent (m) that a window from the GSD spans; None: WINDOW_GROUND_M (GCCC's own
    #: heights; a proposal's are given PROPOSAL_WINDOW_GROUND_M)
    window_ground_m: Optional[float] = None
    band: float = 2.0          # finer search half-width, in pixels of parallax at the coarser level
    #: SNCC below this: no height. SGM's regularized heights and the consistency filter after them
    #: let a lower threshold keep ground a stricter one drops (docs/pipeline-design.md, "Decisions")
    min_score: float = 0.35
    #: Newton steps on the continuous SNCC(h) after the finest level (0 = none): the best plane and
    #: a parabola through its neighbours lock onto the plane grid; these steps, on bicubic samples
    #: ``refine_step_px`` of parallax either side of the estimate, move it to the score's maximum
    refine_iterations: int = 0
    refine_step_px: float = 0.15
    #: Gauss–Newton steps of least-squares matching along the rays after the finest level (SAT-PP's
    #: last stage, :mod:`.lsm`; 0 = none), each at most ``lsm_step_px`` pixels of parallax
    lsm_iterations: int = 0
    lsm_step_px: float = 0.5
    #: semi-global aggregation of the cost 1 − SNCC over 8 directions at every level (sgm.py): P1
    #: for a step of one plane between neighbours, P2 for a larger jump; 0, 0 = none. Chosen on the
    #: real triplet against CARS and checked on a synthetic scene (docs/orientation.md)
    sgm_p1: float = 0.1
    sgm_p2: float = 0.6
    #: how the views' NCC of a height are combined (``sweep.COMBINATIONS``): "mean" (SNCC, SAT-PP)
    #: or "soft" (the better view leads where they disagree: docs/precision.md, "Buildings");
    #: None: "mean" for GCCC's own heights, PROPOSAL_PAIR_COMBINATION for a proposal's
    pair_combination: Optional[str] = None


def _pool(img, f: int):
    import torch.nn.functional as F

    return F.avg_pool2d(img[None, None], f, f, ceil_mode=True)[0, 0] if f > 1 else img


def _parabola_peak(sm, s0, sp, limit: float):
    """Where the parabola through scores (sm, s0, sp) at −1, 0, +1 peaks, clamped to ±``limit``
    (0 where the three do not curve down)."""
    import torch

    denom = sm - 2 * s0 + sp
    return torch.where(denom < -1e-6, 0.5 * (sm - sp) / denom, torch.zeros_like(s0)).clamp(-limit, limit)


def _refine(scores, heights):
    """Best plane per pixel with parabolic sub-plane refinement → (height, score)."""
    import torch

    k = scores.shape[0]
    best = scores.argmax(0)
    s0 = scores.gather(0, best[None])[0]
    km, kp = (best - 1).clamp(0, k - 1), (best + 1).clamp(0, k - 1)
    sm, sp = scores.gather(0, km[None])[0], scores.gather(0, kp[None])[0]
    offset = _parabola_peak(sm, s0, sp, 0.5)
    interior = (best > 0) & (best < k - 1)
    offset = torch.where(interior, offset, torch.zeros_like(offset))
    h0 = heights.gather(0, best[None])[0]
    step = (heights.gather(0, kp[None])[0] - heights.gather(0, km[None])[0]) / 2
    return h0 + offset * step, s0, interior


def gccc_height_map(
    ref_img: np.ndarray,
    ref_rpc: RPCModel,
    src_imgs: Sequence[np.ndarray],
    src_rpcs: Sequence[RPCModel],
    height_range: tuple[float, float],
    params: GCCCParams = GCCCParams(),
    device: str = "cpu",
    progress: Optional[Callable[[float], None]] = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Height map of the reference image by multi-image GCCC.

    Args:
        ref_img: (rows, cols) reference image (any numeric type); ref_rpc its RPC.
        src_imgs, src_rpcs: source images (windows) and their RPCs (cropped to the windows); a
            NaN source pixel (nodata, masked) is never matched: a hypothesis that reaches it
            counts on the other sources only.
        height_range: (min, max) heights to search, metres.
    Returns:
        (height, confidence): (rows, cols) float32; height NaN where no match passes
        ``min_score`` (confidence = best SNCC in [−1, 1]).
    """
    import torch

    h_lo, h_hi = (float(v) for v in height_range)
    if not h_hi > h_lo:
        raise ValueError(f"empty height range [{h_lo}, {h_hi}]")
    combine = "mean" if params.pair_combination is None else params.pair_combination
    if combine not in COMBINATIONS:
        raise ValueError(f"GCCC's pair_combination must be one of {', '.join(COMBINATIONS)}; "
                         f"got {params.pair_combination!r}")
    dev = torch.device(device)

    def tensor(a):
        """(standardized image, its usable pixels as a float tensor or None when all are)."""
        a = np.asarray(a, dtype=np.float32)
        ok = np.isfinite(a)
        usable = None
        if not ok.all():  # unusable pixels take the mean: they never count (``valids``), nor spread NaN
            a = np.where(ok, a, np.float32(a[ok].mean()) if ok.any() else np.float32(0.0))
            usable = torch.as_tensor(ok.astype(np.float32), device=dev)
        # the mean and spread in float64 by numpy: torch's parallel sums round by the number of
        # threads, and a last-bit difference flips winner-take-all choices
        mean, std = float(a.mean(dtype=np.float64)), float(a.std(dtype=np.float64, ddof=1)) if a.size > 1 else 0.0
        t = torch.as_tensor(a, device=dev)
        return (t - np.float32(mean)) / np.float32(std + 1e-6), usable

    ref_t = tensor(ref_img)[0]
    pairs = [tensor(s) for s in src_imgs]
    src_t, src_ok = [t for t, _ in pairs], [u for _, u in pairs]
    window = params.window
    if window is None:
        rows, cols = np.shape(ref_img)
        window = window_for_gsd(ground_sampling_distance(ref_rpc, (cols - 1) / 2, (rows - 1) / 2,
                                                         0.5 * (h_lo + h_hi)),
                                params.window_ground_m or WINDOW_GROUND_M)
    margin = 0.05 * (h_hi - h_lo)
    height = conf = None
    coarse_metres_per_px = None  # metres of height per pixel of parallax at the previous level
    levels = max(1, int(params.levels))
    for level in range(levels):
        f = 2 ** (levels - 1 - level)
        ref_l = _pool(ref_t, f)
        srcs_l = [_pool(s, f) for s in src_t]
        valids_l = None if all(v is None for v in src_ok) else [
            None if v is None else (_pool(v, f) > 0.999).to(torch.float32) for v in src_ok]
        rpc_r = ref_rpc.scale(1.0 / f) if f > 1 else ref_rpc
        rpcs_s = [r.scale(1.0 / f) if f > 1 else r for r in src_rpcs]
        shape = tuple(ref_l.shape)
        warps = [QuadraticWarp(rpc_r, rs, shape, h_lo - margin, h_hi + margin) for rs in rpcs_s]
        # metres of height per pixel of parallax at this level (the most sensitive source)
        px_per_m = max(w.parallax_rate() for w in warps)
        metres_per_px = 1.0 / max(px_per_m, 1e-9)
        if height is None:
            n = params.planes
            if params.max_step_px:
                need = int(np.ceil((h_hi - h_lo) * px_per_m / params.max_step_px)) + 1
                n = max(n, min(need, params.max_planes))
            planes = torch.linspace(h_lo, h_hi, n, dtype=torch.float32, device=dev)
            heights = planes[:, None, None].expand(-1, *shape).contiguous()
        else:
            import torch.nn.functional as F

            centre = F.interpolate(height[None, None], size=shape, mode="bilinear",
                                   align_corners=False)[0, 0]
            half = params.band * coarse_metres_per_px
            offsets = torch.linspace(-half, half, params.fine_planes, device=dev)
            heights = (centre[None] + offsets[:, None, None]).clamp(h_lo, h_hi)
        coarse_metres_per_px = metres_per_px
        scores = sweep(ref_l, srcs_l, warps, heights, window, valids=valids_l, combine=combine)
        if params.sgm_p1 > 0 or params.sgm_p2 > 0:
            from .sgm import sgm

            aggregated = -sgm(1.0 - scores, params.sgm_p1, max(params.sgm_p2, params.sgm_p1))
            height, _, interior = _refine(aggregated, heights)
            conf = scores.gather(0, aggregated.argmax(0)[None])[0]
        else:
            height, conf, interior = _refine(scores, heights)
        if level == 0:
            # pixels with no usable match at the coarsest level keep their neighbours' height
            height = _fill(height, conf > params.min_score)
        if progress is not None:
            progress((level + 1) / levels)
    if params.refine_iterations > 0:
        height, conf = _refine_continuous(ref_l, srcs_l, warps, height, conf, window,
                                          params.refine_step_px / max(px_per_m, 1e-9), params.refine_iterations,
                                          valids_l, combine)
    if params.lsm_iterations > 0:
        from .lsm import lsm_refine

        height, kept, score = lsm_refine(ref_l, srcs_l, warps, height, window, params.lsm_iterations,
                                         params.lsm_step_px, valids_l)
        conf = torch.where(kept, score, conf)
    valid = (conf > params.min_score) & interior
    out = torch.where(valid, height, torch.full_like(height, float("nan")))
    return out.cpu().numpy().astype(np.float32), conf.cpu().numpy().astype(np.float32)


def _refine_continuous(ref, sources, warps, height, conf, window: int, step_m: float, iterations: int,
                       valids=None, combine: str = "mean"):
    """Newton steps towards the maximum of the continuous SNCC(h) at every pixel: the score on
    bicubic samples at h − δ, h, h + δ (δ = ``step_m`` metres), the step of the parabola through
    them, at most δ · 2 each time. Pixels whose score falls keep their height (→ (height, conf))."""
    import torch

    h = height.clone()
    best = conf.clone()
    for _ in range(iterations):
        hs = torch.stack([h - step_m, h, h + step_m])
        s = sweep(ref, sources, warps, hs, window, mode="bicubic", valids=valids, combine=combine)
        sm, s0, sp = s[0], s[1], s[2]
        offset = _parabola_peak(sm, s0, sp, 2.0)
        h = h + offset * step_m
        best = s0
    final = sweep(ref, sources, warps, h[None], window, mode="bicubic", valids=valids, combine=combine)[0]
    better = final >= best - 1e-3
    return torch.where(better, h, height), torch.where(better, final, conf)


def _fill(height, ok):
    """Replace heights where ``ok`` is False by the nearest good ones (a coarse-level seed)."""
    import torch
    from scipy import ndimage

    if bool(ok.all()) or not bool(ok.any()):
        return height
    h = height.cpu().numpy()
    bad = ~ok.cpu().numpy()
    idx = ndimage.distance_transform_edt(bad, return_distances=False, return_indices=True)
    return torch.as_tensor(h[tuple(idx)], device=height.device)
