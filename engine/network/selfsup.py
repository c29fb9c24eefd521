"""Self-supervised fine-tuning on real, unlabelled views with RPCs (no reference DSM needed).

The paper trains with ground-truth heights only (Eq. 10–11).  Real imagery without a
reference can still teach the network through the views themselves: each source image,
warped onto the reference through the RPCs at the predicted heights, must look like the
reference (the photometric consistency of unsupervised MVS, Khot et al. 2019 "Learning
unsupervised multi-view stereopsis via robust photometric consistency"; the SSIM + L1 mix
of Godard et al. 2017).  Our choices where those are silent:

* the error per pixel is the minimum over the sources (Monodepth2's per-pixel minimum): a
  pixel occluded or outside one source is judged by the other;
* both stages are judged at full resolution (stage 1 upsampled with
  :func:`.warping.upsample_strided`), weighted 0.5 and 2 like Eq. (11);
* an edge-aware smoothness term on the stage-2 height (first differences in units of the
  stage-2 plane floor, damped where the reference has an edge) keeps textureless areas,
  where the photometric error is flat, from drifting;
* in :func:`..train.train` each real sample is paired with a labelled synthetic one, so the
  supervised loss anchors the heights while the real one adapts the features.

Shapes: images (1, 1, H, W) standardised per window (as at inference); heights metres;
pixel convention RPC native ((0, 0) = centre of the top-left pixel).
"""
from __future__ import annotations

import random
from typing import Optional, Sequence

from ..datasets.whu_tlc import standardize
from ..errors import EngineError, TrainingError
from ..rpc.windows import reach_window
from ..views import View, prepare
from .shapes import check_shape
from .warping import PairWarp, upsample_strided

#: stage weights of the photometric loss, those of Eq. (11)
STAGE_WEIGHTS = (0.5, 2.0)
#: SSIM share of the photometric error (Godard et al.'s 0.85)
SSIM_SHARE = 0.85




def ssim_error(a, b, window: int = 3):
    """(1 − SSIM) / 2 per pixel of two standardised images (1, 1, H, W), in [0, 1].

    Constants for a dynamic range of about 6 (± 3 standard deviations): C1 = (0.01·6)²,
    C2 = (0.03·6)².
    """
    import torch.nn.functional as F

    pad = window // 2
    mu_a = F.avg_pool2d(a, window, 1, pad, count_include_pad=False)
    mu_b = F.avg_pool2d(b, window, 1, pad, count_include_pad=False)
    va = F.avg_pool2d(a * a, window, 1, pad, count_include_pad=False) - mu_a ** 2
    vb = F.avg_pool2d(b * b, window, 1, pad, count_include_pad=False) - mu_b ** 2
    cov = F.avg_pool2d(a * b, window, 1, pad, count_include_pad=False) - mu_a * mu_b
    c1, c2 = 0.06 ** 2, 0.18 ** 2
    s = ((2 * mu_a * mu_b + c1) * (2 * cov + c2)) / ((mu_a ** 2 + mu_b ** 2 + c1) * (va + vb + c2))
    return ((1 - s) / 2).clamp(0, 1)


def photometric_error(views, rpcs, height, height_range):
    """(H, W) per-pixel photometric error of the reference at ``height`` (H, W) metres: the
    minimum over sources of SSIM_SHARE·(1 − SSIM)/2 + (1 − SSIM_SHARE)·|ref − warped| / 2;
    +inf where no source sees the pixel."""
    import torch

    ref = views[0]
    check_shape(height, "H W", "height", check_shape(ref, "1 1 H W", "views[0]"))
    hw = tuple(ref.shape[-2:])
    lo, hi = height_range
    margin = 0.5 * (hi - lo)
    best = None
    for img, rpc in zip(views[1:], rpcs[1:]):
        warp = PairWarp(rpcs[0], rpc, hw, 1, lo - margin, hi + margin, ref.device)
        warped, inside = warp.sample(img, height[None], 1)        # (1, 1, H, W)
        # a pixel whose 3 x 3 SSIM window reaches outside the source is not judged by it
        inside = -torch.nn.functional.max_pool2d(-inside.float(), 3, 1, 1) > 0.5
        e = SSIM_SHARE * ssim_error(ref, warped) + (1 - SSIM_SHARE) * 0.5 * (ref - warped).abs().clamp(max=2.0)
        e = torch.where(inside, e, torch.full_like(e, float("inf")))[0, 0]
        best = e if best is None else torch.minimum(best, e)
    return best


def smoothness(height, ref, scale: float):
    """Edge-aware first-order smoothness of ``height`` (H, W) metres over ``ref`` (1, 1, H, W):
    mean |∂h| / scale · exp(−|∂I|), both directions."""
    import torch

    img = ref[0, 0]
    dx = (height[:, 1:] - height[:, :-1]).abs() * torch.exp(-(img[:, 1:] - img[:, :-1]).abs())
    dy = (height[1:] - height[:-1]).abs() * torch.exp(-(img[1:] - img[:-1]).abs())
    return (dx.mean() + dy.mean()) / scale


