"""Training loss (paper Eq. 10–11): smooth L1 on valid pixels, stage weights 0.5 and 2."""
from __future__ import annotations

import torch
import torch.nn.functional as F

from .shapes import check_shape

STAGE_WEIGHTS = (0.5, 2.0)


def stage_loss(pred: torch.Tensor, truth: torch.Tensor, valid: torch.Tensor) -> torch.Tensor:
    """Eq. (10): mean smooth L1 (β = 1 m) over the valid pixels; zero when none is valid."""
    if not bool(valid.any()):
        return pred.sum() * 0.0
    return F.smooth_l1_loss(pred[valid], truth[valid], beta=1.0)


def tcsatmvs_loss(out: dict, height: dict, mask: dict, weights=STAGE_WEIGHTS) -> tuple[torch.Tensor, dict]:
    """Eq. (11): 0.5 L1 + 2 L2; stage 1 against the 1/4 truth (pixel i = full 4i), stage 2 full.

    ``height``/``mask``: dicts with "stage1" and "full" (H, W) tensors, as WHUTLCDataset gives.
    Returns (loss, {"stage1": float, "stage2": float}).
    """
    for stage, pred in (("stage1", out["stage1"]["height"]), ("full", out["height"])):
        sizes = check_shape(pred, "H W", f"the {stage} height")
        check_shape(height[stage], "H W", f"the {stage} truth", sizes)
        check_shape(mask[stage], "H W", f"the {stage} mask", sizes)
    l1 = stage_loss(out["stage1"]["height"], height["stage1"], mask["stage1"])
    l2 = stage_loss(out["height"], height["full"], mask["full"])
    return weights[0] * l1 + weights[1] * l2, {"stage1": float(l1.detach()), "stage2": float(l2.detach())}
