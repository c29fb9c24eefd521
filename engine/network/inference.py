"""Height map of one reference tile by the trained network (the pipeline's "tcsatmvs" matcher).

Shapes: images (rows, cols), any numeric type; heights metres (ellipsoidal);
pixel convention RPC native.  Images are standardised per window, as in training.
"""
from __future__ import annotations

from typing import Optional, Sequence

import numpy as np

from ..rpc import RPCModel


def _tensors(ref_img: np.ndarray, src_imgs: Sequence[np.ndarray], device: str) -> list:
    """The views as normalized (1, 1, H, W) tensors; NaN (nodata, masked) pixels take the mean:
    the network has no mask input."""
    import torch

    from .shapes import check_shape

    check_shape(ref_img, "H W", "ref_img")
    for k, s in enumerate(src_imgs):
        check_shape(s, "H W", f"src_imgs[{k}]")
    dev = torch.device(device)

    def tensor(a):
        a = np.asarray(a, dtype=np.float32)
        ok = np.isfinite(a)
        if not ok.all():
            a = np.where(ok, a, np.float32(a[ok].mean()) if ok.any() else np.float32(0.0))
        # the mean and spread in float64 by numpy: torch's parallel sums round by the number of threads
        mean, std = float(a.mean(dtype=np.float64)), float(a.std(dtype=np.float64, ddof=1)) if a.size > 1 else 0.0
        t = torch.as_tensor(a, device=dev)
        return ((t - np.float32(mean)) / np.float32(std + 1e-8))[None, None]

    return [tensor(ref_img)] + [tensor(s) for s in src_imgs]


def _maps(out: dict, height_range: tuple[float, float], min_confidence: float, with_sigma: bool) -> tuple:
    """(height NaN where not confident or outside the range, confidence[, σ]) as float32 arrays."""
    h = out["height"].float().cpu().numpy()
    c = out["confidence"].float().cpu().numpy()
    lo, hi = height_range
    bad = (c < min_confidence) | ~np.isfinite(h) | (h < lo) | (h > hi)
    h = np.where(bad, np.nan, h).astype(np.float32)
    if with_sigma:
        return h, c.astype(np.float32), out["sigma"].float().cpu().numpy().astype(np.float32)
    return h, c.astype(np.float32)


def network_height_map(model, ref_img: np.ndarray, ref_rpc: RPCModel, src_imgs: Sequence[np.ndarray],
                       src_rpcs: Sequence[RPCModel], height_range: tuple[float, float],
                       device: str = "cpu", min_confidence: float = 0.0,
                       stage2_planes: Optional[int] = None,
                       local_expectation: Optional[int] = None,
                       with_sigma: bool = False, proposal: Optional[np.ndarray] = None) -> tuple[np.ndarray, ...]:
    """(height, confidence) (rows, cols) float32 of the reference, and with ``with_sigma`` its
    σ (Eq. 8, metres) as a third; height NaN where the
    confidence (probability mass near the estimate, in [0, 1]) is below ``min_confidence``;
    ``stage2_planes``, ``local_expectation``: see :meth:`TCSatMVS.forward` (None = the model's
    configuration, Eq. 7); ``proposal`` (rows, cols) metres, NaN = none: stage 2 refines these
    heights where given (:meth:`TCSatMVS.forward`)."""
    import torch

    images = _tensors(ref_img, src_imgs, device)
    with torch.inference_mode():
        prior = None if proposal is None else torch.as_tensor(np.asarray(proposal, np.float32), device=images[0].device)
        out = model(images, [ref_rpc, *src_rpcs], height_range, stage2_planes=stage2_planes,
                    local_expectation=local_expectation, proposal=prior)
    return _maps(out, height_range, min_confidence, with_sigma)


def refined_and_plain_height_maps(model, plain, ref_img: np.ndarray, ref_rpc: RPCModel,
                                  src_imgs: Sequence[np.ndarray], src_rpcs: Sequence[RPCModel],
                                  height_range: tuple[float, float], proposal: np.ndarray, device: str = "cpu",
                                  min_confidence: float = 0.0, stage2_planes: Optional[int] = None,
                                  local_expectation: Optional[int] = None) -> tuple[tuple, np.ndarray]:
    """((height, confidence, σ) of ``model`` refining ``proposal``, the height of ``plain`` on its
    own) as two :func:`network_height_map` calls give them, the features and stage 1 computed once
    (``plain.shares_first_stage(model)`` must hold: the refining weights froze them): stage 1 and
    the features are three quarters of a tile's network time."""
    import torch

    images = _tensors(ref_img, src_imgs, device)
    with torch.inference_mode():
        first = model.first_stage(images, [ref_rpc, *src_rpcs], height_range)
        prior = torch.as_tensor(np.asarray(proposal, np.float32), device=images[0].device)
        refined = model.second_stage(first, stage2_planes, local_expectation, prior)
        own = plain.second_stage(first, stage2_planes, local_expectation, None)
    return (_maps(refined, height_range, min_confidence, True),
            _maps(own, height_range, min_confidence, False)[0])