def selfsup_loss(out: dict, views, rpcs, height_range, smooth_weight: float = 0.02,
                 stage1_planes: int = 32, weights: tuple = STAGE_WEIGHTS):
    """(loss, parts) for one unlabelled sample: Σ stage weight × mean photometric error (of the
    pixels some source sees) + ``smooth_weight`` × smoothness of the stage-2 height, whose
    scale is the stage-1 plane interval / 4 (the paper's stage-2 interval, ratio {4, 1}).
    ``weights`` (stage 1, stage 2): a zero weight skips that stage's term (stage 2 trained alone
    on proposals)."""
    import torch

    hw = tuple(views[0].shape[-2:])
    lo, hi = height_range
    h1 = upsample_strided(out["stage1"]["height"][None, None], 4, hw)[0, 0]
    parts, total = {}, 0.0
    for name, h, w in (("photo1", h1, weights[0]), ("photo2", out["height"], weights[1])):
        if not w:
            continue
        e = photometric_error(views, rpcs, h, height_range)
        ok = torch.isfinite(e)
        term = e[ok].mean() if bool(ok.any()) else h.sum() * 0.0
        parts[name] = float(term.detach())
        total = total + w * term
    step = (hi - lo) / max(stage1_planes - 1, 1) / 4.0
    sm = smoothness(out["height"], views[0], max(step, 1e-3))
    parts["smooth"] = float(sm.detach())
    return total + smooth_weight * sm, parts


def sample_loss(model, sample, smooth_weight: float = 0.02, proposal=None, weights: tuple = STAGE_WEIGHTS):
    """:func:`selfsup_loss` of ``model``'s output for one sample (views, rpcs, height_range)
    (as :meth:`UnlabelledScene.sample` gives it) → (loss, parts). ``proposal``: (H, W) heights
    (metres, NaN = none) stage 2 refines (:meth:`..model.TCSatMVS.forward`)."""
    v, r, h = sample
    return selfsup_loss(model(v, r, h, proposal=proposal), v, r, h, smooth_weight, model.planes[0], weights)


def mean_sample_loss(model, samples, smooth_weight: float = 0.02, proposals=None,
                     weights: tuple = STAGE_WEIGHTS) -> float:
    """Mean loss of ``samples`` in eval mode without gradients (the model's mode is restored);
    ``proposals``: one (H, W) tensor (or None) per sample, as :func:`sample_loss` takes."""
    import numpy as np
    import torch

    was_training = model.training
    model.eval()
    proposals = proposals if proposals is not None else [None] * len(samples)
    try:
        with torch.no_grad():
            return float(np.mean([float(sample_loss(model, s, smooth_weight, p, weights)[0])
                                  for s, p in zip(samples, proposals)]))
    finally:
        model.train(was_training)


class UnlabelledScene:
    """Real views of one scene (GeoTIFFs with RPCs), cut into training samples; only the windows
    a sample needs are read (a full-size scene is never held in memory).

    Args:
        paths: two or more images of the same ground, each with its RPC.
        height_range: (min, max) metres, ellipsoidal, of the scene's surface (required: a
            real RPC's HEIGHT_OFF ± HEIGHT_SCALE is often kilometres wide).
    """

    def __init__(self, paths: Sequence[str], height_range: tuple[float, float]) -> None:
        if len(paths) < 2:
            raise TrainingError(f"a real scene needs at least two views, got {len(paths)}: {list(paths)}")
        lo, hi = (float(v) for v in height_range)
        if not hi > lo:
            raise TrainingError(f"real scene {list(paths)}: empty height range [{lo}, {hi}] m")
        try:
            views, heights = prepare(list(paths), heights=(lo, hi))
        except EngineError as exc:  # views without RPCs, not overlapping
            raise TrainingError(f"real scene: {exc}") from exc
        self._set(views, heights)

    @classmethod
    def of_views(cls, views: Sequence[View], height_range: tuple[float, float]) -> "UnlabelledScene":
        """The scene of views already read (:class:`..views.View`, the reference first)."""
        scene = cls.__new__(cls)
        scene._set(list(views), tuple(float(v) for v in height_range))
        return scene

    def _set(self, views, height_range) -> None:
        if len(views) < 2:
            raise TrainingError(f"a real scene needs at least two views, got {len(views)}")
        for v in views:
            if min(v.width, v.height) < 64:
                raise TrainingError(f"{v.path}: {v.width} x {v.height} px, at least 64 x 64 needed")
        self.views, self.height_range = views, height_range

    def sample(self, crop_hw: tuple[int, int], rng: random.Random, device: str):
        """(views, rpcs, height_range) of a random reference window (any view may be the
        reference; each source cut to what the window reaches), standardised per window."""
        import torch

        k = rng.randrange(len(self.views))
        order = [k] + [i for i in range(len(self.views)) if i != k]
        ref = self.views[k]
        H, W = ref.height, ref.width
        h, w = min(crop_hw[0], H) // 4 * 4, min(crop_hw[1], W) // 4 * 4
        r0, c0 = rng.randrange(0, H - h + 1), rng.randrange(0, W - w + 1)
        views = [ref.read(c0, r0, w, h)]
        rpcs = [ref.rpc.crop(c0, r0, w, h)]
        for i in order[1:]:
            src = self.views[i]
            a, c, ww, hh = reach_window(ref.rpc, src.rpc, r0, c0, h, w, self.height_range, (src.height, src.width))
            views.append(src.read(a, c, ww, hh))
            rpcs.append(src.rpc.crop(a, c, ww, hh))
        tensors = [torch.as_tensor(standardize(v), device=device)[None, None] for v in views]
        return tensors, rpcs, self.height_range


def parse_scenes(groups: Sequence[Sequence[str]], ranges: Sequence[Optional[tuple]]) -> list[UnlabelledScene]:
    """One :class:`UnlabelledScene` per group of paths, each with its height range."""
    if len(groups) != len(ranges):
        raise TrainingError(f"{len(groups)} real scenes but {len(ranges)} height ranges: one range per scene")
    for g, r in zip(groups, ranges):
        if r is None:
            raise TrainingError(f"real scene {list(g)}: a height range (min, max in metres) is required")
    return [UnlabelledScene(g, r) for g, r in zip(groups, ranges)]


__all__ = ["UnlabelledScene", "selfsup_loss", "sample_loss", "mean_sample_loss", "photometric_error",
           "ssim_error", "parse_scenes"]
